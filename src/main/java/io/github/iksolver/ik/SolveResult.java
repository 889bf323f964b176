package io.github.iksolver.ik;

/**
 * The outcome of {@link JointSystem#solve()}.
 *
 * @param converged whether the end effector ended within the tolerance of the target
 * @param error the final distance from the end effector to the target, in the chain's length unit
 * @param iterations how many steps were taken
 */
public record SolveResult(boolean converged, double error, int iterations) {
}
