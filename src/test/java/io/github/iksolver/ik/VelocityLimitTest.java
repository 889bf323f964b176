package io.github.iksolver.ik;

import io.github.iksolver.testing.Robots;
import io.github.iksolver.testing.UrdfText;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Velocity limits in the main loop: with a frame time, no frame moves a joint by more than its
 * velocity limit (the URDF's {@code <limit velocity>}, or one set by hand) times the frame time,
 * and the targets are still reached, in more frames.
 */
class VelocityLimitTest {
    @TempDir
    Path folder;

    /** Follows random reachable targets, each from where the last left; returns the largest move of a joint a frame. */
    private static double[] follow(JointSystem arm, int targets, int frames) {
        Random random = new Random(4);
        IkSolver solver = arm.newSolver();
        double largest = 0;
        int reached = 0;
        for (int t = 0; t < targets; t++) {
            double[] values = Robots.randomValues(random, solver);
            arm.setDesiredEndEffectorPos(solver.getEndEffectorPos(values));
            for (int f = 0; f < frames; f++) {
                double[] before = arm.getJointValues();
                StepStatus status = arm.moveToTarget();
                double[] after = arm.getJointValues();
                for (int j = 0; j < before.length; j++) {
                    largest = Math.max(largest, Math.abs(after[j] - before[j]) / arm.getJointVelocityLimit(j));
                }
                if (status == StepStatus.REACHED) {
                    reached++;
                    break;
                }
            }
        }
        return new double[] {largest, reached};
    }

    @Test
    void aFrameMovesNoJointFasterThanItsLimitAndTheTargetsAreStillReached() {
        JointSystem arm = Robots.ur5();
        assertEquals(3.15, arm.getJointVelocityLimit(0), 0, "the URDF's <limit velocity>");
        arm.setFrameTime(0.01);
        double[] limited = follow(arm, 10, 3000);
        assertTrue(limited[0] <= 0.01 * (1 + 1e-9), "seconds of motion a frame over the limit: " + limited[0]);
        assertEquals(10, limited[1], 0, "every target reached");
        JointSystem free = Robots.ur5();
        double[] unlimited = follow(free, 10, 3000);
        assertTrue(unlimited[0] > 0.05, "without a frame time, frames move up to 45°: " + unlimited[0]);
    }

    @Test
    void aLimitSetByHandBindsThatJointAlone() {
        JointSystem arm = Robots.ur5();
        arm.setFrameTime(0.02);
        arm.setJointVelocityLimit(1, 0.5);
        assertEquals(0.5, arm.getJointVelocityLimit(1), 0);
        Random random = new Random(8);
        IkSolver solver = arm.newSolver();
        arm.setDesiredEndEffectorPos(solver.getEndEffectorPos(Robots.randomValues(random, solver)));
        for (int f = 0; f < 200; f++) {
            double before = arm.getJointValues()[1];
            arm.moveToTarget();
            assertTrue(Math.abs(arm.getJointValues()[1] - before) <= 0.5 * 0.02 * (1 + 1e-9), "frame " + f);
        }
        assertThrows(IllegalArgumentException.class, () -> arm.setJointVelocityLimit(1, 0));
        assertThrows(IllegalArgumentException.class, () -> arm.setFrameTime(-1));
    }

    @Test
    void aUrdfVelocityOfZeroIsNoLimitAndANegativeOneIsRefused() throws Exception {
        String body = UrdfText.links("base", "a") + UrdfText.joint("j", "revolute", "base", "a", UrdfText.axis(0, 0, 1)
                + "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"0\"/>");
        JointSystem zero = JointSystem.fromUrdf(UrdfText.write(folder, "zero.urdf", body), "base", "a");
        assertEquals(Double.POSITIVE_INFINITY, zero.getJointVelocityLimit(0));
        Path negative = UrdfText.write(folder, "negative.urdf", body.replace("velocity=\"0\"", "velocity=\"-2\""));
        UrdfException e = assertThrows(UrdfException.class, () -> JointSystem.fromUrdf(negative, "base", "a"));
        assertTrue(e.getMessage().contains("velocity -2"), e.getMessage());
    }
}
