package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Path;

import static io.github.iksolver.testing.UrdfText.axis;
import static io.github.iksolver.testing.UrdfText.joint;
import static io.github.iksolver.testing.UrdfText.limit;
import static io.github.iksolver.testing.UrdfText.links;
import static io.github.iksolver.testing.UrdfText.origin;
import static io.github.iksolver.testing.UrdfText.write;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Goals that cannot all be met: weighted least squares within a level, null-space priority between levels. */
class TreeGoalsTest {
    @TempDir
    Path folder;

    /**
     * A Cartesian gantry (three prismatic joints) carrying two rigid tips at fixed offsets: the
     * effectors are {@code p + dA} and {@code p + dB}, so the weighted least-squares answer is
     * {@code p = (wA (gA − dA) + wB (gB − dB)) / (wA + wB)}, computed here by hand.
     */
    @Test
    void contradictoryGoalsOfOneLevelLandAtTheWeightedLeastSquaresOptimum() throws IOException {
        String slide = limit(-10, 10);
        Path file = write(folder, "gantry.urdf", links("base", "x", "y", "z", "a", "b")
                + joint("px", "prismatic", "base", "x", axis(1, 0, 0) + slide)
                + joint("py", "prismatic", "x", "y", axis(0, 1, 0) + slide)
                + joint("pz", "prismatic", "y", "z", axis(0, 0, 1) + slide)
                + joint("ja", "revolute", "z", "a", origin(0.5, 0, 0) + axis(0, 0, 1) + limit(0, 0))
                + joint("jb", "revolute", "z", "b", origin(0, 0.3, 0.2) + axis(0, 0, 1) + limit(0, 0)));
        IkSolver solver = Robots.workBounded(JointSystem.fromUrdf(file, "base", "a", "b").newSolver(), 2_000);
        double[][] d = {{0.5, 0, 0}, {0, 0.3, 0.2}};
        double[][] g = {{1, 2, 0.5}, {3, -1, 1}};
        double[] w = {1, 3};
        double[] out = new double[5];
        IkSolver.Status status = solver.solve(new double[5], new Goal[] {
            Goal.position(Point3Df.of(g[0][0], g[0][1], g[0][2])).withWeight(w[0]),
            Goal.position(Point3Df.of(g[1][0], g[1][1], g[1][2])).withWeight(w[1])}, out);
        assertEquals(IkSolver.Status.BEST_EFFORT, status);
        assertFalse(solver.isReached(0));
        for (int c = 0; c < 3; c++) {
            double optimum = (w[0] * (g[0][c] - d[0][c]) + w[1] * (g[1][c] - d[1][c])) / (w[0] + w[1]);
            assertEquals(optimum, out[c], 1e-6, "slide " + c);
        }
        assertEquals(0, out[3]);
        assertEquals(0, out[4]);
    }

    /** A planar arm of 1, 0.8 and 0.5 with an effector at the elbow (after the second link) and one at the hand. */
    private JointSystem planarArm() throws IOException {
        String z = axis(0, 0, 1);
        String wide = limit(-3, 3);
        Path file = write(folder, "planar.urdf", links("base", "l1", "l2", "l3", "hand", "elbow")
                + joint("j1", "revolute", "base", "l1", z + wide)
                + joint("j2", "revolute", "l1", "l2", origin(1, 0, 0) + z + wide)
                + joint("j3", "continuous", "l2", "l3", origin(0.8, 0, 0) + z)
                + joint("tool", "fixed", "l3", "hand", origin(0.5, 0, 0))
                + joint("marker", "revolute", "l2", "elbow", origin(0.8, 0, 0) + z + limit(0, 0)));
        return JointSystem.fromUrdf(file, "base", "hand", "elbow");
    }

    @Test
    void aHigherPriorityGoalIsMetWhileALowerOneComesAsCloseAsTheNullSpaceAllows() throws IOException {
        JointSystem arm = planarArm();
        IkSolver solver = Robots.workBounded(arm.newSolver(), 4_000);
        Point3Df elbow = Point3Df.of(1.2, 0.6, 0);
        Point3Df far = Point3Df.of(3, 2, 0);
        double[] out = new double[4];
        Goal[] goals = {Goal.position(far).withPriority(1), Goal.position(elbow)};
        solver.solve(new double[] {0.1, 0.2, 0, 0}, goals, out);
        assertTrue(solver.isReached(1), "the elbow, level 0, is met");
        assertTrue(solver.getEndEffectorPos(out, 1).distance(elbow) < 1e-5);
        // The hand can still turn about the elbow: its best is on that circle, toward the far goal.
        Point3Df expected = toward(elbow, far, 0.5);
        assertEquals(0, solver.getEndEffectorPos(out, 0).distance(expected), 1e-5);

        // The same goals at one level trade off: the elbow gives way.
        solver.solve(new double[] {0.1, 0.2, 0, 0}, new Goal[] {Goal.position(far), Goal.position(elbow)}, out);
        assertTrue(solver.getEndEffectorPos(out, 1).distance(elbow) > 1e-2);
    }

    @Test
    void anUnreachableHigherLevelGetsItsBestAndTheLowerLevelStillMovesInWhatIsLeft() throws IOException {
        IkSolver solver = Robots.workBounded(planarArm().newSolver(), 4_000);
        Point3Df outOfReach = Point3Df.of(3, 0, 0);
        Point3Df handGoal = Point3Df.of(1.8, 1, 0);
        double[] out = new double[4];
        IkSolver.Status status = solver.solve(new double[] {0.3, 0.4, 0, 0}, new Goal[] {
            Goal.position(handGoal).withPriority(2), Goal.position(outOfReach)}, out);
        assertEquals(IkSolver.Status.BEST_EFFORT, status);
        for (double value : out) {
            assertTrue(Double.isFinite(value));
        }
        // The elbow stretched toward its goal, 1.8 along +x: a large-residual optimum at a singular
        // pose, which damped Gauss-Newton approaches only linearly; within 1e-3 of it.
        Point3Df elbow = solver.getEndEffectorPos(out, 1);
        assertEquals(0, elbow.distance(Point3Df.of(1.8, 0, 0)), 1e-3);
        assertEquals(0, solver.getEndEffectorPos(out, 0).distance(toward(elbow, handGoal, 0.5)), 1e-4);
        // Never at the cost of the higher level: the elbow is as close as when it is the only goal.
        double[] alone = new double[4];
        solver.solve(new double[] {0.3, 0.4, 0, 0}, new Goal[] {null, Goal.position(outOfReach)}, alone);
        double best = solver.getEndEffectorPos(alone, 1).distance(outOfReach);
        assertTrue(elbow.distance(outOfReach) <= best + 1e-6, elbow.distance(outOfReach) + " against " + best);
    }

    @Test
    void aLowerGoalOutOfReachLeavesTheHigherOneOnSharedJointsMetAndEndsLongBeforeTheWorkBound() {
        // The two arms share the torso: the left hand's pose first, the right hand reaching for a
        // point 17 m away in what the pose leaves free.
        IkSolver solver = Robots.workBounded(Robots.twoArms().newSolver(), 2_000);
        java.util.Random random = new java.util.Random(21);
        double[] start = Robots.zerosWithinLimits(solver);
        double[] out = new double[start.length];
        for (int t = 0; t < 20; t++) {
            Goal pose = solver.poseGoal(Robots.randomValues(random, solver), 0);
            Goal far = Goal.position(Point3Df.of(-10, -10, 10)).withPriority(1);
            assertEquals(IkSolver.Status.BEST_EFFORT, solver.solve(start, new Goal[] {pose, far}, out));
            assertTrue(solver.isReached(0), "target " + t);
            assertFalse(solver.isReached(1));
            assertTrue(solver.getIterations() <= 1_000, "target " + t + " took " + solver.getIterations() + " steps");
            // Never at the cost of the higher level: met as if it were alone, by forward kinematics.
            assertTrue(solver.getEndEffectorPos(out, 0).distance(pose.getPosition()) < 1e-4);
            assertTrue(Robots.angleBetween(pose.getOrientation(), solver.getEndEffectorOrientation(out, 0)) < 1e-3);
        }
    }

    @Test
    void aHigherGoalOutOfReachOnSharedJointsGetsItsBestAndTheSearchEndsLongBeforeTheWorkBound() {
        // The right hand first, reaching for a point 17 m away; the left hand's pose after, in
        // what the right one's best leaves free of the shared torso.
        IkSolver solver = Robots.workBounded(Robots.twoArms().newSolver(), 2_000);
        java.util.Random random = new java.util.Random(23);
        double[] start = Robots.zerosWithinLimits(solver);
        double[] out = new double[start.length];
        double[] alone = new double[start.length];
        Goal far = Goal.position(Point3Df.of(-10, -10, 10));
        solver.solve(start, new Goal[] {null, far}, alone);
        double best = solver.getEndEffectorPos(alone, 1).distance(far.getPosition());
        for (int t = 0; t < 20; t++) {
            Goal pose = solver.poseGoal(Robots.randomValues(random, solver), 0).withPriority(1);
            assertEquals(IkSolver.Status.BEST_EFFORT, solver.solve(start, new Goal[] {pose, far}, out));
            assertTrue(solver.getIterations() <= 1_000, "target " + t + " took " + solver.getIterations() + " steps");
            double distance = solver.getEndEffectorPos(out, 1).distance(far.getPosition());
            assertEquals(best, distance, 1e-3, "target " + t);
        }
    }

    private static Point3Df toward(Point3Df from, Point3Df to, double distance) {
        double dx = to.getX() - from.getX();
        double dy = to.getY() - from.getY();
        double dz = to.getZ() - from.getZ();
        double length = Math.sqrt(dx * dx + dy * dy + dz * dz);
        return Point3Df.of(from.getX() + distance * dx / length, from.getY() + distance * dy / length,
                from.getZ() + distance * dz / length);
    }

    /** Goals that can all be met: priorities change nothing, so the answer is the one-level answer, bit for bit. */
    @Test
    void prioritiesOnGoalsThatCanAllBeMetGiveTheOneLevelAnswer() {
        IkSolver solver = Robots.workBounded(Robots.hand().newSolver(), 2_000);
        java.util.Random random = new java.util.Random(9);
        double[] start = Robots.zerosWithinLimits(solver);
        double[] plain = new double[start.length];
        double[] prioritised = new double[start.length];
        for (int t = 0; t < 40; t++) {
            double[] values = Robots.randomValues(random, solver);
            Goal[] one = new Goal[5];
            Goal[] levels = new Goal[5];
            for (int k = 0; k < 5; k++) {
                one[k] = Goal.position(solver.getEndEffectorPos(values, k));
                levels[k] = one[k].withPriority(k % 3);
            }
            assertEquals(IkSolver.Status.SOLVED, solver.solve(start, one, plain));
            int steps = solver.getIterations();
            assertEquals(IkSolver.Status.SOLVED, solver.solve(start, levels, prioritised), "target " + t);
            assertEquals(steps, solver.getIterations(), "target " + t);
            org.junit.jupiter.api.Assertions.assertArrayEquals(plain, prioritised, "target " + t);
        }
    }
}
