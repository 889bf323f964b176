package io.github.iksolver.viewer;

import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.math.Vector3f;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class CameraTest {
    private static void assertMatrix(double[] rowMajor, Matrix4f actual) {
        for (int i = 0; i < 16; i++) {
            assertEquals(rowMajor[i], actual.get(i / 4, i % 4), 1e-5, "element (" + i / 4 + ", " + i % 4 + ")");
        }
    }

    @Test
    void thePerspectiveConstructorUsesTanAndTheAspectTimesTop() {
        // fov 60°, aspect 2, near 1, far 3: top = tan 30° (not sin), right = 2 · top (not 2 · height).
        Camera camera = new Camera((float) Math.toRadians(60), 2, 1, 3);
        double f = 1 / Math.tan(Math.toRadians(30));
        assertMatrix(new double[] {f / 2, 0, 0, 0, 0, f, 0, 0, 0, 0, -2, -3, 0, 0, -1, 0}, camera.getProjection());
        assertEquals(Math.toRadians(60), camera.getFieldOfView(), 1e-6);
        assertEquals(800, camera.getRenderTarget().getWidth());
        assertEquals(400, camera.getRenderTarget().getHeight());
    }

    @Test
    void theFrustumConstructorMatchesGlFrustumAndKeepsTheWholeFieldOfView() {
        Camera camera = new Camera(-2, 2, -1, 1, 1, 10);
        assertMatrix(new double[] {0.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, -11 / 9.0, -20 / 9.0, 0, 0, -1, 0},
                camera.getProjection());
        assertEquals(Math.PI / 2, camera.getFieldOfView(), 1e-6, "2·atan(1/1), not half of it");
    }

    @Test
    void aGivenProjectionIsKept() {
        Matrix4f projection = Matrix4f.orthographic(-4, 4, -3, 3, 0.1f, 50);
        Camera camera = new Camera(projection);
        camera.setViewport(100, 100);
        assertEquals(projection, camera.getProjection());
        assertEquals(Float.NaN, camera.getFieldOfView());
    }

    /** The original program's camera: 70°, 800 × 600, from (0, 5, 5) toward the origin. */
    private static Camera originalView() {
        Camera camera = new Camera((float) Math.toRadians(70), 800f / 600, 0.4f, 100);
        camera.setViewport(800, 600);
        camera.lookAt(new Point3Df(0, 5, 5), Point3Df.ORIGIN);
        return camera;
    }

    @Test
    void projectAndUnprojectRoundTripOnTheGroundPlane() {
        Camera camera = originalView();
        Random random = new Random(3);
        for (int i = 0; i < 500; i++) {
            Point3Df p = new Point3Df((float) (random.nextDouble() * 10 - 5), 0,
                    (float) (random.nextDouble() * 10 - 5));
            ScreenPoint screen = camera.project(p);
            assertNotNull(screen);
            Point3Df back = camera.unproject(screen.x(), screen.y());
            assertEquals(p.getX(), back.getX(), 1e-4);
            assertEquals(0, back.getY(), 1e-6);
            assertEquals(p.getZ(), back.getZ(), 1e-4);
        }
    }

    @Test
    void theLookAtPointProjectsToTheCentreAndTheSkyHasNoGround() {
        Camera camera = new Camera((float) Math.toRadians(70), 800f / 600, 0.4f, 100);
        camera.setViewport(800, 600);
        camera.lookAt(new Point3Df(0, 5, 5), Point3Df.ORIGIN);
        ScreenPoint centre = camera.project(Point3Df.ORIGIN);
        assertEquals(400, centre.x(), 1e-3);
        assertEquals(300, centre.y(), 1e-3);
        assertNull(camera.project(new Point3Df(0, 10, 10)), "behind the camera");
        // Looking down 45° with a 70° field of view, the top edge still sees the ground, 10° down.
        Point3Df far = camera.unproject(400, 0);
        assertEquals(-(5 / Math.tan(Math.toRadians(10)) - 5), far.getZ(), 1e-3);
        camera.lookAt(new Point3Df(0, 1, 5), new Point3Df(0, 1, 0));
        assertNull(camera.unproject(400, 200), "above the horizon");
        assertNotNull(camera.unproject(400, 400));
    }

    @Test
    void resizingKeepsTheVerticalFieldOfViewAndFollowsTheAspect() {
        Camera camera = new Camera((float) Math.toRadians(70), 800f / 600, 0.4f, 100);
        camera.setViewport(1000, 500);
        double f = 1 / Math.tan(Math.toRadians(35));
        assertEquals(f, camera.getProjection().get(1, 1), 1e-5);
        assertEquals(f / 2, camera.getProjection().get(0, 0), 1e-5);
        assertEquals(1000, camera.getRenderTarget().getWidth());
        assertThrows(IllegalArgumentException.class, () -> camera.setViewport(0, 10));
    }

    @Test
    void orbitingTurnsAboutTheVerticalAxisAndKeepsTheDistance() {
        Camera camera = new Camera((float) Math.toRadians(70), 1, 0.4f, 100);
        camera.lookAt(new Point3Df(0, 5, 5), Point3Df.ORIGIN);
        camera.orbit(Math.PI / 2, 0);
        Point3Df eye = camera.getPosition();
        assertEquals(5, eye.getX(), 1e-5);
        assertEquals(5, eye.getY(), 1e-5);
        assertEquals(0, eye.getZ(), 1e-5);
        camera.orbit(0, Math.toRadians(80));
        assertEquals(Math.sqrt(50), camera.getPosition().distance(Point3Df.ORIGIN), 1e-4);
        assertEquals(Math.sqrt(50) * Math.sin(Math.toRadians(89)), camera.getPosition().getY(), 1e-4, "clamped at 89°");
        camera.lookAt(new Point3Df(0, 5, 5), Point3Df.ORIGIN);
        camera.move(1, 2);
        assertEquals(2, camera.getPosition().getX(), 1e-5);
        assertEquals(4, camera.getPosition().getZ(), 1e-5);
        assertEquals(-1, camera.getTarget().getZ(), 1e-5);
    }

    @Test
    void frameFitsEveryPointWithTheMarginAndTouchesIt() {
        Camera camera = originalView();
        Random random = new Random(3);
        java.util.List<Point3Df> points = new java.util.ArrayList<>();
        for (int i = 0; i < 30; i++) {
            points.add(Point3Df.of(random.nextGaussian() * 4 + 10, random.nextGaussian(), random.nextGaussian() * 2));
        }
        double margin = 0.1;
        camera.frame(points, margin);
        double slack = Double.POSITIVE_INFINITY;
        for (Point3Df p : points) {
            ScreenPoint s = camera.project(p);
            double fromLeft = s.x() / 800;
            double fromTop = s.y() / 600;
            double nearest = Math.min(Math.min(fromLeft, 1 - fromLeft), Math.min(fromTop, 1 - fromTop));
            assertTrue(nearest >= margin / 2 - 1e-4, p + " inside the margin: " + nearest);
            slack = Math.min(slack, nearest);
        }
        assertEquals(margin / 2, slack, 1e-4, "no farther than needed: one point touches the margin");
        assertThrows(IllegalArgumentException.class, () -> camera.frame(java.util.List.of(), 0.1));
        assertThrows(IllegalArgumentException.class, () -> camera.frame(points, 1.5));
    }

    @Test
    void supersamplingTakesOneTwoOrFourAndKeepsTheTargetsSize() {
        Camera camera = new Camera((float) Math.toRadians(70), 4f / 3, 0.4f, 100);
        assertThrows(IllegalArgumentException.class, () -> camera.setSupersampling(3));
        assertThrows(IllegalArgumentException.class, () -> camera.setSupersampling(0));
        camera.setSupersampling(4);
        assertEquals(800, camera.getRenderTarget().getWidth());
        camera.lookAt(new Point3Df(0, 0, 5), Point3Df.ORIGIN);
        camera.clear(0x102030);
        camera.drawPoint(Point3Df.ORIGIN, 0xFFFFFF, 3);
        FrameBuffer target = camera.getRenderTarget();
        assertEquals(0xFFFFFF, target.getPixel(400, 300), "a marker keeps its size in target pixels");
        assertEquals(0x102030, target.getPixel(403, 300), "and no more");
    }

    @Test
    void zoomAndElevationLimitsRefuseBadValuesAndChangeNothing() {
        Camera camera = originalView();
        Point3Df eye = camera.getPosition();
        for (double bad : new double[] {0, -1, Double.NaN, Double.POSITIVE_INFINITY}) {
            assertThrows(IllegalArgumentException.class, () -> camera.zoom(bad), "factor " + bad);
        }
        assertThrows(IllegalArgumentException.class, () -> camera.setElevationLimits(0.5, 0.1), "min above max");
        assertThrows(IllegalArgumentException.class, () -> camera.setElevationLimits(-2, 0), "below -89°");
        assertThrows(IllegalArgumentException.class, () -> camera.setElevationLimits(Double.NaN, 0));
        assertEquals(eye, camera.getPosition(), "nothing moved");
        camera.setElevationLimits(Math.toRadians(10), Math.toRadians(20));
        camera.orbit(0, 5);
        Point3Df up = camera.getPosition();
        assertEquals(Math.toRadians(20), Math.atan2(up.getY(), Math.hypot(up.getX(), up.getZ())), 1e-5,
                "held at the maximum");
        camera.orbit(0, -5);
        Point3Df down = camera.getPosition();
        assertEquals(Math.toRadians(10), Math.atan2(down.getY(), Math.hypot(down.getX(), down.getZ())), 1e-5,
                "and at the minimum");
    }

    @Test
    void aBoneMeshIsScaledEvenlySoTheBallStaysRoundAndTheTipReachesTheEnd() {
        Mesh bone = new Mesh("Bone.obj");
        Quaternion turn = new Quaternion(Vector3f.UNIT_Y, (float) Math.toRadians(30));
        Matrix4f model = Camera.boneModel(bone, new Point3Df(1, 2, 3), turn, 3);
        Point3Df tip = model.transformPoint(new Point3Df(1, 0, 0));
        assertEquals(1 + 3 * Math.cos(Math.toRadians(30)), tip.getX(), 1e-5);
        assertEquals(3 - 3 * Math.sin(Math.toRadians(30)), tip.getZ(), 1e-5);
        double radius = BoneModelGenerator.BALL_RADIUS;
        Point3Df joint = new Point3Df(1, 2, 3);
        for (Point3Df ballPoint : new Point3Df[] {new Point3Df((float) radius, 0, 0),
            new Point3Df(0, (float) radius, 0), new Point3Df(0, 0, (float) -radius)}) {
            assertEquals(3 * radius, model.transformPoint(ballPoint).distance(joint), 1e-5, "round");
        }
    }
}
