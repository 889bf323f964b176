package io.github.iksolver.ik;

/**
 * Solves {@code (A + λ² I) y = r} for a symmetric positive semi-definite 3×3 matrix
 * {@code A = J Jᵀ}: the small system that makes every step of a position goal O(N). Reused
 * across steps; it allocates nothing.
 */
final class Symmetric3 {
    /** Relative size below which an eigenvalue of J Jᵀ is taken for zero (a singular direction). */
    private static final double SINGULAR = 1e-12;
    private static final int MAX_SWEEPS = 30;

    private final double[] a = new double[9];
    private final double[] v = new double[9];
    private final double[] y = new double[3];

    /** The solution of the last solve. */
    double y(int component) {
        return y[component];
    }

    /**
     * Solves {@code (A + damping² I) y = r}. With a damping that leaves the matrix well
     * conditioned this is a Cholesky solve; otherwise the solution is the pseudo-inverse's,
     * which ignores the directions the chain cannot move in.
     */
    void solve(double a00, double a01, double a02, double a11, double a12, double a22, double damping,
               double r0, double r1, double r2) {
        double d = damping * damping;
        double trace = a00 + a11 + a22;
        if (d > SINGULAR * trace && cholesky(a00 + d, a01, a02, a11 + d, a12, a22 + d, r0, r1, r2)) {
            return;
        }
        eigenSolve(a00, a01, a02, a11, a12, a22, d, r0, r1, r2);
    }

    private boolean cholesky(double a00, double a01, double a02, double a11, double a12, double a22,
                             double r0, double r1, double r2) {
        if (!(a00 > 0)) {
            return false;
        }
        double l00 = Math.sqrt(a00);
        double l10 = a01 / l00;
        double l20 = a02 / l00;
        double s11 = a11 - l10 * l10;
        if (!(s11 > 0)) {
            return false;
        }
        double l11 = Math.sqrt(s11);
        double l21 = (a12 - l20 * l10) / l11;
        double s22 = a22 - l20 * l20 - l21 * l21;
        if (!(s22 > 0)) {
            return false;
        }
        double l22 = Math.sqrt(s22);
        double z0 = r0 / l00;
        double z1 = (r1 - l10 * z0) / l11;
        double z2 = (r2 - l20 * z0 - l21 * z1) / l22;
        y[2] = z2 / l22;
        y[1] = (z1 - l21 * y[2]) / l11;
        y[0] = (z0 - l10 * y[1] - l20 * y[2]) / l00;
        return true;
    }

    /** {@code y = V diag(1 / (μ_k + d)) Vᵀ r} over the eigenpairs of A that are not singular. */
    private void eigenSolve(double a00, double a01, double a02, double a11, double a12, double a22, double d,
                            double r0, double r1, double r2) {
        diagonalise(a00, a01, a02, a11, a12, a22);
        double largest = Math.max(Math.abs(a[0]), Math.max(Math.abs(a[4]), Math.abs(a[8])));
        y[0] = 0;
        y[1] = 0;
        y[2] = 0;
        for (int k = 0; k < 3; k++) {
            double mu = a[4 * k] + d;
            if (!(mu > SINGULAR * largest) || !(mu > 0)) {
                continue;
            }
            double v0 = v[k];
            double v1 = v[3 + k];
            double v2 = v[6 + k];
            double coefficient = (v0 * r0 + v1 * r1 + v2 * r2) / mu;
            y[0] += coefficient * v0;
            y[1] += coefficient * v1;
            y[2] += coefficient * v2;
        }
    }

    /** Cyclic Jacobi: leaves the eigenvalues on a's diagonal and the eigenvectors in v's columns. */
    private void diagonalise(double a00, double a01, double a02, double a11, double a12, double a22) {
        a[0] = a00;
        a[1] = a01;
        a[2] = a02;
        a[3] = a01;
        a[4] = a11;
        a[5] = a12;
        a[6] = a02;
        a[7] = a12;
        a[8] = a22;
        for (int i = 0; i < 9; i++) {
            v[i] = i % 4 == 0 ? 1 : 0;
        }
        for (int sweep = 0; sweep < MAX_SWEEPS; sweep++) {
            double off = Math.abs(a[1]) + Math.abs(a[2]) + Math.abs(a[5]);
            double diagonal = Math.abs(a[0]) + Math.abs(a[4]) + Math.abs(a[8]);
            if (off <= 1e-15 * diagonal || off == 0) {
                return;
            }
            rotate(0, 1);
            rotate(0, 2);
            rotate(1, 2);
        }
    }

    /** One Jacobi rotation that zeroes a[p][q]. */
    private void rotate(int p, int q) {
        double apq = a[3 * p + q];
        if (apq == 0) {
            return;
        }
        double theta = (a[3 * q + q] - a[3 * p + p]) / (2 * apq);
        double t = Math.signum(theta) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
        if (theta == 0) {
            t = 1;
        }
        double c = 1 / Math.sqrt(t * t + 1);
        double s = t * c;
        for (int k = 0; k < 3; k++) {
            double akp = a[3 * k + p];
            double akq = a[3 * k + q];
            a[3 * k + p] = c * akp - s * akq;
            a[3 * k + q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; k++) {
            double apk = a[3 * p + k];
            double aqk = a[3 * q + k];
            a[3 * p + k] = c * apk - s * aqk;
            a[3 * q + k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; k++) {
            double vkp = v[3 * k + p];
            double vkq = v[3 * k + q];
            v[3 * k + p] = c * vkp - s * vkq;
            v[3 * k + q] = s * vkp + c * vkq;
        }
    }
}
