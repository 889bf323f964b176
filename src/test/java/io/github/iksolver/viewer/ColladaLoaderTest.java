package io.github.iksolver.viewer;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import static io.github.iksolver.testing.ColladaText.CUBE_POSITIONS;
import static io.github.iksolver.testing.ColladaText.CUBE_TRIANGLES;
import static io.github.iksolver.testing.ColladaText.cube;
import static io.github.iksolver.testing.ColladaText.document;
import static io.github.iksolver.testing.ColladaText.geometry;
import static io.github.iksolver.testing.ColladaText.inputs;
import static io.github.iksolver.testing.ColladaText.instanceGeometry;
import static io.github.iksolver.testing.ColladaText.material;
import static io.github.iksolver.testing.ColladaText.node;
import static io.github.iksolver.testing.ColladaText.polylist;
import static io.github.iksolver.testing.ColladaText.source;
import static io.github.iksolver.testing.ColladaText.triangles;
import static io.github.iksolver.testing.ColladaText.vertices;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * COLLADA as exporters write it, checked against hand-computed positions, normals, colours and
 * triangle counts: shared vertices, polylists of mixed sizes, several triangle lists with their
 * own materials, node transforms in the order written, scaled and mirroring matrices, normals per
 * corner or none, instanced library nodes, and files that must be refused.
 */
class ColladaLoaderTest {
    @TempDir
    Path folder;

    private Mesh load(String text) throws Exception {
        Path file = folder.resolve("model.dae");
        Files.writeString(file, text);
        return Mesh.read(file, folder);
    }

    private static String cubeScene(String transforms) {
        return document(1, "Z_UP", "<library_geometries>" + cube("cube") + "</library_geometries>\n",
                node("n", transforms, instanceGeometry("cube")));
    }

    private static void assertBounds(Mesh mesh, double... minMax) {
        Bounds b = mesh.bounds();
        float[] actual = {b.min().getX(), b.min().getY(), b.min().getZ(), b.max().getX(), b.max().getY(),
            b.max().getZ()};
        for (int k = 0; k < 6; k++) {
            assertEquals(minMax[k], actual[k], 1e-6, "bounds " + k);
        }
    }

    @Test
    void sharedVerticesOfATriangleListAreReadInTheFilesUnit() throws Exception {
        double[] millimetres = CUBE_POSITIONS.clone();
        for (int i = 0; i < millimetres.length; i++) {
            millimetres[i] *= 1000;
        }
        String text = document(0.001, "Z_UP", "<library_geometries>" + geometry("box", source("p", 3, millimetres)
                + vertices("v", "p") + triangles(null, inputs("v", null), CUBE_TRIANGLES)) + "</library_geometries>",
                node("n", "", instanceGeometry("box")));
        Mesh mesh = load(text);
        assertEquals(12, mesh.triangleCount());
        assertEquals(8, mesh.positionCount());
        assertBounds(mesh, 0, 0, 0, 1, 1, 1);
        MeshAccess.assertTurnedOutwards(mesh, 0.5, 0.5, 0.5);
        assertTrue(mesh.warnings().isEmpty(), mesh.warnings().toString());
        assertFalse(mesh.hasColours(), "no material: the default colour");
        // No normals in the file: each corner gets its face's (flat); the bottom faces point down.
        float[] normals = mesh.normals();
        int[] t = mesh.triangles();
        assertEquals(-1, normals[3 * t[0] + 2], 1e-6);
        assertEquals(0, normals[3 * t[0]], 1e-6);
    }

    @Test
    void aPolylistOfMixedSizesIsFanTriangulated() throws Exception {
        // A triangle, a quad and a pentagon in the plane z = 0, as SketchUp and Blender write n-gons.
        double[] positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 3, 0, 0, 3, 1, 0, 2, 1, 0, 4, 0, 0, 5, 0, 0, 5.5, 1,
            0, 4.5, 2, 0, 3.5, 1, 0};
        String mesh = source("p", 3, positions) + vertices("v", "p")
                + polylist(null, inputs("v", null), new int[] {3, 4, 5}, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11);
        Mesh read = load(document(1, "Z_UP", "<library_geometries>" + geometry("g", mesh) + "</library_geometries>",
                node("n", "", instanceGeometry("g"))));
        assertEquals(1 + 2 + 3, read.triangleCount());
        assertBounds(read, 0, 0, 0, 5.5, 2, 0);
        int[] t = read.triangles();
        float[] p = read.positions();
        for (int i = 0; i < t.length; i += 3) {
            double cross = (p[3 * t[i + 1]] - p[3 * t[i]]) * (p[3 * t[i + 2] + 1] - p[3 * t[i] + 1])
                    - (p[3 * t[i + 1] + 1] - p[3 * t[i] + 1]) * (p[3 * t[i + 2]] - p[3 * t[i]]);
            assertTrue(cross > 0, "every fan triangle keeps its polygon's counter-clockwise turn");
        }
    }

    @Test
    void severalTriangleListsOfOneMeshTakeTheirOwnMaterialsColours() throws Exception {
        String libraries = material("red", "phong", "<color>1 0 0 1</color>")
                + material("green", "lambert", "<color sid=\"diffuse\">0 1 0 1</color>")
                + material("blue", "blinn", "<color>0 0 1 1</color>")
                + material("glow", "constant", "<color>1 1 0 1</color>");
        String shared = source("p", 3, CUBE_POSITIONS) + vertices("v", "p");
        StringBuilder lists = new StringBuilder();
        String[] symbols = {"s-red", "s-green", "s-blue", "s-glow"};
        for (int m = 0; m < 4; m++) {
            int[] three = new int[9];
            System.arraycopy(CUBE_TRIANGLES, 9 * m, three, 0, 9);
            lists.append(triangles(symbols[m], inputs("v", null), three));
        }
        String text = document(1, "Z_UP", libraries + "<library_geometries>" + geometry("g", shared + lists)
                + "</library_geometries>", node("n", "", instanceGeometry("g", "s-red", "red", "s-green", "green",
                "s-blue", "blue", "s-glow", "glow")));
        Mesh mesh = load(text);
        assertEquals(12, mesh.triangleCount());
        assertTrue(mesh.hasColours());
        float[][] expected = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}};
        float[] colours = mesh.colours();
        int[] t = mesh.triangles();
        for (int triangle = 0; triangle < 12; triangle++) {
            int vertex = t[3 * triangle];
            assertArrayEquals(expected[triangle / 3], new float[] {colours[3 * vertex], colours[3 * vertex + 1],
                colours[3 * vertex + 2]}, 1e-6f, "triangle " + triangle);
        }
    }

    @Test
    void anUnboundSymbolNamingAMaterialIsThatMaterialAndATextureIsANeutralGreySaidOnce() throws Exception {
        String libraries = material("painted", "phong", "<texture texture=\"image-sampler\" texcoord=\"uv\"/>")
                + material("plain", "phong", "<color>0.5 0.25 0 1</color>");
        String shared = source("p", 3, CUBE_POSITIONS) + vertices("v", "p");
        int[] first = new int[18];
        int[] second = new int[18];
        System.arraycopy(CUBE_TRIANGLES, 0, first, 0, 18);
        System.arraycopy(CUBE_TRIANGLES, 18, second, 0, 18);
        String text = document(1, "Z_UP", libraries + "<library_geometries>" + geometry("g", shared
                + triangles("painted", inputs("v", null), first) + triangles("plain", inputs("v", null), second))
                + "</library_geometries>", node("n", "", instanceGeometry("g")));
        Mesh mesh = load(text);
        float[] colours = mesh.colours();
        int[] t = mesh.triangles();
        assertEquals(0.7f, colours[3 * t[0]], 1e-6f, "the neutral grey");
        assertEquals(0.25f, colours[3 * t[3 * 6] + 1], 1e-6f, "the plain material, by its id");
        assertEquals(1, mesh.warnings().size(), mesh.warnings().toString());
        assertEquals(MeshWarning.Kind.TEXTURE_NOT_DRAWN, mesh.warnings().get(0).kind());
    }

    @Test
    void nodeTransformsApplyTheLastWrittenFirst() throws Exception {
        // translate then rotate, as written: the cube is turned 90 degrees about z, then moved 5 along x.
        Mesh mesh = load(cubeScene("<translate>5 0 0</translate><rotate>0 0 1 90</rotate>"));
        assertBounds(mesh, 4, 0, 0, 5, 1, 1);
        MeshAccess.assertTurnedOutwards(mesh, 4.5, 0.5, 0.5);
        // Nested nodes: the parent's transform applies after the child's.
        String nested = document(1, "Z_UP", "<library_geometries>" + cube("cube") + "</library_geometries>",
                node("parent", "<scale>2 2 2</scale>", node("child", "<translate>1 0 0</translate>",
                        instanceGeometry("cube"))));
        assertBounds(load(nested), 2, 0, 0, 4, 2, 2);
    }

    @Test
    void aScaledNodeMatrixMovesPositionsAndKeepsNormalsUnitAndOutward() throws Exception {
        // SolidWorks writes a <matrix> with its scale in it (row-major: the last column is the translation), and a
        // normal per corner.
        double[] normals = {0, 0, -1, 0, 0, 1, 0, -1, 0, 0, 1, 0, -1, 0, 0, 1, 0, 0};
        int[] corners = new int[2 * CUBE_TRIANGLES.length];
        for (int i = 0; i < CUBE_TRIANGLES.length; i++) {
            corners[2 * i] = CUBE_TRIANGLES[i];
            corners[2 * i + 1] = i / 6;
        }
        String mesh = source("p", 3, CUBE_POSITIONS) + source("n", 3, normals) + vertices("v", "p")
                + triangles(null, inputs("v", "n"), corners);
        String text = document(1, "Z_UP", "<library_geometries>" + geometry("g", mesh) + "</library_geometries>",
                node("n", "<matrix>3 0 0 1  0 1 0 2  0 0 0.5 3  0 0 0 1</matrix>", instanceGeometry("g")));
        Mesh read = load(text);
        assertBounds(read, 1, 2, 3, 4, 3, 3.5);
        float[] n = read.normals();
        int[] t = read.triangles();
        for (int i = 0; i < t.length; i++) {
            int v = t[i];
            assertEquals(1, Math.sqrt(n[3 * v] * n[3 * v] + n[3 * v + 1] * n[3 * v + 1] + n[3 * v + 2]
                    * n[3 * v + 2]), 1e-6, "unit normals");
            int face = i / 6;
            assertArrayEquals(new float[] {(float) normals[3 * face], (float) normals[3 * face + 1],
                (float) normals[3 * face + 2]}, new float[] {n[3 * v], n[3 * v + 1], n[3 * v + 2]}, 1e-6f,
                    "a stretch along the axes keeps each side's normal");
        }
        MeshAccess.assertTurnedOutwards(read, 2.5, 2.5, 3.25);
    }

    @Test
    void aMirroringNodeKeepsFacesTurnedOutwards() throws Exception {
        Mesh mesh = load(cubeScene("<scale>-1 1 1</scale>"));
        assertBounds(mesh, -1, 0, 0, 0, 1, 1);
        MeshAccess.assertTurnedOutwards(mesh, -0.5, 0.5, 0.5);
        int[] t = mesh.triangles();
        float[] n = mesh.normals();
        // The first triangle lies on the bottom: its computed normal still points down.
        assertEquals(-1, n[3 * t[0] + 2], 1e-6);
    }

    @Test
    void libraryNodesAreInstancedWhereverTheSceneUsesThem() throws Exception {
        String libraries = "<library_geometries>" + cube("cube") + "</library_geometries>"
                + "<library_nodes>" + node("part", "<translate>0 0 1</translate>", instanceGeometry("cube"))
                + "</library_nodes>";
        String nodes = node("a", "", "<instance_node url=\"#part\"/>")
                + node("b", "<translate>10 0 0</translate>", "<instance_node url=\"#part\"/>");
        Mesh mesh = load(document(1, "Z_UP", libraries, nodes));
        assertEquals(24, mesh.triangleCount());
        assertEquals(16, mesh.positionCount(), "each instance's positions placed once");
        assertBounds(mesh, 0, 0, 1, 11, 1, 2);
    }

    @Test
    void aYUpFileKeepsItsGeometryAsWrittenAsRobotToolsReadIt() throws Exception {
        String libraries = "<library_geometries>" + cube("cube") + "</library_geometries>";
        String placed = node("n", "<translate>0 2 0</translate>", instanceGeometry("cube"));
        assertBounds(load(document(1, "Y_UP", libraries, placed)), 0, 2, 0, 1, 3, 1);
        assertBounds(load(document(1, "Z_UP", libraries, placed)), 0, 2, 0, 1, 3, 1);
    }

    @Test
    void anAccessorsStrideAndUnnamedParamsAreHonoured() throws Exception {
        // Four values a vector, the fourth unnamed (skipped), as some exporters pad positions.
        double[] padded = new double[32];
        for (int i = 0; i < 8; i++) {
            System.arraycopy(CUBE_POSITIONS, 3 * i, padded, 4 * i, 3);
            padded[4 * i + 3] = 99;
        }
        String mesh = source("p", 4, padded) + vertices("v", "p") + triangles(null, inputs("v", null), CUBE_TRIANGLES);
        Mesh read = load(document(1, "Z_UP", "<library_geometries>" + geometry("g", mesh) + "</library_geometries>",
                node("n", "", instanceGeometry("g"))));
        assertBounds(read, 0, 0, 0, 1, 1, 1);
    }

    @Test
    void stripsAndFansAreTriangulatedWithOneTurn() throws Exception {
        double[] square = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
        String strip = "<tristrips count=\"1\">" + inputs("v", null) + "<p>0 1 2 3</p></tristrips>";
        String fan = "<trifans count=\"1\">" + inputs("v", null) + "<p>0 1 3 2</p></trifans>";
        for (String primitive : List.of(strip, fan)) {
            Mesh mesh = load(document(1, "Z_UP", "<library_geometries>" + geometry("g", source("p", 3, square)
                    + vertices("v", "p") + primitive) + "</library_geometries>", node("n", "", instanceGeometry("g"))));
            assertEquals(2, mesh.triangleCount(), primitive);
            float[] n = mesh.normals();
            for (int v : mesh.triangles()) {
                assertEquals(1, n[3 * v + 2], 1e-6, "both triangles face +z: " + primitive);
            }
        }
    }

    @Test
    void linesAndHolesAreSaidNotDrawnAndTheRestIsRead() throws Exception {
        String mesh = source("p", 3, CUBE_POSITIONS) + vertices("v", "p")
                + "<lines count=\"1\">" + inputs("v", null) + "<p>0 1</p></lines>"
                + "<polygons count=\"2\">" + inputs("v", null) + "<p>0 3 2 1</p><ph><p>4 5 6 7</p><h>4 5 6</h></ph>"
                + "</polygons>";
        Mesh read = load(document(1, "Z_UP", "<library_geometries>" + geometry("g", mesh) + "</library_geometries>",
                node("n", "", instanceGeometry("g"))));
        assertEquals(4, read.triangleCount(), "two quads; the hole is not cut");
        assertEquals(2, read.warnings().size(), read.warnings().toString());
        assertTrue(read.warnings().stream().allMatch(w -> w.kind() == MeshWarning.Kind.ELEMENT_NOT_DRAWN));
    }

    @Test
    void aBrokenFileIsRefusedNamingTheFileTheElementAndTheLine() throws Exception {
        String mesh = source("p", 3, CUBE_POSITIONS) + vertices("v", "p")
                + triangles(null, inputs("v", null), 0, 1, 8);
        String text = document(1, "Z_UP", "<library_geometries>" + geometry("g", mesh) + "</library_geometries>",
                node("n", "", instanceGeometry("g")));
        ColladaFormatException e = assertThrows(ColladaFormatException.class, () -> load(text));
        assertEquals("library_geometries/geometry[g]/mesh/triangles", e.getElement());
        int line = 1 + (int) text.substring(0, text.indexOf("<triangles")).chars().filter(c -> c == '\n').count();
        assertEquals(line, e.getLineNumber());
        assertTrue(e.getMessage().startsWith(folder.resolve("model.dae") + ":" + line + ": ")
                && e.getMessage().contains("index 8 is beyond its 8 positions"), e.getMessage());
    }

    @Test
    void filesThatMustNotBeReadAreRefused() throws Exception {
        String good = cubeScene("");
        String[][] cases = {
            {"<!DOCTYPE COLLADA [<!ENTITY x SYSTEM \"file:///etc/passwd\">]>"
                + good.substring(good.indexOf("<COLLADA")), "DOCTYPE"},
            {good.replace("<up_axis>Z_UP", "<up_axis>&lol;Z_UP"), "entity reference &lol;"},
            {good.replace("</visual_scene>", ""), "closes"},
            {good.replace("<COLLADA", "<KOLLADA").replace("</COLLADA>", "</KOLLADA>"), "<COLLADA> is"},
            {good.replace("url=\"#cube\"", "url=\"#nothing\""), "names no element"},
            {good.replace("<p>0 3 2", "<p>0 x 2"), "'x' is not an index"},
            {good.replace("count=\"24\"", "count=\"24\"").replace("1 0 1 1 1 1 0 1 1<", "1 0 1 1 1 1 0 1 oops<"),
                "'oops' is not a number"},
            {good.replace("stride=\"3\"", "stride=\"4\""), "need"},
            {good.replace("meter=\"1.0\"", "meter=\"-1\""), "not a positive length"},
            {good.replace("Z_UP", "W_UP"), "not an up axis"},
        };
        for (String[] c : cases) {
            ColladaFormatException e = assertThrows(ColladaFormatException.class, () -> load(c[0]), c[1]);
            assertTrue(e.getMessage().contains(c[1]), c[1] + " in " + e.getMessage());
        }
    }

    @Test
    void aNodeThatInstancesItselfIsRefused() throws Exception {
        String libraries = "<library_geometries>" + cube("cube") + "</library_geometries><library_nodes>"
                + node("a", "", "<instance_node url=\"#b\"/>") + node("b", "", instanceGeometry("cube")
                + "<instance_node url=\"#a\"/>") + "</library_nodes>";
        ColladaFormatException e = assertThrows(ColladaFormatException.class, () -> load(document(1, "Z_UP",
                libraries, "<instance_node url=\"#a\"/>")));
        assertTrue(e.getMessage().contains("instances itself"), e.getMessage());
    }

    @Test
    void nodesMultiplyingASmallFileBeyondTheLimitAreRefusedBeforeAnyIsPlaced() throws Exception {
        // Ten levels of ten instances each: 10^10 cubes from a file of a few kilobytes.
        StringBuilder levels = new StringBuilder(node("level0", "", instanceGeometry("cube")));
        for (int level = 1; level <= 10; level++) {
            levels.append(node("level" + level, "", ("<instance_node url=\"#level" + (level - 1) + "\"/>")
                    .repeat(10)));
        }
        String text = document(1, "Z_UP", "<library_geometries>" + cube("cube") + "</library_geometries>"
                + "<library_nodes>" + levels + "</library_nodes>", "<instance_node url=\"#level10\"/>");
        assertTrue(text.getBytes(StandardCharsets.UTF_8).length < 10_000);
        ColladaFormatException e = assertThrows(ColladaFormatException.class, () -> load(text));
        assertTrue(e.getMessage().contains("120000000000 triangles"), e.getMessage());
    }
}
