package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * A gaze turns an effector's own axis toward a point, judged here by forward kinematics through
 * the public API: the axis turned by the effector's quaternion, against the direction from the
 * effector's position to the point.
 */
class GazeGoalTest {
    private static double[] unit(Random random) {
        double[] v = {random.nextGaussian(), random.nextGaussian(), random.nextGaussian()};
        double length = Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        return new double[] {v[0] / length, v[1] / length, v[2] / length};
    }

    @Test
    void aGazeTurnsTheEffectorsAxisToThePointFromWhereverTheArmStands() {
        IkSolver solver = Robots.ur5().newSolver();
        Random random = new Random(31);
        double[] out = new double[6];
        for (int trial = 0; trial < 60; trial++) {
            double[] axis = unit(random);
            double[] way = unit(random);
            double distance = 0.5 + 2.5 * random.nextDouble();
            double[] target = {distance * way[0], distance * way[1], distance * way[2]};
            double[] start = Robots.randomValues(random, solver);
            Goal gaze = Goal.gaze(target[0], target[1], target[2], axis[0], axis[1], axis[2]);
            assertEquals(IkSolver.Status.SOLVED, solver.solve(start, gaze, out), "trial " + trial);
            double angle = Robots.gazeAngle(solver, out, 0, axis, target);
            assertTrue(angle <= Goal.DEFAULT_ANGLE_TOLERANCE * (1 + 1e-6), "trial " + trial + ": " + angle);
            assertEquals(angle, solver.getOrientationError(), 1e-9, "the report is the angle");
            assertEquals(0, solver.getPositionError(), "a gaze has no position error");
        }
    }

    @Test
    void aHumanoidLooksWithOneHandAndReachesWithTheOtherWhileItsSolesStay() throws Exception {
        JointSystem robot = JointSystem.fromUrdf(Robots.urdf("humanoid"), RobotBase.FLOATING, "pelvis", "left_hand",
                "right_hand", "left_sole", "right_sole");
        IkSolver solver = robot.newSolver();
        int n = solver.getNumJoints();
        double[] start = new double[n];
        Goal[] goals = new Goal[4];
        double[] sole = new double[3];
        for (int k = 2; k < 4; k++) {
            goals[k] = solver.poseGoal(start, k);
        }
        Point3Df hand = solver.getEndEffectorPos(start, 0);
        goals[0] = Goal.position(hand.getX() + 0.1, hand.getY() - 0.05, hand.getZ() + 0.15).withPriority(1);
        double[] target = {1.5, -0.8, 1.7};
        double[] axis = {0, 0, -1};
        goals[1] = Goal.gaze(target[0], target[1], target[2], axis[0], axis[1], axis[2]).withPriority(1);
        double[] out = new double[n];
        assertEquals(IkSolver.Status.SOLVED, solver.solve(start, goals, out));
        assertTrue(Robots.gazeAngle(solver, out, 1, axis, target) <= 1.000001 * Goal.DEFAULT_ANGLE_TOLERANCE);
        assertTrue(solver.getEndEffectorPos(out, 0).distance(goals[0].getPosition()) <= 1e-5);
        for (int k = 2; k < 4; k++) {
            solver.getEndEffectorPosition(out, k, sole);
            Point3Df held = goals[k].getPosition();
            double off = Math.sqrt(Math.pow(sole[0] - held.getX(), 2) + Math.pow(sole[1] - held.getY(), 2)
                    + Math.pow(sole[2] - held.getZ(), 2));
            assertTrue(off <= 1e-5, "sole " + k + " moved by " + off);
        }
    }

    @Test
    void aJointLimitThatForbidsTheGazeLeavesTheBestTurnAndNothingNotFinite() throws Exception {
        Bone root = new Bone(new Point3Df(0, 0, 0), 1, 0, Vector3f.UNIT_Z);
        root.setMinAngle(-30);
        root.setMaxAngle(30);
        IkSolver solver = new JointSystem(root).newSolver();
        double[] out = new double[1];
        // Straight behind the bone's tip along -x: the bone's own axis x would have to turn half round.
        Goal behind = Goal.gaze(-3, 0.5, 0, 1, 0, 0);
        assertEquals(IkSolver.Status.BEST_EFFORT, solver.solve(new double[1], behind, out));
        assertTrue(Double.isFinite(out[0]) && Double.isFinite(solver.getOrientationError()));
        assertEquals(Math.toRadians(30), out[0], 1e-6, "turned as far toward it as the limit lets");
    }

    @Test
    void aTargetAtTheEffectorCountsAsMet() {
        IkSolver solver = Robots.ur5().newSolver();
        double[] start = new double[6];
        Point3Df tip = solver.getEndEffectorPos(start);
        double[] out = new double[6];
        assertEquals(IkSolver.Status.SOLVED,
                solver.solve(start, Goal.gaze(tip.getX(), tip.getY(), tip.getZ(), 1, 0, 0), out));
    }

    @Test
    void aGazeIsRefusedWhereItMeansNothing() {
        IllegalArgumentException zero = assertThrows(IllegalArgumentException.class, () -> Goal.gaze(1, 2, 3, 0, 0, 0));
        assertTrue(zero.getMessage().startsWith("axis"), zero.getMessage());
        IllegalArgumentException far = assertThrows(IllegalArgumentException.class,
                () -> Goal.gaze(Double.NaN, 2, 3, 1, 0, 0));
        assertTrue(far.getMessage().startsWith("x"), far.getMessage());
        Goal gaze = Goal.gaze(Point3Df.of(1, 2, 3), Vector3f.UNIT_X);
        assertThrows(IllegalStateException.class, () -> gaze.withAxisTolerances(1, 1, 1, 1, 1, 1));
        IkSolver solver = Robots.ur5().newSolver();
        IllegalArgumentException path = assertThrows(IllegalArgumentException.class,
                () -> solver.solvePath(new double[6], new Goal[] {gaze}, 0.01, 0.05, 0.1));
        assertTrue(path.getMessage().contains("waypoints[0] is a gaze"), path.getMessage());
        assertTrue(gaze.isGaze() && gaze.getPosition() == null && !gaze.hasPosition() && !gaze.hasOrientation());
        assertEquals(Point3Df.of(1, 2, 3), gaze.getGazeTarget());
        assertEquals(1, gaze.getGazeAxis().getX(), 0);
    }
}
