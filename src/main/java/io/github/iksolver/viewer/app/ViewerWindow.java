package io.github.iksolver.viewer.app;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.viewer.FrameBuffer;

import java.awt.Dimension;
import java.awt.Graphics2D;
import java.awt.Graphics;
import java.awt.event.KeyAdapter;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import javax.swing.JComponent;
import javax.swing.JFrame;
import javax.swing.SwingUtilities;

/**
 * The interactive window, with the manual's controls and a few more:
 *
 * <table>
 * <caption>Controls</caption>
 * <tr><td>left-drag</td><td>turn the camera about the world's vertical axis (horizontally) and up or
 *     down (vertically); it never goes under the floor</td></tr>
 * <tr><td>right-click, right-drag</td><td>set (drag) the target on the picking plane, shown red</td></tr>
 * <tr><td>mouse wheel</td><td>zoom</td></tr>
 * <tr><td>Shift + wheel, Page Up / Page Down</td><td>move the picking plane up or down (drawn faintly off the
 * floor)</td></tr>
 * <tr><td>space</td><td>start or stop the simulation: one {@code moveToTarget()} a frame</td></tr>
 * <tr><td>arrow keys</td><td>move the camera forward, back, left and right</td></tr>
 * <tr><td>M</td><td>the next solving method (shown in the HUD)</td></tr>
 * <tr><td>R</td><td>reset the camera, the arm, the target and the picking plane</td></tr>
 * <tr><td>Esc</td><td>close</td></tr>
 * </table>
 *
 * <p>A heads-up display on a backing panel shows the target, the end effector, the error, each
 * joint's angle, the status (moving, reached, or unreachable: closest pose), the frame rate and
 * whether the simulation runs.
 *
 * <p>Thread confinement: the window, its {@link DemoScene} and so the arm are touched only on the
 * Swing event thread (the frame timer and the input listeners run there). Anyone else, a test
 * included, reads them through {@link SwingUtilities#invokeAndWait}.
 */
public final class ViewerWindow extends JComponent {
    private static final long serialVersionUID = 1L;
    private static final double RADIANS_PER_PIXEL = 0.01;
    private static final double MOVE_STEP = 0.25;
    private static final double ZOOM_PER_NOTCH = 1.1;

    private final transient DemoScene scene;
    private final JFrame frame;
    private boolean simulating;
    private int dragX;
    private int dragY;
    private final FrameRate frameRate = new FrameRate();
    private long frames;

    private ViewerWindow(DemoScene scene, JFrame frame) {
        this.scene = scene;
        this.frame = frame;
        setPreferredSize(new Dimension(DemoScene.WIDTH, DemoScene.HEIGHT));
        WindowFrames.listen(this, new Mouse(), new Keys(), scene.camera());
    }

    /** Opens the window on the event thread and starts its frame timer; returns at once. */
    static void open(DemoScene scene) {
        SwingUtilities.invokeLater(() -> show(scene));
    }

    /** Creates and shows the window; call on the event thread. */
    static ViewerWindow show(DemoScene scene) {
        JFrame frame = new JFrame("iksolver");
        ViewerWindow view = new ViewerWindow(scene, frame);
        WindowFrames.show(frame, view, null, view::tick);
        return view;
    }

    JFrame frame() {
        return frame;
    }

    boolean isSimulating() {
        return simulating;
    }

    /** @return how many frames were painted: a test waits on it to know the screen shows the latest state */
    long paintedFrames() {
        return frames;
    }

    private void tick() {
        if (simulating) {
            scene.step();
        }
        frameRate.tick();
        repaint();
    }

    @Override
    protected void paintComponent(Graphics g) {
        FrameBuffer buffer = scene.render();
        g.drawImage(buffer.asImage(), 0, 0, null);
        Hud.draw((Graphics2D) g, scene.hudLines(frameRate.perSecond(), simulating), getHeight());
        frames++;
    }

    private void pickTarget(MouseEvent e) {
        Point3Df picked = scene.pick(e.getX() + 0.5, e.getY() + 0.5);
        if (picked != null) {
            scene.setTarget(picked);
        }
    }

    private final class Mouse extends MouseAdapter {
        @Override
        public void mousePressed(MouseEvent e) {
            requestFocusInWindow();
            dragX = e.getX();
            dragY = e.getY();
            if (SwingUtilities.isRightMouseButton(e)) {
                pickTarget(e);
            }
            repaint();
        }

        @Override
        public void mouseDragged(MouseEvent e) {
            if (SwingUtilities.isLeftMouseButton(e)) {
                scene.camera().orbit(-(e.getX() - dragX) * RADIANS_PER_PIXEL, (e.getY() - dragY) * RADIANS_PER_PIXEL);
                dragX = e.getX();
                dragY = e.getY();
            }
            if (SwingUtilities.isRightMouseButton(e)) {
                pickTarget(e);
            }
            mouseMoved(e);
        }

        @Override
        public void mouseMoved(MouseEvent e) {
            scene.setCursor(scene.pick(e.getX() + 0.5, e.getY() + 0.5));
            repaint();
        }

        @Override
        public void mouseExited(MouseEvent e) {
            scene.setCursor(null);
            repaint();
        }

        @Override
        public void mouseWheelMoved(MouseWheelEvent e) {
            int notches = e.getWheelRotation();
            if (notches == 0) {
                return;
            }
            if (e.isShiftDown()) {
                // Wheel away from the user raises the plane.
                scene.raisePickingPlane(-notches);
            } else {
                scene.camera().zoom(Math.pow(ZOOM_PER_NOTCH, notches));
            }
            repaint();
        }
    }

    private final class Keys extends KeyAdapter {
        @Override
        public void keyPressed(KeyEvent e) {
            switch (e.getKeyCode()) {
                case KeyEvent.VK_SPACE -> simulating = !simulating;
                case KeyEvent.VK_UP -> scene.camera().move(MOVE_STEP, 0);
                case KeyEvent.VK_DOWN -> scene.camera().move(-MOVE_STEP, 0);
                case KeyEvent.VK_LEFT -> scene.camera().move(0, -MOVE_STEP);
                case KeyEvent.VK_RIGHT -> scene.camera().move(0, MOVE_STEP);
                case KeyEvent.VK_PAGE_UP -> scene.raisePickingPlane(1);
                case KeyEvent.VK_PAGE_DOWN -> scene.raisePickingPlane(-1);
                case KeyEvent.VK_M -> scene.nextMethod();
                case KeyEvent.VK_R -> scene.reset();
                case KeyEvent.VK_ESCAPE -> frame.dispose();
                default -> {
                    return;
                }
            }
            repaint();
        }
    }
}
