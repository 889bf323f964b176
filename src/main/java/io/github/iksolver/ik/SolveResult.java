package io.github.iksolver.ik;

/**
 * The outcome of {@link JointSystem#solve()}, in the terms of {@link IkSolver}'s.
 *
 * @param status {@link IkSolver.Status#SOLVED} if the end effector ended within every tolerance of
 *     the goal, {@link IkSolver.Status#BEST_EFFORT} if the solve ended at the closest pose it found
 * @param positionError the final distance from the end effector to the desired position, in the
 *     chain's length unit
 * @param orientationError the final angle between the end effector's orientation and the desired
 *     one, in radians; 0 where only a position was asked
 * @param iterations how many steps were taken
 */
public record SolveResult(IkSolver.Status status, double positionError, double orientationError, int iterations) {
    /** @return whether the goal was reached: {@code status() == SOLVED} */
    public boolean converged() {
        return status == IkSolver.Status.SOLVED;
    }

    /** @return the final position error, as {@link #positionError()}: the manual's "distance to the target" */
    public double error() {
        return positionError;
    }
}
