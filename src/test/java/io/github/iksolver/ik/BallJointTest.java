package io.github.iksolver.ik;

import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.MainLoopRuns;
import org.junit.jupiter.api.Test;

import java.util.List;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Ball joints: their Jacobian against finite differences, their limits against an independent swing-twist, their reach.
 */
class BallJointTest {
    /** A ball, a hinge about Y, a ball: lengths 2, 1.5, 1. */
    private static JointSystem mixed(BallJoint first, BallJoint last) {
        Bone root = new Bone(Point3Df.ORIGIN, 2, first);
        Bone elbow = new Bone(root, 1.5, 20, Vector3f.UNIT_Y);
        elbow.setAngleConstraint(-170, 170);
        new Bone(elbow, 1, last);
        return new JointSystem(root);
    }

    /** The numeric forms set the limits the BallJoint forms do, and bad angles change nothing. */
    @Test
    void theNumericLimitFormsSetTheLimitsInDegrees() {
        Bone bone = new Bone(Point3Df.ORIGIN, 1, BallJoint.unlimited());
        bone.setBallJoint(30, -10, 20);
        assertEquals(30, bone.getBallJoint().getSwingY());
        assertEquals(30, bone.getBallJoint().getSwingZ());
        assertEquals(-10, bone.getBallJoint().getTwistMin());
        assertEquals(20, bone.getBallJoint().getTwistMax());
        KinematicTree chain = bone.chain();
        assertEquals(Math.toRadians(30), chain.ballLimit(0, 0), 1e-15);
        assertEquals(Math.toRadians(20), chain.ballLimit(0, 3), 1e-15);
        bone.setBallJoint(15, 70, -45, 45);
        assertEquals(15, bone.getBallJoint().getSwingY());
        assertEquals(70, bone.getBallJoint().getSwingZ());
        assertEquals(Math.toRadians(70), chain.ballLimit(0, 1), 1e-15);
        IllegalArgumentException bad = assertThrows(IllegalArgumentException.class, () -> bone.setBallJoint(0, -10,
                20));
        assertTrue(bad.getMessage().contains("0"), bad.getMessage());
        assertThrows(IllegalArgumentException.class, () -> bone.setBallJoint(30, 20, -10));
        assertThrows(IllegalArgumentException.class, () -> bone.setBallJoint(30, Double.NaN, 0, 10));
        assertEquals(15, bone.getBallJoint().getSwingY(), "unchanged by a refused call");
        assertEquals(Math.toRadians(15), chain.ballLimit(0, 0), 1e-15);
        Bone hinge = new Bone(Point3Df.ORIGIN, 1, 0, Vector3f.UNIT_Z);
        assertThrows(IllegalStateException.class, () -> hinge.setBallJoint(30, -10, 20));
    }

    @Test
    void theJacobianOfABallsValuesIsTheirFiniteDifference() {
        JointSystem arm = mixed(BallJoint.unlimited(), BallJoint.unlimited());
        KinematicTree chain = arm.getRoot().chain();
        assertEquals(7, chain.size(), "three values a ball, one for the hinge");
        Random random = new Random(31);
        double h = 1e-6;
        for (int trial = 0; trial < 40; trial++) {
            double[] values = new double[7];
            for (int j = 0; j < 7; j++) {
                values[j] = (random.nextDouble() - 0.5) * 2.4;
            }
            chain.setValues(values);
            chain.update();
            double[] columns = new double[3 * 7];
            chain.positionJacobian(columns, 3, 0);
            double[] orientation = new double[3 * 7];
            chain.orientationJacobian(0, orientation, 3, 0, 1);
            double[] before = rotation(chain);
            for (int j = 0; j < 7; j++) {
                double[] plus = values.clone();
                double[] minus = values.clone();
                plus[j] += h;
                minus[j] -= h;
                chain.setValues(plus);
                chain.update();
                double[] p = {chain.effector(0, 0), chain.effector(0, 1), chain.effector(0, 2)};
                double[] rPlus = rotation(chain);
                chain.setValues(minus);
                chain.update();
                double[] rMinus = rotation(chain);
                for (int c = 0; c < 3; c++) {
                    double fd = (p[c] - chain.effector(0, c)) / (2 * h);
                    assertEquals(fd, columns[3 * j + c], 1e-6, "trial " + trial + " value " + j + " row " + c);
                }
                // ω: the skew part of (R₊ − R₋) Rᵀ / 2h.
                double[] w = angularVelocity(rPlus, rMinus, before, h);
                for (int c = 0; c < 3; c++) {
                    assertEquals(w[c], orientation[3 * j + c], 1e-6, "trial " + trial + " value " + j + " ω" + c);
                }
            }
        }
    }

    private static double[] rotation(KinematicTree chain) {
        double[] r = new double[9];
        for (int row = 0; row < 3; row++) {
            for (int column = 0; column < 3; column++) {
                r[3 * row + column] = chain.effectorRotation(0, row, column);
            }
        }
        return r;
    }

    private static double[] angularVelocity(double[] plus, double[] minus, double[] at, double h) {
        double[] d = new double[9];
        for (int row = 0; row < 3; row++) {
            for (int column = 0; column < 3; column++) {
                double sum = 0;
                for (int k = 0; k < 3; k++) {
                    sum += (plus[3 * row + k] - minus[3 * row + k]) / (2 * h) * at[3 * column + k];
                }
                d[3 * row + column] = sum;
            }
        }
        return new double[] {(d[7] - d[5]) / 2, (d[2] - d[6]) / 2, (d[3] - d[1]) / 2};
    }

    /**
     * Swing (toward Y, toward Z) and twist, in radians, of a rotation about the bone's +X: computed here, apart from
     * the engine.
     */
    private static double[] swingTwist(Quaternion q) {
        double w = q.getW();
        double x = q.getX();
        double norm = Math.sqrt(w * w + x * x);
        double twist = norm < 1e-9 ? 0 : 2 * Math.atan2(x / norm, w / norm);
        twist = Math.IEEEremainder(twist, 2 * Math.PI);
        Quaternion swing = q.multiply(new Quaternion((float) (w / norm), (float) (-x / norm), 0, 0));
        double sw = swing.getW();
        double sy = swing.getY();
        double sz = swing.getZ();
        if (sw < 0) {
            sw = -sw;
            sy = -sy;
            sz = -sz;
        }
        double sn = Math.sqrt(sy * sy + sz * sz);
        double angle = 2 * Math.atan2(sn, sw);
        double vy = sn < 1e-12 ? 0 : angle * sy / sn;
        double vz = sn < 1e-12 ? 0 : angle * sz / sn;
        return new double[] {vz, vy, twist};
    }

    private static void assertWithin(Bone bone, String where) {
        BallJoint limits = bone.getBallJoint();
        double[] st = swingTwist(bone.getJointRotation());
        double a = Math.toRadians(limits.getSwingY());
        double b = Math.toRadians(limits.getSwingZ());
        double ellipse = (st[0] / a) * (st[0] / a) + (st[1] / b) * (st[1] / b);
        assertTrue(ellipse <= 1 + 1e-4, where + ": swing outside its cone, " + ellipse);
        assertTrue(st[2] >= Math.toRadians(limits.getTwistMin()) - 1e-4
                && st[2] <= Math.toRadians(limits.getTwistMax()) + 1e-4, where + ": twist " + Math.toDegrees(st[2]));
    }

    @Test
    void limitsAreNeverViolatedAfterAnyFrameByAnyMethod() {
        Random random = new Random(2028);
        for (int trial = 0; trial < 24; trial++) {
            BallJoint cone = random.nextBoolean() ? BallJoint.cone(10 + random.nextInt(80))
                    : BallJoint.ellipse(10 + random.nextInt(80), 10 + random.nextInt(80));
            double twist = random.nextInt(90);
            cone = cone.withTwist(-twist, twist * random.nextDouble());
            JointSystem arm = mixed(cone, cone);
            SolverMethod method = SolverMethod.values()[trial % SolverMethod.values().length];
            arm.setMethod(method);
            for (int target = 0; target < 6; target++) {
                arm.setDesiredEndEffectorPos(Point3Df.of(random.nextGaussian() * 3, random.nextGaussian() * 3,
                        random.nextGaussian() * 3));
                for (int frame = 0; frame < 60; frame++) {
                    arm.moveToTarget();
                    for (Bone bone : arm.getBones()) {
                        if (bone.isBallJoint()) {
                            assertWithin(bone, method + " trial " + trial + " frame " + frame);
                        }
                    }
                }
            }
            arm.solve();
            for (Bone bone : arm.getBones()) {
                if (bone.isBallJoint()) {
                    assertWithin(bone, "solve(), trial " + trial);
                }
            }
        }
    }

    /** The bone's tilt from its rest direction +X toward Y and toward Z, degrees, from its end. */
    private static double[] tilt(JointSystem arm) {
        Point3Df end = arm.getEndEffectorPos();
        return new double[] {Math.toDegrees(Math.atan2(Math.abs(end.getY()), end.getX())),
            Math.toDegrees(Math.atan2(Math.abs(end.getZ()), end.getX()))};
    }

    @Test
    void anEllipticalConeHoldsOnBothAxes() {
        for (SolverMethod method : new SolverMethod[] {SolverMethod.DAMPED_LEAST_SQUARES,
            SolverMethod.CYCLIC_COORDINATE_DESCENT}) {
            JointSystem arm = new JointSystem(new Bone(Point3Df.ORIGIN, 1, BallJoint.ellipse(20, 60)));
            arm.setMethod(method);
            arm.setDesiredEndEffectorPos(new Point3Df(0, 1, 0));
            MainLoopRuns.run(arm);
            assertEquals(20, tilt(arm)[0], 0.1, method + ": toward Y, stopped at 20°");
            arm.setDesiredEndEffectorPos(new Point3Df(0, 0, -1));
            MainLoopRuns.run(arm);
            assertEquals(60, tilt(arm)[1], 0.1, method + ": toward Z, stopped at 60°");
            arm.setDesiredEndEffectorPos(Point3Df.of(Math.cos(Math.toRadians(50)), 0, Math.sin(Math.toRadians(50))));
            assertEquals(StepStatus.REACHED, MainLoopRuns.run(arm), method + ": 50° toward Z is inside");
        }
    }

    @Test
    void chainsOfConedBallsReachWhatTheirConesAllow() {
        Random random = new Random(2029);
        for (int trial = 0; trial < 30; trial++) {
            Bone root = new Bone(Point3Df.ORIGIN, 1, BallJoint.cone(45));
            Bone bone = root;
            for (int i = 1; i < 5; i++) {
                bone = new Bone(bone, 1, BallJoint.cone(45));
            }
            JointSystem chain = new JointSystem(root);
            // A target made by forward kinematics of random rotations within the cones.
            for (Bone b : chain.getBones()) {
                double swing = Math.toRadians(45) * Math.sqrt(random.nextDouble());
                double azimuth = 2 * Math.PI * random.nextDouble();
                Vector3f axis = Vector3f.of(0, Math.cos(azimuth), Math.sin(azimuth));
                b.setJointRotation(new Quaternion(axis, (float) swing));
            }
            Point3Df target = chain.getEndEffectorPos();
            for (SolverMethod method : new SolverMethod[] {SolverMethod.DAMPED_LEAST_SQUARES,
                SolverMethod.SELECTIVELY_DAMPED_LEAST_SQUARES, SolverMethod.CYCLIC_COORDINATE_DESCENT}) {
                for (Bone b : chain.getBones()) {
                    b.setJointRotation(Quaternion.IDENTITY);
                }
                chain.setMethod(method);
                chain.setDesiredEndEffectorPos(target);
                assertEquals(StepStatus.REACHED, MainLoopRuns.run(chain), method + " trial " + trial + ": "
                        + chain.getError());
            }
        }
    }

    @Test
    void theFaceOfABallJoint() {
        JointSystem arm = mixed(BallJoint.cone(30).withTwist(-10, 20), BallJoint.unlimited());
        List<Bone> bones = arm.getBones();
        assertEquals(3, bones.size(), "each bone once");
        assertEquals(7, arm.getNumJoints(), "three values a ball");
        assertEquals(7, arm.getJointValues().length);
        assertEquals(7, arm.getJacobian().getColumnCount());
        Bone root = bones.get(0);
        assertTrue(root.isBallJoint() && !bones.get(1).isBallJoint());
        assertEquals(BallJoint.cone(30).withTwist(-10, 20), root.getBallJoint());
        assertTrue(arm.get(2) == root && arm.get(3) == bones.get(1), "joint index to bone");
        assertThrows(IllegalStateException.class, root::getJointAngle);
        assertThrows(IllegalStateException.class, () -> root.setAngleConstraint(0, 10));
        assertThrows(IllegalStateException.class, () -> bones.get(1).getJointRotation());
        Quaternion turn = new Quaternion(Vector3f.UNIT_Z, 0.3f);
        root.setJointRotation(turn);
        assertTrue(root.getJointRotation().angleTo(turn) < 1e-6);
        Point3Df end = root.getEndPos();
        assertEquals(2 * Math.cos(0.3), end.getX(), 1e-5, "the bone turned toward +Y by 0.3 rad");
        assertEquals(2 * Math.sin(0.3), end.getY(), 1e-5);
        assertEquals(end, bones.get(1).getJointPos(), "the next bone starts at its end");
        assertThrows(IllegalArgumentException.class, () -> BallJoint.cone(0));
        assertThrows(IllegalArgumentException.class, () -> BallJoint.ellipse(30, 181));
        assertThrows(IllegalArgumentException.class, () -> BallJoint.cone(30).withTwist(10, -10));
        assertThrows(IllegalArgumentException.class, () -> new Bone(root, 1, (BallJoint) null));
        assertNotSame(arm.getBones(), arm.getBones());
        assertEquals(List.of("bone0.x", "bone0.y", "bone0.z", "bone3", "bone4.x", "bone4.y", "bone4.z"),
                arm.newSolver().getJointNames(), "one name a value");
        int[] drawn = {0};
        arm.draw(0.01, bone -> drawn[0]++);
        assertEquals(3, drawn[0], "each bone drawn once");
        // A target by forward kinematics within the limits: solve() finds a way from all zeros.
        root.setJointRotation(new Quaternion(new Vector3f(0, 1, 1), 0.4f));
        bones.get(2).setJointRotation(new Quaternion(new Vector3f(1, 1, 0), 1.1f));
        Point3Df target = arm.getEndEffectorPos();
        arm.setJointValues(new double[7]);
        arm.setDesiredEndEffectorPos(target);
        assertTrue(arm.solve().converged(), "solve() on ball joints: " + arm.getError());
    }
}
