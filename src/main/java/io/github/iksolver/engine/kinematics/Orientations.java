package io.github.iksolver.engine.kinematics;

import io.github.iksolver.math.Quaternion;

/** Rotation matrices, quaternions and the rotation vector between two orientations, in doubles. */
public final class Orientations {
    private Orientations() {
    }

    /** The unit quaternion of the end effector's world orientation. */
    public static Quaternion effector(KinematicTree chain) {
        return effector(chain, 0);
    }

    /** The orientation of end effector {@code effector}, after an update. */
    public static Quaternion effector(KinematicTree chain, int effector) {
        double[] q = new double[4];
        int e = effector;
        quaternion(chain.effectorRotation(e, 0, 0), chain.effectorRotation(e, 0, 1), chain.effectorRotation(e, 0, 2),
                chain.effectorRotation(e, 1, 0), chain.effectorRotation(e, 1, 1), chain.effectorRotation(e, 1, 2),
                chain.effectorRotation(e, 2, 0), chain.effectorRotation(e, 2, 1), chain.effectorRotation(e, 2, 2), q);
        return unit(q);
    }

    /**
     * The orientation of end effector {@code effector}, after an update, in double: the unit
     * quaternion {@code (w, x, y, z)}, {@code w} not negative, into {@code out}. Allocates nothing.
     */
    public static void effector(KinematicTree chain, int effector, double[] out) {
        int e = effector;
        quaternion(chain.effectorRotation(e, 0, 0), chain.effectorRotation(e, 0, 1), chain.effectorRotation(e, 0, 2),
                chain.effectorRotation(e, 1, 0), chain.effectorRotation(e, 1, 1), chain.effectorRotation(e, 1, 2),
                chain.effectorRotation(e, 2, 0), chain.effectorRotation(e, 2, 1), chain.effectorRotation(e, 2, 2), out);
        double scale = (out[0] < 0 ? -1 : 1) / Math.sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]
                + out[3] * out[3]);
        for (int i = 0; i < 4; i++) {
            out[i] *= scale;
        }
    }

    /** The unit quaternion of the world orientation of joint {@code joint}'s child link. */
    public static Quaternion link(KinematicTree chain, int joint) {
        double[] q = new double[4];
        quaternion(chain.rotation(joint, 0, 0), chain.rotation(joint, 0, 1), chain.rotation(joint, 0, 2),
                chain.rotation(joint, 1, 0), chain.rotation(joint, 1, 1), chain.rotation(joint, 1, 2),
                chain.rotation(joint, 2, 0), chain.rotation(joint, 2, 1), chain.rotation(joint, 2, 2), q);
        return unit(q);
    }

    private static Quaternion unit(double[] q) {
        return new Quaternion((float) q[0], (float) q[1], (float) q[2], (float) q[3]).normalize();
    }

    /** Shepperd's method: the quaternion {@code (w, x, y, z)} of a rotation matrix, stable for every angle. */
    static void quaternion(double m00, double m01, double m02, double m10, double m11, double m12,
                           double m20, double m21, double m22, double[] out) {
        double trace = m00 + m11 + m22;
        if (trace > 0) {
            double s = 2 * Math.sqrt(trace + 1);
            out[0] = s / 4;
            out[1] = (m21 - m12) / s;
            out[2] = (m02 - m20) / s;
            out[3] = (m10 - m01) / s;
        } else if (m00 > m11 && m00 > m22) {
            double s = 2 * Math.sqrt(1 + m00 - m11 - m22);
            out[0] = (m21 - m12) / s;
            out[1] = s / 4;
            out[2] = (m01 + m10) / s;
            out[3] = (m02 + m20) / s;
        } else if (m11 > m22) {
            double s = 2 * Math.sqrt(1 + m11 - m00 - m22);
            out[0] = (m02 - m20) / s;
            out[1] = (m01 + m10) / s;
            out[2] = s / 4;
            out[3] = (m12 + m21) / s;
        } else {
            double s = 2 * Math.sqrt(1 + m22 - m00 - m11);
            out[0] = (m10 - m01) / s;
            out[1] = (m02 + m20) / s;
            out[2] = (m12 + m21) / s;
            out[3] = s / 4;
        }
    }

    public static Quaternion checked(String name, Quaternion orientation) {
        Validation.notNull(name, orientation);
        if (orientation.norm() == 0) {
            throw new IllegalArgumentException(name + " must not be the zero quaternion, was " + orientation);
        }
        return orientation.normalize();
    }

    /**
     * Writes the rotation vector of {@code target · effectorᵀ} (the world-frame rotation that turns
     * the effector's orientation into the target's) into {@code out[offset..offset + 2]}, scaled by
     * {@code scale}, for end effector {@code effector}; returns its angle, in {@code [0, π]}. {@code q}
     * is scratch for four values.
     */
    public static double error(double[] target, KinematicTree chain, int effector, double[] out, int offset,
            double scale,
                        double[] q) {
        // m = target · effectorᵀ
        double m00 = 0, m01 = 0, m02 = 0, m10 = 0, m11 = 0, m12 = 0, m20 = 0, m21 = 0, m22 = 0;
        for (int k = 0; k < 3; k++) {
            double e0 = chain.effectorRotation(effector, 0, k);
            double e1 = chain.effectorRotation(effector, 1, k);
            double e2 = chain.effectorRotation(effector, 2, k);
            m00 += target[k] * e0;
            m01 += target[k] * e1;
            m02 += target[k] * e2;
            m10 += target[3 + k] * e0;
            m11 += target[3 + k] * e1;
            m12 += target[3 + k] * e2;
            m20 += target[6 + k] * e0;
            m21 += target[6 + k] * e1;
            m22 += target[6 + k] * e2;
        }
        // The quaternion of m, then its rotation vector.
        quaternion(m00, m01, m02, m10, m11, m12, m20, m21, m22, q);
        return BallRotation.fromQuaternion(q[0], q[1], q[2], q[3], out, offset, scale);
    }
}
