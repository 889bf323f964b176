package io.github.iksolver.testing;

import java.util.Arrays;
import java.util.stream.Collectors;
import java.util.stream.IntStream;

/**
 * COLLADA documents written piece by piece, for the reader's tests: each piece is the XML an
 * exporter writes for it, so that a test can put together the quirks of one (a polylist of mixed
 * sizes, several triangle lists with their own materials, scaled node matrices, normals per corner
 * or none).
 */
public final class ColladaText {
    /** A unit cube's corners, from the origin to (1, 1, 1). */
    public static final double[] CUBE_POSITIONS = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0,
        1, 1};
    /** The cube's twelve triangles, counter-clockwise seen from outside. */
    public static final int[] CUBE_TRIANGLES = {0, 3, 2, 0, 2, 1, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 3, 7, 6, 3, 6, 2,
        0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};

    private ColladaText() {
    }

    /** A whole document: an asset of this unit and up axis, the libraries, and one visual scene of these nodes. */
    public static String document(double meter, String upAxis, String libraries, String nodes) {
        return "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
                + "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
                + "  <asset><unit name=\"unit\" meter=\"" + meter + "\"/><up_axis>" + upAxis + "</up_axis></asset>\n"
                + libraries
                + "  <library_visual_scenes><visual_scene id=\"scene\">\n" + nodes + "  </visual_scene>"
                + "</library_visual_scenes>\n"
                + "  <scene><instance_visual_scene url=\"#scene\"/></scene>\n"
                + "</COLLADA>\n";
    }

    /** A source of vectors of {@code stride} values, the first three named X, Y and Z and any more unnamed. */
    public static String source(String id, int stride, double... values) {
        StringBuilder params = new StringBuilder();
        for (int i = 0; i < stride; i++) {
            params.append(i < 3 ? "<param name=\"" + "XYZ".charAt(i) + "\" type=\"float\"/>"
                    : "<param type=\"float\"/>");
        }
        return "<source id=\"" + id + "\"><float_array id=\"" + id + "-array\" count=\"" + values.length + "\">"
                + numbers(values) + "</float_array>\n<technique_common><accessor source=\"#" + id + "-array\" count=\""
                + values.length / stride + "\" stride=\"" + stride + "\">" + params + "</accessor></technique_common>"
                + "</source>\n";
    }

    /** The shared vertices of a mesh, by their positions' source. */
    public static String vertices(String id, String positions) {
        return "<vertices id=\"" + id + "\"><input semantic=\"POSITION\" source=\"#" + positions + "\"/></vertices>\n";
    }

    /** The VERTEX input at offset 0, and a NORMAL input at offset 1 if {@code normals} names a source. */
    public static String inputs(String vertices, String normals) {
        return "<input semantic=\"VERTEX\" source=\"#" + vertices + "\" offset=\"0\"/>"
                + (normals == null ? "" : "<input semantic=\"NORMAL\" source=\"#" + normals + "\" offset=\"1\"/>");
    }

    /** A triangle list of this material symbol (none if null). */
    public static String triangles(String material, String inputs, int... indices) {
        return "<triangles" + material(material) + " count=\"" + indices.length / 3 + "\">" + inputs + "<p>"
                + numbers(indices) + "</p></triangles>\n";
    }

    /** A polygon list of the given sizes; {@code indices} hold every input's index of each corner. */
    public static String polylist(String material, String inputs, int[] sizes, int... indices) {
        return "<polylist" + material(material) + " count=\"" + sizes.length + "\">" + inputs + "<vcount>"
                + numbers(sizes) + "</vcount><p>" + numbers(indices) + "</p></polylist>\n";
    }

    private static String material(String material) {
        return material == null ? "" : " material=\"" + material + "\"";
    }

    /** A geometry of one mesh. */
    public static String geometry(String id, String mesh) {
        return "<geometry id=\"" + id + "\"><mesh>\n" + mesh + "</mesh></geometry>\n";
    }

    /** A material and its effect of this shading model ("phong", ...) and colour element ("&lt;color&gt;..."). */
    public static String material(String id, String shading, String colourElement) {
        String colour = shading.equals("constant") ? "emission" : "diffuse";
        return "<library_effects><effect id=\"" + id + "-effect\"><profile_COMMON><technique sid=\"t\"><" + shading
                + "><" + colour + ">" + colourElement + "</" + colour + "></" + shading
                + "></technique></profile_COMMON></effect></library_effects>\n"
                + "<library_materials><material id=\"" + id + "\"><instance_effect url=\"#" + id + "-effect\"/>"
                + "</material></library_materials>\n";
    }

    /** An instance of a geometry, binding symbol-target pairs of materials. */
    public static String instanceGeometry(String geometry, String... symbolTargets) {
        StringBuilder bindings = new StringBuilder();
        for (int i = 0; i + 1 < symbolTargets.length; i += 2) {
            bindings.append("<instance_material symbol=\"").append(symbolTargets[i]).append("\" target=\"#")
                    .append(symbolTargets[i + 1]).append("\"/>");
        }
        return "<instance_geometry url=\"#" + geometry + "\">" + (bindings.length() == 0 ? ""
                : "<bind_material><technique_common>" + bindings + "</technique_common></bind_material>")
                + "</instance_geometry>\n";
    }

    /** A node of these transform elements and contents. */
    public static String node(String id, String transforms, String contents) {
        return "<node id=\"" + id + "\">" + transforms + contents + "</node>\n";
    }

    /** A cube geometry (shared vertices, no normals) of this id. */
    public static String cube(String id) {
        return geometry(id, source(id + "-positions", 3, CUBE_POSITIONS) + vertices(id + "-vertices", id
                + "-positions") + triangles(null, inputs(id + "-vertices", null), CUBE_TRIANGLES));
    }

    /** The numbers, space-separated. */
    public static String numbers(double... values) {
        return Arrays.stream(values).mapToObj(v -> v == Math.rint(v) && Math.abs(v) < 1e9 ? Long.toString((long) v)
                : Double.toString(v)).collect(Collectors.joining(" "));
    }

    /** The integers, space-separated. */
    public static String numbers(int... values) {
        return IntStream.of(values).mapToObj(Integer::toString).collect(Collectors.joining(" "));
    }
}
