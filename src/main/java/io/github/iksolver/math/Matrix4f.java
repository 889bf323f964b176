package io.github.iksolver.math;

/**
 * An immutable 4×4 matrix of {@code float}s for 3D graphics, acting on homogeneous column vectors.
 *
 * <p>Element {@code (row, column)} is 0-based. In {@code a.multiply(b)} the matrix {@code b} is
 * applied first. The projection factories follow OpenGL's conventions: the camera looks down its
 * −Z axis and the view volume maps to the cube {@code [-1, 1]³} of normalised device coordinates.
 */
public final class Matrix4f {
    private static final Matrix4f IDENTITY = new Matrix4f(new float[] {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1},
            true);

    /** Row-major. */
    private final float[] values;

    private Matrix4f(float[] values, boolean trusted) {
        this.values = values;
    }

    /**
     * Creates a matrix from 16 row-major values, copied.
     *
     * @param rowMajor the 16 values, row by row
     * @throws IllegalArgumentException if there are not 16 values or one is not finite
     */
    public Matrix4f(float... rowMajor) {
        Arguments.notNull("rowMajor", rowMajor);
        if (rowMajor.length != 16) {
            throw new IllegalArgumentException("rowMajor must have 16 values, had " + rowMajor.length);
        }
        for (int i = 0; i < 16; i++) {
            Arguments.finite("rowMajor[" + i + "]", rowMajor[i]);
        }
        this.values = rowMajor.clone();
    }

    private static Matrix4f checked(double[] values, String what) {
        float[] narrowed = new float[16];
        for (int i = 0; i < 16; i++) {
            narrowed[i] = Arguments.toFloat(what, values[i]);
        }
        return new Matrix4f(narrowed, true);
    }

    /** @return the identity matrix */
    public static Matrix4f identity() {
        return IDENTITY;
    }

    /**
     * @param offset the translation
     * @return the matrix that moves points by {@code offset}
     */
    public static Matrix4f translation(Vector3f offset) {
        Arguments.notNull("offset", offset);
        return new Matrix4f(new float[] {
            1, 0, 0, offset.getX(),
            0, 1, 0, offset.getY(),
            0, 0, 1, offset.getZ(),
            0, 0, 0, 1}, true);
    }

    /**
     * @param x the factor along X
     * @param y the factor along Y
     * @param z the factor along Z
     * @return the matrix that scales by the given factors along X, Y and Z
     * @throws IllegalArgumentException if a factor is not finite
     */
    public static Matrix4f scaling(float x, float y, float z) {
        return new Matrix4f(
                Arguments.finite("x", x), 0, 0, 0,
                0, Arguments.finite("y", y), 0, 0,
                0, 0, Arguments.finite("z", z), 0,
                0, 0, 0, 1);
    }

    /**
     * @param rotation the rotation
     * @return the rotation of {@code rotation}, normalised first
     * @throws IllegalStateException if {@code rotation} is the zero quaternion
     */
    public static Matrix4f rotation(Quaternion rotation) {
        Arguments.notNull("rotation", rotation);
        double[] r = rotation.toRotationMatrix();
        return new Matrix4f(new float[] {
            (float) r[0], (float) r[1], (float) r[2], 0,
            (float) r[3], (float) r[4], (float) r[5], 0,
            (float) r[6], (float) r[7], (float) r[8], 0,
            0, 0, 0, 1}, true);
    }

    /**
     * A perspective projection, as OpenGL's {@code gluPerspective}.
     *
     * @param fieldOfView the vertical field of view in <b>radians</b>, in (0, π)
     * @param aspect width over height, positive
     * @param near the distance to the near plane, positive
     * @param far the distance to the far plane, greater than {@code near}
     * @return the projection matrix
     * @throws IllegalArgumentException if a parameter is out of its range
     */
    public static Matrix4f perspective(float fieldOfView, float aspect, float near, float far) {
        if (!(fieldOfView > 0 && fieldOfView < Math.PI)) {
            throw new IllegalArgumentException("fieldOfView must be in (0, π) radians, was " + fieldOfView);
        }
        if (!(aspect > 0) || !Float.isFinite(aspect)) {
            throw new IllegalArgumentException("aspect must be positive and finite, was " + aspect);
        }
        checkDepthRange(near, far);
        double top = near * Math.tan(fieldOfView / 2.0);
        double right = aspect * top;
        return frustum(-right, right, -top, top, near, far);
    }

    /**
     * A perspective projection of the view volume whose near-plane rectangle is
     * {@code [left, right] × [bottom, top]}, as OpenGL's {@code glFrustum}.
     *
     * @param left the near plane's left edge
     * @param right the near plane's right edge, greater than {@code left}
     * @param bottom the near plane's bottom edge
     * @param top the near plane's top edge, greater than {@code bottom}
     * @param near the distance to the near plane, positive
     * @param far the distance to the far plane, greater than {@code near}
     * @return the projection matrix
     * @throws IllegalArgumentException if {@code left == right}, {@code bottom == top}, a value is
     *     not finite, {@code near} is not positive or {@code far} is not greater than {@code near}
     */
    public static Matrix4f frustum(float left, float right, float bottom, float top, float near, float far) {
        checkRectangle(left, right, bottom, top);
        checkDepthRange(near, far);
        return frustum((double) left, right, bottom, top, near, far);
    }

    private static Matrix4f frustum(double left, double right, double bottom, double top, double near, double far) {
        return checked(new double[] {
            2 * near / (right - left), 0, (right + left) / (right - left), 0,
            0, 2 * near / (top - bottom), (top + bottom) / (top - bottom), 0,
            0, 0, -(far + near) / (far - near), -2 * far * near / (far - near),
            0, 0, -1, 0}, "frustum");
    }

    /**
     * An orthographic projection, as OpenGL's {@code glOrtho}.
     *
     * @param left the left clipping plane
     * @param right the right clipping plane, other than {@code left}
     * @param bottom the bottom clipping plane
     * @param top the top clipping plane, other than {@code bottom}
     * @param near the near clipping plane's distance (negative: behind the viewer)
     * @param far the far clipping plane's distance, other than {@code near}
     * @return the projection matrix
     * @throws IllegalArgumentException if an extent is empty or a value is not finite
     */
    public static Matrix4f orthographic(float left, float right, float bottom, float top, float near, float far) {
        checkRectangle(left, right, bottom, top);
        Arguments.finite("near", near);
        Arguments.finite("far", far);
        if (near == far) {
            throw new IllegalArgumentException("near and far must differ, both were " + near);
        }
        double l = left;
        double r = right;
        double b = bottom;
        double t = top;
        double n = near;
        double f = far;
        return checked(new double[] {
            2 / (r - l), 0, 0, -(r + l) / (r - l),
            0, 2 / (t - b), 0, -(t + b) / (t - b),
            0, 0, -2 / (f - n), -(f + n) / (f - n),
            0, 0, 0, 1}, "orthographic projection");
    }

    /**
     * The view matrix of an eye at {@code eye} looking at {@code target} with {@code up} pointing
     * up, as {@code gluLookAt}: it maps world coordinates to eye coordinates.
     *
     * @param eye where the eye is, world frame
     * @param target the point it looks at, other than {@code eye}
     * @param up the direction that appears up, not along the line of sight
     * @return the view matrix
     * @throws IllegalArgumentException if {@code eye == target} or {@code up} is parallel to the view direction
     */
    public static Matrix4f lookAt(Point3Df eye, Point3Df target, Vector3f up) {
        Arguments.notNull("eye", eye);
        Arguments.notNull("target", target);
        Arguments.notNull("up", up);
        double fx = (double) target.getX() - eye.getX();
        double fy = (double) target.getY() - eye.getY();
        double fz = (double) target.getZ() - eye.getZ();
        double forwardLength = Math.sqrt(fx * fx + fy * fy + fz * fz);
        if (forwardLength == 0) {
            throw new IllegalArgumentException("eye and target must differ, both were " + eye);
        }
        fx /= forwardLength;
        fy /= forwardLength;
        fz /= forwardLength;
        double sx = fy * up.getZ() - fz * up.getY();
        double sy = fz * up.getX() - fx * up.getZ();
        double sz = fx * up.getY() - fy * up.getX();
        double sideLength = Math.sqrt(sx * sx + sy * sy + sz * sz);
        if (!(sideLength > 1e-12 * Math.sqrt(up.lengthSquared()))) {
            throw new IllegalArgumentException("up must not be parallel to the view direction, was " + up);
        }
        sx /= sideLength;
        sy /= sideLength;
        sz /= sideLength;
        double ux = sy * fz - sz * fy;
        double uy = sz * fx - sx * fz;
        double uz = sx * fy - sy * fx;
        double ex = eye.getX();
        double ey = eye.getY();
        double ez = eye.getZ();
        return checked(new double[] {
            sx, sy, sz, -(sx * ex + sy * ey + sz * ez),
            ux, uy, uz, -(ux * ex + uy * ey + uz * ez),
            -fx, -fy, -fz, fx * ex + fy * ey + fz * ez,
            0, 0, 0, 1}, "view matrix");
    }

    private static void checkRectangle(float left, float right, float bottom, float top) {
        Arguments.finite("left", left);
        Arguments.finite("right", right);
        Arguments.finite("bottom", bottom);
        Arguments.finite("top", top);
        if (left == right) {
            throw new IllegalArgumentException("left and right must differ, both were " + left);
        }
        if (bottom == top) {
            throw new IllegalArgumentException("bottom and top must differ, both were " + bottom);
        }
    }

    private static void checkDepthRange(float near, float far) {
        if (!(near > 0) || !Float.isFinite(near)) {
            throw new IllegalArgumentException("near must be positive and finite, was " + near);
        }
        if (!(far > near) || !Float.isFinite(far)) {
            throw new IllegalArgumentException("far must be finite and greater than near (" + near + "), was " + far);
        }
    }

    /**
     * @param row the row, 0 to 3
     * @param column the column, 0 to 3
     * @return element {@code (row, column)}
     * @throws IndexOutOfBoundsException if an index is outside {@code [0, 4)}
     */
    public float get(int row, int column) {
        if (row < 0 || row > 3) {
            throw new IndexOutOfBoundsException("row must be in [0, 4), was " + row);
        }
        if (column < 0 || column > 3) {
            throw new IndexOutOfBoundsException("column must be in [0, 4), was " + column);
        }
        return values[row * 4 + column];
    }

    /** @return the 16 elements in row-major order, a copy */
    public float[] toRowMajorArray() {
        return values.clone();
    }

    /** @return the 16 elements in column-major order (as OpenGL expects), a copy */
    public float[] toColumnMajorArray() {
        float[] columnMajor = new float[16];
        for (int i = 0; i < 4; i++) {
            for (int j = 0; j < 4; j++) {
                columnMajor[j * 4 + i] = values[i * 4 + j];
            }
        }
        return columnMajor;
    }

    /**
     * @param other the matrix applied first
     * @return {@code this · other}: {@code other} is applied first
     */
    public Matrix4f multiply(Matrix4f other) {
        Arguments.notNull("other", other);
        double[] product = new double[16];
        for (int i = 0; i < 4; i++) {
            for (int j = 0; j < 4; j++) {
                double sum = 0;
                for (int k = 0; k < 4; k++) {
                    sum += (double) values[i * 4 + k] * other.values[k * 4 + j];
                }
                product[i * 4 + j] = sum;
            }
        }
        return checked(product, "product");
    }

    /** @return the transpose */
    public Matrix4f transpose() {
        float[] transposed = new float[16];
        for (int i = 0; i < 4; i++) {
            for (int j = 0; j < 4; j++) {
                transposed[j * 4 + i] = values[i * 4 + j];
            }
        }
        return new Matrix4f(transposed, true);
    }

    /**
     * @return the inverse
     * @throws ArithmeticException if this matrix is singular
     */
    public Matrix4f inverse() {
        double[] wide = new double[16];
        for (int i = 0; i < 16; i++) {
            wide[i] = values[i];
        }
        Matrix inverse = LuDecomposition.of(4, wide).inverse();
        double[] flat = new double[16];
        for (int i = 0; i < 4; i++) {
            for (int j = 0; j < 4; j++) {
                flat[i * 4 + j] = inverse.get(i, j);
            }
        }
        return checked(flat, "inverse");
    }

    /**
     * Transforms a point {@code (x, y, z, 1)} and divides by the resulting {@code w}.
     *
     * @param point the point
     * @return the transformed point
     * @throws ArithmeticException if the resulting {@code w} is zero (the point maps to infinity)
     */
    public Point3Df transformPoint(Point3Df point) {
        Arguments.notNull("point", point);
        double x = point.getX();
        double y = point.getY();
        double z = point.getZ();
        double w = values[12] * x + values[13] * y + values[14] * z + values[15];
        if (w == 0) {
            throw new ArithmeticException("the point " + point + " maps to infinity (w = 0)");
        }
        return Point3Df.of(
                (values[0] * x + values[1] * y + values[2] * z + values[3]) / w,
                (values[4] * x + values[5] * y + values[6] * z + values[7]) / w,
                (values[8] * x + values[9] * y + values[10] * z + values[11]) / w);
    }

    /**
     * Transforms a direction {@code (x, y, z, 0)}: translation does not apply.
     *
     * @param vector the direction
     * @return the transformed direction
     */
    public Vector3f transformVector(Vector3f vector) {
        Arguments.notNull("vector", vector);
        double x = vector.getX();
        double y = vector.getY();
        double z = vector.getZ();
        return Vector3f.of(values[0] * x + values[1] * y + values[2] * z,
                values[4] * x + values[5] * y + values[6] * z,
                values[8] * x + values[9] * y + values[10] * z);
    }

    @Override
    public boolean equals(Object other) {
        return other instanceof Matrix4f m && java.util.Arrays.equals(values, m.values);
    }

    @Override
    public int hashCode() {
        return java.util.Arrays.hashCode(values);
    }

    @Override
    public String toString() {
        StringBuilder text = new StringBuilder("Matrix4f[");
        for (int i = 0; i < 4; i++) {
            text.append(i == 0 ? "[" : ", [");
            for (int j = 0; j < 4; j++) {
                text.append(j == 0 ? "" : ", ").append(values[i * 4 + j]);
            }
            text.append(']');
        }
        return text.append(']').toString();
    }
}
