package io.github.iksolver.ik;

import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.Robots;
import io.github.iksolver.testing.UrdfText;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;
import java.util.List;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** A URDF's shapes as the file gives them, and every link's world transform from the engine's frames. */
class UrdfShapesTest {
    @TempDir
    Path folder;

    @Test
    void readsEveryKindOfGeometryWithItsOriginScaleAndColour() throws Exception {
        UrdfRobot robot = UrdfRobot.read(Robots.meshedArm());
        UrdfShape base = robot.getVisuals("base_link").get(0);
        UrdfGeometry.Cylinder cylinder = assertInstanceOf(UrdfGeometry.Cylinder.class, base.geometry());
        assertEquals(0.08, cylinder.radius());
        assertEquals(0.1, cylinder.length());
        assertEquals(0.05f, base.origin().get(2, 3), "origin xyz");
        assertEquals(new UrdfColour(0.55f, 0.57f, 0.6f, 1), base.colour(),
                "the named material of the robot's top level");
        assertEquals("grey", base.material());

        UrdfGeometry.MeshFile forearm = assertInstanceOf(UrdfGeometry.MeshFile.class,
                robot.getVisuals("forearm_link").get(0).geometry());
        assertEquals("package://meshed_arm/meshes/visual/forearm_mm.stl", forearm.filename());
        assertEquals(0.001, forearm.scaleX());
        assertEquals(0.001, forearm.scaleZ());
        UrdfGeometry.MeshFile shoulder = assertInstanceOf(UrdfGeometry.MeshFile.class,
                robot.getVisuals("shoulder_link").get(0).geometry());
        assertEquals(1, shoulder.scaleY(), "scale defaults to 1");
        assertNull(robot.getVisuals("shoulder_link").get(0).colour(), "no material, no colour");
        assertEquals(new UrdfGeometry.Box(0.04, 0.04, 0.04), robot.getVisuals("sensor_link").get(0).geometry());
        assertEquals(new UrdfGeometry.Sphere(0.03), robot.getVisuals("flange").get(0).geometry());
        assertEquals(1, robot.getCollisions("wrist_link").size());
        assertTrue(robot.getVisuals("tool0").isEmpty());
        assertEquals(List.of("base_link"), robot.getRootLinks());
        assertThrows(IllegalArgumentException.class, () -> robot.getVisuals("no_such_link"));
    }

    @Test
    void malformedShapesAreUnsupportedNotFatalAndTheRpyOriginIsRead() throws Exception {
        String visuals = "<link name=\"a\">"
                + "<visual><geometry><box size=\"1 2\"/></geometry></visual>"
                + "<visual><geometry><capsule radius=\"1\" length=\"2\"/></geometry></visual>"
                + "<visual><geometry><sphere radius=\"-1\"/></geometry></visual>"
                + "<visual><geometry><mesh/></geometry></visual>"
                + "<visual><origin xyz=\"1 2 3\" rpy=\"0 0 1.5707963267948966\"/>"
                + "<geometry><cylinder radius=\"nan\" length=\"1\"/></geometry></visual>"
                + "<visual><origin xyz=\"1 2 3\" rpy=\"0 0 1.5707963267948966\"/>"
                + "<geometry><box size=\"1 2 3\"/></geometry><material name=\"x\"><color rgba=\"2 -1 "
                        + "0.5\"/></material></visual>"
                + "<visual><origin xyz=\"3e38 0 0\"/><geometry><box size=\"1 1 1\"/></geometry></visual>"
                + "</link><link name=\"b\"/>"
                + UrdfText.joint("j", "revolute", "a", "b", UrdfText.limit(-1, 1));
        UrdfRobot robot = UrdfRobot.read(UrdfText.write(folder, "shapes.urdf", visuals));
        List<UrdfShape> shapes = robot.getVisuals("a");
        assertEquals(7, shapes.size());
        assertTrue(((UrdfGeometry.Unsupported) shapes.get(6).geometry()).description().contains(
                "beyond the largest length"),
                "an origin beyond the reach iksolver takes");
        for (int i = 0; i < 5; i++) {
            assertInstanceOf(UrdfGeometry.Unsupported.class, shapes.get(i).geometry(), "shape " + i);
        }
        assertTrue(((UrdfGeometry.Unsupported) shapes.get(1).geometry()).description().contains("capsule"));
        UrdfShape box = shapes.get(5);
        assertEquals(new UrdfGeometry.Box(1, 2, 3), box.geometry());
        // Yaw 90°: x goes to y. Column 0 of the rotation is (0, 1, 0).
        assertEquals(0, box.origin().get(0, 0), 1e-7);
        assertEquals(1, box.origin().get(1, 0), 1e-7);
        assertEquals(3, box.origin().get(2, 3), 1e-7);
        assertNull(box.colour(), "rgba of three numbers is not a colour");
        JointSystem system = robot.newJointSystem("a", "b");
        assertEquals(1, system.getNumJoints(), "the kinematics do not care");
    }

    /** FK by hand from the file: joint1 about z, joint2 about y, the sensor fixed 0.06 along x and 0.2 up. */
    private static Matrix4f sensorByHand(double q1, double q2) {
        Matrix4f j1 = Matrix4f.translation(new io.github.iksolver.math.Vector3f(0, 0, 0.1f))
                .multiply(rotation(2, q1));
        Matrix4f j2 = Matrix4f.translation(new io.github.iksolver.math.Vector3f(0, 0, 0.12f)).multiply(rotation(1, q2));
        return j1.multiply(j2).multiply(Matrix4f.translation(new io.github.iksolver.math.Vector3f(0.06f, 0, 0.2f)));
    }

    private static Matrix4f rotation(int axis, double angle) {
        float c = (float) Math.cos(angle);
        float s = (float) Math.sin(angle);
        return axis == 2 ? new Matrix4f(c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)
                : new Matrix4f(c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0, 0, 0, 0, 1);
    }

    private static void assertMatrix(Matrix4f expected, Matrix4f actual, String what) {
        for (int row = 0; row < 4; row++) {
            for (int column = 0; column < 4; column++) {
                assertEquals(expected.get(row, column), actual.get(row, column), 2e-6, what + " at " + row + ","
                        + column);
            }
        }
    }

    @Test
    void aLinkBehindAFixedJointRidesOnTheJointAboveIt() throws Exception {
        JointSystem arm = JointSystem.fromUrdf(Robots.meshedArm(), "base_link", "tool0");
        assertEquals(List.of("base_link", "shoulder_link", "upper_arm_link", "sensor_link", "forearm_link",
                "wrist_link", "hand_link", "flange", "tool0"), arm.getLinkNames());
        Random random = new Random(11);
        for (int trial = 0; trial < 50; trial++) {
            double[] values = new double[6];
            for (int i = 0; i < 6; i++) {
                values[i] = arm.getMinValue(i) + random.nextDouble() * (arm.getMaxValue(i) - arm.getMinValue(i));
            }
            arm.setJointValues(values);
            assertMatrix(sensorByHand(values[0], values[1]), arm.getLinkTransform("sensor_link"), "sensor");
            Point3Df tip = arm.getLinkTransform("tool0").transformPoint(Point3Df.ORIGIN);
            assertTrue(tip.distance(arm.getEndEffectorPos()) < 1e-6, "the tip link is the end effector");
        }
        assertMatrix(Matrix4f.identity(), arm.getLinkTransform("base_link"), "the base is the world");
        assertThrows(IllegalArgumentException.class, () -> arm.getLinkTransform("nowhere"));
    }

    @Test
    void linksTheSystemDoesNotSpanArePlacedAtRest() throws Exception {
        UrdfRobot robot = UrdfRobot.read(Robots.meshedArm());
        JointSystem upper = robot.newJointSystem("base_link", "upper_arm_link");
        upper.setJointValues(new double[] {0.3, -0.7});
        // Below the tip, joints 3 to 6 at rest (0): straight up from the upper arm.
        Matrix4f arm = upper.getLinkTransform("upper_arm_link");
        Matrix4f flange = arm.multiply(Matrix4f.translation(new io.github.iksolver.math.Vector3f(0, 0, 0.4f + 0.35f
                + 0.08f + 0.08f)));
        assertMatrix(flange, upper.getLinkTransform("flange"), "flange");
        assertMatrix(sensorByHand(0.3, -0.7), upper.getLinkTransform("sensor_link"), "sensor");

        // Above the base: from the forearm down to the base link, every joint at rest.
        JointSystem wrist = robot.newJointSystem("forearm_link", "tool0");
        assertMatrix(Matrix4f.translation(new io.github.iksolver.math.Vector3f(0, 0, -0.62f)),
                wrist.getLinkTransform("base_link"), "base seen from the forearm");
        assertMatrix(Matrix4f.translation(new io.github.iksolver.math.Vector3f(0.06f, 0, 0.2f - 0.4f)),
                wrist.getLinkTransform("sensor_link"), "a side branch above the base");
        assertTrue(JointSystemFromBones.noLinks(), "a system of bones has no links");
    }

    /** A chain of bones, for the empty case. */
    private static final class JointSystemFromBones {
        static boolean noLinks() {
            Bone root = new Bone(Point3Df.ORIGIN, 1, 0, io.github.iksolver.math.Vector3f.UNIT_Y);
            JointSystem system = new JointSystem(root);
            assertThrows(IllegalArgumentException.class, () -> system.getLinkTransform("root"));
            return system.getLinkNames().isEmpty();
        }
    }
}
