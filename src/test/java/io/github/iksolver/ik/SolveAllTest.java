package io.github.iksolver.ik;

import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

/** Batches on several threads give, goal for goal and bit for bit, the answers of one thread. */
class SolveAllTest {
    private static Goal[] goals(IkSolver solver, int count, long seed) {
        Random random = new Random(seed);
        Goal[] goals = new Goal[count];
        for (int i = 0; i < count; i++) {
            double[] values = Robots.randomValues(random, solver);
            goals[i] = i % 3 == 0 ? Goal.position(solver.getEndEffectorPos(values))
                    : Goal.pose(solver.getEndEffectorPos(values), solver.getEndEffectorOrientation(values));
        }
        return goals;
    }

    @Test
    void everyThreadCountGivesTheAnswersOfOneByOne() {
        IkSolver solver = Robots.ur5().newSolver();
        Goal[] goals = goals(solver, 300, 9);
        double[][] starts = new double[goals.length][];
        Random random = new Random(10);
        for (int i = 0; i < goals.length; i++) {
            starts[i] = i % 2 == 0 ? Robots.zerosWithinLimits(solver) : Robots.randomValues(random, solver);
        }
        double[][] expected = new double[goals.length][6];
        IkSolver.Status[] expectedStatus = new IkSolver.Status[goals.length];
        for (int i = 0; i < goals.length; i++) {
            expectedStatus[i] = solver.solve(starts[i], goals[i], expected[i]);
        }
        for (int threads : new int[] {1, 2, 3, 8}) {
            double[][] out = new double[goals.length][6];
            IkSolver.Status[] statuses = solver.solveAll(starts, goals, out, threads);
            assertArrayEquals(expectedStatus, statuses, threads + " threads");
            for (int i = 0; i < goals.length; i++) {
                assertArrayEquals(expected[i], out[i], 0, threads + " threads, goal " + i);
            }
        }
        assertEquals(IkSolver.Status.SOLVED, expectedStatus[0]);
    }

    @Test
    void badInputIsRefusedBeforeAnythingIsSolved() {
        IkSolver solver = Robots.iiwa14().newSolver();
        Goal[] goals = goals(solver, 4, 3);
        double[][] starts = {new double[7], new double[7], new double[7], new double[7]};
        double[][] out = {new double[7], new double[7], new double[7], new double[7]};
        double[][] badStart = {new double[7], new double[7], {0, 0, 0, Double.NaN, 0, 0, 0}, new double[7]};
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> solver.solveAll(badStart, goals, out, 2));
        assertEquals(true, e.getMessage().contains("starts[2]"), e.getMessage());
        for (double[] answer : out) {
            assertArrayEquals(new double[7], answer, 0, "nothing solved");
        }
        assertThrows(IllegalArgumentException.class, () -> solver.solveAll(starts, goals, out, 0));
        assertThrows(IllegalArgumentException.class, () -> solver.solveAll(starts, new Goal[3], out, 2));
        Goal[] withNull = goals.clone();
        withNull[1] = null;
        assertThrows(IllegalArgumentException.class, () -> solver.solveAll(starts, withNull, out, 2));
        assertEquals(0, solver.solveAll(new double[0][], new Goal[0], new double[0][], 4).length);
    }
}
