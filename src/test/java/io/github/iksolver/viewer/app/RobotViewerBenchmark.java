package io.github.iksolver.viewer.app;

import io.github.iksolver.testing.JmhDefaults;
import io.github.iksolver.testing.LargeRobot;
import io.github.iksolver.testing.Robots;
import io.github.iksolver.viewer.FrameBuffer;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

/**
 * The robot viewer on one thread: a frame of a 200,000-triangle robot at 800 × 600 (without and
 * with the window's 2 × 2 anti-aliasing), a frame of the meshed test arm, and loading a robot
 * with 20 MB of STL meshes (its URDF and every mesh, then also its first frame).
 */
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class RobotViewerBenchmark extends JmhDefaults {
    /** Eight links of 25,000 triangles: 200,000, in 10 MB of binary STL. */
    static final int RENDER_LINKS = 8;
    /** Sixteen links of 25,000 triangles: 400,000, in 20.0 MB of binary STL. */
    static final int LOAD_LINKS = 16;
    static final int TRIANGLES_PER_LINK = 25_000;

    private Path folder;
    private Path loadUrdf;
    private RobotScene large;
    private RobotScene largeAntiAliased;
    private RobotScene arm;

    @Setup(Level.Trial)
    public void setUp() throws IOException {
        folder = Files.createTempDirectory("iksolver-robot-benchmark");
        Path render = LargeRobot.write(folder.resolve("render"), RENDER_LINKS, TRIANGLES_PER_LINK);
        loadUrdf = LargeRobot.write(folder.resolve("load"), LOAD_LINKS, TRIANGLES_PER_LINK);
        large = RobotScene.load(render, null, List.of(), List.of(), false);
        large.camera().setSupersampling(1);
        large.setJointValues(new double[] {0.4, 0.5, -0.3, 0.6, 0.2, -0.4, 0.3});
        large.frameView(List.of());
        largeAntiAliased = RobotScene.load(render, null, List.of(), List.of(), false);
        arm = RobotScene.load(Robots.meshedArm(), null, List.of("tool0"), List.of(), false);
        if (large.shapes().triangleCount() != RENDER_LINKS * TRIANGLES_PER_LINK) {
            throw new IllegalStateException("the render robot has " + large.shapes().triangleCount() + " triangles");
        }
    }

    @TearDown(Level.Trial)
    public void tearDown() throws IOException {
        try (Stream<Path> files = Files.walk(folder)) {
            for (Path file : files.sorted(Comparator.reverseOrder()).toList()) {
                Files.delete(file);
            }
        }
    }

    @Benchmark
    public FrameBuffer twoHundredThousandTriangles() {
        return large.render();
    }

    @Benchmark
    public FrameBuffer twoHundredThousandTrianglesAntiAliased() {
        return largeAntiAliased.render();
    }

    @Benchmark
    public FrameBuffer meshedArmFrameWithAStep() {
        arm.step();
        return arm.render();
    }

    @Benchmark
    @BenchmarkMode(Mode.SingleShotTime)
    @Warmup(iterations = 3)
    @Measurement(iterations = 8)
    public RobotScene loadTwentyMegabytesOfMeshes() throws IOException {
        return RobotScene.load(loadUrdf, null, List.of(), List.of(), false);
    }

    @Benchmark
    @BenchmarkMode(Mode.SingleShotTime)
    @Warmup(iterations = 3)
    @Measurement(iterations = 8)
    public FrameBuffer loadTwentyMegabytesAndDrawTheFirstFrame() throws IOException {
        return RobotScene.load(loadUrdf, null, List.of(), List.of(), false).render();
    }
}
