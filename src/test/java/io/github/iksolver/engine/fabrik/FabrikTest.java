package io.github.iksolver.engine.fabrik;

import io.github.iksolver.engine.goals.EffectorGoal;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.step.TaskStepper;
import io.github.iksolver.ik.BallJoint;
import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.EngineAccess;
import io.github.iksolver.ik.Goal;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.SolverMethod;
import io.github.iksolver.ik.StepStatus;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.MainLoopRuns;
import io.github.iksolver.testing.RandomChains;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** FABRIK: its passes alone reach what an unconstrained chain can; with limits, goals of every kind, trees. */
public class FabrikTest {
    /** A chain of {@code bones} ball joints of length 1, each within {@code cone}. */
    /** One goal, a position within {@code tolerance}: the fast passes' kind. */
    public static GoalSet positionGoal(double x, double y, double z, double tolerance) {
        GoalSet goals = new GoalSet();
        EffectorGoal target = new EffectorGoal();
        target.setPosition(x, y, z, tolerance);
        goals.setOnly(target);
        return goals;
    }

    /** Random rotations within a circular cone of {@code degrees}, any twist within ±{@code twist}. */
    public static void randomPose(JointSystem system, Random random, double degrees) {
        for (Bone bone : system.getBones()) {
            double swing = Math.toRadians(degrees) * Math.sqrt(random.nextDouble());
            double azimuth = 2 * Math.PI * random.nextDouble();
            bone.setJointRotation(new Quaternion(Vector3f.of(0, Math.cos(azimuth), Math.sin(azimuth)), (float) swing));
        }
    }

    /**
     * FABRIK passes alone (no plans, no step clamp) from the straight pose; whether the goals were reached within 200.
     */
    private static boolean passesReach(JointSystem system) {
        KinematicTree chain = EngineAccess.chainOf(system.getRoot());
        TaskStepper stepper = new TaskStepper();
        Fabrik fabrik = new Fabrik();
        Point3Df p = system.getDesiredEndEffectorPos();
        GoalSet goals = positionGoal(p.getX(), p.getY(), p.getZ(), system.getTolerance());
        chain.setValues(new double[chain.size()]);
        for (int pass = 0; pass < 200; pass++) {
            TaskStepper.Outcome outcome = fabrik.pass(stepper.errors(), chain, goals, Double.POSITIVE_INFINITY,
                    1);
            if (outcome == TaskStepper.Outcome.WITHIN_TOLERANCE) {
                return true;
            }
            if (outcome == TaskStepper.Outcome.STALLED) {
                return false;
            }
        }
        return false;
    }

    @Test
    void passesAloneReachEveryReachableTargetOfAnUnconstrainedChain() {
        Random random = new Random(2030);
        for (int trial = 0; trial < 100; trial++) {
            JointSystem chain = RandomChains.balls(3 + random.nextInt(10), BallJoint.unlimited());
            randomPose(chain, random, 150);
            Point3Df target = chain.getEndEffectorPos();
            chain.setDesiredEndEffectorPos(target);
            assertTrue(passesReach(chain), "trial " + trial + ": " + target);
        }
    }

    @Test
    void theMainLoopReachesWhatDampedLeastSquaresReaches() {
        assertEquals(-1, MainLoopRuns.firstMissedBesideDampedLeastSquares(SolverMethod.FABRIK, 2031),
                "every target reached");
    }

    /**
     * The fast pass hands the engine the frames it computed, to be copied when read, and the world
     * axes to be computed when a Jacobian asks: after one pass or several (the later ones start
     * from what the pass left, not from the chain), and after a joint is then changed by hand,
     * every frame, axis, Jacobian column and the end are the forward kinematics of the values.
     */
    @Test
    void theFastPassesFramesAreTheForwardKinematicsOfItsValues() {
        Random random = new Random(2035);
        for (int trial = 0; trial < 30; trial++) {
            JointSystem chain = RandomChains.balls(8, BallJoint.cone(50).withTwist(-20, 30));
            randomPose(chain, random, 50);
            KinematicTree engine = EngineAccess.chainOf(chain.getRoot());
            BallChainFabrik pass = new BallChainFabrik();
            assertTrue(pass.fits(engine, positionGoal(0, 0, 0, 1e-6)));
            int passes = 1 + trial % 4;
            for (int i = 0; i < passes; i++) {
                pass.pass(engine, random.nextGaussian() * 4, random.nextGaussian() * 4, random.nextGaussian() * 4);
            }
            assertMatchesForwardKinematics(engine, "trial " + trial + " after " + passes + " passes");
            int joint = random.nextInt(engine.size());
            engine.setValue(joint, engine.value(joint) + 0.01);
            assertMatchesForwardKinematics(engine, "trial " + trial + " then joint " + joint + " changed");
        }
    }

    /**
     * A pass undone ({@link PassKeeper}'s save and restore) leaves the chain exactly as it was,
     * whether the values saved were the frames a pass handed over (nothing converted) or plain
     * values; and the next pass after it starts from there.
     */
    @Test
    void aPassUndoneLeavesTheChainAsItWas() {
        Random random = new Random(2036);
        for (int trial = 0; trial < 20; trial++) {
            JointSystem chain = RandomChains.balls(7, BallJoint.cone(40).withTwist(-30, 30));
            randomPose(chain, random, 40);
            KinematicTree engine = EngineAccess.chainOf(chain.getRoot());
            BallChainFabrik pass = new BallChainFabrik();
            assertTrue(pass.fits(engine, positionGoal(0, 0, 0, 1e-6)));
            boolean handedOver = trial % 2 == 0;
            if (handedOver) {
                pass.pass(engine, random.nextGaussian() * 3, random.nextGaussian() * 3, random.nextGaussian() * 3);
                assertTrue(engine.writtenChainFrames() != null, "the pass's frames held");
            } else {
                engine.setValue(0, engine.value(0));
                assertTrue(engine.writtenChainFrames() == null, "plain values");
            }
            KinematicTree.Saved saved = new KinematicTree.Saved();
            engine.save(saved);
            double[] before = new double[engine.size()];
            KinematicTree expected = engine.copy();
            expected.copyValuesTo(before);
            expected.update();
            pass.pass(engine, random.nextGaussian() * 3, random.nextGaussian() * 3, random.nextGaussian() * 3);
            engine.restore(saved);
            double[] after = new double[engine.size()];
            engine.copyValuesTo(after);
            String context = "trial " + trial + (handedOver ? ", frames handed over" : ", plain values");
            assertArrayEqualsExactly(before, after, context);
            assertMatchesForwardKinematics(engine, context);
            for (int c = 0; c < 3; c++) {
                assertEquals(expected.effector(0, c), engine.effector(0, c), 1e-12, context + ": the end");
            }
            pass.pass(engine, 1, 2, 3);
            assertMatchesForwardKinematics(engine, context + ", then a pass");
        }
    }

    private static void assertArrayEqualsExactly(double[] expected, double[] actual, String context) {
        for (int i = 0; i < expected.length; i++) {
            assertEquals(expected[i], actual[i], 0, context + ": value " + i);
        }
    }

    static void assertMatchesForwardKinematics(KinematicTree engine, String context) {
        double[] values = new double[engine.size()];
        engine.copyValuesTo(values);
        KinematicTree fresh = engine.copy();
        fresh.setValues(values);
        fresh.update();
        engine.update();
        int n = engine.size();
        for (int c = 0; c < 3; c++) {
            assertEquals(fresh.effector(0, c), engine.effector(0, c), 1e-9, context + ": the end");
            for (int r = 0; r < 3; r++) {
                assertEquals(fresh.effectorRotation(0, r, c), engine.effectorRotation(0, r, c), 1e-9,
                        context + ": the end's orientation");
            }
        }
        double[] expected = new double[3 * n];
        double[] actual = new double[3 * n];
        fresh.positionJacobian(expected, 3, 0);
        engine.positionJacobian(actual, 3, 0);
        for (int i = 0; i < 3 * n; i++) {
            assertEquals(expected[i], actual[i], 1e-9, context + ": Jacobian entry " + i);
        }
        for (int j = 0; j < n; j++) {
            for (int c = 0; c < 3; c++) {
                assertEquals(fresh.position(j, c), engine.position(j, c), 1e-9, context + ": position " + j);
                assertEquals(fresh.worldAxis(j, c), engine.worldAxis(j, c), 1e-9, context + ": axis " + j);
                for (int r = 0; r < 3; r++) {
                    assertEquals(fresh.rotation(j, r, c), engine.rotation(j, r, c), 1e-9, context + ": rotation " + j);
                }
            }
        }
    }

    @Test
    void conedChainsReachTargetsWithinTheirConesAndKeepThem() {
        Random random = new Random(2032);
        for (int trial = 0; trial < 40; trial++) {
            JointSystem chain = RandomChains.balls(10, BallJoint.cone(45));
            chain.setMethod(SolverMethod.FABRIK);
            randomPose(chain, random, 45);
            Point3Df target = chain.getEndEffectorPos();
            chain.setJointValues(new double[chain.getNumJoints()]);
            chain.setDesiredEndEffectorPos(target);
            assertEquals(StepStatus.REACHED, MainLoopRuns.run(chain), "trial " + trial + ": " + chain.getError());
        }
    }

    @Test
    void anOrientationGoalForTheLastBoneIsMet() {
        Random random = new Random(2033);
        for (int trial = 0; trial < 20; trial++) {
            JointSystem chain = RandomChains.balls(6, BallJoint.cone(60));
            chain.setMethod(SolverMethod.FABRIK);
            randomPose(chain, random, 60);
            Point3Df position = chain.getEndEffectorPos();
            Quaternion orientation = chain.getEndEffectorOrientation();
            chain.setJointValues(new double[chain.getNumJoints()]);
            chain.setDesiredEndEffectorPose(position, orientation);
            assertEquals(StepStatus.REACHED, MainLoopRuns.run(chain), "trial " + trial + ": " + chain.getError()
                    + ", " + chain.getOrientationError());
            assertTrue(chain.getOrientationError() <= Goal.DEFAULT_ANGLE_TOLERANCE,
                    "the last bone's direction and twist");
        }
    }

    @Test
    void aTreeWithTwoEffectorsReachesBoth() {
        Random random = new Random(2034);
        for (int trial = 0; trial < 20; trial++) {
            Bone root = new Bone(Point3Df.ORIGIN, 1, BallJoint.cone(60));
            Bone spine = new Bone(root, 1, BallJoint.cone(60));
            Bone left = new Bone(new Bone(spine, 1, BallJoint.cone(60)), 1, BallJoint.cone(60));
            Bone right = new Bone(new Bone(spine, 1, BallJoint.cone(60)), 1, BallJoint.cone(60));
            JointSystem tree = new JointSystem(root);
            tree.setMethod(SolverMethod.FABRIK);
            randomPose(tree, random, 60);
            Point3Df leftTarget = tree.getEndEffectorPos(left);
            Point3Df rightTarget = tree.getEndEffectorPos(right);
            tree.setJointValues(new double[tree.getNumJoints()]);
            tree.setDesiredEndEffectorPos(left, leftTarget);
            tree.setDesiredEndEffectorPos(right, rightTarget);
            assertEquals(StepStatus.REACHED, MainLoopRuns.run(tree), "trial " + trial);
            assertTrue(tree.getError(left) <= tree.getTolerance() && tree.getError(right) <= tree.getTolerance());
        }
    }
}
