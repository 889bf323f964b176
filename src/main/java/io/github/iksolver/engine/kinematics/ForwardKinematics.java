package io.github.iksolver.engine.kinematics;

import static io.github.iksolver.engine.kinematics.KinematicTree.BALL;
import static io.github.iksolver.engine.kinematics.KinematicTree.PRISMATIC;

/**
 * Forward kinematics, one joint at a time: a joint's frame from its parent's ({@code F_j =
 * F_parent · O_j · Motion_j}), a ball's three frames and world axes, an effector's pose
 * ({@code E_k = F_joint · T_k}). The tree decides which joints are stale and calls these in
 * order, a parent before its children; nothing here allocates.
 */
final class ForwardKinematics {
    private ForwardKinematics() {
    }

    /** Joint {@code j}'s frame, position and world axis, from its parent's (computed first). */
    static void frame(KinematicTree tree, int j) {
        int r = 9 * j;
        int up = tree.parent[j];
        int p = 9 * up;
        int o = 3 * j;
        // A = F_(j-1) · O_j: the joint's frame. Rows of the parent rotation times the origin.
        double a00, a01, a02, a10, a11, a12, a20, a21, a22;
        double tx = tree.originTranslation[o];
        double ty = tree.originTranslation[o + 1];
        double tz = tree.originTranslation[o + 2];
        if (up < 0) {
            if (tree.translationOnly[j]) {
                a00 = 1; a01 = 0; a02 = 0; a10 = 0; a11 = 1; a12 = 0; a20 = 0; a21 = 0; a22 = 1;
            } else {
                int q = 9 * j;
                a00 = tree.originRotation[q]; a01 = tree.originRotation[q + 1]; a02 = tree.originRotation[q + 2];
                a10 = tree.originRotation[q + 3]; a11 = tree.originRotation[q + 4]; a12 = tree.originRotation[q + 5];
                a20 = tree.originRotation[q + 6]; a21 = tree.originRotation[q + 7]; a22 = tree.originRotation[q + 8];
            }
            tree.position[o] = tx;
            tree.position[o + 1] = ty;
            tree.position[o + 2] = tz;
        } else {
            double f00 = tree.rotation[p], f01 = tree.rotation[p + 1], f02 = tree.rotation[p + 2];
            double f10 = tree.rotation[p + 3], f11 = tree.rotation[p + 4], f12 = tree.rotation[p + 5];
            double f20 = tree.rotation[p + 6], f21 = tree.rotation[p + 7], f22 = tree.rotation[p + 8];
            int u = 3 * up;
            double px = tree.position[u];
            double py = tree.position[u + 1];
            double pz = tree.position[u + 2];
            tree.position[o] = px + f00 * tx + f01 * ty + f02 * tz;
            tree.position[o + 1] = py + f10 * tx + f11 * ty + f12 * tz;
            tree.position[o + 2] = pz + f20 * tx + f21 * ty + f22 * tz;
            if (tree.translationOnly[j]) {
                a00 = f00; a01 = f01; a02 = f02; a10 = f10; a11 = f11; a12 = f12; a20 = f20; a21 = f21; a22 = f22;
            } else {
                int q = 9 * j;
                double[] origin = tree.originRotation;
                double o00 = origin[q], o01 = origin[q + 1], o02 = origin[q + 2];
                double o10 = origin[q + 3], o11 = origin[q + 4], o12 = origin[q + 5];
                double o20 = origin[q + 6], o21 = origin[q + 7], o22 = origin[q + 8];
                a00 = f00 * o00 + f01 * o10 + f02 * o20;
                a01 = f00 * o01 + f01 * o11 + f02 * o21;
                a02 = f00 * o02 + f01 * o12 + f02 * o22;
                a10 = f10 * o00 + f11 * o10 + f12 * o20;
                a11 = f10 * o01 + f11 * o11 + f12 * o21;
                a12 = f10 * o02 + f11 * o12 + f12 * o22;
                a20 = f20 * o00 + f21 * o10 + f22 * o20;
                a21 = f20 * o01 + f21 * o11 + f22 * o21;
                a22 = f20 * o02 + f21 * o12 + f22 * o22;
            }
        }
        double ax = tree.axis[o];
        double ay = tree.axis[o + 1];
        double az = tree.axis[o + 2];
        // The axis in the world; a rotation about it leaves it where it is.
        double wx = a00 * ax + a01 * ay + a02 * az;
        double wy = a10 * ax + a11 * ay + a12 * az;
        double wz = a20 * ax + a21 * ay + a22 * az;
        tree.worldAxis[o] = wx;
        tree.worldAxis[o + 1] = wy;
        tree.worldAxis[o + 2] = wz;
        if (tree.type[j] == PRISMATIC) {
            double q = tree.value[j];
            tree.position[o] += wx * q;
            tree.position[o + 1] += wy * q;
            tree.position[o + 2] += wz * q;
            tree.rotation[r] = a00; tree.rotation[r + 1] = a01; tree.rotation[r + 2] = a02;
            tree.rotation[r + 3] = a10; tree.rotation[r + 4] = a11; tree.rotation[r + 5] = a12;
            tree.rotation[r + 6] = a20; tree.rotation[r + 7] = a21; tree.rotation[r + 8] = a22;
            return;
        }
        double q = tree.value[j];
        long bits = Double.doubleToRawLongBits(q);
        if (tree.trigonometryOf[j] != bits) {
            tree.trigonometry.compute(q);
            tree.sine[j] = tree.trigonometry.sine();
            tree.cosine[j] = tree.trigonometry.cosine();
            tree.trigonometryOf[j] = bits;
        }
        double c = tree.cosine[j];
        double s = tree.sine[j];
        int kind = tree.axisKind[j];
        if (kind != 0) {
            // R = A · Rot(axis, q) about a coordinate axis: the axis's column stays, the other two turn.
            if (kind < 0) {
                s = -s;
                kind = -kind;
            }
            if (kind == 3) {
                tree.rotation[r] = c * a00 + s * a01;
                tree.rotation[r + 1] = c * a01 - s * a00;
                tree.rotation[r + 2] = a02;
                tree.rotation[r + 3] = c * a10 + s * a11;
                tree.rotation[r + 4] = c * a11 - s * a10;
                tree.rotation[r + 5] = a12;
                tree.rotation[r + 6] = c * a20 + s * a21;
                tree.rotation[r + 7] = c * a21 - s * a20;
                tree.rotation[r + 8] = a22;
            } else if (kind == 2) {
                tree.rotation[r] = c * a00 - s * a02;
                tree.rotation[r + 1] = a01;
                tree.rotation[r + 2] = c * a02 + s * a00;
                tree.rotation[r + 3] = c * a10 - s * a12;
                tree.rotation[r + 4] = a11;
                tree.rotation[r + 5] = c * a12 + s * a10;
                tree.rotation[r + 6] = c * a20 - s * a22;
                tree.rotation[r + 7] = a21;
                tree.rotation[r + 8] = c * a22 + s * a20;
            } else {
                tree.rotation[r] = a00;
                tree.rotation[r + 1] = c * a01 + s * a02;
                tree.rotation[r + 2] = c * a02 - s * a01;
                tree.rotation[r + 3] = a10;
                tree.rotation[r + 4] = c * a11 + s * a12;
                tree.rotation[r + 5] = c * a12 - s * a11;
                tree.rotation[r + 6] = a20;
                tree.rotation[r + 7] = c * a21 + s * a22;
                tree.rotation[r + 8] = c * a22 - s * a21;
            }
            return;
        }
        double t = 1 - c;
        // Rodrigues' rotation about the unit axis, row-major.
        double l00 = t * ax * ax + c;
        double l01 = t * ax * ay - s * az;
        double l02 = t * ax * az + s * ay;
        double l10 = t * ax * ay + s * az;
        double l11 = t * ay * ay + c;
        double l12 = t * ay * az - s * ax;
        double l20 = t * ax * az - s * ay;
        double l21 = t * ay * az + s * ax;
        double l22 = t * az * az + c;
        tree.rotation[r] = a00 * l00 + a01 * l10 + a02 * l20;
        tree.rotation[r + 1] = a00 * l01 + a01 * l11 + a02 * l21;
        tree.rotation[r + 2] = a00 * l02 + a01 * l12 + a02 * l22;
        tree.rotation[r + 3] = a10 * l00 + a11 * l10 + a12 * l20;
        tree.rotation[r + 4] = a10 * l01 + a11 * l11 + a12 * l21;
        tree.rotation[r + 5] = a10 * l02 + a11 * l12 + a12 * l22;
        tree.rotation[r + 6] = a20 * l00 + a21 * l10 + a22 * l20;
        tree.rotation[r + 7] = a20 * l01 + a21 * l11 + a22 * l21;
        tree.rotation[r + 8] = a20 * l02 + a21 * l12 + a22 * l22;
    }

    /** The frames of ball {@code first}'s three joints (see {@link KinematicTree#BALL}). */
    static void ballFrame(KinematicTree tree, int first) {
        int up = tree.parent[first];
        int o = 3 * first;
        double[] a = tree.ballFrameBefore;
        double tx = tree.originTranslation[o];
        double ty = tree.originTranslation[o + 1];
        double tz = tree.originTranslation[o + 2];
        int q = 9 * first;
        if (up < 0) {
            System.arraycopy(tree.originRotation, q, a, 0, 9);
            tree.position[o] = tx;
            tree.position[o + 1] = ty;
            tree.position[o + 2] = tz;
        } else {
            int p = 9 * up;
            int u = 3 * up;
            for (int row = 0; row < 3; row++) {
                tree.position[o + row] = tree.position[u + row] + tree.rotation[p + 3 * row] * tx
                        + tree.rotation[p + 3 * row + 1] * ty
                        + tree.rotation[p + 3 * row + 2] * tz;
                for (int column = 0; column < 3; column++) {
                    a[3 * row + column] = tree.rotation[p + 3 * row] * tree.originRotation[q + column]
                            + tree.rotation[p + 3 * row + 1] * tree.originRotation[q + 3 + column]
                            + tree.rotation[p + 3 * row + 2] * tree.originRotation[q + 6 + column];
                }
            }
        }
        double rx = tree.value[first];
        double ry = tree.value[first + 1];
        double rz = tree.value[first + 2];
        BallRotation.matrixAndJacobian(rx, ry, rz, tree.ballRotation, tree.ballJacobian);
        for (int k = 0; k < 3; k++) {
            int slot = first + k;
            System.arraycopy(tree.position, o, tree.position, 3 * slot, 3);
            System.arraycopy(a, 0, tree.rotation, 9 * slot, 9);
            for (int row = 0; row < 3; row++) {
                tree.worldAxis[3 * slot + row] = a[3 * row] * tree.ballJacobian[k] + a[3 * row + 1]
                        * tree.ballJacobian[3 + k]
                        + a[3 * row + 2] * tree.ballJacobian[6 + k];
            }
        }
        int last = 9 * (first + 2);
        for (int row = 0; row < 3; row++) {
            for (int column = 0; column < 3; column++) {
                tree.rotation[last + 3 * row + column] = a[3 * row] * tree.ballRotation[column]
                        + a[3 * row + 1] * tree.ballRotation[3 + column]
                                + a[3 * row + 2] * tree.ballRotation[6 + column];
            }
        }
    }

    /** E_k = F_joint · T_k. */
    static void computeEffector(KinematicTree tree, int k) {
        int e = 3 * k;
        int j = tree.effectorJoint(k);
        int r = 9 * j;
        int p = 3 * j;
        double[] f = tree.rotation;
        double tx = tree.tipTranslation[e];
        double ty = tree.tipTranslation[e + 1];
        double tz = tree.tipTranslation[e + 2];
        tree.effectorPosition[e] = tree.position[p] + f[r] * tx + f[r + 1] * ty + f[r + 2] * tz;
        tree.effectorPosition[e + 1] = tree.position[p + 1] + f[r + 3] * tx + f[r + 4] * ty + f[r + 5] * tz;
        tree.effectorPosition[e + 2] = tree.position[p + 2] + f[r + 6] * tx + f[r + 7] * ty + f[r + 8] * tz;
        int out = 9 * k;
        if (tree.tipTranslationOnly[k]) {
            System.arraycopy(f, r, tree.effectorRotation, out, 9);
            return;
        }
        for (int row = 0; row < 3; row++) {
            for (int column = 0; column < 3; column++) {
                tree.effectorRotation[out + 3 * row + column] = f[r + 3 * row] * tree.tipRotation[out + column]
                        + f[r + 3 * row + 1] * tree.tipRotation[out + 3 + column]
                        + f[r + 3 * row + 2] * tree.tipRotation[out + 6 + column];
            }
        }
    }

    /**
     * Every ball's world axes ({@code A · J_l(r)}, see {@link KinematicTree#BALL}) from its frame before its rotation
     * and its
     * values.
     */
    static void computeBallAxes(KinematicTree tree) {
        tree.ballAxesStale = false;
        for (int first = 0; first < tree.size; first++) {
            if (tree.type[first] == BALL) {
                BallRotation.matrixAndJacobian(tree.value[first], tree.value[first + 1], tree.value[first + 2],
                        tree.ballRotation,
                        tree.ballJacobian);
                int b = 9 * first;
                for (int k = 0; k < 3; k++) {
                    int slot = first + k;
                    for (int row = 0; row < 3; row++) {
                        tree.worldAxis[3 * slot + row] = tree.rotation[b + 3 * row] * tree.ballJacobian[k]
                                + tree.rotation[b + 3 * row + 1] * tree.ballJacobian[3 + k]
                                + tree.rotation[b + 3 * row + 2] * tree.ballJacobian[6 + k];
                    }
                }
            }
        }
    }
}
