package io.github.iksolver.viewer.app;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.viewer.ScreenPoint;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import java.awt.Point;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.SwingUtilities;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * A real window under a real display (Xvfb in CI), driven through {@link Robot} by a
 * {@link ScreenDriver} and checked on screenshots.
 */
class ViewerWindowTest {
    private static final Point3Df PICKED = new Point3Df(-3, 0, -2);

    private DemoScene scene;
    private ViewerWindow window;
    private ScreenDriver driver;
    private Robot robot;
    private Point origin;

    /** Lit bone pixels: warm greys, neither black, nor a pure grid, axis or marker colour. */
    private static int bonePixelsAround(BufferedImage shot, int cx, int cy, int radius) {
        int count = 0;
        for (int y = Math.max(0, cy - radius); y < Math.min(shot.getHeight(), cy + radius); y++) {
            for (int x = Math.max(0, cx - radius); x < Math.min(shot.getWidth(), cx + radius); x++) {
                int rgb = shot.getRGB(x, y) & 0xFFFFFF;
                int r = rgb >> 16 & 255;
                int g = rgb >> 8 & 255;
                int b = rgb & 255;
                if (rgb != 0xFFFFFF && r > 40 && g > 35 && b > 25 && r >= b && Math.abs(r - g) < 40 && r - b > 4) {
                    count++;
                }
            }
        }
        return count;
    }

    private static <T> T onEventThread(Callable<T> read) throws Exception {
        return ScreenDriver.onEventThread(read);
    }

    private void await(String what, Callable<Boolean> condition) throws Exception {
        driver.await(what, condition);
    }

    private void awaitRepaint() throws Exception {
        driver.awaitRepaint(window::paintedFrames);
    }

    private BufferedImage screenshot() {
        return driver.screenshot(DemoScene.WIDTH, DemoScene.HEIGHT);
    }

    private void click(Point3Df at, int button) throws Exception {
        driver.moveTo(onEventThread(() -> scene.camera().project(at)));
        robot.mousePress(button);
        robot.mouseRelease(button);
    }

    private void key(int code) {
        driver.key(code);
    }

    @BeforeEach
    void open() throws Exception {
        driver = ScreenDriver.onDisplay();
        robot = driver.robot;
        scene = new DemoScene();
        AtomicReference<ViewerWindow> shown = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> shown.set(ViewerWindow.show(scene)));
        window = shown.get();
        await("the window on screen and painted", () -> window.isShowing() && window.paintedFrames() > 0);
        origin = onEventThread(window::getLocationOnScreen);
        driver.setOrigin(origin);
    }

    @AfterEach
    void close() throws Exception {
        if (window != null) {
            SwingUtilities.invokeAndWait(() -> window.frame().dispose());
        }
    }

    @Test
    void rightClickSetsTheTargetAndSpaceMovesTheArmThere() throws Exception {
        click(PICKED, InputEvent.BUTTON3_DOWN_MASK);
        await("the target picked", () -> scene.target().distance(PICKED) < 0.05);
        assertEquals(0, onEventThread(() -> scene.target().getY()), 1e-6, "on the floor");
        awaitRepaint();
        ScreenPoint pixel = onEventThread(() -> scene.camera().project(PICKED));
        BufferedImage before = screenshot();
        assertEquals(DemoScene.TARGET, before.getRGB(pixel.pixelX(), pixel.pixelY()) & 0xFFFFFF,
                "the red marker where the click was");
        assertEquals(0, bonePixelsAround(before, pixel.pixelX(), pixel.pixelY(), 14), "no bone there yet");

        key(KeyEvent.VK_SPACE);
        await("the arm at the target", () -> window.isSimulating() && scene.arm().getError() < 1e-3);
        awaitRepaint();
        BufferedImage after = screenshot();
        assertTrue(bonePixelsAround(after, pixel.pixelX(), pixel.pixelY(), 14) > 20,
                "the arm reached the marker on screen");
        assertEquals(DemoScene.TARGET, after.getRGB(pixel.pixelX(), pixel.pixelY()) & 0xFFFFFF);
    }

    @Test
    void wheelZoomsPageKeysAndShiftWheelMoveThePickingPlaneRightDragDragsAndRResets() throws Exception {
        Point3Df home = onEventThread(() -> scene.camera().getPosition());
        double distance = onEventThread(() -> home.distance(scene.camera().getTarget()));
        ScreenPoint middle = onEventThread(() -> scene.camera().project(Point3Df.ORIGIN));
        robot.mouseMove(origin.x + middle.pixelX(), origin.y + middle.pixelY());
        robot.mouseWheel(2);
        await("zoomed out two notches", () -> Math.abs(scene.camera().getPosition().distance(scene.camera().getTarget())
                - distance * 1.21) < 1e-3 * distance);

        key(KeyEvent.VK_PAGE_UP);
        key(KeyEvent.VK_PAGE_UP);
        await("the picking plane up two steps", () -> scene.pickingHeight() == 2 * DemoScene.PICKING_STEP);
        robot.keyPress(KeyEvent.VK_SHIFT);
        robot.mouseWheel(-1);
        robot.keyRelease(KeyEvent.VK_SHIFT);
        await("and one more by Shift + wheel", () -> scene.pickingHeight() == 3 * DemoScene.PICKING_STEP);

        // Right-drag from one point of the raised plane to another: the target follows.
        float height = 3 * (float) DemoScene.PICKING_STEP;
        Point3Df from = new Point3Df(-2, height, 1);
        Point3Df to = new Point3Df(2, height, 2);
        ScreenPoint a = onEventThread(() -> scene.camera().project(from));
        ScreenPoint b = onEventThread(() -> scene.camera().project(to));
        robot.mouseMove(origin.x + a.pixelX(), origin.y + a.pixelY());
        robot.mousePress(InputEvent.BUTTON3_DOWN_MASK);
        await("the target set on the raised plane", () -> scene.target().distance(from) < 0.1);
        for (int step = 1; step <= 10; step++) {
            robot.mouseMove(origin.x + a.pixelX() + (b.pixelX() - a.pixelX()) * step / 10,
                    origin.y + a.pixelY() + (b.pixelY() - a.pixelY()) * step / 10);
        }
        robot.mouseRelease(InputEvent.BUTTON3_DOWN_MASK);
        await("the target dragged", () -> scene.target().distance(to) < 0.1);
        assertEquals(height, onEventThread(() -> scene.target().getY()), 1e-6, "off the floor");
        awaitRepaint();
        ScreenPoint marker = onEventThread(() -> scene.camera().project(scene.target()));
        assertEquals(DemoScene.TARGET, screenshot().getRGB(marker.pixelX(), marker.pixelY()) & 0xFFFFFF);

        // Left-drag far downward: the camera stops above the floor.
        robot.mouseMove(origin.x + 400, origin.y + 100);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseMove(origin.x + 400, origin.y + 550);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        await("the camera orbited", () -> !scene.camera().getPosition().equals(home));
        assertTrue(onEventThread(() -> scene.camera().getPosition().getY() > scene.camera().getTarget().getY()),
                "never under the floor");

        key(KeyEvent.VK_M);
        await("M: the next method", () -> scene.arm().getMethod()
                == io.github.iksolver.ik.SolverMethod.SELECTIVELY_DAMPED_LEAST_SQUARES);
        key(KeyEvent.VK_SPACE);
        await("the arm moved", () -> scene.arm().getJointValues()[0] != 0);
        key(KeyEvent.VK_SPACE);
        await("the simulation stopped", () -> !window.isSimulating());
        key(KeyEvent.VK_R);
        await("reset", () -> scene.camera().getPosition().equals(home) && scene.pickingHeight() == 0
                && scene.target().equals(DemoScene.DEFAULT_TARGET));
        assertArrayEquals(new double[3], onEventThread(() -> scene.arm().getJointValues()), 0, "the arm at rest again");
    }
}
