package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.FiniteDifferences;
import io.github.iksolver.testing.Robots;
import io.github.iksolver.testing.UrdfText;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;

import static io.github.iksolver.testing.UrdfText.axis;
import static io.github.iksolver.testing.UrdfText.joint;
import static io.github.iksolver.testing.UrdfText.limit;
import static io.github.iksolver.testing.UrdfText.origin;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The centre of mass from the links' {@code <inertial>} masses: a few boxes' centre computed by
 * hand, its Jacobian against finite differences, and masses of links outside the joints spanned.
 */
class CenterOfMassTest {
    @TempDir
    Path folder;

    private static String link(String name, double mass, double x, double y, double z) {
        return "<link name=\"" + name + "\"><inertial><origin xyz=\"" + x + " " + y + " " + z + "\"/><mass value=\""
                + mass + "\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>";
    }

    /**
     * A base of 4 kg at (0, 0, 0.1), a column turning about z carrying 2 kg at (0, 0, 0.5), an arm turning about y
     * from 1 m up carrying 1 kg at 0.5 m along x, and a 3 kg weight fixed on the arm's end (at 1 m along x).
     */
    private Path boxes() {
        return UrdfText.write(folder, "boxes.urdf", link("base", 4, 0, 0, 0.1) + link("column", 2, 0, 0, 0.5)
                + link("arm", 1, 0.5, 0, 0) + link("weight", 3, 0, 0, 0) + "<link name=\"tip\"/>"
                + joint("turn", "revolute", "base", "column", axis(0, 0, 1) + limit(-3, 3))
                + joint("lift", "revolute", "column", "arm", origin(0, 0, 1) + axis(0, 1, 0) + limit(-3, 3))
                + joint("hold", "fixed", "arm", "weight", origin(1, 0, 0))
                + joint("end", "fixed", "weight", "tip", origin(0.1, 0, 0)));
    }

    @Test
    void theCentreOfBoxesIsTheirMassWeightedMean() throws Exception {
        JointSystem robot = JointSystem.fromUrdf(boxes(), "base", "tip");
        assertEquals(10, robot.getMass(), 1e-12);
        // At rest: (4·0 + 2·0 + 1·0.5 + 3·1, 0, 4·0.1 + 2·0.5 + 1·1 + 3·1) / 10.
        assertArrayEquals(new double[] {0.35, 0, 0.54}, robot.getCenterOfMass(), 1e-12);
        // The arm lifted a quarter about y turns its x to -z: its masses hang below its joint, on the column's axis,
        // whatever the column's turn.
        robot.setJointValues(new double[] {Math.PI / 2, Math.PI / 2});
        double z = (4 * 0.1 + 2 * 0.5 + 1 * (1 - 0.5) + 3 * (1 - 1)) / 10;
        assertArrayEquals(new double[] {0, 0, z}, robot.getCenterOfMass(), 1e-12);
    }

    @Test
    void aSubtreesCentreIsTheMeanOfTheMassesItsJointCarries() throws Exception {
        JointSystem robot = JointSystem.fromUrdf(boxes(), "base", "tip");
        Bone turn = robot.get(0);
        Bone lift = robot.get(1);
        // From the lift: the arm's 1 kg at 0.5 m and the weight's 3 kg at 1 m, both 1 m up.
        assertEquals(4, robot.getMass(lift), 1e-12);
        assertArrayEquals(new double[] {(0.5 + 3) / 4, 0, 1}, robot.getCenterOfMass(lift), 1e-12);
        // From the turn: the column's 2 kg at 0.5 m up too; the base's 4 kg is no joint's.
        assertEquals(6, robot.getMass(turn), 1e-12);
        assertArrayEquals(new double[] {(0.5 + 3) / 6, 0, (2 * 0.5 + 1 + 3) / 6}, robot.getCenterOfMass(turn), 1e-12);
        robot.setJointValues(new double[] {Math.PI / 2, Math.PI / 2});
        assertArrayEquals(new double[] {0, 0, (1 * 0.5 + 3 * 0) / 4.0}, robot.getCenterOfMass(lift), 1e-12);
        double[] at = {0.4, -0.7};
        robot.setJointValues(at);
        FiniteDifferences.assertJacobian(robot.getCenterOfMassJacobian(lift), at, (values, xyz) -> {
            robot.setJointValues(values);
            System.arraycopy(robot.getCenterOfMass(lift), 0, xyz, 0, 3);
        }, 1e-8);
        JointSystem other = JointSystem.fromUrdf(boxes(), "base", "tip");
        IllegalArgumentException foreign = assertThrows(IllegalArgumentException.class,
                () -> robot.getCenterOfMass(other.get(1)));
        assertTrue(foreign.getMessage().contains("from"), foreign.getMessage());
    }

    @Test
    void theJacobianIsTheCentresDerivative() throws Exception {
        JointSystem robot = JointSystem.fromUrdf(boxes(), "base", "tip");
        assertJacobianIsTheDerivative(robot, new double[] {0.4, -0.7}, 1e-8);
    }

    /** Asserts that the centre of mass's Jacobian at {@code at} is its central finite difference, column by column. */
    private static void assertJacobianIsTheDerivative(JointSystem robot, double[] at, double tolerance) {
        robot.setJointValues(at);
        FiniteDifferences.assertJacobian(robot.getCenterOfMassJacobian(), at, (values, xyz) -> {
            robot.setJointValues(values);
            System.arraycopy(robot.getCenterOfMass(), 0, xyz, 0, 3);
        }, tolerance);
    }

    @Test
    void linksOutsideTheJointsSpannedCountAtRest() throws Exception {
        // Solving only the column: the arm and the weight ride on it, at rest (the lift joint at 0).
        JointSystem column = JointSystem.fromUrdf(boxes(), "base", "column");
        assertEquals(10, column.getMass(), 1e-12);
        assertArrayEquals(new double[] {0.35, 0, 0.54}, column.getCenterOfMass(), 1e-12);
        column.setJointValues(new double[] {Math.PI});
        assertArrayEquals(new double[] {-0.35, 0, 0.54}, column.getCenterOfMass(), 1e-12);
    }

    @Test
    void aMasslessRobotHasItsCentreAtTheOriginAndANegativeMassIsRefused() throws Exception {
        JointSystem bones = Robots.alternatingHinges(3, 1,
                Vector3f.UNIT_Y, Vector3f.UNIT_Z);
        assertEquals(0, bones.getMass());
        assertArrayEquals(new double[3], bones.getCenterOfMass());
        String negative = link("base", -1, 0, 0, 0) + "<link name=\"a\"/>" + joint("j", "revolute", "base", "a",
                axis(0, 0, 1) + limit(-1, 1));
        UrdfException e = assertThrows(UrdfException.class, () -> JointSystem.fromUrdf(UrdfText.write(folder,
                "negative.urdf", negative), "base", "a"));
        assertTrue(e.getMessage().contains("below 0"), e.getMessage());
    }

    @Test
    void bonesWithMassesHaveTheirCentreAtTheirMiddles() {
        // The manual's arm: bones of 2, 3 and 2 along +x, turning about +y.
        Bone root = new Bone(new Point3Df(0, 0, 0), 2, 0,
                new Vector3f(0, 1, 0));
        Bone b1 = new Bone(root, 3, 0, new Vector3f(0, 1, 0));
        Bone b2 = new Bone(b1, 2, 0, new Vector3f(0, 1, 0));
        JointSystem arm = new JointSystem(root);
        root.setMass(1);
        b1.setMass(2);
        b2.setMass(3);
        assertEquals(6, arm.getMass(), 0);
        assertEquals(3, b2.getMass(), 0);
        // Middles at x = 1, 3.5 and 6: (1 + 7 + 18) / 6.
        assertArrayEquals(new double[] {26.0 / 6, 0, 0}, arm.getCenterOfMass(), 1e-12);
        b1.setLength(5);
        // Middles at 1, 4.5 and 8.
        assertArrayEquals(new double[] {(1 + 9 + 24) / 6.0, 0, 0}, arm.getCenterOfMass(), 1e-12);
        // The Jacobian against finite differences, at a bent pose.
        assertJacobianIsTheDerivative(arm, new double[] {0.3, -0.8, 0.5}, 1e-7);
        b2.setMass(0);
        assertEquals(3, arm.getMass(), 0);
        assertThrows(IllegalArgumentException.class, () -> b1.setMass(-1));
    }
}
