package io.github.iksolver.ik;

import io.github.iksolver.math.Matrix;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.testing.UrdfText;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;
import java.util.List;

import static io.github.iksolver.testing.UrdfText.axis;
import static io.github.iksolver.testing.UrdfText.joint;
import static io.github.iksolver.testing.UrdfText.limit;
import static io.github.iksolver.testing.UrdfText.links;
import static io.github.iksolver.testing.UrdfText.write;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * URDF mimic joints: a follower is no variable, its value is multiplier × leader + offset, its
 * motion rides on its leader's Jacobian column, and the leader's range keeps it within its own
 * limits. Checked on a gripper of our own (a turning wrist, two prismatic fingers, the second
 * mimicking the first the other way) against hand-computed positions and finite differences.
 */
class MimicJointsTest {
    @TempDir
    Path folder;

    private Path gripper(double multiplier, double offset) {
        return write(folder, "gripper.urdf", UrdfText.mimicGripper(multiplier, offset));
    }

    @Test
    void aFollowerIsNoVariableAndMovesWithItsLeader() throws Exception {
        JointSystem system = JointSystem.fromUrdf(gripper(1, 0), "base", "left_tip", "right_tip");
        IkSolver solver = system.newSolver();
        assertEquals(List.of("wrist", "left_slide"), solver.getJointNames());
        assertEquals(2, system.getNumJoints());
        double[] values = {Math.PI / 2, 0.02};
        double[] position = new double[3];
        // Turned a quarter about z, +y becomes -x: the left finger at (-0.02, 0, 0.17), the right at (+0.02, 0, 0.17).
        solver.getEndEffectorPosition(values, 0, position);
        assertEquals(-0.02, position[0], 1e-12);
        assertEquals(0.17, position[2], 1e-12);
        solver.getEndEffectorPosition(values, 1, position);
        assertEquals(0.02, position[0], 1e-12);
        assertEquals(0, position[1], 1e-12);
        system.setJointValues(values);
        assertEquals(2, system.getJointValues().length);
        assertEquals(0.02, system.getJointValues()[1], 0);
    }

    @Test
    void theLeadersRangeKeepsEveryFollowerWithinItsLimits() throws Exception {
        IkSolver same = JointSystem.fromUrdf(gripper(1, 0), "base", "left_tip", "right_tip").newSolver();
        assertEquals(0.03, same.getMaxValue(1), 1e-15, "the follower's upper limit binds the leader");
        assertEquals(0, same.getMinValue(1), 0);
        // right = 0.5 left + 0.01 within [0, 0.03]: left within [-0.02, 0.04], and its own [0, 0.04].
        IkSolver half = JointSystem.fromUrdf(gripper(0.5, 0.01), "base", "left_tip", "right_tip").newSolver();
        assertEquals(0.04, half.getMaxValue(1), 1e-15);
        assertEquals(0, half.getMinValue(1), 0);
        double[] position = new double[3];
        half.getEndEffectorPosition(new double[] {0, 0.04}, 1, position);
        assertEquals(-0.03, position[1], 1e-12, "0.5 × 0.04 + 0.01 along -y");
        // No value of the leader keeps right = left + 0.05 within [0, 0.03]: the leader keeps its range.
        IkSolver impossible = JointSystem.fromUrdf(gripper(1, 0.05), "base", "left_tip", "right_tip").newSolver();
        assertEquals(0.04, impossible.getMaxValue(1), 0);
    }

    @Test
    void theLeadersColumnCarriesItsFollowersMotion() throws Exception {
        JointSystem system = JointSystem.fromUrdf(gripper(-2, 0.03), "base", "right_tip", "left_tip");
        system.setJointValues(new double[] {0.3, 0.01});
        Matrix jacobian = system.getJacobian();
        assertEquals(2, jacobian.getColumnCount());
        IkSolver solver = system.newSolver();
        double h = 1e-6;
        for (int c = 0; c < 2; c++) {
            double[] plus = {0.3, 0.01};
            double[] minus = {0.3, 0.01};
            plus[c] += h;
            minus[c] -= h;
            double[] p = new double[3];
            double[] m = new double[3];
            solver.getEndEffectorPosition(plus, 0, p);
            solver.getEndEffectorPosition(minus, 0, m);
            for (int r = 0; r < 3; r++) {
                assertEquals((p[r] - m[r]) / (2 * h), jacobian.get(r, c), 1e-7, "row " + r + ", column " + c);
            }
        }
        // d(right)/d(left): -2 along the hand's -y, the hand turned 0.3 about z: (-2 sin 0.3, 2 cos 0.3, 0).
        assertEquals(-2 * Math.sin(0.3), jacobian.get(0, 1), 1e-9);
        assertEquals(2 * Math.cos(0.3), jacobian.get(1, 1), 1e-9);
    }

    @Test
    void aGoalOnTheFollowersLinkIsReachedThroughItsLeader() throws Exception {
        IkSolver solver = JointSystem.fromUrdf(gripper(1, 0), "base", "left_tip", "right_tip").newSolver();
        double[] target = new double[3];
        solver.getEndEffectorPosition(new double[] {-0.7, 0.025}, 1, target);
        double[] out = new double[2];
        Goal[] goals = {null, Goal.position(target[0], target[1], target[2])};
        assertEquals(IkSolver.Status.SOLVED, solver.solve(new double[] {0, 0}, goals, out));
        assertTrue(solver.isReached(1));
        // The right tip lies 0.025 from the wrist's axis only where the left finger slid 0.025: met within the
        // default tolerance.
        assertEquals(0.025, out[1], 1e-5, "the right finger's goal met by sliding the left");
        // Both fingers' goals, symmetric as the mimic keeps them: met together.
        double[] left = new double[3];
        solver.getEndEffectorPosition(new double[] {1.1, 0.012}, 0, left);
        double[] right = new double[3];
        solver.getEndEffectorPosition(new double[] {1.1, 0.012}, 1, right);
        Goal[] both = {Goal.position(left[0], left[1], left[2]), Goal.position(right[0], right[1], right[2])};
        assertEquals(IkSolver.Status.SOLVED, solver.solve(new double[] {0, 0}, both, out));
        assertEquals(0.012, out[1], 1e-5);
    }

    @Test
    void everyMethodOfTheMainLoopKeepsTheFollowerOnItsLeader() throws Exception {
        for (SolverMethod method : SolverMethod.values()) {
            JointSystem system = JointSystem.fromUrdf(gripper(1, 0), "base", "left_tip", "right_tip");
            system.setMethod(method);
            Bone right = system.getEndEffector("right_tip");
            Point3Df start = system.getEndEffectorPos(right);
            system.setDesiredEndEffectorPos(right, new Point3Df(start.getX() + 0.01f, start.getY() - 0.01f,
                    start.getZ()));
            for (int frame = 0; frame < 50; frame++) {
                system.moveToTarget();
            }
            double[] values = system.getJointValues();
            IkSolver solver = system.newSolver();
            double[] left = new double[3];
            double[] rightAt = new double[3];
            solver.getEndEffectorPosition(values, 0, left);
            solver.getEndEffectorPosition(values, 1, rightAt);
            // The fingers stay mirror images about the wrist's axis, whatever the method did.
            assertEquals(-left[0], rightAt[0], 1e-9, method.toString());
            assertEquals(-left[1], rightAt[1], 1e-9, method.toString());
            Point3Df drawn = system.getEndEffectorPos(right);
            assertEquals(rightAt[0], drawn.getX(), 1e-6, method + ": the system's own pose agrees");
        }
    }

    @Test
    void aFollowerWhoseLeaderIsOutsideTheTreeHoldsItsOffset() throws Exception {
        IkSolver solver = JointSystem.fromUrdf(gripper(1, 0.01), "base", "right_tip").newSolver();
        assertEquals(List.of("wrist"), solver.getJointNames());
        double[] position = new double[3];
        solver.getEndEffectorPosition(new double[] {0}, 0, position);
        assertEquals(-0.01, position[1], 1e-12, "the leader at rest, 0; the follower at 1 × 0 + 0.01 along -y");
        Quaternion turn = solver.getEndEffectorOrientation(new double[] {0}, 0);
        assertEquals(1, Math.abs(turn.getW()), 1e-6);
    }

    @Test
    void aMimicThatLoopsOrNamesNoJointIsReadAsNone() throws Exception {
        String base = links("base", "a", "b") + joint("j1", "revolute", "base", "a", axis(0, 0, 1) + limit(-1, 1)
                + "<mimic joint=\"j2\"/>");
        Path loop = write(folder, "loop.urdf", base + joint("j2", "revolute", "a", "b", axis(0, 0, 1) + limit(-1, 1)
                + "<mimic joint=\"j1\"/>"));
        assertEquals(List.of("j1", "j2"), JointSystem.fromUrdf(loop, "base", "b").newSolver().getJointNames());
        // As a published hand has it: a finger mimicking a joint named without its side's prefix.
        Path missing = write(folder, "missing.urdf", links("base", "a", "b") + joint("j1", "revolute", "base", "a",
                axis(0, 0, 1) + limit(-1, 1)) + joint("j2", "revolute", "a", "b", axis(0, 0, 1) + limit(-1, 1)
                + "<mimic joint=\"nothing\"/>"));
        assertEquals(List.of("j1", "j2"), JointSystem.fromUrdf(missing, "base", "b").newSolver().getJointNames());
    }

    @Test
    void batchesOnSeveralThreadsAnswerAsOneByOne() throws Exception {
        IkSolver solver = JointSystem.fromUrdf(gripper(1, 0), "base", "left_tip", "right_tip").newSolver();
        java.util.Random random = new java.util.Random(6);
        int count = 64;
        double[][] starts = new double[count][2];
        Goal[] goals = new Goal[count];
        double[] position = new double[3];
        for (int i = 0; i < count; i++) {
            solver.getEndEffectorPosition(new double[] {3 * (2 * random.nextDouble() - 1), 0.03 * random.nextDouble()},
                    1, position);
            goals[i] = Goal.position(position[0], position[1], position[2]);
        }
        double[][] batch = new double[count][2];
        solver.solveAll(starts, goals, batch, 2);
        double[] one = new double[2];
        for (int i = 0; i < count; i++) {
            solver.solve(starts[i], goals[i], one);
            assertEquals(one[0], batch[i][0], 0, "goal " + i);
            assertEquals(one[1], batch[i][1], 0, "goal " + i);
        }
    }
}
