package io.github.iksolver.engine.kinematics;

import static io.github.iksolver.engine.kinematics.KinematicTree.PRISMATIC;

/**
 * A tree's Jacobians from its current frames: a position column {@code worldAxis_j × (E − p_j)}
 * (the axis itself for a prismatic joint), an orientation column {@code worldAxis_j} (0 for a
 * prismatic joint), zero for the joints that do not move the effector. Per radian (per metre),
 * world frame; columns laid out at {@code stride · j + offset}. A follower's column is folded into
 * its leader's ({@link FollowerJoints}).
 */
final class TreeJacobians {
    private TreeJacobians() {
    }

    /**
     * {@link KinematicTree#positionJacobian(int, double[], int, int, boolean)}: with
     * {@code offPathZero}, the columns of the joints that do not move the effector are left as they
     * are (zero already).
     */
    static void positionJacobian(KinematicTree tree, int effector, double[] columns, int stride, int offset,
            boolean offPathZero) {
        if (tree.framesPending || tree.ballAxesStale) {
            tree.settle();
        }
        double ex = tree.effectorPosition[3 * effector];
        double ey = tree.effectorPosition[3 * effector + 1];
        double ez = tree.effectorPosition[3 * effector + 2];
        if (tree.dependsOnAll(effector)) {
            for (int j = 0; j < tree.size; j++) {
                positionColumn(tree, j, ex, ey, ez, columns, stride * j + offset);
            }
        } else {
            if (!offPathZero) {
                clearColumns(tree, columns, stride, offset);
            }
            for (int j = tree.effectorJoint(effector); j >= 0; j = tree.parent[j]) {
                positionColumn(tree, j, ex, ey, ez, columns, stride * j + offset);
            }
        }
        if (tree.model.followers.length > 0) {
            FollowerJoints.fold(tree.model, columns, stride, offset);
        }
    }

    private static void positionColumn(KinematicTree tree, int j, double ex, double ey, double ez, double[] columns,
            int o) {
        double wx = tree.worldAxis[3 * j];
        double wy = tree.worldAxis[3 * j + 1];
        double wz = tree.worldAxis[3 * j + 2];
        if (tree.type[j] == PRISMATIC) {
            columns[o] = wx;
            columns[o + 1] = wy;
            columns[o + 2] = wz;
            return;
        }
        double dx = ex - tree.position[3 * j];
        double dy = ey - tree.position[3 * j + 1];
        double dz = ez - tree.position[3 * j + 2];
        columns[o] = wy * dz - wz * dy;
        columns[o + 1] = wz * dx - wx * dz;
        columns[o + 2] = wx * dy - wy * dx;
    }

    private static void clearColumns(KinematicTree tree, double[] columns, int stride, int offset) {
        for (int j = 0; j < tree.size; j++) {
            int o = stride * j + offset;
            columns[o] = 0;
            columns[o + 1] = 0;
            columns[o + 2] = 0;
        }
    }

    /** {@link KinematicTree#orientationJacobian(int, double[], int, int, double, boolean)}. */
    static void orientationJacobian(KinematicTree tree, int effector, double[] columns, int stride, int offset,
            double scale, boolean offPathZero) {
        if (tree.framesPending || tree.ballAxesStale) {
            tree.settle();
        }
        if (tree.dependsOnAll(effector)) {
            for (int j = 0; j < tree.size; j++) {
                orientationColumn(tree, j, columns, stride * j + offset, scale);
            }
        } else {
            if (!offPathZero) {
                clearColumns(tree, columns, stride, offset);
            }
            for (int j = tree.effectorJoint(effector); j >= 0; j = tree.parent[j]) {
                orientationColumn(tree, j, columns, stride * j + offset, scale);
            }
        }
        if (tree.model.followers.length > 0) {
            FollowerJoints.fold(tree.model, columns, stride, offset);
        }
    }

    private static void orientationColumn(KinematicTree tree, int j, double[] columns, int o, double scale) {
        boolean prismatic = tree.type[j] == PRISMATIC;
        columns[o] = prismatic ? 0 : scale * tree.worldAxis[3 * j];
        columns[o + 1] = prismatic ? 0 : scale * tree.worldAxis[3 * j + 1];
        columns[o + 2] = prismatic ? 0 : scale * tree.worldAxis[3 * j + 2];
    }
}
