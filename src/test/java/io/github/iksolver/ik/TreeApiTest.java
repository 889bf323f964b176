package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

import static io.github.iksolver.testing.UrdfText.axis;
import static io.github.iksolver.testing.UrdfText.joint;
import static io.github.iksolver.testing.UrdfText.limit;
import static io.github.iksolver.testing.UrdfText.links;
import static io.github.iksolver.testing.UrdfText.origin;
import static io.github.iksolver.testing.UrdfText.write;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The manual's objects on trees: bones with several children, goals per end effector, URDF trees. */
class TreeApiTest {
    @TempDir
    Path folder;

    /** A palm on a wrist, with two fingers of two bones each and a thumb of one; all axes +Z. */
    private static Bone[] hand() {
        Bone wrist = new Bone(Point3Df.ORIGIN, 1, 0, Vector3f.UNIT_Z);
        Bone index = new Bone(wrist, 0.5, 0, Vector3f.UNIT_Z);
        Bone middle = new Bone(wrist, 0.6, 0, Vector3f.UNIT_Z);
        Bone indexTip = new Bone(index, 0.3, 0, Vector3f.UNIT_Z);
        Bone thumb = new Bone(wrist, 0.4, 0, Vector3f.UNIT_Z);
        Bone middleTip = new Bone(middle, 0.2, 0, Vector3f.UNIT_Z);
        return new Bone[] {wrist, index, middle, indexTip, thumb, middleTip};
    }

    @Test
    void bonesBranchAndTheChildlessOnesAreTheEndEffectorsDepthFirst() {
        Bone[] b = hand();
        JointSystem system = new JointSystem(b[0]);
        assertEquals(List.of(b[1], b[2], b[4]), b[0].getChildren());
        assertSame(b[1], b[0].getChild());
        assertSame(b[0], b[2].getParent());
        assertNull(b[3].getChild());
        assertEquals(List.of(b[3], b[5], b[4]), system.getEndEffectors());
        // Lengths survive the branching, and every finger starts at the wrist's end.
        assertEquals(1, b[0].getLength(), 1e-6);
        assertEquals(0.3, b[3].getLength(), 1e-6);
        assertEquals(0.4, b[4].getLength(), 1e-6);
        assertEquals(0, b[2].getJointPos().distance(Point3Df.of(1, 0, 0)), 1e-6);
        // Forward kinematics by hand: wrist at 90°, the middle finger straight on, its tip at 45°.
        b[0].setAngleConstraint(-180, 180);
        b[5].setAngleConstraint(-180, 180);
        b[0].setJointAngle(90);
        b[5].setJointAngle(45);
        double c = Math.cos(Math.PI / 4);
        assertEquals(0, b[5].getEndPos().distance(Point3Df.of(-0.2 * c, 1 + 0.6 + 0.2 * c, 0)), 1e-6);
        assertEquals(0, b[4].getEndPos().distance(Point3Df.of(0, 1.4, 0)), 1e-6);
        // Lengthening the wrist moves all three fingers with its end.
        b[0].setLength(2);
        assertEquals(0, b[4].getJointPos().distance(Point3Df.of(0, 2, 0)), 1e-6);
        assertEquals(0, b[1].getJointPos().distance(Point3Df.of(0, 2, 0)), 1e-6);
    }

    @Test
    void goalsPerEndEffectorAreSetReadAndCleared() {
        Bone[] b = hand();
        JointSystem system = new JointSystem(b[0]);
        for (Bone bone : b) {
            bone.setAngleConstraint(-180, 180);
        }
        // Goals both reachable at once: where the tips are in a pose of the hand's own.
        double[] pose = {30, 20, -40, 15, 60, 10};
        for (int i = 0; i < b.length; i++) {
            b[i].setJointAngle(pose[i]);
        }
        Point3Df indexGoal = b[3].getEndPos();
        Point3Df thumbGoal = b[4].getEndPos();
        for (Bone bone : b) {
            bone.setJointAngle(0);
        }
        system.setDesiredEndEffectorPos(b[3], indexGoal);
        system.setDesiredEndEffectorPos(b[4], thumbGoal);
        assertEquals(indexGoal, system.getDesiredEndEffectorPos(b[3]));
        // The one-argument forms mean the first end effector: the index finger here.
        assertEquals(indexGoal, system.getDesiredEndEffectorPos());
        assertNull(system.getDesiredEndEffectorPos(b[5]));
        assertTrue(system.solve().converged());
        assertTrue(system.getError(b[3]) <= system.getTolerance());
        assertTrue(system.getError(b[4]) <= system.getTolerance());
        assertEquals(system.getError(b[3]), system.getError(), 0);
        system.clearDesiredEndEffector(b[3]);
        assertNull(system.getDesiredEndEffectorPos(b[3]));
        assertThrows(IllegalStateException.class, system::getError);
        assertThrows(IllegalStateException.class, () -> system.getError(b[3]));
    }

    @Test
    void badTreeInputIsRefusedNamingTheParameter() {
        Bone[] b = hand();
        JointSystem system = new JointSystem(b[0]);
        IllegalArgumentException notAnEffector = assertThrows(IllegalArgumentException.class,
                () -> system.setDesiredEndEffectorPos(b[1], Point3Df.ORIGIN));
        assertTrue(notAnEffector.getMessage().startsWith("tip must be an end effector"), notAnEffector.getMessage());
        Bone stranger = new Bone(Point3Df.ORIGIN, 1, 0, Vector3f.UNIT_Z);
        assertThrows(IllegalArgumentException.class, () -> system.setDesiredEndEffectorPos(stranger, Point3Df.ORIGIN));
        assertThrows(IllegalArgumentException.class, () -> system.setDesiredEndEffectorPos((Bone) null,
                Point3Df.ORIGIN));
        assertThrows(IllegalArgumentException.class, () -> system.getEndEffector("no such bone"));
        IkSolver solver = system.newSolver();
        assertEquals(List.of("bone3", "bone5", "bone4"), solver.getEffectorNames());
        assertEquals(6, solver.getJointNames().size());
        IllegalArgumentException length = assertThrows(IllegalArgumentException.class,
                () -> solver.solve(new double[6], new Goal[2], new double[6]));
        assertTrue(length.getMessage().contains("one entry per end effector"), length.getMessage());
        IllegalArgumentException none = assertThrows(IllegalArgumentException.class,
                () -> solver.solve(new double[6], new Goal[3], new double[6]));
        assertTrue(none.getMessage().contains("at least one goal"), none.getMessage());
        assertThrows(IndexOutOfBoundsException.class, () -> solver.getEndEffectorPos(new double[6], 3));
        assertThrows(IllegalArgumentException.class, () -> solver.setPosture(new double[6], 0));
        assertThrows(IllegalArgumentException.class, () -> solver.setPosture(new double[5], 0.5));
        assertThrows(IllegalArgumentException.class, () -> Goal.position(Point3Df.ORIGIN).withWeight(0));
        assertThrows(IllegalArgumentException.class, () -> Goal.position(Point3Df.ORIGIN).withPriority(-1));
        assertThrows(IllegalArgumentException.class,
                () -> Goal.position(Point3Df.ORIGIN).withPriority(Goal.MAX_PRIORITY + 1));
    }

    @Test
    void urdfTreesSpanTheBaseAndEveryTip() throws IOException {
        JointSystem humanoid = Robots.humanoid();
        assertEquals(27, humanoid.getNumJoints());
        assertEquals(List.of("left_hand", "right_hand", "left_sole", "right_sole"),
                humanoid.newSolver().getEffectorNames());
        Bone leftSole = humanoid.getEndEffector("left_sole");
        assertEquals("left_ankle_roll", leftSole.getName());
        // The whole robot: every leaf link from the one root.
        JointSystem whole = JointSystem.fromUrdf(Robots.urdf("humanoid"));
        assertEquals(27, whole.getNumJoints());
        assertEquals(4, whole.getEndEffectors().size());
        // Joints shared by two tips are there once: two fingers of a hand share the wrist.
        JointSystem twoFingers = JointSystem.fromUrdf(Robots.urdf("hand"), "forearm", "ff_tip", "mf_tip");
        assertEquals(2 + 4 + 4, twoFingers.getNumJoints());
        assertEquals(List.of("WRJ2", "WRJ1", "FFJ4", "FFJ3", "FFJ2", "FFJ1", "MFJ4", "MFJ3", "MFJ2", "MFJ1"),
                twoFingers.newSolver().getJointNames());

        Path forked = write(folder, "forked.urdf", links("base", "a", "b", "c")
                + joint("j1", "revolute", "base", "a", axis(0, 0, 1) + limit(-1, 1))
                + joint("f1", "fixed", "a", "b", origin(1, 0, 0))
                + joint("f2", "fixed", "a", "c", origin(0, 1, 0)));
        UrdfException shared = assertThrows(UrdfException.class, () -> JointSystem.fromUrdf(forked, "base", "b", "c"));
        assertTrue(shared.getMessage().contains("behind the same joint"), shared.getMessage());
        assertThrows(IllegalArgumentException.class, () -> JointSystem.fromUrdf(forked, "base", "b", "b"));
        assertThrows(IllegalArgumentException.class, () -> JointSystem.fromUrdf(forked, "base", new String[0]));
        assertThrows(IllegalArgumentException.class, () -> JointSystem.fromUrdf(forked, "base", "b", "nowhere"));
        // The whole-robot form leaves out the second leaf behind the same joint.
        assertEquals(1, JointSystem.fromUrdf(forked).getEndEffectors().size());
    }
}
