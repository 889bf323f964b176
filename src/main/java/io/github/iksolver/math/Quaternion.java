package io.github.iksolver.math;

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
        double n = normSquared();
        if (n == 0) {
            throw new IllegalStateException("the zero quaternion is not a rotation");
        }
        double s = 2 / n;
        // Widen first: float products would round to float before meeting s.
        double qw = w;
        double qx = x;
        double qy = y;
        double qz = z;
        double xx = qx * qx * s;
        double yy = qy * qy * s;
        double zz = qz * qz * s;
        double xy = qx * qy * s;
        double xz = qx * qz * s;
        double yz = qy * qz * s;
        double wx = qw * qx * s;
        double wy = qw * qy * s;
        double wz = qw * qz * s;
        return new double[] {
            1 - yy - zz, xy - wz, xz + wy,
            xy + wz, 1 - xx - zz, yz - wx,
            xz - wy, yz + wx, 1 - xx - yy,
        };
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
