package io.github.iksolver.ik;

import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Each end effector's errors, after a solve of a tree and measured at any configuration: the
 * distance and the angle from its own goal, as forward kinematics and quaternion algebra done
 * here say, whatever the other effectors' goals are.
 */
class EffectorErrorsTest {
    private IkSolver solver;
    private double[] goalPosition;
    private double[] goalOrientation;
    private final double[] far = {10, 10, 10};
    private Goal[] goals;
    private double[] out;

    @BeforeEach
    void solveTwoArmsOneOfThemOutOfReach() {
        solver = Robots.twoArms().newSolver();
        double[] values = Robots.randomValues(new Random(18), solver);
        goalPosition = new double[3];
        goalOrientation = new double[4];
        solver.getEndEffectorPosition(values, 0, goalPosition);
        solver.getEndEffectorOrientation(values, 0, goalOrientation);
        goals = new Goal[] {
            Goal.pose(goalPosition[0], goalPosition[1], goalPosition[2], goalOrientation[0], goalOrientation[1],
                    goalOrientation[2], goalOrientation[3]),
            Goal.position(far[0], far[1], far[2]),
        };
        out = new double[values.length];
        assertEquals(IkSolver.Status.BEST_EFFORT, solver.solve(Robots.zerosWithinLimits(solver), goals, out));
    }

    @Test
    void afterASolveEachEffectorsErrorsAreItsOwnDistanceAndAngle() {
        double near = distance(out, 0, goalPosition);
        double away = distance(out, 1, far);
        assertEquals(near, solver.getPositionError(0), 1e-12);
        assertEquals(away, solver.getPositionError(1), 1e-9 * away);
        assertTrue(away > 5, "the far arm is metres from its goal: " + away);
        assertEquals(Math.max(near, away), solver.getPositionError(), 1e-9 * away, "the largest of them");
        assertEquals(angle(out, 0, goalOrientation), solver.getOrientationError(0), 1e-9);
        assertEquals(0, solver.getOrientationError(1), 0, "a position goal has no orientation error");
        assertFalse(solver.isReached(1));
    }

    @Test
    void anEffectorWithoutAGoalHasNoError() {
        solver.solve(Robots.zerosWithinLimits(solver), new Goal[] {null, goals[1]}, out);
        assertEquals(0, solver.getPositionError(0), 0);
        assertEquals(0, solver.getOrientationError(0), 0);
        assertFalse(solver.isReached(0));
        assertEquals(distance(out, 1, far), solver.getPositionError(1), 1e-9 * far[0]);
    }

    @Test
    void measuringForAnEffectorMeasuresThatEffectorAndLeavesTheReportAsItWas() {
        double[] reported = {solver.getPositionError(0), solver.getPositionError(1), solver.getOrientationError(0)};
        boolean reached = solver.isReached(0);
        double[] values = Robots.randomValues(new Random(5), solver);
        double ofFirst = distance(values, 0, goalPosition);
        double ofSecond = distance(values, 1, goalPosition);
        assertTrue(Math.abs(ofFirst - ofSecond) > 1e-3, "the two effectors lie apart: " + ofFirst + ", " + ofSecond);
        assertEquals(ofSecond, solver.getPositionError(values, 1, goals[0]), 1e-12);
        assertEquals(ofFirst, solver.getPositionError(values, 0, goals[0]), 1e-12);
        assertEquals(ofFirst, solver.getPositionError(values, goals[0]), 1e-12, "the one-goal form: the first");
        assertEquals(angle(values, 1, goalOrientation), solver.getOrientationError(values, 1, goals[0]), 1e-9);
        assertEquals(angle(values, 0, goalOrientation), solver.getOrientationError(values, goals[0]), 1e-9);
        assertEquals(reported[0], solver.getPositionError(0), 0);
        assertEquals(reported[1], solver.getPositionError(1), 0);
        assertEquals(reported[2], solver.getOrientationError(0), 0);
        assertEquals(reached, solver.isReached(0));
    }

    @Test
    void anEffectorOutOfRangeIsRefusedByNameAndValue() {
        double reported = solver.getPositionError(1);
        double[] values = Robots.zerosWithinLimits(solver);
        for (int bad : new int[] {-1, 2}) {
            String[] messages = {
                assertThrows(IndexOutOfBoundsException.class, () -> solver.getPositionError(bad)).getMessage(),
                assertThrows(IndexOutOfBoundsException.class, () -> solver.getOrientationError(bad)).getMessage(),
                assertThrows(IndexOutOfBoundsException.class,
                        () -> solver.getPositionError(values, bad, goals[0])).getMessage(),
                assertThrows(IndexOutOfBoundsException.class,
                        () -> solver.getOrientationError(values, bad, goals[0])).getMessage(),
            };
            for (String message : messages) {
                assertTrue(message.contains("effector") && message.contains(String.valueOf(bad)), message);
            }
        }
        assertEquals(reported, solver.getPositionError(1), 0);
    }

    private double distance(double[] values, int effector, double[] target) {
        double[] p = new double[3];
        solver.getEndEffectorPosition(values, effector, p);
        return Math.sqrt((p[0] - target[0]) * (p[0] - target[0]) + (p[1] - target[1]) * (p[1] - target[1])
                + (p[2] - target[2]) * (p[2] - target[2]));
    }

    /** The rotation angle of {@code conj(goal) ⊗ actual}, from its vector part and scalar (well conditioned near 0). */
    private double angle(double[] values, int effector, double[] goal) {
        double[] q = new double[4];
        solver.getEndEffectorOrientation(values, effector, q);
        double w = goal[0] * q[0] + goal[1] * q[1] + goal[2] * q[2] + goal[3] * q[3];
        // goal's scalar times q's vector, less q's scalar times goal's vector, less goal's vector × q's.
        double x = goal[0] * q[1] - q[0] * goal[1] - (goal[2] * q[3] - goal[3] * q[2]);
        double y = goal[0] * q[2] - q[0] * goal[2] - (goal[3] * q[1] - goal[1] * q[3]);
        double z = goal[0] * q[3] - q[0] * goal[3] - (goal[1] * q[2] - goal[2] * q[1]);
        return 2 * Math.atan2(Math.sqrt(x * x + y * y + z * z), Math.abs(w));
    }
}
