package io.github.iksolver.viewer;

import io.github.iksolver.math.Point3Df;
import org.junit.jupiter.api.Test;

import javax.swing.SwingUtilities;
import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.util.concurrent.atomic.AtomicReference;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

/**
 * A real window under a real display (Xvfb in CI): a right click and the spacebar through
 * {@link Robot}, checked on screenshots.
 */
class ViewerWindowTest {
    private static final Point3Df PICKED = new Point3Df(-3, 0, -2);

    /** Lit bone pixels: warm greys, neither black, nor a pure grid, axis or marker colour. */
    private static int bonePixelsAround(BufferedImage shot, int cx, int cy, int radius) {
        int count = 0;
        for (int y = Math.max(0, cy - radius); y < Math.min(shot.getHeight(), cy + radius); y++) {
            for (int x = Math.max(0, cx - radius); x < Math.min(shot.getWidth(), cx + radius); x++) {
                int rgb = shot.getRGB(x, y) & 0xFFFFFF;
                int r = rgb >> 16 & 255;
                int g = rgb >> 8 & 255;
                int b = rgb & 255;
                if (rgb != 0xFFFFFF && r > 40 && g > 35 && b > 25 && r >= b && Math.abs(r - g) < 40) {
                    count++;
                }
            }
        }
        return count;
    }

    @Test
    void rightClickSetsTheTargetAndSpaceMovesTheArmThere() throws Exception {
        if (GraphicsEnvironment.isHeadless()) {
            if ("true".equals(System.getenv("CI"))) {
                fail("CI must provide a display: .ci/run starts Xvfb");
            }
            assumeTrue(false, "no display here; CI runs this under Xvfb");
        }
        DemoScene scene = new DemoScene();
        AtomicReference<ViewerWindow> window = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> window.set(ViewerWindow.show(scene)));
        try {
            Robot robot = new Robot();
            robot.setAutoDelay(40);
            robot.waitForIdle();
            Thread.sleep(500);
            AtomicReference<Point> origin = new AtomicReference<>();
            SwingUtilities.invokeAndWait(() -> origin.set(window.get().getLocationOnScreen()));
            ScreenPoint pixel = scene.camera().project(PICKED);
            int sx = origin.get().x + pixel.pixelX();
            int sy = origin.get().y + pixel.pixelY();

            robot.mouseMove(sx, sy);
            robot.mousePress(InputEvent.BUTTON3_DOWN_MASK);
            robot.mouseRelease(InputEvent.BUTTON3_DOWN_MASK);
            robot.waitForIdle();
            Thread.sleep(300);
            Point3Df target = scene.target();
            assertEquals(PICKED.getX(), target.getX(), 0.05, "picked x on the x-z plane");
            assertEquals(0, target.getY(), 1e-6);
            assertEquals(PICKED.getZ(), target.getZ(), 0.05, "picked z on the x-z plane");

            Rectangle area = new Rectangle(origin.get().x, origin.get().y, DemoScene.WIDTH, DemoScene.HEIGHT);
            BufferedImage before = robot.createScreenCapture(area);
            assertEquals(DemoScene.TARGET, before.getRGB(pixel.pixelX(), pixel.pixelY()) & 0xFFFFFF,
                    "the red marker where the click was");
            assertEquals(0, bonePixelsAround(before, pixel.pixelX(), pixel.pixelY(), 14), "no bone there yet");

            robot.keyPress(KeyEvent.VK_SPACE);
            robot.keyRelease(KeyEvent.VK_SPACE);
            long deadline = System.currentTimeMillis() + 10_000;
            while (scene.arm().getError() > 1e-3 && System.currentTimeMillis() < deadline) {
                Thread.sleep(100);
            }
            assertTrue(window.get().isSimulating(), "space started the simulation");
            Thread.sleep(300);
            BufferedImage after = robot.createScreenCapture(area);
            assertTrue(bonePixelsAround(after, pixel.pixelX(), pixel.pixelY(), 14) > 20,
                    "the arm reached the marker on screen");
            assertEquals(DemoScene.TARGET, after.getRGB(pixel.pixelX(), pixel.pixelY()) & 0xFFFFFF);
            assertTrue(scene.arm().getError() < 1e-3, "the arm moved to the target: " + scene.arm().getError());
        } finally {
            SwingUtilities.invokeAndWait(() -> window.get().frame().dispose());
        }
    }
}
