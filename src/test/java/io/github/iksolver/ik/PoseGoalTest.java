package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The manual's API with a full pose: {@code setDesiredEndEffectorPose}, honoured by moveToTarget and solve. */
class PoseGoalTest {
    @Test
    void moveToTargetAndSolveReachAPoseOnTheUr5() {
        JointSystem ur5 = Robots.ur5();
        double[] goalValues = {0.4, -1.0, 1.2, -0.8, 1.0, 0.5};
        ur5.setJointValues(goalValues);
        Point3Df position = ur5.getEndEffectorPos();
        Quaternion orientation = ur5.getEndEffectorOrientation();
        ur5.setJointValues(new double[] {0.3, -0.9, 1.0, -0.7, 0.9, 0.4});
        ur5.setDesiredEndEffectorPose(position, orientation);
        for (int i = 0; i < 3000 && (ur5.getError() > ur5.getTolerance() || ur5.getOrientationError() > 1e-4); i++) {
            ur5.moveToTarget();
        }
        assertTrue(ur5.getError() <= ur5.getTolerance(), "position error " + ur5.getError());
        assertTrue(ur5.getOrientationError() <= Goal.DEFAULT_ANGLE_TOLERANCE, "angle " + ur5.getOrientationError());

        ur5.setJointValues(new double[6]);
        SolveResult result = ur5.solve();
        assertTrue(result.converged(), result.toString());
        assertTrue(ur5.getOrientationError() <= Goal.DEFAULT_ANGLE_TOLERANCE);
        assertTrue(Robots.angleBetween(orientation, ur5.getDesiredEndEffectorOrientation()) < 1e-6);
    }

    @Test
    void aBoneChainCanBeAskedForAnOrientationToo() {
        Bone root = new Bone(Point3Df.ORIGIN, 0, 0, Vector3f.UNIT_Y);
        Bone pitch = new Bone(root, 1, 0, Vector3f.UNIT_Z);
        Bone roll = new Bone(pitch, 1, 0, Vector3f.UNIT_X);
        Bone wrist = new Bone(roll, 0.5, 0, Vector3f.UNIT_Z);
        Bone twist = new Bone(wrist, 0.3, 0, Vector3f.UNIT_Y);
        Bone hand = new Bone(twist, 0.2, 0, Vector3f.UNIT_X);
        JointSystem arm = new JointSystem(root);
        for (Bone bone : arm.getBones()) {
            bone.setAngleConstraint(-180, 180);
        }
        arm.setJointValues(new double[] {0.5, 0.4, -0.3, 0.8, 0.2, -0.6});
        Point3Df position = arm.getEndEffectorPos();
        Quaternion orientation = arm.getEndEffectorOrientation();
        arm.setJointValues(new double[6]);
        arm.setDesiredEndEffectorPose(position, orientation);
        SolveResult result = arm.solve();
        assertTrue(result.converged(), result.toString());
        assertTrue(arm.getOrientationError() <= Goal.DEFAULT_ANGLE_TOLERANCE, "angle " + arm.getOrientationError());
        assertEquals(6, arm.getNumJoints());
        assertTrue(hand.getEndEffector().distance(position) <= arm.getTolerance() * 1.01);
        // The last bone's frame is the end effector's orientation.
        Vector3f a = hand.getWorldOrientation().rotate(Vector3f.UNIT_X);
        Vector3f b = arm.getEndEffectorOrientation().rotate(Vector3f.UNIT_X);
        assertEquals(a.getX(), b.getX(), 1e-6);
        assertEquals(a.getY(), b.getY(), 1e-6);
        assertEquals(a.getZ(), b.getZ(), 1e-6);
    }
}
