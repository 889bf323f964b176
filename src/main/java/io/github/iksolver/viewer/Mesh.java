package io.github.iksolver.viewer;

import io.github.iksolver.ik.BoneShape;
import io.github.iksolver.math.Point3Df;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;

/**
 * A triangle mesh read from a Wavefront OBJ file, to draw for a bone or on its own.
 *
 * <p>Every vertex has a position, a unit normal and a diffuse colour (from the {@code Kd} of its
 * face's material, or a bone-like default). Faces of any size are fan-triangulated. A mesh is
 * immutable. For drawing a bone, model it along +X from the joint at the origin, as
 * {@code Bone.obj} is: {@link Camera} scales it so that its largest x reaches the bone's end.
 */
public final class Mesh implements BoneShape {
    /** Where bundled models live on the class path. */
    static final String ASSETS = "/assets/";

    private final String name;
    private final int positionCount;
    private final Bounds bounds;
    private final float[] positions;
    private final float[] normals;
    private final float[] colours;
    private final int[] triangles;

    /**
     * The manual's {@code new Mesh("Bone.obj")}: a bundled model by its bare name (from the class
     * path, so it works from the jar), or else a file path.
     *
     * @param name a bundled model's name, such as {@code "Bone.obj"}, or a path
     * @throws UncheckedIOException wrapping an {@link ObjFormatException} if the file is malformed,
     *     or a {@link NoSuchFileException} if there is no such model or file
     * @throws IllegalArgumentException if {@code name} is null or empty
     */
    public Mesh(String name) {
        this(read(name));
    }

    private Mesh(MeshData data) {
        this.name = data.name;
        this.positionCount = data.positionCount;
        this.bounds = data.bounds;
        this.positions = data.positions;
        this.normals = data.normals;
        this.colours = data.colours;
        this.triangles = data.triangles;
    }

    /** What a mesh is built from. */
    private record MeshData(String name, int positionCount, Bounds bounds, float[] positions, float[] normals,
                            float[] colours, int[] triangles) {
    }

    private static MeshData read(String name) {
        if (name == null || name.isEmpty()) {
            throw new IllegalArgumentException("name must name a model or a file, was " + (name == null ? "null" : "empty"));
        }
        try {
            if (!name.contains("/") && !name.contains("\\")) {
                byte[] bundled = resource(name);
                if (bundled != null) {
                    return parse(bundled, name, Mesh::resource);
                }
            }
            return readFile(Path.of(name));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * Reads an OBJ file; an {@code mtllib} it names is looked for beside it.
     *
     * @throws ObjFormatException if the file is malformed, naming the line
     * @throws IOException if it cannot be read
     */
    public static Mesh load(Path file) throws IOException {
        if (file == null) {
            throw new IllegalArgumentException("file must not be null");
        }
        return new Mesh(readFile(file));
    }

    private static MeshData readFile(Path file) throws IOException {
        byte[] bytes = Files.readAllBytes(file);
        Path folder = file.toAbsolutePath().getParent();
        return parse(bytes, file.toString(), library -> {
            Path mtl = folder.resolve(library);
            return Files.isRegularFile(mtl) ? Files.readAllBytes(mtl) : null;
        });
    }

    /** Finds a material library by name; null if there is none. */
    private interface LibraryResolver {
        byte[] find(String name) throws IOException;
    }

    private static byte[] resource(String name) throws IOException {
        try (InputStream in = Mesh.class.getResourceAsStream(ASSETS + name)) {
            return in == null ? null : in.readAllBytes();
        }
    }

    private static MeshData parse(byte[] bytes, String name, LibraryResolver libraries) throws IOException {
        ObjParser obj = new ObjParser(bytes, name).parse();
        MaterialLibrary materials = new MaterialLibrary();
        for (String library : obj.materialLibraries) {
            byte[] mtl;
            try {
                mtl = libraries.find(library);
            } catch (IOException | RuntimeException unreadable) {
                // A material library that cannot be read leaves the default colour, as a missing one does.
                mtl = null;
            }
            if (mtl != null) {
                materials.read(mtl);
            }
        }
        MeshAssembler assembled = new MeshAssembler(obj, materials).assemble();
        int count = obj.positions.size() / 3;
        return new MeshData(name, count, bounds(obj.positions, count), assembled.positions, assembled.normals,
                assembled.colours, assembled.triangles);
    }

    /**
     * A mesh from triangles given directly, with smooth normals and the default colour.
     *
     * @param positions three floats per position
     * @param triangles three 0-based position indices per triangle, counter-clockwise seen from outside
     * @throws IllegalArgumentException if an array is null, not a multiple of three long, holds a
     *     non-finite coordinate or an index out of range
     */
    public static Mesh fromTriangles(float[] positions, int[] triangles) {
        if (positions == null || triangles == null || positions.length % 3 != 0 || triangles.length % 3 != 0) {
            throw new IllegalArgumentException("positions and triangles must be non-null and hold triples");
        }
        ObjParser raw = new ObjParser(new byte[0], "triangles");
        for (int i = 0; i < positions.length; i++) {
            if (!Float.isFinite(positions[i])) {
                throw new IllegalArgumentException("positions[" + i + "] must be finite, was " + positions[i]);
            }
            raw.positions.add(positions[i]);
        }
        int count = positions.length / 3;
        for (int i = 0; i < triangles.length; i++) {
            if (triangles[i] < 0 || triangles[i] >= count) {
                throw new IllegalArgumentException("triangles[" + i + "] must be in [0, " + count + "), was "
                        + triangles[i]);
            }
            if (i % 3 == 0) {
                raw.faceStarts.add(i);
                raw.faceMaterials.add(-1);
                raw.faceSmoothing.add(1);
            }
            raw.cornerPositions.add(triangles[i]);
            raw.cornerNormals.add(-1);
        }
        MeshAssembler assembled = new MeshAssembler(raw, new MaterialLibrary()).assemble();
        return new Mesh(new MeshData("triangles", count, bounds(raw.positions, count), assembled.positions,
                assembled.normals, assembled.colours, assembled.triangles));
    }

    private static Bounds bounds(FloatList positions, int count) {
        if (count == 0) {
            return new Bounds(Point3Df.ORIGIN, Point3Df.ORIGIN);
        }
        float[] min = {Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY};
        float[] max = {Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY};
        for (int i = 0; i < count; i++) {
            for (int k = 0; k < 3; k++) {
                float value = positions.get(3 * i + k);
                min[k] = Math.min(min[k], value);
                max[k] = Math.max(max[k], value);
            }
        }
        return new Bounds(new Point3Df(min[0], min[1], min[2]), new Point3Df(max[0], max[1], max[2]));
    }

    /** @return the file or model name this mesh was read from */
    public String getName() {
        return name;
    }

    /** @return the number of {@code v} lines of the file */
    public int positionCount() {
        return positionCount;
    }

    /** @return the number of triangles after fan-triangulating every face */
    public int triangleCount() {
        return triangles.length / 3;
    }

    /** @return the number of distinct vertices drawn (position, normal and colour together) */
    public int vertexCount() {
        return positions.length / 3;
    }

    /** @return the box of all positions in the file; at the origin for a file without any */
    public Bounds bounds() {
        return bounds;
    }

    float[] positions() {
        return positions;
    }

    float[] normals() {
        return normals;
    }

    float[] colours() {
        return colours;
    }

    int[] triangles() {
        return triangles;
    }

    @Override
    public String toString() {
        return "Mesh '" + name + "' (" + positionCount + " positions, " + triangleCount() + " triangles)";
    }
}
