package io.github.iksolver.engine.step;

import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.SolverMethod;
import io.github.iksolver.ik.StepStatus;
import io.github.iksolver.math.Matrix;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.MainLoopRuns;
import io.github.iksolver.testing.RandomChains;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** SDLS (Buss and Kim 2005): its step against hand-computed and independent expectations, and its reach. */
class SelectiveDampingTest {
    /** A step system of one 3-row goal over the given columns (three values a joint), every joint free. */
    private static StepEquations system(double[][] columns, double... error) {
        StepEquations system = new StepEquations();
        system.resize(columns.length, 3);
        for (int j = 0; j < columns.length; j++) {
            System.arraycopy(columns[j], 0, system.columns, 3 * j, 3);
        }
        System.arraycopy(error, 0, system.residual, 0, 3);
        system.freeAll();
        return system;
    }

    @Test
    void aDirectionThatNeedsMoreThanTheClampIsClampedAndTheOtherIsNot() {
        // J = [[0.05, 0], [0, 2], [0, 0]]: σ = 0.05 along x (joint 0), 2 along y (joint 1).
        // N = 1, ρ = (0.05, 2), M = ρ_j |v_j| / σ = 1: γ = 45° for both. e = (0.1, 0.4, 0):
        // joint 0 would turn 0.1 / 0.05 = 2 rad, clamped to π/4; joint 1 turns 0.4 / 2 = 0.2.
        StepEquations system = system(new double[][] {{0.05, 0, 0}, {0, 2, 0}}, 0.1, 0.4, 0);
        SelectivelyDampedRule.INSTANCE.direction(system, 0);
        assertEquals(Math.PI / 4, Math.abs(system.delta[0]), 1e-12);
        assertEquals(0.2, Math.abs(system.delta[1]), 1e-12);
        assertTrue(system.delta[0] > 0 && system.delta[1] > 0, "toward the error");
    }

    @Test
    void whereNoClampBindsTheStepIsThePseudoinverses() {
        Random random = new Random(5);
        for (int trial = 0; trial < 50; trial++) {
            double[][] columns = new double[5][3];
            double[] entries = new double[15];
            for (int j = 0; j < 5; j++) {
                for (int a = 0; a < 3; a++) {
                    columns[j][a] = random.nextGaussian();
                    entries[a * 5 + j] = columns[j][a];
                }
            }
            double[] e = {1e-3 * random.nextGaussian(), 1e-3 * random.nextGaussian(), 1e-3 * random.nextGaussian()};
            StepEquations system = system(columns, e);
            SelectivelyDampedRule.INSTANCE.direction(system, 0);
            Matrix expected = Matrix.ofRowMajor(3, 5, entries).pseudoInverse().multiply(Matrix.ofRowMajor(3, 1, e));
            for (int j = 0; j < 5; j++) {
                assertEquals(expected.get(j, 0), system.delta[j], 1e-9 * (1 + Math.abs(expected.get(j, 0))),
                        "trial " + trial + ", joint " + j);
            }
        }
    }

    @Test
    void aStraightArmPushedAlongItselfTakesNoWildStep() {
        Bone root = new Bone(Point3Df.ORIGIN, 2, 0, Vector3f.UNIT_Y);
        Bone b1 = new Bone(root, 3, 1e-6, Vector3f.UNIT_Y);
        new Bone(b1, 2, 0, Vector3f.UNIT_Y);
        JointSystem arm = new JointSystem(root);
        arm.setMethod(SolverMethod.SELECTIVELY_DAMPED_LEAST_SQUARES);
        for (Bone bone : arm.getBones()) {
            bone.setUnlimited();
        }
        double[] before = arm.getJointValues();
        arm.setDesiredEndEffectorPos(new Point3Df(6.5f, 0, 0.01f));
        arm.moveToTarget();
        double[] after = arm.getJointValues();
        for (int j = 0; j < before.length; j++) {
            assertTrue(Double.isFinite(after[j]) && Math.abs(after[j] - before[j]) <= Math.PI / 4 + 1e-12,
                    "joint " + j + " moved " + (after[j] - before[j]));
        }
    }

    @Test
    void everyJointChangeStaysWithinFortyFiveDegrees() {
        Random random = new Random(17);
        for (int trial = 0; trial < 200; trial++) {
            double[][] columns = new double[4][3];
            for (double[] column : columns) {
                for (int a = 0; a < 3; a++) {
                    column[a] = random.nextGaussian() * Math.pow(10, random.nextInt(5) - 3);
                }
            }
            StepEquations system = system(columns, random.nextGaussian(), random.nextGaussian(), random.nextGaussian());
            SelectivelyDampedRule.INSTANCE.direction(system, 0);
            for (int j = 0; j < 4; j++) {
                assertTrue(Math.abs(system.delta[j]) <= SelectiveDamping.MAX_CHANGE + 1e-12, trial + ": "
                        + system.delta[j]);
            }
        }
    }

    @Test
    void theMainLoopReachesWhatDampedLeastSquaresReaches() {
        Random random = new Random(2026);
        int reached = 0;
        for (int trial = 0; trial < 60; trial++) {
            JointSystem chain = RandomChains.chain(random, 3 + random.nextInt(6));
            Point3Df target = RandomChains.reachableTarget(random, chain);
            boolean dls = MainLoopRuns.follows(chain, SolverMethod.DAMPED_LEAST_SQUARES, target);
            boolean sdls = MainLoopRuns.follows(chain, SolverMethod.SELECTIVELY_DAMPED_LEAST_SQUARES, target);
            assertEquals(dls, sdls, "trial " + trial + ": DLS " + dls + ", SDLS " + sdls);
            reached += sdls ? 1 : 0;
        }
        assertEquals(60, reached, "every reachable target reached");
        JointSystem far = RandomChains.chain(random, 4);
        Point3Df beyond = new Point3Df(3 * far.getMaxReach(), 0, 0);
        assertEquals(MainLoopRuns.follows(far, SolverMethod.DAMPED_LEAST_SQUARES, beyond),
                MainLoopRuns.follows(far, SolverMethod.SELECTIVELY_DAMPED_LEAST_SQUARES, beyond));
        assertTrue(far.moveToTarget() == StepStatus.UNREACHABLE, "beyond the reach: the closest pose, said so");
    }

    @Test
    void aTreesFingertipsAndAUr5PoseAreReached() throws Exception {
        JointSystem hand = Robots.hand();
        hand.setMethod(SolverMethod.SELECTIVELY_DAMPED_LEAST_SQUARES);
        MainLoopRuns.reachableGoalsForEveryEffector(hand, 3);
        StepStatus status = MainLoopRuns.run(hand);
        for (Bone tip : hand.getEndEffectors()) {
            assertTrue(hand.getError(tip) <= hand.getTolerance(), tip.getName() + " " + hand.getError(tip));
        }

        JointSystem ur5 = Robots.ur5();
        ur5.setMethod(SolverMethod.SELECTIVELY_DAMPED_LEAST_SQUARES);
        ur5.setJointValues(new double[] {0.4, -1.1, 1.3, -0.6, 0.9, 0.2});
        Point3Df position = ur5.getEndEffectorPos();
        io.github.iksolver.math.Quaternion orientation = ur5.getEndEffectorOrientation();
        ur5.setJointValues(new double[6]);
        ur5.setDesiredEndEffectorPose(position, orientation);
        assertEquals(StepStatus.REACHED, MainLoopRuns.run(ur5), "the UR5's pose: " + ur5.getError() + ", "
                + ur5.getOrientationError());
    }
}
