package io.github.iksolver.viewer.app;

import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.JmhDefaults;
import io.github.iksolver.testing.LargeObj;
import io.github.iksolver.viewer.Camera;
import io.github.iksolver.viewer.FrameBuffer;
import io.github.iksolver.viewer.Mesh;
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
import java.util.concurrent.TimeUnit;

/**
 * The viewer on one thread: the demo frame at 800 × 600, a 100,000-triangle mesh at 800 × 600, and
 * loading a generated 50 MB OBJ file.
 */
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class ViewerBenchmark extends JmhDefaults {
    /** The size of the generated OBJ file. */
    public static final long OBJ_BYTES = 50L * 1000 * 1000;

    private DemoScene scene;
    private Camera camera;
    private Mesh sphere;
    private Path obj;

    @Setup(Level.Trial)
    public void setUp() throws IOException {
        scene = new DemoScene();
        scene.setTarget(new Point3Df(-2, 0, -3));
        scene.settle(1000);
        camera = new Camera((float) Math.toRadians(70), 800f / 600, 0.4f, 100);
        camera.setViewport(800, 600);
        camera.lookAt(new Point3Df(0, 1, 3.2f), Point3Df.ORIGIN);
        sphere = Primitives.sphere(250, 201);
        obj = Files.createTempFile("iksolver-benchmark", ".obj");
        LargeObj.write(obj, OBJ_BYTES);
    }

    @TearDown(Level.Trial)
    public void tearDown() throws IOException {
        Files.deleteIfExists(obj);
    }

    @Benchmark
    public FrameBuffer demoFrame() {
        return scene.render();
    }

    @Benchmark
    public FrameBuffer hundredThousandTriangles() {
        camera.clear(0);
        camera.drawMesh(sphere, Matrix4f.identity());
        return camera.getRenderTarget();
    }

    @Benchmark
    @BenchmarkMode(Mode.SingleShotTime)
    @Warmup(iterations = 3)
    @Measurement(iterations = 5)
    public Mesh loadFiftyMegabyteObj() throws IOException {
        return Mesh.load(obj);
    }
}
