package io.github.iksolver.ik;

import io.github.iksolver.math.Matrix;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.FiniteDifferences;
import io.github.iksolver.testing.Robots;
import io.github.iksolver.testing.UrdfText;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;
import java.util.List;

import static io.github.iksolver.testing.UrdfText.axis;
import static io.github.iksolver.testing.UrdfText.joint;
import static io.github.iksolver.testing.UrdfText.limit;
import static io.github.iksolver.testing.UrdfText.links;
import static io.github.iksolver.testing.UrdfText.origin;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * A floating base: six values before the joints (the base's position, then its rotation vector in
 * the world), checked against forward kinematics by hand and finite differences, and solved with
 * the joints: a humanoid whose soles hold while a hand reaches where a fixed pelvis cannot, a body
 * turned past half a turn, a bone tree that walks to a target beyond its reach.
 */
class FloatingBaseTest {
    @TempDir
    Path folder;

    /** A body with one leg: a hip turning about y at (0.1, 0, 0), the foot 0.5 below it. */
    private Path leg() {
        return UrdfText.write(folder, "leg.urdf", links("body", "thigh", "foot")
                + joint("hip", "revolute", "body", "thigh", origin(0.1, 0, 0) + axis(0, 1, 0) + limit(-2, 2))
                + joint("ankle", "fixed", "thigh", "foot", origin(0, 0, -0.5)));
    }

    /** {@code v} turned about the rotation vector {@code r} by Rodrigues' formula on vectors. */
    private static double[] turned(double[] r, double[] v) {
        double angle = Math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
        double[] k = {r[0] / angle, r[1] / angle, r[2] / angle};
        double[] cross = {k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0]};
        double dot = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
        double[] out = new double[3];
        for (int i = 0; i < 3; i++) {
            out[i] = v[i] * Math.cos(angle) + cross[i] * Math.sin(angle) + k[i] * dot * (1 - Math.cos(angle));
        }
        return out;
    }

    /** The product of two quaternions (w, x, y, z). */
    private static double[] times(double[] a, double[] b) {
        return new double[] {
            a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
            a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
            a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
    }

    @Test
    void theFirstSixValuesPlaceTheBaseAndTurnItAboutItsOrigin() throws Exception {
        JointSystem robot = JointSystem.fromUrdf(leg(), RobotBase.FLOATING, "body", "foot");
        IkSolver solver = robot.newSolver();
        assertTrue(robot.hasFloatingBase());
        assertEquals(7, robot.getNumJoints());
        assertEquals(List.of("floating_base_x", "floating_base_y", "floating_base_z"),
                solver.getJointNames().subList(0, 3));
        assertEquals("hip", solver.getJointNames().get(6));
        assertEquals(Double.NEGATIVE_INFINITY, robot.getMinValue(0));
        assertEquals(Double.POSITIVE_INFINITY, robot.getMaxValue(5));
        assertArrayEquals(new double[7], robot.getJointValues());

        double[] r = {0.4, -1.1, 2.3};
        double hip = 0.7;
        double[] values = {1, -2, 0.5, r[0], r[1], r[2], hip};
        // In the body's frame the foot is the hip's origin plus the shin turned about y.
        double[] inBody = {0.1 + Math.sin(hip) * -0.5, 0, Math.cos(hip) * -0.5};
        double[] world = turned(r, inBody);
        double[] position = new double[3];
        solver.getEndEffectorPosition(values, 0, position);
        assertArrayEquals(new double[] {1 + world[0], -2 + world[1], 0.5 + world[2]}, position, 1e-12);

        double angle = Math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
        double s = Math.sin(angle / 2) / angle;
        double[] base = {Math.cos(angle / 2), r[0] * s, r[1] * s, r[2] * s};
        double[] expected = times(base, new double[] {Math.cos(hip / 2), 0, Math.sin(hip / 2), 0});
        double[] orientation = new double[4];
        solver.getEndEffectorOrientation(values, 0, orientation);
        double sign = Math.signum(orientation[0] * expected[0] + orientation[1] * expected[1]
                + orientation[2] * expected[2] + orientation[3] * expected[3]);
        for (int i = 0; i < 4; i++) {
            assertEquals(expected[i], sign * orientation[i], 1e-12);
        }
    }

    @Test
    void theBasesJacobianIsTheFiniteDifferenceOfThePoseEvenNearAHalfTurn() throws Exception {
        JointSystem robot = JointSystem.fromUrdf(leg(), RobotBase.FLOATING, "body", "foot");
        // |r| = 3.1 rad: a rotation vector's parameters are at their worst near a half turn.
        double[] r = {3.1 * 0.6, 3.1 * -0.8, 0};
        double[] values = {0.3, 0.2, 1, r[0], r[1], r[2], -0.4};
        robot.setJointValues(values);
        Matrix jacobian = robot.getJacobian();
        IkSolver solver = robot.newSolver();
        FiniteDifferences.assertJacobian(jacobian, values, (at, xyz) -> solver.getEndEffectorPosition(at, 0, xyz),
                1e-7);
        // The base's slides move the foot along the world's axes, one for one.
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                assertEquals(i == j ? 1 : 0, jacobian.get(i, j), 1e-12);
            }
        }
    }

    @Test
    void theWholeFloatingRobotHasTheFixedRobotsTipsAndSixValuesBeforeItsJoints() throws Exception {
        JointSystem fixed = JointSystem.fromUrdf(Robots.urdf("humanoid"));
        JointSystem floating = JointSystem.fromUrdf(Robots.urdf("humanoid"), RobotBase.FLOATING);
        assertEquals(fixed.getEndEffectorNames(), floating.getEndEffectorNames());
        assertEquals(fixed.getNumJoints() + 6, floating.getNumJoints());
        double[] values = floating.getJointValues();
        double[] joints = java.util.Arrays.copyOfRange(values, 6, values.length);
        assertArrayEquals(fixed.getJointValues(), joints);
        assertEquals(fixed.newSolver().getJointNames(),
                floating.newSolver().getJointNames().subList(6, floating.getNumJoints()));
        for (int k = 0; k < fixed.getEndEffectors().size(); k++) {
            Bone tip = fixed.getEndEffectors().get(k);
            Bone floatingTip = floating.getEndEffectors().get(k);
            assertEquals(fixed.getEndEffectorPos(tip).getX(), floating.getEndEffectorPos(floatingTip).getX(), 1e-6);
            assertEquals(fixed.getEndEffectorPos(tip).getZ(), floating.getEndEffectorPos(floatingTip).getZ(), 1e-6);
        }
    }

    @Test
    void bothSolesHoldWhileAHandReachesWhereAFixedPelvisCannot() throws Exception {
        String[] tips = {"left_hand", "right_hand", "left_sole", "right_sole"};
        JointSystem fixed = JointSystem.fromUrdf(Robots.urdf("humanoid"), RobotBase.FIXED, "pelvis", tips);
        JointSystem floating = JointSystem.fromUrdf(Robots.urdf("humanoid"), RobotBase.FLOATING, "pelvis", tips);
        for (JointSystem robot : List.of(fixed, floating)) {
            IkSolver solver = robot.newSolver();
            double[] start = robot.getJointValues();
            Goal[] goals = new Goal[4];
            double[] position = new double[3];
            for (int k = 2; k < 4; k++) {
                goals[k] = solver.poseGoal(start, k).withTolerances(1e-6, 1e-6);
            }
            // The left hand to a point a hand's breadth above the floor, in front of the feet: the
            // pelvis must come down for it, and the soles must not move.
            solver.getEndEffectorPosition(start, 2, position);
            goals[0] = Goal.position(position[0] + 0.35, position[1], position[2] + 0.1).withPriority(1);
            double[] out = new double[robot.getNumJoints()];
            IkSolver.Status status = solver.solve(start, goals, out);
            if (robot == fixed) {
                assertNotEquals(IkSolver.Status.SOLVED, status, "a fixed pelvis cannot reach so low");
                continue;
            }
            assertEquals(IkSolver.Status.SOLVED, status);
            for (int k : new int[] {0, 2, 3}) {
                assertTrue(solver.isReached(k), "goal " + k);
            }
            for (int k = 2; k < 4; k++) {
                double[] held = new double[3];
                solver.getEndEffectorPosition(out, k, held);
                solver.getEndEffectorPosition(start, k, position);
                for (int i = 0; i < 3; i++) {
                    assertEquals(position[i], held[i], 1e-6, "sole " + k);
                }
            }
            assertTrue(out[2] < -0.1, "the pelvis came down, to " + out[2]);
        }
    }

    @Test
    void aBodyTurnsAllTheWayRoundOneGoalAfterAnother() throws Exception {
        JointSystem robot = JointSystem.fromUrdf(leg(), RobotBase.FLOATING, "body", "body");
        IkSolver solver = robot.newSolver();
        double[] values = robot.getJointValues();
        double[] out = new double[values.length];
        double[] k = {1 / Math.sqrt(3), 1 / Math.sqrt(3), -1 / Math.sqrt(3)};
        for (int step = 1; step <= 24; step++) {
            double angle = step * Math.PI / 12;
            Goal goal = Goal.pose(0.5, -0.5, 2, Math.cos(angle / 2), k[0] * Math.sin(angle / 2),
                    k[1] * Math.sin(angle / 2), k[2] * Math.sin(angle / 2)).withTolerances(1e-9, 1e-9);
            assertEquals(IkSolver.Status.SOLVED, solver.solve(values, goal, out), "at " + step * 15 + "°");
            assertTrue(solver.getOrientationError() <= 1e-9);
            double norm = Math.sqrt(out[3] * out[3] + out[4] * out[4] + out[5] * out[5]);
            assertTrue(norm <= Math.PI + 1e-9, "the rotation vector stays within a half turn: " + norm);
            values = out.clone();
        }
    }

    @Test
    void aFloatingBoneTreeStartsWhereItWasPutAndWalksToATargetBeyondItsReach() {
        Bone root = new Bone(new Point3Df(1, 2, 3), 2, 0, new Vector3f(0, 0, 1), RobotBase.FLOATING);
        Bone end = new Bone(root, 3, 0, new Vector3f(0, 0, 1));
        JointSystem arm = new JointSystem(root);
        assertTrue(arm.hasFloatingBase());
        assertEquals(8, arm.getNumJoints());
        assertEquals(6, root.getIndex());
        assertSame(root, arm.get(0));
        assertSame(root, arm.get(6));
        assertSame(end, arm.get(7));
        assertEquals(List.of(root, end), arm.getBones());
        assertArrayEquals(new double[] {1, 2, 3, 0, 0, 0, 0, 0}, arm.getJointValues());
        assertEquals(1, root.getJointPos().getX(), 1e-6);
        assertEquals(6, arm.getEndEffectorPos().getX(), 1e-6);
        assertEquals(5, arm.getMaxReach(), 1e-6);

        Point3Df target = new Point3Df(-20, 15, 8);
        arm.setDesiredEndEffectorPos(target);
        int frames = 0;
        while (arm.getError() > arm.getTolerance() && frames < 600) {
            arm.moveToTarget();
            frames++;
        }
        assertTrue(frames < 600, "reached in " + frames + " frames");
        assertEquals(-20, arm.getEndEffectorPos().getX(), 1e-3);
        assertEquals(8, arm.getEndEffectorPos().getZ(), 1e-3);

        Bone fixedRoot = new Bone(new Point3Df(1, 2, 3), 2, 0, new Vector3f(0, 0, 1), RobotBase.FIXED);
        new Bone(fixedRoot, 3, 0, new Vector3f(0, 0, 1));
        JointSystem fixed = new JointSystem(fixedRoot);
        assertEquals(2, fixed.getNumJoints());
        assertEquals(0, fixedRoot.getIndex());
    }

    @Test
    void aPoseGoalHoldsAnEffectorWhereItIsAndMeasuringChangesNoReport() throws Exception {
        JointSystem robot = JointSystem.fromUrdf(leg(), RobotBase.FLOATING, "body", "foot");
        IkSolver solver = robot.newSolver();
        double[] values = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
        double[] out = new double[7];
        assertEquals(IkSolver.Status.SOLVED, solver.solve(new double[7], solver.poseGoal(values, 0), out));
        assertTrue(solver.isReached(0));
        Goal held = solver.poseGoal(values, 0);
        assertTrue(solver.isReached(0), "measuring changed nothing");
        double[] there = new double[3];
        solver.getEndEffectorPosition(values, 0, there);
        assertEquals(there[0], held.getPosition().getX(), 1e-6);
        assertEquals(0, solver.getPositionError(values, held), 1e-12, "in double");
        assertEquals(0, solver.getOrientationError(values, held), 1e-7);
        assertTrue(solver.getPositionError(out, held) <= held.getDistanceTolerance());
        assertEquals(0, held.getPriority());
    }

    @Test
    void aBaseKeptWithinLimitsGivenStopsAtThemAndItsReachStaysTheRobots() throws Exception {
        JointSystem robot = JointSystem.fromUrdf(leg(), RobotBase.FLOATING, "body", "foot");
        float reach = robot.getMaxReach();
        // The foot 1.5 below the origin: the body must come down a metre, its leg being 0.5 long.
        Goal low = Goal.position(0.1, 0, -1.5);
        double[] out = new double[robot.getNumJoints()];
        assertEquals(IkSolver.Status.SOLVED, robot.newSolver().solve(new double[out.length], low, out));
        robot.setJointLimits(2, -0.1, 0.1);
        assertEquals(-0.1, robot.getMinValue(2));
        assertEquals(reach, robot.getMaxReach(), "a base's limits count in no reach");
        IkSolver bounded = robot.newSolver();
        assertEquals(IkSolver.Status.BEST_EFFORT, bounded.solve(new double[out.length], low, out));
        assertEquals(-0.1, out[2], 1e-9, "the body down to its limit, no lower");
        assertThrows(IllegalArgumentException.class, () -> robot.setJointLimits(2, 1, -1));
        assertThrows(IllegalArgumentException.class, () -> robot.setJointLimits(2, Double.NaN, 1));
        IllegalArgumentException ball = assertThrows(IllegalArgumentException.class,
                () -> robot.setJointLimits(4, -1, 1));
        assertTrue(ball.getMessage().contains("ball"), ball.getMessage());
        assertThrows(IndexOutOfBoundsException.class, () -> robot.setJointLimits(7, -1, 1));
        assertEquals(-0.1, robot.getMinValue(2), "a refused call changes nothing");
    }

    @Test
    void floatingSolvesAreTheSameOnEveryThreadAndInEveryFreshSolver() throws Exception {
        JointSystem robot = JointSystem.fromUrdf(Robots.urdf("humanoid"), RobotBase.FLOATING, "pelvis", "left_hand");
        IkSolver solver = robot.newSolver();
        java.util.Random random = new java.util.Random(11);
        int count = 24;
        double[][] starts = new double[count][robot.getNumJoints()];
        Goal[] goals = new Goal[count];
        for (int i = 0; i < count; i++) {
            // Hand goals all round the body, some beyond the arm: the base walks, and restarts happen.
            goals[i] = Goal.position(3 * random.nextDouble() - 1.5, 3 * random.nextDouble() - 1.5,
                    2 * random.nextDouble() - 1);
        }
        double[][] batch = new double[count][robot.getNumJoints()];
        solver.solveAll(starts, goals, batch, 2);
        IkSolver fresh = robot.newSolver();
        for (int i = 0; i < count; i++) {
            double[] out = new double[robot.getNumJoints()];
            assertEquals(IkSolver.Status.SOLVED, fresh.solve(starts[i], goals[i], out), "goal " + i);
            assertArrayEquals(batch[i], out, 0, "goal " + i);
        }
    }

    @Test
    void aMissingBaseIsRefusedNamingIt() throws Exception {
        Path file = leg();
        IllegalArgumentException whole = assertThrows(IllegalArgumentException.class,
                () -> JointSystem.fromUrdf(file, (RobotBase) null));
        assertTrue(whole.getMessage().contains("base"), whole.getMessage());
        assertThrows(IllegalArgumentException.class,
                () -> JointSystem.fromUrdf(file, (RobotBase) null, "body", "foot"));
        assertThrows(IllegalArgumentException.class,
                () -> new Bone(new Point3Df(0, 0, 0), 1, 0, new Vector3f(0, 0, 1), null));
    }
}
