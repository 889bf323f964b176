package io.github.iksolver.viewer.collada;

import io.github.iksolver.engine.xml.XmlFormatException;
import io.github.iksolver.engine.xml.XmlTree;

import java.util.Map;

/**
 * Reads a COLLADA ({@code .dae}) file's visual scene into one mesh, in metres: the
 * {@code <asset>}'s {@code <unit meter>} scales it. Its {@code <up_axis>} is checked and read as
 * ROS tools read it: a {@code Y_UP} (or {@code X_UP}) file is taken as {@code Z_UP}, its geometry
 * as written. Robot packages author their meshes for RViz, which keeps the robot's z up whatever
 * the tag says (and MoveIt's loader does likewise); turning their geometry would lay
 * such robots on their side. The scene drawn is the one {@code <scene>} names, else the first
 * {@code <visual_scene>}; a file without one draws each geometry once, unplaced.
 */
public final class ColladaReader {
    private ColladaReader() {
    }

    /**
     * Reads a file's bytes.
     *
     * @param bytes the file; its first {@code length} bytes are read
     * @param warnings where what is read leniently is said
     * @throws ColladaException if the XML is malformed, or an element the drawing needs is (naming it and its line)
     */
    public static ColladaMesh read(byte[] bytes, int length, ColladaWarning.Sink warnings) throws ColladaException {
        XmlTree tree;
        try {
            tree = XmlTree.parse(bytes, length);
        } catch (XmlFormatException e) {
            throw new ColladaException("", e.line(), e.getMessage());
        }
        ColladaDocument document = new ColladaDocument(tree, warnings);
        if (!tree.is(tree.root(), "COLLADA")) {
            throw document.error(tree.root(), "is not a COLLADA document's root: <COLLADA> is");
        }
        double[] root = rootTransform(document);
        ColladaMesh mesh = new ColladaMesh();
        GeometryInstances geometries = new GeometryInstances(document, new Materials(document), mesh);
        int scene = scene(document);
        if (scene != XmlTree.NONE) {
            new SceneWalker(document, geometries).place(scene, root);
        } else {
            for (int library : document.children(tree.root(), "library_geometries")) {
                for (int geometry : document.children(library, "geometry")) {
                    geometries.place(geometry, root, Map.of());
                }
            }
        }
        return mesh;
    }

    private static int scene(ColladaDocument document) throws ColladaException {
        XmlTree tree = document.tree;
        int instance = document.path(tree.root(), "scene", "instance_visual_scene");
        if (instance != XmlTree.NONE) {
            int named = document.resolve(instance, "url", "visual_scene");
            if (named != XmlTree.NONE) {
                return named;
            }
        }
        return document.path(tree.root(), "library_visual_scenes", "visual_scene");
    }

    /** The unit's scale; the up axis is checked, and its geometry kept as written (see the class comment). */
    private static double[] rootTransform(ColladaDocument document) throws ColladaException {
        XmlTree tree = document.tree;
        double meter = 1;
        int unit = document.path(tree.root(), "asset", "unit");
        if (unit != XmlTree.NONE && tree.hasAttribute(unit, "meter")) {
            try {
                meter = Double.parseDouble(tree.attribute(unit, "meter").strip());
            } catch (NumberFormatException e) {
                meter = Double.NaN;
            }
            if (!(meter > 0) || Double.isInfinite(meter)) {
                throw document.error(unit, "meter=\"" + tree.attribute(unit, "meter") + "\" is not a positive length");
            }
        }
        int upAxis = document.path(tree.root(), "asset", "up_axis");
        String up = upAxis == XmlTree.NONE ? "Y_UP" : tree.text(upAxis);
        if (!up.equals("X_UP") && !up.equals("Y_UP") && !up.equals("Z_UP")) {
            throw document.error(upAxis, "\"" + up + "\" is not an up axis (X_UP, Y_UP or Z_UP)");
        }
        return new double[] {meter, 0, 0, 0, 0, meter, 0, 0, 0, 0, meter, 0, 0, 0, 0, 1};
    }
}
