package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.RobotBase;
import io.github.iksolver.ik.SolverMethod;
import io.github.iksolver.ik.StepStatus;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.Biped;
import io.github.iksolver.viewer.FrameBuffer;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * A floating biped standing in the robot window: its feet held, its centre of mass kept over
 * them while its hand reaches far in front, and the contacts, the support polygon and the centre
 * of mass with its ground projection drawn where the camera projects them.
 */
class StanceTest {
    @TempDir
    Path folder;

    private RobotScene standing() throws Exception {
        RobotScene scene = RobotScene.load(Biped.write(folder), "pelvis", List.of("left_foot", "right_foot", "hand"),
                List.of(), false, RobotBase.FLOATING);
        scene.stand(List.of("left_foot", "right_foot"), true, 0.2, 0.1);
        return scene;
    }

    @Test
    void theFeetHoldAndTheCentreStaysOverThemWhileTheHandReachesFarOut() throws Exception {
        RobotScene scene = standing();
        Point3Df[] feet = {scene.effectorPosition(0), scene.effectorPosition(1)};
        Point3Df hand = scene.effectorPosition(2);
        Point3Df target = Point3Df.of(hand.getX() + 0.8, hand.getY(), hand.getZ() - 0.3);
        scene.setTarget(2, target, scene.targetOrientation(2));
        StepStatus status = null;
        for (int frame = 0; frame < 600 && status != StepStatus.REACHED && status != StepStatus.UNREACHABLE; frame++) {
            status = scene.step();
            for (int k = 0; k < 2; k++) {
                assertTrue(scene.effectorPosition(k).distance(feet[k]) <= scene.system().getTolerance() + 1e-6,
                        "foot " + k + " held, frame " + frame);
            }
        }
        // The hand went most of its way out, the feet and the balance holding it back from the rest.
        double reached = scene.effectorPosition(2).distance(target);
        assertTrue(reached < 0.2 * hand.distance(target), "the hand " + reached + " from its target, " + status);
        double[] centre = scene.system().getCenterOfMass();
        assertTrue(scene.stance().insideBy(centre[0], centre[1]) >= -1e-5, "over the feet: " + centre[0]);
        String balance = scene.hudLines(Double.NaN).get(scene.hudLines(Double.NaN).size() - 1);
        assertTrue(balance.startsWith("balance "), balance);
        assertTrue(scene.hudLines(Double.NaN).get(2).contains("held"), scene.hudLines(Double.NaN).get(2));
    }

    @Test
    void theContactsThePolygonAndTheCentreAreDrawnWhereTheyProject() throws Exception {
        RobotScene scene = standing();
        scene.frameView(List.of());
        FrameBuffer image = scene.render();
        for (int k = 0; k < 2; k++) {
            var foot = scene.camera().project(scene.effectorPosition(k));
            assertEquals(Stance.CONTACT, image.getPixel(foot.pixelX(), foot.pixelY()), "a green contact at foot " + k);
        }
        double[] centre = scene.system().getCenterOfMass();
        var above = scene.camera().project(Point3Df.of(centre[0], centre[1], centre[2]));
        var below = scene.camera().project(Point3Df.of(centre[0], centre[1], scene.floor()));
        assertEquals(Stance.CENTER, image.getPixel(above.pixelX(), above.pixelY()), "the centre of mass");
        assertEquals(Stance.CENTER, image.getPixel(below.pixelX(), below.pixelY()), "its projection on the floor");
        // The polygon's front edge, halfway along it, on the floor: the feet's front corners at x = 0.1.
        double[] polygon = scene.stance().polygon();
        double front = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < polygon.length; i += 2) {
            front = Math.max(front, polygon[i]);
        }
        var edge = scene.camera().project(Point3Df.of(front, 0.05, scene.floor()));
        assertTrue(RobotSceneTest.closeTo(image, edge, Stance.POLYGON), "the support polygon's front edge");
    }

    @Test
    void withoutAFootSizeThePolygonIsWhereTheShapesDrawnForTheFeetTouchTheGround() throws Exception {
        Path file = Biped.write(folder);
        String box = "<visual><origin xyz=\"0.02 0 -0.04\"/><geometry><box size=\"0.2 0.1 0.02\"/></geometry>"
                + "</visual>";
        String text = java.nio.file.Files.readString(file);
        for (String side : new String[] {"left", "right"}) {
            text = text.replace("<link name=\"" + side + "_sole\"/>", "<link name=\"" + side + "_sole\">" + box
                    + "</link>");
        }
        java.nio.file.Files.writeString(file, text);
        RobotScene scene = RobotScene.load(file, "pelvis", List.of("left_foot", "right_foot", "hand"), List.of(),
                false, RobotBase.FLOATING);
        scene.stand(List.of("left_foot", "right_foot"), true, 0, 0);
        // Each box's bottom face (z -0.05 in its sole's frame), its top 2 cm up left out: the hull of both.
        List<double[]> expected = new java.util.ArrayList<>();
        for (String side : new String[] {"left", "right"}) {
            var sole = scene.system().getLinkTransform(side + "_sole");
            for (double x : new double[] {-0.08, 0.12}) {
                for (double y : new double[] {-0.05, 0.05}) {
                    Point3Df corner = sole.transformPoint(Point3Df.of(x, y, -0.05));
                    expected.add(new double[] {corner.getX(), corner.getY()});
                }
            }
        }
        double[] polygon = scene.stance().polygon();
        assertEquals(8, polygon.length, java.util.Arrays.toString(polygon));
        for (int i = 0; i < polygon.length; i += 2) {
            double x = polygon[i];
            double y = polygon[i + 1];
            assertTrue(expected.stream().anyMatch(c -> Math.abs(c[0] - x) < 1e-5 && Math.abs(c[1] - y) < 1e-5),
                    "(" + x + ", " + y + ") is an outer bottom corner of a foot's box");
        }
    }

    @Test
    void theMethodKeyPassesOverMethodsThatCannotKeepBalanceAndBadStancesAreRefused() throws Exception {
        RobotScene scene = standing();
        for (int i = 0; i < 10; i++) {
            SolverMethod method = scene.nextMethod();
            assertNotEquals(SolverMethod.FABRIK, method);
            assertNotEquals(SolverMethod.CYCLIC_COORDINATE_DESCENT, method);
        }
        assertThrows(IllegalArgumentException.class, () -> scene.stand(List.of("pelvis"), false, 0, 0));
        RobotScene massless = RobotSceneTest.meshedArm();
        IllegalArgumentException none = assertThrows(IllegalArgumentException.class,
                () -> massless.stand(List.of("tool0"), true, 0, 0));
        assertTrue(none.getMessage().contains("mass"), none.getMessage());
    }
}
