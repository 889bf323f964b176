package io.github.iksolver.ik;

import io.github.iksolver.engine.urdf.UrdfReader;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;

import static io.github.iksolver.ik.ManualExampleTest.assertPoint;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The shipped robots' forward kinematics against poses worked out by hand, and the reader's refusals. */
class UrdfTest {
    @TempDir
    Path folder;

    private static void assertDirection(double x, double y, double z, Quaternion orientation, Vector3f axis) {
        Vector3f turned = orientation.rotate(axis);
        assertEquals(x, turned.getX(), 1e-6, "x of " + turned);
        assertEquals(y, turned.getY(), 1e-6, "y of " + turned);
        assertEquals(z, turned.getZ(), 1e-6, "z of " + turned);
    }

    @Test
    void ur5AtZeroAndWithThePanTurned() {
        JointSystem ur5 = Robots.ur5();
        assertEquals(6, ur5.getNumJoints());
        assertEquals("shoulder_pan_joint", ur5.get(0).getName());
        // Shoulder 0.089159 up, 0.13585 across; upper arm 0.425 and forearm 0.39225 along x with
        // the elbow offset -0.1197; wrist offsets 0.093 across, 0.09465 down, 0.0823 across.
        assertPoint(0.81725, 0.19145, -0.005491, ur5.getEndEffectorPos(), 1e-6);
        Quaternion tool = ur5.getEndEffectorOrientation();
        assertDirection(0, 1, 0, tool, Vector3f.UNIT_X);
        assertDirection(0, 0, -1, tool, Vector3f.UNIT_Z);
        ur5.setJointValues(new double[] {Math.PI / 2, 0, 0, 0, 0, 0});
        assertPoint(-0.19145, 0.81725, -0.005491, ur5.getEndEffectorPos(), 1e-6);
    }

    @Test
    void pandaAtZeroPointsItsFlangeDown() {
        JointSystem panda = Robots.panda();
        panda.setJointValues(new double[7]);
        // 0.333 + 0.316 + 0.384 up, 0.088 out, then the flange 0.107 down.
        assertPoint(0.088, 0, 0.926, panda.getEndEffectorPos(), 1e-6);
        Quaternion flange = panda.getEndEffectorOrientation();
        assertDirection(1, 0, 0, flange, Vector3f.UNIT_X);
        assertDirection(0, 0, -1, flange, Vector3f.UNIT_Z);
        assertEquals((float) Math.toDegrees(-0.0698), Robots.panda().getJointAngle(3), 1e-3,
                "a new chain starts at zero clamped into the limits");
    }

    @Test
    void iiwaStraightUpAndBentAtTwoJoints() {
        JointSystem iiwa = Robots.iiwa14();
        assertPoint(0, 0, 1.306, iiwa.getEndEffectorPos(), 1e-6);
        iiwa.setJointValues(new double[] {0, Math.PI / 2, 0, 0, 0, 0, 0});
        // Everything above joint 2 (0.36 up) turns +90° about y: up becomes +x.
        assertPoint(0.946, 0, 0.36, iiwa.getEndEffectorPos(), 1e-6);
        iiwa.setJointValues(new double[] {0, 0, 0, Math.PI / 2, 0, 0, 0});
        // Joint 4 (0.78 up) turns about -y: up becomes -x for the remaining 0.526.
        assertPoint(-0.526, 0, 0.78, iiwa.getEndEffectorPos(), 1e-6);
    }

    private Path write(String name, String body) throws IOException {
        Path file = folder.resolve(name);
        Files.writeString(file, "<?xml version=\"1.0\"?>\n<robot name=\"test\">\n" + body + "</robot>\n");
        return file;
    }

    private static String joint(String name, String type, String parent, String child, String inside) {
        return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\""
                + child
                + "\"/>" + inside + "</joint>\n";
    }

    @Test
    void theManualsBoneChainAsAUrdfHasTheSamePoses() throws IOException {
        String limit = "<axis xyz=\"0 2 0\"/><limit lower=\"-3.2\" upper=\"3.2\"/>";
        Path file = write("bones.urdf", "<link name=\"world\"/><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>"
                + "<link name=\"end\"><visual><geometry><mesh filename=\"package://x/bone.dae\"/></geometry></visual>"
                + "<inertial><mass value=\"1\"/></inertial></link><gazebo "
                        + "reference=\"end\"><material>x</material></gazebo>"
                + "<transmission name=\"t\"><type>simple</type></transmission>"
                + joint("root", "revolute", "world", "a", "<origin xyz=\"1 2 3\"/>" + limit)
                + joint("bicep", "revolute", "a", "b", "<origin xyz=\"2 0 0\"/>" + limit)
                + joint("forearm", "revolute", "b", "c", "<origin xyz=\"3 0 0\"/>" + limit)
                + joint("tip", "fixed", "c", "end", "<origin xyz=\"2 0 0\"/>"));
        JointSystem fromUrdf = JointSystem.fromUrdf(file, "world", "end");
        Bone root = new Bone(new Point3Df(1, 2, 3), 2, 0, Vector3f.UNIT_Y);
        new Bone(new Bone(root, 3, 0, Vector3f.UNIT_Y), 2, 0, Vector3f.UNIT_Y);
        JointSystem fromBones = new JointSystem(root);
        assertEquals(7f, fromUrdf.getMaxReach(), 1e-6f);
        assertEquals(2f, fromUrdf.get(0).getLength(), 1e-6f);
        Random random = new Random(1);
        for (int trial = 0; trial < 50; trial++) {
            double[] values = {random.nextDouble() * 6 - 3, random.nextDouble() * 6 - 3, random.nextDouble() * 6 - 3};
            fromUrdf.setJointValues(values);
            fromBones.setJointValues(values);
            Point3Df a = fromUrdf.getEndEffectorPos();
            Point3Df b = fromBones.getEndEffectorPos();
            assertPoint(b.getX(), b.getY(), b.getZ(), a, 1e-5);
            for (int j = 0; j < 3; j++) {
                Point3Df p = fromUrdf.getJointPos(j);
                Point3Df q = fromBones.getJointPos(j);
                assertPoint(q.getX(), q.getY(), q.getZ(), p, 1e-5);
            }
        }
    }

    @Test
    void continuousJointsWrapAndPrismaticJointsSlideWithinLimits() throws IOException {
        Path file = write("mixed.urdf",
                "<link name=\"base\"/><link name=\"carriage\"/><link name=\"arm\"/><link name=\"hand\"/>"
                + joint("slide", "prismatic", "base", "carriage",
                        "<axis xyz=\"1 0 0\"/><limit lower=\"-0.5\" upper=\"0.5\"/>")
                + joint("spin", "continuous", "carriage", "arm", "<origin xyz=\"0 0 0.2\"/><axis xyz=\"0 0 1\"/>")
                + joint("wrist", "fixed", "arm", "hand", "<origin xyz=\"0.3 0 0\" rpy=\"0 0 0\"/>"));
        JointSystem robot = JointSystem.fromUrdf(file, "base", "hand");
        robot.setJointValues(new double[] {0.25, Math.PI / 2});
        assertPoint(0.25, 0.3, 0.2, robot.getEndEffectorPos(), 1e-6);
        assertThrows(IllegalStateException.class, () -> robot.getJointAngle(0), "a slide has no angle");
        assertThrows(IllegalStateException.class, () -> robot.get(1).setMinAngle(-1), "continuous: no limit to move");
        assertEquals(Float.NEGATIVE_INFINITY, robot.get(1).getMinAngle());
        assertTrue(robot.get(1).isUnlimited());

        IkSolver solver = Robots.workBounded(robot.newSolver());
        double[] out = new double[2];
        // (-0.2, -0.3 sin 60°, 0.2): the slide at -0.35 with the spin at -60°, or at -0.05 with -120°;
        // from a start seven turns round, the spin must come back wrapped into (-π, π].
        IkSolver.Status status = solver.solve(new double[] {0, 7 * 2 * Math.PI + 0.1},
                Goal.position(Point3Df.of(-0.2, -0.3 * Math.sin(Math.PI / 3), 0.2)), out);
        assertEquals(IkSolver.Status.SOLVED, status);
        assertTrue(out[1] > -Math.PI && out[1] <= Math.PI, "wrapped: " + out[1]);
        boolean first = Math.abs(out[0] + 0.35) < 1e-4 && Math.abs(out[1] + Math.PI / 3) < 1e-3;
        boolean second = Math.abs(out[0] + 0.05) < 1e-4 && Math.abs(out[1] + 2 * Math.PI / 3) < 1e-3;
        assertTrue(first || second, "slide " + out[0] + ", spin " + out[1]);
        // Out of the slide's reach: it stops at its limit.
        assertEquals(IkSolver.Status.BEST_EFFORT, solver.solve(new double[2], Goal.position(new Point3Df(2, 0, 0.2f)),
                out));
        assertEquals(0.5, out[0], 1e-12);
        assertEquals(1.2, solver.getPositionError(), 1e-4);
    }

    private void assertRefused(Class<? extends Exception> kind, String mentioned, String body, String base, String tip)
            throws IOException {
        Path file = write("bad.urdf", body);
        Exception e = assertThrows(kind, () -> JointSystem.fromUrdf(file, base, tip));
        assertTrue(e.getMessage().contains(mentioned), "'" + e.getMessage() + "' should name " + mentioned);
    }

    @Test
    void brokenDescriptionsAreRefusedNamingTheElement() throws IOException {
        String links = "<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/><link name=\"d\"/>";
        String limit = "<limit lower=\"-1\" upper=\"1\"/>";
        String ab = joint("j1", "revolute", "a", "b", limit);
        assertRefused(UrdfException.class, "not well-formed", "<link name=\"a\">", "a", "b");
        Path notRobot = folder.resolve("other.urdf");
        Files.writeString(notRobot, "<model/>");
        UrdfException e = assertThrows(UrdfException.class, () -> JointSystem.fromUrdf(notRobot, "a", "b"));
        assertTrue(e.getMessage().contains("<model>"), e.getMessage());
        assertRefused(UrdfException.class, "'j2'", links + ab + joint("j2", "revolute", "b", "ghost", limit), "a", "b");
        assertRefused(UrdfException.class, "'a'", links + "<link name=\"a\"/>", "a", "b");
        assertRefused(UrdfException.class, "joint 'j1' (floating)", links + joint("j1", "floating", "a", "b", ""), "a",
                "b");
        assertRefused(UrdfException.class, "joint 'j1' (planar)", links + joint("j1", "planar", "a", "b", ""), "a",
                "b");
        assertRefused(UrdfException.class, "type 'hinge'", links + joint("j1", "hinge", "a", "b", ""), "a", "b");
        assertRefused(UrdfException.class, "NaN", links + joint("j1", "revolute", "a", "b",
                "<origin xyz=\"0 NaN 0\"/>" + limit), "a", "b");
        assertRefused(UrdfException.class, "needs a <limit>", links + joint("j1", "revolute", "a", "b", ""), "a", "b");
        assertRefused(UrdfException.class, "lower", links + joint("j1", "revolute", "a", "b",
                "<limit lower=\"2\" upper=\"1\"/>"), "a", "b");
        assertRefused(UrdfException.class, "zero <axis>", links + joint("j1", "revolute", "a", "b",
                "<axis xyz=\"0 0 0\"/>" + limit), "a", "b");
        assertRefused(UrdfException.class, "'j3'", links + ab + joint("j3", "revolute", "c", "b", limit), "a", "b");
        assertRefused(UrdfException.class, "no movable joint", links + joint("j1", "fixed", "a", "b", ""), "a", "b");
        assertRefused(IllegalArgumentException.class, "'nowhere'", links + ab, "a", "nowhere");
        assertRefused(IllegalArgumentException.class, "no chain", links + ab + joint("j2", "revolute", "a", "c", limit),
                "b", "c");
        assertRefused(IllegalArgumentException.class, "cycle through link 'c'", links
                + joint("j1", "revolute", "b", "c", limit)
                + joint("j2", "revolute", "c", "b", limit), "a", "c");
    }

    @Test
    void valuesBeyondWhatTheFloatApiCanHoldAreRefusedAtTheDoorNamingTheElement() throws IOException {
        String links = "<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/><link name=\"d\"/>";
        String spin = "<axis xyz=\"0 0 1\"/>";
        String[][] cases = {
            {joint("j1", "continuous", "a", "b", "<origin xyz=\"1e39 0 0\"/>" + spin), "joint 'j1' <origin> xyz"},
            {joint("j1", "continuous", "a", "b", "<origin xyz=\"0 1e300 0\"/>" + spin), "joint 'j1' <origin> xyz"},
            {joint("j1", "continuous", "a", "b", "<origin xyz=\"3e38 0 0\"/>" + spin)
                + joint("j2", "continuous", "b", "c", "<origin xyz=\"3e38 0 0\"/>" + spin), "joint 'j1' <origin> xyz"},
            {joint("j1", "prismatic", "a", "b", "<axis xyz=\"1 0 0\"/><limit lower=\"-1e308\" upper=\"1e308\"/>"),
                "joint 'j1' <limit> lower"},
            {joint("j1", "continuous", "a", "b", spin)
                + joint("j2", "continuous", "b", "c", "<origin xyz=\"0.6e12 0 0\"/>" + spin)
                + joint("j3", "fixed", "c", "d", "<origin xyz=\"0 0.6e12 0\"/>"), "reaches"},
        };
        for (String[] c : cases) {
            Path file = write("huge.urdf", links + c[0]);
            String tip = c[0].contains("j3") ? "d" : c[0].contains("j2") ? "c" : "b";
            UrdfException e = assertThrows(UrdfException.class, () -> JointSystem.fromUrdf(file, "a", tip), c[0]);
            assertTrue(e.getMessage().contains(c[1]), e.getMessage());
        }
        Path fine = write("fine.urdf", links
                + joint("j1", "continuous", "a", "b", "<origin xyz=\"1e11 0 0\"/>" + spin));
        assertEquals(1e11, JointSystem.fromUrdf(fine, "a", "b").getJointPos(0).getX(), 1e5);
    }

    @Test
    void anUnknownEncodingIsAUrdfExceptionNamingTheFile() throws IOException {
        Path file = folder.resolve("encoding.urdf");
        Files.writeString(file,
                "<?xml version=\"1.0\" encoding=\"utf-9\"?>\n<robot name=\"x\"><link name=\"a\"/></robot>\n");
        UrdfException e = assertThrows(UrdfException.class, () -> JointSystem.fromUrdf(file, "a", "a"));
        assertTrue(e.getMessage().contains(file.toString()), e.getMessage());
        assertTrue(e.getMessage().contains("utf-9"), e.getMessage());
    }

    @Test
    void documentsWithADtdOrEntitiesAreRefusedAndNothingIsFetched() throws IOException {
        Path secret = folder.resolve("secret.txt");
        Files.writeString(secret, "s3cret");
        String[] hostile = {
            "<!DOCTYPE robot [<!ENTITY x SYSTEM \"" + secret.toUri()
                    + "\">]><robot name=\"&x;\"><link name=\"a\"/></robot>",
            "<!DOCTYPE robot [<!ENTITY a \"aaaaaaaaaa\"><!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;\">"
                + "<!ENTITY c \"&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;\">]><robot name=\"&c;\"><link name=\"a\"/></robot>",
            "<robot name=\"r\"><link name=\"&undefined;\"/></robot>",
        };
        for (String text : hostile) {
            Path file = folder.resolve("hostile.urdf");
            Files.writeString(file, "<?xml version=\"1.0\"?>\n" + text);
            UrdfException e = assertThrows(UrdfException.class, () -> JointSystem.fromUrdf(file, "a", "a"), text);
            assertTrue(!e.getMessage().contains("s3cret"), e.getMessage());
        }
    }

    @Test
    void aFileFarLargerThanAnyRobotDescriptionIsRefusedWithoutReadingIt() throws IOException {
        Path huge = folder.resolve("huge.urdf");
        try (java.io.RandomAccessFile file = new java.io.RandomAccessFile(huge.toFile(), "rw")) {
            file.setLength(UrdfReader.MAX_FILE_BYTES + 1L);
        }
        UrdfException e = assertThrows(UrdfException.class, () -> JointSystem.fromUrdf(huge, "a", "b"));
        assertTrue(e.getMessage().contains("larger than"), e.getMessage());
    }
}
