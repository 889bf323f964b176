package io.github.iksolver.engine.goals;

import java.util.Arrays;

/**
 * A convex polygon on the ground (x, y pairs, counter-clockwise, no three in a line): the convex
 * hull of contact points, and the nearest point of it to a point, which a balance goal aims the
 * centre of mass's ground projection at (the point itself where it lies inside). Stateless.
 */
public final class SupportPolygon {
    private SupportPolygon() {
    }

    /**
     * The convex hull of {@code points} (x, y pairs) by Andrew's monotone chain: its vertices
     * counter-clockwise, as x, y pairs; collinear and repeated points left out. One point gives
     * one vertex, points on a line the line's two ends.
     */
    public static double[] hull(double[] points) {
        int count = points.length / 2;
        Integer[] order = new Integer[count];
        for (int i = 0; i < count; i++) {
            order[i] = i;
        }
        Arrays.sort(order, (a, b) -> points[2 * a] != points[2 * b] ? Double.compare(points[2 * a], points[2 * b])
                : Double.compare(points[2 * a + 1], points[2 * b + 1]));
        int[] chain = new int[2 * count + 1];
        int size = 0;
        for (int pass = 0; pass < 2; pass++) {
            int floor = size;
            for (int step = 0; step < count; step++) {
                int p = order[pass == 0 ? step : count - 1 - step];
                while (size >= floor + 2 && turn(points, chain[size - 2], chain[size - 1], p) <= 0) {
                    size--;
                }
                chain[size++] = p;
            }
            // Each half's last point is the other's first.
            size--;
        }
        if (size < 1) {
            size = Math.min(count, 1);
        }
        double[] vertices = new double[2 * size];
        for (int i = 0; i < size; i++) {
            vertices[2 * i] = points[2 * chain[i]];
            vertices[2 * i + 1] = points[2 * chain[i] + 1];
        }
        if (size == 2 && vertices[0] == vertices[2] && vertices[1] == vertices[3]) {
            return Arrays.copyOf(vertices, 2);
        }
        return vertices;
    }

    /** The cross product of (b − a) and (c − a): positive where a, b, c turn counter-clockwise. */
    private static double turn(double[] p, int a, int b, int c) {
        return (p[2 * b] - p[2 * a]) * (p[2 * c + 1] - p[2 * a + 1])
                - (p[2 * b + 1] - p[2 * a + 1]) * (p[2 * c] - p[2 * a]);
    }

    /**
     * How far {@code (x, y)} lies inside the polygon ({@code vertices} as {@link #hull} gives): its
     * least distance to an edge's line, negative outside (then, for a segment or a point, minus its
     * distance to it).
     */
    public static double insideBy(double[] vertices, double x, double y) {
        int n = vertices.length / 2;
        if (n < 3) {
            double[] nearest = new double[2];
            nearest(vertices, x, y, nearest);
            return -Math.hypot(x - nearest[0], y - nearest[1]);
        }
        double least = Double.POSITIVE_INFINITY;
        for (int i = 0; i < n; i++) {
            double ax = vertices[2 * i];
            double ay = vertices[2 * i + 1];
            double ex = vertices[2 * ((i + 1) % n)] - ax;
            double ey = vertices[2 * ((i + 1) % n) + 1] - ay;
            least = Math.min(least, (ex * (y - ay) - ey * (x - ax)) / Math.hypot(ex, ey));
        }
        return least;
    }

    /**
     * Writes into {@code out} the point of the polygon ({@code vertices}, counter-clockwise, as
     * {@link #hull} gives) nearest {@code (x, y)}: {@code (x, y)} itself where it lies inside or on
     * an edge, otherwise the nearest point of the nearest edge.
     */
    public static void nearest(double[] vertices, double x, double y, double[] out) {
        int n = vertices.length / 2;
        boolean inside = n >= 3;
        double best = Double.POSITIVE_INFINITY;
        double bestX = vertices[0];
        double bestY = vertices[1];
        for (int i = 0; i < n; i++) {
            double ax = vertices[2 * i];
            double ay = vertices[2 * i + 1];
            double bx = vertices[2 * ((i + 1) % n)];
            double by = vertices[2 * ((i + 1) % n) + 1];
            double ex = bx - ax;
            double ey = by - ay;
            if (ex * (y - ay) - ey * (x - ax) < 0) {
                inside = false;
            }
            double length2 = ex * ex + ey * ey;
            double t = length2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * ex + (y - ay) * ey) / length2)) : 0;
            double px = ax + t * ex;
            double py = ay + t * ey;
            double d = (x - px) * (x - px) + (y - py) * (y - py);
            if (d < best) {
                best = d;
                bestX = px;
                bestY = py;
            }
        }
        out[0] = inside ? x : bestX;
        out[1] = inside ? y : bestY;
    }
}
