package io.github.iksolver.engine.linalg;

/**
 * The eigendecomposition of a small symmetric matrix by cyclic Jacobi rotations: accurate to
 * the last bits for the matrices a step meets (J Jᵀ of a few rows), and robust at singular ones.
 * Grows to the largest size seen, then allocates nothing.
 */
public final class SymmetricEigen {
    private static final int MAX_SWEEPS = 40;

    private double[] work = new double[36];
    private double[] vectors = new double[36];
    private int n;

    /**
     * Decomposes the {@code size × size} row-major symmetric matrix in {@code matrix} (read, not
     * changed): afterwards {@link #value(int)} and {@link #vector(int, int)} give its eigenpairs,
     * in no particular order.
     */
    public void decompose(double[] matrix, int size) {
        n = size;
        if (work.length < size * size) {
            work = new double[size * size];
            vectors = new double[size * size];
        }
        System.arraycopy(matrix, 0, work, 0, size * size);
        for (int i = 0; i < size * size; i++) {
            vectors[i] = i % (size + 1) == 0 ? 1 : 0;
        }
        for (int sweep = 0; sweep < MAX_SWEEPS; sweep++) {
            double off = 0;
            double diagonal = 0;
            for (int i = 0; i < size; i++) {
                diagonal += Math.abs(work[i * size + i]);
                for (int j = i + 1; j < size; j++) {
                    off += Math.abs(work[i * size + j]);
                }
            }
            if (off == 0 || off <= 1e-15 * diagonal) {
                return;
            }
            for (int p = 0; p < size - 1; p++) {
                for (int q = p + 1; q < size; q++) {
                    rotate(p, q);
                }
            }
        }
    }

    /** @return eigenvalue {@code k} */
    public double value(int k) {
        return work[k * n + k];
    }

    /** @return component {@code i} of the unit eigenvector of eigenvalue {@code k} */
    public double vector(int i, int k) {
        return vectors[i * n + k];
    }

    /** One Jacobi rotation that zeroes work[p][q]. */
    private void rotate(int p, int q) {
        double apq = work[p * n + q];
        if (apq == 0) {
            return;
        }
        double theta = (work[q * n + q] - work[p * n + p]) / (2 * apq);
        double t = theta == 0 ? 1 : Math.signum(theta) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
        double c = 1 / Math.sqrt(t * t + 1);
        double s = t * c;
        for (int k = 0; k < n; k++) {
            double akp = work[k * n + p];
            double akq = work[k * n + q];
            work[k * n + p] = c * akp - s * akq;
            work[k * n + q] = s * akp + c * akq;
        }
        for (int k = 0; k < n; k++) {
            double apk = work[p * n + k];
            double aqk = work[q * n + k];
            work[p * n + k] = c * apk - s * aqk;
            work[q * n + k] = s * apk + c * aqk;
        }
        for (int k = 0; k < n; k++) {
            double vkp = vectors[k * n + p];
            double vkq = vectors[k * n + q];
            vectors[k * n + p] = c * vkp - s * vkq;
            vectors[k * n + q] = s * vkp + c * vkq;
        }
    }
}
