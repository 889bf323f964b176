package io.github.iksolver.viewer;

import io.github.iksolver.math.Point3Df;

/**
 * A half-line in world coordinates: the points {@code origin + t · direction} for {@code t >= 0}.
 *
 * @param originX the origin's x
 * @param originY the origin's y
 * @param originZ the origin's z
 * @param directionX the unit direction's x
 * @param directionY the unit direction's y
 * @param directionZ the unit direction's z
 */
public record Ray(double originX, double originY, double originZ, double directionX, double directionY,
                  double directionZ) {
    /**
     * @return where this ray meets the x-z plane (y = 0), or null if it runs parallel to the plane or away from it
     */
    public Point3Df intersectGround() {
        return intersectLevel(0);
    }

    /**
     * @param height the plane's y
     * @return where this ray meets the horizontal plane {@code y = height}, or null if it runs
     *     parallel to the plane or away from it
     */
    public Point3Df intersectLevel(double height) {
        if (directionY == 0) {
            return null;
        }
        double t = (height - originY) / directionY;
        if (!(t >= 0)) {
            return null;
        }
        double x = originX + t * directionX;
        double z = originZ + t * directionZ;
        // Nearly parallel rays meet the plane beyond anything a float can hold: as good as never.
        if (!(Math.abs(x) <= Float.MAX_VALUE && Math.abs(z) <= Float.MAX_VALUE)) {
            return null;
        }
        return Point3Df.of(x, height, z);
    }
}
