package io.github.iksolver.viewer;

import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;

/**
 * A {@link Camera}'s eye and target and how a user moves them: orbit about the target within
 * elevation limits, zoom toward it, move across the horizontal plane. In the camera's own frame
 * (+Y up; the camera turns it into the world by its up axis), apart from the projection, which
 * the camera keeps.
 */
final class OrbitController {
    private static final double MAX_ELEVATION = Math.toRadians(89);

    private Point3Df eye = Point3Df.ORIGIN;
    private Point3Df target = new Point3Df(0, 0, -1);
    private double minimumElevation = -MAX_ELEVATION;
    private double maximumElevation = MAX_ELEVATION;

    Point3Df eye() {
        return eye;
    }

    Point3Df target() {
        return target;
    }

    /**
     * Places the eye at {@code eye} looking at {@code target}; refuses a view the camera cannot make, changing nothing.
     */
    void lookAt(Point3Df eye, Point3Df target) {
        Matrix4f.lookAt(eye, target, Vector3f.UNIT_Y);
        this.eye = eye;
        this.target = target;
    }

    /** {@link Camera#orbit}. */
    void orbit(double yaw, double pitch) {
        double dx = (double) eye.getX() - target.getX();
        double dy = (double) eye.getY() - target.getY();
        double dz = (double) eye.getZ() - target.getZ();
        double distance = Math.sqrt(dx * dx + dy * dy + dz * dz);
        double azimuth = Math.atan2(dx, dz) + yaw;
        double elevation = Math.max(minimumElevation, Math.min(maximumElevation,
                Math.atan2(dy, Math.sqrt(dx * dx + dz * dz)) + pitch));
        place(azimuth, elevation, distance);
    }

    private void place(double azimuth, double elevation, double distance) {
        double horizontal = distance * Math.cos(elevation);
        lookAt(Point3Df.of(target.getX() + horizontal * Math.sin(azimuth),
                target.getY() + distance * Math.sin(elevation),
                target.getZ() + horizontal * Math.cos(azimuth)), target);
    }

    /** {@link Camera#setElevationLimits}. */
    void setElevationLimits(double minimum, double maximum) {
        if (!(minimum >= -MAX_ELEVATION && maximum <= MAX_ELEVATION && minimum <= maximum)) {
            throw new IllegalArgumentException("elevation limits must lie within ±89° with minimum <= maximum, were "
                    + minimum + " and " + maximum + " rad");
        }
        minimumElevation = minimum;
        maximumElevation = maximum;
    }

    /** {@link Camera#zoom}, the distance kept within {@code [limitNear, limitFar]}. */
    void zoom(double factor, double limitNear, double limitFar) {
        double dx = (double) eye.getX() - target.getX();
        double dy = (double) eye.getY() - target.getY();
        double dz = (double) eye.getZ() - target.getZ();
        double distance = Math.sqrt(dx * dx + dy * dy + dz * dz);
        double scale = Math.max(limitNear, Math.min(limitFar, distance * factor)) / distance;
        lookAt(Point3Df.of(target.getX() + dx * scale, target.getY() + dy * scale, target.getZ() + dz * scale),
                target);
    }

    /** {@link Camera#move}. */
    void move(double forward, double sideways) {
        double fx = (double) target.getX() - eye.getX();
        double fz = (double) target.getZ() - eye.getZ();
        double length = Math.sqrt(fx * fx + fz * fz);
        if (length == 0) {
            return;
        }
        fx /= length;
        fz /= length;
        // Right of the view direction, in the camera's own frame (+Y up): (-fz, 0, fx).
        double mx = forward * fx - sideways * fz;
        double mz = forward * fz + sideways * fx;
        lookAt(Point3Df.of(eye.getX() + mx, eye.getY(), eye.getZ() + mz),
                Point3Df.of(target.getX() + mx, target.getY(), target.getZ() + mz));
    }
}
