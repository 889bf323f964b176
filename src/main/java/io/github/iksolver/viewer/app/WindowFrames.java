package io.github.iksolver.viewer.app;

import io.github.iksolver.viewer.Camera;

import java.awt.BorderLayout;
import java.awt.event.ComponentAdapter;
import java.awt.event.ComponentEvent;
import java.awt.event.KeyListener;
import java.awt.event.MouseAdapter;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import javax.swing.JComponent;
import javax.swing.JFrame;
import javax.swing.Timer;
import javax.swing.WindowConstants;

/**
 * What the viewer's windows share: a frame around a view, its frame timer, and a camera that follows the view's size.
 * Event thread only.
 */
public final class WindowFrames {
    /** A frame every 16 ms: 60 a second where drawing keeps up. */
    static final int FRAME_MILLIS = 16;

    private WindowFrames() {
    }

    /**
     * Shows {@code frame} holding {@code view} (and {@code side} at its right, if not null) at
     * the screen's top-left corner, focuses the view, and calls {@code tick} every
     * {@value #FRAME_MILLIS} ms until the frame is closed.
     */
    static void show(JFrame frame, JComponent view, JComponent side, Runnable tick) {
        frame.setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
        frame.setLayout(new BorderLayout());
        frame.add(view, BorderLayout.CENTER);
        if (side != null) {
            frame.add(side, BorderLayout.EAST);
        }
        frame.pack();
        frame.setLocation(0, 0);
        frame.setVisible(true);
        view.requestFocusInWindow();
        Timer timer = new Timer(FRAME_MILLIS, e -> tick.run());
        frame.addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosed(WindowEvent e) {
                timer.stop();
            }
        });
        timer.start();
    }

    /**
     * Makes {@code view} take the keyboard focus and hears its mouse (buttons, motion, wheel) and
     * keys; its camera follows its size.
     */
    static void listen(JComponent view, MouseAdapter mouse, KeyListener keys, Camera camera) {
        view.setFocusable(true);
        view.addMouseListener(mouse);
        view.addMouseMotionListener(mouse);
        view.addMouseWheelListener(mouse);
        view.addKeyListener(keys);
        followSize(view, camera);
    }

    /** Gives the camera the view's size whenever the view is resized. */
    private static void followSize(JComponent view, Camera camera) {
        view.addComponentListener(new ComponentAdapter() {
            @Override
            public void componentResized(ComponentEvent e) {
                if (view.getWidth() > 0 && view.getHeight() > 0) {
                    camera.setViewport(view.getWidth(), view.getHeight());
                }
            }
        });
    }
}
