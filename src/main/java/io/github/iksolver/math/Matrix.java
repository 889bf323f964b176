package io.github.iksolver.math;

import java.util.Arrays;

/**
 * An immutable general {@code m × n} matrix of {@code double}s, as used for Jacobians.
 *
 * <p>Every operation checks shapes and returns a new matrix. Element {@code (i, j)} is row
 * {@code i}, column {@code j}, both 0-based.
 */
public final class Matrix {
    private final int rows;
    private final int columns;
    /** Row-major. */
    private final double[] values;

    private Matrix(int rows, int columns, double[] values) {
        this.rows = rows;
        this.columns = columns;
        this.values = values;
    }

    /**
     * Creates a {@code rows × columns} matrix of zeros.
     *
     * @param rows the number of rows, positive
     * @param columns the number of columns, positive
     * @throws IllegalArgumentException if a dimension is not positive
     */
    public Matrix(int rows, int columns) {
        this(positive("rows", rows), positive("columns", columns), new double[Math.multiplyExact(rows, columns)]);
    }

    /**
     * Creates a matrix from rows of values, copied.
     *
     * @param values {@code values[i][j]} is element {@code (i, j)}; every row has the same length
     * @throws IllegalArgumentException if {@code values} is null, empty, ragged, or holds a NaN or infinity
     */
    public Matrix(double[][] values) {
        this(rowCountOf(values), values[0].length, flatten(values));
    }

    /**
     * Creates a matrix from row-major values, copied.
     *
     * @param rows the number of rows, positive
     * @param columns the number of columns, positive
     * @param values {@code rows * columns} values, row by row
     * @return the matrix
     * @throws IllegalArgumentException if the length is not {@code rows * columns} or a value is not finite
     */
    public static Matrix ofRowMajor(int rows, int columns, double... values) {
        positive("rows", rows);
        positive("columns", columns);
        Arguments.notNull("values", values);
        if (values.length != (long) rows * columns) {
            throw new IllegalArgumentException("values must have rows * columns = " + (long) rows * columns
                    + " elements, had " + values.length);
        }
        for (int i = 0; i < values.length; i++) {
            Arguments.finite("values[" + i + "]", values[i]);
        }
        return new Matrix(rows, columns, values.clone());
    }

    /**
     * @param size the number of rows and columns, positive
     * @return the {@code size × size} identity matrix
     */
    public static Matrix identity(int size) {
        positive("size", size);
        double[] values = new double[size * size];
        for (int i = 0; i < size; i++) {
            values[i * size + i] = 1;
        }
        return new Matrix(size, size, values);
    }

    /** @return the number of rows */
    public int getRowCount() {
        return rows;
    }

    /** @return the number of columns */
    public int getColumnCount() {
        return columns;
    }

    /**
     * @param row the row, 0-based
     * @param column the column, 0-based
     * @return element {@code (row, column)}
     * @throws IndexOutOfBoundsException if either index is out of range
     */
    public double get(int row, int column) {
        if (row < 0 || row >= rows) {
            throw new IndexOutOfBoundsException("row must be in [0, " + rows + "), was " + row);
        }
        if (column < 0 || column >= columns) {
            throw new IndexOutOfBoundsException("column must be in [0, " + columns + "), was " + column);
        }
        return values[row * columns + column];
    }

    /** @return the rows as a new array of arrays */
    public double[][] toArray() {
        double[][] result = new double[rows][];
        for (int i = 0; i < rows; i++) {
            result[i] = Arrays.copyOfRange(values, i * columns, (i + 1) * columns);
        }
        return result;
    }

    /**
     * @param other the right-hand factor, with as many rows as this has columns
     * @return the product {@code this · other}
     * @throws IllegalArgumentException if {@code this.getColumnCount() != other.getRowCount()}
     */
    public Matrix multiply(Matrix other) {
        Arguments.notNull("other", other);
        if (columns != other.rows) {
            throw new IllegalArgumentException("cannot multiply a " + shape() + " matrix by a " + other.shape()
                    + " matrix: the inner dimensions differ");
        }
        double[] product = new double[rows * other.columns];
        for (int i = 0; i < rows; i++) {
            for (int k = 0; k < columns; k++) {
                double a = values[i * columns + k];
                if (a == 0) {
                    continue;
                }
                for (int j = 0; j < other.columns; j++) {
                    product[i * other.columns + j] += a * other.values[k * other.columns + j];
                }
            }
        }
        return checked(rows, other.columns, product, "product");
    }

    /**
     * @param factor a finite scale factor
     * @return every element multiplied by {@code factor}
     */
    public Matrix multiply(double factor) {
        Arguments.finite("factor", factor);
        double[] scaled = new double[values.length];
        for (int i = 0; i < values.length; i++) {
            scaled[i] = values[i] * factor;
        }
        return checked(rows, columns, scaled, "scaled matrix");
    }

    /**
     * @param other a matrix of the same dimensions
     * @return {@code this + other}, element by element
     */
    public Matrix add(Matrix other) {
        return combine(other, 1, "add");
    }

    /**
     * @param other a matrix of the same dimensions
     * @return {@code this - other}, element by element
     */
    public Matrix subtract(Matrix other) {
        return combine(other, -1, "subtract");
    }

    private Matrix combine(Matrix other, double sign, String operation) {
        Arguments.notNull("other", other);
        if (rows != other.rows || columns != other.columns) {
            throw new IllegalArgumentException("cannot " + operation + " a " + other.shape() + " matrix and a "
                    + shape() + " matrix: the shapes differ");
        }
        double[] sum = new double[values.length];
        for (int i = 0; i < values.length; i++) {
            sum[i] = values[i] + sign * other.values[i];
        }
        return checked(rows, columns, sum, "sum");
    }

    /** @return the transpose, {@code columns × rows} */
    public Matrix transpose() {
        return new Matrix(columns, rows, transpose(rows, columns, values));
    }

    /** Transposes a {@code rows × columns} row-major array into a new {@code columns × rows} one. */
    static double[] transpose(int rows, int columns, double[] values) {
        double[] transposed = new double[values.length];
        for (int i = 0; i < rows; i++) {
            for (int j = 0; j < columns; j++) {
                transposed[j * rows + i] = values[i * columns + j];
            }
        }
        return transposed;
    }

    /**
     * The inverse, by LU decomposition with partial pivoting.
     *
     * @return the inverse
     * @throws IllegalStateException if the matrix is not square
     * @throws ArithmeticException if the matrix is singular to working precision (a pivot is
     *     smaller than {@code n · ε} times the largest element)
     */
    public Matrix inverse() {
        if (rows != columns) {
            throw new IllegalStateException("only a square matrix has an inverse; this one is " + shape());
        }
        return LuDecomposition.of(rows, values).inverse();
    }

    /**
     * The Moore-Penrose pseudoinverse {@code A⁺}, from a singular value decomposition: correct for
     * wide, tall, square and rank-deficient matrices. Singular values below
     * {@code max(m, n) · ε · σ_max} count as zero.
     *
     * @return the {@code columns × rows} pseudoinverse
     */
    public Matrix pseudoInverse() {
        return new Matrix(columns, rows, SingularValueDecomposition.pseudoInverse(rows, columns, values));
    }

    /** @return the singular values, largest first; there are {@code min(rows, columns)} of them */
    public double[] singularValues() {
        return SingularValueDecomposition.singularValues(rows, columns, values);
    }

    private String shape() {
        return rows + "×" + columns;
    }

    private static Matrix checked(int rows, int columns, double[] values, String what) {
        for (double value : values) {
            if (!Double.isFinite(value)) {
                throw new ArithmeticException("the " + what + " overflows the double range");
            }
        }
        return new Matrix(rows, columns, values);
    }

    private static int positive(String name, int value) {
        if (value <= 0) {
            throw new IllegalArgumentException(name + " must be positive, was " + value);
        }
        return value;
    }

    private static int rowCountOf(double[][] values) {
        Arguments.notNull("values", values);
        if (values.length == 0) {
            throw new IllegalArgumentException("values must have at least one row, had 0");
        }
        return values.length;
    }

    private static double[] flatten(double[][] values) {
        Arguments.notNull("values[0]", values[0]);
        int columns = positive("values[0].length", values[0].length);
        double[] flat = new double[values.length * columns];
        for (int i = 0; i < values.length; i++) {
            Arguments.notNull("values[" + i + "]", values[i]);
            if (values[i].length != columns) {
                throw new IllegalArgumentException("values must be rectangular: row 0 has " + columns
                        + " elements, row " + i + " has " + values[i].length);
            }
            for (int j = 0; j < columns; j++) {
                flat[i * columns + j] = Arguments.finite("values[" + i + "][" + j + "]", values[i][j]);
            }
        }
        return flat;
    }

    @Override
    public boolean equals(Object other) {
        return other instanceof Matrix m && rows == m.rows && columns == m.columns && Arrays.equals(values, m.values);
    }

    @Override
    public int hashCode() {
        return 31 * (31 * rows + columns) + Arrays.hashCode(values);
    }

    @Override
    public String toString() {
        StringBuilder text = new StringBuilder("Matrix ").append(shape()).append(" [");
        for (int i = 0; i < rows; i++) {
            text.append(i == 0 ? "[" : ", [");
            for (int j = 0; j < columns; j++) {
                text.append(j == 0 ? "" : ", ").append(values[i * columns + j]);
            }
            text.append(']');
        }
        return text.append(']').toString();
    }
}
