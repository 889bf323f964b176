package io.github.iksolver.ik;

/**
 * How a step turns the end-effector error {@code e} into a joint change {@code Δθ}, with {@code J}
 * the 3×N position Jacobian (per radian).
 */
public enum SolverMethod {
    /**
     * J+: {@code Δθ = J⁺ e}, the least-squares change of smallest norm. Fast near a well-conditioned
     * pose; it takes large, poor steps near singular ones (a stretched chain), which the step
     * limits then cut short.
     */
    JACOBIAN_PSEUDOINVERSE,
    /**
     * JT: {@code Δθ = α Jᵀ e}, with Buss's step length {@code α = ⟨e, JJᵀe⟩ / |JJᵀe|²}. Cheap and
     * never unstable, but slow to converge.
     */
    JACOBIAN_TRANSPOSE,
    /**
     * DLS: {@code Δθ = (JᵀJ + λ²I)⁻¹ Jᵀ e = Jᵀ (JJᵀ + λ²I)⁻¹ e}. The damping λ trades a little
     * speed for stability near singular poses. The default.
     */
    DAMPED_LEAST_SQUARES
}
