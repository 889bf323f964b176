package io.github.iksolver.ik;

import io.github.iksolver.math.Quaternion;

/** Rotation-matrix to quaternion conversion for the engine's frames. */
final class Rotations {
    private Rotations() {
    }

    /** The unit quaternion of bone {@code joint}'s world orientation (Shepperd's method, stable for every angle). */
    static Quaternion toQuaternion(KinematicChain chain, int joint) {
        double m00 = chain.rotation(joint, 0, 0);
        double m11 = chain.rotation(joint, 1, 1);
        double m22 = chain.rotation(joint, 2, 2);
        double trace = m00 + m11 + m22;
        double w;
        double x;
        double y;
        double z;
        if (trace > 0) {
            double s = 2 * Math.sqrt(trace + 1);
            w = s / 4;
            x = (chain.rotation(joint, 2, 1) - chain.rotation(joint, 1, 2)) / s;
            y = (chain.rotation(joint, 0, 2) - chain.rotation(joint, 2, 0)) / s;
            z = (chain.rotation(joint, 1, 0) - chain.rotation(joint, 0, 1)) / s;
        } else if (m00 > m11 && m00 > m22) {
            double s = 2 * Math.sqrt(1 + m00 - m11 - m22);
            w = (chain.rotation(joint, 2, 1) - chain.rotation(joint, 1, 2)) / s;
            x = s / 4;
            y = (chain.rotation(joint, 0, 1) + chain.rotation(joint, 1, 0)) / s;
            z = (chain.rotation(joint, 0, 2) + chain.rotation(joint, 2, 0)) / s;
        } else if (m11 > m22) {
            double s = 2 * Math.sqrt(1 + m11 - m00 - m22);
            w = (chain.rotation(joint, 0, 2) - chain.rotation(joint, 2, 0)) / s;
            x = (chain.rotation(joint, 0, 1) + chain.rotation(joint, 1, 0)) / s;
            y = s / 4;
            z = (chain.rotation(joint, 1, 2) + chain.rotation(joint, 2, 1)) / s;
        } else {
            double s = 2 * Math.sqrt(1 + m22 - m00 - m11);
            w = (chain.rotation(joint, 1, 0) - chain.rotation(joint, 0, 1)) / s;
            x = (chain.rotation(joint, 0, 2) + chain.rotation(joint, 2, 0)) / s;
            y = (chain.rotation(joint, 1, 2) + chain.rotation(joint, 2, 1)) / s;
            z = s / 4;
        }
        return new Quaternion((float) w, (float) x, (float) y, (float) z).normalize();
    }
}
