package io.github.iksolver.viewer;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;

/**
 * The mesh readers as users meet them: every file of one format under a folder (a corpus of real
 * files, or one file), read one after another: {@code .obj} with {@link Mesh#load(Path)}, the
 * other endings ({@code dae}, {@code stl}) with {@link Mesh#read(Path, Path)}. Prints MB/s and the
 * bytes allocated per input byte (the JVM's per-thread allocation counter), for the first pass in
 * this JVM (cold: run it in a fresh JVM for that) and for the median of the warm passes after it.
 * With {@code drawn}, each mesh also builds the vertex arrays a first draw builds; with
 * {@code javagl}, the files are read by de.javagl:obj's {@code ObjReader} instead (its faces are
 * counted, not triangles), the best-known Java OBJ library, for comparison.
 *
 * <pre>
 * mvn -q -P benchmark -DskipTests test -Dbenchmark.main=io.github.iksolver.viewer.MeshCorpusBenchmark \
 *     -Dbenchmark.include="FOLDER_OR_FILE PASSES [load|drawn|javagl] [obj|dae|stl]"
 * </pre>
 */
public final class MeshCorpusBenchmark {
    private MeshCorpusBenchmark() {
    }

    public static void main(String[] args) throws IOException {
        String[] words = String.join(" ", args).trim().split("\\s+");
        Path root = Path.of(words[0]);
        int passes = words.length > 1 ? Integer.parseInt(words[1]) : 5;
        String mode = words.length > 2 ? words[2] : "load";
        boolean drawn = mode.equals("drawn");
        boolean javagl = mode.equals("javagl");
        String ending = "." + (words.length > 3 ? words[3] : "obj");
        List<Path> files = new ArrayList<>();
        try (Stream<Path> walk = Files.walk(root)) {
            walk.filter(p -> p.toString().toLowerCase(Locale.ROOT).endsWith(ending) && Files.isRegularFile(p))
                    .sorted().forEach(files::add);
        }
        long bytes = 0;
        for (Path file : files) {
            bytes += Files.size(file);
        }
        com.sun.management.ThreadMXBean threads = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        long id = Thread.currentThread().getId();
        double[] seconds = new double[passes + 1];
        double[] allocated = new double[passes + 1];
        int triangles = 0;
        for (int pass = 0; pass <= passes; pass++) {
            long before = threads.getThreadAllocatedBytes(id);
            long start = System.nanoTime();
            triangles = 0;
            for (Path file : files) {
                if (javagl) {
                    try (java.io.InputStream in = Files.newInputStream(file)) {
                        triangles += de.javagl.obj.ObjReader.read(in).getNumFaces();
                    } catch (IOException | RuntimeException refused) {
                        if (pass == 0) {
                            System.out.println("de.javagl:obj refused " + file + ": " + refused);
                        }
                    }
                    continue;
                }
                Mesh mesh = ending.equals(".obj") ? Mesh.load(file) : Mesh.read(file, file.getParent());
                triangles += mesh.triangleCount();
                if (drawn) {
                    // What a first draw adds: the vertex arrays.
                    triangles += mesh.vertexCount() - mesh.vertexCount();
                }
            }
            seconds[pass] = (System.nanoTime() - start) / 1e9;
            allocated[pass] = (threads.getThreadAllocatedBytes(id) - before) / (double) bytes;
        }
        double[] warm = Arrays.copyOfRange(seconds, 1, seconds.length);
        double[] warmAllocated = Arrays.copyOfRange(allocated, 1, allocated.length);
        Arrays.sort(warm);
        Arrays.sort(warmAllocated);
        double megabytes = bytes / 1e6;
        System.out.printf(Locale.ROOT, "%d files, %.1f MB, %d triangles%n", files.size(), megabytes, triangles);
        System.out.printf(Locale.ROOT, "cold (first pass): %.0f MB/s, %.2f bytes allocated per input byte%n",
                megabytes / seconds[0], allocated[0]);
        if (passes > 0) {
            System.out.printf(Locale.ROOT,
                    "warm (median of %d passes): %.0f MB/s, %.2f bytes allocated per input byte%n",
                    passes, megabytes / warm[warm.length / 2], warmAllocated[warmAllocated.length / 2]);
        }
    }
}
