package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

class JointLimitsTest {
    @Test
    void aJointAtItsLimitDoesNotFreezeTheChain() {
        // The root may only turn 0..10°; reaching the target needs far more of it. The original
        // program threw the whole update away, so the arm froze; ours lets the others move.
        Bone root = new Bone(Point3Df.ORIGIN, 2, 10, Vector3f.UNIT_Y);
        root.setAngleConstraint(0, 10);
        Bone b1 = new Bone(root, 2, 0, Vector3f.UNIT_Y);
        b1.setAngleConstraint(-170, 170);
        Bone b2 = new Bone(b1, 2, 0, Vector3f.UNIT_Y);
        b2.setAngleConstraint(-170, 170);
        JointSystem arm = new JointSystem(root);
        Point3Df target = new Point3Df(1, 0, -3);
        arm.setDesiredEndEffectorPos(target);
        double start = arm.getError();
        for (int i = 0; i < 500; i++) {
            arm.moveToTarget();
        }
        assertTrue(arm.getError() < 1e-3, "ended " + arm.getError() + " away, from " + start);
        assertTrue(root.getJointAngle() <= 10f && root.getJointAngle() >= 0f);
    }

    @Test
    void anAngleSetOutsideItsLimitsIsBroughtInByTheNextStep() {
        Bone root = new Bone(Point3Df.ORIGIN, 1, -50, Vector3f.UNIT_Y);
        JointSystem arm = new JointSystem(root);
        assertEquals(-50f, root.getJointAngle(), 1e-5, "setting does not clamp");
        arm.setDesiredEndEffectorPos(new Point3Df(0, 0, -1));
        arm.moveToTarget();
        assertTrue(root.getJointAngle() >= 0f, "after a step: " + root.getJointAngle());
    }
}
