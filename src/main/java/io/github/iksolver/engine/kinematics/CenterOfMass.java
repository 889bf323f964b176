package io.github.iksolver.engine.kinematics;

import static io.github.iksolver.engine.kinematics.KinematicTree.PRISMATIC;

import java.util.Arrays;

/**
 * A tree's centre of mass and its Jacobian from its current frames: each body (a link's mass, at
 * its centre) rides on a joint's child frame, so its world centre is {@code p_j + R_j c}, and a
 * joint moves the bodies of its subtree. The centre is the mass-weighted mean of the bodies'; its
 * Jacobian column for joint {@code j} is the mass-weighted mean, over the bodies {@code j} moves,
 * of {@code worldAxis_j × (c_b − p_j)} (the axis itself for a slide), a follower's column folded
 * into its leader's.
 */
final class CenterOfMass {
    private CenterOfMass() {
    }

    /** Whether a body on joint {@code joint} counts among the joints {@code [from, to)} (-1 from: the base's too). */
    private static boolean counts(int joint, int from, int to) {
        return joint >= from && joint < to;
    }

    /** The mass of the bodies and bones on joints {@code [from, to)} ({@code from} −1: the base's bodies too). */
    static double mass(KinematicTree tree, int from, int to) {
        TreeModel model = tree.model;
        double total = 0;
        for (int b = 0; b < model.bodies; b++) {
            if (counts(model.bodyJoint[b], from, to)) {
                total += model.bodyMass[b];
            }
        }
        for (int j = Math.max(0, from); j < to; j++) {
            total += tree.boneMass(j);
        }
        return total;
    }

    /**
     * Writes the centre of mass of the bodies on joints {@code [from, to)} (a subtree's; {@code from} −1 and
     * {@code to} the size for the whole tree, the base's bodies included) into {@code out}; the origin for no mass.
     */
    static void center(KinematicTree tree, double[] out, int from, int to) {
        TreeModel model = tree.model;
        out[0] = 0;
        out[1] = 0;
        out[2] = 0;
        double total = 0;
        double[] world = tree.bodyScratch;
        for (int b = 0; b < model.bodies; b++) {
            if (!counts(model.bodyJoint[b], from, to)) {
                continue;
            }
            bodyCenter(tree, b, world);
            double m = model.bodyMass[b];
            out[0] += m * world[0];
            out[1] += m * world[1];
            out[2] += m * world[2];
            total += m;
        }
        for (int j = Math.max(0, from); j < to; j++) {
            double m = tree.boneMass(j);
            if (m > 0) {
                boneCenter(tree, j, world);
                out[0] += m * world[0];
                out[1] += m * world[1];
                out[2] += m * world[2];
                total += m;
            }
        }
        if (total > 0) {
            out[0] /= total;
            out[1] /= total;
            out[2] /= total;
        }
    }

    /** Body {@code b}'s centre in the world. */
    static void bodyCenter(KinematicTree tree, int b, double[] out) {
        TreeModel model = tree.model;
        int j = model.bodyJoint[b];
        double x = model.bodyCenter[3 * b];
        double y = model.bodyCenter[3 * b + 1];
        double z = model.bodyCenter[3 * b + 2];
        if (j < 0) {
            out[0] = x;
            out[1] = y;
            out[2] = z;
            return;
        }
        for (int r = 0; r < 3; r++) {
            out[r] = tree.position(j, r) + tree.rotation(j, r, 0) * x + tree.rotation(j, r, 1) * y
                    + tree.rotation(j, r, 2) * z;
        }
    }

    /** The middle of the bone on joint {@code j}'s child frame, in the world: halfway to its end. */
    static void boneCenter(KinematicTree tree, int j, double[] out) {
        double x = 0;
        double y = 0;
        double z = 0;
        int child = tree.firstChild(j);
        if (child >= 0) {
            x = tree.originTranslation(child, 0);
            y = tree.originTranslation(child, 1);
            z = tree.originTranslation(child, 2);
        } else {
            for (int k = 0; k < tree.effectorCount(); k++) {
                if (tree.effectorJoint(k) == j) {
                    x = tree.tipTranslation(k, 0);
                    y = tree.tipTranslation(k, 1);
                    z = tree.tipTranslation(k, 2);
                    break;
                }
            }
        }
        for (int r = 0; r < 3; r++) {
            out[r] = tree.position(j, r) + (tree.rotation(j, r, 0) * x + tree.rotation(j, r, 1) * y
                    + tree.rotation(j, r, 2) * z) / 2;
        }
    }

    /**
     * The Jacobian of the centre of mass of the bodies on joints {@code [from, to)}, three rows laid
     * out at {@code stride · j + offset} for joint j. In O(joints + bodies): each joint's subtree
     * mass {@code M_j} and first moment {@code S_j = Σ m_b c_b} summed leaves first (a parent always
     * comes before its children), so that its column is {@code a_j × (S_j − M_j p_j) / M}
     * ({@code a_j M_j / M} for a slide).
     */
    static void jacobian(KinematicTree tree, double[] columns, int stride, int offset, int from, int to) {
        TreeModel model = tree.model;
        int n = tree.size();
        if (tree.massBelow.length < n) {
            tree.massBelow = new double[n];
            tree.momentBelow = new double[3 * n];
        }
        double[] mass = tree.massBelow;
        double[] moment = tree.momentBelow;
        Arrays.fill(mass, 0, n, 0);
        Arrays.fill(moment, 0, 3 * n, 0);
        double total = 0;
        double[] world = tree.bodyScratch;
        for (int j = Math.max(0, from); j < to; j++) {
            double m = tree.boneMass(j);
            if (m > 0) {
                total += m;
                boneCenter(tree, j, world);
                add(mass, moment, j, m, world);
            }
        }
        for (int b = 0; b < model.bodies; b++) {
            if (!counts(model.bodyJoint[b], from, to)) {
                continue;
            }
            double m = model.bodyMass[b];
            total += m;
            int body = model.bodyJoint[b];
            if (body >= 0) {
                bodyCenter(tree, b, world);
                add(mass, moment, body, m, world);
            }
        }
        for (int j = n - 1; j >= 0; j--) {
            int parent = tree.parent(j);
            if (parent >= 0) {
                mass[parent] += mass[j];
                moment[3 * parent] += moment[3 * j];
                moment[3 * parent + 1] += moment[3 * j + 1];
                moment[3 * parent + 2] += moment[3 * j + 2];
            }
        }
        double scale = total > 0 ? 1 / total : 0;
        for (int j = 0; j < n; j++) {
            int o = stride * j + offset;
            double ax = tree.worldAxis(j, 0);
            double ay = tree.worldAxis(j, 1);
            double az = tree.worldAxis(j, 2);
            double m = mass[j];
            if (tree.type(j) == PRISMATIC) {
                columns[o] = ax * m * scale;
                columns[o + 1] = ay * m * scale;
                columns[o + 2] = az * m * scale;
                continue;
            }
            double dx = moment[3 * j] - m * tree.position(j, 0);
            double dy = moment[3 * j + 1] - m * tree.position(j, 1);
            double dz = moment[3 * j + 2] - m * tree.position(j, 2);
            columns[o] = (ay * dz - az * dy) * scale;
            columns[o + 1] = (az * dx - ax * dz) * scale;
            columns[o + 2] = (ax * dy - ay * dx) * scale;
        }
        if (model.followers.length > 0) {
            FollowerJoints.fold(model, columns, stride, offset);
        }
    }

    private static void add(double[] mass, double[] moment, int j, double m, double[] world) {
        mass[j] += m;
        moment[3 * j] += m * world[0];
        moment[3 * j + 1] += m * world[1];
        moment[3 * j + 2] += m * world[2];
    }
}
