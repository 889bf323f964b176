package io.github.iksolver.engine.kinematics;

import java.util.Arrays;

/**
 * Joints that follow another's value (a URDF {@code <mimic>}): a follower is not a variable of the
 * solve; its value is {@code multiplier · leader + offset}, set whenever the values change, and
 * its motion is carried by its leader's Jacobian column. A follower whose leader lies outside the
 * tree holds its offset (the leader at rest). The leader's limits are narrowed so that every
 * follower stays within its own, where some value of the leader does.
 *
 * <p>Kept per model: the followers in joint order, with their leaders, multipliers and offsets;
 * empty arrays for the trees without any, whose hot loops then skip it all.
 */
final class FollowerJoints {
    /** What {@link KinematicTree#leaderOf} says of a joint that follows no other. */
    static final int NONE = -1;
    /** The leader of a follower whose leader lies outside the tree: it holds its offset. */
    static final int HELD = -2;

    private FollowerJoints() {
    }

    /** Makes {@code follower} follow {@code leader} (or hold its offset, for {@link #HELD}). */
    static void follow(KinematicTree tree, TreeModel model, int follower, int leader, double multiplier,
            double offset) {
        int at = Arrays.binarySearch(model.followers, follower);
        if (at < 0) {
            at = -at - 1;
            model.followers = insert(model.followers, at, follower);
            model.followedLeaders = insert(model.followedLeaders, at, leader);
            model.followMultipliers = insert(model.followMultipliers, at, multiplier);
            model.followOffsets = insert(model.followOffsets, at, offset);
        } else {
            model.followedLeaders[at] = leader;
            model.followMultipliers[at] = multiplier;
            model.followOffsets[at] = offset;
        }
        settleIndependent(model);
        if (leader >= 0 && tree.type[follower] != KinematicTree.CONTINUOUS && multiplier != 0) {
            double a = (tree.minimum[follower] - offset) / multiplier;
            double b = (tree.maximum[follower] - offset) / multiplier;
            double lower = Math.max(tree.minimum[leader], Math.min(a, b));
            double upper = Math.min(tree.maximum[leader], Math.max(a, b));
            // Where no value of the leader keeps the follower within its limits (a file's mistake), the leader keeps
            // its own range and the follower follows beyond its limits.
            if (lower <= upper) {
                tree.minimum[leader] = lower;
                tree.maximum[leader] = upper;
            }
        }
    }

    private static int[] insert(int[] values, int at, int value) {
        int[] grown = new int[values.length + 1];
        System.arraycopy(values, 0, grown, 0, at);
        grown[at] = value;
        System.arraycopy(values, at, grown, at + 1, values.length - at);
        return grown;
    }

    private static double[] insert(double[] values, int at, double value) {
        double[] grown = new double[values.length + 1];
        System.arraycopy(values, 0, grown, 0, at);
        grown[at] = value;
        System.arraycopy(values, at, grown, at + 1, values.length - at);
        return grown;
    }

    /** @return the position of {@code joint} among the followers, or a negative number */
    static int find(TreeModel model, int joint) {
        return model.followers.length == 0 ? -1 : Arrays.binarySearch(model.followers, joint);
    }

    /** Sets every follower's value from its leader's: after any change of values. */
    static void apply(TreeModel model, double[] values) {
        int[] followers = model.followers;
        for (int i = 0; i < followers.length; i++) {
            int leader = model.followedLeaders[i];
            values[followers[i]] = (leader >= 0 ? model.followMultipliers[i] * values[leader] : 0)
                    + model.followOffsets[i];
        }
    }

    /**
     * Folds each follower's three rows of Jacobian columns (laid out at {@code stride · j + offset}) into its leader's,
     * times its multiplier, and clears the follower's: the leader's column carries its followers' motion.
     */
    static void fold(TreeModel model, double[] columns, int stride, int offset) {
        int[] followers = model.followers;
        for (int i = 0; i < followers.length; i++) {
            int f = stride * followers[i] + offset;
            int leader = model.followedLeaders[i];
            if (leader >= 0) {
                int l = stride * leader + offset;
                double m = model.followMultipliers[i];
                columns[l] += m * columns[f];
                columns[l + 1] += m * columns[f + 1];
                columns[l + 2] += m * columns[f + 2];
            }
            columns[f] = 0;
            columns[f + 1] = 0;
            columns[f + 2] = 0;
        }
    }

    /** @return the joints that are no follower, in order: what users' value arrays list */
    static int[] independent(TreeModel model) {
        return model.independent;
    }

    /**
     * Lists the joints that are no follower, whenever the joints or the followers change: at once, never on first
     * use, since copies of a tree on other threads read the model they share.
     */
    static void settleIndependent(TreeModel model) {
        if (model.followers.length == 0) {
            model.independent = null;
            return;
        }
        int[] joints = new int[model.size - model.followers.length];
        int i = 0;
        for (int j = 0; j < model.size; j++) {
            if (find(model, j) < 0) {
                joints[i++] = j;
            }
        }
        model.independent = joints;
    }
}
