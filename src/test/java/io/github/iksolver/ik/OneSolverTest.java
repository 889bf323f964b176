package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import java.time.Duration;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * {@link JointSystem#solve()} and {@link IkSolver} are one engine with one seed policy: the same
 * chain, start, goal and seed give the same answer, to the bit. Every solve here is bounded by
 * work alone (a time budget far beyond it), so nothing depends on the machine's speed.
 */
class OneSolverTest {
    private static final Duration AMPLE = Duration.ofMinutes(5);

    @Test
    void jointSystemSolveGivesIkSolversAnswerOnFullPandaPoses() {
        JointSystem panda = Robots.panda();
        panda.setTimeBudget(AMPLE);
        IkSolver solver = panda.newSolver();
        solver.setTimeBudget(AMPLE);
        solver.setMaxIterations(panda.getMaxIterations());
        Random random = new Random(2026);
        double[] start = Robots.zerosWithinLimits(solver);
        double[] out = new double[start.length];
        for (int t = 0; t < 200; t++) {
            double[] values = Robots.randomValues(random, solver);
            Point3Df position = solver.getEndEffectorPos(values);
            Quaternion orientation = solver.getEndEffectorOrientation(values);
            panda.setJointValues(start);
            panda.setDesiredEndEffectorPose(position, orientation);
            SolveResult result = panda.solve();
            IkSolver.Status status = solver.solve(start, Goal.pose(position, orientation)
                    .withTolerances(panda.getTolerance(), Goal.DEFAULT_ANGLE_TOLERANCE), out);
            assertEquals(IkSolver.Status.SOLVED, result.status(), "pose " + t + ": " + result);
            assertTrue(result.converged());
            assertEquals(status, result.status());
            assertArrayEquals(out, panda.getJointValues(), 0, "pose " + t + ": the same engine");
            assertEquals(solver.getPositionError(), result.positionError(), 0);
            assertEquals(solver.getOrientationError(), result.orientationError(), 0);
            assertEquals(result.positionError(), result.error(), 0);
            assertTrue(result.positionError() <= panda.getTolerance());
            assertTrue(result.orientationError() <= Goal.DEFAULT_ANGLE_TOLERANCE);
        }
    }

    @Test
    void oneSeedPolicyForBoth() {
        JointSystem arm = Robots.ur5();
        assertEquals(IkSolver.DEFAULT_SEED, arm.getSeed());
        assertEquals(IkSolver.DEFAULT_SEED, arm.newSolver().getSeed());
        arm.setSeed(7);
        assertEquals(7, arm.newSolver().getSeed(), "a new solver takes the system's seed");
    }

    @Test
    void aPoseThatIsNotReachedSaysSoInBothErrors() {
        JointSystem ur5 = Robots.ur5();
        ur5.setTimeBudget(AMPLE);
        ur5.setMaxIterations(200);
        // Reachable in position, but pointing the flange up at the base's own axis is not.
        ur5.setDesiredEndEffectorPose(new Point3Df(0, 0, 0.2f), new Quaternion(1, 0, 0, 0));
        SolveResult result = ur5.solve();
        assertEquals(IkSolver.Status.BEST_EFFORT, result.status());
        assertTrue(result.positionError() > ur5.getTolerance()
                || result.orientationError() > Goal.DEFAULT_ANGLE_TOLERANCE,
                "an error says why: " + result);
    }
}
