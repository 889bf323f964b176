package io.github.iksolver.math;

/** LU decomposition with partial (row) pivoting of a square row-major matrix: {@code P A = L U}. */
final class LuDecomposition {
    private final int size;
    /** L below the diagonal (unit diagonal implied) and U on and above it, row-major. */
    private final double[] lu;
    /** {@code pivot[i]} is the row of A that became row i. */
    private final int[] pivot;

    private LuDecomposition(int size, double[] lu, int[] pivot) {
        this.size = size;
        this.lu = lu;
        this.pivot = pivot;
    }

    static LuDecomposition of(int size, double[] matrix) {
        double[] lu = matrix.clone();
        int[] pivot = new int[size];
        double largest = 0;
        for (double value : lu) {
            largest = Math.max(largest, Math.abs(value));
        }
        // A pivot this small relative to the matrix is rounding noise, not information.
        double threshold = size * Math.ulp(1.0) * largest;
        for (int i = 0; i < size; i++) {
            pivot[i] = i;
        }
        for (int k = 0; k < size; k++) {
            int best = k;
            for (int i = k + 1; i < size; i++) {
                if (Math.abs(lu[i * size + k]) > Math.abs(lu[best * size + k])) {
                    best = i;
                }
            }
            if (!(Math.abs(lu[best * size + k]) > threshold)) {
                throw new ArithmeticException("matrix is singular: no usable pivot in column " + k);
            }
            if (best != k) {
                swapRows(lu, size, best, k);
                int row = pivot[best];
                pivot[best] = pivot[k];
                pivot[k] = row;
            }
            double diagonal = lu[k * size + k];
            for (int i = k + 1; i < size; i++) {
                double factor = lu[i * size + k] / diagonal;
                lu[i * size + k] = factor;
                for (int j = k + 1; j < size; j++) {
                    lu[i * size + j] -= factor * lu[k * size + j];
                }
            }
        }
        return new LuDecomposition(size, lu, pivot);
    }

    private static void swapRows(double[] values, int size, int a, int b) {
        for (int j = 0; j < size; j++) {
            double held = values[a * size + j];
            values[a * size + j] = values[b * size + j];
            values[b * size + j] = held;
        }
    }

    Matrix inverse() {
        double[] inverse = new double[size * size];
        double[] column = new double[size];
        for (int j = 0; j < size; j++) {
            for (int i = 0; i < size; i++) {
                column[i] = pivot[i] == j ? 1 : 0;
            }
            solveInPlace(column);
            for (int i = 0; i < size; i++) {
                inverse[i * size + j] = column[i];
            }
        }
        return Matrix.ofRowMajor(size, size, inverse);
    }

    /** Solves {@code L U x = b} for b already permuted, overwriting b with x. */
    private void solveInPlace(double[] b) {
        for (int i = 0; i < size; i++) {
            double sum = b[i];
            for (int j = 0; j < i; j++) {
                sum -= lu[i * size + j] * b[j];
            }
            b[i] = sum;
        }
        for (int i = size - 1; i >= 0; i--) {
            double sum = b[i];
            for (int j = i + 1; j < size; j++) {
                sum -= lu[i * size + j] * b[j];
            }
            b[i] = sum / lu[i * size + i];
        }
    }
}
