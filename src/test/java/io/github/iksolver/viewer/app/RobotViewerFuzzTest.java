package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.UrdfException;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

/**
 * The meshed arm's URDF mutated as a fuzzer would (hostile numbers in origins, sizes, scales and
 * colours; stray bytes): loading it is refused with a message, or the robot loads, frames and
 * draws, its problems said as warnings; never another exception.
 */
class RobotViewerFuzzTest {
    @TempDir
    Path folder;

    private static final String[] HOSTILE = {"1e39", "-1e39", "nan", "inf", "-inf", "1e30", "-1e30", "-0", "0", "1e-45",
        "3.4028235e38", "-1", "1e300", "7e-320", "x"};
    private static final Pattern NUMBER = Pattern.compile("-?[0-9]+(\\.[0-9]+)?(e-?[0-9]+)?");

    private Path copyArm() throws Exception {
        Path source = Robots.meshedArm().getParent().getParent();
        Path target = folder.resolve("meshed_arm");
        try (Stream<Path> files = Files.walk(source)) {
            for (Path file : files.toList()) {
                Path copy = target.resolve(source.relativize(file).toString());
                if (Files.isDirectory(file)) {
                    Files.createDirectories(copy);
                } else {
                    Files.copy(file, copy);
                }
            }
        }
        return target.resolve("urdf/meshed_arm.urdf");
    }

    @Test
    void mutatedRobotsAreRefusedOrDrawn() throws Exception {
        Path urdf = copyArm();
        String original = Files.readString(urdf);
        List<int[]> numbers = new ArrayList<>();
        Matcher matcher = NUMBER.matcher(original);
        while (matcher.find()) {
            numbers.add(new int[] {matcher.start(), matcher.end()});
        }
        Random random = new Random(20261217);
        int drawn = 0;
        for (int trial = 0; trial < 300; trial++) {
            StringBuilder text = new StringBuilder(original);
            int edits = 1 + random.nextInt(4);
            // Replace numbers from the end backwards, so that earlier offsets stay valid.
            List<int[]> chosen = new ArrayList<>();
            for (int e = 0; e < edits; e++) {
                chosen.add(numbers.get(random.nextInt(numbers.size())));
            }
            chosen.sort((a, b) -> b[0] - a[0]);
            int last = Integer.MAX_VALUE;
            for (int[] span : chosen) {
                if (span[1] <= last) {
                    text.replace(span[0], span[1], HOSTILE[random.nextInt(HOSTILE.length)]);
                    last = span[0];
                }
            }
            if (random.nextInt(4) == 0) {
                text.setCharAt(random.nextInt(text.length()), (char) (' ' + random.nextInt(95)));
            }
            Files.writeString(urdf, text, StandardCharsets.UTF_8);
            // And a mesh with hostile coordinates: huge, tiny, infinite, not a number.
            Path mesh = urdf.getParent().resolveSibling("meshes/visual/upper_arm.stl");
            byte[] bytes = Files.readAllBytes(mesh);
            if (random.nextInt(3) == 0) {
                java.nio.ByteBuffer buffer = java.nio.ByteBuffer.wrap(bytes).order(java.nio.ByteOrder.LITTLE_ENDIAN);
                float[] floats = {3e38f, -3e38f, Float.POSITIVE_INFINITY, Float.NaN, 1e-45f, 1e13f};
                buffer.putFloat(84 + 12 + 4 * random.nextInt(9), floats[random.nextInt(floats.length)]);
                Files.write(mesh, bytes);
            }
            RobotScene scene;
            try {
                scene = RobotScene.load(urdf, null, List.of(), List.of(), false);
            } catch (UrdfException | IllegalArgumentException refused) {
                assertTrue(refused.getMessage() != null && !refused.getMessage().isEmpty(), "trial " + trial);
                continue;
            } catch (RuntimeException e) {
                fail("trial " + trial + ": " + e + "\n" + text, e);
                return;
            }
            try {
                scene.frameView(List.of());
                scene.render();
                scene.step();
                List<Point3Df> shown = new ArrayList<>();
                scene.addShown(shown);
                scene.hudLines(false);
                drawn++;
            } catch (RuntimeException e) {
                fail("trial " + trial + " loaded but did not draw: " + e + "\n" + text, e);
            }
        }
        assertTrue(drawn > 50, "many mutants still draw: " + drawn);
    }
}
