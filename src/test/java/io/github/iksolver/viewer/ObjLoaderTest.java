package io.github.iksolver.viewer;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class ObjLoaderTest {
    @TempDir
    Path folder;

    private Mesh load(String name, String text) throws IOException {
        Path file = folder.resolve(name);
        Files.write(file, text.getBytes(StandardCharsets.UTF_8));
        return Mesh.load(file);
    }

    private static final String SQUARE = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

    @Test
    void allFourCornerFormsLoad() throws IOException {
        String data = SQUARE + "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n";
        assertEquals(1, load("a.obj", data + "f 1 2 3\n").triangleCount());
        assertEquals(1, load("b.obj", data + "f 1/1 2/2 3/3\n").triangleCount());
        assertEquals(1, load("c.obj", data + "f 1//1 2//1 3//1\n").triangleCount());
        Mesh full = load("d.obj", data + "f 1/1/1 2/2/1 3/3/1\n");
        assertEquals(1, full.triangleCount());
        assertArrayEquals(new float[] {0, 0, 1}, java.util.Arrays.copyOf(full.normals(), 3));
    }

    @Test
    void negativeIndicesCountBackFromTheLastVertex() throws IOException {
        Mesh mesh = load("n.obj", SQUARE + "f -4 -3 -2 -1\n");
        assertEquals(2, mesh.triangleCount());
        assertArrayEquals(new int[] {0, 1, 2, 0, 2, 3}, mesh.triangles());
        assertArrayEquals(new float[] {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, mesh.positions());
    }

    @Test
    void polygonsOfAnySizeAreFanned() throws IOException {
        StringBuilder text = new StringBuilder();
        for (int i = 0; i < 7; i++) {
            double a = 2 * Math.PI * i / 7;
            text.append("v ").append(Math.cos(a)).append(' ').append(Math.sin(a)).append(" 0\n");
        }
        text.append("f 1 2 3 4 5 6 7\n");
        Mesh mesh = load("heptagon.obj", text.toString());
        assertEquals(5, mesh.triangleCount());
        assertEquals(7, mesh.positionCount());
        assertEquals(1f, mesh.bounds().max().getX(), 1e-6f);
        assertEquals(Math.cos(3 * 2 * Math.PI / 7), mesh.bounds().min().getX(), 1e-6);
    }

    @Test
    void boundsAreTheTrueBoxEvenWhenEveryXIsPositive() throws IOException {
        // The original started min x at 0 and so never found a positive minimum.
        Mesh mesh = load("box.obj", "v 2 -1 3\nv 5 4 -6\nv 3 0 0\nf 1 2 3\n");
        assertEquals(2f, mesh.bounds().min().getX());
        assertEquals(-1f, mesh.bounds().min().getY());
        assertEquals(-6f, mesh.bounds().min().getZ());
        assertEquals(5f, mesh.bounds().max().getX());
        assertEquals(4f, mesh.bounds().max().getY());
        assertEquals(3f, mesh.bounds().max().getZ());
    }

    @Test
    void commentsBlankLinesWhitespaceExponentsContinuationsAndNoFinalNewline() throws IOException {
        String text = "# a comment\n\n   \n\t v 0 0 0 # trailing comment\nv 1e0 0 0\nv 0 1.0E+00 -0e-3\n"
                + "o thing\ng part other\ns 1\nusemtl missing\nl 1 2\nf 1 \\\n 2 3";
        Mesh mesh = load("messy.obj", text);
        assertEquals(3, mesh.positionCount());
        assertEquals(1, mesh.triangleCount());
        assertEquals(1f, mesh.bounds().max().getY());
    }

    @Test
    void crlfAndCrLoadTheSameAsLf() throws IOException {
        String lf = "# cube-ish\nmtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\ns off\nf 1 2 3 4\nf 1 5 "
                + "2\n";
        Files.writeString(folder.resolve("m.mtl"), "newmtl red\r\nKd 1 0 0\r\n");
        Mesh a = load("lf.obj", lf);
        Mesh b = load("crlf.obj", lf.replace("\n", "\r\n"));
        Mesh c = load("cr.obj", lf.replace("\n", "\r"));
        for (Mesh other : new Mesh[] {b, c}) {
            assertArrayEquals(a.positions(), other.positions());
            assertArrayEquals(a.normals(), other.normals());
            assertArrayEquals(a.triangles(), other.triangles());
            assertEquals(a.positionCount(), other.positionCount());
        }
    }

    @Test
    void materialsGiveColoursAndMissingOnesGiveTheDefault() throws IOException {
        Files.writeString(folder.resolve("colours.mtl"),
                "# materials\nnewmtl red\nKd 1 0 0\nKs 1 1 1\nnewmtl blue\n Kd 0 0 1\n");
        Mesh mesh = load("coloured.obj", "mtllib colours.mtl\n" + SQUARE
                + "usemtl red\nf 1 2 3\nusemtl blue\nf 1 3 4\nusemtl nowhere\nf 2 3 4\n");
        float[] colours = mesh.colours();
        int[] triangles = mesh.triangles();
        assertArrayEquals(new float[] {1, 0, 0}, colourOf(colours, triangles[0]));
        assertArrayEquals(new float[] {0, 0, 1}, colourOf(colours, triangles[3]));
        assertArrayEquals(MeshAssembler.DEFAULT_COLOUR, colourOf(colours, triangles[6]));
        Mesh noLibrary = load("lost.obj", "mtllib lost.mtl\n" + SQUARE + "usemtl red\nf 1 2 3\n");
        assertArrayEquals(MeshAssembler.DEFAULT_COLOUR, colourOf(noLibrary.colours(), 0));
    }

    private static float[] colourOf(float[] colours, int vertex) {
        return new float[] {colours[3 * vertex], colours[3 * vertex + 1], colours[3 * vertex + 2]};
    }

    @Test
    void missingNormalsAreFlatWithoutSmoothingAndAveragedWithIt() throws IOException {
        // Two faces folded along the edge 1-2: one in the z = 0 plane facing +z, one in the y = 0 plane facing +y.
        String fold = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
        Mesh flat = load("flat.obj", fold + "s off\nf 1 2 3\nf 2 1 4\n");
        assertEquals(6, flat.vertexCount(), "flat faces share no vertices");
        assertArrayEquals(new float[] {0, 0, 1}, colourOf(flat.normals(), flat.triangles()[0]));
        assertArrayEquals(new float[] {0, 1, 0}, colourOf(flat.normals(), flat.triangles()[3]));
        Mesh smooth = load("smooth.obj", fold + "s 1\nf 1 2 3\nf 2 1 4\n");
        assertEquals(4, smooth.vertexCount(), "smooth faces share their edge's vertices");
        float h = (float) Math.sqrt(0.5);
        float[] shared = colourOf(smooth.normals(), smooth.triangles()[0]);
        assertEquals(0, shared[0], 1e-6);
        assertEquals(h, shared[1], 1e-6);
        assertEquals(h, shared[2], 1e-6);
    }

    private void assertMalformed(String text, int line, String lineText) {
        ObjFormatException e = assertThrows(ObjFormatException.class, () -> load("bad.obj", text));
        assertEquals(line, e.getLineNumber(), e.getMessage());
        assertEquals(lineText, e.getLine(), e.getMessage());
        assertTrue(e.getFileName().endsWith("bad.obj"), e.getFileName());
        assertTrue(e.getMessage().contains("bad.obj:" + line + ":"), e.getMessage());
        assertInstanceOf(IOException.class, e);
    }

    @Test
    void malformedInputNamesTheLine() {
        assertMalformed(SQUARE + "f 1 2 5\n", 5, "f 1 2 5");
        assertMalformed(SQUARE + "f 1 2 0\n", 5, "f 1 2 0");
        assertMalformed(SQUARE + "f -5 1 2\n", 5, "f -5 1 2");
        assertMalformed("v 0 0\n", 1, "v 0 0");
        assertMalformed("v 0 0 zero\n", 1, "v 0 0 zero");
        assertMalformed("\n\nv 1 2 3\nv 1 2 3 x\n", 4, "v 1 2 3 x");
        assertMalformed("v 1e 2 3\n", 1, "v 1e 2 3");
        assertMalformed(SQUARE + "vn 0 0 1\nf 1//2 2//1 3//1\n", 6, "f 1//2 2//1 3//1");
        assertMalformed(SQUARE + "f 1/x 2 3\n", 5, "f 1/x 2 3");
        assertMalformed("v 0 0 0\r\nv 1 0 0\r\nv 0 1 \\\r\n 0 0 0 0 9\r\n", 3, "v 0 1   0 0 0 0 9");
        assertMalformed(SQUARE + "s maybe\n", 5, "s maybe");
        assertMalformed("v nano 0 0\n", 1, "v nano 0 0");
        assertMalformed("v 0 0 0\\x\n", 1, "v 0 0 0\\x");
    }

    @Test
    void theBundledBoneLoadsByItsBareNameAndOtherwiseNamesAreFilePaths() throws IOException {
        Mesh bone = new Mesh("Bone.obj");
        assertEquals(BoneModelGenerator.BALL_RADIUS, -bone.bounds().min().getX(), 1e-6);
        assertEquals(1f, bone.bounds().max().getX(), 1e-6f);
        assertTrue(bone.triangleCount() > 100);
        Path file = folder.resolve("tri.obj");
        Files.writeString(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        assertEquals(1, new Mesh(file.toString()).triangleCount());
        UncheckedIOException e = assertThrows(UncheckedIOException.class, () -> new Mesh("NoSuchModel.obj"));
        assertInstanceOf(NoSuchFileException.class, e.getCause());
        assertThrows(IllegalArgumentException.class, () -> new Mesh(""));
    }

    @Test
    void anEmptyFileIsAnEmptyMesh() throws IOException {
        Mesh empty = load("empty.obj", "");
        assertEquals(0, empty.positionCount());
        assertEquals(0, empty.triangleCount());
    }

    @Test
    void aFileSizedBySamplingReadsEveryVertexAndFace() throws Exception {
        // Over 2 MiB, vertices first and faces last: its lists are sized from windows spread along it.
        Path file = folder.resolve("grid.obj");
        io.github.iksolver.testing.LargeObj.write(file, 3_000_000);
        int side = (int) Math.sqrt(3_000_000 / 160.0);
        Mesh mesh = Mesh.load(file);
        assertEquals(side * side, mesh.positionCount());
        assertEquals(2 * (side - 1) * (side - 1), mesh.triangleCount(), "every quad, two triangles");
        assertTrue(mesh.warnings().isEmpty());
        assertEquals(-5, mesh.bounds().min().getX(), 1e-6);
    }
}
