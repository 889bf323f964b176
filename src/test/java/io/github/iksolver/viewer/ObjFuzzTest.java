package io.github.iksolver.viewer;

import io.github.iksolver.testing.Mutations;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.statistics.Statistics;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Mutated OBJ text, as a fuzzer makes it: whatever the bytes, loading either refuses them with an
 * {@link ObjFormatException} (an IOException) or gives a mesh that is safe to draw: every position,
 * normal and colour finite, normals of unit length, every triangle's indices in range.
 */
class ObjFuzzTest {
    private static final String SEED = String.join("\n",
            "# a cube with materials, normals, texture coordinates and a smoothing group",
            "mtllib cube.mtl", "o cube", "v -1 -1 -1", "v 1 -1 -1", "v 1 1 -1", "v -1 1 -1", "v -1 -1 1", "v 1 -1 1",
            "v 1 1 1", "v -1 1 1", "vt 0 0", "vt 1 0", "vt 1 1", "vn 0 0 -1", "vn 0 0 1", "usemtl red", "s 1",
            "f 1/1/1 2/2/1 3/3/1 4/1/1", "f 5//2 8//2 7//2 6//2", "s off", "f 1 5 6 2", "f -1 -2 -3", "usemtl none",
            "f 4 3 7 8", "f 1 4 8 5 \\", "  ", "v 1e-3 -2.5E+2 .5", "f 2 6 7 3", "");
    private static final byte[] ALPHABET = " \t\n\r/\\#-+.eE0123456789vnftsuo".getBytes(StandardCharsets.US_ASCII);

    @Property(tries = 3000, seed = "20261214")
    void mutatedFilesAreRefusedOrSafeToDraw(@ForAll long mutation, @ForAll @IntRange(min = 1, max = 12) int edits)
            throws IOException {
        Path folder = Files.createTempDirectory("obj-fuzz");
        try {
            Files.writeString(folder.resolve("cube.mtl"), "newmtl red\nKd 1 0 0\n");
            Path file = folder.resolve("fuzz.obj");
            Files.write(file, Mutations.mutate(SEED.getBytes(StandardCharsets.US_ASCII), ALPHABET, new Random(mutation),
                    edits));
            Mesh mesh;
            try {
                mesh = Mesh.load(file);
            } catch (ObjFormatException refused) {
                assertTrue(refused.getLineNumber() >= 0 && refused.getMessage().contains("fuzz.obj"),
                        refused.getMessage());
                countAccepted(false);
                return;
            }
            countAccepted(true);
            MeshAccess.assertSafeToDraw(mesh);
            Bounds bounds = mesh.bounds();
            assertTrue(Float.isFinite(bounds.min().getX()) && Float.isFinite(bounds.max().getZ()));
        } finally {
            try (var files = Files.list(folder)) {
                for (Path p : (Iterable<Path>) files::iterator) {
                    Files.delete(p);
                }
            }
            Files.delete(folder);
        }
    }

    /**
     * Counts a mutant as read or refused, and requires enough of them read: a property that passed
     * because every mutant was refused would test nothing of the drawing.
     */
    private static void countAccepted(boolean accepted) {
        Statistics.collect(accepted ? "read" : "refused");
        Statistics.coverage(coverage -> coverage.check("read").percentage(p -> p >= LEAST_READ_PERCENT));
    }

    /** At least this share of the mutants must read: the seeds read 5 to 9% (jqwik prints the share). */
    private static final double LEAST_READ_PERCENT = 3;
}
