package io.github.iksolver.engine.linalg;

import java.util.Arrays;

/**
 * Solves {@code (A + d I) y = r} for a symmetric positive semi-definite {@code m × m} matrix of any
 * size, by Cholesky factorisation {@code A + d I = Uᵀ U}: the system of a step with more rows than
 * {@link SymmetricEquations} takes (several end effectors). The factor is computed row by row with
 * each update a contiguous multiply-add over two rows, which the JIT turns into vector
 * instructions; {@code m³/6} of them in all. Grows to the largest size it has seen; allocation-free
 * after that.
 */
public final class DenseCholesky {
    private double[] a = new double[0];
    private int m;

    /** Clears the matrix for size {@code size} and returns it, row-major; callers fill the upper triangle. */
    public double[] matrix(int size) {
        if (a.length < size * size) {
            a = new double[size * size];
        }
        m = size;
        Arrays.fill(a, 0, size * size, 0);
        return a;
    }

    /**
     * Factorises {@code A + d I} in place (the upper triangle becomes U); returns false if it is
     * not positive definite (the matrix is then spoiled).
     */
    public boolean factor(double d) {
        for (int k = 0; k < m; k++) {
            int row = k * m;
            double pivot = a[row + k] + d;
            if (!(pivot > 0)) {
                return false;
            }
            double diagonal = Math.sqrt(pivot);
            double inverse = 1 / diagonal;
            a[row + k] = diagonal;
            for (int j = k + 1; j < m; j++) {
                a[row + j] *= inverse;
            }
            for (int i = k + 1; i < m; i++) {
                double f = a[row + i];
                if (f == 0) {
                    continue;
                }
                int target = i * m;
                for (int j = i; j < m; j++) {
                    a[target + j] -= f * a[row + j];
                }
            }
        }
        return true;
    }

    /** After {@link #factor}: solves for {@code r[from..from+m)} into {@code out[0..m)}. */
    public void solve(double[] r, int from, double[] out) {
        solve(r, from, out, 0);
    }

    /** After {@link #factor}: solves for {@code r[from..from+m)} into {@code out[at..at+m)}. */
    public void solve(double[] r, int from, double[] out, int at) {
        // Uᵀ z = r, forward; then U y = z, backward, in place.
        for (int i = 0; i < m; i++) {
            out[at + i] = r[from + i];
        }
        for (int k = 0; k < m; k++) {
            int row = k * m;
            double z = out[at + k] / a[row + k];
            out[at + k] = z;
            for (int i = k + 1; i < m; i++) {
                out[at + i] -= a[row + i] * z;
            }
        }
        for (int i = m - 1; i >= 0; i--) {
            int row = i * m;
            double sum = out[at + i];
            for (int j = i + 1; j < m; j++) {
                sum -= a[row + j] * out[at + j];
            }
            out[at + i] = sum / a[row + i];
        }
    }
}
