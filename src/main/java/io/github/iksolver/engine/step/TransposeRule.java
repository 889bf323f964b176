package io.github.iksolver.engine.step;

/**
 * JT: {@code Δθ = α Jᵀ e}, with Buss's step length {@code α = ⟨e, JJᵀe⟩ / |JJᵀe|²}
 * ({@code SolverMethod.JACOBIAN_TRANSPOSE}). Also the fallback of every other rule: the gradient is
 * a descent direction wherever the error can fall at all.
 */
public final class TransposeRule implements StepRule {
    public static final TransposeRule INSTANCE = new TransposeRule();

    private TransposeRule() {
    }

    @Override
    public void direction(StepEquations equations, double lambda) {
        equations.transposeStep();
    }
}
