package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * A goal out of reach spoils no other: on trees whose branches share no joint (a hand without a
 * wrist, a quadruped's legs, arms on a fixed torso), every goal but the unreachable one is met,
 * whichever goal is pushed away, and the solve costs a few times a reachable one, not the whole
 * work bound.
 */
class UnreachableGoalTest {
    @TempDir
    Path folder;

    private JointSystem forest(Random random, int arms) throws IOException {
        return Robots.forest(folder, random, arms);
    }

    @Test
    void onIndependentBranchesEveryOtherGoalIsMetWhicheverIsOutOfReach() throws IOException {
        Random random = new Random(20261218);
        int solves = 0;
        for (int tree = 0; tree < 8; tree++) {
            IkSolver solver = Robots.workBounded(forest(random, 3 + random.nextInt(3)).newSolver());
            int count = solver.getNumEffectors();
            double[] start = Robots.zerosWithinLimits(solver);
            double[] out = new double[start.length];
            for (int target = 0; target < 4; target++) {
                double[] values = Robots.randomValues(random, solver);
                Goal[] goals = new Goal[count];
                for (int k = 0; k < count; k++) {
                    goals[k] = target % 2 == 0 ? Goal.position(solver.getEndEffectorPos(values, k))
                            : Goal.pose(solver.getEndEffectorPos(values, k), solver.getEndEffectorOrientation(values,
                                    k));
                }
                assertEquals(IkSolver.Status.SOLVED, solver.solve(start, goals, out), "all reachable");
                int reachable = solver.getIterations();
                for (int far = 0; far < count; far++) {
                    Goal[] pushed = goals.clone();
                    pushed[far] = Goal.position(new Point3Df(10, 10, 10));
                    assertEquals(IkSolver.Status.BEST_EFFORT, solver.solve(start, pushed, out));
                    for (int k = 0; k < count; k++) {
                        assertEquals(k != far, solver.isReached(k), "tree " + tree + ", goal " + far
                                + " pushed away: effector " + k);
                    }
                    assertTrue(solver.getIterations() <= 3 * reachable + 60, "tree " + tree + ": "
                            + solver.getIterations() + " steps against " + reachable + " for the reachable goals");
                    solves++;
                }
            }
        }
        assertTrue(solves >= 96, "solves: " + solves);
    }

    @Test
    void theUnreachableArmIsStretchedTowardItsGoal() throws IOException {
        IkSolver solver = Robots.workBounded(forest(new Random(4), 3).newSolver());
        double[] start = Robots.zerosWithinLimits(solver);
        double[] out = new double[start.length];
        Goal[] goals = new Goal[3];
        goals[1] = Goal.position(new Point3Df(10, 10, 10));
        solver.solve(start, goals, out);
        double found = solver.getPositionError();
        assertFalse(solver.isReached(1));
        // No configuration of random restarts comes clearly nearer than the answer.
        Random random = new Random(9);
        double[] tried = new double[start.length];
        for (int t = 0; t < 2000; t++) {
            tried = Robots.randomValues(random, solver);
            assertTrue(solver.getEndEffectorPos(tried, 1).distance(new Point3Df(10, 10, 10)) > found - 1e-3,
                    "a random configuration came nearer than the answer");
        }
    }

    /**
     * A planar torso (about z at the origin, 1 long) carrying two one-joint arms 0.5 to either
     * side, each 1 long; arm A's goal 14 m away, arm B's behind the robot. For a torso angle t the
     * best arm angles point each arm at its goal, so the weighted least-squares optimum is a search
     * over t alone, done here by hand.
     */
    @Test
    void onSharedJointsTheAnswerIsTheWeightedLeastSquaresOptimum() throws IOException {
        String body = "<link name=\"base\"/><link name=\"torso\"/><link name=\"a\"/><link name=\"b\"/>"
                + "<link name=\"a_tip\"/><link name=\"b_tip\"/>"
                + joint("torso_joint", "base", "torso", "0 0 0")
                + joint("a_joint", "torso", "a", "1 0.5 0")
                + joint("b_joint", "torso", "b", "1 -0.5 0")
                + "<joint name=\"a_tip_joint\" type=\"fixed\"><parent link=\"a\"/><child link=\"a_tip\"/>"
                + "<origin xyz=\"1 0 0\"/></joint>"
                + "<joint name=\"b_tip_joint\" type=\"fixed\"><parent link=\"b\"/><child link=\"b_tip\"/>"
                + "<origin xyz=\"1 0 0\"/></joint>";
        Path file = folder.resolve("planar.urdf");
        Files.writeString(file, "<?xml version=\"1.0\"?><robot name=\"planar\">" + body + "</robot>");
        IkSolver solver = Robots.workBounded(JointSystem.fromUrdf(file, "base", "a_tip", "b_tip").newSolver());
        double[] goalA = {10, 10};
        double[] goalB = {-2, -1};
        Goal[] goals = {Goal.position(new Point3Df(10, 10, 0)), Goal.position(new Point3Df(-2, -1, 0))};
        double[] out = new double[3];
        solver.solve(new double[3], goals, out);
        double found = planarError(out[0], out[1], out[2], goalA, goalB);
        // By hand: each arm pointed at its goal, the torso searched on a fine grid, then refined.
        double bestT = 0;
        double best = Double.POSITIVE_INFINITY;
        for (int i = 0; i < 200_000; i++) {
            double t = -Math.PI + 2 * Math.PI * i / 200_000;
            double value = bestFor(t, goalA, goalB);
            if (value < best) {
                best = value;
                bestT = t;
            }
        }
        double low = bestT - 1e-4;
        double high = bestT + 1e-4;
        for (int i = 0; i < 200; i++) {
            double m1 = low + (high - low) / 3;
            double m2 = high - (high - low) / 3;
            if (bestFor(m1, goalA, goalB) < bestFor(m2, goalA, goalB)) {
                high = m2;
            } else {
                low = m1;
            }
        }
        best = bestFor(low, goalA, goalB);
        assertEquals(best, found, 1e-9 * best, "the weighted least-squares optimum");
        assertEquals(low, out[0], 1e-5, "the torso angle of the optimum");
        assertFalse(solver.isReached(0));
        assertFalse(solver.isReached(1), "the torso the far goal wants leaves arm B short of its goal");
    }

    private static String joint(String name, String parent, String child, String xyz) {
        return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" + child
                + "\"/><origin xyz=\"" + xyz + "\"/><axis xyz=\"0 0 1\"/>"
                + "<limit lower=\"-3.14159\" upper=\"3.14159\" effort=\"1\" velocity=\"1\"/></joint>";
    }

    /** Half the sum of the squared distances of the two tips from their goals. */
    private static double planarError(double t, double a, double b, double[] goalA, double[] goalB) {
        double c = Math.cos(t);
        double s = Math.sin(t);
        double ax = c * 1 - s * 0.5 + Math.cos(t + a);
        double ay = s * 1 + c * 0.5 + Math.sin(t + a);
        double bx = c * 1 + s * 0.5 + Math.cos(t + b);
        double by = s * 1 - c * 0.5 + Math.sin(t + b);
        return 0.5 * (square(goalA[0] - ax) + square(goalA[1] - ay) + square(goalB[0] - bx) + square(goalB[1] - by));
    }

    /**
     * The error with the torso at {@code t} and each arm pointed at its goal (within the limits, which a pointing angle
     * is).
     */
    private static double bestFor(double t, double[] goalA, double[] goalB) {
        double c = Math.cos(t);
        double s = Math.sin(t);
        double a = Math.atan2(goalA[1] - (s + c * 0.5), goalA[0] - (c - s * 0.5)) - t;
        double b = Math.atan2(goalB[1] - (s - c * 0.5), goalB[0] - (c + s * 0.5)) - t;
        return planarError(t, Math.IEEEremainder(a, 2 * Math.PI), Math.IEEEremainder(b, 2 * Math.PI), goalA, goalB);
    }

    private static double square(double x) {
        return x * x;
    }
}
