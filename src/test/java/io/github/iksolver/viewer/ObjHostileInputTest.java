package io.github.iksolver.viewer;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Assume;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.io.RandomAccessFile;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Collectors;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The OBJ loader against hostile and real-world input: exact numbers, contained file access, bounded work, leniency
 * with warnings.
 */
class ObjHostileInputTest {
    @TempDir
    Path folder;

    private static float parsed(String number) throws ObjFormatException {
        byte[] text = ("v " + number + " 0 0\n").getBytes(StandardCharsets.US_ASCII);
        ObjParser parser = new ObjParser(text, text.length, "n.obj",
                new MeshWarnings()).parse();
        return parser.positions.get(0);
    }

    private static void assertExact(String number) throws ObjFormatException {
        float expected = Float.parseFloat(number);
        float actual = parsed(number);
        assertEquals(Float.floatToRawIntBits(expected), Float.floatToRawIntBits(actual),
                number + ": expected " + expected + ", read " + actual);
    }

    private Path write(String name, String text) throws IOException {
        Path file = folder.resolve(name);
        Files.createDirectories(file.getParent());
        Files.writeString(file, text);
        return file;
    }

    private static List<MeshWarning.Kind> kinds(Mesh mesh) {
        return mesh.warnings().stream().map(MeshWarning::kind).collect(Collectors.toList());
    }

    @Test
    void negativeNumbersKeepTheirSignOnTheSlowPath() throws ObjFormatException {
        assertEquals(-0.70710677f, parsed("-0.7071067811865476"));
        assertEquals(-1e-30f, parsed("-1e-30"));
        assertEquals(-1e23f, parsed("-1e23"));
        assertEquals(-12345678901234567f, parsed("-12345678901234567"));
        assertEquals(-0.35355338f, parsed("-0.3535533845424652"));
    }

    @Test
    void everyBoundaryOfTheFastPathsMatchesTheJdk() throws ObjFormatException {
        String[] numbers = {"0", "-0", "+0.0", "1", "9999999", "10000000", "16777216", "16777217", "16777219",
            "33554433", "999999999999999", "1000000000000000", "9007199254740993", "1e10", "1e11", "1e-10",
            "1e-11", "1e22", "1e23", "1e-22", "1e-23", "1234567e10", "1234567e-10", "12345678e10",
            "123456789012345e22", "123456789012345e-22", "3.4028235e38", "3.4028236e38", "3.40282357e38",
            "3.5e38", "1e39", "1.4e-45", "7e-46", "1e-46", "1.17549435e-38", "1.1754942e-38", ".5", "5.", "0.1",
            "0.30000001192092896", "2.5", "0.000001", "00000000000000000000001", "1.000000000000000000001",
            "123456789012345678901234567890", "1e-400", "1e400", "4.9e-324"};
        for (String number : numbers) {
            assertExact(number);
            if (!number.startsWith("-")) {
                assertExact("-" + number.replace("+", ""));
            }
        }
    }

    @Provide
    Arbitrary<String> decimals() {
        Arbitrary<String> sign = Arbitraries.of("", "-", "+");
        Arbitrary<String> integer = Arbitraries.strings().withCharRange('0', '9').ofMinLength(0).ofMaxLength(20);
        Arbitrary<String> fraction = Arbitraries.strings().withCharRange('0', '9').ofMinLength(0).ofMaxLength(20);
        Arbitrary<String> exponent = Arbitraries.oneOf(Arbitraries.just(""),
                Arbitraries.integers().between(-60, 60).map(e -> (e % 2 == 0 ? "e" : "E") + e));
        Arbitrary<Boolean> dot = Arbitraries.of(true, false);
        return Combinators.combine(sign, integer, dot, fraction, exponent).as((s, i, d, f, e) -> {
            String digits = d ? i + "." + f : i + f;
            if (digits.replace(".", "").isEmpty()) {
                digits = "7";
            }
            return s + digits + e;
        });
    }

    @Property(tries = 20_000, seed = "20261214")
    void randomDecimalsReadAsFloatParseFloatDoes(@ForAll("decimals") String number) throws ObjFormatException {
        assertExact(number);
    }

    @Property(tries = 20_000, seed = "20261215")
    void everyFloatsShortestAndLongFormsReadBack(@ForAll int bits) throws ObjFormatException {
        float value = Float.intBitsToFloat(bits);
        Assume.that(Float.isFinite(value));
        assertExact(Float.toString(value));
        assertExact(Double.toString(value));
        assertExact(new java.math.BigDecimal(value).toPlainString());
    }

    @Test
    void materialLibrariesOutsideTheModelsFolderAreNeverRead() throws IOException {
        write("outside/evil.mtl", "newmtl red\nKd 1 0 0\n");
        Path obj = write("model/deep/m.obj", "mtllib ../../outside/evil.mtl\nmtllib /etc/passwd\nmtllib "
                + folder.resolve("outside/evil.mtl") + "\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        Mesh mesh = Mesh.load(obj);
        assertArrayEquals(MeshAssembler.DEFAULT_COLOUR, new float[] {mesh.colours()[0], mesh.colours()[1],
            mesh.colours()[2]}, "the colour was not taken from outside");
        assertEquals(List.of(MeshWarning.Kind.LIBRARY_OUTSIDE_FOLDER, MeshWarning.Kind.LIBRARY_OUTSIDE_FOLDER,
                MeshWarning.Kind.LIBRARY_OUTSIDE_FOLDER), kinds(mesh));
        assertTrue(mesh.warnings().get(0).detail().contains("../../outside/evil.mtl"), mesh.warnings().toString());
        assertEquals(2, mesh.warnings().get(1).line(), "the mtllib line");

        Files.createSymbolicLink(folder.resolve("model/deep/link.mtl"), folder.resolve("outside/evil.mtl"));
        Mesh linked = Mesh.load(write("model/deep/l.obj", "mtllib link.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\n"
                + "v 0 1 0\nf 1 2 3\n"));
        assertEquals(List.of(MeshWarning.Kind.LIBRARY_OUTSIDE_FOLDER), kinds(linked), "a link leading out");

        Mesh named = Mesh.load(obj, folder.resolve("model"));
        assertEquals(MeshWarning.Kind.LIBRARY_OUTSIDE_FOLDER, named.warnings().get(0).kind(),
                "still outside the folder the caller named");
        Mesh allowed = Mesh.load(write("model/deep/ok.obj", "mtllib ../../outside/evil.mtl\nusemtl red\nv 0 0 0\n"
                + "v 1 0 0\nv 0 1 0\nf 1 2 3\n"), folder);
        assertEquals(1f, allowed.colours()[0], "inside the caller's folder it is read");
        assertEquals(List.of(), allowed.warnings());
    }

    @Test
    void eachLibraryIsReadOnceAndOversizedFilesAreRefusedWithoutReadingThem() throws IOException {
        StringBuilder many = new StringBuilder("mtllib");
        for (int i = 0; i < 100_000; i++) {
            many.append(" missing.mtl");
        }
        Mesh mesh = Mesh.load(write("many.obj", many + "\nv 0 0 0\n"));
        assertEquals(List.of(MeshWarning.Kind.LIBRARY_MISSING), kinds(mesh), "looked for once");

        Path big = folder.resolve("big.mtl");
        try (RandomAccessFile file = new RandomAccessFile(big.toFile(), "rw")) {
            file.setLength(Mesh.MAX_LIBRARY_BYTES + 1);
        }
        assertEquals(List.of(MeshWarning.Kind.LIBRARY_TOO_LARGE), kinds(Mesh.load(write("b.obj", "mtllib big.mtl\n"))));

        Path huge = folder.resolve("huge.obj");
        try (RandomAccessFile file = new RandomAccessFile(huge.toFile(), "rw")) {
            file.setLength(Mesh.MAX_FILE_BYTES + 1);
        }
        ObjFormatException e = assertThrows(ObjFormatException.class, () -> Mesh.load(huge));
        assertTrue(e.getMessage().contains("larger than the limit"), e.getMessage());
        assertThrows(IOException.class, () -> Mesh.load(folder), "a folder is not a file");
    }

    @Test
    void byteOrderMarksUtf16AndContinuationsLoseNothing() throws IOException {
        String square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
        Mesh bom = Mesh.load(write("bom.obj", "\uFEFF" + square));
        assertEquals(4, bom.positionCount());
        assertEquals(2, bom.triangleCount());
        Path utf16 = folder.resolve("utf16.obj");
        Files.write(utf16, ("\uFEFF" + square).getBytes(StandardCharsets.UTF_16LE));
        Mesh decoded = Mesh.load(utf16);
        assertEquals(4, decoded.positionCount());
        assertEquals(2, decoded.triangleCount());
        Path bare = folder.resolve("bare16.obj");
        Files.write(bare, square.getBytes(StandardCharsets.UTF_16LE));
        ObjFormatException e = assertThrows(ObjFormatException.class, () -> Mesh.load(bare));
        assertTrue(e.getMessage().contains("UTF-16"), e.getMessage());

        Mesh continued = Mesh.load(write("c.obj", "v\\\n0 0 0\nv 1 0\\\n 0\nv 1 1\\\r\n0\nv 0 1 0\nf 1 2\\\n3\n"));
        assertEquals(4, continued.positionCount(), "no vertex dropped");
        assertEquals(1, continued.triangleCount());
        assertEquals(1f, continued.bounds().max().getX());
    }

    @Test
    void nonFiniteVerticesAndShortFacesAreKeptOutOfTheDrawingWithWarnings() throws IOException {
        Mesh mesh = Mesh.load(write("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan nan nan\nv 2 INF -Infinity\n"
                + "v 1e39 0 0\nf 1 2 3\nf 1 2 4\nf 1 5 3\nf 5 6\nf 1\n"));
        assertEquals(6, mesh.positionCount(), "every v line counts");
        assertEquals(1, mesh.triangleCount(), "only the finite face");
        assertEquals(new Bounds(new io.github.iksolver.math.Point3Df(0, 0, 0), new io.github.iksolver.math.Point3Df(1,
                1, 0)),
                mesh.bounds());
        for (float value : mesh.positions()) {
            assertTrue(Float.isFinite(value));
        }
        assertEquals(List.of(MeshWarning.Kind.NON_FINITE_VERTEX, MeshWarning.Kind.NON_FINITE_VERTEX,
                MeshWarning.Kind.NON_FINITE_VERTEX, MeshWarning.Kind.FACE_WITH_NON_FINITE_VERTEX,
                MeshWarning.Kind.FACE_WITH_NON_FINITE_VERTEX, MeshWarning.Kind.DEGENERATE_FACE,
                MeshWarning.Kind.DEGENERATE_FACE), kinds(mesh), "in the order of the file");
        MeshWarning nan = mesh.warnings().get(0);
        assertEquals(4, nan.line());
        assertTrue(nan.file().endsWith("nan.obj"));
        assertEquals(8, mesh.warnings().get(3).line(), "the face that used the NaN vertex");
        assertEquals(10, mesh.warnings().get(5).line(), "the two-corner face's line");
    }

    @Test
    void normalsOfHugeCoordinatesAreUnitVectors() throws IOException {
        for (String scale : new String[] {"1e20", "3e38"}) {
            Mesh mesh = Mesh.load(write("huge" + scale + ".obj", "v " + scale + " 0 0\nv 0 " + scale + " 0\nv 0 0 "
                    + scale + "\nf 1 2 3\n"));
            float third = (float) Math.sqrt(1 / 3.0);
            for (int v = 0; v < mesh.vertexCount(); v++) {
                for (int k = 0; k < 3; k++) {
                    assertEquals(third, mesh.normals()[3 * v + k], 1e-6, scale + ": " + mesh.normals()[3 * v + k]);
                }
            }
        }
    }

    @Test
    void warningsAreCappedSoAHostileFileCannotFillTheMemory() throws IOException {
        StringBuilder text = new StringBuilder();
        for (int i = 0; i < Mesh.MAX_WARNINGS + 500; i++) {
            text.append("v nan 0 0\n");
        }
        Mesh mesh = Mesh.load(write("many-nan.obj", text.toString()));
        assertEquals(Mesh.MAX_WARNINGS + 1, mesh.warnings().size());
        MeshWarning last = mesh.warnings().get(Mesh.MAX_WARNINGS);
        assertEquals(MeshWarning.Kind.MORE, last.kind());
        assertTrue(last.detail().startsWith("500 more"), last.detail());
    }

    @Test
    void aSmallFileAfterALargeOneReadsOnlyItsOwnBytes() throws IOException {
        StringBuilder large = new StringBuilder();
        for (int i = 0; i < 5000; i++) {
            large.append("v ").append(i).append(" 1 2\n");
        }
        assertEquals(5000, Mesh.load(write("large.obj", large.toString())).positionCount());
        Mesh small = Mesh.load(write("small.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3"));
        assertEquals(3, small.positionCount(), "the reused buffer's old bytes are not read");
        assertEquals(1, small.triangleCount());
        ObjFormatException e = assertThrows(ObjFormatException.class, () -> Mesh.load(write("cut.obj", "v 0 0")));
        assertEquals("v 0 0", e.getLine(), "the line ends where the file does");
    }

    @Test
    void aMeshSharedBetweenThreadsBuildsItsVertexArraysOnce() throws Exception {
        Mesh mesh = Mesh.load(write("shared.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"));
        java.util.concurrent.ExecutorService pool = java.util.concurrent.Executors.newFixedThreadPool(2);
        try {
            java.util.concurrent.Future<float[]> a = pool.submit(mesh::positions);
            java.util.concurrent.Future<float[]> b = pool.submit(mesh::positions);
            assertTrue(a.get() == b.get(), "one set of arrays, published safely");
        } finally {
            pool.shutdownNow();
        }
        assertEquals(4, mesh.vertexCount());
        assertEquals(2, mesh.triangleCount());
    }
}
