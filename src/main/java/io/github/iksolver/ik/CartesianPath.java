package io.github.iksolver.ik;

import java.util.ArrayList;
import java.util.List;

/**
 * The answer to {@link IkSolver#solvePath}: a configuration for each pose of the path reached, in
 * order, and, where the path stopped, the first pose that broke it and why. Immutable.
 */
public final class CartesianPath {
    /** Why a path stopped. */
    public enum Stop {
        /** It did not: every pose was reached, no joint moving more than the bound between two. */
        NONE,
        /** A pose could not be reached within the joint limits: out of reach, or beyond a limit. */
        UNREACHABLE,
        /**
         * A pose was reached only with some joint moving more than the bound since the pose before: a
         * singularity on the way, or the only solutions on another branch.
         */
        JOINT_JUMP
    }

    private final List<double[]> configurations;
    /** Per pose reached: its position error (metres) and orientation error (radians), as the solve measured them. */
    private final double[] positionErrors;
    private final double[] orientationErrors;
    private final int poseCount;
    private final int failedPose;
    private final Stop stop;

    CartesianPath(List<double[]> configurations, double[] errors, int poseCount, int failedPose, Stop stop) {
        positionErrors = new double[configurations.size()];
        orientationErrors = new double[configurations.size()];
        for (int i = 0; i < positionErrors.length; i++) {
            positionErrors[i] = errors[2 * i];
            orientationErrors[i] = errors[2 * i + 1];
        }
        List<double[]> copies = new ArrayList<>(configurations.size());
        for (double[] values : configurations) {
            copies.add(values.clone());
        }
        this.configurations = List.copyOf(copies);
        this.poseCount = poseCount;
        this.failedPose = failedPose;
        this.stop = stop;
    }

    /** @return the configurations of the poses reached, in order, one value per joint each (copies) */
    public List<double[]> getConfigurations() {
        List<double[]> copies = new ArrayList<>(configurations.size());
        for (double[] values : configurations) {
            copies.add(values.clone());
        }
        return copies;
    }

    /** @return each pose reached's position error, metres, in order (a copy) */
    public double[] getPositionErrors() {
        return positionErrors.clone();
    }

    /** @return each pose reached's orientation error, radians, in order (a copy) */
    public double[] getOrientationErrors() {
        return orientationErrors.clone();
    }

    /** @return how many poses the path has: the waypoints and the poses interpolated between them */
    public int getPoseCount() {
        return poseCount;
    }

    /** @return whether every pose was reached without a joint jumping */
    public boolean isComplete() {
        return stop == Stop.NONE;
    }

    /** @return the 0-based index of the first pose that broke the path, or -1 for a complete one */
    public int getFailedPose() {
        return failedPose;
    }

    /** @return why the path stopped, or {@link Stop#NONE} */
    public Stop getStop() {
        return stop;
    }

    @Override
    public String toString() {
        return isComplete() ? "CartesianPath (" + poseCount + " poses, complete)"
                : "CartesianPath (" + configurations.size() + " of " + poseCount + " poses, " + stop + " at pose "
                        + failedPose + ")";
    }
}
