package io.github.iksolver.engine.step;

/**
 * SDLS: selectively damped least squares, Buss and Kim's rule ({@code SolverMethod.SELECTIVELY_DAMPED_LEAST_SQUARES};
 * see {@link SelectiveDamping}). No damping constant: the configured damping is not used. Goals
 * of several priority levels are solved level by level as damped least squares does, since the
 * selective clamp is defined for one task.
 */
public final class SelectivelyDampedRule implements StepRule {
    public static final SelectivelyDampedRule INSTANCE = new SelectivelyDampedRule();

    private SelectivelyDampedRule() {
    }

    @Override
    public void direction(StepEquations equations, double lambda) {
        if (equations.levels > 1) {
            equations.solveDamped(lambda);
        } else {
            equations.selectiveDamping().solve(equations);
        }
    }
}
