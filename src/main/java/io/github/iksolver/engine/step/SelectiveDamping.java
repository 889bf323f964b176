package io.github.iksolver.engine.step;

import io.github.iksolver.engine.linalg.SymmetricEigen;

/**
 * Selectively damped least squares (Buss and Kim, 2005) over a {@link StepEquations}: the step is
 * the pseudo-inverse's, split along the singular vectors of {@code J}, each part clamped by how
 * far that direction moves the joints for what it moves the effectors. Near a singularity a
 * direction that needs a large joint motion for a small effector motion is damped hard, the
 * others not at all, with no damping constant to tune.
 *
 * <p>For singular value {@code σ_i} with left and right vectors {@code u_i}, {@code v_i}:
 * {@code N_i = Σ_blocks |u_i|} over the 3-row blocks (a goal's position or orientation rows),
 * {@code M_i = σ_i⁻¹ Σ_j |v_ji| ρ_j} with {@code ρ_j = Σ_blocks |J_block,j|}, the clamp
 * {@code γ_i = min(1, N_i / M_i) γ_max}, and the step
 * {@code Δθ = clampMaxAbs(Σ_i clampMaxAbs(σ_i⁻¹ (u_iᵀ e) v_i, γ_i), γ_max)} with
 * {@code γ_max = π/4}. One per {@link StepEquations}; it allocates nothing once grown.
 */
public final class SelectiveDamping {
    /** The largest joint change of a step, and of each direction's part: 45°, Buss and Kim's value. */
    static final double MAX_CHANGE = Math.PI / 4;
    /** Singular values below this fraction of the largest are directions the joints cannot move. */
    private static final double SINGULAR = 1e-9;

    private final SymmetricEigen eigen = new SymmetricEigen();
    private double[] gram = new double[36];
    private double[] rho = new double[0];
    private double[] part = new double[0];
    private double[] total = new double[0];

    /** Fills {@code system.delta} for the free joints. */
    void solve(StepEquations equations) {
        int n = equations.n;
        int m = equations.rows;
        double[] columns = equations.columns;
        boolean[] free = equations.free;
        if (gram.length < m * m) {
            gram = new double[m * m];
        }
        if (rho.length < n) {
            rho = new double[n];
            part = new double[n];
            total = new double[n];
        }
        java.util.Arrays.fill(gram, 0, m * m, 0);
        for (int j = 0; j < n; j++) {
            total[j] = 0;
            rho[j] = 0;
            if (!free[j]) {
                continue;
            }
            int o = m * j;
            for (int a = 0; a < m; a++) {
                double ca = columns[o + a];
                if (ca == 0) {
                    continue;
                }
                for (int b = a; b < m; b++) {
                    gram[a * m + b] += ca * columns[o + b];
                }
            }
            for (int block = 0; block < m; block += 3) {
                double x = columns[o + block];
                double y = columns[o + block + 1];
                double z = columns[o + block + 2];
                rho[j] += Math.sqrt(x * x + y * y + z * z);
            }
        }
        for (int a = 1; a < m; a++) {
            for (int b = 0; b < a; b++) {
                gram[a * m + b] = gram[b * m + a];
            }
        }
        eigen.decompose(gram, m);
        double largest = 0;
        for (int k = 0; k < m; k++) {
            largest = Math.max(largest, eigen.value(k));
        }
        double[] e = equations.residual;
        for (int k = 0; k < m; k++) {
            double squared = eigen.value(k);
            if (!(squared > SINGULAR * SINGULAR * largest)) {
                continue;
            }
            double sigma = Math.sqrt(squared);
            double alpha = 0;
            double reach = 0;
            for (int block = 0; block < m; block += 3) {
                double x = eigen.vector(block, k);
                double y = eigen.vector(block + 1, k);
                double z = eigen.vector(block + 2, k);
                reach += Math.sqrt(x * x + y * y + z * z);
                alpha += x * e[block] + y * e[block + 1] + z * e[block + 2];
            }
            // v = Jᵀ u / σ; M = Σ_j |v_j| ρ_j / σ.
            double motion = 0;
            double largestPart = 0;
            for (int j = 0; j < n; j++) {
                if (!free[j]) {
                    part[j] = 0;
                    continue;
                }
                int o = m * j;
                double projection = 0;
                for (int a = 0; a < m; a++) {
                    projection += columns[o + a] * eigen.vector(a, k);
                }
                double v = projection / sigma;
                motion += Math.abs(v) * rho[j];
                part[j] = alpha / sigma * v;
                largestPart = Math.max(largestPart, Math.abs(part[j]));
            }
            motion /= sigma;
            double clamp = (motion > reach ? reach / motion : 1) * MAX_CHANGE;
            double scale = largestPart > clamp ? clamp / largestPart : 1;
            for (int j = 0; j < n; j++) {
                total[j] += scale * part[j];
            }
        }
        double largestChange = 0;
        for (int j = 0; j < n; j++) {
            largestChange = Math.max(largestChange, Math.abs(total[j]));
        }
        double scale = largestChange > MAX_CHANGE ? MAX_CHANGE / largestChange : 1;
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                equations.delta[j] = scale * total[j];
            }
        }
    }
}
