package io.github.iksolver.math;

/**
 * One-sided Jacobi (Hestenes) singular value decomposition. It orthogonalises the columns of a
 * tall matrix by plane rotations; it is slower than Golub-Kahan for large matrices but accurate,
 * short and robust, which is what a Jacobian-sized matrix needs.
 */
final class SingularValueDecomposition {
    private static final int MAX_SWEEPS = 60;

    /** {@code A V = W}: W's columns are {@code σ_j u_j}. Both row-major. */
    private final int rows;
    private final int columns;
    private final double[] w;
    private final double[] v;

    private SingularValueDecomposition(int rows, int columns, double[] tall) {
        this.rows = rows;
        this.columns = columns;
        this.w = tall.clone();
        this.v = new double[columns * columns];
        for (int i = 0; i < columns; i++) {
            v[i * columns + i] = 1;
        }
        orthogonalise();
    }

    private void orthogonalise() {
        double tolerance = Math.ulp(1.0) * rows;
        for (int sweep = 0; sweep < MAX_SWEEPS; sweep++) {
            boolean rotated = false;
            for (int p = 0; p < columns - 1; p++) {
                for (int q = p + 1; q < columns; q++) {
                    double alpha = 0;
                    double beta = 0;
                    double gamma = 0;
                    for (int i = 0; i < rows; i++) {
                        double a = w[i * columns + p];
                        double b = w[i * columns + q];
                        alpha += a * a;
                        beta += b * b;
                        gamma += a * b;
                    }
                    if (gamma == 0 || Math.abs(gamma) <= tolerance * Math.sqrt(alpha * beta)) {
                        continue;
                    }
                    rotated = true;
                    double zeta = (beta - alpha) / (2 * gamma);
                    double t = Math.signum(zeta) / (Math.abs(zeta) + Math.sqrt(1 + zeta * zeta));
                    if (zeta == 0) {
                        t = 1;
                    }
                    double c = 1 / Math.sqrt(1 + t * t);
                    double s = c * t;
                    rotate(w, rows, p, q, c, s);
                    rotate(v, columns, p, q, c, s);
                }
            }
            if (!rotated) {
                return;
            }
        }
    }

    private void rotate(double[] matrix, int height, int p, int q, double c, double s) {
        for (int i = 0; i < height; i++) {
            double a = matrix[i * columns + p];
            double b = matrix[i * columns + q];
            matrix[i * columns + p] = c * a - s * b;
            matrix[i * columns + q] = s * a + c * b;
        }
    }

    private double squaredNorm(int column) {
        double sum = 0;
        for (int i = 0; i < rows; i++) {
            double a = w[i * columns + column];
            sum += a * a;
        }
        return sum;
    }

    static double[] singularValues(int rows, int columns, double[] values) {
        boolean wide = rows < columns;
        SingularValueDecomposition svd = wide
                ? new SingularValueDecomposition(columns, rows, Matrix.transpose(rows, columns, values))
                : new SingularValueDecomposition(rows, columns, values);
        double[] sigma = new double[svd.columns];
        for (int j = 0; j < svd.columns; j++) {
            sigma[j] = Math.sqrt(svd.squaredNorm(j));
        }
        java.util.Arrays.sort(sigma);
        for (int i = 0, j = sigma.length - 1; i < j; i++, j--) {
            double held = sigma[i];
            sigma[i] = sigma[j];
            sigma[j] = held;
        }
        return sigma;
    }

    /** The pseudoinverse of a {@code rows × columns} matrix, as a row-major {@code columns × rows} array. */
    static double[] pseudoInverse(int rows, int columns, double[] values) {
        if (rows < columns) {
            // pinv(A) = pinv(Aᵀ)ᵀ, and Aᵀ is tall.
            double[] transposed = pseudoInverse(columns, rows, Matrix.transpose(rows, columns, values));
            return Matrix.transpose(rows, columns, transposed);
        }
        SingularValueDecomposition svd = new SingularValueDecomposition(rows, columns, values);
        double[] squared = new double[columns];
        double largest = 0;
        for (int j = 0; j < columns; j++) {
            squared[j] = svd.squaredNorm(j);
            largest = Math.max(largest, squared[j]);
        }
        double cutoff = Math.max(rows, columns) * Math.ulp(1.0) * Math.sqrt(largest);
        // A⁺ = Σ v_j u_jᵀ / σ_j, and with W's column j equal to σ_j u_j that is V W_jᵀ / σ_j².
        double[] result = new double[columns * rows];
        for (int j = 0; j < columns; j++) {
            if (!(Math.sqrt(squared[j]) > cutoff)) {
                continue;
            }
            double inverseSquared = 1 / squared[j];
            for (int i = 0; i < columns; i++) {
                double vij = svd.v[i * columns + j] * inverseSquared;
                if (vij == 0) {
                    continue;
                }
                for (int k = 0; k < rows; k++) {
                    result[i * rows + k] += vij * svd.w[k * columns + j];
                }
            }
        }
        return result;
    }
}
