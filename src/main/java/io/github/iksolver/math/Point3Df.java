package io.github.iksolver.math;

/**
 * An immutable point in 3D space with {@code float} coordinates.
 *
 * <p>A point differs from a {@link Vector3f} in what it means: a point has a position, a vector a
 * direction and length. A point plus a vector is a point; a point minus a point is a vector.
 */
public final class Point3Df {
    /** The origin (0, 0, 0). */
    public static final Point3Df ORIGIN = new Point3Df(0, 0, 0);

    private final float x;
    private final float y;
    private final float z;

    /**
     * Creates a point.
     *
     * @param x the x coordinate
     * @param y the y coordinate
     * @param z the z coordinate
     * @throws IllegalArgumentException if a coordinate is NaN or infinite
     */
    public Point3Df(float x, float y, float z) {
        this.x = Arguments.finite("x", x);
        this.y = Arguments.finite("y", y);
        this.z = Arguments.finite("z", z);
    }

    /**
     * Creates a point from double coordinates, rounded to float.
     *
     * @param x the x coordinate
     * @param y the y coordinate
     * @param z the z coordinate
     * @return the point
     * @throws IllegalArgumentException if a coordinate is NaN or infinite
     * @throws ArithmeticException if a coordinate is finite but beyond the float range
     */
    public static Point3Df of(double x, double y, double z) {
        Arguments.finite("x", x);
        Arguments.finite("y", y);
        Arguments.finite("z", z);
        return new Point3Df(Arguments.toFloat("x", x), Arguments.toFloat("y", y), Arguments.toFloat("z", z));
    }

    /** @return the x coordinate */
    public float getX() {
        return x;
    }

    /** @return the y coordinate */
    public float getY() {
        return y;
    }

    /** @return the z coordinate */
    public float getZ() {
        return z;
    }

    /**
     * @param offset the displacement
     * @return this point moved by {@code offset}
     */
    public Point3Df add(Vector3f offset) {
        Arguments.notNull("offset", offset);
        return of((double) x + offset.getX(), (double) y + offset.getY(), (double) z + offset.getZ());
    }

    /**
     * @param origin the point the vector starts at
     * @return the vector from {@code origin} to this point, {@code this - origin}
     */
    public Vector3f subtract(Point3Df origin) {
        Arguments.notNull("origin", origin);
        return Vector3f.of((double) x - origin.x, (double) y - origin.y, (double) z - origin.z);
    }

    /**
     * @param other the other point
     * @return the Euclidean distance to {@code other}, computed in double precision
     */
    public double distance(Point3Df other) {
        Arguments.notNull("other", other);
        double dx = (double) x - other.x;
        double dy = (double) y - other.y;
        double dz = (double) z - other.z;
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    @Override
    public boolean equals(Object other) {
        return other instanceof Point3Df p
                && Float.compare(x, p.x) == 0 && Float.compare(y, p.y) == 0 && Float.compare(z, p.z) == 0;
    }

    @Override
    public int hashCode() {
        return 31 * (31 * Float.hashCode(x) + Float.hashCode(y)) + Float.hashCode(z);
    }

    @Override
    public String toString() {
        return "Point3Df(" + x + ", " + y + ", " + z + ")";
    }
}
