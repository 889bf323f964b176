package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Goals on branches that share no joint are solved apart: each branch ends exactly where a solve
 * of its own goals alone ends, whatever the others' goals (one far out of reach included).
 */
class IndependentBranchesTest {
    /** The shipped humanoid, pelvis fixed: the hands share the torso, each sole stands alone. */
    private static final int[][] BRANCHES = {{0, 1}, {2}, {3}};

    @Test
    void eachBranchEndsWhereItsOwnGoalsAloneTakeIt() {
        IkSolver solver = Robots.humanoid().newSolver();
        Random random = new Random(7);
        double[] start = Robots.zerosWithinLimits(solver);
        int restarted = 0;
        for (int t = 0; t < 30; t++) {
            Goal[] goals = poses(solver, Robots.randomValues(random, solver));
            double[] together = new double[start.length];
            assertEquals(IkSolver.Status.SOLVED, solver.solve(start, goals, together), "target " + t);
            restarted += solver.getRestarts() > 0 ? 1 : 0;
            assertBranchesAsAlone(solver, start, goals, together, "target " + t);
        }
        // Searches that restarted are where solving together and apart would part ways.
        assertTrue(restarted >= 5, "only " + restarted + " of 30 solves restarted");
    }

    @Test
    void aGoalOutOfReachLeavesTheOtherBranchesAsTheirGoalsAloneDo() {
        IkSolver solver = Robots.humanoid().newSolver();
        Random random = new Random(11);
        double[] start = Robots.zerosWithinLimits(solver);
        for (int t = 0; t < 10; t++) {
            Goal[] goals = poses(solver, Robots.randomValues(random, solver));
            // The left sole, its branch listed before the hands', pushed 10 m away.
            goals[2] = Goal.position(new Point3Df(10, -10, 10));
            double[] together = new double[start.length];
            assertEquals(IkSolver.Status.BEST_EFFORT, solver.solve(start, goals, together));
            for (int k : new int[] {0, 1, 3}) {
                assertTrue(solver.isReached(k), "target " + t + ", effector " + k);
            }
            assertBranchesAsAlone(solver, start, goals, together, "target " + t);
        }
    }

    @Test
    void branchesKeepTheirOwnPrioritiesAndEndAsAlone() {
        IkSolver solver = Robots.humanoid().newSolver();
        Random random = new Random(13);
        double[] start = Robots.zerosWithinLimits(solver);
        for (int t = 0; t < 10; t++) {
            Goal[] goals = poses(solver, Robots.randomValues(random, solver));
            // The soles first; the hands, which share the torso, after, the right one beyond reach:
            // the hands' branch goes on to the prioritised solve, the left hand met whatever the right asks.
            goals[0] = goals[0].withPriority(1);
            goals[1] = Goal.position(new Point3Df(-10, -10, 10)).withPriority(2);
            goals[2] = goals[2].withPriority(0);
            goals[3] = goals[3].withPriority(0);
            double[] together = new double[start.length];
            assertEquals(IkSolver.Status.BEST_EFFORT, solver.solve(start, goals, together));
            for (int k : new int[] {0, 2, 3}) {
                assertTrue(solver.isReached(k), "target " + t + ", effector " + k);
            }
            assertBranchesAsAlone(solver, start, goals, together, "target " + t);
        }
    }

    private static Goal[] poses(IkSolver solver, double[] values) {
        Goal[] goals = new Goal[solver.getNumEffectors()];
        for (int k = 0; k < goals.length; k++) {
            goals[k] = solver.poseGoal(values, k);
        }
        return goals;
    }

    private static void assertBranchesAsAlone(IkSolver solver, double[] start, Goal[] goals, double[] together,
            String what) {
        double[] alone = new double[start.length];
        for (int[] branch : BRANCHES) {
            Goal[] own = new Goal[goals.length];
            for (int k : branch) {
                own[k] = goals[k];
            }
            solver.solve(start, own, alone);
            for (int k : branch) {
                assertArrayEquals(position(solver, alone, k), position(solver, together, k), 0,
                        what + ", effector " + k);
            }
        }
    }

    private static double[] position(IkSolver solver, double[] values, int k) {
        double[] xyz = new double[3];
        solver.getEndEffectorPosition(values, k, xyz);
        return xyz;
    }
}
