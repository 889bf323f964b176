package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.RandomChains;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

class UnreachableAndSingularTest {
    private static JointSystem planarArm() {
        Bone root = new Bone(Point3Df.ORIGIN, 2, 0, Vector3f.UNIT_Y);
        Bone b1 = new Bone(root, 3, 0, Vector3f.UNIT_Y);
        Bone b2 = new Bone(b1, 2, 0, Vector3f.UNIT_Y);
        for (Bone bone : new Bone[] {root, b1, b2}) {
            bone.setAngleConstraint(-180, 180);
        }
        return new JointSystem(root);
    }

    /** A zero-length root about Y then a bone about Z: a two-axis joint at the base that can point anywhere. */
    private static JointSystem pointingArm() {
        Bone yaw = new Bone(Point3Df.ORIGIN, 0, 0, Vector3f.UNIT_Y);
        Bone pitch = new Bone(yaw, 1, 0, Vector3f.UNIT_Z);
        Bone b2 = new Bone(pitch, 1, 0, new Vector3f(1, 1, 0));
        Bone b3 = new Bone(b2, 1, 0, new Vector3f(0, 1, 1));
        for (Bone bone : new Bone[] {yaw, pitch, b2, b3}) {
            bone.setAngleConstraint(-180, 180);
        }
        return new JointSystem(yaw);
    }

    private static void moveUntilRest(JointSystem arm, int steps) {
        for (int i = 0; i < steps; i++) {
            arm.moveToTarget();
        }
    }

    @Test
    void anUnreachableTargetInThePlaneLeavesThePlanarArmStretchedTowardIt() {
        JointSystem arm = planarArm();
        Point3Df target = new Point3Df(-6, 0, 8);
        arm.setDesiredEndEffectorPos(target);
        moveUntilRest(arm, 2000);
        assertEquals(10 - 7, arm.getError(), 1e-4);
        arm.setJointValues(new double[3]);
        SolveResult result = arm.solve();
        assertFalse(result.converged());
        assertEquals(3, result.error(), 1e-4);
        assertEquals(3, arm.getError(), 1e-4);
    }

    @Test
    void anUnreachableTargetAnywhereLeavesTheTwoAxisArmPointingAtIt() {
        JointSystem arm = pointingArm();
        Point3Df target = new Point3Df(2, 3, -4);
        double optimum = Math.sqrt(29) - 3;
        arm.setDesiredEndEffectorPos(target);
        moveUntilRest(arm, 3000);
        assertEquals(optimum, arm.getError(), 1e-4);
        arm.setJointValues(new double[4]);
        assertEquals(optimum, arm.solve().error(), 1e-4);
    }

    @Test
    void onAnyChainTheArmComesToRestWithoutNaN() {
        Random random = new Random(99);
        for (int trial = 0; trial < 40; trial++) {
            JointSystem arm = RandomChains.chain(random, 2 + random.nextInt(9));
            float far = arm.getMaxReach() * (1.2f + random.nextFloat());
            arm.setDesiredEndEffectorPos(new Point3Df(far * 0.6f, -far * 0.48f, far * 0.64f));
            moveUntilRest(arm, 3000);
            Point3Df before = arm.getEndEffectorPos();
            moveUntilRest(arm, 50);
            double drift = before.distance(arm.getEndEffectorPos());
            assertTrue(drift < 1e-5 * arm.getMaxReach(), "trial " + trial + " still moving: " + drift);
            for (double angle : arm.getJointValues()) {
                assertTrue(Double.isFinite(angle));
            }
            assertTrue(Double.isFinite(arm.getError()));
            assertTrue(arm.getError() >= arm.getJointPos(0).distance(arm.getDesiredEndEffectorPos())
                    - arm.getMaxReach() - 1e-4,
                    "no closer than the reach allows");
        }
    }

    @Test
    void aTargetAtFullReachThatRoundingPutsJustBeyondItStillCountsAsReached() {
        int beyond = 0;
        for (int i = 1; i < 40; i++) {
            double angle = 0.05 * i;
            Point3Df target = Point3Df.of(7 * Math.cos(angle), 0, -7 * Math.sin(angle));
            if (target.distance(Point3Df.ORIGIN) > 7) {
                beyond++;
            }
            JointSystem arm = planarArm();
            arm.setDesiredEndEffectorPos(target);
            SolveResult result = arm.solve();
            assertTrue(result.converged(), "angle " + angle + ": " + result);
        }
        assertTrue(beyond > 0, "some float targets lie beyond the reach");
    }

    @Test
    void withinToleranceTheArmDoesNotMoveAtAll() {
        JointSystem arm = planarArm();
        arm.setJointValues(new double[] {0.3, -0.4, 0.5});
        Point3Df here = arm.getEndEffectorPos();
        arm.setDesiredEndEffectorPos(here);
        double[] before = arm.getJointValues();
        for (int i = 0; i < 100; i++) {
            arm.moveToTarget();
        }
        assertArrayEquals(before, arm.getJointValues(), 0.0);
        assertEquals(0, arm.solve().iterations());
    }

    @Test
    void aStretchedArmAimedAlongItsOwnLineIsASaddleThatSolveLeaves() {
        JointSystem arm = planarArm();
        arm.setDesiredEndEffectorPos(new Point3Df(4, 0, 0));
        // Every Jacobian column is perpendicular to the error: one step cannot move.
        arm.moveToTarget();
        assertEquals(3, arm.getError(), 1e-6);
        SolveResult result = arm.solve();
        assertTrue(result.converged(), result.toString());
        assertTrue(arm.getError() <= arm.getTolerance());
    }

    @Test
    void degenerateChainsAndTargetsNeverProduceNaN() {
        for (SolverMethod method : SolverMethod.values()) {
            // A folded arm (180° bends), zero-length bones and a target on the root.
            Bone root = new Bone(Point3Df.ORIGIN, 2, 0, Vector3f.UNIT_Y);
            Bone b1 = new Bone(root, 0, 180, Vector3f.UNIT_Y);
            Bone b2 = new Bone(b1, 2, 180, Vector3f.UNIT_Y);
            new Bone(b2, 0, 0, Vector3f.UNIT_Z);
            JointSystem arm = new JointSystem(root);
            arm.setMethod(method);
            for (Point3Df target : new Point3Df[] {Point3Df.ORIGIN, new Point3Df(2, 0, 0), new Point3Df(1e30f, 0, 0)}) {
                arm.setDesiredEndEffectorPos(target);
                moveUntilRest(arm, 200);
                arm.solve();
                for (double angle : arm.getJointValues()) {
                    assertTrue(Double.isFinite(angle), method + " toward " + target);
                }
                assertTrue(Double.isFinite(arm.getError()));
            }
        }
        Bone point = new Bone(Point3Df.ORIGIN, 0, 0, Vector3f.UNIT_Y);
        JointSystem nothing = new JointSystem(point);
        nothing.setDesiredEndEffectorPos(new Point3Df(1, 1, 1));
        nothing.moveToTarget();
        SolveResult result = nothing.solve();
        assertTrue(Double.isFinite(result.error()));
        assertEquals(0f, point.getJointAngle());
    }

    @Test
    void solveIsDeterministic() {
        Random random = new Random(5);
        JointSystem first = RandomChains.chain(new Random(8), 9);
        JointSystem second = RandomChains.chain(new Random(8), 9);
        Point3Df target = RandomChains.reachableTarget(random, first);
        first.setDesiredEndEffectorPos(target);
        second.setDesiredEndEffectorPos(target);
        SolveResult a = first.solve();
        SolveResult b = second.solve();
        assertEquals(a, b);
        assertArrayEquals(first.getJointValues(), second.getJointValues(), 0.0);
    }
}
