package io.github.iksolver.viewer.app;

/**
 * A window's frame rate: a running average of the ticks a second, so that the display is readable. Event thread only.
 */
public final class FrameRate {
    private long lastTick = System.nanoTime();
    private double perSecond;

    /** Counts a tick, now. */
    void tick() {
        long now = System.nanoTime();
        double seconds = (now - lastTick) / 1e9;
        lastTick = now;
        if (seconds > 0) {
            perSecond = perSecond == 0 ? 1 / seconds : 0.9 * perSecond + 0.1 / seconds;
        }
    }

    /** @return the ticks a second, averaged; 0 before the first */
    double perSecond() {
        return perSecond;
    }
}
