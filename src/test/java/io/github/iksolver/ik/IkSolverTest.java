package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Round trips through the engine API: forward kinematics of random configurations, then solve.
 * Correctness, not speed: the time budget is generous so that a busy machine cannot fail these.
 */
class IkSolverTest {
    private static final int TARGETS = 300;

    private static List<Goal> poses(IkSolver solver, long seed, int count, boolean orientation) {
        Random random = new Random(seed);
        List<Goal> goals = new ArrayList<>();
        for (int i = 0; i < count; i++) {
            double[] values = Robots.randomValues(random, solver);
            Point3Df position = solver.getEndEffectorPos(values);
            goals.add(orientation ? Goal.pose(position, solver.getEndEffectorOrientation(values))
                    : Goal.position(position));
        }
        return goals;
    }

    private static void assertRoundTrips(String name, JointSystem robot, boolean orientation) {
        IkSolver solver = Robots.workBounded(robot.newSolver());
        double[] start = Robots.zerosWithinLimits(solver);
        double[] out = new double[start.length];
        int solved = 0;
        for (Goal goal : poses(solver, 42, TARGETS, orientation)) {
            IkSolver.Status status = solver.solve(start, goal, out);
            assertTrue(Robots.withinLimits(solver, out), name + ": limits");
            robot.setJointValues(out);
            boolean positionMet = robot.getEndEffectorPos().distance(goal.getPosition()) < 1e-4;
            boolean orientationMet = !orientation
                    || Robots.angleBetween(goal.getOrientation(), robot.getEndEffectorOrientation()) < 1e-3;
            if (status == IkSolver.Status.SOLVED) {
                assertTrue(positionMet && orientationMet, name + ": SOLVED means within the thresholds");
                solved++;
            }
        }
        assertTrue(solved >= TARGETS * 0.995, name + ": solved " + solved + " of " + TARGETS);
    }

    @Test
    void fullPosesOnTheShippedRobots() {
        assertRoundTrips("UR5", Robots.ur5(), true);
        assertRoundTrips("Panda", Robots.panda(), true);
        assertRoundTrips("iiwa 14", Robots.iiwa14(), true);
    }

    @Test
    void positionsOnTheShippedRobotsAndTheSnake() {
        assertRoundTrips("UR5", Robots.ur5(), false);
        assertRoundTrips("Panda", Robots.panda(), false);
        assertRoundTrips("iiwa 14", Robots.iiwa14(), false);
        assertRoundTrips("snake", Robots.snake(), false);
    }

    @Test
    void aSeedGivesTheSameAnswerTwiceAndTwoThreadsMatchOne() throws Exception {
        JointSystem panda = Robots.panda();
        List<Goal> first = poses(Robots.workBounded(panda.newSolver()), 7, 60, true);
        List<Goal> second = poses(Robots.workBounded(panda.newSolver()), 8, 60, true);
        double[][] alone = solveAll(panda, first);
        double[][] aloneSecond = solveAll(panda, second);
        assertArrayEquals(alone, solveAll(panda, first), "the same seed, the same answers");
        ExecutorService pool = Executors.newFixedThreadPool(2);
        try {
            Future<double[][]> a = pool.submit(() -> solveAll(panda, first));
            Future<double[][]> b = pool.submit(() -> solveAll(panda, second));
            assertArrayEquals(alone, a.get());
            assertArrayEquals(aloneSecond, b.get());
        } finally {
            pool.shutdownNow();
        }
    }

    private static double[][] solveAll(JointSystem robot, List<Goal> goals) {
        IkSolver solver = Robots.workBounded(robot.newSolver());
        // Far more time than needed: only an unbudgeted search is reproducible.
        double[] start = Robots.zerosWithinLimits(solver);
        double[][] answers = new double[goals.size()][start.length];
        for (int i = 0; i < goals.size(); i++) {
            solver.solve(start, goals.get(i), answers[i]);
        }
        return answers;
    }

    @Test
    void unreachableTargetsGetTheClosestConfigurationAndSaySo() {
        JointSystem iiwa = Robots.iiwa14();
        IkSolver solver = Robots.workBounded(iiwa.newSolver());
        double[] out = new double[7];
        Point3Df far = new Point3Df(0, 0, 0.1575f + 1.5f * iiwa.getMaxReach());
        IkSolver.Status status = solver.solve(new double[7], Goal.position(far), out);
        assertEquals(IkSolver.Status.BEST_EFFORT, status);
        assertTrue(Robots.withinLimits(solver, out));
        // Straight up is the best there is: 1.306 m from the floor.
        assertEquals(far.getZ() - 1.306, solver.getPositionError(), 1e-3);
        iiwa.setJointValues(out);
        assertEquals(far.getZ() - 1.306, iiwa.getEndEffectorPos().distance(far), 1e-3);
    }

    @Test
    void axisTolerancesCanLeaveARotationFree() {
        JointSystem ur5 = Robots.ur5();
        IkSolver solver = Robots.workBounded(ur5.newSolver());
        double[] values = {0.3, -1.2, 1.4, -0.5, 1.1, 0.7};
        Goal exact = Goal.pose(solver.getEndEffectorPos(values), solver.getEndEffectorOrientation(values));
        Goal freeRoll = exact.withAxisTolerances(1e-5, 1e-5, 1e-5, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY,
                Double.POSITIVE_INFINITY).withTolerances(1e-5, Double.POSITIVE_INFINITY);
        double[] out = new double[6];
        assertEquals(IkSolver.Status.SOLVED, solver.solve(new double[6], exact, out));
        assertTrue(solver.getOrientationError() < Goal.DEFAULT_ANGLE_TOLERANCE);
        assertEquals(IkSolver.Status.SOLVED, solver.solve(new double[6], freeRoll, out));
        assertTrue(solver.getPositionError() < 1e-5);
    }

    @Test
    void extremeGoalsNeverProduceNaN() {
        IkSolver solver = Robots.workBounded(Robots.ur5().newSolver(), 2_000);
        double[] out = new double[6];
        io.github.iksolver.math.Quaternion skewed = new io.github.iksolver.math.Quaternion(3, -1e-30f, 7, 1e30f);
        Goal[] goals = {Goal.position(new Point3Df(1e30f, -1e30f, 1e30f)), Goal.position(Point3Df.ORIGIN),
            Goal.pose(new Point3Df(0, 0, 0.089159f), skewed), Goal.orientation(skewed)};
        for (Goal goal : goals) {
            solver.solve(new double[] {1e6, -1e6, 3, 0, 0, 0}, goal, out);
            for (double value : out) {
                assertTrue(Double.isFinite(value), goal + ": " + java.util.Arrays.toString(out));
            }
            assertTrue(Robots.withinLimits(solver, out));
            assertTrue(Double.isFinite(solver.getPositionError()) && Double.isFinite(solver.getOrientationError()));
        }
    }

    @Test
    void badArgumentsAreRefused() {
        IkSolver solver = Robots.workBounded(Robots.ur5().newSolver());
        Goal goal = Goal.position(new Point3Df(0.3f, 0.2f, 0.4f));
        assertThrows(IllegalArgumentException.class, () -> solver.solve(new double[5], goal, new double[6]));
        assertThrows(IllegalArgumentException.class, () -> solver.solve(new double[6], goal, new double[7]));
        assertThrows(IllegalArgumentException.class, () -> solver.solve(new double[] {0, 0, Double.NaN, 0, 0, 0}, goal,
                new double[6]));
        assertThrows(IllegalArgumentException.class, () -> solver.solve(new double[6], (Goal) null, new double[6]));
        assertThrows(IllegalArgumentException.class, () -> solver.setTimeBudget(Duration.ZERO));
        assertThrows(IllegalArgumentException.class, () -> Goal.pose(Point3Df.ORIGIN,
                new io.github.iksolver.math.Quaternion(0, 0, 0, 0)));
        assertThrows(IllegalArgumentException.class, () -> goal.withTolerances(0, 1));
        assertThrows(IllegalArgumentException.class, () -> goal.withAxisTolerances(1, 1, Double.NaN, 1, 1, 1));
    }

    @Test
    void measuringAConfigurationLeavesTheLastSolvesReportAsItWas() {
        IkSolver solver = Robots.twoArms().newSolver();
        Random random = new Random(3);
        double[] values = Robots.randomValues(random, solver);
        Goal[] goals = new Goal[solver.getNumEffectors()];
        for (int k = 0; k < goals.length; k++) {
            goals[k] = Goal.position(solver.getEndEffectorPos(values, k));
        }
        double[] out = new double[values.length];
        assertEquals(IkSolver.Status.SOLVED, solver.solve(Robots.zerosWithinLimits(solver), goals, out));
        double positionError = solver.getPositionError();
        // Far from the goal, and with a tolerance no solve met: a measuring call sees both.
        Goal strict = Goal.position(new Point3Df(5, 5, 5)).withTolerances(1e-12, 1e-12);
        assertTrue(solver.getPositionError(Robots.zerosWithinLimits(solver), strict) > 1);
        assertTrue(solver.getOrientationError(out, strict) == 0);
        for (int k = 0; k < goals.length; k++) {
            assertTrue(solver.isReached(k), "effector " + k + " is still reported reached");
        }
        assertEquals(positionError, solver.getPositionError(), 0);
    }
}
