package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.FollowingScenarios;
import io.github.iksolver.testing.RandomChains;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * What every {@link SolverMethod} promises, run for each constant (a new method is held to it the
 * moment it exists): limits kept after every frame and solve, the per-frame clamp, reachable
 * targets reached, nothing but finite values whatever the target, and the same frames on a second
 * run. Each property on random 3D chains of 4 to 10 bones within ±90°, targets reachable and not,
 * each set where the last left the chain.
 */
class SolverMethodConformanceTest {
    /** Float rounding's slack on a bound the documentation states exactly. */
    private static final double SLACK = 1e-6;
    private static final int FRAMES = 600;

    /** Chains within ±90°: limits that bind, unlike the ±180° of the benchmark chains. */
    private static List<JointSystem> chains(SolverMethod method, long seed, int count) {
        Random random = new Random(seed);
        List<JointSystem> chains = new ArrayList<>();
        for (int c = 0; c < count; c++) {
            JointSystem chain = RandomChains.chain(random, 4 + random.nextInt(7));
            for (Bone bone : chain.getBones()) {
                bone.setAngleConstraint(-90, 90);
            }
            chain.setMethod(method);
            chains.add(chain);
        }
        return chains;
    }

    /** Where the end effector is in a random pose within the limits; the chain's pose is kept. */
    private static Point3Df reachable(Random random, JointSystem chain) {
        double[] kept = chain.getJointValues();
        double[] pose = new double[kept.length];
        for (int i = 0; i < pose.length; i++) {
            Bone bone = chain.get(i);
            pose[i] = Math.toRadians(bone.getMinAngle() + random.nextDouble() * (bone.getMaxAngle()
                    - bone.getMinAngle()));
        }
        chain.setJointValues(pose);
        Point3Df target = chain.getEndEffectorPos();
        chain.setJointValues(kept);
        return target;
    }

    /** A target: reachable (a pose within the limits), out of reach, or at the root, in turn. */
    private static Point3Df target(Random random, JointSystem chain, int i) {
        switch (i % 3) {
            case 0:
                return reachable(random, chain);
            case 1:
                return RandomChains.direction(random, 1.5 * chain.getMaxReach());
            default:
                return chain.getRoot().getJointPos();
        }
    }

    /** Whether a frame of {@code method} is one Jacobian step (J+, JT, DLS, SDLS), not a pass. */
    private static boolean movesByJacobianSteps(SolverMethod method) {
        return method != SolverMethod.CYCLIC_COORDINATE_DESCENT && method != SolverMethod.FABRIK;
    }

    private static void assertWithinLimits(JointSystem chain, String where) {
        for (int i = 0; i < chain.getNumJoints(); i++) {
            Bone bone = chain.get(i);
            double angle = bone.getJointAngle();
            assertTrue(Double.isFinite(angle), where + ": joint " + i + " is " + angle);
            assertTrue(angle >= bone.getMinAngle() - SLACK && angle <= bone.getMaxAngle() + SLACK,
                    where + ": joint " + i + " at " + angle + "°, limits " + bone.getMinAngle() + ".."
                            + bone.getMaxAngle());
        }
    }

    @ParameterizedTest
    @EnumSource(SolverMethod.class)
    void everyFrameKeepsTheLimitsTheClampAndFiniteValues(SolverMethod method) {
        Random random = new Random(7);
        for (JointSystem chain : chains(method, 11, 12)) {
            double clamp = chain.getMaxStepFraction() * chain.getMaxReach();
            for (int t = 0; t < 6; t++) {
                chain.setDesiredEndEffectorPos(target(random, chain, t));
                StepStatus status = StepStatus.MOVING;
                for (int f = 0; f < FRAMES && status == StepStatus.MOVING; f++) {
                    Point3Df before = chain.getEndEffectorPos();
                    double[] valuesBefore = chain.getJointValues();
                    status = chain.moveToTarget();
                    String where = method + ", target " + t + ", frame " + f;
                    assertWithinLimits(chain, where);
                    if (movesByJacobianSteps(method)) {
                        // A Jacobian step's error is clamped, so is the motion; CCD and FABRIK clamp their
                        // aim, and a pass may carry the effector past it (documented).
                        assertTrue(before.distance(chain.getEndEffectorPos()) <= clamp * (1 + SLACK),
                                where + ": moved " + before.distance(chain.getEndEffectorPos()) + ", clamp " + clamp);
                    }
                    if (method != SolverMethod.FABRIK) {
                        // FABRIK turns each joint exactly to follow its pass: no cap on a turn (documented).
                        double[] after = chain.getJointValues();
                        for (int j = 0; j < after.length; j++) {
                            assertTrue(Math.abs(after[j] - valuesBefore[j]) <= Math.PI / 4 + SLACK,
                                    where + ": joint " + j + " turned " + Math.toDegrees(after[j] - valuesBefore[j]));
                        }
                    }
                }
            }
        }
    }

    @ParameterizedTest
    @EnumSource(SolverMethod.class)
    void theMainLoopReachesReachableTargets(SolverMethod method) {
        FollowingScenarios.Scenario scenario = FollowingScenarios.randomChains(new Random(5), 20, 10);
        FollowingScenarios.Result result = FollowingScenarios.run(scenario, chain -> {
            chain.setMethod(method);
            chain.moveToTarget();
        });
        // Every method reaches every target but a few of JT's slow ones within 600 frames.
        int targets = scenario.targets().size();
        assertTrue(result.reached() >= targets * 99 / 100, method + ": " + result.reached() + " of " + targets);
    }

    @ParameterizedTest
    @EnumSource(SolverMethod.class)
    void solveReachesReachableTargetsWithinTheLimits(SolverMethod method) {
        Random random = new Random(13);
        int reached = 0;
        int trials = 0;
        for (JointSystem chain : chains(method, 17, 40)) {
            chain.setDesiredEndEffectorPos(reachable(random, chain));
            SolveResult result = chain.solve();
            assertWithinLimits(chain, method + " solve");
            assertTrue(Double.isFinite(result.positionError()), method + ": " + result);
            assertEquals(result.converged(), chain.getError() <= chain.getTolerance(), method + ": " + result);
            reached += result.converged() ? 1 : 0;
            trials++;
        }
        assertEquals(trials, reached, method + ": solve() reaches every reachable target");
    }

    @ParameterizedTest
    @EnumSource(SolverMethod.class)
    void hostileTargetsGiveFiniteValuesWithinTheLimits(SolverMethod method) {
        Point3Df[] hostile = {new Point3Df(1e9f, -1e9f, 1e9f), Point3Df.ORIGIN, new Point3Df(0, 0, 1e-30f),
            new Point3Df(3.4e38f, 0, 0)};
        for (JointSystem chain : chains(method, 19, 4)) {
            for (Point3Df target : hostile) {
                chain.setDesiredEndEffectorPos(target);
                for (int f = 0; f < 50; f++) {
                    chain.moveToTarget();
                }
                assertWithinLimits(chain, method + " frames toward " + target);
                chain.solve();
                assertWithinLimits(chain, method + " solve toward " + target);
            }
        }
    }

    @ParameterizedTest
    @EnumSource(SolverMethod.class)
    void theSameSequenceGivesTheSameFramesToTheBit(SolverMethod method) {
        double[][] first = trajectory(method);
        double[][] second = trajectory(method);
        assertEquals(first.length, second.length);
        for (int f = 0; f < first.length; f++) {
            assertArrayEquals(first[f], second[f], method + ", frame " + f + ": " + Arrays.toString(first[f]));
        }
    }

    /** Every frame's joint values over a sequence of targets, on a fresh chain. */
    private static double[][] trajectory(SolverMethod method) {
        JointSystem chain = chains(method, 23, 1).get(0);
        Random random = new Random(29);
        List<double[]> frames = new ArrayList<>();
        for (int t = 0; t < 6; t++) {
            chain.setDesiredEndEffectorPos(target(random, chain, t));
            for (int f = 0; f < 120; f++) {
                chain.moveToTarget();
                frames.add(chain.getJointValues());
            }
        }
        return frames.toArray(new double[0][]);
    }
}
