package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.Bone;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.viewer.Camera;
import io.github.iksolver.viewer.FrameBuffer;
import io.github.iksolver.viewer.ScreenPoint;
import org.junit.jupiter.api.Test;

import java.util.HashSet;
import java.util.Set;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The demo frame, checked at the pixels where the camera projects the scene's points. */
class DemoSceneTest {
    private static boolean near(FrameBuffer frame, ScreenPoint at, int rgb, int radius) {
        for (int dy = -radius; dy <= radius; dy++) {
            for (int dx = -radius; dx <= radius; dx++) {
                int x = at.pixelX() + dx;
                int y = at.pixelY() + dy;
                if (x >= 0 && y >= 0 && x < frame.getWidth() && y < frame.getHeight() && frame.getPixel(x, y) == rgb) {
                    return true;
                }
            }
        }
        return false;
    }

    /**
     * Whether a pixel within {@code radius} is of the single channel {@code shift} (16 red, 8
     * green, 0 blue): at least half strength, the others dark. A one-pixel line drawn with
     * anti-aliasing may fall across two pixels, half its colour in each.
     */
    private static boolean nearChannel(FrameBuffer frame, ScreenPoint at, int shift, int radius) {
        for (int dy = -radius; dy <= radius; dy++) {
            for (int dx = -radius; dx <= radius; dx++) {
                int rgb = frame.getPixel(at.pixelX() + dx, at.pixelY() + dy);
                int others = (rgb & ~(255 << shift)) & 0xFFFFFF;
                if ((rgb >> shift & 255) >= 120 && (others >> 16 & 255) < 40 && (others >> 8 & 255) < 40
                        && (others & 255) < 40) {
                    return true;
                }
            }
        }
        return false;
    }

    @Test
    void theFrameHasTheOriginalsSizeGridAxesAndTargetMarker() {
        DemoScene scene = new DemoScene();
        FrameBuffer frame = scene.render();
        Camera camera = scene.camera();
        assertEquals(800, frame.getWidth());
        assertEquals(600, frame.getHeight());
        assertEquals(0, frame.getPixel(5, 5), "black background");
        ScreenPoint target = camera.project(scene.target());
        assertEquals(DemoScene.TARGET, frame.getPixel(target.pixelX(), target.pixelY()), "the red target marker");
        assertTrue(near(frame, camera.project(new Point3Df(-4, 0, -4)), DemoScene.GRID, 1), "a grid crossing");
        assertTrue(near(frame, camera.project(new Point3Df(-5, 0, -2.5f)), DemoScene.GRID, 1), "the grid's edge");
        assertTrue(nearChannel(frame, camera.project(new Point3Df(0, 0, 3)), 0, 1), "the blue z axis");
        assertTrue(nearChannel(frame, camera.project(new Point3Df(0, 3, 0)), 8, 1), "the green y axis");
        ScreenPoint beyond = camera.project(new Point3Df(-5.5f, 0, 0));
        for (int dy = -2; dy <= 2; dy++) {
            for (int dx = -2; dx <= 2; dx++) {
                assertEquals(DemoScene.BACKGROUND, frame.getPixel(beyond.pixelX() + dx, beyond.pixelY() + dy),
                        "no grid beyond 5, not even a faint edge");
            }
        }
    }

    @Test
    void afterSolvingTheEndEffectorIsAtTheTargetMarkerAndTheBonesAreLit() {
        DemoScene scene = new DemoScene();
        scene.setTarget(new Point3Df(-2, 0, -3));
        assertTrue(scene.arm().solve().converged());
        FrameBuffer frame = scene.render();
        Camera camera = scene.camera();
        ScreenPoint target = camera.project(scene.target());
        ScreenPoint effector = camera.project(scene.arm().getEndEffectorPos());
        assertEquals(target.x(), effector.x(), 1.0);
        assertEquals(target.y(), effector.y(), 1.0);
        assertEquals(DemoScene.TARGET, frame.getPixel(target.pixelX(), target.pixelY()));
        assertTrue(nearChannel(frame, camera.project(new Point3Df(3, 0, 0)), 16, 1), "the red x axis, uncovered now");

        // Sample the middle of each bone: lit (bright, not black), and shaded (several tones).
        Set<Integer> tones = new HashSet<>();
        for (int i = 0; i < scene.arm().getNumJoints(); i++) {
            Bone bone = scene.arm().get(i);
            Point3Df a = bone.getJointPos();
            Point3Df b = bone.getEndPos();
            Point3Df middle = Point3Df.of((a.getX() + b.getX()) / 2.0, 0.02, (a.getZ() + b.getZ()) / 2.0);
            ScreenPoint centre = camera.project(middle);
            int pixel = frame.getPixel(centre.pixelX(), centre.pixelY());
            int red = pixel >> 16 & 255;
            int green = pixel >> 8 & 255;
            int blue = pixel & 255;
            assertTrue(red > 90 && green > 80 && blue > 60, bone.getName() + " is lit: " + Integer.toHexString(pixel));
            assertTrue(pixel != DemoScene.GRID, bone.getName() + " covers the grid");
            for (int dy = -3; dy <= 3; dy++) {
                tones.add(frame.getPixel(centre.pixelX(), centre.pixelY() + dy));
            }
        }
        assertTrue(tones.size() >= 4, "Gouraud shading gives many tones, not one flat colour: " + tones.size());
    }

}
