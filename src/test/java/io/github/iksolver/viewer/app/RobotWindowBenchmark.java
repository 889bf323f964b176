package io.github.iksolver.viewer.app;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.LargeRobot;
import io.github.iksolver.testing.Robots;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import java.util.concurrent.locks.LockSupport;
import javax.swing.SwingUtilities;
import javax.swing.Timer;

/**
 * The robot window's frame rate on this machine's display (Xvfb here): the window open for five
 * seconds while a target circles (moved every frame, as a drag moves it), the meshed test arm and
 * a 200,000-triangle robot, frames painted per second counted. A benchmark main, not a test:
 * {@code mvn -q -P benchmark -DskipTests test -Dbenchmark.main=io.github.iksolver.viewer.app.RobotWindowBenchmark}
 * with a display.
 */
public final class RobotWindowBenchmark {
    private static final long SECONDS = 5;

    private RobotWindowBenchmark() {
    }

    public static void main(String[] args) throws Exception {
        Path folder = Files.createTempDirectory("iksolver-window-benchmark");
        Path large = LargeRobot.write(folder, RobotViewerBenchmark.RENDER_LINKS,
                RobotViewerBenchmark.TRIANGLES_PER_LINK);
        measure("meshed arm", RobotScene.load(Robots.meshedArm(), null, List.of("tool0"), List.of(), false));
        measure("200,000 triangles", RobotScene.load(large, null, List.of(), List.of(), false));
        System.exit(0);
    }

    private static void measure(String name, RobotScene scene) throws Exception {
        AtomicReference<RobotWindow> shown = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> shown.set(RobotWindow.show(scene)));
        RobotWindow window = shown.get();
        Point3Df centre = scene.targetPosition(0);
        double radius = 0.15 * scene.size();
        long start = System.nanoTime();
        Timer circling = new Timer(16, e -> {
            double angle = (System.nanoTime() - start) / 1e9;
            scene.setTarget(0, Point3Df.of(centre.getX() + radius * Math.cos(angle) - radius, centre.getY() + radius
                    * Math.sin(angle), centre.getZ()), scene.targetOrientation(0));
        });
        SwingUtilities.invokeAndWait(circling::start);
        LockSupport.parkNanos(TimeUnit.SECONDS.toNanos(1));
        long painted = ScreenDriver.onEventThread(window::paintedFrames);
        long from = System.nanoTime();
        LockSupport.parkNanos(TimeUnit.SECONDS.toNanos(SECONDS));
        long frames = ScreenDriver.onEventThread(window::paintedFrames) - painted;
        double seconds = (System.nanoTime() - from) / 1e9;
        SwingUtilities.invokeAndWait(() -> {
            circling.stop();
            window.frame().dispose();
        });
        System.out.printf(Locale.ROOT, "%-18s %5.1f frames a second painted (%d in %.1f s), %d triangles%n", name,
                frames / seconds, frames, seconds, scene.shapes().triangleCount());
    }
}
