package io.github.iksolver.ik;

import io.github.iksolver.engine.solve.CoordinateDescentMove;
import io.github.iksolver.engine.solve.FabrikMove;
import io.github.iksolver.engine.solve.JacobianMove;
import io.github.iksolver.engine.solve.MoveRule;
import io.github.iksolver.engine.step.DampedLeastSquaresRule;
import io.github.iksolver.engine.step.PseudoinverseRule;
import io.github.iksolver.engine.step.SelectivelyDampedRule;
import io.github.iksolver.engine.step.StepRule;
import io.github.iksolver.engine.step.TransposeRule;

/**
 * How a step of {@link JointSystem#moveToTarget()} turns the end-effector error {@code e} into a
 * joint change {@code Δθ}, with {@code J} the Jacobian (per radian) of the goal's rows: 3×N for a
 * position or an orientation, 6×N for a pose (the orientation rows weighted by a length per
 * radian, see {@link JointSystem}); or, for CCD, how a frame turns the joints one by one.
 * {@link IkSolver} always uses Levenberg-Marquardt, which is damped least squares with a damping
 * that follows the error; so does {@link JointSystem#solve()} for J+, JT and DLS, while for SDLS,
 * CCD and FABRIK it iterates their own passes ({@link #solvesByItsOwnPasses()}).
 */
public enum SolverMethod {
    /**
     * J+: {@code Δθ = J⁺ e}, the least-squares change of smallest norm. Fast near a well-conditioned
     * pose; it takes large, poor steps near singular ones (a stretched chain), which the step
     * limits then cut short.
     */
    JACOBIAN_PSEUDOINVERSE(PseudoinverseRule.INSTANCE, false),
    /**
     * JT: {@code Δθ = α Jᵀ e}, with Buss's step length {@code α = ⟨e, JJᵀe⟩ / |JJᵀe|²}. Cheap and
     * never unstable, but slow to converge.
     */
    JACOBIAN_TRANSPOSE(TransposeRule.INSTANCE, false),
    /**
     * DLS: {@code Δθ = (JᵀJ + λ²I)⁻¹ Jᵀ e = Jᵀ (JJᵀ + λ²I)⁻¹ e}. The damping λ trades a little
     * speed for stability near singular poses. The default.
     */
    DAMPED_LEAST_SQUARES(DampedLeastSquaresRule.INSTANCE, false),
    /**
     * SDLS: selectively damped least squares (Buss and Kim, 2005). The pseudo-inverse's step split
     * along the singular directions of {@code J}, each part clamped by how much joint motion it
     * needs for the effector motion it gives, the whole step to 45° a joint. Stable at singular
     * poses without a damping constant (the configured damping is not used); with goals of several
     * priority levels it steps as damped least squares does.
     */
    SELECTIVELY_DAMPED_LEAST_SQUARES(SelectivelyDampedRule.INSTANCE, true),
    /**
     * CCD: cyclic coordinate descent. Each frame is one pass that turns (or slides) every joint in
     * turn, from the tips toward the root, to the value that best serves the goals below it,
     * exactly (no Jacobian, no damping). Cheap and robust far from the target; it favours the
     * joints nearest the tips, and converges slowly for the last millimetres. Goals of several
     * priority levels count by their weights alone.
     */
    CYCLIC_COORDINATE_DESCENT(CoordinateDescentMove.INSTANCE),
    /**
     * FABRIK: forward and backward reaching (Aristidou and Lasenby 2011). Each frame is one pass:
     * the joints' positions pulled from the tips to the root (several branches meeting at their
     * centroid), then each joint turned from the root out to follow them, within its limits. Few
     * passes from afar; an orientation goal places the last joint where that orientation needs it.
     * Goals of several priority levels count by their weights alone.
     */
    FABRIK(FabrikMove.INSTANCE);

    private final StepRule rule;
    private final MoveRule move;
    private final boolean ownPasses;

    SolverMethod(StepRule rule, boolean ownPasses) {
        this.rule = rule;
        this.move = new JacobianMove(rule);
        this.ownPasses = ownPasses;
    }

    SolverMethod(MoveRule move) {
        this.rule = null;
        this.move = move;
        this.ownPasses = true;
    }

    /**
     * Whether {@link JointSystem#solve()} iterates this method's own passes (SDLS, CCD, FABRIK:
     * each a different answer to the same goal, a pose of its own kind), rather than
     * Levenberg-Marquardt, which is what J+, JT and DLS become when they iterate to convergence
     * (damped least squares with a damping that follows the error).
     *
     * @return true for {@link #SELECTIVELY_DAMPED_LEAST_SQUARES}, {@link #CYCLIC_COORDINATE_DESCENT}
     *     and {@link #FABRIK}
     */
    public boolean solvesByItsOwnPasses() {
        return ownPasses;
    }

    /**
     * Whether this method can pursue a goal on the centre of mass
     * ({@link JointSystem#setDesiredCenterOfMass}): the Jacobian methods can; CCD and FABRIK move
     * toward end effectors alone.
     *
     * @return false for {@link #CYCLIC_COORDINATE_DESCENT} and {@link #FABRIK}
     */
    public boolean pursuesCenterOfMass() {
        return rule != null;
    }

    /**
     * The rule that takes this method's Jacobian steps, or null for a method that is not a
     * Jacobian rule: a new Jacobian method is a new {@link StepRule} class and a constant here.
     */
    StepRule rule() {
        return rule;
    }

    /**
     * How a frame of the main loop moves by this method: a new method of another kind is a new {@link MoveRule} and a
     * constant here.
     */
    MoveRule move() {
        return move;
    }
}
