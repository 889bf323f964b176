package io.github.iksolver.ik;

import io.github.iksolver.math.Matrix;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Each method's single step against its formula computed with {@link Matrix}, and each method's convergence. */
class SolverMethodsTest {
    /** A bent 3D arm away from singular poses, with wide limits and no step clamp. */
    private static JointSystem bentArm() {
        Bone root = new Bone(Point3Df.ORIGIN, 2, 30, Vector3f.UNIT_Y);
        Bone b1 = new Bone(root, 1.5, 40, Vector3f.UNIT_Z);
        Bone b2 = new Bone(b1, 1, -35, new Vector3f(1, 1, 0));
        Bone b3 = new Bone(b2, 1, 50, Vector3f.UNIT_Y);
        for (Bone bone : new Bone[] {root, b1, b2, b3}) {
            bone.setAngleConstraint(-180, 180);
        }
        JointSystem arm = new JointSystem(root);
        arm.setMaxStepFraction(10);
        return arm;
    }

    private static Matrix error(JointSystem arm, Point3Df target) {
        Point3Df e = arm.getEndEffectorPos();
        return Matrix.ofRowMajor(3, 1, (double) target.getX() - e.getX(), (double) target.getY() - e.getY(),
                (double) target.getZ() - e.getZ());
    }

    private static void assertStep(JointSystem arm, Point3Df target, Matrix expectedDelta) {
        double[] before = arm.getJointValues();
        arm.setDesiredEndEffectorPos(target);
        arm.moveToTarget();
        double[] after = arm.getJointValues();
        for (int j = 0; j < before.length; j++) {
            assertEquals(expectedDelta.get(j, 0), after[j] - before[j], 1e-5, "change of joint " + j);
        }
    }

    /** Close enough that the full step is taken: no joint-step cap, no halving. */
    private static final Point3Df NEAR_TARGET = bentArm().getEndEffectorPos().add(new Vector3f(0.1f, -0.05f, 0.08f));

    @Test
    void dampedLeastSquaresStepIsTheManualsFormula() {
        JointSystem arm = bentArm();
        double lambda = 0.3;
        arm.setDamping(lambda);
        Matrix j = arm.getJacobian();
        Matrix jt = j.transpose();
        // J* = (JᵀJ + λ²I)⁻¹ Jᵀ, the manual's form, computed independently of the engine's 3×3 form.
        Matrix jStar = jt.multiply(j).add(Matrix.identity(4).multiply(lambda * lambda)).inverse().multiply(jt);
        assertStep(arm, NEAR_TARGET, jStar.multiply(error(arm, NEAR_TARGET)));
    }

    @Test
    void pseudoinverseStepIsJPlusTimesTheError() {
        JointSystem arm = bentArm();
        arm.setMethod(SolverMethod.JACOBIAN_PSEUDOINVERSE);
        assertStep(arm, NEAR_TARGET, arm.getJacobian().pseudoInverse().multiply(error(arm, NEAR_TARGET)));
    }

    @Test
    void transposeStepIsAlphaJTransposeTimesTheError() {
        JointSystem arm = bentArm();
        arm.setMethod(SolverMethod.JACOBIAN_TRANSPOSE);
        Matrix j = arm.getJacobian();
        Matrix e = error(arm, NEAR_TARGET);
        Matrix jjte = j.multiply(j.transpose()).multiply(e);
        double alpha = e.transpose().multiply(jjte).get(0, 0) / jjte.transpose().multiply(jjte).get(0, 0);
        assertStep(arm, NEAR_TARGET, j.transpose().multiply(e).multiply(alpha));
    }

    @Test
    void dampingIsNotANoOp() {
        JointSystem light = bentArm();
        light.setDamping(0);
        JointSystem heavy = bentArm();
        heavy.setDamping(10);
        double[] start = light.getJointValues();
        light.setDesiredEndEffectorPos(NEAR_TARGET);
        heavy.setDesiredEndEffectorPos(NEAR_TARGET);
        light.moveToTarget();
        heavy.moveToTarget();
        assertTrue(distance(start, heavy.getJointValues()) < 0.5 * distance(start, light.getJointValues()),
                "heavy damping must shorten the step");
    }

    private static double distance(double[] a, double[] b) {
        double sum = 0;
        for (int j = 0; j < a.length; j++) {
            sum += (a[j] - b[j]) * (a[j] - b[j]);
        }
        return Math.sqrt(sum);
    }

    @Test
    void everyMethodConvergesOnAWellConditionedTarget() {
        for (SolverMethod method : SolverMethod.values()) {
            JointSystem arm = bentArm();
            arm.setMaxStepFraction(JointSystem.DEFAULT_MAX_STEP_FRACTION);
            arm.setMethod(method);
            Point3Df target = new Point3Df(1.5f, 2.5f, -2f);
            arm.setDesiredEndEffectorPos(target);
            for (int step = 0; step < 5000 && arm.getError() > arm.getTolerance(); step++) {
                arm.moveToTarget();
            }
            assertTrue(arm.getError() <= arm.getTolerance(), method + " ended " + arm.getError() + " away");
        }
    }

    @Test
    void aStepIsClampedToATenthOfTheReach() {
        Bone root = new Bone(Point3Df.ORIGIN, 2, 0, Vector3f.UNIT_Y);
        Bone b1 = new Bone(root, 3, 10, Vector3f.UNIT_Y);
        new Bone(b1, 2, 10, Vector3f.UNIT_Y);
        JointSystem arm = new JointSystem(root);
        Point3Df start = arm.getEndEffectorPos();
        arm.setDesiredEndEffectorPos(new Point3Df(-3, 0, -5));
        arm.moveToTarget();
        double moved = start.distance(arm.getEndEffectorPos());
        // The clamp the documentation promises, a tenth of the reach 7, with float rounding's slack alone.
        assertTrue(moved > 0.1 && moved <= 0.1 * 7 * (1 + 1e-6), "moved " + moved);
    }
}
