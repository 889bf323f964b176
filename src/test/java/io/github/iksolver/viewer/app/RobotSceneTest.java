package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.StepStatus;
import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.Robots;
import io.github.iksolver.testing.UrdfText;
import io.github.iksolver.viewer.FrameBuffer;
import io.github.iksolver.viewer.ScreenPoint;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The meshed arm drawn: pixels where forward kinematics by hand and the camera's projection put them. */
class RobotSceneTest {
    static RobotScene meshedArm() throws Exception {
        return RobotScene.load(Robots.meshedArm(), null, List.of("tool0"), List.of(), false);
    }

    /**
     * The arm's forward kinematics by hand, from the URDF: returns the world transform of joint {@code upTo}'s child
     * link.
     */
    static Matrix4f byHand(double[] q, int upTo) {
        float[][] offsets = {{0, 0, 0.1f}, {0, 0, 0.12f}, {0, 0, 0.4f}, {0, 0, 0.35f}, {0, 0, 0.08f}, {0, 0, 0.08f}};
        int[] axes = {2, 1, 1, 2, 1, 2};
        Matrix4f transform = Matrix4f.identity();
        for (int j = 0; j <= upTo; j++) {
            Vector3f axis = new Vector3f(axes[j] == 0 ? 1 : 0, axes[j] == 1 ? 1 : 0, axes[j] == 2 ? 1 : 0);
            transform = transform.multiply(Matrix4f.translation(new Vector3f(offsets[j][0], offsets[j][1],
                    offsets[j][2])))
                    .multiply(Matrix4f.rotation(new Quaternion(axis, (float) q[j])));
        }
        return transform;
    }

    private static int[] rgb(FrameBuffer image, ScreenPoint p) {
        int c = image.getPixel(p.pixelX(), p.pixelY());
        return new int[] {c >> 16 & 255, c >> 8 & 255, c & 255};
    }

    @TempDir
    Path folder;

    @Test
    void aRobotHangingBelowItsBaseStandsOnTheFloorAndAnArmOnItsBase() throws Exception {
        // A pelvis with one leg: a 0.8 m thigh box hung 0.1 m below the base, its foot 0.9 m down.
        String body = "<link name=\"pelvis\"><visual><geometry><box size=\"0.2 0.2 0.1\"/></geometry></visual></link>\n"
                + "<link name=\"thigh\"><visual><origin xyz=\"0 0 -0.4\"/><geometry><box size=\"0.1 0.1 0.8\"/>"
                + "</geometry></visual></link>\n" + UrdfText.links("foot")
                + UrdfText.joint("hip", "revolute", "pelvis", "thigh", UrdfText.origin(0, 0, -0.1)
                        + UrdfText.axis(0, 1, 0) + UrdfText.limit(-1, 1))
                + UrdfText.joint("ankle", "fixed", "thigh", "foot", UrdfText.origin(0, 0, -0.8));
        RobotScene hanging = RobotScene.load(UrdfText.write(folder, "hanging.urdf", body), null, List.of(), List.of(),
                false);
        assertEquals(-0.9, hanging.floor(), 1e-6, "the floor under the thigh's lowest face");
        FrameBuffer image = hanging.render();
        // A grid line runs along x = 0 at the floor's height, in front of the leg and behind it.
        for (double y : new double[] {-0.15, 0.15}) {
            ScreenPoint onFloor = hanging.camera().project(Point3Df.of(0, y, hanging.floor()));
            assertTrue(closeTo(image, onFloor, RobotScene.GRID), "the grid at the floor, y = " + y);
        }
        assertEquals(0, meshedArm().floor(), "an arm stands on its base");
    }

    @Test
    void theHudShowsAFewGoalsAndCountsTheRest() throws Exception {
        RobotScene hand = RobotScene.load(Robots.urdf("hand"), "forearm", List.of("ff_tip", "mf_tip", "rf_tip",
                "lf_tip", "th_tip"), List.of(), false);
        List<String> lines = hand.hudLines(Double.NaN);
        assertEquals(2 + RobotScene.MOST_HUD_GOALS, lines.size(), String.join("\n", lines));
        assertTrue(lines.get(lines.size() - 1).startsWith("... and 2 more goals"), lines.get(lines.size() - 1));
        assertTrue(lines.get(2).startsWith("ff_tip"), lines.get(2));
        assertEquals(2 + 1, meshedArm().hudLines(Double.NaN).size(), "one goal, one line");
    }

    @Test
    void theTipsMarkersSitWhereItsForwardKinematicsProjects() throws Exception {
        RobotScene scene = meshedArm();
        double[] q = {0.5, 0.6, -0.9, 0.3, 0.8, 0};
        scene.setJointValues(q);
        Point3Df tip = byHand(q, 5).transformPoint(new Point3Df(0, 0, 0.04f));
        assertTrue(tip.distance(scene.effectorPosition(0)) < 1e-5, "the engine agrees with the hand: " + tip);
        Point3Df away = Point3Df.of(tip.getX(), tip.getY(), tip.getZ() + 0.2);
        scene.setTarget(0, away, scene.targetOrientation(0));
        scene.frameView(List.of());
        FrameBuffer image = scene.render();
        ScreenPoint effector = scene.camera().project(tip);
        ScreenPoint target = scene.camera().project(away);
        assertEquals(RobotScene.EFFECTOR, image.getPixel(effector.pixelX(), effector.pixelY()), "yellow at the tip");
        assertEquals(RobotScene.TARGET, image.getPixel(target.pixelX(), target.pixelY()), "red at the target");
        assertTrue(target.y() < effector.y() - 20, "the target above the tip on screen: Z is up");
    }

    @Test
    void theBoxOfAFixedLinkIsDrawnWhereItsCornersProjectAndNowhereElse() throws Exception {
        RobotScene scene = meshedArm();
        scene.frameView(List.of());
        FrameBuffer image = scene.render();
        // The sensor: a 4 cm box, 6 cm in front of the upper arm and 0.2 m up it (0.42 m up in all).
        double minX = Double.MAX_VALUE;
        double maxX = -Double.MAX_VALUE;
        double minY = Double.MAX_VALUE;
        double maxY = -Double.MAX_VALUE;
        for (int corner = 0; corner < 8; corner++) {
            ScreenPoint p = scene.camera().project(new Point3Df(0.06f + ((corner & 1) == 0 ? -0.02f : 0.02f),
                    (corner & 2) == 0 ? -0.02f : 0.02f, 0.42f + ((corner & 4) == 0 ? -0.02f : 0.02f)));
            minX = Math.min(minX, p.x());
            maxX = Math.max(maxX, p.x());
            minY = Math.min(minY, p.y());
            maxY = Math.max(maxY, p.y());
        }
        assertTrue(maxX - minX > 10, "big enough to test: " + (maxX - minX) + " px");
        int greenInside = 0;
        int greenOutside = 0;
        for (int y = (int) minY - 12; y <= (int) maxY + 12; y++) {
            for (int x = (int) minX - 12; x <= (int) maxX + 12; x++) {
                int c = image.getPixel(x, y);
                boolean green = (c >> 8 & 255) > 2 * (c >> 16 & 255) && (c >> 8 & 255) > 2 * (c & 255);
                boolean inside = x >= minX && x <= maxX && y >= minY && y <= maxY;
                if (green && inside) {
                    greenInside++;
                } else if (green && (x < minX - 1 || x > maxX + 1 || y < minY - 1 || y > maxY + 1)) {
                    greenOutside++;
                }
            }
        }
        assertTrue(greenInside > 0.4 * (maxX - minX) * (maxY - minY), "the box fills its silhouette: " + greenInside);
        assertEquals(0, greenOutside, "and nothing green beyond it");
    }

    @Test
    void stlMeshesAreDrawnAndAMissingOneIsReportedWhileTheRestIsDrawn() throws Exception {
        RobotScene scene = meshedArm();
        scene.frameView(List.of());
        FrameBuffer image = scene.render();
        int[] upper = rgb(image, scene.camera().project(new Point3Df(0, 0, 0.30f)));
        assertTrue(upper[0] > 150 && upper[0] > upper[1] + 40 && upper[1] > upper[2] + 30,
                "the binary STL upper arm, orange: " + java.util.Arrays.toString(upper));
        int[] forearm = rgb(image, scene.camera().project(new Point3Df(0, 0, 0.80f)));
        assertTrue(forearm[0] > 60 && Math.abs(forearm[0] - forearm[1]) < 20 && Math.abs(forearm[1] - forearm[2]) < 25,
                "the ASCII STL forearm in millimetres, scaled, grey: " + java.util.Arrays.toString(forearm));
        int[] shoulder = rgb(image, scene.camera().project(new Point3Df(0.03f, 0.0f, 0.15f)));
        assertTrue(shoulder[2] > shoulder[0] + 60, "the OBJ shoulder in its material's blue: "
                + java.util.Arrays.toString(shoulder));
        assertTrue(scene.warnings().stream().anyMatch(w -> w.contains("hand_link") && w.contains("missing.stl")));
        int[] hand = rgb(image, scene.camera().project(new Point3Df(0, 0, 1.05f)));
        assertTrue(hand[0] > 100 && hand[0] > hand[1] + 30 && hand[1] > hand[2] + 30, "the hand's stand-in box: "
                + java.util.Arrays.toString(hand));
        int[] flange = rgb(image, scene.camera().project(new Point3Df(0, 0, 1.12f)));
        assertTrue(flange[0] > 120 && flange[1] < 60 && flange[2] < 60, "the flange's red sphere: "
                + java.util.Arrays.toString(flange));
    }

    @Test
    void draggingAHandleMovesItsTargetInTheViewPlaneAndTheArmFollows() throws Exception {
        RobotScene scene = meshedArm();
        Point3Df start = scene.targetPosition(0);
        ScreenPoint handle = scene.camera().project(start);
        assertEquals(0, scene.handleAt(handle.x() + 3, handle.y() - 3));
        assertEquals(-1, scene.handleAt(handle.x() + 40, handle.y()));
        double depthBefore = viewDepth(scene, start);
        scene.dragTarget(0, handle.x() - 60, handle.y() + 120);
        Point3Df moved = scene.targetPosition(0);
        ScreenPoint now = scene.camera().project(moved);
        assertEquals(handle.x() - 60, now.x(), 1e-2, "under the cursor");
        assertEquals(handle.y() + 120, now.y(), 1e-2);
        assertEquals(depthBefore, viewDepth(scene, moved), 1e-5, "in the plane facing the camera");
        scene.settle(3000);
        assertTrue(scene.reached(), "the arm reaches it: " + scene.goalLine(0));

        Quaternion before = scene.targetOrientation(0);
        scene.rotateTarget(0, 30, 0, 0.01);
        assertEquals(0.3, before.angleTo(scene.targetOrientation(0)), 1e-4, "30 pixels at 0.01 rad each");
        assertEquals(StepStatus.MOVING, scene.step());
    }

    private static double viewDepth(RobotScene scene, Point3Df p) {
        Point3Df eye = scene.camera().getPosition();
        Point3Df look = scene.camera().getTarget();
        double fx = look.getX() - eye.getX();
        double fy = look.getY() - eye.getY();
        double fz = look.getZ() - eye.getZ();
        double length = Math.sqrt(fx * fx + fy * fy + fz * fz);
        return ((p.getX() - eye.getX()) * fx + (p.getY() - eye.getY()) * fy + (p.getZ() - eye.getZ()) * fz) / length;
    }

    @Test
    void aTipMovedByFewerThanSixJointsHasAPositionGoalUntilItsHandleIsTurned() throws Exception {
        RobotScene scene = RobotScene.load(Robots.urdf("ur5"), "base_link", List.of("wrist_1_link"), List.of(), false);
        assertTrue(!scene.posed(0), "three joints cannot hold a pose as well");
        Point3Df start = scene.targetPosition(0);
        ScreenPoint handle = scene.camera().project(start);
        scene.dragTarget(0, handle.x() + 30, handle.y() + 20);
        scene.settle(3000);
        assertTrue(scene.reached(), "the dragged position reached: " + scene.goalLine(0));
        assertTrue(scene.goalLine(0).contains("(position)"), scene.goalLine(0));
        scene.rotateTarget(0, 10, 0, 0.01);
        assertTrue(scene.posed(0), "turning the handle makes the orientation a goal");
        assertTrue(scene.goalLine(0).endsWith("°"), scene.goalLine(0));
    }

    @Test
    void aRobotWithoutVisualsShowsItsSkeleton() throws Exception {
        RobotScene scene = RobotScene.load(Robots.urdf("ur5"), "base_link", List.of("ee_link"), List.of(), false);
        assertTrue(scene.warnings().isEmpty(), "no visuals declared, none missing");
        scene.setJointValues(new double[] {0.3, -1.0, 1.2, 0, 0, 0});
        scene.frameView(List.of());
        FrameBuffer image = scene.render();
        Point3Df from = scene.system().getLinkTransform("upper_arm_link").transformPoint(Point3Df.ORIGIN);
        Point3Df to = scene.system().getLinkTransform("forearm_link").transformPoint(Point3Df.ORIGIN);
        int near = 0;
        for (int i = 1; i < 10; i++) {
            double t = i / 10.0;
            ScreenPoint p = scene.camera().project(Point3Df.of(from.getX() + t * (to.getX() - from.getX()),
                    from.getY() + t * (to.getY() - from.getY()), from.getZ() + t * (to.getZ() - from.getZ())));
            near += closeTo(image, p, RobotScene.SKELETON) ? 1 : 0;
        }
        assertTrue(near >= 8, "the upper arm's line from its joint to the elbow: " + near + " of 9 points");
    }

    /**
     * Whether some pixel within one of {@code p} has about colour {@code rgb} (a thin line's pixels blend with the
     * background).
     */
    static boolean closeTo(FrameBuffer image, ScreenPoint p, int rgb) {
        for (int dy = -1; dy <= 1; dy++) {
            for (int dx = -1; dx <= 1; dx++) {
                int c = image.getPixel(p.pixelX() + dx, p.pixelY() + dy);
                if (Math.abs((c >> 16 & 255) - (rgb >> 16 & 255)) < 30 && Math.abs((c >> 8 & 255)
                        - (rgb >> 8 & 255)) < 30
                        && Math.abs((c & 255) - (rgb & 255)) < 30) {
                    return true;
                }
            }
        }
        return false;
    }

    @Test
    void theMethodKeyCyclesAndTheViewFramesTheRobot() throws Exception {
        RobotScene scene = meshedArm();
        java.util.Set<io.github.iksolver.ik.SolverMethod> seen = java.util.EnumSet.noneOf(
                io.github.iksolver.ik.SolverMethod.class);
        for (int i = 0; i < io.github.iksolver.ik.SolverMethod.values().length; i++) {
            seen.add(scene.nextMethod());
        }
        assertEquals(io.github.iksolver.ik.SolverMethod.values().length, seen.size(), "every method once");
        assertEquals(io.github.iksolver.ik.SolverMethod.DAMPED_LEAST_SQUARES, scene.system().getMethod(),
                "round again");
        List<Point3Df> shown = new java.util.ArrayList<>();
        scene.addShown(shown);
        for (Point3Df p : shown) {
            ScreenPoint s = scene.camera().project(p);
            assertTrue(s.x() >= 0 && s.x() <= RobotScene.WIDTH && s.y() >= 0 && s.y() <= RobotScene.HEIGHT,
                    p + " in view at start");
        }
        assertTrue(scene.hudLines(Double.NaN).get(1).contains("DAMPED_LEAST_SQUARES"));
    }

    @Test
    void aMimicJointHasNoSliderAndItsLinkFollowsItsLeader() throws Exception {
        RobotScene gripper = RobotScene.load(UrdfText.write(folder, "gripper.urdf", UrdfText.mimicGripper(1, 0)),
                "base", List.of("left_tip", "right_tip"), List.of(), false);
        JointPanel panel = new JointPanel(gripper);
        long sliders = java.util.Arrays.stream(panel.getComponents()).filter(c -> c instanceof javax.swing.JSlider)
                .count();
        assertEquals(2, sliders, "the wrist and the left finger; the right one follows");
        gripper.setJointValues(new double[] {0, 0.02});
        Matrix4f right = gripper.system().getLinkTransform("right_tip");
        assertEquals(-0.02f, right.get(1, 3), 1e-7f, "the right finger slid as far the other way");
    }
}
