package io.github.iksolver.math;

/**
 * An immutable 3D direction or displacement with {@code float} components.
 *
 * <p>Operations return new vectors. Every component is finite: constructing a vector from a NaN
 * or an infinity throws, and an operation whose result overflows the {@code float} range throws
 * {@link ArithmeticException}.
 */
public final class Vector3f {
    /** The zero vector. */
    public static final Vector3f ZERO = new Vector3f(0, 0, 0);
    /** The unit vector along +X. */
    public static final Vector3f UNIT_X = new Vector3f(1, 0, 0);
    /** The unit vector along +Y. */
    public static final Vector3f UNIT_Y = new Vector3f(0, 1, 0);
    /** The unit vector along +Z. */
    public static final Vector3f UNIT_Z = new Vector3f(0, 0, 1);

    private final float x;
    private final float y;
    private final float z;

    /**
     * Creates a vector.
     *
     * @param x the x component
     * @param y the y component
     * @param z the z component
     * @throws IllegalArgumentException if a component is NaN or infinite
     */
    public Vector3f(float x, float y, float z) {
        this.x = Arguments.finite("x", x);
        this.y = Arguments.finite("y", y);
        this.z = Arguments.finite("z", z);
    }

    /**
     * Creates a vector from double components, rounded to float.
     *
     * @param x the x component
     * @param y the y component
     * @param z the z component
     * @return the vector
     * @throws IllegalArgumentException if a component is NaN or infinite
     * @throws ArithmeticException if a component is finite but beyond the float range
     */
    public static Vector3f of(double x, double y, double z) {
        Arguments.finite("x", x);
        Arguments.finite("y", y);
        Arguments.finite("z", z);
        return new Vector3f(Arguments.toFloat("x", x), Arguments.toFloat("y", y), Arguments.toFloat("z", z));
    }

    /** @return the x component */
    public float getX() {
        return x;
    }

    /** @return the y component */
    public float getY() {
        return y;
    }

    /** @return the z component */
    public float getZ() {
        return z;
    }

    /** @return the Euclidean length, computed in double precision */
    public float length() {
        return (float) Math.sqrt(lengthSquared());
    }

    /** @return the squared Euclidean length, in double precision (it cannot overflow) */
    public double lengthSquared() {
        return (double) x * x + (double) y * y + (double) z * z;
    }

    /**
     * @return this vector scaled to unit length
     * @throws IllegalStateException if this vector has zero length and so no direction
     */
    public Vector3f normalize() {
        double length = Math.sqrt(lengthSquared());
        if (length == 0) {
            throw new IllegalStateException("cannot normalise the zero vector");
        }
        return of(x / length, y / length, z / length);
    }

    /**
     * @param other the vector to add
     * @return {@code this + other}
     */
    public Vector3f add(Vector3f other) {
        Arguments.notNull("other", other);
        return of((double) x + other.x, (double) y + other.y, (double) z + other.z);
    }

    /**
     * @param other the vector to subtract
     * @return {@code this - other}
     */
    public Vector3f subtract(Vector3f other) {
        Arguments.notNull("other", other);
        return of((double) x - other.x, (double) y - other.y, (double) z - other.z);
    }

    /**
     * @param factor a finite scale factor
     * @return {@code factor * this}
     */
    public Vector3f scale(float factor) {
        Arguments.finite("factor", factor);
        return of((double) x * factor, (double) y * factor, (double) z * factor);
    }

    /** @return {@code -this} */
    public Vector3f negate() {
        return new Vector3f(-x, -y, -z);
    }

    /**
     * @param other the other vector
     * @return the dot product {@code this · other}
     */
    public float dot(Vector3f other) {
        Arguments.notNull("other", other);
        return Arguments.toFloat("dot product", (double) x * other.x + (double) y * other.y + (double) z * other.z);
    }

    /**
     * @param other the right-hand factor
     * @return the right-handed cross product {@code this × other}
     */
    public Vector3f cross(Vector3f other) {
        Arguments.notNull("other", other);
        return of((double) y * other.z - (double) z * other.y,
                (double) z * other.x - (double) x * other.z,
                (double) x * other.y - (double) y * other.x);
    }

    @Override
    public boolean equals(Object other) {
        return other instanceof Vector3f v
                && Float.compare(x, v.x) == 0 && Float.compare(y, v.y) == 0 && Float.compare(z, v.z) == 0;
    }

    @Override
    public int hashCode() {
        return 31 * (31 * Float.hashCode(x) + Float.hashCode(y)) + Float.hashCode(z);
    }

    @Override
    public String toString() {
        return "Vector3f(" + x + ", " + y + ", " + z + ")";
    }
}
