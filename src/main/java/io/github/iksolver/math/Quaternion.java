package io.github.iksolver.math;

import java.util.Arrays;

/**
 * An immutable quaternion {@code w + xi + yj + zk}, stored as {@code float}s in the order
 * {@code (w, x, y, z)}.
 *
 * <p>Unit quaternions represent rotations. {@link #multiply(Quaternion) q.multiply(r)} is the
 * Hamilton product {@code q r}; as a rotation it applies {@code r} first, then {@code q}.
 */
public final class Quaternion {
    /** The identity rotation (1, 0, 0, 0). */
    public static final Quaternion IDENTITY = new Quaternion(1, 0, 0, 0);

    private final float w;
    private final float x;
    private final float y;
    private final float z;

    /**
     * Creates the quaternion {@code w + xi + yj + zk}.
     *
     * @param w the real part
     * @param x the i component
     * @param y the j component
     * @param z the k component
     * @throws IllegalArgumentException if a component is NaN or infinite
     */
    public Quaternion(float w, float x, float y, float z) {
        this.w = Arguments.finite("w", w);
        this.x = Arguments.finite("x", x);
        this.y = Arguments.finite("y", y);
        this.z = Arguments.finite("z", z);
    }

    /**
     * Creates the unit quaternion that rotates by {@code angleRadians} about {@code axis}, by the
     * right-hand rule.
     *
     * @param axis the rotation axis, of any non-zero length (it is normalised)
     * @param angleRadians the rotation angle in <b>radians</b>
     * @throws IllegalArgumentException if {@code axis} is null or zero, or the angle is not finite
     */
    public Quaternion(Vector3f axis, float angleRadians) {
        Arguments.notNull("axis", axis);
        Arguments.finite("angleRadians", angleRadians);
        double length = Math.sqrt(axis.lengthSquared());
        if (length == 0) {
            throw new IllegalArgumentException("axis must not be the zero vector, was " + axis);
        }
        double half = angleRadians / 2.0;
        double s = Math.sin(half) / length;
        this.w = (float) Math.cos(half);
        this.x = (float) (axis.getX() * s);
        this.y = (float) (axis.getY() * s);
        this.z = (float) (axis.getZ() * s);
    }

    /** @return the scalar part */
    public float getW() {
        return w;
    }

    /** @return the i component */
    public float getX() {
        return x;
    }

    /** @return the j component */
    public float getY() {
        return y;
    }

    /** @return the k component */
    public float getZ() {
        return z;
    }

    /** @return the norm {@code sqrt(w² + x² + y² + z²)} */
    public float norm() {
        return (float) Math.sqrt(normSquared());
    }

    private double normSquared() {
        return (double) w * w + (double) x * x + (double) y * y + (double) z * z;
    }

    /**
     * @return this quaternion scaled to unit norm
     * @throws IllegalStateException if this is the zero quaternion
     */
    public Quaternion normalize() {
        double norm = Math.sqrt(normSquared());
        if (norm == 0) {
            throw new IllegalStateException("cannot normalise the zero quaternion");
        }
        return new Quaternion((float) (w / norm), (float) (x / norm), (float) (y / norm), (float) (z / norm));
    }

    /** @return the conjugate {@code (w, -x, -y, -z)}: for a unit quaternion, the inverse rotation */
    public Quaternion conjugate() {
        return new Quaternion(w, -x, -y, -z);
    }

    /**
     * @param other the right-hand factor: the rotation applied first
     * @return the Hamilton product {@code this · other}: as rotations, {@code other} is applied first
     * @throws ArithmeticException if the product overflows the float range
     */
    public Quaternion multiply(Quaternion other) {
        Arguments.notNull("other", other);
        double pw = (double) w * other.w - (double) x * other.x - (double) y * other.y - (double) z * other.z;
        double px = (double) w * other.x + (double) x * other.w + (double) y * other.z - (double) z * other.y;
        double py = (double) w * other.y - (double) x * other.z + (double) y * other.w + (double) z * other.x;
        double pz = (double) w * other.z + (double) x * other.y - (double) y * other.x + (double) z * other.w;
        return new Quaternion(Arguments.toFloat("w", pw), Arguments.toFloat("x", px),
                Arguments.toFloat("y", py), Arguments.toFloat("z", pz));
    }

    /**
     * Rotates a vector by this quaternion, normalised first (so a non-unit quaternion still
     * rotates without scaling).
     *
     * @param vector the vector to rotate
     * @return the rotated vector
     * @throws IllegalStateException if this is the zero quaternion
     */
    public Vector3f rotate(Vector3f vector) {
        Arguments.notNull("vector", vector);
        double[] m = toRotationMatrix();
        double vx = vector.getX();
        double vy = vector.getY();
        double vz = vector.getZ();
        return Vector3f.of(m[0] * vx + m[1] * vy + m[2] * vz,
                m[3] * vx + m[4] * vy + m[5] * vz,
                m[6] * vx + m[7] * vy + m[8] * vz);
    }

    /**
     * The smallest angle of the rotation that takes this orientation to {@code other}, in radians,
     * in {@code [0, π]}; {@code q} and {@code -q} are the same orientation.
     *
     * @param other the other orientation
     * @return the angle, radians, in {@code [0, π]}
     * @throws IllegalStateException if either quaternion is zero
     */
    public double angleTo(Quaternion other) {
        Arguments.notNull("other", other);
        double norms = Math.sqrt(normSquared() * other.normSquared());
        if (norms == 0) {
            throw new IllegalStateException("the angle to or from a zero quaternion is undefined");
        }
        double dot = Math.abs((double) w * other.w + (double) x * other.x + (double) y * other.y
                + (double) z * other.z);
        return 2 * Math.acos(Math.min(1.0, dot / norms));
    }

    /**
     * @return the 3×3 rotation matrix of this quaternion after normalisation, row-major, for
     *     column vectors, in double precision
     * @throws IllegalStateException if this is the zero quaternion
     */
    public double[] toRotationMatrix() {
        if (normSquared() == 0) {
            throw new IllegalStateException("the zero quaternion is not a rotation");
        }
        // Widened first: float products would round to float before meeting the scale.
        return rotationMatrix(w, x, y, z);
    }

    /**
     * The rotation matrix of the quaternion {@code w + xi + yj + zk} of any non-zero length, in
     * double precision throughout: for robot poses given in doubles, which the float components of
     * a {@code Quaternion} would round.
     *
     * @param w the real part
     * @param x the i component
     * @param y the j component
     * @param z the k component
     * @return the 3×3 rotation matrix after normalisation, row-major, for column vectors
     * @throws IllegalArgumentException if a component is not finite, or all are zero
     */
    public static double[] rotationMatrix(double w, double x, double y, double z) {
        double n = w * w + x * x + y * y + z * z;
        if (!(n > 0) || !(n < Double.POSITIVE_INFINITY)) {
            throw new IllegalArgumentException("the quaternion must be finite and non-zero, was (" + w + ", " + x
                    + ", " + y + ", " + z + ")");
        }
        double s = 2 / n;
        double xx = x * x * s;
        double yy = y * y * s;
        double zz = z * z * s;
        double xy = x * y * s;
        double xz = x * z * s;
        double yz = y * z * s;
        double wx = w * x * s;
        double wy = w * y * s;
        double wz = w * z * s;
        return new double[] {
            1 - yy - zz, xy - wz, xz + wy,
            xy + wz, 1 - xx - zz, yz - wx,
            xz - wy, yz + wx, 1 - xx - yy,
        };
    }

    /**
     * The orientation of roll, pitch and yaw as URDF and ROS give them: a turn by {@code roll}
     * about x, then by {@code pitch} about y, then by {@code yaw} about z, all about the fixed
     * axes ({@code R = Rz(yaw) · Ry(pitch) · Rx(roll)}). Computed in double, rounded once.
     *
     * @param roll radians about x, applied first
     * @param pitch radians about y
     * @param yaw radians about z, applied last
     * @return the unit quaternion
     * @throws IllegalArgumentException if an angle is not finite
     */
    public static Quaternion fromRollPitchYaw(double roll, double pitch, double yaw) {
        Arguments.finite("roll", roll);
        Arguments.finite("pitch", pitch);
        Arguments.finite("yaw", yaw);
        double cr = Math.cos(roll / 2);
        double sr = Math.sin(roll / 2);
        double cp = Math.cos(pitch / 2);
        double sp = Math.sin(pitch / 2);
        double cy = Math.cos(yaw / 2);
        double sy = Math.sin(yaw / 2);
        return new Quaternion((float) (cr * cp * cy + sr * sp * sy), (float) (sr * cp * cy - cr * sp * sy),
                (float) (cr * sp * cy + sr * cp * sy), (float) (cr * cp * sy - sr * sp * cy));
    }

    /** How far from a rotation a matrix may be ({@code |RᵀR − I|} per element, and the determinant from 1). */
    private static final double ROTATION_SLACK = 1e-6;

    /**
     * The orientation of a rotation matrix, computed in double and rounded once.
     *
     * @param rotation a 3×3 rotation: orthonormal and of determinant +1, to within 1e-6
     * @return the unit quaternion, its real part not negative
     * @throws IllegalArgumentException if {@code rotation} is null, not 3×3, or not a rotation
     */
    public static Quaternion fromRotationMatrix(Matrix rotation) {
        Arguments.notNull("rotation", rotation);
        if (rotation.getRowCount() != 3 || rotation.getColumnCount() != 3) {
            throw new IllegalArgumentException("rotation must be 3×3, was " + rotation.getRowCount() + "×"
                    + rotation.getColumnCount());
        }
        double[] m = new double[9];
        for (int i = 0; i < 9; i++) {
            m[i] = rotation.get(i / 3, i % 3);
        }
        double[] q = componentsOf(m);
        return new Quaternion((float) q[0], (float) q[1], (float) q[2], (float) q[3]);
    }

    /**
     * The unit quaternion of a rotation matrix in double precision (Shepperd's method, stable at
     * every angle): for robot poses given as matrices, which float components would round.
     *
     * @param rotationRowMajor nine finite values, row by row: a rotation (orthonormal, determinant
     *     +1) to within 1e-6
     * @return {@code (w, x, y, z)}, of length 1, {@code w} not negative
     * @throws IllegalArgumentException if the array is null, not nine finite values, or not a rotation
     */
    public static double[] componentsOf(double[] rotationRowMajor) {
        Arguments.notNull("rotationRowMajor", rotationRowMajor);
        double[] m = rotationRowMajor;
        if (m.length != 9) {
            throw new IllegalArgumentException("rotationRowMajor must hold 9 values, had " + m.length);
        }
        for (int i = 0; i < 9; i++) {
            Arguments.finite("rotationRowMajor[" + i + "]", m[i]);
        }
        for (int a = 0; a < 3; a++) {
            for (int b = 0; b < 3; b++) {
                double dot = m[a] * m[b] + m[3 + a] * m[3 + b] + m[6 + a] * m[6 + b];
                if (!(Math.abs(dot - (a == b ? 1 : 0)) <= ROTATION_SLACK)) {
                    throw new IllegalArgumentException("rotationRowMajor must be orthonormal, was "
                            + Arrays.toString(m));
                }
            }
        }
        double determinant = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6])
                + m[2] * (m[3] * m[7] - m[4] * m[6]);
        if (!(Math.abs(determinant - 1) <= ROTATION_SLACK)) {
            throw new IllegalArgumentException("rotationRowMajor must have determinant +1 (not a reflection), was "
                    + determinant);
        }
        double[] q = new double[4];
        double trace = m[0] + m[4] + m[8];
        if (trace > 0) {
            double s = 2 * Math.sqrt(trace + 1);
            q[0] = s / 4;
            q[1] = (m[7] - m[5]) / s;
            q[2] = (m[2] - m[6]) / s;
            q[3] = (m[3] - m[1]) / s;
        } else if (m[0] > m[4] && m[0] > m[8]) {
            double s = 2 * Math.sqrt(1 + m[0] - m[4] - m[8]);
            q[0] = (m[7] - m[5]) / s;
            q[1] = s / 4;
            q[2] = (m[1] + m[3]) / s;
            q[3] = (m[2] + m[6]) / s;
        } else if (m[4] > m[8]) {
            double s = 2 * Math.sqrt(1 + m[4] - m[0] - m[8]);
            q[0] = (m[2] - m[6]) / s;
            q[1] = (m[1] + m[3]) / s;
            q[2] = s / 4;
            q[3] = (m[5] + m[7]) / s;
        } else {
            double s = 2 * Math.sqrt(1 + m[8] - m[0] - m[4]);
            q[0] = (m[3] - m[1]) / s;
            q[1] = (m[2] + m[6]) / s;
            q[2] = (m[5] + m[7]) / s;
            q[3] = s / 4;
        }
        double scale = (q[0] < 0 ? -1 : 1) / Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        for (int i = 0; i < 4; i++) {
            q[i] *= scale;
        }
        return q;
    }

    @Override
    public boolean equals(Object other) {
        return other instanceof Quaternion q
                && Float.compare(w, q.w) == 0 && Float.compare(x, q.x) == 0
                && Float.compare(y, q.y) == 0 && Float.compare(z, q.z) == 0;
    }

    @Override
    public int hashCode() {
        return 31 * (31 * (31 * Float.hashCode(w) + Float.hashCode(x)) + Float.hashCode(y)) + Float.hashCode(z);
    }

    @Override
    public String toString() {
        return "Quaternion(" + w + ", " + x + ", " + y + ", " + z + ")";
    }
}
