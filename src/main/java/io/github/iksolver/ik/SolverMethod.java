package io.github.iksolver.ik;

/**
 * How a step of {@link JointSystem#moveToTarget()} turns the end-effector error {@code e} into a
 * joint change {@code Δθ}, with {@code J} the Jacobian (per radian) of the goal's rows: 3×N for a
 * position or an orientation, 6×N for a pose (the orientation rows weighted by a length per
 * radian, see {@link JointSystem}). {@link JointSystem#solve()} and {@link IkSolver} always use
 * Levenberg-Marquardt, which is damped least squares with a damping that follows the error.
 */
public enum SolverMethod {
    /**
     * J+: {@code Δθ = J⁺ e}, the least-squares change of smallest norm. Fast near a well-conditioned
     * pose; it takes large, poor steps near singular ones (a stretched chain), which the step
     * limits then cut short.
     */
    JACOBIAN_PSEUDOINVERSE(PseudoinverseRule.INSTANCE),
    /**
     * JT: {@code Δθ = α Jᵀ e}, with Buss's step length {@code α = ⟨e, JJᵀe⟩ / |JJᵀe|²}. Cheap and
     * never unstable, but slow to converge.
     */
    JACOBIAN_TRANSPOSE(TransposeRule.INSTANCE),
    /**
     * DLS: {@code Δθ = (JᵀJ + λ²I)⁻¹ Jᵀ e = Jᵀ (JJᵀ + λ²I)⁻¹ e}. The damping λ trades a little
     * speed for stability near singular poses. The default.
     */
    DAMPED_LEAST_SQUARES(DampedLeastSquaresRule.INSTANCE),
    /**
     * SDLS: selectively damped least squares (Buss and Kim, 2005). The pseudo-inverse's step split
     * along the singular directions of {@code J}, each part clamped by how much joint motion it
     * needs for the effector motion it gives, the whole step to 45° a joint. Stable at singular
     * poses without a damping constant (the configured damping is not used); with goals of several
     * priority levels it steps as damped least squares does.
     */
    SELECTIVELY_DAMPED_LEAST_SQUARES(SelectivelyDampedRule.INSTANCE);

    private final StepRule rule;

    SolverMethod(StepRule rule) {
        this.rule = rule;
    }

    /** The rule that takes this method's steps: a new method is a new {@link StepRule} class and a constant here. */
    StepRule rule() {
        return rule;
    }
}
