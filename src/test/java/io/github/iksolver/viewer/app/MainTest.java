package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.ChildJvm;
import io.github.iksolver.viewer.Main;
import io.github.iksolver.viewer.ScreenPoint;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class MainTest {
    @TempDir
    Path folder;

    private static final byte[] PNG_SIGNATURE = {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

    private String run(String... args) throws IOException {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        ViewerCommand.run(ViewerCommand.Options.parse(args), new PrintStream(bytes, true, StandardCharsets.UTF_8));
        return bytes.toString(StandardCharsets.UTF_8);
    }

    @Test
    void pngWithATargetShowsTheArmAtRestAtIt() throws IOException {
        Path file = folder.resolve("out/frame.png");
        String said = run("--png", file.toString(), "--target", "-2,0,-3");
        assertTrue(said.contains(file.toAbsolutePath().toString()), said);
        byte[] bytes = Files.readAllBytes(file);
        assertTrue(bytes.length > 1000, "a real image: " + bytes.length + " bytes");
        assertArrayEquals(PNG_SIGNATURE, Arrays.copyOf(bytes, 8));
        BufferedImage image = ImageIO.read(file.toFile());
        assertEquals(800, image.getWidth());
        assertEquals(600, image.getHeight());
        // Checked against the geometry, not against a second rendering: where the camera projects
        // the target, the arm's bones and an empty corner of the view.
        DemoScene scene = new DemoScene();
        scene.setTarget(new Point3Df(-2, 0, -3));
        scene.settle(2000);
        scene.frameView(List.of());
        JointSystem arm = scene.arm();
        assertTrue(arm.getEndEffectorPos().distance(scene.target()) <= arm.getTolerance(),
                "the arm rests at the target");
        ScreenPoint target = scene.camera().project(scene.target());
        assertEquals(DemoScene.TARGET, image.getRGB(target.pixelX(), target.pixelY()) & 0xFFFFFF, "the target marker");
        for (int i = 0; i < arm.getNumJoints(); i++) {
            Point3Df start = arm.getJointPos(i);
            Point3Df end = i + 1 < arm.getNumJoints() ? arm.getJointPos(i + 1) : arm.getEndEffectorPos();
            Point3Df middle = Point3Df.of((start.getX() + end.getX()) / 2, (start.getY() + end.getY()) / 2,
                    (start.getZ() + end.getZ()) / 2);
            ScreenPoint bone = scene.camera().project(middle);
            int rgb = image.getRGB(bone.pixelX(), bone.pixelY()) & 0xFFFFFF;
            assertNotEquals(DemoScene.BACKGROUND, rgb, "bone " + i + " is drawn at its projected middle");
        }
        assertEquals(DemoScene.BACKGROUND, image.getRGB(2, 2) & 0xFFFFFF, "the sky above the grid is the background");
    }

    @Test
    void pngSaysWhetherTheTargetWasReachedAndShowsATargetOutOfReach() throws IOException {
        Path file = folder.resolve("far.png");
        String said = run("--png", file.toString(), "--target", "12,0,9");
        assertTrue(said.contains("not reached: out of reach"), said);
        assertTrue(said.contains("error 8.00e+00"), "15 from the root, 7 of reach: " + said);
        DemoScene scene = new DemoScene();
        scene.setTarget(new Point3Df(12, 0, 9));
        scene.settle(2000);
        scene.frameView(List.of());
        ScreenPoint target = scene.camera().project(scene.target());
        assertTrue(target.x() > 0 && target.x() < 800 && target.y() > 0 && target.y() < 600, "in view: " + target);
        assertEquals(DemoScene.TARGET, ImageIO.read(file.toFile()).getRGB(target.pixelX(), target.pixelY()) & 0xFFFFFF);

        String reached = run("--png", folder.resolve("near.png").toString(), "--target", "-2,0,-3");
        assertTrue(reached.contains("reached; end effector"), reached);
    }

    @Test
    void hudDrawsThePanelIntoTheImage() throws IOException {
        Path plain = folder.resolve("plain.png");
        Path withHud = folder.resolve("hud.png");
        run("--png", plain.toString(), "--target", "-2,0,-3");
        run("--png", withHud.toString(), "--target", "-2,0,-3", "--hud");
        BufferedImage a = ImageIO.read(plain.toFile());
        BufferedImage b = ImageIO.read(withHud.toFile());
        int changed = 0;
        for (int y = 450; y < 590; y++) {
            for (int x = 10; x < 300; x++) {
                changed += a.getRGB(x, y) != b.getRGB(x, y) ? 1 : 0;
            }
        }
        assertTrue(changed > 2000, "the panel and its text in the bottom-left corner: " + changed + " pixels");
        assertEquals(a.getRGB(700, 20), b.getRGB(700, 20), "the rest untouched");
    }

    @Test
    void aGifStopsASecondAfterTheArmComesToRest() throws IOException {
        Path file = folder.resolve("rest.gif");
        String said = run("--gif", file.toString(), "--target", "1,0,-4");
        assertTrue(said.contains("reached"), said);
        DemoScene scene = new DemoScene();
        scene.setTarget(new Point3Df(1, 0, -4));
        int moving = scene.settle(ViewerCommand.DEFAULT_FRAMES);
        // Frame 0 is the start; the step of frame moving + 1 finds the arm at rest.
        int expected = moving + 1 + SceneImages.REST_FRAMES;
        assertTrue(said.contains("Recorded " + expected + " frames"), said);
        try (ImageInputStream in = ImageIO.createImageInputStream(file.toFile())) {
            ImageReader reader = ImageIO.getImageReaders(in).next();
            reader.setInput(in);
            int count = reader.getNumImages(true);
            assertEquals(expected, count);
            BufferedImage last = reader.read(count - 1);
            BufferedImage stillFrame = reader.read(count - SceneImages.REST_FRAMES);
            BufferedImage start = reader.read(0);
            assertTrue(samePixels(last, stillFrame), "still for the last second");
            assertTrue(!samePixels(last, start), "moving before");
        }
    }

    private static boolean samePixels(BufferedImage a, BufferedImage b) {
        for (int y = 0; y < a.getHeight(); y += 2) {
            for (int x = 0; x < a.getWidth(); x += 2) {
                if (a.getRGB(x, y) != b.getRGB(x, y)) {
                    return false;
                }
            }
        }
        return true;
    }

    @Test
    void gifRecordsTheRequestedFrames() throws IOException {
        Path file = folder.resolve("arm.gif");
        String said = run("--gif", file.toString(), "--frames", "5", "--target", "1,0,-4");
        assertTrue(said.contains("5 frames"), said);
        try (ImageInputStream in = ImageIO.createImageInputStream(file.toFile())) {
            ImageReader reader = ImageIO.getImageReaders(in).next();
            reader.setInput(in);
            assertEquals("gif", reader.getFormatName().toLowerCase());
            assertEquals(5, reader.getNumImages(true));
            BufferedImage first = reader.read(0);
            BufferedImage last = reader.read(4);
            assertEquals(800, first.getWidth());
            boolean moved = false;
            for (int y = 0; y < 600 && !moved; y += 3) {
                for (int x = 0; x < 800 && !moved; x += 3) {
                    moved = first.getRGB(x, y) != last.getRGB(x, y);
                }
            }
            assertTrue(moved, "the arm moves between the first and the last frame");
        }
    }

    @Test
    void withoutADisplayTheJarsDefaultRendersAFileAndSaysWhere() throws Exception {
        ChildJvm.Result demo = ChildJvm.run(folder,
                ChildJvm.onClassPath(List.of("-Djava.awt.headless=true"), Main.class.getName()));
        String said = demo.output();
        assertEquals(0, demo.status(), said);
        File file = folder.resolve(ViewerCommand.HEADLESS_FILE).toFile();
        assertTrue(said.contains(file.getAbsolutePath()), said);
        assertEquals(800, ImageIO.read(file).getWidth());
    }

    @Test
    void badOptionsAreRefusedWithAReason() {
        assertThrows(IllegalArgumentException.class, () -> ViewerCommand.Options.parse(new String[] {"--png"}));
        assertThrows(IllegalArgumentException.class, () -> ViewerCommand.Options.parse(new String[] {"--frames", "3"}));
        assertThrows(IllegalArgumentException.class, () -> ViewerCommand.Options.parse(new String[] {"--gif", "a",
                "--frames", "0"}));
        assertThrows(IllegalArgumentException.class, () -> ViewerCommand.Options.parse(new String[] {"--target",
                "1,2"}));
        assertThrows(IllegalArgumentException.class, () -> ViewerCommand.Options.parse(new String[] {"--target",
                "1,NaN,2"}));
        assertThrows(IllegalArgumentException.class, () -> ViewerCommand.Options.parse(new String[] {"--png", "a",
                "--gif", "b"}));
        assertThrows(IllegalArgumentException.class, () -> ViewerCommand.Options.parse(new String[] {"--colour",
                "red"}));
        ViewerCommand.Options options = ViewerCommand.Options.parse(new String[] {"--gif", "a.gif", "--target",
                "1, 0 ,-2"});
        assertEquals(new Point3Df(1, 0, -2), options.target());
        assertEquals(ViewerCommand.DEFAULT_FRAMES, options.frames());
        assertTrue(ViewerCommand.Options.parse(new String[] {"--help"}).help());
    }

    /** Runs the command line as main() does; returns the exit status, with what it printed. */
    private static int status(StringBuilder out, StringBuilder err, String... args) {
        ByteArrayOutputStream o = new ByteArrayOutputStream();
        ByteArrayOutputStream e = new ByteArrayOutputStream();
        int status = ViewerCommand.run(args, new PrintStream(o, true, StandardCharsets.UTF_8), new PrintStream(e, true,
                StandardCharsets.UTF_8));
        out.append(o.toString(StandardCharsets.UTF_8));
        err.append(e.toString(StandardCharsets.UTF_8));
        return status;
    }

    /** An error: status 2, one line naming the problem, then the one-line hint, and nothing on standard output. */
    private static String assertError(String... args) {
        StringBuilder out = new StringBuilder();
        StringBuilder err = new StringBuilder();
        assertEquals(2, status(out, err, args), err.toString());
        String[] lines = err.toString().split("\\R");
        assertEquals(2, lines.length, "one line and a hint: " + err);
        assertTrue(lines[0].startsWith("iksolver: "), lines[0]);
        assertEquals(ViewerCommand.HINT, lines[1]);
        assertEquals("", out.toString());
        return lines[0];
    }

    @Test
    void theCommandLineNeverReplacesAFolderOrAPipeAndSaysWhyInOneLine() throws Exception {
        Path empty = Files.createDirectory(folder.resolve("empty"));
        assertTrue(assertError("--png", empty.toString()).contains("--png " + empty), "names the option and value");
        assertTrue(Files.isDirectory(empty), "the folder is still there");
        assertTrue(assertError("--gif", empty.toString()).contains("folder"));
        assertTrue(Files.isDirectory(empty));

        Path pipe = folder.resolve("pipe");
        Process mkfifo = new ProcessBuilder("mkfifo", pipe.toString()).start();
        assertEquals(0, mkfifo.waitFor());
        assertTrue(assertError("--png", pipe.toString()).contains("not a regular file"));
        assertTrue(!Files.isRegularFile(pipe) && Files.exists(pipe), "the pipe is still a pipe");

        Path underFile = folder.resolve("plain.txt");
        Files.writeString(underFile, "text");
        assertTrue(assertError("--png", underFile.resolve("x.png").toString()).contains("not a folder"));
        assertEquals("text", Files.readString(underFile));

        try (java.util.stream.Stream<Path> left = Files.list(folder)) {
            assertTrue(left.noneMatch(p -> p.getFileName().toString().endsWith(".part")), "no temporary file left");
        }
    }

    @Test
    void anExistingImageIsReplacedWhole() throws IOException {
        Path file = folder.resolve("old.png");
        Files.writeString(file, "not a png yet");
        StringBuilder out = new StringBuilder();
        assertEquals(0, status(out, new StringBuilder(), "--png", file.toString()));
        assertArrayEquals(PNG_SIGNATURE, Arrays.copyOf(Files.readAllBytes(file), 8));
    }

    @Test
    void badValuesAndUnknownOptionsAreOneLineErrors() {
        assertTrue(assertError("--target", "1e39,0,0").contains("--target"));
        assertTrue(assertError("--target", "1,2").contains("--target"));
        assertTrue(assertError("--colour", "red").contains("unknown option --colour"));
        assertTrue(assertError("stray").contains("unknown option stray"));
        assertTrue(assertError("--frames", "x", "--gif", "a.gif").contains("--frames"));
        assertTrue(assertError("--png").contains("--png needs a value"));
        assertTrue(assertError("--target", "1,0,0", "--target", "2,0,0").contains("--target is given twice"));
        assertTrue(assertError("--hud", "--hud").contains("--hud is given twice"));
        StringBuilder out = new StringBuilder();
        assertEquals(0, status(out, new StringBuilder(), "--help"));
        assertTrue(out.toString().startsWith("usage:"), out.toString());
    }
}
