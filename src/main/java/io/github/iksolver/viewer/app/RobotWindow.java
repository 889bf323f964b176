package io.github.iksolver.viewer.app;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.viewer.Camera;
import io.github.iksolver.viewer.FrameBuffer;

import java.awt.Dimension;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.Graphics;
import java.awt.Rectangle;
import java.awt.event.KeyAdapter;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import javax.swing.BorderFactory;
import javax.swing.BoxLayout;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTextField;
import javax.swing.Scrollable;
import javax.swing.SwingConstants;
import javax.swing.SwingUtilities;

/**
 * The window for a URDF robot: the view, and beside it the status of each goal, a field to
 * type the selected target's pose and one slider per joint ({@link JointPanel}).
 *
 * <table>
 * <caption>Controls</caption>
 * <tr><td>left-drag a red handle</td><td>move that target in the view plane (it turns white: selected)</td></tr>
 * <tr><td>Shift + left-drag a handle</td><td>turn the target: about the view's vertical and horizontal axes</td></tr>
 * <tr><td>left-drag elsewhere</td><td>turn the camera about the vertical (Z) axis and up or down</td></tr>
 * <tr><td>mouse wheel</td><td>zoom</td></tr>
 * <tr><td>arrow keys</td><td>move the camera forward, back, left and right</td></tr>
 * <tr><td>space</td><td>stop or restart the motion: one {@code moveToTarget()} a frame (on at start)</td></tr>
 * <tr><td>M</td><td>the next solving method (J+, JT, DLS, SDLS, CCD, FABRIK, round again)</td></tr>
 * <tr><td>Tab</td><td>select the next target</td></tr>
 * <tr><td>H</td><td>hold: every target where its effector is now</td></tr>
 * <tr><td>R</td><td>reset the robot to its first pose, its targets and the view</td></tr>
 * <tr><td>Esc</td><td>close</td></tr>
 * </table>
 *
 * <p>Thread confinement: the window, its scene and so the robot are touched only on the Swing
 * event thread (the frame timer, the listeners). A test reads them through
 * {@link SwingUtilities#invokeAndWait}.
 */
public final class RobotWindow extends JComponent {
    private static final long serialVersionUID = 1L;
    private static final double RADIANS_PER_PIXEL = 0.01;
    private static final double ZOOM_PER_NOTCH = 1.1;
    private static final int SIDE_WIDTH = 330;
    /** The side panel follows the robot every this many frames. */
    private static final int PANEL_EVERY = 3;

    private final transient RobotScene scene;
    private final JFrame frame;
    private final JointPanel joints;
    private final List<JLabel> goalLabels = new ArrayList<>();
    private final JTextField poseField = new JTextField();
    private final JLabel poseLabel = new JLabel();
    private final transient double[] firstValues;
    private boolean moving = true;
    private int dragX;
    private int dragY;
    /** The handle being dragged, -1 for none (the camera turns instead). */
    private int dragging = -1;
    private final FrameRate frameRate = new FrameRate();
    private long frames;
    private long ticks;
    /** The running mean of the time to draw a frame, in milliseconds, at the present anti-aliasing. */
    private final AntiAliasingSwitch antiAliasing = new AntiAliasingSwitch();

    private RobotWindow(RobotScene scene, JFrame frame) {
        this.scene = scene;
        this.frame = frame;
        this.firstValues = scene.system().getJointValues();
        this.joints = new JointPanel(scene);
        setPreferredSize(new Dimension(RobotScene.WIDTH, RobotScene.HEIGHT));
        WindowFrames.listen(this, new Mouse(), new Keys(), scene.camera());
    }

    /** Opens the window on the event thread and starts its frame timer; returns at once. */
    static void open(RobotScene scene) {
        SwingUtilities.invokeLater(() -> show(scene));
    }

    /** Creates and shows the window; call on the event thread. */
    static RobotWindow show(RobotScene scene) {
        JFrame frame = new JFrame("iksolver: " + scene.robot().getFile().getFileName());
        RobotWindow view = new RobotWindow(scene, frame);
        WindowFrames.show(frame, view, view.sidePanel(), view::tick);
        return view;
    }

    /**
     * The side panel's content: as wide as the scroll pane's view, never wider, so that the
     * sliders, their range labels and the pose field fit in the column and only scroll down.
     */
    private static final class ViewWidePanel extends JPanel implements Scrollable {
        private static final long serialVersionUID = 1L;

        @Override
        public Dimension getPreferredScrollableViewportSize() {
            return getPreferredSize();
        }

        @Override
        public int getScrollableUnitIncrement(Rectangle visible, int orientation, int direction) {
            return 16;
        }

        @Override
        public int getScrollableBlockIncrement(Rectangle visible, int orientation, int direction) {
            return orientation == SwingConstants.VERTICAL ? visible.height : visible.width;
        }

        @Override
        public boolean getScrollableTracksViewportWidth() {
            return true;
        }

        @Override
        public boolean getScrollableTracksViewportHeight() {
            return false;
        }
    }

    private JComponent sidePanel() {
        JPanel side = new ViewWidePanel();
        side.setLayout(new BoxLayout(side, BoxLayout.Y_AXIS));
        side.setBorder(BorderFactory.createEmptyBorder(6, 6, 6, 6));
        side.add(heading("Goals"));
        Font mono = new Font(Font.MONOSPACED, Font.PLAIN, 11);
        for (int k = 0; k < scene.effectorCount(); k++) {
            JLabel label = new JLabel();
            label.setFont(mono);
            goalLabels.add(label);
            side.add(label);
        }
        side.add(heading("Target pose: x, y, z, qw, qx, qy, qz (Enter sets it)"));
        side.add(poseLabel);
        poseField.setFont(mono);
        poseField.setMaximumSize(new Dimension(Integer.MAX_VALUE, 26));
        poseField.addActionListener(e -> typePose());
        side.add(poseField);
        JButton set = new JButton("Set the target");
        set.addActionListener(e -> typePose());
        side.add(set);
        side.add(heading("Joints (drag: forward kinematics)"));
        side.add(joints);
        JScrollPane scroll = new JScrollPane(side, JScrollPane.VERTICAL_SCROLLBAR_AS_NEEDED,
                JScrollPane.HORIZONTAL_SCROLLBAR_NEVER);
        scroll.setPreferredSize(new Dimension(SIDE_WIDTH, RobotScene.HEIGHT));
        refreshPanel();
        return scroll;
    }

    private static JLabel heading(String text) {
        JLabel label = new JLabel(text);
        label.setFont(label.getFont().deriveFont(Font.BOLD));
        label.setBorder(BorderFactory.createEmptyBorder(8, 0, 3, 0));
        return label;
    }

    JFrame frame() {
        return frame;
    }

    RobotScene scene() {
        return scene;
    }

    JointPanel joints() {
        return joints;
    }

    JTextField poseField() {
        return poseField;
    }

    /** @return whether the robot moves toward its targets each frame (space toggles it) */
    boolean isMoving() {
        return moving;
    }

    /** @return how many frames were painted: a test waits on it to know the screen shows the latest state */
    long paintedFrames() {
        return frames;
    }

    private int poseTarget() {
        return Math.max(0, scene.selected());
    }

    /**
     * Sets the selected target (the first, if none is selected) to the pose typed; a bad pose says why beside the
     * field.
     */
    void typePose() {
        String[] parts = poseField.getText().split(",");
        try {
            if (parts.length != 7) {
                throw new NumberFormatException("seven numbers, not " + parts.length);
            }
            double[] pose = new double[7];
            for (int i = 0; i < 7; i++) {
                pose[i] = Double.parseDouble(parts[i].trim());
                if (!Double.isFinite(pose[i]) || Math.abs(pose[i]) > ViewerCommand.MAX_TARGET) {
                    throw new NumberFormatException("finite numbers within ±" + ViewerCommand.MAX_TARGET);
                }
            }
            double norm = Math.sqrt(pose[3] * pose[3] + pose[4] * pose[4] + pose[5] * pose[5] + pose[6] * pose[6]);
            if (!(norm > 1e-9)) {
                throw new NumberFormatException("a non-zero quaternion");
            }
            scene.setPose(poseTarget(), RobotOptions.position(pose), RobotOptions.orientation(pose).normalize());
            poseLabel.setText(scene.effectorName(poseTarget()) + ": set");
        } catch (NumberFormatException e) {
            poseLabel.setText("needs " + e.getMessage());
        }
        requestFocusInWindow();
        refreshPanel();
        repaint();
    }

    private void tick() {
        if (moving) {
            scene.step();
        }
        frameRate.tick();
        // The side panel's numbers are read, not watched: 20 updates a second are plenty, and
        // every update lays out Swing components, time the view's frame rate needs.
        if (++ticks % PANEL_EVERY == 0) {
            refreshPanel();
        }
        repaint();
    }

    private void refreshPanel() {
        for (int k = 0; k < goalLabels.size(); k++) {
            goalLabels.get(k).setText(scene.goalLine(k));
        }
        if (!poseField.hasFocus()) {
            int k = poseTarget();
            Point3Df p = scene.targetPosition(k);
            var q = scene.targetOrientation(k);
            poseField.setText(String.format(Locale.ROOT, "%.4f, %.4f, %.4f, %.4f, %.4f, %.4f, %.4f", p.getX(), p.getY(),
                    p.getZ(), q.getW(), q.getX(), q.getY(), q.getZ()));
        }
        joints.refresh();
    }

    @Override
    protected void paintComponent(Graphics g) {
        long start = System.nanoTime();
        FrameBuffer buffer = scene.render();
        adaptAntiAliasing((System.nanoTime() - start) / 1e6);
        g.drawImage(buffer.asImage(), 0, 0, null);
        List<String> lines = scene.hudLines(frameRate.perSecond());
        lines.add("motion  " + (moving ? "on" : "off") + " (space)");
        int samples = scene.camera().getSupersampling();
        lines.add(String.format(Locale.ROOT, "drawing %.1f ms a frame, anti-aliasing %s", antiAliasing.meanMillis(),
                samples == 1 ? "off (a heavy robot)" : samples + " × " + samples));
        Hud.draw((Graphics2D) g, lines, getHeight());
        frames++;
    }

    /**
     * Keeps a heavy robot at the frame rate: anti-aliasing as {@link AntiAliasingSwitch} decides from the frame's time.
     */
    private void adaptAntiAliasing(double millis) {
        Camera camera = scene.camera();
        int samples = antiAliasing.next(millis, camera.getSupersampling() > 1) ? RobotScene.SUPERSAMPLING : 1;
        if (samples != camera.getSupersampling()) {
            camera.setSupersampling(samples);
        }
    }

    private final class Mouse extends MouseAdapter {
        @Override
        public void mousePressed(MouseEvent e) {
            requestFocusInWindow();
            dragX = e.getX();
            dragY = e.getY();
            dragging = SwingUtilities.isLeftMouseButton(e) ? scene.handleAt(e.getX() + 0.5, e.getY() + 0.5) : -1;
            if (dragging >= 0) {
                scene.select(dragging);
                refreshPanel();
            }
            repaint();
        }

        @Override
        public void mouseReleased(MouseEvent e) {
            dragging = -1;
        }

        @Override
        public void mouseDragged(MouseEvent e) {
            if (!SwingUtilities.isLeftMouseButton(e)) {
                return;
            }
            if (dragging >= 0 && e.isShiftDown()) {
                scene.rotateTarget(dragging, e.getX() - dragX, e.getY() - dragY, RADIANS_PER_PIXEL);
            } else if (dragging >= 0) {
                scene.dragTarget(dragging, e.getX() + 0.5, e.getY() + 0.5);
            } else {
                scene.camera().orbit(-(e.getX() - dragX) * RADIANS_PER_PIXEL, (e.getY() - dragY) * RADIANS_PER_PIXEL);
            }
            dragX = e.getX();
            dragY = e.getY();
            repaint();
        }

        @Override
        public void mouseWheelMoved(MouseWheelEvent e) {
            if (e.getWheelRotation() != 0) {
                scene.camera().zoom(Math.pow(ZOOM_PER_NOTCH, e.getWheelRotation()));
                repaint();
            }
        }
    }

    private final class Keys extends KeyAdapter {
        @Override
        public void keyPressed(KeyEvent e) {
            double step = 0.05 * scene.size();
            switch (e.getKeyCode()) {
                case KeyEvent.VK_SPACE -> moving = !moving;
                case KeyEvent.VK_M -> scene.nextMethod();
                case KeyEvent.VK_TAB -> scene.select((scene.selected() + 1) % scene.effectorCount());
                case KeyEvent.VK_H -> scene.holdHere();
                case KeyEvent.VK_UP -> scene.camera().move(step, 0);
                case KeyEvent.VK_DOWN -> scene.camera().move(-step, 0);
                case KeyEvent.VK_LEFT -> scene.camera().move(0, -step);
                case KeyEvent.VK_RIGHT -> scene.camera().move(0, step);
                case KeyEvent.VK_R -> {
                    scene.setJointValues(firstValues);
                    scene.select(-1);
                    scene.resetView();
                }
                case KeyEvent.VK_ESCAPE -> frame.dispose();
                default -> {
                    return;
                }
            }
            refreshPanel();
            repaint();
        }
    }
}
