package io.github.iksolver.ik;

import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.UrdfText;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Path;

import static io.github.iksolver.ik.ManualExampleTest.assertPoint;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * URDF as the reference parser reads it: floating and planar joints in a file (solved through by
 * no system, and refused by name only where a chain needs them), version 1.1's quaternion origins,
 * and versions the reader does not know refused by name.
 */
class UrdfFormatTest {
    @TempDir
    Path folder;

    /**
     * An arm of two revolute joints about z, 1 m apart along x, a tip 0.5 m on; a camera on a floating joint and a cart
     * on a planar one.
     */
    private Path robotWithFreeJoints() {
        return UrdfText.write(folder, "free.urdf", UrdfText.links("base", "upper", "lower", "tip", "camera", "cart",
                "wheel")
                + UrdfText.joint("shoulder", "revolute", "base", "upper", UrdfText.axis(0, 0, 1) + UrdfText.limit(-3,
                        3))
                + UrdfText.joint("elbow", "revolute", "upper", "lower", UrdfText.origin(1, 0, 0) + UrdfText.axis(0, 0,
                        1)
                        + UrdfText.limit(-3, 3))
                + UrdfText.joint("tip_joint", "fixed", "lower", "tip", UrdfText.origin(0.5, 0, 0))
                + UrdfText.joint("camera_joint", "floating", "upper", "camera", UrdfText.origin(0, 0, 0.3))
                + UrdfText.joint("cart_joint", "planar", "base", "cart", UrdfText.origin(0, 2, 0) + UrdfText.axis(0, 0,
                        1))
                + UrdfText.joint("wheel_joint", "continuous", "cart", "wheel", UrdfText.origin(0.1, 0, 0)
                        + UrdfText.axis(0, 1, 0)));
    }

    @Test
    void aChainBesideAFloatingOrPlanarJointIsReadAndSolved() throws IOException {
        Path file = robotWithFreeJoints();
        JointSystem arm = JointSystem.fromUrdf(file, "base", "tip");
        assertEquals(2, arm.getNumJoints());
        arm.setJointValues(new double[] {Math.PI / 2, 0});
        assertPoint(0, 1.5, 0, arm.getEndEffectorPos(), 1e-6);
        // The camera rides on the upper arm at the floating joint's origin, as at rest.
        Matrix4f camera = arm.getLinkTransform("camera");
        assertEquals(0, camera.get(0, 3), 1e-6);
        assertEquals(0, camera.get(1, 3), 1e-6);
        assertEquals(0.3, camera.get(2, 3), 1e-6);
        arm.setDesiredEndEffectorPos(new Point3Df(0.5f, 1f, 0));
        assertEquals(io.github.iksolver.ik.IkSolver.Status.SOLVED, arm.solve().status());
    }

    @Test
    void aChainThroughAFloatingOrPlanarJointIsRefusedNamingIt() {
        Path file = robotWithFreeJoints();
        UrdfException camera = assertThrows(UrdfException.class, () -> JointSystem.fromUrdf(file, "base", "camera"));
        assertTrue(camera.getMessage().contains("joint 'camera_joint' (floating)"), camera.getMessage());
        UrdfException wheel = assertThrows(UrdfException.class, () -> JointSystem.fromUrdf(file, "base", "wheel"));
        assertTrue(wheel.getMessage().contains("joint 'cart_joint' (planar)"), wheel.getMessage());
    }

    @Test
    void theWholeRobotLeavesOutWhatHangsFromAFreeJoint() throws IOException {
        JointSystem whole = JointSystem.fromUrdf(robotWithFreeJoints());
        assertEquals(java.util.List.of("tip"), whole.getEndEffectorNames(), "the camera and the wheel are no tips");
        assertEquals(2, whole.getNumJoints());
        assertTrue(whole.getLinkNames().contains("wheel"), "but they are drawn");
        assertEquals(2.0, whole.getLinkTransform("wheel").get(1, 3), 1e-6);
    }

    @Test
    void aRobotHungFromTheWorldByAFloatingJointStandsOnTheLinkBelowIt() throws IOException {
        Path file = UrdfText.write(folder, "world.urdf", UrdfText.links("world", "base", "upper", "tip")
                + UrdfText.joint("root_joint", "floating", "world", "base", UrdfText.origin(0, 0, 1))
                + UrdfText.joint("shoulder", "revolute", "base", "upper", UrdfText.axis(0, 0, 1) + UrdfText.limit(-3,
                        3))
                + UrdfText.joint("tip_joint", "fixed", "upper", "tip", UrdfText.origin(1, 0, 0)));
        JointSystem whole = JointSystem.fromUrdf(file);
        assertEquals(1, whole.getNumJoints());
        assertEquals(java.util.List.of("tip"), whole.getEndEffectorNames());
        // In the base's frame; the world link above it placed with the floating joint at rest.
        assertPoint(1, 0, 0, whole.getEndEffectorPos(), 1e-6);
        assertEquals(-1, whole.getLinkTransform("world").get(2, 3), 1e-6);
    }

    /** The same arm with its elbow's origin turned a quarter about z, by rpy (1.0) or by quaternion (1.1). */
    private Path turnedElbow(String version, String rotation) {
        String body = UrdfText.links("base", "upper", "lower")
                + UrdfText.joint("shoulder", "revolute", "base", "upper", UrdfText.axis(0, 0, 1) + UrdfText.limit(-3,
                        3))
                + UrdfText.joint("elbow", "revolute", "upper", "lower", "<origin xyz=\"1 0 0\" " + rotation + "/>"
                        + UrdfText.axis(0, 0, 1) + UrdfText.limit(-3, 3))
                + UrdfText.joint("tip_joint", "fixed", "lower", "tip", UrdfText.origin(0.5, 0, 0))
                + "<link name=\"tip\"><visual><origin xyz=\"0 0 0\" " + rotation + "/><geometry><box size=\"1 1 1\"/>"
                + "</geometry></visual></link>\n";
        Path file = UrdfText.write(folder, "turned" + (version == null ? "" : version) + ".urdf", body);
        if (version != null) {
            try {
                String written = java.nio.file.Files.readString(file).replace("<robot name=\"test\">",
                        "<robot name=\"test\" version=\"" + version + "\">");
                java.nio.file.Files.writeString(file, written);
            } catch (IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
        }
        return file;
    }

    @Test
    void version11QuaternionOriginsTurnAsTheirRollPitchYawTwinDoes() throws IOException {
        double half = Math.sqrt(0.5);
        JointSystem byQuaternion = JointSystem.fromUrdf(turnedElbow("1.1", "quat_xyzw=\"0 0 " + half + " " + half
                + "\""),
                "base", "tip");
        JointSystem byAngles = JointSystem.fromUrdf(turnedElbow(null, "rpy=\"0 0 1.5707963267948966\""), "base", "tip");
        // By hand: the tip 0.5 along the lower link, which the quarter turn points along +y.
        assertPoint(1, 0.5, 0, byQuaternion.getEndEffectorPos(), 1e-6);
        double[] values = {0.4, -1.1};
        byQuaternion.setJointValues(values);
        byAngles.setJointValues(values);
        assertPoint(byAngles.getEndEffectorPos().getX(), byAngles.getEndEffectorPos().getY(),
                byAngles.getEndEffectorPos().getZ(), byQuaternion.getEndEffectorPos(), 1e-9);
        UrdfShape visual = UrdfRobot.read(turnedElbow("1.1", "quat_xyzw=\"0 0 2 2\"")).getVisuals("tip").get(0);
        assertEquals(1, visual.origin().get(1, 0), 1e-6, "a quaternion of any length is a rotation");
        assertEquals(0, visual.origin().get(0, 0), 1e-6);
    }

    @Test
    void quaternionOriginsOutsideVersion11AndUnknownVersionsAreRefusedByName() {
        UrdfException early = assertThrows(UrdfException.class,
                () -> JointSystem.fromUrdf(turnedElbow(null, "quat_xyzw=\"0 0 0 1\""), "base", "tip"));
        assertTrue(early.getMessage().contains("version 1.1"), early.getMessage());
        UrdfException both = assertThrows(UrdfException.class,
                () -> JointSystem.fromUrdf(turnedElbow("1.1", "rpy=\"0 0 1\" quat_xyzw=\"0 0 0 1\""), "base", "tip"));
        assertTrue(both.getMessage().contains("both rpy and quat_xyzw"), both.getMessage());
        UrdfException zero = assertThrows(UrdfException.class,
                () -> JointSystem.fromUrdf(turnedElbow("1.1", "quat_xyzw=\"0 0 0 0\""), "base", "tip"));
        assertTrue(zero.getMessage().contains("not a rotation"), zero.getMessage());
        for (String version : new String[] {"2.0", "1", "1.0.0", "1.0~pre6"}) {
            UrdfException refused = assertThrows(UrdfException.class,
                    () -> JointSystem.fromUrdf(turnedElbow(version, "rpy=\"0 0 0\""), "base", "tip"));
            assertTrue(refused.getMessage().contains("version=\"" + version + "\"")
                    && refused.getMessage().contains("1.0, 1.1"),
                    refused.getMessage());
        }
    }
}
