package io.github.iksolver.ik;

import io.github.iksolver.math.Quaternion;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Solution sets and the nearest answer: every returned solution meets the goal by forward
 * kinematics, no two are one solution, they come nearest first (checked by a brute-force search
 * over the set), and a search near the configuration that made the goal returns it.
 */
class SolutionSetTest {
    private static final double SAME = 1e-3;


    private static double[] drawn(IkSolver solver, Random random) {
        double[] values = new double[solver.getNumJoints()];
        for (int j = 0; j < values.length; j++) {
            double low = Math.max(-Math.PI, solver.getMinValue(j));
            double high = Math.min(Math.PI, solver.getMaxValue(j));
            values[j] = low + (high - low) * random.nextDouble();
        }
        return values;
    }

    private static double distance(double[] a, double[] b, double[] weights) {
        double sum = 0;
        for (int j = 0; j < a.length; j++) {
            sum += (weights == null ? 1 : weights[j]) * (a[j] - b[j]) * (a[j] - b[j]);
        }
        return Math.sqrt(sum);
    }

    /** Whether two configurations differ by more than {@link #SAME} in some joint, modulo a turn. */
    private static boolean distinct(double[] a, double[] b) {
        for (int j = 0; j < a.length; j++) {
            if (Math.abs(Math.IEEEremainder(a[j] - b[j], 2 * Math.PI)) > SAME) {
                return true;
            }
        }
        return false;
    }

    private static void assertMeets(IkSolver solver, Goal goal, double[] solution) {
        assertTrue(solver.getPositionError(solution, goal) <= 1e-5, "position error "
                + solver.getPositionError(solution, goal));
        assertTrue(solver.getOrientationError(solution, goal) <= 1e-4);
        for (int j = 0; j < solution.length; j++) {
            assertTrue(solution[j] >= solver.getMinValue(j) && solution[j] <= solver.getMaxValue(j), "joint " + j);
        }
    }

    @Test
    void aUr5PoseHasItsEightSolutionsDistinctValidAndNearestFirst() {
        IkSolver solver = Robots.ur5().newSolver();
        Random random = new Random(7);
        for (int trial = 0; trial < 5; trial++) {
            double[] made = drawn(solver, random);
            Goal goal = Robots.poseAt(solver, made);
            double[] near = drawn(solver, random);
            double[][] solutions = solver.findSolutions(near, goal, 16);
            // IK-Geo's closed form for this arm (three parallel axes, the last two meeting), given the shipped
            // URDF's axes and offsets, finds eight solutions at each of these five poses.
            assertEquals(8, solutions.length, "trial " + trial);
            for (int i = 0; i < solutions.length; i++) {
                assertMeets(solver, goal, solutions[i]);
                for (int k = 0; k < i; k++) {
                    assertTrue(distinct(solutions[i], solutions[k]), "solutions " + k + " and " + i + " are one");
                }
                if (i > 0) {
                    assertTrue(distance(solutions[i - 1], near, null) <= distance(solutions[i], near, null),
                            "nearest first");
                }
            }
            boolean madeFound = false;
            for (double[] solution : solutions) {
                madeFound |= !distinct(solution, made);
            }
            assertTrue(madeFound, "the configuration the pose was made from is among them");
        }
    }

    @Test
    void theNearestAnswerIsTheOneTheGoalWasMadeFromWhenSearchedNearIt() {
        IkSolver solver = Robots.ur5().newSolver();
        Random random = new Random(11);
        for (int trial = 0; trial < 5; trial++) {
            double[] made = drawn(solver, random);
            double[] out = new double[made.length];
            assertEquals(IkSolver.Status.SOLVED, solver.solveNearest(made, Robots.poseAt(solver, made), out));
            assertArrayEquals(made, out, 1e-6, "trial " + trial);
            assertTrue(solver.isReached(0));
        }
    }

    @Test
    void weightsChooseWhichDistanceIsNearest() {
        IkSolver solver = Robots.ur5().newSolver();
        Random random = new Random(3);
        double[] made = drawn(solver, random);
        Goal goal = Robots.poseAt(solver, made);
        double[] near = drawn(solver, random);
        double[] weights = {0, 0, 0, 0, 0, 1};
        solver.setDistanceWeights(weights);
        double[][] solutions = solver.findSolutions(near, goal, 16);
        double best = Double.POSITIVE_INFINITY;
        for (double[] solution : solutions) {
            best = Math.min(best, distance(solution, near, weights));
        }
        assertEquals(best, distance(solutions[0], near, weights), 1e-12, "nearest by the weights, by brute force");
        double[] out = new double[6];
        solver.solveNearest(near, goal, out);
        assertEquals(best, distance(out, near, weights), 1e-6, "the nearest answer is as near");
    }

    @Test
    void aGoalOutOfReachHasNoSolutionAndTheSearchStopsEarly() {
        IkSolver solver = Robots.ur5().newSolver();
        double[] near = new double[6];
        assertEquals(0, solver.findSolutions(near, Goal.position(5, 0, 0), 8).length);
        assertTrue(solver.getIterations() <= solver.getMaxIterations());
        double[] out = new double[6];
        assertEquals(IkSolver.Status.BEST_EFFORT, solver.solveNearest(near, Goal.position(5, 0, 0), out));
        assertTrue(solver.getPositionError() > 3);
    }

    @Test
    void aRedundantArmGivesAsManyDistinctSolutionsAsAsked() {
        IkSolver solver = Robots.panda().newSolver();
        Random random = new Random(5);
        double[] made = drawn(solver, random);
        Goal goal = Robots.poseAt(solver, made);
        double[][] solutions = solver.findSolutions(made, goal, 10);
        assertEquals(10, solutions.length, "a seven-joint arm's solutions are a continuum");
        for (int i = 0; i < solutions.length; i++) {
            assertMeets(solver, goal, solutions[i]);
            for (int k = 0; k < i; k++) {
                assertTrue(distinct(solutions[i], solutions[k]));
            }
        }
        assertEquals(0, distance(solutions[0], made, null), 1e-6, "the start itself solves it");
    }

    @Test
    void aTreeSearchMeetsEveryGoal() {
        IkSolver solver = Robots.twoArms().newSolver();
        Random random = new Random(9);
        double[] made = drawn(solver, random);
        Goal[] goals = new Goal[solver.getNumEffectors()];
        double[][] targets = new double[goals.length][3];
        for (int k = 0; k < goals.length; k++) {
            solver.getEndEffectorPosition(made, k, targets[k]);
            goals[k] = Goal.position(targets[k][0], targets[k][1], targets[k][2]);
        }
        double[][] solutions = solver.findSolutions(new double[made.length], goals, 4);
        assertEquals(4, solutions.length, "two arms of seven joints: a continuum of solutions");
        double[] position = new double[3];
        for (double[] solution : solutions) {
            for (int k = 0; k < goals.length; k++) {
                solver.getEndEffectorPosition(solution, k, position);
                assertTrue(distance(position, targets[k], null) <= 1e-5, "effector " + k);
            }
        }
    }

    @Test
    void theManualsSolveAnswersAClosedFormArmWithTheSolutionNearestItsPose() {
        JointSystem arm = Robots.ur5();
        IkSolver solver = arm.newSolver();
        Random random = new Random(13);
        for (int trial = 0; trial < 10; trial++) {
            double[] made = drawn(solver, random);
            double[] here = drawn(solver, random);
            arm.setJointValues(here);
            double[] p = new double[3];
            double[] q = new double[4];
            solver.getEndEffectorPosition(made, 0, p);
            solver.getEndEffectorOrientation(made, 0, q);
            arm.setDesiredEndEffectorPose(new io.github.iksolver.math.Point3Df((float) p[0], (float) p[1],
                    (float) p[2]), new Quaternion((float) q[0], (float) q[1], (float) q[2], (float) q[3]));
            SolveResult result = arm.solve();
            assertTrue(result.converged(), "trial " + trial);
            assertEquals(0, result.iterations(), "answered by the closed form, in no steps");
            Goal goal = Goal.pose(arm.getDesiredEndEffectorPos(), arm.getDesiredEndEffectorOrientation());
            double[][] solutions = solver.findSolutions(here, goal, 16);
            assertEquals(distance(solutions[0], here, null), distance(arm.getJointValues(), here, null), 1e-6,
                    "the nearest of all");
        }
    }
}
