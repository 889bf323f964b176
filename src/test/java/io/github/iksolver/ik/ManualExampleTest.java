package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The manual's code, as printed, and forward kinematics computed by hand. */
class ManualExampleTest {
    static void assertPoint(double x, double y, double z, Point3Df p, double tolerance) {
        assertEquals(x, p.getX(), tolerance, "x of " + p);
        assertEquals(y, p.getY(), tolerance, "y of " + p);
        assertEquals(z, p.getZ(), tolerance, "z of " + p);
    }

    @Test
    void theManualsCodeCompilesAndItsArmLiesAlongXAtRest() {
        float L_1 = 2;
        float L_2 = 3;
        float L_3 = 2;
        float theta_1 = 0;
        float theta_2 = 0;
        float theta_3 = 0;
        Bone rootBone = new Bone(new Point3Df(0, 0, 0), L_1, theta_1, new Vector3f(0, 1, 0));
        Bone b1 = new Bone(rootBone, L_2, theta_2, new Vector3f(0, 1, 0));
        Bone b2 = new Bone(b1, L_3, theta_3, new Vector3f(0, 1, 0));
        rootBone.setAngleConstraint(0, 180);
        JointSystem RobotArm = new JointSystem(rootBone);
        Point3Df p_e = rootBone.getEndEffector();
        assertPoint(7, 0, 0, p_e, 0);
        Point3Df p_d = new Point3Df(3, 4, 5);
        RobotArm.setDesiredEndEffectorPos(p_d);
        double before = p_e.distance(p_d);
        StepStatus first = RobotArm.moveToTarget();
        // Out of reach (|p_d| > 7, and y = 4 off the arm's plane): the frames go on, never farther,
        // never more than a tenth of the reach a frame, and end at rest in the closest pose found.
        assertEquals(StepStatus.MOVING, first);
        StepStatus status = first;
        double distance = RobotArm.getEndEffectorPos().distance(p_d);
        assertTrue(distance <= before, "no farther: " + before + " -> " + distance);
        for (int frame = 1; frame < 600 && status == StepStatus.MOVING; frame++) {
            Point3Df was = RobotArm.getEndEffectorPos();
            status = RobotArm.moveToTarget();
            assertTrue(was.distance(RobotArm.getEndEffectorPos()) <= 0.1 * 7 * (1 + 1e-6), "frame " + frame);
        }
        assertEquals(StepStatus.UNREACHABLE, status);
        double closest = RobotArm.getEndEffectorPos().distance(p_d);
        // Never nearer than 4: y = 4 lies off the plane the arm turns in.
        assertTrue(closest < before && closest >= 4 - 1e-6, "at rest " + closest + " away, from " + before);

        assertEquals(3, RobotArm.getNumJoints());
        assertEquals(7f, RobotArm.getMaxReach());
        assertSame(b2, RobotArm.get(2));
        assertSame(b1, b2.getParent());
        assertNull(b2.getChild());
        assertEquals(p_d, RobotArm.getDesiredEndEffectorPos());
    }

    @Test
    void defaultLimitsAreTheManuals() {
        Bone bone = new Bone(Point3Df.ORIGIN, 1, 30, Vector3f.UNIT_Y);
        assertEquals(0f, bone.getMinAngle());
        assertEquals(180f, bone.getMaxAngle());
        assertEquals(30f, bone.getJointAngle(), 1e-5);
        bone.setMinAngle(-45);
        bone.setMaxAngle(90);
        assertEquals(-45f, bone.getMinAngle(), 1e-5);
        assertEquals(90f, bone.getMaxAngle(), 1e-5);
    }

    @Test
    void aBentPlanarPoseByHand() {
        // Rotating +X by θ about +Y gives (cos θ, 0, -sin θ).
        Bone root = new Bone(new Point3Df(1, 2, 3), 2, 90, new Vector3f(0, 1, 0));
        Bone b1 = new Bone(root, 3, -90, new Vector3f(0, 2, 0));
        Bone b2 = new Bone(b1, 2, 45, new Vector3f(0, 1, 0));
        JointSystem arm = new JointSystem(root);
        assertPoint(1, 2, 3, arm.getJointPos(0), 1e-6);
        assertPoint(1, 2, 1, arm.getJointPos(1), 1e-6);
        assertPoint(4, 2, 1, arm.getJointPos(2), 1e-6);
        assertPoint(4 + Math.sqrt(2), 2, 1 - Math.sqrt(2), arm.getEndEffectorPos(), 1e-6);
        assertPoint(4, 2, 1, b1.getEndPos(), 1e-6);
        assertEquals(-90f, arm.getJointAngle(1), 1e-5);
        assertEquals(45f, arm.getJointAngle(2), 1e-5);
        assertEquals(b2.getEndEffector(), root.getEndEffector());
    }

    @Test
    void aThreeDimensionalPoseByHand() {
        // Root yaws 90° about +Y: its X points to -Z. The child pitches 90° about its own +Z,
        // which in the world is +X rotated... the root frame's Z axis is world +X.
        Bone root = new Bone(Point3Df.ORIGIN, 1, 90, Vector3f.UNIT_Y);
        Bone b1 = new Bone(root, 1, 90, Vector3f.UNIT_Z);
        Bone b2 = new Bone(b1, 1, 90, Vector3f.UNIT_X);
        JointSystem arm = new JointSystem(root);
        // Root frame: x -> (0,0,-1), y -> (0,1,0), z -> (1,0,0).
        assertPoint(0, 0, -1, arm.getJointPos(1), 1e-6);
        // Child frame = root · Rz(90): x -> root's y = (0,1,0), y -> -root's x = (0,0,1), z -> (1,0,0).
        assertPoint(0, 1, -1, arm.getJointPos(2), 1e-6);
        // Grandchild = child · Rx(90): x stays child's x = (0,1,0).
        assertPoint(0, 2, -1, arm.getEndEffectorPos(), 1e-6);
        b2.setAxisOfRotation(Vector3f.UNIT_Y);
        // Rotating about the child's y (world +Z) by 90°: child's x (0,1,0) -> -child's z... = (-1,0,0).
        assertPoint(-1, 1, -1, arm.getEndEffectorPos(), 1e-6);
        assertEquals(Vector3f.UNIT_Y, b2.getAxisOfRotation());
    }

    @Test
    void worldOrientationMatchesTheBoneDirection() {
        Bone root = new Bone(Point3Df.ORIGIN, 1, 90, Vector3f.UNIT_Y);
        Bone b1 = new Bone(root, 2, 90, Vector3f.UNIT_Z);
        Vector3f direction = b1.getWorldOrientation().rotate(Vector3f.UNIT_X);
        assertPoint(0, 1, 0, Point3Df.ORIGIN.add(direction), 1e-6);
    }

    @Test
    void indicesAreZeroBasedAndBounded() {
        Bone root = new Bone(Point3Df.ORIGIN, 1, 10, Vector3f.UNIT_Y);
        new Bone(root, 1, 20, Vector3f.UNIT_Y);
        JointSystem arm = new JointSystem(root);
        assertEquals(10f, arm.getJointAngle(0), 1e-5);
        assertEquals(20f, arm.getJointAngle(1), 1e-5);
        IndexOutOfBoundsException e = assertThrows(IndexOutOfBoundsException.class, () -> arm.get(2));
        assertTrue(e.getMessage().contains("2"), e.getMessage());
        assertThrows(IndexOutOfBoundsException.class, () -> arm.get(-1));
        assertThrows(IndexOutOfBoundsException.class, () -> arm.getJointAngle(2));
        assertThrows(IndexOutOfBoundsException.class, () -> arm.getJointPos(2));
    }

    @Test
    void bonesAddedAfterTheSystemBelongToIt() {
        Bone root = new Bone(Point3Df.ORIGIN, 1, 0, Vector3f.UNIT_Y);
        JointSystem arm = new JointSystem(root);
        new Bone(root, 2.5, 0, Vector3f.UNIT_Y);
        assertEquals(2, arm.getNumJoints());
        assertEquals(3.5f, arm.getMaxReach());
        assertPoint(3.5, 0, 0, arm.getEndEffectorPos(), 0);
        root.setLength(2);
        assertPoint(4.5, 0, 0, arm.getEndEffectorPos(), 1e-6);
    }

    @Test
    void drawHandsEveryBoneToTheViewRootFirst() {
        Bone root = new Bone(Point3Df.ORIGIN, 1, 0, Vector3f.UNIT_Y);
        Bone b1 = new Bone(root, 1, 0, Vector3f.UNIT_Y);
        JointSystem arm = new JointSystem(root);
        java.util.List<Bone> drawn = new java.util.ArrayList<>();
        arm.draw(0.01, drawn::add);
        assertEquals(java.util.List.of(root, b1), drawn);
    }
}
