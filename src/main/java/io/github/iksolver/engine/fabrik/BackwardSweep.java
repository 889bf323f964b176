package io.github.iksolver.engine.fabrik;

/**
 * FABRIK's backward sweep along a serial chain, on flat arrays (the fast passes'
 * {@link BallChainFabrik} and {@link HingeChainFabrik}): the end put at the aim, then each joint
 * at its link's length from where the next one was put, along the line to where it is. Each
 * step's length over distance is {@code √(d²) · (length / d²)}: the root and the division side by
 * side, not one after the other, for the sweep is a chain of them, each waiting on the last.
 */
public final class BackwardSweep {
    /**
     * Below this squared distance {@code length / d²} may overflow where {@code length / d} would
     * not: the root and the division are then taken one after the other (the fast passes' forward
     * sweeps take such a direction as none).
     */
    static final double TINY_SQUARE = 1e-290;

    private BackwardSweep() {
    }

    /**
     * @param from where the joints are: joint i's position at {@code from[stride i + offset]}
     *     (may be {@code points} itself, with stride 3 and offset 0)
     * @param lengths each joint's link to the next joint (the last one's to the end)
     * @param points where the sweep puts joint i ({@code 3 i}) and the end ({@code 3 joints})
     */
    static void sweep(double[] from, int stride, int offset, double[] lengths, int joints, double ax, double ay,
                      double az, double[] points) {
        double nx = ax;
        double ny = ay;
        double nz = az;
        points[3 * joints] = ax;
        points[3 * joints + 1] = ay;
        points[3 * joints + 2] = az;
        for (int j = joints - 1; j >= 0; j--) {
            int f = stride * j + offset;
            double dx = from[f] - nx;
            double dy = from[f + 1] - ny;
            double dz = from[f + 2] - nz;
            double d2 = dx * dx + dy * dy + dz * dz;
            double s = d2 > TINY_SQUARE ? Math.sqrt(d2) * (lengths[j] / d2)
                    : d2 > 0 ? lengths[j] / Math.sqrt(d2) : 0;
            nx += s * dx;
            ny += s * dy;
            nz += s * dz;
            int o = 3 * j;
            points[o] = nx;
            points[o + 1] = ny;
            points[o + 2] = nz;
        }
    }
}
