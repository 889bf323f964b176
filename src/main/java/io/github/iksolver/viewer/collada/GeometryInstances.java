package io.github.iksolver.viewer.collada;

import io.github.iksolver.engine.xml.XmlTree;
import io.github.iksolver.viewer.arrays.IntList;

import java.lang.ref.SoftReference;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Places instances of {@code <geometry>} meshes into the output: each instance's positions and
 * normals transformed once, then its primitives — {@code <triangles>}, {@code <polylist>} (with
 * {@code vcount}), {@code <polygons>}, {@code <trifans>} and {@code <tristrips>} — as polygons,
 * through their inputs' offsets: {@code VERTEX} (the shared {@code <vertices>}, with their
 * {@code POSITION} and perhaps {@code NORMAL}) and {@code NORMAL}; other inputs (texture
 * coordinates, colours) are not drawn. A mirroring transform reverses each polygon's corners, so
 * that its front stays outside.
 */
final class GeometryInstances {
    private static final List<String> POLYGON_LISTS = List.of("triangles", "polylist", "polygons", "trifans",
            "tristrips");

    private final ColladaDocument document;
    private final XmlTree tree;
    private final Materials materials;
    private final ColladaMesh mesh;
    private final Map<Integer, Source> sources = new HashMap<>();
    /**
     * The indices of one primitive, kept for the thread's next file as the read buffer is (softly: memory that is
     * short lets it go), so that a robot's hundred meshes do not each grow a list of their own.
     */
    private static final ThreadLocal<SoftReference<IntList>> INDICES = new ThreadLocal<>();
    private final IntList indices;
    private final IntList sizes = new IntList(64);
    private int[] cornerPositions = new int[16];
    private int[] cornerNormals = new int[16];

    GeometryInstances(ColladaDocument document, Materials materials, ColladaMesh mesh) {
        this.document = document;
        this.tree = document.tree;
        this.materials = materials;
        this.mesh = mesh;
        SoftReference<IntList> kept = INDICES.get();
        IntList reused = kept == null ? null : kept.get();
        if (reused == null) {
            reused = new IntList(1024);
            INDICES.set(new SoftReference<>(reused));
        }
        this.indices = reused;
    }

    /** One instance being placed: its transform, and where each of its sources' vectors went in the output. */
    private final class Placement {
        final double[] matrix;
        /** The cofactors of the matrix's rotation part, signed as its determinant: what turns normals. */
        final double[] normalMatrix;
        final boolean mirrored;
        final Map<Integer, int[]> positions = new HashMap<>();
        final Map<Integer, int[]> normals = new HashMap<>();

        Placement(double[] matrix) {
            this.matrix = matrix;
            this.normalMatrix = Transforms.normalMatrix(matrix);
            this.mirrored = Transforms.determinant(matrix) < 0;
        }

        /** @return each vector's output position, -1 for one that is not finite */
        int[] positions(int source) throws ColladaException {
            int[] placed = positions.get(source);
            if (placed == null) {
                Source vectors = source(source);
                if (!mesh.roomFor(vectors.count())) {
                    throw document.error(source, "instances more than " + 3 * ColladaMesh.MAX_TRIANGLES
                            + " positions in all");
                }
                placed = new int[vectors.count()];
                mesh.reserve(placed.length, 0, 0, 0);
                double[] m = matrix;
                for (int i = 0; i < placed.length; i++) {
                    double x = vectors.value(i, 0);
                    double y = vectors.value(i, 1);
                    double z = vectors.value(i, 2);
                    double px = m[0] * x + m[1] * y + m[2] * z + m[3];
                    double py = m[4] * x + m[5] * y + m[6] * z + m[7];
                    double pz = m[8] * x + m[9] * y + m[10] * z + m[11];
                    boolean finite = Float.isFinite((float) px) && Float.isFinite((float) py)
                            && Float.isFinite((float) pz);
                    placed[i] = finite ? mesh.addPosition(px, py, pz) : -1;
                    if (!finite) {
                        document.warn(ColladaWarning.Kind.NON_FINITE_POSITION, source, "position " + i
                                + " is not finite once placed: its faces are left out");
                    }
                }
                positions.put(source, placed);
            }
            return placed;
        }

        /** @return each vector's output normal, -1 for one that is not finite or of no length */
        int[] normals(int source) throws ColladaException {
            int[] placed = normals.get(source);
            if (placed == null) {
                Source vectors = source(source);
                placed = new int[vectors.count()];
                mesh.reserve(0, placed.length, 0, 0);
                double[] n = normalMatrix;
                for (int i = 0; i < placed.length; i++) {
                    double x = vectors.value(i, 0);
                    double y = vectors.value(i, 1);
                    double z = vectors.value(i, 2);
                    double nx = n[0] * x + n[1] * y + n[2] * z;
                    double ny = n[3] * x + n[4] * y + n[5] * z;
                    double nz = n[6] * x + n[7] * y + n[8] * z;
                    double length = Math.sqrt(nx * nx + ny * ny + nz * nz);
                    if (length > 0 && Double.isFinite(length)) {
                        placed[i] = mesh.addNormal(nx / length, ny / length, nz / length);
                    } else {
                        placed[i] = -1;
                        document.warn(ColladaWarning.Kind.NON_FINITE_NORMAL, source, "normal " + i
                                + " is not finite or of no length: its corners get a computed normal");
                    }
                }
                normals.put(source, placed);
            }
            return placed;
        }
    }

    private Source source(int element) throws ColladaException {
        Source source = sources.get(element);
        if (source == null) {
            source = Source.read(document, element);
            sources.put(element, source);
        }
        return source;
    }

    /**
     * Places one instance of a geometry.
     *
     * @param matrix the instance's transform into the output (row-major, 4 × 4)
     * @param bindings the material each of the primitives' material symbols stands for
     */
    void place(int geometry, double[] matrix, Map<String, Integer> bindings) throws ColladaException {
        int meshElement = tree.child(geometry, "mesh");
        if (meshElement == XmlTree.NONE) {
            document.warn(ColladaWarning.Kind.NOT_DRAWN, geometry, "a geometry other than a <mesh> is not drawn");
            return;
        }
        Placement placement = new Placement(matrix);
        for (int child = tree.firstChild(meshElement); child != XmlTree.NONE; child = tree.nextSibling(child)) {
            String name = tree.name(child);
            if (POLYGON_LISTS.contains(name)) {
                primitive(child, placement, bindings);
            } else if (name.equals("lines") || name.equals("linestrips")) {
                document.warnOnce(ColladaWarning.Kind.NOT_DRAWN, child, "lines are not drawn");
            }
        }
    }

    private void primitive(int primitive, Placement placement, Map<String, Integer> bindings)
            throws ColladaException {
        int stride = 1;
        int vertexOffset = -1;
        int positionSource = XmlTree.NONE;
        int vertexNormalSource = XmlTree.NONE;
        int normalOffset = -1;
        int normalSource = XmlTree.NONE;
        for (int input : document.children(primitive, "input")) {
            int offset = document.integer(input, "offset", 0);
            stride = Math.max(stride, offset + 1);
            String semantic = tree.attribute(input, "semantic");
            if (semantic.equals("VERTEX") && vertexOffset < 0) {
                vertexOffset = offset;
                int vertices = document.resolve(input, "source", "vertices");
                List<Integer> shares = vertices == XmlTree.NONE ? List.of() : document.children(vertices, "input");
                for (int shared : shares) {
                    String sharedSemantic = tree.attribute(shared, "semantic");
                    if (sharedSemantic.equals("POSITION")) {
                        positionSource = document.resolve(shared, "source", "source");
                    } else if (sharedSemantic.equals("NORMAL")) {
                        vertexNormalSource = document.resolve(shared, "source", "source");
                    }
                }
            } else if (semantic.equals("NORMAL") && normalOffset < 0) {
                normalSource = document.resolve(input, "source", "source");
                normalOffset = normalSource == XmlTree.NONE ? -1 : offset;
            }
        }
        if (vertexOffset < 0 || positionSource == XmlTree.NONE) {
            throw document.error(primitive, "has no VERTEX input with a POSITION in this file");
        }
        int[] positions = placement.positions(positionSource);
        int[] normals = normalSource != XmlTree.NONE ? placement.normals(normalSource)
                : vertexNormalSource != XmlTree.NONE ? placement.normals(vertexNormalSource) : null;
        if (normalSource == XmlTree.NONE && normals != null && normals.length < positions.length) {
            throw document.error(vertexNormalSource, "holds fewer normals than the vertices' positions");
        }
        Corners corners = new Corners(primitive, stride, vertexOffset, normalSource != XmlTree.NONE ? normalOffset
                : vertexOffset, positions, normals, material(primitive, bindings), placement.mirrored);
        String kind = tree.name(primitive);
        if (kind.equals("triangles") || kind.equals("polylist")) {
            indices.truncate(0);
            int count = document.integer(primitive, "count", 0);
            if (kind.equals("triangles")) {
                // The count sizes the lists that hold its indices and polygons: each grows once (a hostile count
                // is bounded by the content it would need, two bytes an index at least).
                long length = tree.contentEnd(primitive) - tree.contentStart(primitive);
                int expected = (int) Math.min(3L * count, length / 2 / stride);
                indices.reserve(expected * stride);
                mesh.reserve(0, 0, expected / 3, expected);
            }
            for (int p : document.children(primitive, "p")) {
                document.indices(p, indices);
            }
            sizes.truncate(0);
            int vcount = tree.child(primitive, "vcount");
            if (kind.equals("polylist")) {
                if (vcount == XmlTree.NONE) {
                    throw document.error(primitive, "has no <vcount>: the sizes of its polygons");
                }
                document.indices(vcount, sizes);
                mesh.reserve(0, 0, sizes.size(), indices.size() / stride);
            }
            corners.polygons(kind.equals("triangles"));
        } else {
            for (int p : document.children(primitive, "p")) {
                indices.truncate(0);
                document.indices(p, indices);
                corners.run(kind);
            }
            for (int withHoles : document.children(primitive, "ph")) {
                int outer = tree.child(withHoles, "p");
                if (outer != XmlTree.NONE) {
                    indices.truncate(0);
                    document.indices(outer, indices);
                    corners.run(kind);
                }
                document.warnOnce(ColladaWarning.Kind.NOT_DRAWN, withHoles, "a polygon's holes are not cut out");
            }
        }
    }

    /** The material a primitive's symbol is bound to (or, unbound, the material of that id); -1 for none. */
    private int material(int primitive, Map<String, Integer> bindings) throws ColladaException {
        String symbol = tree.attribute(primitive, "material");
        if (symbol.isEmpty()) {
            return -1;
        }
        Integer material = bindings.get(symbol);
        if (material == null) {
            material = document.byId(symbol, "material");
        }
        if (material == null || material == XmlTree.NONE) {
            return -1;
        }
        String name = tree.attribute(material, "id");
        return mesh.material(name.isEmpty() ? symbol : name, materials.colour(material));
    }

    /** Turns the index list of one primitive into polygons of the output. */
    private final class Corners {
        private final int primitive;
        private final int stride;
        private final int vertexOffset;
        private final int normalOffset;
        private final int[] positions;
        private final int[] normals;
        private final int material;
        private final boolean mirrored;

        Corners(int primitive, int stride, int vertexOffset, int normalOffset, int[] positions, int[] normals,
                int material, boolean mirrored) {
            this.primitive = primitive;
            this.stride = stride;
            this.vertexOffset = vertexOffset;
            this.normalOffset = normalOffset;
            this.positions = positions;
            this.normals = normals;
            this.material = material;
            this.mirrored = mirrored;
        }

        /** The whole index list as triangles, or as polygons of the sizes read. */
        void polygons(boolean triangles) throws ColladaException {
            int cornerCount = indices.size() / stride;
            int first = 0;
            int faces = triangles ? cornerCount / 3 : sizes.size();
            for (int face = 0; face < faces; face++) {
                int size = triangles ? 3 : sizes.get(face);
                if (first + (long) size > cornerCount) {
                    throw document.error(primitive, "its polygons need " + (first + (long) size)
                            + " corners; its <p> gives " + cornerCount);
                }
                polygon(first, size);
                first += size;
            }
        }

        /** One {@code <p>} of a {@code <polygons>}, {@code <trifans>} or {@code <tristrips>}. */
        void run(String kind) throws ColladaException {
            int cornerCount = indices.size() / stride;
            if (!kind.equals("tristrips")) {
                polygon(0, cornerCount);
                return;
            }
            for (int i = 0; i + 3 <= cornerCount; i++) {
                // Every other triangle of a strip runs the other way round; swapping its first two corners keeps
                // the strip's faces turned alike.
                polygon(i, 3, i % 2 == 1);
            }
        }

        private void polygon(int first, int size) throws ColladaException {
            polygon(first, size, false);
        }

        /** The polygon of the {@code size} corners from {@code first}; the first two swapped where asked. */
        private void polygon(int first, int size, boolean swapFirstTwo) throws ColladaException {
            if (size < 3) {
                document.warn(ColladaWarning.Kind.DEGENERATE_FACE, primitive, "a polygon of " + size
                        + " corners is left out");
                return;
            }
            if (cornerPositions.length < size) {
                cornerPositions = new int[Math.max(size, 2 * cornerPositions.length)];
                cornerNormals = new int[cornerPositions.length];
            }
            for (int i = 0; i < size; i++) {
                int at = (first + (swapFirstTwo && i < 2 ? 1 - i : i)) * stride;
                int position = indices.get(at + vertexOffset);
                if (position >= positions.length) {
                    throw document.error(primitive, "index " + position + " is beyond its " + positions.length
                            + " positions");
                }
                if (positions[position] < 0) {
                    return;
                }
                cornerPositions[i] = positions[position];
                if (normals == null) {
                    cornerNormals[i] = -1;
                } else {
                    int normal = indices.get(at + normalOffset);
                    if (normal >= normals.length) {
                        throw document.error(primitive, "normal index " + normal + " is beyond its "
                                + normals.length + " normals");
                    }
                    cornerNormals[i] = normals[normal];
                }
            }
            if (!mesh.addFace(material, cornerPositions, cornerNormals, 0, size, mirrored)) {
                throw document.error(primitive, "instances more than " + ColladaMesh.MAX_TRIANGLES
                        + " triangles in all");
            }
        }
    }
}
