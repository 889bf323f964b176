package io.github.iksolver.engine.step;

/** DLS: {@code Δθ = Jᵀ (JJᵀ + λ²I)⁻¹ e} with a fixed λ ({@code SolverMethod.DAMPED_LEAST_SQUARES}). */
public final class DampedLeastSquaresRule implements StepRule {
    public static final DampedLeastSquaresRule INSTANCE = new DampedLeastSquaresRule();

    private DampedLeastSquaresRule() {
    }

    @Override
    public void direction(StepEquations equations, double lambda) {
        equations.solveDamped(lambda);
    }
}
