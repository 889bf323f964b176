package io.github.iksolver.ik;

import io.github.iksolver.testing.DhArms;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Cartesian paths on a UR5 written from its DH table: consecutive answers stay on one branch (no
 * joint moving more than the bound between two poses), each meets its interpolated pose by
 * forward kinematics, and a path through a singularity, past a limit or out of reach stops at the
 * first pose that breaks it, saying why.
 */
class CartesianPathTest {
    @TempDir
    Path folder;

    private IkSolver ur5(double firstJointLimit) throws Exception {
        Path file = DhArms.write(folder, "ur5.urdf", DhArms.UR5, 2 * Math.PI);
        IkSolver solver = JointSystem.fromUrdf(file, "base", "tool0").newSolver();
        if (firstJointLimit < 2 * Math.PI) {
            String text = java.nio.file.Files.readString(file).replaceFirst("lower=\"[^\"]+\" upper=\"[^\"]+\"",
                    "lower=\"" + -firstJointLimit + "\" upper=\"" + firstJointLimit + "\"");
            java.nio.file.Files.writeString(file, text);
            solver = JointSystem.fromUrdf(file, "base", "tool0").newSolver();
        }
        return solver;
    }


    private static double largestMove(double[] a, double[] b) {
        double largest = 0;
        for (int j = 0; j < a.length; j++) {
            largest = Math.max(largest, Math.abs(a[j] - b[j]));
        }
        return largest;
    }

    @Test
    void aPathClearOfSingularitiesIsFollowedOnOneBranch() throws Exception {
        IkSolver solver = ur5(2 * Math.PI);
        double[] from = {0.2, -1.2, 1.3, -1.6, -1.4, 0.3};
        double[] to = {0.9, -1.0, 1.1, -1.4, -1.2, 0.8};
        Goal[] waypoints = {Robots.poseAt(solver, from), Robots.poseAt(solver, to)};
        CartesianPath path = solver.solvePath(from, waypoints, 0.005, 0.02, 0.1);
        assertTrue(path.isComplete(), path.toString());
        assertEquals(-1, path.getFailedPose());
        List<double[]> configurations = path.getConfigurations();
        assertEquals(path.getPoseCount(), configurations.size());
        assertTrue(path.getPoseCount() > 10, "interpolated at the steps asked: " + path.getPoseCount());
        assertEquals(0, largestMove(from, configurations.get(0)), 1e-6, "the first pose is where the arm starts");
        for (int i = 1; i < configurations.size(); i++) {
            assertTrue(largestMove(configurations.get(i - 1), configurations.get(i)) <= 0.1, "pose " + i);
        }
        assertEquals(0, largestMove(to, configurations.get(configurations.size() - 1)), 1e-6, "ends at the end");
        // Each pose meets the straight line: the middle one lies halfway between the two positions.
        double[] a = new double[3];
        double[] b = new double[3];
        double[] middle = new double[3];
        solver.getEndEffectorPosition(from, 0, a);
        solver.getEndEffectorPosition(to, 0, b);
        int half = (configurations.size() - 1) / 2;
        solver.getEndEffectorPosition(configurations.get(half), 0, middle);
        double t = (double) half / (configurations.size() - 1);
        for (int c = 0; c < 3; c++) {
            assertEquals(a[c] + t * (b[c] - a[c]), middle[c], 1e-5);
        }
    }

    @Test
    void aPathThroughTheWristSingularityStopsWhereAJointWouldJump() throws Exception {
        IkSolver solver = ur5(2 * Math.PI);
        // The fifth joint from +0.3 to −0.3, the others kept: the straight line between the two poses passes the
        // straight wrist, where the fourth and sixth joints would have to spin half a turn.
        double[] from = {0.4, -1.3, 1.2, -1.5, 0.3, 0.5};
        double[] to = {0.4, -1.3, 1.2, -1.5, -0.3, 0.5};
        Goal[] waypoints = {Robots.poseAt(solver, from), Robots.poseAt(solver, to)};
        CartesianPath path = solver.solvePath(from, waypoints, 0.001,
                0.005, 0.2);
        assertEquals(CartesianPath.Stop.JOINT_JUMP, path.getStop(), path.toString());
        assertTrue(path.getFailedPose() > 0 && path.getFailedPose() < path.getPoseCount() - 1, path.toString());
        assertEquals(path.getFailedPose(), path.getConfigurations().size(), "the poses before it, reached");
    }

    @Test
    void aPathPastAJointLimitStopsUnreachableAtTheFirstPoseBeyondIt() throws Exception {
        IkSolver solver = ur5(0.6);
        double[] from = {0.0, -1.2, 1.3, -1.6, -1.4, 0.3};
        double[] beyond = {1.2, -1.2, 1.3, -1.6, -1.4, 0.3};
        IkSolver free = ur5(2 * Math.PI);
        Goal[] waypoints = {Robots.poseAt(free, from), Robots.poseAt(free, beyond)};
        CartesianPath path = solver.solvePath(from, waypoints, 0.005,
                0.02, 0.2);
        assertEquals(CartesianPath.Stop.UNREACHABLE, path.getStop(), path.toString());
        double[] last = path.getConfigurations().get(path.getConfigurations().size() - 1);
        assertTrue(last[0] <= 0.6 + 1e-12, "within its limit to the last pose reached");
    }

    @Test
    void aPathOutOfReachStopsUnreachable() throws Exception {
        IkSolver solver = ur5(2 * Math.PI);
        double[] from = {0.2, -1.2, 1.3, -1.6, -1.4, 0.3};
        Goal start = Robots.poseAt(solver, from);
        double[] p = new double[3];
        solver.getEndEffectorPosition(from, 0, p);
        Goal far = Goal.position(p[0] + 3, p[1], p[2]);
        assertThrows(IllegalArgumentException.class, () -> solver.solvePath(from, new Goal[] {start, far}, 0.01,
                0.05, 0.2), "waypoints of two kinds");
        CartesianPath path = solver.solvePath(from, new Goal[] {Goal.position(p[0], p[1], p[2]), far}, 0.05, 0.05,
                0.5);
        assertEquals(CartesianPath.Stop.UNREACHABLE, path.getStop(), path.toString());
        assertTrue(path.getFailedPose() > 1, "the poses near the start reached: " + path);
    }
}
