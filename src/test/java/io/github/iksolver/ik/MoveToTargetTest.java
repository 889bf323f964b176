package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.testing.FollowingScenarios.Result;
import io.github.iksolver.testing.FollowingScenarios.Scenario;
import io.github.iksolver.testing.FollowingScenarios;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import java.util.Arrays;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The manual's main loop, one {@code moveToTarget()} a frame, never rests short of a reachable
 * target: the traps the plain Jacobian loop fell into (a joint pinned at a limit, a stretched arm
 * aimed along its own line) and sequences of targets as a user sets them.
 */
class MoveToTargetTest {
    private static final double MAX_JOINT_TURN = Math.PI / 4;

    /** Frames until reached, at most {@code limit}; -1 if not reached. */
    private static int framesToReach(JointSystem arm, int limit) {
        for (int frame = 1; frame <= limit; frame++) {
            if (arm.moveToTarget() == StepStatus.REACHED) {
                return frame;
            }
        }
        return -1;
    }

    @Test
    void theDemoArmWithItsOldLimitsGetsOutOfTheTrapsSeenInTheWindow() {
        JointSystem arm = FollowingScenarios.planarArm(new double[] {2, 3, 2}, 180);
        for (Point3Df target : new Point3Df[] {new Point3Df(3.86f, 0, 0.66f), new Point3Df(-1.74f, 0, 2.96f),
            new Point3Df(4.31f, 0, -3.02f), new Point3Df(0, 0, 0), new Point3Df(-7, 0, 0)}) {
            arm.setDesiredEndEffectorPos(target);
            int frames = framesToReach(arm, FollowingScenarios.MAX_FRAMES);
            assertTrue(frames > 0, target + " reached, error " + arm.getError());
            assertTrue(arm.getError() <= arm.getTolerance());
            for (int j = 0; j < 3; j++) {
                float angle = arm.getJointAngle(j);
                assertTrue(angle >= -180 && angle <= 180, "joint " + j + " within its limits: " + angle);
            }
        }
    }

    @Test
    void aStraightArmAimedAlongItsOwnLineHeadsStraightForASolutionWithoutOscillating() {
        JointSystem arm = FollowingScenarios.planarArm(new double[] {2, 3, 2}, 180);
        arm.setDesiredEndEffectorPos(new Point3Df(-3, 0, 0));
        double[][] values = new double[FollowingScenarios.MAX_FRAMES + 1][];
        values[0] = arm.getJointValues();
        int frames = 0;
        StepStatus status = StepStatus.MOVING;
        while (status != StepStatus.REACHED && frames < FollowingScenarios.MAX_FRAMES) {
            status = arm.moveToTarget();
            values[++frames] = arm.getJointValues();
        }
        assertEquals(StepStatus.REACHED, status, "error " + arm.getError());
        assertTrue(frames > 3, "travelled, not jumped: " + frames + " frames");
        // The Jacobian is blind here (every column is normal to the error), so the whole way is one
        // straight line in joint space: each joint turns one way only.
        for (int j = 0; j < 3; j++) {
            int sign = 0;
            for (int f = 1; f <= frames; f++) {
                double change = values[f][j] - values[f - 1][j];
                assertTrue(Math.abs(change) <= MAX_JOINT_TURN + 1e-12, "at most 45° a frame");
                int s = (int) Math.signum(change);
                assertTrue(sign == 0 || s == 0 || s == sign, "joint " + j + " turned back at frame " + f);
                sign = s == 0 ? sign : s;
            }
        }
        double[] rest = arm.getJointValues();
        for (int f = 0; f < 10; f++) {
            assertEquals(StepStatus.REACHED, arm.moveToTarget());
        }
        assertArrayEquals(rest, arm.getJointValues(), 0, "at the target the arm stays still");
    }

    @Test
    void sequencesOfReachableTargetsAreAllReachedWithBoundedFrames() {
        Scenario[] scenarios = {
            FollowingScenarios.demoArm(new Random(1), 60, false),
            FollowingScenarios.demoArm(new Random(2), 60, true),
            FollowingScenarios.manualArm(new Random(3), 60),
            FollowingScenarios.randomChains(new Random(4), 8, 8),
            FollowingScenarios.straightChains(new Random(5), 10, 2),
        };
        for (Scenario scenario : scenarios) {
            Result result = FollowingScenarios.run(scenario, JointSystem::moveToTarget);
            assertEquals(scenario.targets().size(), result.reached(), scenario.name() + ": frames "
                    + Arrays.toString(result.frames()));
            assertTrue(result.maxDisplacement() <= JointSystem.DEFAULT_MAX_STEP_FRACTION * (1 + 1e-9),
                    scenario.name() + ": the end effector moved " + result.maxDisplacement()
                            + " of the reach in a frame");
            assertTrue(result.maxJointTurn() <= MAX_JOINT_TURN + 1e-9, scenario.name() + ": a joint turned "
                    + result.maxJointTurn() + " rad in a frame");
        }
    }

    @Test
    void theSameSequenceGivesBitIdenticalPoses() {
        double[][] finals = new double[2][];
        for (int run = 0; run < 2; run++) {
            Scenario scenario = FollowingScenarios.randomChains(new Random(11), 3, 6);
            FollowingScenarios.run(scenario, JointSystem::moveToTarget);
            finals[run] = scenario.systems().get(2).getJointValues();
        }
        assertArrayEquals(finals[0], finals[1], 0);
    }

    @Test
    void anUnreachableTargetLeavesTheArmAtRestStretchedTowardIt() {
        JointSystem arm = FollowingScenarios.planarArm(new double[] {2, 3, 2}, 180);
        Point3Df target = new Point3Df(-6, 0, 8);
        arm.setDesiredEndEffectorPos(target);
        StepStatus status = StepStatus.MOVING;
        int frames = 0;
        while (status == StepStatus.MOVING && frames++ < FollowingScenarios.MAX_FRAMES) {
            status = arm.moveToTarget();
        }
        assertEquals(StepStatus.UNREACHABLE, status);
        assertEquals(10 - 7, arm.getError(), 1e-4, "as close as the reach allows");
        double[] rest = arm.getJointValues();
        for (int f = 0; f < 20; f++) {
            assertEquals(StepStatus.UNREACHABLE, arm.moveToTarget());
        }
        assertArrayEquals(rest, arm.getJointValues(), 0, "at rest");
        arm.setDesiredEndEffectorPos(new Point3Df(0, 0, 3));
        assertEquals(StepStatus.MOVING, arm.moveToTarget(), "a new target sets it going again");
    }

    @Test
    void aPoseTargetOnARobotIsReachedFrameByFrame() {
        JointSystem panda = Robots.panda();
        Random random = new Random(7);
        IkSolver forward = panda.newSolver();
        for (int t = 0; t < 5; t++) {
            double[] values = Robots.randomValues(random, forward);
            Point3Df position = forward.getEndEffectorPos(values);
            Quaternion orientation = forward.getEndEffectorOrientation(values);
            panda.setDesiredEndEffectorPose(position, orientation);
            assertTrue(framesToReach(panda, FollowingScenarios.MAX_FRAMES) > 0, "pose " + t + ": error "
                    + panda.getError() + " m, " + panda.getOrientationError() + " rad");
        }
    }
}
