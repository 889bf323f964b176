package io.github.iksolver.viewer;

import io.github.iksolver.math.Point3Df;

import javax.swing.JComponent;
import javax.swing.JFrame;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import javax.swing.WindowConstants;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.event.ComponentAdapter;
import java.awt.event.ComponentEvent;
import java.awt.event.KeyAdapter;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.util.Locale;

/**
 * The interactive window: left-drag turns the camera about the world's vertical axis
 * (horizontally) and up or down (vertically); a right click sets the target to the point of the
 * x-z plane under the cursor, shown red; the spacebar starts and stops the simulation (one
 * {@code moveToTarget()} a frame); the arrow keys move the camera forward, back, left and right;
 * Esc closes. A heads-up display shows the target, the end effector, the error and the frame rate.
 */
final class ViewerWindow extends JComponent {
    private static final long serialVersionUID = 1L;
    private static final double RADIANS_PER_PIXEL = 0.01;
    private static final double MOVE_STEP = 0.25;
    private static final int FRAME_MILLIS = 16;

    private final transient DemoScene scene;
    private final JFrame frame;
    private boolean simulating;
    private int dragX;
    private int dragY;
    private long lastFrame = System.nanoTime();
    private double framesPerSecond;

    private ViewerWindow(DemoScene scene, JFrame frame) {
        this.scene = scene;
        this.frame = frame;
        setPreferredSize(new Dimension(DemoScene.WIDTH, DemoScene.HEIGHT));
        setFocusable(true);
        MouseAdapter mouse = new Mouse();
        addMouseListener(mouse);
        addMouseMotionListener(mouse);
        addKeyListener(new Keys());
        addComponentListener(new ComponentAdapter() {
            @Override
            public void componentResized(ComponentEvent e) {
                if (getWidth() > 0 && getHeight() > 0) {
                    scene.camera().setViewport(getWidth(), getHeight());
                }
            }
        });
    }

    /** Opens the window on the event thread and starts its frame timer; returns at once. */
    static void open(DemoScene scene) {
        SwingUtilities.invokeLater(() -> show(scene));
    }

    /** Creates and shows the window; call on the event thread. */
    static ViewerWindow show(DemoScene scene) {
        JFrame frame = new JFrame("iksolver");
        ViewerWindow view = new ViewerWindow(scene, frame);
        frame.setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
        frame.add(view);
        frame.pack();
        frame.setLocation(0, 0);
        frame.setVisible(true);
        view.requestFocusInWindow();
        Timer timer = new Timer(FRAME_MILLIS, e -> view.tick());
        frame.addWindowListener(new java.awt.event.WindowAdapter() {
            @Override
            public void windowClosed(java.awt.event.WindowEvent e) {
                timer.stop();
            }
        });
        timer.start();
        return view;
    }

    JFrame frame() {
        return frame;
    }

    boolean isSimulating() {
        return simulating;
    }

    private void tick() {
        if (simulating) {
            scene.step();
        }
        long now = System.nanoTime();
        double seconds = (now - lastFrame) / 1e9;
        lastFrame = now;
        if (seconds > 0) {
            // A running average, so the display is readable.
            framesPerSecond = framesPerSecond == 0 ? 1 / seconds : 0.9 * framesPerSecond + 0.1 / seconds;
        }
        repaint();
    }

    @Override
    protected void paintComponent(Graphics g) {
        FrameBuffer buffer = scene.render();
        g.drawImage(buffer.asImage(), 0, 0, null);
        Graphics2D hud = (Graphics2D) g.create();
        hud.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        hud.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 13));
        hud.setColor(new Color(0xC8C8C8));
        String[] lines = {
            "target        " + format(scene.target()),
            "end effector  " + format(scene.arm().getEndEffectorPos()),
            String.format(Locale.ROOT, "error         %.4f", scene.arm().getError()),
            String.format(Locale.ROOT, "fps           %.0f", framesPerSecond),
            "simulation    " + (simulating ? "on" : "off") + " (space)",
        };
        for (int i = 0; i < lines.length; i++) {
            hud.drawString(lines[i], 10, getHeight() - 12 - 16 * (lines.length - 1 - i));
        }
        hud.dispose();
    }

    private static String format(Point3Df p) {
        return String.format(Locale.ROOT, "(%6.2f, %6.2f, %6.2f)", p.getX(), p.getY(), p.getZ());
    }

    private final class Mouse extends MouseAdapter {
        @Override
        public void mousePressed(MouseEvent e) {
            requestFocusInWindow();
            dragX = e.getX();
            dragY = e.getY();
            if (SwingUtilities.isRightMouseButton(e)) {
                Point3Df picked = scene.camera().unproject(e.getX() + 0.5, e.getY() + 0.5);
                if (picked != null) {
                    scene.setTarget(picked);
                }
                repaint();
            }
        }

        @Override
        public void mouseDragged(MouseEvent e) {
            if (SwingUtilities.isLeftMouseButton(e)) {
                scene.camera().orbit(-(e.getX() - dragX) * RADIANS_PER_PIXEL, (e.getY() - dragY) * RADIANS_PER_PIXEL);
                dragX = e.getX();
                dragY = e.getY();
            }
            mouseMoved(e);
        }

        @Override
        public void mouseMoved(MouseEvent e) {
            scene.setCursor(scene.camera().unproject(e.getX() + 0.5, e.getY() + 0.5));
            repaint();
        }

        @Override
        public void mouseExited(MouseEvent e) {
            scene.setCursor(null);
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
                case KeyEvent.VK_ESCAPE -> frame.dispose();
                default -> {
                    return;
                }
            }
            repaint();
        }
    }
}
