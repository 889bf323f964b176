package io.github.iksolver.math;

import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class MatrixTest {
    private static void assertClose(Matrix expected, Matrix actual, double tolerance) {
        assertEquals(expected.getRowCount(), actual.getRowCount(), "rows");
        assertEquals(expected.getColumnCount(), actual.getColumnCount(), "columns");
        for (int i = 0; i < expected.getRowCount(); i++) {
            for (int j = 0; j < expected.getColumnCount(); j++) {
                assertEquals(expected.get(i, j), actual.get(i, j), tolerance, "element (" + i + ", " + j + ")");
            }
        }
    }

    private static Matrix random(Random random, int rows, int columns) {
        double[][] values = new double[rows][columns];
        for (double[] row : values) {
            for (int j = 0; j < columns; j++) {
                row[j] = random.nextGaussian();
            }
        }
        return new Matrix(values);
    }

    @Test
    void multiplyByHand() {
        Matrix a = new Matrix(new double[][] {{1, 2, 3}, {4, 5, 6}});
        Matrix b = new Matrix(new double[][] {{7, 8}, {9, 10}, {11, 12}});
        assertArrayEquals(new double[][] {{58, 64}, {139, 154}}, a.multiply(b).toArray());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> a.multiply(a));
        assertTrue(e.getMessage().contains("2×3"), e.getMessage());
    }

    @Test
    void scalarMultiplyScalesAndLeavesTheOriginalAlone() {
        Matrix a = new Matrix(new double[][] {{1, -2}, {3, 4}});
        assertArrayEquals(new double[][] {{2.5, -5}, {7.5, 10}}, a.multiply(2.5).toArray());
        assertArrayEquals(new double[][] {{1, -2}, {3, 4}}, a.toArray());
    }

    @Test
    void transposeAddSubtractIdentity() {
        Matrix a = new Matrix(new double[][] {{1, 2, 3}, {4, 5, 6}});
        assertArrayEquals(new double[][] {{1, 4}, {2, 5}, {3, 6}}, a.transpose().toArray());
        assertArrayEquals(new double[][] {{2, 4, 6}, {8, 10, 12}}, a.add(a).toArray());
        assertArrayEquals(new double[][] {{0, 0, 0}, {0, 0, 0}}, a.subtract(a).toArray());
        assertEquals(a, Matrix.identity(2).multiply(a));
        assertThrows(IllegalArgumentException.class, () -> a.add(a.transpose()));
    }

    @Test
    void inverseByHandNeedsAPivot() {
        // A zero in the first pivot position: the original's Gauss-Jordan mishandled it.
        Matrix a = new Matrix(new double[][] {{0, 2}, {4, 0}});
        assertClose(new Matrix(new double[][] {{0, 0.25}, {0.5, 0}}), a.inverse(), 1e-15);
        // A tiny but non-zero pivot: partial pivoting keeps the answer accurate.
        Matrix b = new Matrix(new double[][] {{1e-20, 1}, {1, 1}});
        assertClose(new Matrix(new double[][] {{-1, 1}, {1, 0}}), b.inverse(), 1e-12);
    }

    @Test
    void inverseOfRandomMatricesRoundTrips() {
        Random random = new Random(7);
        for (int n = 1; n <= 8; n++) {
            Matrix a = random(random, n, n);
            assertClose(Matrix.identity(n), a.multiply(a.inverse()), 1e-9);
        }
    }

    @Test
    void singularOrNonSquareMatricesHaveNoInverse() {
        assertThrows(ArithmeticException.class, () -> new Matrix(new double[][] {{1, 2}, {2, 4}}).inverse());
        assertThrows(ArithmeticException.class, () -> new Matrix(2, 2).inverse());
        assertThrows(IllegalStateException.class, () -> new Matrix(2, 3).inverse());
    }

    @Test
    void pseudoInverseOfARankOneMatrixByHand() {
        // For A = u vᵀ, A⁺ = Aᵀ / |A|²_F.
        Matrix a = new Matrix(new double[][] {{1, 2}, {2, 4}});
        assertClose(a.transpose().multiply(1 / 25.0), a.pseudoInverse(), 1e-14);
        assertClose(new Matrix(2, 3), new Matrix(3, 2).pseudoInverse(), 0);
    }

    @Test
    void pseudoInverseMeetsThePenroseConditionsForWideTallAndRankDeficientMatrices() {
        Random random = new Random(11);
        Matrix rankTwo = random(random, 5, 2).multiply(random(random, 2, 4));
        Matrix[] cases = {random(random, 3, 7), random(random, 7, 3), random(random, 4, 4), rankTwo,
            rankTwo.transpose(), new Matrix(new double[][] {{1, 0, 0}, {0, 0, 0}})};
        for (Matrix a : cases) {
            Matrix p = a.pseudoInverse();
            assertClose(a, a.multiply(p).multiply(a), 1e-10);
            assertClose(p, p.multiply(a).multiply(p), 1e-10);
            assertClose(a.multiply(p), a.multiply(p).transpose(), 1e-10);
            assertClose(p.multiply(a), p.multiply(a).transpose(), 1e-10);
        }
        double[] sigma = rankTwo.singularValues();
        assertEquals(4, sigma.length);
        assertTrue(sigma[1] > 1e-3 && sigma[2] < 1e-12, java.util.Arrays.toString(sigma));
    }

    @Test
    void pseudoInverseOfAnInvertibleMatrixIsItsInverse() {
        Matrix a = random(new Random(3), 5, 5);
        assertClose(a.inverse(), a.pseudoInverse(), 1e-9);
    }

    @Test
    void badInputIsRefused() {
        assertThrows(IllegalArgumentException.class, () -> new Matrix(0, 3));
        assertThrows(IllegalArgumentException.class, () -> new Matrix(new double[][] {{1, 2}, {3}}));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new Matrix(new double[][] {{1, Double.NaN}}));
        assertTrue(e.getMessage().contains("values[0][1]"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> Matrix.ofRowMajor(2, 2, 1, 2, 3));
        assertThrows(IndexOutOfBoundsException.class, () -> new Matrix(2, 2).get(2, 0));
        assertThrows(IllegalArgumentException.class, () -> new Matrix(2, 2).multiply(Double.POSITIVE_INFINITY));
    }
}
