package io.github.iksolver.ik;

import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.kinematics.Validation;
import io.github.iksolver.engine.kinematics.WholeTurns;

import java.util.ArrayList;
import java.util.List;

/**
 * {@link IkSolver#solvePath}: the waypoints checked, the poses interpolated between them, each
 * solved from the one before on its solver, and the path stopped at the first pose out of reach
 * or reachable only by a joint's jump.
 */
final class PathSolver {
    private PathSolver() {
    }

    static CartesianPath solve(IkSolver solver, KinematicTree chain, double[] start, Goal[] waypoints,
            double positionStep, double angleStep, double maxJointStep) {
        Validation.notNull("waypoints", waypoints);
        if (waypoints.length == 0) {
            throw new IllegalArgumentException("waypoints must hold at least one goal, was empty");
        }
        for (int i = 0; i < waypoints.length; i++) {
            Validation.notNull("waypoints[" + i + "]", waypoints[i]);
            if (waypoints[i].isGaze()) {
                throw new IllegalArgumentException("waypoints[" + i + "] is a gaze: a path follows positions, "
                        + "orientations or poses");
            }
            if (!waypoints[i].sameKindAs(waypoints[0])) {
                throw new IllegalArgumentException("waypoints must all be of one kind: waypoints[" + i + "] is "
                        + waypoints[i] + ", waypoints[0] " + waypoints[0]);
            }
        }
        positive("positionStep", positionStep);
        positive("angleStep", angleStep);
        positive("maxJointStep", maxJointStep);
        List<Goal> poses = new ArrayList<>();
        poses.add(waypoints[0]);
        for (int i = 1; i < waypoints.length; i++) {
            double[] apart = waypoints[i].distanceFrom(waypoints[i - 1]);
            int steps = (int) Math.min(1_000_000, Math.max(1, Math.max(Math.ceil(apart[0] / positionStep),
                    Math.ceil(apart[1] / angleStep))));
            for (int k = 1; k <= steps; k++) {
                poses.add(waypoints[i].interpolatedFrom(waypoints[i - 1], (double) k / steps));
            }
        }
        List<double[]> reached = new ArrayList<>();
        double[] errors = new double[2 * poses.size()];
        double[] previous = start.clone();
        double[] out = new double[start.length];
        for (int i = 0; i < poses.size(); i++) {
            Goal pose = poses.get(i);
            IkSolver.Status status = solver.solveChecked(previous, pose, out);
            continueTurns(chain, previous, out);
            if (status == IkSolver.Status.SOLVED && i > 0 && largestMove(previous, out) > maxJointStep) {
                // A local solve may have slid into another basin: a nearer solution may still exist.
                status = solver.solveNearest(previous, pose, out);
                continueTurns(chain, previous, out);
            }
            if (status != IkSolver.Status.SOLVED) {
                return new CartesianPath(reached, errors, poses.size(), i, CartesianPath.Stop.UNREACHABLE);
            }
            if (i > 0 && largestMove(previous, out) > maxJointStep) {
                return new CartesianPath(reached, errors, poses.size(), i, CartesianPath.Stop.JOINT_JUMP);
            }
            double[] measured = solver.lastErrors();
            errors[2 * reached.size()] = measured[0];
            errors[2 * reached.size() + 1] = measured[1];
            reached.add(out.clone());
            System.arraycopy(out, 0, previous, 0, out.length);
        }
        return new CartesianPath(reached, errors, poses.size(), -1, CartesianPath.Stop.NONE);
    }

    private static void positive(String name, double value) {
        if (!(value > 0) || Double.isInfinite(value)) {
            throw new IllegalArgumentException(name + " must be more than 0 and finite, was " + value);
        }
    }

    /** Moves each joint whose range is more than a turn by whole turns to the value nearest the one before. */
    private static void continueTurns(KinematicTree chain, double[] previous, double[] values) {
        for (int i = 0; i < values.length; i++) {
            values[i] = WholeTurns.nearest(chain, chain.independentJoint(i), values[i], previous[i]);
        }
    }

    private static double largestMove(double[] a, double[] b) {
        double largest = 0;
        for (int i = 0; i < a.length; i++) {
            largest = Math.max(largest, Math.abs(a[i] - b[i]));
        }
        return largest;
    }
}
