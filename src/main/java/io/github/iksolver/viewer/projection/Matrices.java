package io.github.iksolver.viewer.projection;

import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Matrix;

/** Row-major 4×4 {@code double} arithmetic for the camera and renderer, where float precision would show. */
public final class Matrices {
    private Matrices() {
    }

    public static double[] of(Matrix4f m) {
        double[] values = new double[16];
        for (int i = 0; i < 16; i++) {
            values[i] = m.get(i / 4, i % 4);
        }
        return values;
    }

    public static double[] multiply(double[] a, double[] b) {
        double[] product = new double[16];
        for (int i = 0; i < 4; i++) {
            for (int j = 0; j < 4; j++) {
                double sum = 0;
                for (int k = 0; k < 4; k++) {
                    sum += a[4 * i + k] * b[4 * k + j];
                }
                product[4 * i + j] = sum;
            }
        }
        return product;
    }

    public static double[] inverse(double[] m) {
        Matrix inverse = Matrix.ofRowMajor(4, 4, m).inverse();
        double[] values = new double[16];
        for (int i = 0; i < 16; i++) {
            values[i] = inverse.get(i / 4, i % 4);
        }
        return values;
    }

    /** The inverse transpose of the upper 3×3 block, row-major: it carries normals. */
    public static double[] normalMatrix(double[] m) {
        double a = m[0], b = m[1], c = m[2];
        double d = m[4], e = m[5], f = m[6];
        double g = m[8], h = m[9], i = m[10];
        double determinant = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
        if (determinant == 0) {
            return new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1};
        }
        double s = 1 / determinant;
        // The cofactor matrix is the inverse transpose times the determinant.
        return new double[] {
            (e * i - f * h) * s, -(d * i - f * g) * s, (d * h - e * g) * s,
            -(b * i - c * h) * s, (a * i - c * g) * s, -(a * h - b * g) * s,
            (b * f - c * e) * s, -(a * f - c * d) * s, (a * e - b * d) * s,
        };
    }

    /** {@code m · (x, y, z, 1)}: four values. */
    public static double[] transform(double[] m, double x, double y, double z) {
        double[] result = new double[4];
        for (int row = 0; row < 4; row++) {
            result[row] = m[4 * row] * x + m[4 * row + 1] * y + m[4 * row + 2] * z + m[4 * row + 3];
        }
        return result;
    }
}
