package io.github.iksolver.ik;

import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The posture objective: among the solutions, the one nearer the rest pose, the goals still met. */
class PostureTest {
    @Test
    void aPostureBringsTheAnswerNearerTheRestPoseWithoutGivingUpTheGoal() {
        IkSolver plain = Robots.workBounded(Robots.panda().newSolver());
        IkSolver rested = Robots.workBounded(Robots.panda().newSolver());
        Random random = new Random(42);
        double[] rest = Robots.randomValues(random, plain);
        rested.setPosture(rest, 0.5);
        double[] start = Robots.zerosWithinLimits(plain);
        double[] a = new double[7];
        double[] b = new double[7];
        int nearer = 0;
        int targets = 100;
        for (int t = 0; t < targets; t++) {
            Goal goal = Goal.position(plain.getEndEffectorPos(Robots.randomValues(random, plain)));
            assertEquals(IkSolver.Status.SOLVED, plain.solve(start, goal, a));
            assertEquals(IkSolver.Status.SOLVED, rested.solve(start, goal, b), "target " + t);
            double distance = rested.getEndEffectorPos(b).distance(goal.getPosition());
            assertTrue(distance <= goal.getDistanceTolerance() * 1.01);
            // The error reported is the answer's, measured after the posture moved it.
            assertEquals(rested.getPositionError(), rested.getPositionError(b, goal), 0);
            assertTrue(Robots.withinLimits(rested, b));
            double without = distance(a, rest);
            double with = distance(b, rest);
            assertTrue(with <= without + 1e-12, "target " + t + ": " + with + " against " + without);
            if (with < 0.9 * without) {
                nearer++;
            }
        }
        assertTrue(nearer >= targets * 8 / 10, nearer + " of " + targets + " clearly nearer");
        rested.clearPosture();
        rested.solve(start, Goal.position(plain.getEndEffectorPos(rest)), b);
        plain.solve(start, Goal.position(plain.getEndEffectorPos(rest)), a);
        assertEquals(distance(a, rest), distance(b, rest), 0, "cleared: the plain answer again");
    }

    private static double distance(double[] values, double[] rest) {
        double sum = 0;
        for (int j = 0; j < values.length; j++) {
            sum += (values[j] - rest[j]) * (values[j] - rest[j]);
        }
        return Math.sqrt(sum);
    }

    @Test
    void aPostureWithPriorityLevelsOnGoalsMetAtTheStartStaysMetAndFinite() {
        // Goals already met at the start, on two levels: no step is taken before the posture's.
        IkSolver solver = Robots.workBounded(Robots.twoArms().newSolver());
        double[] start = Robots.zerosWithinLimits(solver);
        Goal[] goals = {Goal.position(solver.getEndEffectorPos(start, 0)),
            Goal.position(solver.getEndEffectorPos(start, 1)).withPriority(1)};
        solver.setPosture(Robots.randomValues(new Random(5), solver), 1);
        double[] out = new double[start.length];
        assertEquals(IkSolver.Status.SOLVED, solver.solve(start, goals, out));
        for (double value : out) {
            assertTrue(Double.isFinite(value));
        }
        assertTrue(solver.isReached(0) && solver.isReached(1));
    }
}
