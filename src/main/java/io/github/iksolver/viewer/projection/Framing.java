package io.github.iksolver.viewer.projection;

import io.github.iksolver.math.Point3Df;

import java.util.List;

/**
 * Where a camera must stand to frame points: the arithmetic of {@link Camera#frame}, in the
 * camera's own frame (+Y up), for a symmetric perspective projection.
 */
public final class Framing {
    private Framing() {
    }

    /**
     * The eye that looks at the centre of the points' box from the direction {@code eye → target},
     * just far enough that every point lies within the view's tangents.
     *
     * @param points at least one, in the camera's own frame
     * @param tanHorizontal the tangent of the half-width kept for the points (the margin applied)
     * @param tanVertical the same for the height
     * @param least the nearest the eye may stand to the centre
     * @param nearest the nearest a point may be in front of the eye
     * @return {eye x, y, z, centre x, y, z}
     */
    public static double[] view(List<Point3Df> points, Point3Df eye, Point3Df target, double tanHorizontal,
                         double tanVertical, double least, double nearest) {
        double[] low = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY};
        double[] high = {Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
        for (Point3Df p : points) {
            double[] c = {p.getX(), p.getY(), p.getZ()};
            for (int i = 0; i < 3; i++) {
                low[i] = Math.min(low[i], c[i]);
                high[i] = Math.max(high[i], c[i]);
            }
        }
        double cx = (low[0] + high[0]) / 2;
        double cy = (low[1] + high[1]) / 2;
        double cz = (low[2] + high[2]) / 2;
        // Forward f, right r = f × up, true up u = r × f.
        double fx = (double) target.getX() - eye.getX();
        double fy = (double) target.getY() - eye.getY();
        double fz = (double) target.getZ() - eye.getZ();
        double fl = Math.sqrt(fx * fx + fy * fy + fz * fz);
        fx /= fl;
        fy /= fl;
        fz /= fl;
        double rx = -fz;
        double rz = fx;
        double rl = Math.sqrt(rx * rx + rz * rz);
        rx /= rl;
        rz /= rl;
        double ux = -rz * fy;
        double uy = rz * fx - rx * fz;
        double uz = rx * fy;
        double distance = least;
        for (Point3Df p : points) {
            double qx = p.getX() - cx;
            double qy = p.getY() - cy;
            double qz = p.getZ() - cz;
            double depth = qx * fx + qy * fy + qz * fz;
            double across = Math.abs(qx * rx + qz * rz);
            double up = Math.abs(qx * ux + qy * uy + qz * uz);
            distance = Math.max(distance, Math.max(across / tanHorizontal, up / tanVertical) - depth);
            distance = Math.max(distance, nearest - depth);
        }
        return new double[] {cx - distance * fx, cy - distance * fy, cz - distance * fz, cx, cy, cz};
    }
}
