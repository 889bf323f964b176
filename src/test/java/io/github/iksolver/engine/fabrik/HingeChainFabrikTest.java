package io.github.iksolver.engine.fabrik;

import io.github.iksolver.engine.goals.EffectorGoal;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.step.TaskStepper;
import io.github.iksolver.ik.BallJoint;
import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.EngineAccess;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The fast FABRIK pass for revolute chains against the general pass, hand-computed limits and the forward kinematics.
 */
class HingeChainFabrikTest {
    /** Random axes (coordinate axes either way, and any), random link offsets, continuous or limited. */
    private static KinematicTree randomChain(Random random, int joints, boolean limited) {
        KinematicTree chain = new KinematicTree();
        for (int j = 0; j < joints; j++) {
            double[] axis = randomAxis(random);
            double tx = j == 0 ? random.nextGaussian() : 0.2 + random.nextDouble();
            double ty = j == 0 ? random.nextGaussian() : 0.3 * random.nextGaussian();
            double tz = j == 0 ? random.nextGaussian() : 0.3 * random.nextGaussian();
            double low = -Math.PI * (0.2 + 0.7 * random.nextDouble());
            double high = Math.PI * (0.2 + 0.7 * random.nextDouble());
            double initial = limited ? low
                    + (high - low) * random.nextDouble() : Math.PI * (2 * random.nextDouble() - 1);
            chain.add(j - 1, limited ? KinematicTree.REVOLUTE : KinematicTree.CONTINUOUS, null, tx, ty, tz, axis[0],
                    axis[1], axis[2], initial, limited ? low : Double.NEGATIVE_INFINITY,
                    limited ? high : Double.POSITIVE_INFINITY);
        }
        chain.setTip(null, 0.5 + random.nextDouble(), 0.2 * random.nextGaussian(), 0.2 * random.nextGaussian());
        return chain;
    }

    private static double[] randomAxis(Random random) {
        int kind = random.nextInt(4);
        if (kind < 3) {
            double[] axis = new double[3];
            axis[kind] = random.nextBoolean() ? 1 : -1;
            return axis;
        }
        double x = random.nextGaussian();
        double y = random.nextGaussian();
        double z = random.nextGaussian();
        double norm = Math.sqrt(x * x + y * y + z * z);
        return new double[] {x / norm, y / norm, z / norm};
    }

    private static GoalSet goal(double x, double y, double z) {
        return FabrikTest.positionGoal(x, y, z, 1e-9);
    }

    /**
     * The fast pass sets every angle the general pass does (exact turns about each axis, through
     * the engine, one joint at a time, each the shortest turn clamped into its limits): the same
     * sweeps by other means, unlimited or limited.
     * The general pass is made to serve by a second effector on the same tip, which the fast pass
     * does not take.
     */
    @Test
    void setsTheAnglesOfTheGeneralPass() {
        Random random = new Random(4101);
        int compared = 0;
        for (int trial = 0; trial < 200; trial++) {
            KinematicTree fast = randomChain(random, 2 + random.nextInt(12), trial % 2 == 1);
            KinematicTree general = fast.copy();
            general.addEffector(general.size() - 1, null, fast.tipTranslation(0, 0), fast.tipTranslation(0, 1),
                    fast.tipTranslation(0, 2));
            general.addEffector(general.size() - 1, null, fast.tipTranslation(0, 0), fast.tipTranslation(0, 1),
                    fast.tipTranslation(0, 2));
            GoalSet goals = goal(3 * random.nextGaussian(), 3 * random.nextGaussian(), 3 * random.nextGaussian());
            HingeChainFabrik pass = new HingeChainFabrik();
            assertTrue(pass.fits(fast, goals));
            assertFalse(new HingeChainFabrik().fits(general, goals), "two effectors take the general pass");
            EffectorGoal aim = goals.get(0);
            fast.update();
            pass.pass(fast, aim.x, aim.y, aim.z);
            TaskStepper stepper = new TaskStepper();
            Fabrik fabrik = new Fabrik();
            TaskStepper.Outcome outcome = fabrik.pass(stepper.errors(), general, goals,
                    Double.POSITIVE_INFINITY, 1);
            if (outcome == TaskStepper.Outcome.STALLED) {
                // The general pass left the error larger and was undone: no pose to compare.
                continue;
            }
            compared++;
            for (int j = 0; j < fast.size(); j++) {
                double difference = KinematicTree.wrap(fast.value(j) - general.value(j));
                assertEquals(0, difference, 1e-9, "trial " + trial + ", joint " + j);
            }
        }
        assertTrue(compared >= 150, compared + " of 200 compared");
    }

    /**
     * One joint about +Z, limits ±90°, its link along +X, at a starting angle: an aim it cannot
     * point at stops it at the limit the short way round meets first, so that from near one limit
     * it stays on that side even where the other limit would point better.
     */
    @Test
    void anAimBeyondALimitStopsAtTheLimitTheShortWayMeetsFirst() {
        double[][] cases = {{0, -160, -90}, {0, 160, 90}, {0, -100, -90}, {0, 100, 90}, {0, 45, 45}, {0, -179, -90},
            {0, 179, 90}, {-80, 170, -90}, {80, -170, 90}, {-89, 100, -90}, {60, -95, -90}};
        for (double[] c : cases) {
            KinematicTree chain = new KinematicTree();
            chain.add(-1, KinematicTree.REVOLUTE, null, 0, 0, 0, 0, 0, 1, Math.toRadians(c[0]), -Math.PI / 2,
                    Math.PI / 2);
            chain.setTip(null, 1, 0, 0);
            double angle = Math.toRadians(c[1]);
            HingeChainFabrik pass = new HingeChainFabrik();
            assertTrue(pass.fits(chain, goal(0, 0, 0)));
            pass.pass(chain, 2 * Math.cos(angle), 2 * Math.sin(angle), 0);
            assertEquals(Math.toRadians(c[2]), chain.value(0), 1e-12, "from " + c[0] + "°, aim at " + c[1] + "°");
        }
    }

    /**
     * Bones shorter than 1e-150 (the squares of their distances underflow toward the subnormals,
     * where a reciprocal overflows) and of zero length: every fast pass, of hinges and of balls,
     * leaves finite values and positions.
     */
    @Test
    void vanishingBonesLeaveEveryValueFinite() {
        for (double tiny : new double[] {1e-150, 1e-160, 0}) {
            Bone hinge = new Bone(Point3Df.ORIGIN, tiny, 0, Vector3f.UNIT_Z);
            Bone ball = new Bone(Point3Df.ORIGIN, tiny, BallJoint.cone(30));
            Bone lastHinge = hinge;
            Bone lastBall = ball;
            for (int i = 0; i < 4; i++) {
                lastHinge = new Bone(lastHinge, i == 3 ? 1 : tiny, 0, i % 2 == 0 ? Vector3f.UNIT_Y
                        : Vector3f.UNIT_Z);
                lastBall = new Bone(lastBall, i == 3 ? 1 : tiny, BallJoint.cone(30));
            }
            for (KinematicTree chain : new KinematicTree[] {EngineAccess.chainOf(hinge),
                    EngineAccess.chainOf(ball)}) {
                HingeChainFabrik hinges = new HingeChainFabrik();
                BallChainFabrik balls = new BallChainFabrik();
                GoalSet goals = goal(0, 0, 0);
                for (int pass = 0; pass < 5; pass++) {
                    double x = 0.3 * pass - 0.5;
                    if (hinges.fits(chain, goals)) {
                        hinges.pass(chain, x, 0.7, -0.2);
                    } else {
                        assertTrue(balls.fits(chain, goals));
                        balls.pass(chain, x, 0.7, -0.2);
                    }
                    chain.update();
                    for (int j = 0; j < chain.size(); j++) {
                        assertTrue(Double.isFinite(chain.value(j)), "length " + tiny + ", joint " + j + " value");
                        for (int c = 0; c < 3; c++) {
                            assertTrue(Double.isFinite(chain.position(j, c)), "length " + tiny + ", joint " + j);
                        }
                    }
                    assertTrue(Double.isFinite(chain.effector(0)), "length " + tiny + ": the end");
                }
            }
        }
    }

    /**
     * A joint that may turn beyond a half turn either way takes the general pass: an angle made from its cosine and
     * sine could not be told from the same angle a turn later.
     */
    @Test
    void limitsBeyondAHalfTurnTakeTheGeneralPass() {
        KinematicTree chain = new KinematicTree();
        chain.add(-1, KinematicTree.REVOLUTE, null, 0, 0, 0, 0, 0, 1, 0, -Math.PI, Math.PI);
        chain.setTip(null, 1, 0, 0);
        assertTrue(new HingeChainFabrik().fits(chain, goal(1, 0, 0)), "±180° fits");
        chain.setLimits(0, -2 * Math.PI, 0.5);
        assertFalse(new HingeChainFabrik().fits(chain, goal(1, 0, 0)), "−360°..29° does not");
    }

    /**
     * The pass hands the engine the frames it made: after one pass or several (the later ones
     * start from what it left) and after a joint is changed by hand, every frame, world axis,
     * Jacobian column and the end are the forward kinematics of the values; and every value is
     * within its limits.
     */
    @Test
    void itsFramesAreTheForwardKinematicsOfItsValues() {
        Random random = new Random(4102);
        for (int trial = 0; trial < 60; trial++) {
            KinematicTree chain = randomChain(random, 2 + random.nextInt(12), trial % 2 == 0);
            HingeChainFabrik pass = new HingeChainFabrik();
            assertTrue(pass.fits(chain, goal(0, 0, 0)));
            int passes = 1 + trial % 4;
            for (int i = 0; i < passes; i++) {
                pass.pass(chain, 3 * random.nextGaussian(), 3 * random.nextGaussian(), 3 * random.nextGaussian());
                for (int j = 0; j < chain.size(); j++) {
                    assertTrue(chain.value(j) >= chain.minimum(j) && chain.value(j) <= chain.maximum(j),
                            "trial " + trial + ", joint " + j + " within its limits");
                }
            }
            FabrikTest.assertMatchesForwardKinematics(chain, "trial " + trial + " after " + passes + " passes");
            int joint = random.nextInt(chain.size());
            chain.setValue(joint, chain.value(joint) * 0.5);
            FabrikTest.assertMatchesForwardKinematics(chain, "trial " + trial + " then joint " + joint + " changed");
        }
    }
}
