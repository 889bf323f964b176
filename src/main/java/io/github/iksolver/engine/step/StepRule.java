package io.github.iksolver.engine.step;

/**
 * How one Jacobian step turns the task error into a joint change: the seam where a solving method
 * plugs in. {@link TaskStepper} fills a {@link StepEquations} (the Jacobian of the goals' rows over
 * the joints still free, and the part of the error this step aims to remove) and asks the rule for
 * the change; it then keeps the joints within their limits and searches along the change. A new
 * method is a new class here and a constant of {@code SolverMethod}.
 *
 * <p>Rules hold no state: one instance serves every solver, on any thread.
 */
public interface StepRule {
    /**
     * Fills {@link StepEquations#delta} for the free joints so that {@code J · delta} approximates
     * {@link StepEquations#residual}.
     *
     * @param lambda the damping of this step (length units), from {@link #damping}
     */
    void direction(StepEquations equations, double lambda);

    /**
     * The damping for a step from an error of {@code error} (weighted, length units), given the
     * configured {@code damping}: that damping itself, unless the rule adapts it.
     */
    default double damping(double damping, double error) {
        return damping;
    }
}
