package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.SolverMethod;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.viewer.ScreenPoint;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.JComponent;
import javax.swing.JSlider;
import javax.swing.JViewport;
import javax.swing.SwingUtilities;

import static io.github.iksolver.viewer.app.ScreenDriver.onEventThread;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The robot's window under a real display: dragging handles, the joint sliders, the pose field and the keys. */
class RobotWindowTest {
    private ScreenDriver driver;
    private Robot robot;
    private RobotScene scene;
    private RobotWindow window;

    @BeforeEach
    void open() throws Exception {
        driver = ScreenDriver.onDisplay();
        robot = driver.robot;
        scene = RobotSceneTest.meshedArm();
        AtomicReference<RobotWindow> shown = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> shown.set(RobotWindow.show(scene)));
        window = shown.get();
        driver.await("the window on screen and painted", () -> window.isShowing() && window.paintedFrames() > 0);
        driver.setOrigin(onEventThread(window::getLocationOnScreen));
    }

    @AfterEach
    void close() throws Exception {
        if (window != null) {
            SwingUtilities.invokeAndWait(() -> window.frame().dispose());
        }
    }

    @Test
    void draggingTheHandleMovesTheTargetAndTheArmFollowsOnScreen() throws Exception {
        ScreenPoint handle = onEventThread(() -> scene.camera().project(scene.targetPosition(0)));
        driver.moveTo(handle);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        for (int step = 1; step <= 10; step++) {
            driver.moveTo(handle.pixelX() - 6 * step, handle.pixelY() + 12 * step);
        }
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        driver.await("the target dragged", () -> scene.targetPosition(0).distance(Point3Df.ORIGIN) > 0
                && Math.abs(scene.camera().project(scene.targetPosition(0)).pixelX() - (handle.pixelX() - 60)) <= 2);
        assertEquals(0, (int) onEventThread(scene::selected), "the handle selected");
        driver.await("the arm at the target", scene::reached);
        driver.awaitRepaint(window::paintedFrames);
        ScreenPoint marker = onEventThread(() -> scene.camera().project(scene.targetPosition(0)));
        BufferedImage shot = driver.screenshot(RobotScene.WIDTH, RobotScene.HEIGHT);
        assertEquals(RobotScene.EFFECTOR, shot.getRGB(marker.pixelX(), marker.pixelY()) & 0xFFFFFF, "the tip there");
        assertEquals(RobotScene.SELECTED, shot.getRGB(marker.pixelX() + 4, marker.pixelY() + 4) & 0xFFFFFF,
                "inside the selected handle, white");

        // Shift-drag turns it.
        Quaternion before = onEventThread(() -> scene.targetOrientation(0));
        Point3Df placed = onEventThread(() -> scene.targetPosition(0));
        driver.moveTo(marker);
        robot.keyPress(KeyEvent.VK_SHIFT);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        driver.moveTo(marker.pixelX() + 40, marker.pixelY());
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.keyRelease(KeyEvent.VK_SHIFT);
        driver.await("the target turned", () -> scene.targetOrientation(0).angleTo(before) > 0.2);
        assertEquals(placed, onEventThread(() -> scene.targetPosition(0)), "turned, not moved");
    }

    @Test
    void theSidePanelFitsItsColumnSoEverySliderIsWhole() throws Exception {
        String clipped = onEventThread(() -> {
            JViewport viewport = (JViewport) SwingUtilities.getAncestorOfClass(JViewport.class, window.joints());
            StringBuilder outside = new StringBuilder();
            List<JComponent> parts = new ArrayList<>(window.joints().sliders());
            parts.add(window.poseField());
            for (JComponent part : parts) {
                Rectangle in = SwingUtilities.convertRectangle(part.getParent(), part.getBounds(), viewport);
                if (in.x < 0 || in.x + in.width > viewport.getWidth()) {
                    outside.append(part.getClass().getSimpleName()).append(' ').append(in).append("; ");
                }
            }
            return outside.toString();
        });
        assertEquals("", clipped, "within the column's " + onEventThread(() -> SwingUtilities.getAncestorOfClass(
                JViewport.class, window.joints()).getWidth()) + " px");
    }

    @Test
    void aSliderMovesItsJointAndTheTypedPoseMovesTheTarget() throws Exception {
        JSlider shoulder = onEventThread(() -> window.joints().sliders().get(1));
        SwingUtilities.invokeAndWait(() -> shoulder.setValue(JointPanel.STEPS * 3 / 4));
        double expected = onEventThread(() -> window.joints().valueAt(1, JointPanel.STEPS * 3 / 4));
        driver.await("joint 2 set by its slider", () -> Math.abs(scene.system().getJointValues()[1] - expected) < 1e-9);
        assertEquals(1.0, expected, 1e-9, "three quarters of [-2, 2]");
        assertTrue(onEventThread(() -> scene.reached()), "the target held where the slider put the arm");

        SwingUtilities.invokeAndWait(() -> {
            window.poseField().setText("0.3, -0.2, 0.6, 0, 1, 0, 0");
            window.typePose();
        });
        driver.await("the typed pose reached", () -> scene.reached()
                && scene.effectorPosition(0).distance(new Point3Df(0.3f, -0.2f, 0.6f)) < 1e-3);
        SwingUtilities.invokeAndWait(() -> {
            window.poseField().setText("0.3, -0.2");
            window.typePose();
        });
        assertEquals(new Point3Df(0.3f, -0.2f, 0.6f), onEventThread(() -> scene.targetPosition(0)),
                "a bad pose changes nothing");
    }

    @Test
    void keysCycleTheMethodPauseAndReset() throws Exception {
        SwingUtilities.invokeAndWait(() -> window.requestFocusInWindow());
        driver.moveTo(20, 20);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        driver.key(KeyEvent.VK_M);
        driver.await("the next method", () ->
                scene.system().getMethod() == SolverMethod.SELECTIVELY_DAMPED_LEAST_SQUARES);
        for (int i = 1; i < SolverMethod.values().length; i++) {
            driver.key(KeyEvent.VK_M);
        }
        driver.await("round again", () -> scene.system().getMethod() == SolverMethod.DAMPED_LEAST_SQUARES);
        Point3Df eye = onEventThread(() -> scene.camera().getPosition());
        driver.key(KeyEvent.VK_UP);
        driver.await("the camera moved", () -> !scene.camera().getPosition().equals(eye));
        SwingUtilities.invokeAndWait(() -> scene.setTarget(0, new Point3Df(0.3f, 0.3f, 0.5f), Quaternion.IDENTITY));
        driver.key(KeyEvent.VK_SPACE);
        driver.await("the motion off", () -> !window.isMoving());
        double[] paused = onEventThread(() -> scene.system().getJointValues());
        driver.awaitRepaint(window::paintedFrames);
        assertTrue(java.util.Arrays.equals(paused, onEventThread(() -> scene.system().getJointValues())),
                "paused: the arm stays");
        driver.key(KeyEvent.VK_R);
        driver.await("reset", () -> scene.camera().getPosition().equals(eye) && scene.reached()
                && java.util.Arrays.equals(scene.system().getJointValues(), new double[6]));
    }
}
