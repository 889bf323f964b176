package io.github.iksolver.viewer.app;

/**
 * Whether the robot window draws anti-aliased, from how long its frames take: 2 × 2 anti-aliasing
 * costs about a third more a frame, so it is dropped while settled frames take longer than
 * {@link #COARSEN_MILLIS} to draw, and restored once settled frames without it take less than
 * {@link #SHARPEN_MILLIS}. The first {@link #SETTLING_FRAMES} frames, and as many after each
 * switch, are not counted: a fresh JVM's first frames (the JIT at work) are no measure of the
 * robot, and a switch's first frames are not of its new kind yet.
 */
final class AntiAliasingSwitch {
    /** Above this drawing time (a running mean of settled frames, ms), anti-aliasing is turned off. */
    static final double COARSEN_MILLIS = 11;
    /**
     * Below this mean without it, anti-aliasing is turned on again: a frame with it then stays well
     * under {@link #COARSEN_MILLIS} (the gap is the hysteresis that keeps it from flickering).
     */
    static final double SHARPEN_MILLIS = 6;
    /** Frames not counted at start and after a switch. */
    static final int SETTLING_FRAMES = 30;
    /** The running mean's weight of the newest frame. */
    private static final double NEWEST = 0.2;

    private double meanMillis;
    private int settling = SETTLING_FRAMES;

    /**
     * @param frameMillis how long the last frame took to draw
     * @param on whether it was drawn anti-aliased
     * @return whether the next frame is
     */
    boolean next(double frameMillis, boolean on) {
        if (settling > 0) {
            settling--;
            return on;
        }
        meanMillis = meanMillis == 0 ? frameMillis : (1 - NEWEST) * meanMillis + NEWEST * frameMillis;
        boolean next = on ? meanMillis <= COARSEN_MILLIS : meanMillis < SHARPEN_MILLIS;
        if (next != on) {
            meanMillis = 0;
            settling = SETTLING_FRAMES;
        }
        return next;
    }

    /** @return the running mean of the settled frames since the last switch, ms (0 before any) */
    double meanMillis() {
        return meanMillis;
    }
}
