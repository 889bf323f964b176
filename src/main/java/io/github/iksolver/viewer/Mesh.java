package io.github.iksolver.viewer;

import io.github.iksolver.ik.BoneShape;
import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.viewer.arrays.FloatList;
import io.github.iksolver.viewer.arrays.IntList;
import io.github.iksolver.viewer.files.ModelFiles;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

/**
 * A triangle mesh read from a Wavefront OBJ file (or, by {@link #read(Path, Path)}, an STL or
 * COLLADA file), to draw for a bone or on its own.
 *
 * <p>Every vertex has a position, a unit normal and a diffuse colour (from the {@code Kd} of its
 * face's material, or a bone-like default). Faces of any size are fan-triangulated. A mesh is
 * immutable and safe to share between threads; loading it parses the file into indexed form
 * (about as compact as the text), and the vertex arrays it is drawn from are built once, when it
 * is first drawn. For drawing a bone, model it along +X from the joint at the origin, as
 * {@code Bone.obj} is: {@link Camera} scales it so that its largest x reaches the bone's end.
 */
public final class Mesh implements BoneShape {
    /** Where bundled models live on the class path. */
    static final String ASSETS = "/assets/";
    /** The largest OBJ file read, in bytes (1 GiB): a larger one is refused with an {@link ObjFormatException}. */
    public static final long MAX_FILE_BYTES = 1L << 30;
    /** The largest material library read, in bytes (16 MiB): a larger one is skipped with a warning. */
    public static final long MAX_LIBRARY_BYTES = 16L << 20;
    /** The most warnings a mesh keeps; past them one {@link MeshWarning.Kind#MORE} counts the rest. */
    public static final int MAX_WARNINGS = 1000;

    private final String name;
    private final int positionCount;
    private final int triangleCount;
    private final Bounds bounds;
    private final List<MeshWarning> warnings;
    /** Whether some face has a colour of its own (a material with a Kd), not the default. */
    private final boolean coloured;
    /** What the file said, until the vertex arrays are built from it; then null. Guarded by this. */
    private ObjParser parsed;
    /** The materials' colours, until the vertex arrays are built; then null. Guarded by this. */
    private MaterialLibrary materials;
    /**
     * The vertex arrays the renderer draws, built on first use: a mesh that is loaded and never
     * drawn (a collision mesh, a file read for its bounds) never pays for them. Volatile, and built
     * under this object's lock, so that a mesh is safe to share between threads.
     */
    private volatile MeshAssembler assembled;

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
        this.parsed = data.parsed;
        this.materials = data.materials;
        this.positionCount = data.parsed.positions.size() / 3;
        this.triangleCount = data.parsed.cornerPositions.size() - 2 * data.parsed.faceStarts.size();
        this.bounds = bounds(data.parsed.positions, positionCount);
        this.warnings = data.warnings;
        this.coloured = coloured(data.parsed, data.materials);
    }

    private static boolean coloured(ObjParser parsed, MaterialLibrary materials) {
        for (int run = 0; run < parsed.runMaterials.size(); run++) {
            int material = parsed.runMaterials.get(run);
            if (material >= 0 && materials.diffuse(parsed.materialNames.get(material), null) != null) {
                return true;
            }
        }
        return false;
    }

    /** What a mesh is built from. */
    private record MeshData(String name, ObjParser parsed, MaterialLibrary materials, List<MeshWarning> warnings) {
    }

    private MeshAssembler assembled() {
        MeshAssembler result = assembled;
        if (result == null) {
            synchronized (this) {
                result = assembled;
                if (result == null) {
                    result = new MeshAssembler(parsed, materials).assemble();
                    assembled = result;
                    parsed = null;
                    materials = null;
                }
            }
        }
        return result;
    }

    private static MeshData read(String name) {
        if (name == null || name.isEmpty()) {
            throw new IllegalArgumentException("name must name a model or a file, was " + (name == null ? "null"
                    : "empty"));
        }
        try {
            if (!name.contains("/") && !name.contains("\\")) {
                byte[] bundled = resource(name);
                if (bundled != null) {
                    return parse(bundled, bundled.length, name, (library, line, warnings) -> bundledLibrary(library));
                }
            }
            Path file = Path.of(name);
            return readFile(file, file.toAbsolutePath().getParent());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * Reads an OBJ file; a material library ({@code mtllib}) it names is read only from inside the
     * file's own folder (see {@link #load(Path, Path)}).
     *
     * @param file the OBJ file
     * @return the mesh
     * @throws ObjFormatException if the file is malformed (naming the line), not text, or larger
     *     than {@link #MAX_FILE_BYTES}
     * @throws IOException if it is not a regular file or cannot be read
     */
    public static Mesh load(Path file) throws IOException {
        if (file == null) {
            throw new IllegalArgumentException("file must not be null");
        }
        return new Mesh(readFile(file, file.toAbsolutePath().getParent()));
    }

    /**
     * Reads an OBJ file whose material libraries may lie anywhere inside {@code libraryFolder} (a
     * robot's package, say), named as the file names them: relative to the file's own folder. A
     * library named outside that folder (an absolute path, {@code ..} climbing out, a link leading out) is
     * never read, and nor is one larger than {@link #MAX_LIBRARY_BYTES}; each such library, and
     * one that is missing or unreadable, is skipped with a {@link MeshWarning}, its materials
     * drawn in the default colour. Each library is read at most once, however often it is named.
     *
     * @param file the OBJ file
     * @param libraryFolder the folder its material libraries may lie in
     * @return the mesh
     * @throws ObjFormatException if the file is malformed (naming the line), not text, or larger
     *     than {@link #MAX_FILE_BYTES}
     * @throws IOException if it is not a regular file or cannot be read
     * @throws IllegalArgumentException if an argument is null
     */
    public static Mesh load(Path file, Path libraryFolder) throws IOException {
        if (file == null || libraryFolder == null) {
            throw new IllegalArgumentException("file and libraryFolder must not be null");
        }
        return new Mesh(readFile(file, libraryFolder));
    }

    /**
     * Reads a mesh file in any format the viewer reads, chosen by the file name's ending (any
     * case): OBJ as {@link #load(Path, Path)} reads it, files it names read only from inside
     * {@code folder}; binary or ASCII STL, its facets as flat-shaded triangles; COLLADA
     * ({@code .dae}), its visual scene placed in metres with each face in its material's colour
     * (it names no file that is read).
     *
     * @param file the mesh file
     * @param folder the folder the files it names may lie in
     * @return the mesh
     * @throws IOException if the file is malformed (naming where: an {@link ObjFormatException},
     *     {@link StlFormatException} or {@link ColladaFormatException}), not a regular file, too
     *     large or unreadable
     * @throws IllegalArgumentException if an argument is null, or no format reads the file's
     *     ending (see {@link #canRead(Path)})
     */
    public static Mesh read(Path file, Path folder) throws IOException {
        if (file == null || folder == null) {
            throw new IllegalArgumentException((file == null ? "file" : "folder") + " must not be null");
        }
        MeshFormat format = MeshFormat.forFile(file);
        if (format == null) {
            throw new IllegalArgumentException("file must end in one of " + readableEndings() + ", was " + file);
        }
        return format.read(file, folder);
    }

    /**
     * @param file a mesh file
     * @return whether {@link #read(Path, Path)} reads {@code file}, by its name's ending (any case)
     */
    public static boolean canRead(Path file) {
        return MeshFormat.forFile(file) != null;
    }

    /** @return every file name ending {@link #read(Path, Path)} reads, for a message: {@code "obj, stl, dae"} */
    public static String readableEndings() {
        return MeshFormat.endings();
    }

    private static MeshData readFile(Path file, Path root) throws IOException {
        Path folder = file.toAbsolutePath().getParent();
        ModelFiles.Contents contents;
        try {
            contents = ModelFiles.readReusing(file, MAX_FILE_BYTES);
        } catch (ModelFiles.TooLargeException e) {
            throw new ObjFormatException(file.toString(), 0, "", "the file is larger than the limit of "
                    + MAX_FILE_BYTES + " bytes");
        }
        String fileName = file.toString();
        return parse(contents.bytes(), contents.length(), fileName, (library, line, warnings) -> {
            Path mtl = ModelFiles.inside(root, folder, library);
            if (mtl == null) {
                warnings.add(MeshWarning.Kind.LIBRARY_OUTSIDE_FOLDER, fileName, line,
                        "mtllib " + library + " lies outside " + root + ": not read");
                return null;
            }
            if (!Files.isRegularFile(mtl)) {
                warnings.add(MeshWarning.Kind.LIBRARY_MISSING, fileName, line, "mtllib " + library + ": no such file");
                return null;
            }
            try {
                return ModelFiles.read(mtl, MAX_LIBRARY_BYTES);
            } catch (ModelFiles.TooLargeException e) {
                warnings.add(MeshWarning.Kind.LIBRARY_TOO_LARGE, fileName, line, "mtllib " + library
                        + " is larger than " + MAX_LIBRARY_BYTES + " bytes: not read");
            } catch (IOException e) {
                warnings.add(MeshWarning.Kind.LIBRARY_UNREADABLE, fileName, line, "mtllib " + library + ": "
                        + e.getMessage());
            }
            return null;
        });
    }

    /** Finds a material library by name, saying what it could not read as warnings; null if none. */
    private interface LibraryResolver {
        byte[] find(String name, int line, MeshWarnings warnings) throws IOException;
    }

    private static byte[] bundledLibrary(String name) throws IOException {
        return name.contains("/") || name.contains("\\") || name.contains("..") ? null : resource(name);
    }

    private static byte[] resource(String name) throws IOException {
        try (InputStream in = Mesh.class.getResourceAsStream(ASSETS + name)) {
            return in == null ? null : in.readAllBytes();
        }
    }

    private static MeshData parse(byte[] bytes, int length, String name, LibraryResolver libraries) throws IOException {
        MeshWarnings warnings = new MeshWarnings();
        ObjParser obj = ObjParser.parse(bytes, length, name, warnings);
        MaterialLibrary materials = new MaterialLibrary();
        Set<String> seen = new HashSet<>();
        for (int i = 0; i < obj.materialLibraries.size(); i++) {
            String library = obj.materialLibraries.get(i);
            if (!seen.add(library)) {
                continue;
            }
            byte[] mtl = libraries.find(library, obj.materialLibraryLines.get(i), warnings);
            if (mtl != null) {
                materials.read(mtl);
            }
        }
        return new MeshData(name, obj, materials, warnings.list());
    }

    /**
     * A mesh from triangles given directly, with smooth normals and the default colour.
     *
     * @param positions three floats per position
     * @param triangles three 0-based position indices per triangle, counter-clockwise seen from outside
     * @return the mesh
     * @throws IllegalArgumentException if an array is null, not a multiple of three long, holds a
     *     non-finite coordinate or an index out of range
     */
    public static Mesh fromTriangles(float[] positions, int[] triangles) {
        if (positions == null || triangles == null || positions.length % 3 != 0 || triangles.length % 3 != 0) {
            throw new IllegalArgumentException("positions and triangles must be non-null and hold triples");
        }
        MeshWarnings warnings = new MeshWarnings();
        ObjParser raw = new ObjParser(new byte[0], 0, "triangles", warnings);
        for (int i = 0; i < positions.length; i++) {
            if (!Float.isFinite(positions[i])) {
                throw new IllegalArgumentException("positions[" + i + "] must be finite, was " + positions[i]);
            }
            raw.positions.add(positions[i]);
        }
        int count = positions.length / 3;
        raw.runStarts.add(0);
        raw.runMaterials.add(-1);
        raw.runSmoothing.add(1);
        for (int i = 0; i < triangles.length; i++) {
            if (triangles[i] < 0 || triangles[i] >= count) {
                throw new IllegalArgumentException("triangles[" + i + "] must be in [0, " + count + "), was "
                        + triangles[i]);
            }
            if (i % 3 == 0) {
                raw.faceStarts.add(i);
            }
            raw.cornerPositions.add(triangles[i]);
            raw.cornerNormals.add(-1);
        }
        return new Mesh(new MeshData("triangles", raw, new MaterialLibrary(), warnings.list()));
    }

    /**
     * A mesh from a soup of triangles another format read (three positions, nine floats, a
     * triangle; every coordinate finite), shaded flat, in the default colour.
     */
    static Mesh ofTriangleSoup(String name, FloatList soup, MeshWarnings warnings) {
        // The soup is the positions as it stands (adopted, not copied); each corner its own position.
        int corners = soup.size() / 3;
        IntList cornerPositions = new IntList(corners);
        IntList cornerNormals = new IntList(corners);
        IntList faceStarts = new IntList(corners / 3);
        for (int corner = 0; corner < corners; corner++) {
            if (corner % 3 == 0) {
                faceStarts.add(corner);
            }
            cornerPositions.add(corner);
            cornerNormals.add(-1);
        }
        ObjParser raw = new ObjParser(name, soup, new FloatList(0), cornerPositions, cornerNormals, faceStarts,
                warnings);
        raw.runStarts.add(0);
        raw.runMaterials.add(-1);
        raw.runSmoothing.add(0);
        return new Mesh(new MeshData(name, raw, new MaterialLibrary(), warnings.list()));
    }

    /**
     * A mesh from indexed faces another format read (its lists adopted, runs and material names set): every position
     * finite, every index in range.
     */
    static Mesh ofIndexedFaces(String name, ObjParser faces, MaterialLibrary materials, MeshWarnings warnings) {
        return new Mesh(new MeshData(name, faces, materials, warnings.list()));
    }

    /** The box of the finite positions; at the origin where there are none. */
    private static Bounds bounds(FloatList positions, int count) {
        float[] min = {Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY, Float.POSITIVE_INFINITY};
        float[] max = {Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY, Float.NEGATIVE_INFINITY};
        boolean any = false;
        for (int i = 0; i < count; i++) {
            if (!(Float.isFinite(positions.get(3 * i)) && Float.isFinite(positions.get(3 * i + 1))
                    && Float.isFinite(positions.get(3 * i + 2)))) {
                continue;
            }
            any = true;
            for (int k = 0; k < 3; k++) {
                float value = positions.get(3 * i + k);
                min[k] = Math.min(min[k], value);
                max[k] = Math.max(max[k], value);
            }
        }
        if (!any) {
            return new Bounds(Point3Df.ORIGIN, Point3Df.ORIGIN);
        }
        return new Bounds(new Point3Df(min[0], min[1], min[2]), new Point3Df(max[0], max[1], max[2]));
    }

    /** @return the file or model name this mesh was read from */
    public String getName() {
        return name;
    }

    /**
     * @return the number of positions: an OBJ's {@code v} lines (non-finite ones included), three a triangle of an
     *     STL, the positions of every instance a COLLADA scene places
     */
    public int positionCount() {
        return positionCount;
    }

    /** @return the number of triangles after fan-triangulating every face */
    public int triangleCount() {
        return triangleCount;
    }

    /** @return the number of distinct vertices drawn (position, normal and colour together) */
    public int vertexCount() {
        return assembled().positions.length / 3;
    }

    /**
     * @return the positions of the distinct vertices drawn ({@link #vertexCount()} of them), x, y, z
     *     triples in the mesh's coordinates; a new array
     */
    public float[] vertexPositions() {
        return positions().clone();
    }

    /** @return the box of the finite positions in the file; at the origin for a file without any */
    public Bounds bounds() {
        return bounds;
    }

    /**
     * @return what the loader read leniently (see {@link MeshWarning}), in the order found; unmodifiable, empty for a
     *     clean file
     */
    public List<MeshWarning> warnings() {
        return warnings;
    }

    /**
     * @return whether some face has a colour of its own (its material's {@code Kd}); a mesh without is drawn in the
     *     default colour or one its user gives
     */
    public boolean hasColours() {
        return coloured;
    }

    /**
     * Fits the mesh to a bone: scaled evenly (so a ball joint stays round) until its largest x
     * reaches the bone's end; a mesh with no positive x has its x extent laid from the joint.
     */
    @Override
    public Matrix4f getPlacement(float boneLength) {
        float reach = bounds.max().getX() > 0 ? bounds.max().getX() : bounds.width();
        float scale = reach > 0 ? boneLength / reach : 1;
        Matrix4f placement = Matrix4f.scaling(scale, scale, scale);
        if (!(bounds.max().getX() > 0)) {
            placement = placement.multiply(Matrix4f.translation(new io.github.iksolver.math.Vector3f(
                    -bounds.min().getX(),
                    0, 0)));
        }
        return placement;
    }

    float[] positions() {
        return assembled().positions;
    }

    float[] normals() {
        return assembled().normals;
    }

    float[] colours() {
        return assembled().colours;
    }

    int[] triangles() {
        return assembled().triangles;
    }

    @Override
    public String toString() {
        return "Mesh '" + name + "' (" + positionCount + " positions, " + triangleCount() + " triangles)";
    }
}
