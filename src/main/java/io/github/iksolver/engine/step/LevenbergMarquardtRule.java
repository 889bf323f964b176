package io.github.iksolver.engine.step;

/**
 * Levenberg-Marquardt: damped least squares whose damping follows the error, after Sugihara:
 * {@code λ² = λ₀² + c ‖e‖²}, strong far from the goal (short, safe steps), light near it
 * (Gauss-Newton's fast finish). The rule of every {@code solve()}.
 */
public final class LevenbergMarquardtRule implements StepRule {
    public static final LevenbergMarquardtRule INSTANCE = new LevenbergMarquardtRule();
    /**
     * The constant c. Sugihara's choice is one half; swept from 0.005 to 0.4 on the robot protocol
     * at the JIT's steady state, 0.12 to 0.15 gave the lowest medians (0.2, the value before, was 5%
     * slower on Panda), with no fewer solved.
     */
    static final double ERROR_DAMPING = 0.15;

    private LevenbergMarquardtRule() {
    }

    @Override
    public void direction(StepEquations equations, double lambda) {
        equations.solveDamped(lambda);
    }

    @Override
    public double damping(double damping, double error) {
        return Math.sqrt(damping * damping + ERROR_DAMPING * error * error);
    }
}
