package io.github.iksolver.viewer.collada;

import io.github.iksolver.engine.xml.XmlTree;
import io.github.iksolver.viewer.projection.Matrices;

import java.util.HashMap;
import java.util.HashSet;
import java.util.Map;
import java.util.Set;

/**
 * Walks a {@code <visual_scene>}'s node tree: each node's transform composed with its parent's,
 * its {@code <node>} children, its {@code instance_node}s (nodes of {@code library_nodes} or
 * anywhere else, by id), and its {@code instance_geometry}s with their materials bound through
 * {@code bind_material/technique_common/instance_material} ({@code symbol} → {@code target}). A
 * skinned {@code instance_controller} draws its skin's mesh in its bind shape. A node that
 * instances itself, directly or not, is refused.
 */
final class SceneWalker {
    /** The deepest nesting of nodes walked: no real model comes near it, and it bounds the walk's stack. */
    static final int MAX_DEPTH = 256;

    private final ColladaDocument document;
    private final XmlTree tree;
    private final GeometryInstances geometries;
    /** The nodes on the path walked now, to refuse a node that instances itself. */
    private final Set<Integer> onPath = new HashSet<>();
    /** The triangles each node's subtree instances, by the primitives' counts: see {@link #triangles}. */
    private final Map<Integer, Long> nodeTriangles = new HashMap<>();

    SceneWalker(ColladaDocument document, GeometryInstances geometries) {
        this.document = document;
        this.tree = document.tree;
        this.geometries = geometries;
    }

    /**
     * Places everything a visual scene holds under {@code matrix}, having first counted what it instances: nodes
     * instancing nodes can multiply a small file's geometry beyond any memory, and are refused before it is spent.
     */
    void place(int scene, double[] matrix) throws ColladaException {
        long triangles = triangles(scene, 0);
        if (triangles > ColladaMesh.MAX_TRIANGLES) {
            throw document.error(scene, "instances " + (triangles == Long.MAX_VALUE ? "beyond " : "") + triangles
                    + " triangles, more than the " + ColladaMesh.MAX_TRIANGLES + " read");
        }
        walk(scene, matrix, 0);
    }

    /**
     * The triangles a scene or node instances, as its primitives' {@code count}s say (a polygon counted as one),
     * each node's count kept, so that the count costs one visit of each node however often it is instanced.
     */
    private long triangles(int parent, int depth) throws ColladaException {
        if (depth > MAX_DEPTH) {
            throw document.error(parent, "nodes are nested deeper than " + MAX_DEPTH);
        }
        long sum = 0;
        for (int child = tree.firstChild(parent); child != XmlTree.NONE; child = tree.nextSibling(child)) {
            long part = switch (tree.name(child)) {
                case "node" -> nodeTriangles(child, depth);
                case "instance_node" -> {
                    int target = document.resolve(child, "url", "node");
                    yield target == XmlTree.NONE ? 0 : nodeTriangles(target, depth);
                }
                case "instance_geometry" -> {
                    int geometry = document.resolve(child, "url", "geometry");
                    yield geometry == XmlTree.NONE ? 0 : geometryTriangles(geometry);
                }
                default -> 0;
            };
            sum = sum + part < 0 ? Long.MAX_VALUE : sum + part;
        }
        return sum;
    }

    private long nodeTriangles(int node, int depth) throws ColladaException {
        Long known = nodeTriangles.get(node);
        if (known != null) {
            return known;
        }
        if (!onPath.add(node)) {
            throw document.error(node, "instances itself");
        }
        long count = triangles(node, depth + 1);
        onPath.remove(node);
        nodeTriangles.put(node, count);
        return count;
    }

    private long geometryTriangles(int geometry) throws ColladaException {
        int mesh = tree.child(geometry, "mesh");
        long sum = 0;
        for (int primitive = mesh == XmlTree.NONE ? XmlTree.NONE : tree.firstChild(mesh); primitive != XmlTree.NONE;
                primitive = tree.nextSibling(primitive)) {
            sum += document.integer(primitive, "count", 0);
        }
        return sum;
    }

    /** Places everything a visual scene (or a node) holds under {@code matrix}. */
    private void walk(int parent, double[] matrix, int depth) throws ColladaException {
        if (depth > MAX_DEPTH) {
            throw document.error(parent, "nodes are nested deeper than " + MAX_DEPTH);
        }
        for (int child = tree.firstChild(parent); child != XmlTree.NONE; child = tree.nextSibling(child)) {
            switch (tree.name(child)) {
                case "node" -> node(child, matrix, depth);
                case "instance_node" -> {
                    int target = document.resolve(child, "url", "node");
                    if (target != XmlTree.NONE) {
                        node(target, matrix, depth);
                    }
                }
                case "instance_geometry" -> {
                    int geometry = document.resolve(child, "url", "geometry");
                    if (geometry != XmlTree.NONE) {
                        geometries.place(geometry, matrix, bindings(child));
                    }
                }
                case "instance_controller" -> controller(child, matrix);
                default -> {
                }
            }
        }
    }

    private void node(int node, double[] parentMatrix, int depth) throws ColladaException {
        if (!onPath.add(node)) {
            throw document.error(node, "instances itself");
        }
        walk(node, Matrices.multiply(parentMatrix, Transforms.of(document, node)), depth + 1);
        onPath.remove(node);
    }

    private void controller(int instance, double[] matrix) throws ColladaException {
        int controller = document.resolve(instance, "url", "controller");
        int skin = controller == XmlTree.NONE ? XmlTree.NONE : tree.child(controller, "skin");
        if (skin == XmlTree.NONE) {
            document.warnOnce(ColladaWarning.Kind.NOT_DRAWN, instance, "a controller other than a skin is not drawn");
            return;
        }
        int geometry = document.resolve(skin, "source", "geometry");
        if (geometry == XmlTree.NONE) {
            return;
        }
        int bindShape = tree.child(skin, "bind_shape_matrix");
        double[] shape = bindShape == XmlTree.NONE ? Transforms.identity() : document.doubles(bindShape, 16);
        geometries.place(geometry, Matrices.multiply(matrix, shape), bindings(instance));
    }

    /** @return the materials an instance binds, by symbol */
    private Map<String, Integer> bindings(int instance) throws ColladaException {
        Map<String, Integer> bound = new HashMap<>();
        int common = document.path(instance, "bind_material", "technique_common");
        if (common == XmlTree.NONE) {
            return bound;
        }
        for (int binding : document.children(common, "instance_material")) {
            int material = document.resolve(binding, "target", "material");
            if (material != XmlTree.NONE) {
                bound.put(tree.attribute(binding, "symbol"), material);
            }
        }
        return bound;
    }
}
