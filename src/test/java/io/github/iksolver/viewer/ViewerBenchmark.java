package io.github.iksolver.viewer;

import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.JmhDefaults;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.Warmup;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.TearDown;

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
        sphere = sphere(250, 201);
        obj = Files.createTempFile("iksolver-benchmark", ".obj");
        LargeObj.write(obj, OBJ_BYTES);
    }

    @TearDown(Level.Trial)
    public void tearDown() throws IOException {
        Files.deleteIfExists(obj);
    }

    /** A UV sphere of radius 1 with 2 · slices · (stacks - 1) triangles. */
    static Mesh sphere(int slices, int stacks) {
        float[] positions = new float[3 * (slices * (stacks - 1) + 2)];
        int p = 0;
        for (int i = 1; i < stacks; i++) {
            double theta = Math.PI * i / stacks;
            for (int j = 0; j < slices; j++) {
                double phi = 2 * Math.PI * j / slices;
                positions[p++] = (float) (Math.sin(theta) * Math.cos(phi));
                positions[p++] = (float) Math.cos(theta);
                positions[p++] = (float) (Math.sin(theta) * Math.sin(phi));
            }
        }
        int north = p / 3;
        positions[p + 1] = 1;
        int south = north + 1;
        positions[p + 4] = -1;
        int[] triangles = new int[3 * 2 * slices * (stacks - 1)];
        int t = 0;
        for (int j = 0; j < slices; j++) {
            int next = (j + 1) % slices;
            triangles[t++] = north;
            triangles[t++] = next;
            triangles[t++] = j;
            for (int i = 0; i + 2 < stacks; i++) {
                int a = i * slices + j;
                int b = i * slices + next;
                int c = (i + 1) * slices + j;
                int d = (i + 1) * slices + next;
                triangles[t++] = a;
                triangles[t++] = b;
                triangles[t++] = d;
                triangles[t++] = a;
                triangles[t++] = d;
                triangles[t++] = c;
            }
            int last = (stacks - 2) * slices;
            triangles[t++] = south;
            triangles[t++] = last + j;
            triangles[t++] = last + next;
        }
        return Mesh.fromTriangles(positions, java.util.Arrays.copyOf(triangles, t));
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
