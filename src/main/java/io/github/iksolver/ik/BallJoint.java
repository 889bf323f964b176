package io.github.iksolver.ik;

/**
 * The limits of a ball joint, a joint that turns about any axis, as a shoulder or a hip does:
 * the bone may swing away from its rest direction (its parent's +X) within a cone, circular or
 * elliptical, and twist about its own axis within a range. Degrees, as everywhere in the
 * manual's face. Immutable.
 *
 * <p>The cone is elliptical in the angles of swing: the bone tilts toward ±Y (its parent's) by at
 * most {@link #getSwingY()}, toward ±Z by at most {@link #getSwingZ()}, and in between by the
 * ellipse through both. A rotation outside the limits is brought onto the nearest allowed one.
 */
public final class BallJoint {
    private static final BallJoint UNLIMITED = new BallJoint(180, 180, -180, 180);

    private final double swingY;
    private final double swingZ;
    private final double twistMin;
    private final double twistMax;

    private BallJoint(double swingY, double swingZ, double twistMin, double twistMax) {
        this.swingY = swingY;
        this.swingZ = swingZ;
        this.twistMin = twistMin;
        this.twistMax = twistMax;
    }

    /** @return a ball joint free to turn any way (swing up to 180°, any twist) */
    public static BallJoint unlimited() {
        return UNLIMITED;
    }

    /**
     * @param swingDegrees the cone's half-angle, in (0, 180]
     * @return a circular cone, any twist
     * @throws IllegalArgumentException if the angle is out of range or not finite
     */
    public static BallJoint cone(double swingDegrees) {
        return ellipse(swingDegrees, swingDegrees);
    }

    /**
     * @param swingYDegrees the most the bone tilts toward ±Y, in (0, 180]
     * @param swingZDegrees the most it tilts toward ±Z, in (0, 180]
     * @return an elliptical cone, any twist
     * @throws IllegalArgumentException if an angle is out of range or not finite
     */
    public static BallJoint ellipse(double swingYDegrees, double swingZDegrees) {
        swing("swingYDegrees", swingYDegrees);
        swing("swingZDegrees", swingZDegrees);
        return new BallJoint(swingYDegrees, swingZDegrees, -180, 180);
    }

    private static void swing(String name, double degrees) {
        if (!(degrees > 0 && degrees <= 180)) {
            throw new IllegalArgumentException(name + " must lie in (0, 180] degrees, was " + degrees);
        }
    }

    /**
     * @param minDegrees the least twist about the bone's own axis, in [-180, 180]
     * @param maxDegrees the most, in [minDegrees, 180]
     * @return these swing limits with this twist range
     * @throws IllegalArgumentException if the range is empty, out of [-180, 180], or not finite
     */
    public BallJoint withTwist(double minDegrees, double maxDegrees) {
        if (!(minDegrees >= -180 && maxDegrees <= 180 && minDegrees <= maxDegrees)) {
            throw new IllegalArgumentException("twist must lie within [-180, 180] degrees with min <= max, was ["
                    + minDegrees + ", " + maxDegrees + "]");
        }
        return new BallJoint(swingY, swingZ, minDegrees, maxDegrees);
    }

    /** @return the most the bone tilts toward ±Y, degrees */
    public double getSwingY() {
        return swingY;
    }

    /** @return the most the bone tilts toward ±Z, degrees */
    public double getSwingZ() {
        return swingZ;
    }

    /** @return the least twist, degrees */
    public double getTwistMin() {
        return twistMin;
    }

    /** @return the most twist, degrees */
    public double getTwistMax() {
        return twistMax;
    }

    @Override
    public boolean equals(Object other) {
        return other instanceof BallJoint b && b.swingY == swingY && b.swingZ == swingZ && b.twistMin == twistMin
                && b.twistMax == twistMax;
    }

    @Override
    public int hashCode() {
        return java.util.Objects.hash(swingY, swingZ, twistMin, twistMax);
    }

    @Override
    public String toString() {
        return "BallJoint[swing " + swingY + "° toward Y, " + swingZ + "° toward Z, twist " + twistMin + "° to "
                + twistMax + "°]";
    }
}
