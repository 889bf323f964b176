package io.github.iksolver.viewer;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import org.junit.jupiter.api.Test;

import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** A camera with +Z up, as robots are: orbiting, framing, picking and the picture's up are about Z. */
class CameraUpAxisTest {
    private static Camera zUp() {
        Camera camera = new Camera((float) Math.toRadians(45), 800f / 600, 0.01f, 100);
        camera.setViewport(800, 600);
        camera.setUpAxis(Vector3f.UNIT_Z);
        camera.lookAt(new Point3Df(3, 2, 1.5f), new Point3Df(0, 0, 0.5f));
        return camera;
    }

    @Test
    void theWorldsZPointsUpThePicture() {
        Camera camera = zUp();
        assertEquals(new Point3Df(3, 2, 1.5f), camera.getPosition(), "world coordinates in and out");
        ScreenPoint target = camera.project(new Point3Df(0, 0, 0.5f));
        ScreenPoint above = camera.project(new Point3Df(0, 0, 1.0f));
        assertEquals(400, target.x(), 1e-3);
        assertEquals(300, target.y(), 1e-3);
        assertEquals(400, above.x(), 1e-3, "straight above on screen: no roll");
        assertTrue(above.y() < target.y() - 50, "and higher in the picture");
        assertEquals(0, camera.getUpAxis().getX(), 0);
        assertEquals(1, camera.getUpAxis().getZ(), 0);
    }

    @Test
    void orbitingTurnsAboutZAndKeepsTheHeight() {
        Camera camera = zUp();
        camera.orbit(Math.toRadians(90), 0);
        Point3Df eye = camera.getPosition();
        assertEquals(1.5f, eye.getZ(), 1e-5, "the height kept");
        assertEquals(Math.hypot(3, 2), Math.hypot(eye.getX(), eye.getY()), 1e-5, "the distance about the z axis kept");
        assertEquals(0, 3 * eye.getX() + 2 * eye.getY(), 1e-4, "a quarter turn about z");
        camera.orbit(0, Math.toRadians(200));
        assertTrue(camera.getPosition().getZ() > 0.5f, "the elevation stops short of straight up");
    }

    @Test
    void pickingFindsPointsAtAHeightAlongZAndFramingShowsEveryPoint() {
        Camera camera = zUp();
        Point3Df picked = camera.unproject(400, 450, 0.25);
        assertEquals(0.25f, picked.getZ(), 1e-5);
        ScreenPoint back = camera.project(picked);
        assertEquals(450, back.y(), 1e-2);
        List<Point3Df> box = List.of(new Point3Df(-0.5f, -0.5f, 0), new Point3Df(0.5f, 0.5f, 1.2f), new Point3Df(0.5f,
                -0.5f, 0), new Point3Df(-0.5f, 0.5f, 1.2f));
        camera.frame(box, 0.1);
        for (Point3Df corner : box) {
            ScreenPoint p = camera.project(corner);
            assertTrue(p.x() >= 40 - 1e-3 && p.x() <= 760 + 1e-3 && p.y() >= 30 - 1e-3 && p.y() <= 570 + 1e-3,
                    corner + " at " + p);
        }
        assertThrows(IllegalArgumentException.class, () -> camera.setUpAxis(new Vector3f(0, 0, 0)));
        assertThrows(IllegalArgumentException.class, () -> camera.frame(List.of(new Point3Df(-3e38f, 0, 0),
                new Point3Df(3e38f, 0, 0)), 0.1), "no eye beyond the float range");
    }

    @Test
    void lookingStraightAlongTheNewAxisIsTiltedNotRefused() {
        Camera camera = new Camera((float) Math.toRadians(45), 4f / 3, 0.01f, 100);
        camera.lookAt(new Point3Df(0, 0, 5), Point3Df.ORIGIN);
        camera.setUpAxis(Vector3f.UNIT_Z);
        assertTrue(camera.getPosition().distance(new Point3Df(0, 0, 5)) < 0.1f);
        assertTrue(camera.project(Point3Df.ORIGIN) != null);
    }
}
