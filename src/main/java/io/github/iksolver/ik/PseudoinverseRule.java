package io.github.iksolver.ik;

/** J+: {@code Δθ = J⁺ e}, the least-squares change of smallest norm ({@link SolverMethod#JACOBIAN_PSEUDOINVERSE}). */
final class PseudoinverseRule implements StepRule {
    static final PseudoinverseRule INSTANCE = new PseudoinverseRule();

    private PseudoinverseRule() {
    }

    @Override
    public void direction(StepSystem system, double lambda) {
        system.solveDamped(0);
    }
}
