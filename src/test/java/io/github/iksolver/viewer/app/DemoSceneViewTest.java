package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.StepStatus;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.viewer.Camera;
import io.github.iksolver.viewer.FrameBuffer;
import io.github.iksolver.viewer.ScreenPoint;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The demo's view, picking plane and heads-up display, checked at projected pixels. */
class DemoSceneViewTest {
    private static int red(int rgb) {
        return rgb >> 16 & 255;
    }

    private static int green(int rgb) {
        return rgb >> 8 & 255;
    }

    private static int blue(int rgb) {
        return rgb & 255;
    }

    /** The pixel nearest the line's centre among the 3 × 3 around {@code at} that is most of {@code channel}. */
    private static int strongest(FrameBuffer frame, ScreenPoint at, int shift) {
        int best = 0;
        for (int dy = -1; dy <= 1; dy++) {
            for (int dx = -1; dx <= 1; dx++) {
                int rgb = frame.getPixel(at.pixelX() + dx, at.pixelY() + dy);
                if ((rgb >> shift & 255) > (best >> shift & 255)) {
                    best = rgb;
                }
            }
        }
        return best;
    }

    @Test
    void theXAndZAxesShowTheirOwnColourAllAlongWhereTheGridsCentreLinesWouldBe() {
        DemoScene scene = new DemoScene();
        scene.setTarget(new Point3Df(-3, 0, -3));
        // The arm out of the way, along the diagonal behind and left of the origin.
        scene.arm().setJointValues(new double[] {0.75 * Math.PI, 0, 0});
        FrameBuffer frame = scene.render();
        Camera camera = scene.camera();
        // From 0.75 on: the root joint's ball covers the axes' first half unit.
        for (double t = 0.75; t < 5; t += 0.5) {
            // Between the grid's crossings, so that no other grid line is near. A line of one pixel
            // may fall across two (anti-aliased, half each), so its colour need not be full; but it
            // is the axis's own, with none of the grid's white mixed in.
            int onX = strongest(frame, camera.project(Point3Df.of(t, 0, 0)), 16);
            assertTrue(red(onX) >= 100 && green(onX) < 40 && blue(onX) < 40, "x axis at " + t + ": "
                    + Integer.toHexString(onX));
            int onZ = strongest(frame, camera.project(Point3Df.of(0, 0, t)), 0);
            assertTrue(blue(onZ) >= 100 && red(onZ) < 40 && green(onZ) < 40, "z axis at " + t + ": "
                    + Integer.toHexString(onZ));
            int gridBehind = strongest(frame, camera.project(Point3Df.of(-t, 0, 0)), 8);
            assertTrue(red(gridBehind) >= 100 && red(gridBehind) == green(gridBehind)
                    && green(gridBehind) == blue(gridBehind),
                    "the grid's centre line goes on behind the origin, white: " + Integer.toHexString(gridBehind));
        }
    }

    @Test
    void theDefaultViewShowsTheWholeArmAtRestAndTheGrid() {
        DemoScene scene = new DemoScene();
        Camera camera = scene.camera();
        List<Point3Df> points = scene.sceneAndArm();
        for (Point3Df p : points) {
            ScreenPoint s = camera.project(p);
            assertNotNull(s);
            assertTrue(s.x() >= 0 && s.x() < DemoScene.WIDTH && s.y() >= 0 && s.y() < DemoScene.HEIGHT, p + " at " + s);
        }
        FrameBuffer frame = scene.render();
        ScreenPoint tip = camera.project(new Point3Df(6.8f, 0, 0));
        int pixel = frame.getPixel(tip.pixelX(), tip.pixelY());
        assertTrue(red(pixel) > 60 && red(pixel) >= blue(pixel), "the forearm's tip is drawn: "
                + Integer.toHexString(pixel));
    }

    @Test
    void edgesAreAntiAliased() {
        DemoScene scene = new DemoScene();
        FrameBuffer frame = scene.render();
        // Across a slanted grid line (x = -4, running away from the viewer), intermediate greys.
        ScreenPoint on = scene.camera().project(new Point3Df(-4, 0, 2.5f));
        java.util.Set<Integer> levels = new java.util.TreeSet<>();
        for (int dx = -3; dx <= 3; dx++) {
            int rgb = frame.getPixel(on.pixelX() + dx, on.pixelY());
            if (red(rgb) == green(rgb) && green(rgb) == blue(rgb)) {
                levels.add(red(rgb));
            }
        }
        assertTrue(levels.stream().anyMatch(level -> level > 20 && level < 235), "partial coverage: " + levels);
        assertEquals(DemoScene.SUPERSAMPLING, scene.camera().getSupersampling());
    }

    @Test
    void thePickingPlaneMovesUpAndDownAndIsDrawnFaintlyOffTheFloor() {
        DemoScene scene = new DemoScene();
        FrameBuffer floor = scene.render();
        Camera camera = scene.camera();
        Point3Df edge = new Point3Df(-5, 1, -2.5f);
        ScreenPoint at = camera.project(edge);
        int before = floor.getPixel(at.pixelX(), at.pixelY());
        scene.raisePickingPlane(4);
        assertEquals(1.0, scene.pickingHeight(), 0);
        Point3Df picked = scene.pick(at.x(), at.y());
        assertEquals(1.0, picked.getY(), 0, "picked on the raised plane");
        assertEquals(-5, picked.getX(), 1e-3);
        assertEquals(-2.5, picked.getZ(), 1e-3);
        int after = strongest(scene.render(), at, 8);
        assertTrue(before != after && red(after) > 0x18 && red(after) <= 0x60 && red(after) == blue(after),
                "a faint grey line at the raised plane's edge: " + Integer.toHexString(after));
        scene.raisePickingPlane(-100);
        assertEquals(-5, scene.pickingHeight(), 0, "within ±5");
    }

    @Test
    void resetBringsBackTheViewTheArmAndTheTarget() {
        DemoScene scene = new DemoScene();
        Point3Df eye = scene.camera().getPosition();
        Point3Df looking = scene.camera().getTarget();
        scene.camera().orbit(1, 0.3);
        scene.camera().zoom(0.5);
        scene.raisePickingPlane(2);
        scene.setTarget(new Point3Df(1, 0, 4));
        scene.settle(100);
        scene.reset();
        assertEquals(eye, scene.camera().getPosition());
        assertEquals(looking, scene.camera().getTarget());
        assertArrayEquals(new double[3], scene.arm().getJointValues(), 0);
        assertEquals(DemoScene.DEFAULT_TARGET, scene.target());
        assertEquals(0, scene.pickingHeight(), 0);
    }

    @Test
    void theCameraNeverOrbitsUnderTheFloorAndZoomKeepsItsDirection() {
        DemoScene scene = new DemoScene();
        Camera camera = scene.camera();
        camera.orbit(0.5, -10);
        Point3Df eye = camera.getPosition();
        Point3Df at = camera.getTarget();
        assertTrue(eye.getY() > at.getY(), "above: " + eye);
        double before = eye.distance(at);
        camera.zoom(0.5);
        assertEquals(before * 0.5, camera.getPosition().distance(at), 1e-4);
        camera.zoom(1e-9);
        assertEquals(0.8, camera.getPosition().distance(at), 1e-4, "no nearer than twice the near plane");
    }

    @Test
    void theHudListsEveryJointAndTheStatus() {
        DemoScene scene = new DemoScene();
        List<String> waiting = scene.hudLines(60, false);
        assertTrue(waiting.stream().anyMatch(line -> line.startsWith("root") && line.contains("0.0°")),
                waiting.toString());
        assertTrue(waiting.stream().anyMatch(line -> line.startsWith("bicep")));
        assertTrue(waiting.stream().anyMatch(line -> line.startsWith("forearm")));
        assertTrue(waiting.contains("status        waiting (space starts)"), waiting.toString());
        assertTrue(waiting.contains("method        DAMPED_LEAST_SQUARES (M)"), waiting.toString());
        assertEquals(io.github.iksolver.ik.SolverMethod.SELECTIVELY_DAMPED_LEAST_SQUARES, scene.nextMethod());
        assertTrue(scene.hudLines(60, false).contains("method        SELECTIVELY_DAMPED_LEAST_SQUARES (M)"));
        for (int i = 1; i < io.github.iksolver.ik.SolverMethod.values().length; i++) {
            scene.nextMethod();
        }
        assertEquals(io.github.iksolver.ik.SolverMethod.DAMPED_LEAST_SQUARES, scene.arm().getMethod(), "round again");
        assertEquals(StepStatus.MOVING, scene.step());
        assertTrue(scene.hudLines(60, true).contains("status        moving"));
        scene.settle(1000);
        assertTrue(scene.hudLines(60, true).contains("status        reached"));
        scene.setTarget(new Point3Df(9, 0, 9));
        scene.settle(1000);
        assertTrue(scene.hudLines(60, true).contains("status        unreachable: closest pose"));
        JointSystem arm = scene.arm();
        String root = String.format(java.util.Locale.ROOT, "%-13s %7.1f°", "root", arm.getJointAngle(0));
        assertTrue(scene.hudLines(Double.NaN, true).contains(root));
    }

    @Test
    void theHudSitsOnADarkPanelThatItsTextReadsOn() {
        DemoScene scene = new DemoScene();
        List<String> lines = scene.hudLines(Double.NaN, false);
        java.awt.image.BufferedImage white = new java.awt.image.BufferedImage(800, 600,
                java.awt.image.BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < 600; y++) {
            for (int x = 0; x < 800; x++) {
                white.setRGB(x, y, 0xFFFFFF);
            }
        }
        java.awt.image.BufferedImage drawn = Hud.onto(white, lines);
        int panelTop = 600 - Hud.MARGIN - (lines.size() * 17 + 2 * Hud.PADDING);
        // Inside the panel's padding: dark over white; outside it: untouched.
        int inside = drawn.getRGB(Hud.MARGIN + 3, 600 - Hud.MARGIN - 3) & 0xFFFFFF;
        assertTrue(red(inside) < 0x50, "dark backing: " + Integer.toHexString(inside));
        assertEquals(0xFFFFFF, drawn.getRGB(Hud.MARGIN - 3, 300) & 0xFFFFFF);
        List<Integer> bright = new ArrayList<>();
        for (int y = Math.max(0, panelTop); y < 600 - Hud.MARGIN; y++) {
            for (int x = Hud.MARGIN + Hud.PADDING; x < Hud.MARGIN + 200; x++) {
                int rgb = drawn.getRGB(x, y) & 0xFFFFFF;
                if (red(rgb) > 0xC0) {
                    bright.add(rgb);
                }
            }
        }
        assertTrue(bright.size() > 300, "light text on the panel: " + bright.size() + " pixels");
    }
}
