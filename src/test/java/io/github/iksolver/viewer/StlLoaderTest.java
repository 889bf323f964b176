package io.github.iksolver.viewer;

import io.github.iksolver.testing.Robots;
import io.github.iksolver.testing.StlFiles;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.ByteArrayOutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

/** STL, binary and ASCII, as files give it: by byte counts, the 'solid' header trap, and hostile bytes. */
class StlLoaderTest {
    @TempDir
    Path folder;

    private static final StlFormat STL = new StlFormat();

    private Mesh load(String name, byte[] bytes) throws Exception {
        Path file = folder.resolve(name);
        Files.write(file, bytes);
        return STL.read(file, folder);
    }

    private static final float[] TRIANGLE = {0, 0, 0, 1, 0, 0, 0, 1, 0};

    @Test
    void aBinaryFileWhoseHeaderSaysSolidIsReadAsBinaryByItsSize() throws Exception {
        Mesh mesh = load("solid.stl", StlFiles.binary("solid exported by a CAD tool", 3, TRIANGLE));
        assertEquals(3, mesh.triangleCount());
        assertEquals(9, mesh.positionCount());
        assertEquals(0, mesh.bounds().min().getX());
        assertEquals(3, mesh.bounds().max().getX(), "the last copy shifted by 2, plus 1");
        assertTrue(mesh.warnings().isEmpty());
        // Flat shading by the winding: +z for a counter-clockwise triangle in the x-y plane.
        assertEquals(1, mesh.normals()[2], 1e-6);
    }

    @Test
    void theShippedFilesHaveTheTriangleCountsTheirSizesSay() throws Exception {
        Path meshes = Robots.meshedArm().getParent().getParent().resolve("meshes");
        for (String name : new String[] {"visual/upper_arm.stl", "collision/shoulder.stl", "collision/wrist.stl"}) {
            Path file = meshes.resolve(name);
            Mesh mesh = STL.read(file, meshes);
            assertEquals((Files.size(file) - 84) / 50, mesh.triangleCount(), name);
        }
        Mesh ascii = STL.read(meshes.resolve("visual/forearm_mm.stl"), meshes);
        assertEquals(12, ascii.triangleCount(), "a box");
        assertEquals(-30, ascii.bounds().min().getX(), 1e-4, "millimetres, as written");
        assertEquals(350, ascii.bounds().max().getZ(), 1e-3);
    }

    @Test
    void aBinaryFileWithAZeroOrWrongCountIsReadByItsSize() throws Exception {
        byte[] zero = StlFiles.binary("binary", 5, TRIANGLE);
        ByteBuffer.wrap(zero).order(ByteOrder.LITTLE_ENDIAN).putInt(80, 0);
        Mesh counted = load("zero.stl", zero);
        assertEquals(5, counted.triangleCount());
        assertTrue(counted.warnings().get(0).detail().contains("declares 0 triangles but holds 5"));

        byte[] solid = StlFiles.binary("solid part", 6, TRIANGLE);
        ByteBuffer.wrap(solid).order(ByteOrder.LITTLE_ENDIAN).putInt(80, 7);
        Mesh wrong = load("wrong.stl", solid);
        assertEquals(6, wrong.triangleCount(), "not text after all: read by its size");
        assertTrue(wrong.warnings().get(0).detail().contains("declares 7 triangles but holds 6"));
    }

    @Test
    void asciiInAnyCaseAndSpacingWithSeveralSolidsAndAPolygonFanned() throws Exception {
        String text = "  SOLID one\r\n"
                + "facet normal 0 0 1\n outer loop\n\tvertex 0 0 0\n vertex 1 0 0\n vertex 1 1 0\n vertex 0 1 0\n"
                + " endloop\n endfacet\nendsolid one\n"
                + "solid two\nFacet Normal 0 0 0 Outer Loop Vertex 0 0 1 Vertex 1e0 0 1 Vertex 0 1 1 EndLoop EndFacet"
                + "\nendsolid\n";
        Mesh mesh = load("ascii.stl", text.getBytes(StandardCharsets.US_ASCII));
        assertEquals(3, mesh.triangleCount(), "a quad fanned into two, then one more");
        assertEquals(1, mesh.bounds().max().getZ());
    }

    @Test
    void truncatedTrailingAndMalformedFilesNameTheOffset() throws Exception {
        byte[] whole = StlFiles.binary("binary", 4, TRIANGLE);
        StlFormatException truncated = assertThrows(StlFormatException.class,
                () -> load("truncated.stl", java.util.Arrays.copyOf(whole, whole.length - 10)));
        assertEquals(84 + 3 * 50, truncated.getOffset(), "after the last whole triangle");
        assertTrue(truncated.getMessage().contains("declares 4 triangles"), truncated.getMessage());

        ByteArrayOutputStream longer = new ByteArrayOutputStream();
        longer.write(whole);
        longer.write(new byte[7]);
        Mesh trailing = load("trailing.stl", longer.toByteArray());
        assertEquals(4, trailing.triangleCount());
        assertEquals(MeshWarning.Kind.TRAILING_DATA, trailing.warnings().get(0).kind());

        String bad = "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 zero 0\n";
        StlFormatException number = assertThrows(StlFormatException.class,
                () -> load("bad.stl", bad.getBytes(StandardCharsets.US_ASCII)));
        assertEquals(bad.indexOf("zero"), number.getOffset());
        assertTrue(number.getMessage().contains(":5 ") && number.getMessage().contains("'zero'"), number.getMessage());

        StlFormatException keyword = assertThrows(StlFormatException.class, () -> load("keyword.stl",
                "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n".getBytes(
                        StandardCharsets.US_ASCII)));
        assertTrue(keyword.getMessage().contains("at least three vertices"), keyword.getMessage());
        assertThrows(StlFormatException.class, () -> load("empty.stl", new byte[0]));
        assertThrows(StlFormatException.class, () -> load("short.stl", new byte[40]));
        StlFormatException open = assertThrows(StlFormatException.class,
                () -> load("open.stl", "solid x\n".getBytes(StandardCharsets.US_ASCII)));
        assertTrue(open.getMessage().contains("endsolid"), open.getMessage());
    }

    @Test
    void aTriangleWithANonFiniteCoordinateIsLeftOutWithAWarning() throws Exception {
        byte[] bytes = StlFiles.binary("binary", 3, TRIANGLE);
        ByteBuffer.wrap(bytes).order(ByteOrder.LITTLE_ENDIAN).putFloat(84 + 50 + 12 + 4, Float.NaN);
        Mesh mesh = load("nan.stl", bytes);
        assertEquals(2, mesh.triangleCount());
        assertEquals(MeshWarning.Kind.FACE_WITH_NON_FINITE_VERTEX, mesh.warnings().get(0).kind());

        String text = "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\n"
                + "vertex 1e39 1 0\nendloop\nendfacet\nendsolid x\n";
        Mesh ascii = load("overflow.stl", text.getBytes(StandardCharsets.US_ASCII));
        assertEquals(0, ascii.triangleCount(), "the whole facet, not the half fanned before the bad corner");
        assertFalse(ascii.warnings().isEmpty());
    }

    /**
     * Mutated shipped files: each read, or refused with an StlFormatException; never anything else, never a non-finite
     * position.
     */
    @Test
    void mutatedFilesAreReadOrRefusedCleanly() throws Exception {
        Path meshes = Robots.meshedArm().getParent().getParent().resolve("meshes");
        byte[][] seeds = {Files.readAllBytes(meshes.resolve("visual/forearm_mm.stl")),
            Files.readAllBytes(meshes.resolve("collision/wrist.stl"))};
        Random random = new Random(2026);
        int refused = 0;
        for (int trial = 0; trial < 400; trial++) {
            byte[] bytes = seeds[trial % 2].clone();
            int edits = 1 + random.nextInt(8);
            for (int e = 0; e < edits; e++) {
                int at = random.nextInt(bytes.length);
                switch (random.nextInt(3)) {
                    case 0 -> bytes[at] = (byte) random.nextInt(256);
                    case 1 -> bytes = java.util.Arrays.copyOf(bytes, Math.max(1, at));
                    default -> bytes[at] = (byte) "0123456789.-eE \nsolidfacet"
                            .charAt(random.nextInt(26));
                }
            }
            try {
                Mesh mesh = load("fuzz.stl", bytes);
                float[] positions = mesh.positions();
                for (float p : positions) {
                    if (!Float.isFinite(p)) {
                        fail("trial " + trial + ": a non-finite position was kept");
                    }
                }
            } catch (StlFormatException expected) {
                refused++;
            }
        }
        assertTrue(refused > 0 && refused < 400, "some refused, some read: " + refused);
    }
}
