package io.github.iksolver.engine.linalg;

/**
 * Solves {@code (A + λ² I) y = r} for a symmetric positive semi-definite {@code n × n} matrix
 * {@code A = J Jᵀ}, {@code n <= 6}: the small system that makes a step O(N) for N joints. With a
 * damping that keeps the matrix well conditioned it is a Cholesky solve; otherwise the solution is
 * the pseudo-inverse's, from a Jacobi eigendecomposition, which ignores the directions the chain
 * cannot move in. Reused across steps; it allocates nothing.
 */
public final class SymmetricEquations {
    public static final int MAX = 6;
    /** Relative size below which an eigenvalue of J Jᵀ is taken for zero (a singular direction). */
    private static final double SINGULAR = 1e-12;

    /**
     * The matrix, row-major n × n; callers fill it after {@link #reset}, through {@link #add} or
     * by writing the upper triangle of {@link #matrix} directly, before solving.
     */
    private final double[] a = new double[MAX * MAX];
    private final double[] work = new double[MAX * MAX];
    private final SymmetricEigen eigen = new SymmetricEigen();
    private final double[] y = new double[MAX];
    private final double[] z = new double[MAX];
    /** The reciprocals of L's diagonal in {@link #cholesky}. */
    private final double[] inverse = new double[MAX];
    private int n;

    public void reset(int size) {
        n = size;
        java.util.Arrays.fill(a, 0, size * size, 0);
    }

    /** Adds {@code value} to elements (i, j) and (j, i); call for i <= j. */
    public void add(int i, int j, double value) {
        a[i * n + j] += value;
        if (i != j) {
            a[j * n + i] += value;
        }
    }

    public double y(int component) {
        return y[component];
    }

    /** Clears the matrix for size {@code size} and returns it, row-major, for the caller to fill its upper triangle. */
    public double[] matrix(int size) {
        reset(size);
        return a;
    }

    /** Solves after the caller filled only the upper triangle of {@link #matrix}: mirrors it first. */
    public void solveUpper(double damping, double[] r) {
        for (int i = 1; i < n; i++) {
            for (int j = 0; j < i; j++) {
                a[i * n + j] = a[j * n + i];
            }
        }
        solve(damping, r);
    }

    /** The solution of the last solve, valid in its first n entries; do not change it. */
    public double[] solution() {
        return y;
    }

    public void solve(double damping, double[] r) {
        double d = damping * damping;
        double trace = 0;
        for (int i = 0; i < n; i++) {
            trace += a[i * n + i];
        }
        if (d > SINGULAR * trace && (n == 3 ? cholesky3(d, r) : n == 6 ? cholesky6(d, r) : cholesky(d, r))) {
            return;
        }
        eigenSolve(d, r);
    }

    /** The 3 × 3 case unrolled: every step toward a position takes it. */
    private boolean cholesky3(double d, double[] r) {
        double a00 = a[0] + d;
        if (!(a00 > 0)) {
            return false;
        }
        double l00 = Math.sqrt(a00);
        double l10 = a[3] / l00;
        double l20 = a[6] / l00;
        double s11 = a[4] + d - l10 * l10;
        if (!(s11 > 0)) {
            return false;
        }
        double l11 = Math.sqrt(s11);
        double l21 = (a[7] - l20 * l10) / l11;
        double s22 = a[8] + d - l20 * l20 - l21 * l21;
        if (!(s22 > 0)) {
            return false;
        }
        double l22 = Math.sqrt(s22);
        double z0 = r[0] / l00;
        double z1 = (r[1] - l10 * z0) / l11;
        double z2 = (r[2] - l20 * z0 - l21 * z1) / l22;
        y[2] = z2 / l22;
        y[1] = (z1 - l21 * y[2]) / l11;
        y[0] = (z0 - l10 * y[1] - l20 * y[2]) / l00;
        return true;
    }

    /**
     * The 6 × 6 case unrolled, every pose step takes it: the factor's 21 entries stay in
     * registers. The same operations in the same order as {@link #cholesky}, so the same bits.
     */
    private boolean cholesky6(double d, double[] r) {
        double s = a[0] + d;
        if (!(s > 0)) {
            return false;
        }
        double l00 = Math.sqrt(s);
        double i0 = 1 / l00;
        double l10 = a[6] * i0;
        double l20 = a[12] * i0;
        double l30 = a[18] * i0;
        double l40 = a[24] * i0;
        double l50 = a[30] * i0;
        s = a[7] + d - l10 * l10;
        if (!(s > 0)) {
            return false;
        }
        double i1 = 1 / Math.sqrt(s);
        double l21 = (a[13] - l20 * l10) * i1;
        double l31 = (a[19] - l30 * l10) * i1;
        double l41 = (a[25] - l40 * l10) * i1;
        double l51 = (a[31] - l50 * l10) * i1;
        s = a[14] + d - l20 * l20 - l21 * l21;
        if (!(s > 0)) {
            return false;
        }
        double i2 = 1 / Math.sqrt(s);
        double l32 = (a[20] - l30 * l20 - l31 * l21) * i2;
        double l42 = (a[26] - l40 * l20 - l41 * l21) * i2;
        double l52 = (a[32] - l50 * l20 - l51 * l21) * i2;
        s = a[21] + d - l30 * l30 - l31 * l31 - l32 * l32;
        if (!(s > 0)) {
            return false;
        }
        double i3 = 1 / Math.sqrt(s);
        double l43 = (a[27] - l40 * l30 - l41 * l31 - l42 * l32) * i3;
        double l53 = (a[33] - l50 * l30 - l51 * l31 - l52 * l32) * i3;
        s = a[28] + d - l40 * l40 - l41 * l41 - l42 * l42 - l43 * l43;
        if (!(s > 0)) {
            return false;
        }
        double i4 = 1 / Math.sqrt(s);
        double l54 = (a[34] - l50 * l40 - l51 * l41 - l52 * l42 - l53 * l43) * i4;
        s = a[35] + d - l50 * l50 - l51 * l51 - l52 * l52 - l53 * l53 - l54 * l54;
        if (!(s > 0)) {
            return false;
        }
        double i5 = 1 / Math.sqrt(s);
        double z0 = r[0] * i0;
        double z1 = (r[1] - l10 * z0) * i1;
        double z2 = (r[2] - l20 * z0 - l21 * z1) * i2;
        double z3 = (r[3] - l30 * z0 - l31 * z1 - l32 * z2) * i3;
        double z4 = (r[4] - l40 * z0 - l41 * z1 - l42 * z2 - l43 * z3) * i4;
        double z5 = (r[5] - l50 * z0 - l51 * z1 - l52 * z2 - l53 * z3 - l54 * z4) * i5;
        double y5 = z5 * i5;
        double y4 = (z4 - l54 * y5) * i4;
        double y3 = (z3 - l43 * y4 - l53 * y5) * i3;
        double y2 = (z2 - l32 * y3 - l42 * y4 - l52 * y5) * i2;
        double y1 = (z1 - l21 * y2 - l31 * y3 - l41 * y4 - l51 * y5) * i1;
        y[0] = (z0 - l10 * y1 - l20 * y2 - l30 * y3 - l40 * y4 - l50 * y5) * i0;
        y[1] = y1;
        y[2] = y2;
        y[3] = y3;
        y[4] = y4;
        y[5] = y5;
        return true;
    }

    private boolean cholesky(double d, double[] r) {
        // work holds L, lower triangle, row-major; inverse[j] = 1 / L[j][j], so that the factor and
        // both substitutions multiply where they would divide (n divisions instead of n(n+3)/2).
        for (int i = 0; i < n; i++) {
            int row = i * n;
            for (int j = 0; j < i; j++) {
                int other = j * n;
                double sum = a[row + j];
                for (int k = 0; k < j; k++) {
                    sum -= work[row + k] * work[other + k];
                }
                work[row + j] = sum * inverse[j];
            }
            double sum = a[row + i] + d;
            for (int k = 0; k < i; k++) {
                sum -= work[row + k] * work[row + k];
            }
            if (!(sum > 0)) {
                return false;
            }
            double diagonal = Math.sqrt(sum);
            work[row + i] = diagonal;
            inverse[i] = 1 / diagonal;
        }
        for (int i = 0; i < n; i++) {
            double sum = r[i];
            for (int k = 0; k < i; k++) {
                sum -= work[i * n + k] * z[k];
            }
            z[i] = sum * inverse[i];
        }
        for (int i = n - 1; i >= 0; i--) {
            double sum = z[i];
            for (int k = i + 1; k < n; k++) {
                sum -= work[k * n + i] * y[k];
            }
            y[i] = sum * inverse[i];
        }
        return true;
    }

    /** {@code y = V diag(1 / (μ_k + d)) Vᵀ r} over the eigenpairs of A that are not singular. */
    private void eigenSolve(double d, double[] r) {
        eigen.decompose(a, n);
        double largest = 0;
        for (int k = 0; k < n; k++) {
            largest = Math.max(largest, Math.abs(eigen.value(k)));
        }
        for (int i = 0; i < n; i++) {
            y[i] = 0;
        }
        for (int k = 0; k < n; k++) {
            double mu = eigen.value(k) + d;
            if (!(mu > SINGULAR * largest) || !(mu > 0)) {
                continue;
            }
            double projection = 0;
            for (int i = 0; i < n; i++) {
                projection += eigen.vector(i, k) * r[i];
            }
            double coefficient = projection / mu;
            for (int i = 0; i < n; i++) {
                y[i] += coefficient * eigen.vector(i, k);
            }
        }
    }
}
