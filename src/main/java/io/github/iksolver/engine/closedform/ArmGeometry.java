package io.github.iksolver.engine.closedform;

import io.github.iksolver.engine.kinematics.KinematicTree;

import static io.github.iksolver.engine.closedform.Subproblems.dot;

/**
 * A chain of six revolute joints at zero, as the closed forms read it: each joint's axis and a
 * point on it, the effector's position and rotation, in the world frame; and the tests of
 * "parallel" and "meet" that sort it into a family.
 */
final class ArmGeometry {
    /** How far from parallel (the sine of the angle) two axes may be and count as parallel. */
    static final double PARALLEL = 1e-9;
    /** How far apart, as a share of the reach, axes may pass and count as meeting. */
    static final double MEET = 1e-9;

    final double[][] axes = new double[6][3];
    final double[][] points = new double[6][3];
    final double[] effector = new double[3];
    /** The effector's rotation at zero, row-major. */
    final double[] rest = new double[9];
    /** The reach, at least 1: what "meet" is measured against. */
    final double scale;

    private ArmGeometry(double scale) {
        this.scale = scale;
    }

    /** @return the geometry of a chain of six revolute joints in a row with one effector, or null for another */
    static ArmGeometry of(KinematicTree chain) {
        if (chain.size() != 6 || !chain.isSerial() || chain.effectorCount() != 1 || chain.hasFollowers()) {
            return null;
        }
        for (int j = 0; j < 6; j++) {
            if (chain.type(j) != KinematicTree.REVOLUTE && chain.type(j) != KinematicTree.CONTINUOUS) {
                return null;
            }
        }
        KinematicTree zero = chain.copy();
        zero.setValues(new double[6]);
        zero.update();
        ArmGeometry geometry = new ArmGeometry(Math.max(1, chain.reach()));
        for (int j = 0; j < 6; j++) {
            for (int c = 0; c < 3; c++) {
                geometry.axes[j][c] = zero.worldAxis(j, c);
                geometry.points[j][c] = zero.position(j, c);
            }
        }
        for (int r = 0; r < 3; r++) {
            geometry.effector[r] = zero.effector(0, r);
        }
        zero.copyEffectorRotation(0, geometry.rest, 0);
        return geometry;
    }

    /** @return the sine of the angle between axes {@code i} and {@code j} */
    double sine(int i, int j) {
        double[] a = axes[i];
        double[] b = axes[j];
        double x = a[1] * b[2] - a[2] * b[1];
        double y = a[2] * b[0] - a[0] * b[2];
        double z = a[0] * b[1] - a[1] * b[0];
        return Math.sqrt(x * x + y * y + z * z);
    }

    boolean parallel(int i, int j) {
        return sine(i, j) <= PARALLEL;
    }

    /** @return the point where axes {@code i} and {@code j} (not parallel) pass nearest, on axis {@code i} */
    double[] nearest(int i, int j) {
        double[] pa = points[i];
        double[] da = axes[i];
        double[] r = minus(pa, points[j]);
        double b = dot(da, axes[j]);
        double t = (b * dot(axes[j], r) - dot(da, r)) / (1 - b * b);
        return new double[] {pa[0] + t * da[0], pa[1] + t * da[1], pa[2] + t * da[2]};
    }

    /** @return how far apart axes {@code i} and {@code j} (not parallel) pass, as a share of {@link #scale} */
    double gap(int i, int j) {
        double[] a = axes[i];
        double[] b = axes[j];
        double[] normal = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
        return Math.abs(dot(minus(points[i], points[j]), normal)) / Math.sqrt(dot(normal, normal)) / scale;
    }

    /** @return how far {@code point} lies from axis {@code i}, as a share of {@link #scale} */
    double distanceFromAxis(int i, double[] point) {
        double[] r = minus(point, points[i]);
        double along = dot(r, axes[i]);
        return Math.sqrt(Math.max(0, dot(r, r) - along * along)) / scale;
    }

    static double[] minus(double[] a, double[] b) {
        return new double[] {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    }
}
