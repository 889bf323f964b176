package io.github.iksolver.viewer;

import io.github.iksolver.testing.Mutations;
import io.github.iksolver.testing.Robots;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.statistics.Statistics;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Mutated COLLADA, as a fuzzer makes it from the meshed arm's wrist (materials, shared vertices,
 * normals per corner, a polylist): whatever the bytes, reading either refuses them with a
 * {@link ColladaFormatException} naming the file, or gives a mesh that is safe to draw.
 */
class ColladaFuzzTest {
    private static final byte[] SEED = seed();
    private static final byte[] ALPHABET = " \n<>/=\"#&;-.e0123456789pvi".getBytes(StandardCharsets.US_ASCII);

    private static byte[] seed() {
        try {
            return Files.readAllBytes(Robots.meshedArm().getParent().getParent().resolve("meshes/visual/wrist.dae"));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @Property(tries = 2000, seed = "20261218")
    void mutatedFilesAreRefusedOrSafeToDraw(@ForAll long mutation, @ForAll @IntRange(min = 1, max = 8) int edits)
            throws IOException {
        Path file = Files.createTempFile("fuzz", ".dae");
        try {
            Files.write(file, Mutations.mutate(SEED, ALPHABET, new Random(mutation), edits));
            Mesh mesh;
            try {
                mesh = Mesh.read(file, file.getParent());
            } catch (ColladaFormatException refused) {
                assertTrue(refused.getMessage().startsWith(file.toString()), refused.getMessage());
                Statistics.collect("refused");
                return;
            }
            Statistics.collect("read");
            // Most edits break the XML; 8% of these mutants read. A property passing because all were refused would
            // test nothing of the drawing.
            Statistics.coverage(coverage -> coverage.check("read").percentage(p -> p >= 4));
            MeshAccess.assertSafeToDraw(mesh);
        } finally {
            Files.delete(file);
        }
    }
}
