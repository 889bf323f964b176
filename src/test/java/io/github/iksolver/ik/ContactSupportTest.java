package io.github.iksolver.ik;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The support polygon of links in contact, from their collision geometry: a biped with a box foot
 * and a ball foot, each under a sole frame fixed to it, its corners worked out by hand.
 */
class ContactSupportTest {
    @TempDir
    Path folder;

    private static String leg(String side, double y, String collision) {
        return "<link name=\"" + side + "_foot\"><collision>" + collision + "</collision></link>"
                + "<link name=\"" + side + "_sole\"/>"
                + "<joint name=\"" + side + "_hip\" type=\"revolute\"><parent link=\"pelvis\"/><child link=\"" + side
                + "_foot\"/><origin xyz=\"0 " + y + " -0.8\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\"/>"
                + "</joint><joint name=\"" + side + "_sole_joint\" type=\"fixed\"><parent link=\"" + side
                + "_foot\"/><child link=\"" + side + "_sole\"/><origin xyz=\"0 0 -0.05\"/></joint>";
    }

    private Path biped() throws IOException {
        Path file = folder.resolve("biped.urdf");
        Files.writeString(file, "<?xml version=\"1.0\"?><robot name=\"biped\"><link name=\"pelvis\"/>"
                + leg("left", 0.1, "<origin xyz=\"0.03 0 -0.04\"/><geometry><box size=\"0.2 0.1 0.02\"/></geometry>")
                + leg("right", -0.1, "<origin xyz=\"0 0 -0.02\"/><geometry><sphere radius=\"0.03\"/></geometry>")
                + leg("mesh", 0.3, "<geometry><mesh filename=\"foot.stl\"/></geometry>")
                + "</robot>");
        return file;
    }

    /** Asserts the polygon's vertices are {@code expected}'s pairs, in any order, to float rounding. */
    private static void assertVertices(double[] expected, double[] polygon) {
        assertEquals(expected.length, polygon.length, java.util.Arrays.toString(polygon));
        List<double[]> left = new ArrayList<>();
        for (int i = 0; i < polygon.length; i += 2) {
            left.add(new double[] {polygon[i], polygon[i + 1]});
        }
        for (int i = 0; i < expected.length; i += 2) {
            double x = expected[i];
            double y = expected[i + 1];
            assertTrue(left.removeIf(p -> Math.abs(p[0] - x) < 1e-6 && Math.abs(p[1] - y) < 1e-6),
                    "(" + x + ", " + y + ") among " + java.util.Arrays.toString(polygon));
        }
    }

    @Test
    void aBoxFootsBottomCornersAndABallFootsLowestPointMakeThePolygon() throws IOException {
        UrdfRobot robot = UrdfRobot.read(biped());
        JointSystem system = robot.newJointSystem();
        CenterOfMassGoal balance = CenterOfMassGoal.insideContacts(robot, system, "left_sole", "right_sole");
        // The box's bottom face: x 0.03 ± 0.1, y 0.1 ± 0.05; the ball's lowest point under its centre.
        assertVertices(new double[] {-0.07, 0.05, 0.13, 0.05, 0.13, 0.15, -0.07, 0.15, 0, -0.1},
                balance.getSupportPolygon());
    }

    @Test
    void aTiltedFootStandsOnItsLowestEdge() throws IOException {
        UrdfRobot robot = UrdfRobot.read(biped());
        JointSystem system = robot.newJointSystem();
        double[] values = system.getJointValues();
        double tilt = 0.3;
        for (int j = 0; j < values.length; j++) {
            if (system.get(j).getName().equals("left_hip")) {
                values[j] = tilt;
            }
        }
        system.setJointValues(values);
        CenterOfMassGoal balance = CenterOfMassGoal.insideContacts(robot, system, "left_sole");
        // The bottom face's front corners (0.13, -0.05 from the hip) turned about y: the lowest edge.
        double x = 0.13 * Math.cos(tilt) - 0.05 * Math.sin(tilt);
        assertVertices(new double[] {x, 0.05, x, 0.15}, balance.getSupportPolygon());
    }

    @Test
    void ofEachBodysPointsOnlyThoseNearItsLowestTouchTheGround() {
        // A foot's eight box corners, its top 3 cm up; a second body's points at another height.
        double[] foot = new double[24];
        for (int corner = 0; corner < 8; corner++) {
            foot[3 * corner] = (corner & 1) == 0 ? 0 : 0.2;
            foot[3 * corner + 1] = (corner & 2) == 0 ? 0 : 0.1;
            foot[3 * corner + 2] = (corner & 4) == 0 ? 0.004 * (corner & 1) : 0.03;
        }
        // The foot's bottom four (4 mm of tilt within the band), not its top.
        assertVertices(new double[] {0, 0, 0.2, 0, 0.2, 0.1, 0, 0.1},
                CenterOfMassGoal.insideLowestPoints(foot).getSupportPolygon());
        // Each body its own lowest: a body half a metre up keeps its lowest two (the third is 1 cm above them).
        double[] other = {1, 1, 0.5, 1, 1.2, 0.504, 1.2, 1.2, 0.51};
        assertVertices(new double[] {1, 1, 1, 1.2}, CenterOfMassGoal.insideLowestPoints(other).getSupportPolygon());
        // Both: their hull, where the foot's corner (0.2, 0.1) falls inside.
        assertVertices(new double[] {0, 0, 0.2, 0, 1, 1, 1, 1.2, 0, 0.1},
                CenterOfMassGoal.insideLowestPoints(foot, other).getSupportPolygon());
        assertThrows(IllegalArgumentException.class, () -> CenterOfMassGoal.insideLowestPoints());
        IllegalArgumentException odd = assertThrows(IllegalArgumentException.class,
                () -> CenterOfMassGoal.insideLowestPoints(new double[] {1, 2}));
        assertTrue(odd.getMessage().startsWith("bodies[0]"), odd.getMessage());
        IllegalArgumentException nan = assertThrows(IllegalArgumentException.class,
                () -> CenterOfMassGoal.insideLowestPoints(new double[] {1, 2, Double.NaN}));
        assertTrue(nan.getMessage().startsWith("bodies[0][2]"), nan.getMessage());
    }

    @Test
    void aContactWithoutABoxCylinderOrSphereIsRefusedNamingIt() throws IOException {
        UrdfRobot robot = UrdfRobot.read(biped());
        JointSystem system = robot.newJointSystem();
        IllegalArgumentException mesh = assertThrows(IllegalArgumentException.class,
                () -> CenterOfMassGoal.insideContacts(robot, system, "mesh_sole"));
        assertTrue(mesh.getMessage().contains("'mesh_sole'") && mesh.getMessage().contains("inside"),
                mesh.getMessage());
        IllegalArgumentException unknown = assertThrows(IllegalArgumentException.class,
                () -> CenterOfMassGoal.insideContacts(robot, system, "nowhere"));
        assertTrue(unknown.getMessage().contains("'nowhere'"), unknown.getMessage());
        assertThrows(IllegalArgumentException.class, () -> CenterOfMassGoal.insideContacts(robot, system));
    }
}
