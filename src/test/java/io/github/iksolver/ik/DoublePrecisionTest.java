package io.github.iksolver.ik;

import io.github.iksolver.math.Matrix;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Robot poses in double precision: goals made from doubles, forward kinematics into doubles, and
 * quaternions from roll-pitch-yaw and from rotation matrices, checked against matrices multiplied
 * out here and against the float forms they refine.
 */
class DoublePrecisionTest {
    private static double[] rotationX(double a) {
        return new double[] {1, 0, 0, 0, Math.cos(a), -Math.sin(a), 0, Math.sin(a), Math.cos(a)};
    }

    private static double[] rotationY(double a) {
        return new double[] {Math.cos(a), 0, Math.sin(a), 0, 1, 0, -Math.sin(a), 0, Math.cos(a)};
    }

    private static double[] rotationZ(double a) {
        return new double[] {Math.cos(a), -Math.sin(a), 0, Math.sin(a), Math.cos(a), 0, 0, 0, 1};
    }

    private static double[] times(double[] a, double[] b) {
        Matrix product = Matrix.ofRowMajor(3, 3, a).multiply(Matrix.ofRowMajor(3, 3, b));
        double[] out = new double[9];
        for (int i = 0; i < 9; i++) {
            out[i] = product.get(i / 3, i % 3);
        }
        return out;
    }

    @Test
    void rollPitchYawTurnsAboutXThenYThenZ() {
        Random random = new Random(3);
        for (int trial = 0; trial < 200; trial++) {
            double roll = (random.nextDouble() * 2 - 1) * Math.PI;
            double pitch = (random.nextDouble() * 2 - 1) * Math.PI / 2;
            double yaw = (random.nextDouble() * 2 - 1) * Math.PI;
            double[] expected = times(rotationZ(yaw), times(rotationY(pitch), rotationX(roll)));
            assertArrayEquals(expected, Quaternion.fromRollPitchYaw(roll, pitch, yaw).toRotationMatrix(), 1e-6,
                    "trial " + trial);
        }
        assertThrows(IllegalArgumentException.class, () -> Quaternion.fromRollPitchYaw(Double.NaN, 0, 0));
    }

    @Test
    void aRotationMatrixGivesBackItsQuaternion() {
        Random random = new Random(5);
        for (int trial = 0; trial < 500; trial++) {
            double[] q = {random.nextGaussian(), random.nextGaussian(), random.nextGaussian(), random.nextGaussian()};
            double[] m = Quaternion.rotationMatrix(q[0], q[1], q[2], q[3]);
            double[] back = Quaternion.componentsOf(m);
            double length = Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            double sign = q[0] < 0 ? -1 : 1;
            for (int i = 0; i < 4; i++) {
                assertEquals(sign * q[i] / length, back[i], 1e-12, "trial " + trial + ", component " + i);
            }
            Quaternion rounded = Quaternion.fromRotationMatrix(Matrix.ofRowMajor(3, 3, m));
            assertEquals((float) back[0], rounded.getW(), 1e-7);
            assertEquals((float) back[3], rounded.getZ(), 1e-7);
        }
    }

    @Test
    void aMatrixThatIsNotARotationIsRefused() {
        double[] reflection = {1, 0, 0, 0, 1, 0, 0, 0, -1};
        double[] stretched = {1.01, 0, 0, 0, 1, 0, 0, 0, 1};
        IllegalArgumentException refused = assertThrows(IllegalArgumentException.class,
                () -> Quaternion.componentsOf(reflection));
        assertTrue(refused.getMessage().contains("determinant"), refused.getMessage());
        refused = assertThrows(IllegalArgumentException.class, () -> Goal.pose(0, 0, 0, stretched));
        assertTrue(refused.getMessage().contains("orthonormal"), refused.getMessage());
        assertThrows(IllegalArgumentException.class, () -> Goal.pose(0, 0, 0, new double[8]));
        assertThrows(IllegalArgumentException.class, () -> Goal.pose(0, 0, 0, 0, 0, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> Goal.position(1, Double.POSITIVE_INFINITY, 0));
        assertThrows(IllegalArgumentException.class, () -> Goal.position(1e39, 0, 0));
    }

    @Test
    void forwardKinematicsInDoubleIsWhatTheFloatFormRounds() {
        IkSolver solver = Robots.ur5().newSolver();
        Random random = new Random(7);
        double[] position = new double[3];
        double[] quaternion = new double[4];
        for (int trial = 0; trial < 100; trial++) {
            double[] values = Robots.randomValues(random, solver);
            solver.getEndEffectorPosition(values, 0, position);
            solver.getEndEffectorOrientation(values, 0, quaternion);
            assertEquals(solver.getEndEffectorPos(values, 0).getX(), (float) position[0]);
            assertEquals(solver.getEndEffectorPos(values, 0).getZ(), (float) position[2]);
            Quaternion rounded = solver.getEndEffectorOrientation(values, 0);
            double sign = Math.signum(rounded.getW() * quaternion[0] + rounded.getX() * quaternion[1]
                    + rounded.getY() * quaternion[2] + rounded.getZ() * quaternion[3]);
            assertEquals(rounded.getW(), sign * quaternion[0], 1e-6);
            assertEquals(rounded.getY(), sign * quaternion[2], 1e-6);
        }
        assertThrows(IllegalArgumentException.class, () -> solver.getEndEffectorPosition(new double[6], 0,
                new double[2]));
    }

    @Test
    void aGoalInDoubleIsMetBeyondWhatAFloatCanSay() {
        IkSolver solver = Robots.ur5().newSolver();
        Random random = new Random(11);
        double[] position = new double[3];
        double[] quaternion = new double[4];
        double[] out = new double[solver.getNumJoints()];
        int roundedAway = 0;
        for (int trial = 0; trial < 50; trial++) {
            double[] values = Robots.randomValues(random, solver);
            solver.getEndEffectorPosition(values, 0, position);
            solver.getEndEffectorOrientation(values, 0, quaternion);
            Goal exact = Goal.pose(position[0], position[1], position[2], quaternion[0], quaternion[1], quaternion[2],
                    quaternion[3]).withTolerances(1e-10, 1e-9);
            assertEquals(IkSolver.Status.SOLVED, solver.solve(Robots.zerosWithinLimits(solver), exact, out),
                    "trial " + trial);
            assertTrue(solver.getPositionError(out, exact) <= 1e-10, "trial " + trial);
            // The same pose through floats is off by the rounding: the double goal is the one met.
            Goal rounded = Goal.pose(solver.getEndEffectorPos(values, 0), solver.getEndEffectorOrientation(values, 0));
            if (solver.getPositionError(values, rounded) > 1e-9) {
                roundedAway++;
            }
            // And a matrix goal is the quaternion goal.
            double[] matrix = Quaternion.rotationMatrix(quaternion[0], quaternion[1], quaternion[2], quaternion[3]);
            Goal byMatrix = Goal.pose(position[0], position[1], position[2], matrix);
            assertEquals(solver.getOrientationError(out, exact), solver.getOrientationError(out, byMatrix), 1e-12);
        }
        // A float target lies ~1e-8 from the pose it was made from (float rounding at about 1 m).
        assertTrue(roundedAway >= 40, "float goals rounded away from their pose: " + roundedAway + " of 50");
    }
}
