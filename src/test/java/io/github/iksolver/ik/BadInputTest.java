package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.function.Executable;

import java.time.Duration;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Every refusal names the parameter and the value, and changes nothing. */
class BadInputTest {
    private static void refused(String name, String value, Executable call) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, call);
        assertTrue(e.getMessage().contains(name), "'" + e.getMessage() + "' should name " + name);
        assertTrue(e.getMessage().contains(value), "'" + e.getMessage() + "' should show " + value);
    }

    @Test
    void badBonesAreRefused() {
        Bone root = new Bone(Point3Df.ORIGIN, 1, 0, Vector3f.UNIT_Y);
        refused("length", "-1.0", () -> new Bone(root, -1, 0, Vector3f.UNIT_Y));
        refused("length", "NaN", () -> new Bone(root, Double.NaN, 0, Vector3f.UNIT_Y));
        refused("length", "Infinity", () -> new Bone(root, Double.POSITIVE_INFINITY, 0, Vector3f.UNIT_Y));
        refused("angle", "NaN", () -> new Bone(root, 1, Double.NaN, Vector3f.UNIT_Y));
        refused("axis", "Vector3f(0.0, 0.0, 0.0)", () -> new Bone(root, 1, 0, Vector3f.ZERO));
        refused("axis", "null", () -> new Bone(root, 1, 0, null));
        refused("parent", "null", () -> new Bone((Bone) null, 1, 0, Vector3f.UNIT_Y));
        refused("position", "null", () -> new Bone((Point3Df) null, 1, 0, Vector3f.UNIT_Y));
        assertNull(root.getChild(), "no refused bone was attached");

        new Bone(root, 1, 0, Vector3f.UNIT_Y);
        // A second child is no longer refused (#9): the bones form a tree with two end effectors.
        new Bone(root, 1, 0, Vector3f.UNIT_Y);
        assertEquals(3, new JointSystem(root).getNumJoints());
        assertEquals(2, new JointSystem(root).getEndEffectors().size());
    }

    @Test
    void badSettingsOnABoneChangeNothing() {
        Bone root = new Bone(Point3Df.ORIGIN, 2, 30, Vector3f.UNIT_Y);
        root.setAngleConstraint(-10, 50);
        refused("min", "60.0", () -> root.setAngleConstraint(60, 50));
        refused("min", "NaN", () -> root.setAngleConstraint(Double.NaN, 50));
        refused("max", "Infinity", () -> root.setAngleConstraint(0, Double.POSITIVE_INFINITY));
        refused("min", "70.0", () -> root.setMinAngle(70));
        refused("max", "-20.0", () -> root.setMaxAngle(-20));
        refused("angle", "NaN", () -> root.setJointAngle(Double.NaN));
        refused("length", "-2.0", () -> root.setLength(-2));
        refused("axis", "Vector3f(0.0, 0.0, 0.0)", () -> root.setAxisOfRotation(Vector3f.ZERO));
        refused("name", "null", () -> root.setName(null));
        assertEquals(-10f, root.getMinAngle(), 1e-5);
        assertEquals(50f, root.getMaxAngle(), 1e-5);
        assertEquals(30f, root.getJointAngle(), 1e-5);
        assertEquals(2f, root.getLength());
        assertEquals(Vector3f.UNIT_Y, root.getAxisOfRotation());
        assertEquals("bone0", root.getName());
    }

    @Test
    void badSettingsOnAJointSystemChangeNothing() {
        Bone root = new Bone(Point3Df.ORIGIN, 2, 30, Vector3f.UNIT_Y);
        Bone child = new Bone(root, 1, 0, Vector3f.UNIT_Y);
        refused("rootBone", "null", () -> new JointSystem((Bone) null));
        refused("rootBone", "bone1", () -> new JointSystem(child));
        JointSystem arm = new JointSystem(root);
        double[] angles = arm.getJointValues();
        refused("p", "null", () -> arm.setDesiredEndEffectorPos(null));
        refused("values", "3", () -> arm.setJointValues(new double[3]));
        refused("values[1]", "NaN", () -> arm.setJointValues(new double[] {0, Double.NaN}));
        refused("lambda", "-1.0", () -> arm.setDamping(-1));
        refused("tolerance", "0.0", () -> arm.setTolerance(0));
        refused("fraction", "NaN", () -> arm.setMaxStepFraction(Double.NaN));
        refused("maxIterations", "0", () -> arm.setMaxIterations(0));
        refused("budget", "PT0S", () -> arm.setTimeBudget(Duration.ZERO));
        refused("method", "null", () -> arm.setMethod(null));
        refused("view", "null", () -> arm.draw(0.01, null));
        refused("position", "null", () -> arm.setDesiredEndEffectorPose(null,
                io.github.iksolver.math.Quaternion.IDENTITY));
        refused("orientation", "null", () -> arm.setDesiredEndEffectorPose(Point3Df.ORIGIN, null));
        refused("orientation", "Quaternion(0.0, 0.0, 0.0, 0.0)",
                () -> arm.setDesiredEndEffectorPose(Point3Df.ORIGIN, new io.github.iksolver.math.Quaternion(0, 0, 0,
                        0)));
        assertArrayEquals(angles, arm.getJointValues(), 0.0);
        assertNull(arm.getDesiredEndEffectorPos());
        assertEquals(SolverMethod.DAMPED_LEAST_SQUARES, arm.getMethod());
        assertEquals(JointSystem.DEFAULT_DAMPING_FRACTION * 3, arm.getDamping(), 1e-12);
        assertEquals(JointSystem.DEFAULT_TOLERANCE_FRACTION * 3, arm.getTolerance(), 1e-12);
        assertEquals(JointSystem.DEFAULT_MAX_ITERATIONS, arm.getMaxIterations());
        IllegalStateException e = assertThrows(IllegalStateException.class, arm::moveToTarget);
        assertTrue(e.getMessage().contains("setDesiredEndEffectorPos"), e.getMessage());
        assertThrows(IllegalStateException.class, arm::solve);
        assertArrayEquals(angles, arm.getJointValues(), 0.0);
    }

    @Test
    void aHugeTimeBudgetDoesNotOverflow() {
        JointSystem arm = new JointSystem(new Bone(Point3Df.ORIGIN, 1, 0, Vector3f.UNIT_Y));
        arm.setTimeBudget(Duration.ofDays(365L * 1000));
        arm.setDesiredEndEffectorPos(new Point3Df(0, 0, -1));
        assertTrue(arm.solve().converged());
    }

    @Test
    void lengthsBeyondTheLargestReachAreRefusedAndChangeNothing() {
        refused("length", "3.0E38", () -> new Bone(Point3Df.ORIGIN, 3e38, 0, Vector3f.UNIT_Y));
        Bone root = new Bone(Point3Df.ORIGIN, 0.6e12, 0, Vector3f.UNIT_Y);
        refused("length", "6.0E11", () -> new Bone(root, 0.6e12, 0, Vector3f.UNIT_Y));
        JointSystem arm = new JointSystem(root);
        assertEquals(1, arm.getNumJoints(), "the refused bone was not added");
        assertEquals(0.6e12, arm.getMaxReach(), 1e6);
        refused("length", "2.0E12", () -> root.setLength(2e12));
        assertEquals(0.6e12, root.getLength(), 1e6);
        arm.setDesiredEndEffectorPos(new Point3Df(0, 0, 0.6e12f));
        arm.solve();
        assertTrue(Float.isFinite(arm.getEndEffectorPos().getZ()));
        assertTrue(Double.isFinite(arm.getError()));
    }
}
