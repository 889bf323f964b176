package io.github.iksolver.engine.step;

/** J+: {@code Δθ = J⁺ e}, the least-squares change of smallest norm ({@code SolverMethod.JACOBIAN_PSEUDOINVERSE}). */
public final class PseudoinverseRule implements StepRule {
    public static final PseudoinverseRule INSTANCE = new PseudoinverseRule();

    private PseudoinverseRule() {
    }

    @Override
    public void direction(StepEquations equations, double lambda) {
        equations.solveDamped(0);
    }
}
