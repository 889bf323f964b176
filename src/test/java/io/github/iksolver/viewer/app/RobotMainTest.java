package io.github.iksolver.viewer.app;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.Robots;
import io.github.iksolver.viewer.ScreenPoint;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** {@code --urdf ... --png/--gif}: the robot rendered headless, its warnings said once, bad options refused. */
class RobotMainTest {
    @TempDir
    Path folder;

    /** What a run said: its exit status, its output and its errors. */
    private record Run(int status, String out, String err) {
    }

    private static Run run(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int status = ViewerCommand.run(args, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
        return new Run(status, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }

    private static String arm() {
        return Robots.meshedArm().toString();
    }

    @Test
    void pngAtJointValuesShowsTheTipWhereItsForwardKinematicsProjects() throws Exception {
        Path file = folder.resolve("robot.png");
        String joints = "0.5,0.6,-0.9,0.3,0.8,0";
        Run run = run("--urdf", arm(), "--tip", "tool0", "--png", file.toString(), "--joints", joints);
        assertEquals(0, run.status(), run.err());
        assertTrue(run.out().startsWith("Rendered the robot to " + file.toAbsolutePath()), run.out());
        assertTrue(run.out().contains("tool0") && run.out().contains("reached"), run.out());
        assertEquals(1, run.err().lines().count(), "one warning a fallback (the hand's missing mesh): " + run.err());
        assertTrue(run.err().lines().allMatch(line -> line.startsWith("iksolver: warning: link '")), run.err());

        BufferedImage image = ImageIO.read(file.toFile());
        RobotScene scene = RobotSceneTest.meshedArm();
        double[] q = {0.5, 0.6, -0.9, 0.3, 0.8, 0};
        scene.setJointValues(q);
        scene.frameView(List.of());
        Point3Df tip = RobotSceneTest.byHand(q, 5).transformPoint(new Point3Df(0, 0, 0.04f));
        ScreenPoint pixel = scene.camera().project(tip);
        assertEquals(RobotScene.EFFECTOR, image.getRGB(pixel.pixelX(), pixel.pixelY()) & 0xFFFFFF, "the tip");
        assertEquals(RobotScene.TARGET, image.getRGB(pixel.pixelX() - 4, pixel.pixelY() + 4) & 0xFFFFFF,
                "inside its target's handle, held where the joints put it");
    }

    @Test
    void aPoseIsReachedAndAGifRecordsTheWayThere() throws Exception {
        Path png = folder.resolve("pose.png");
        Run posed = run("--urdf", arm(), "--tip", "tool0", "--png", png.toString(), "--pose", "0.4,0.2,0.5,0,1,0,0",
                "--hud");
        assertEquals(0, posed.status(), posed.err());
        assertTrue(posed.out().lines().anyMatch(line -> line.startsWith("tool0") && line.contains("reached")),
                posed.out());
        Path gif = folder.resolve("pose.gif");
        Run moving = run("--urdf", arm(), "--tip", "tool0", "--gif", gif.toString(), "--pose", "0.4,0.2,0.5,0,1,0,0",
                "--frames", "400");
        assertEquals(0, moving.status(), moving.err());
        int frames = Integer.parseInt(moving.out().split(" ")[1]);
        assertTrue(frames > SceneImages.REST_FRAMES + 5 && frames < 400, moving.out());
        byte[] bytes = Files.readAllBytes(gif);
        assertEquals("GIF89a", new String(bytes, 0, 6, StandardCharsets.US_ASCII));
    }

    @Test
    void badOptionsAndFilesAreOneLineNamingTheOptionAndExitTwo() throws Exception {
        Path png = folder.resolve("x.png");
        String[][] cases = {
            {"--urdf", folder.resolve("none.urdf").toString(), "--png", png.toString()},
            {"--urdf", arm(), "--tip", "no_such_link", "--png", png.toString()},
            {"--urdf", arm(), "--joints", "1,2", "--png", png.toString()},
            {"--urdf", arm(), "--tip", "tool0", "--joints", "9,0,0,0,0,0", "--png", png.toString()},
            {"--urdf", arm(), "--pose", "1,2,3", "--png", png.toString()},
            {"--urdf", arm(), "--pose", "0,0,1,0,0,0,0", "--png", png.toString()},
            {"--urdf", arm(), "--png", png.toString(), "--gif", png.toString()},
            {"--urdf", arm(), "--frames", "10", "--png", png.toString()},
            {"--urdf", arm(), "--tip", "tool0", "--pose", "0,0,1,1,0,0,0", "--pose", "0,0,1,1,0,0,0", "--png",
                    png.toString()},
            {"--urdf", arm(), "--balance", "--png", png.toString()},
            {"--urdf", arm(), "--hold", "tool0", "--balance", "--png", png.toString()},
            {"--urdf", arm(), "--hold", "elbow", "--png", png.toString()},
            {"--urdf", arm(), "--hold", "tool0", "--foot", "0.2", "--png", png.toString()},
            {"--urdf", arm(), "--png", png.toString(), "--urdf", arm()},
            {"--urdf", arm(), "--collision", "--collision", "--png", png.toString()},
            {"--urdf"},
        };
        String[] said = {"--urdf " + folder.resolve("none.urdf") + ": no such file", "no_such_link",
            "--joints takes 6 values", "--joints value 1 (joint1) is 9.0, outside its limits",
                    "--pose takes x,y,z,qw,qx,qy,qz",
            "non-zero quaternion", "--png and --gif", "--frames goes with --gif", "--pose is given 2 times",
            "--balance needs the contacts to stand on", "--balance needs the links' masses",
            "--hold elbow is not one of the tips", "--foot takes L,W", "--urdf is given twice",
            "--collision is given twice", "--urdf needs a value"};
        for (int i = 0; i < cases.length; i++) {
            Run run = run(cases[i]);
            assertEquals(2, run.status(), String.join(" ", cases[i]));
            assertTrue(run.err().startsWith("iksolver: ") && run.err().contains(said[i]), i + ": " + run.err());
            assertTrue(run.err().endsWith(ViewerCommand.HINT + System.lineSeparator()), run.err());
        }
        assertTrue(Files.notExists(png), "nothing written");
        Run help = run("--urdf", arm(), "--help");
        assertEquals(0, help.status());
        assertTrue(help.out().contains("--package-path"));
    }

    @Test
    void theWholeRobotByDefaultAtItsLimbsEndsAndCollisionGeometryOnRequest() throws Exception {
        Path png = folder.resolve("whole.png");
        Run whole = run("--urdf", arm(), "--png", png.toString(), "--collision");
        assertEquals(0, whole.status(), whole.err());
        // The limbs' ends are the tips: the tool frame, not the sensor frame on the upper arm.
        assertTrue(whole.out().lines().anyMatch(line -> line.startsWith("tool0 ")), whole.out());
        assertTrue(whole.out().lines().noneMatch(line -> line.startsWith("sensor_link")), whole.out());
        assertEquals("", whole.err(), "every collision mesh read");
    }
}
