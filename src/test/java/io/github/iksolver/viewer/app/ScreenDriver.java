package io.github.iksolver.viewer.app;

import io.github.iksolver.viewer.ScreenPoint;

import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.Toolkit;
import java.awt.image.BufferedImage;
import java.lang.reflect.InvocationTargetException;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import java.util.concurrent.locks.LockSupport;
import java.util.function.LongSupplier;

import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/**
 * Drives a real window under a real display (Xvfb in CI) through {@link Robot}, for the window
 * tests. The scenes belong to the Swing event thread, so every read goes through
 * {@link #onEventThread}; every wait polls a condition until a deadline.
 */
final class ScreenDriver {
    private static final long DEADLINE_NANOS = TimeUnit.SECONDS.toNanos(20);

    final Robot robot;
    private Point origin = new Point();

    private ScreenDriver(Robot robot) {
        this.robot = robot;
    }

    /** A driver, or the test skipped where there is no display (and failed in CI, which must have one). */
    static ScreenDriver onDisplay() throws Exception {
        if (GraphicsEnvironment.isHeadless()) {
            if ("true".equals(System.getenv("CI"))) {
                fail("CI must provide a display: .ci/run starts Xvfb");
            }
            assumeTrue(false, "no display here; CI runs this under Xvfb");
        }
        Robot robot = new Robot();
        robot.setAutoDelay(20);
        return new ScreenDriver(robot);
    }

    /** Screen positions below are relative to this point: the view's top-left corner on screen. */
    void setOrigin(Point origin) {
        this.origin = origin;
    }

    /** Runs {@code read} on the event thread, which owns the scene, and returns what it read. */
    static <T> T onEventThread(Callable<T> read) throws InterruptedException, InvocationTargetException {
        AtomicReference<T> result = new AtomicReference<>();
        javax.swing.SwingUtilities.invokeAndWait(() -> {
            try {
                result.set(read.call());
            } catch (Exception e) {
                throw new IllegalStateException(e);
            }
        });
        return result.get();
    }

    /** Polls {@code condition} on the event thread until it holds, failing at the deadline. */
    void await(String what, Callable<Boolean> condition) throws Exception {
        long deadline = System.nanoTime() + DEADLINE_NANOS;
        while (!onEventThread(condition)) {
            if (System.nanoTime() > deadline) {
                fail("gave up waiting for " + what);
            }
            robot.waitForIdle();
            // A short pause between polls, so as not to starve the event thread on two cores.
            LockSupport.parkNanos(TimeUnit.MILLISECONDS.toNanos(10));
        }
    }

    /** Waits until the window has painted twice more, so the screen shows the state as it is now. */
    void awaitRepaint(LongSupplier paintedFrames) throws Exception {
        long painted = onEventThread(paintedFrames::getAsLong);
        await("two more frames painted", () -> paintedFrames.getAsLong() >= painted + 2);
        Toolkit.getDefaultToolkit().sync();
        robot.waitForIdle();
    }

    BufferedImage screenshot(int width, int height) {
        return robot.createScreenCapture(new Rectangle(origin.x, origin.y, width, height));
    }

    void moveTo(ScreenPoint pixel) {
        robot.mouseMove(origin.x + pixel.pixelX(), origin.y + pixel.pixelY());
    }

    void moveTo(int x, int y) {
        robot.mouseMove(origin.x + x, origin.y + y);
    }

    void key(int code) {
        robot.keyPress(code);
        robot.keyRelease(code);
    }
}
