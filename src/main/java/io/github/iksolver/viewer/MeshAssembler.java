package io.github.iksolver.viewer;

/**
 * Turns parsed OBJ faces into the renderer's arrays: fan-triangulated faces over vertices that
 * each carry a position, a unit normal and a diffuse colour. Corners that share a position, a
 * normal and a material share a vertex. Where the file gives no normal, the corner gets its face's
 * normal (flat), or, in a smoothing group, the area-weighted average of the normals of the faces
 * around its position in that group (smooth). Normals are computed in double, so that
 * coordinates near the float range do not overflow them; a face that uses a non-finite position
 * is left out (with a warning), so that no NaN reaches the rasteriser.
 */
final class MeshAssembler {
    /** The colour of faces without a material or whose material has no readable Kd. */
    static final float[] DEFAULT_COLOUR = {0.86f, 0.82f, 0.72f};

    private final ObjParser obj;
    private final float[][] materialColours;
    private final MeshWarnings warnings;
    private final String fileName;
    private double[] faceNormals;
    private IntTripleMap smoothKeys;
    private double[] smoothNormals;
    /** Whether each face is drawn: false for one that uses a non-finite position. */
    private boolean[] drawn;

    float[] positions;
    float[] normals;
    float[] colours;
    int[] triangles;

    MeshAssembler(ObjParser obj, MaterialLibrary materials, MeshWarnings warnings, String fileName) {
        this.obj = obj;
        this.warnings = warnings;
        this.fileName = fileName;
        this.materialColours = new float[obj.materialNames.size()][];
        for (int m = 0; m < materialColours.length; m++) {
            materialColours[m] = materials.diffuse(obj.materialNames.get(m), DEFAULT_COLOUR);
        }
    }

    MeshAssembler assemble() {
        int faces = obj.faceStarts.size();
        int corners = obj.cornerPositions.size();
        findDrawnFaces(faces, corners);
        computeFaceNormals(faces, corners);
        computeSmoothNormals(faces, corners);
        IntTripleMap vertices = new IntTripleMap(corners);
        int[] cornerVertex = new int[corners];
        // Each vertex is written once, from the first corner that makes it: its face, corner and normal key.
        IntList firstFace = new IntList();
        IntList firstCorner = new IntList();
        IntList firstKey = new IntList();
        int triangleCount = 0;
        for (int f = 0; f < faces; f++) {
            if (!drawn[f]) {
                continue;
            }
            int start = obj.faceStarts.get(f);
            int end = f + 1 < faces ? obj.faceStarts.get(f + 1) : corners;
            triangleCount += end - start - 2;
            for (int c = start; c < end; c++) {
                int key = normalKey(f, c);
                int vertex = vertices.indexOf(obj.cornerPositions.get(c), key, obj.faceMaterials.get(f));
                if (vertex == firstCorner.size()) {
                    firstFace.add(f);
                    firstCorner.add(c);
                    firstKey.add(key);
                }
                cornerVertex[c] = vertex;
            }
        }
        int count = vertices.size();
        positions = new float[3 * count];
        normals = new float[3 * count];
        colours = new float[3 * count];
        for (int v = 0; v < count; v++) {
            writeVertex(v, firstFace.get(v), firstCorner.get(v), firstKey.get(v));
        }
        triangles = new int[3 * triangleCount];
        int t = 0;
        for (int f = 0; f < faces; f++) {
            if (!drawn[f]) {
                continue;
            }
            int start = obj.faceStarts.get(f);
            int end = f + 1 < faces ? obj.faceStarts.get(f + 1) : corners;
            for (int c = start + 1; c + 1 < end; c++) {
                triangles[t++] = cornerVertex[start];
                triangles[t++] = cornerVertex[c];
                triangles[t++] = cornerVertex[c + 1];
            }
        }
        return this;
    }

    /**
     * What makes a corner's normal: a file normal (its index, >= 0), a smooth normal (-2 minus the
     * slot of its position and group) or a flat one (-2 minus the count of smooth slots minus its
     * face), so that equal keys mean equal normals.
     */
    private int normalKey(int face, int corner) {
        int fileNormal = obj.cornerNormals.get(corner);
        if (fileNormal >= 0 && fileNormalUsable(fileNormal)) {
            return fileNormal;
        }
        int group = obj.faceSmoothing.get(face);
        if (group != 0) {
            return -2 - smoothKeys.indexOf(obj.cornerPositions.get(corner), group, 0);
        }
        return -2 - smoothKeys.size() - face;
    }

    private boolean fileNormalUsable(int normal) {
        double x = obj.normals.get(3 * normal);
        double y = obj.normals.get(3 * normal + 1);
        double z = obj.normals.get(3 * normal + 2);
        double squared = x * x + y * y + z * z;
        return squared > 0 && squared < Double.POSITIVE_INFINITY;
    }

    private void findDrawnFaces(int faces, int corners) {
        drawn = new boolean[faces];
        for (int f = 0; f < faces; f++) {
            int start = obj.faceStarts.get(f);
            int end = f + 1 < faces ? obj.faceStarts.get(f + 1) : corners;
            boolean finite = true;
            for (int c = start; c < end && finite; c++) {
                int p = 3 * obj.cornerPositions.get(c);
                finite = Float.isFinite(obj.positions.get(p)) && Float.isFinite(obj.positions.get(p + 1))
                        && Float.isFinite(obj.positions.get(p + 2));
            }
            drawn[f] = finite;
            if (!finite) {
                warnings.add(MeshWarning.Kind.FACE_WITH_NON_FINITE_VERTEX, fileName, obj.faceLines.get(f),
                        "a face that uses a non-finite vertex: skipped");
            }
        }
    }

    private void writeVertex(int vertex, int face, int corner, int key) {
        int p = obj.cornerPositions.get(corner);
        int o = 3 * vertex;
        positions[o] = obj.positions.get(3 * p);
        positions[o + 1] = obj.positions.get(3 * p + 1);
        positions[o + 2] = obj.positions.get(3 * p + 2);
        if (key >= 0) {
            setUnit(o, obj.normals.get(3 * key), obj.normals.get(3 * key + 1), obj.normals.get(3 * key + 2));
        } else if (-2 - key < smoothKeys.size()) {
            int s = 3 * (-2 - key);
            setUnit(o, smoothNormals[s], smoothNormals[s + 1], smoothNormals[s + 2]);
        } else {
            setUnit(o, faceNormals[3 * face], faceNormals[3 * face + 1], faceNormals[3 * face + 2]);
        }
        int material = obj.faceMaterials.get(face);
        float[] colour = material >= 0 ? materialColours[material] : DEFAULT_COLOUR;
        colours[o] = colour[0];
        colours[o + 1] = colour[1];
        colours[o + 2] = colour[2];
    }

    private void setUnit(int o, double x, double y, double z) {
        // Scaled first: a normal of coordinates near the float range squares beyond even a double.
        double largest = Math.max(Math.abs(x), Math.max(Math.abs(y), Math.abs(z)));
        if (largest > 0 && largest < Double.POSITIVE_INFINITY) {
            x /= largest;
            y /= largest;
            z /= largest;
        }
        double length = Math.sqrt(x * x + y * y + z * z);
        if (length > 0 && length < Double.POSITIVE_INFINITY) {
            normals[o] = (float) (x / length);
            normals[o + 1] = (float) (y / length);
            normals[o + 2] = (float) (z / length);
        } else {
            normals[o + 1] = 1;
        }
    }

    /** Newell's method: a polygon's normal, with length twice its area, robust for non-planar faces. */
    private void computeFaceNormals(int faces, int corners) {
        faceNormals = new double[3 * faces];
        for (int f = 0; f < faces; f++) {
            if (!drawn[f]) {
                continue;
            }
            int start = obj.faceStarts.get(f);
            int end = f + 1 < faces ? obj.faceStarts.get(f + 1) : corners;
            double nx = 0;
            double ny = 0;
            double nz = 0;
            for (int c = start; c < end; c++) {
                int a = 3 * obj.cornerPositions.get(c);
                int b = 3 * obj.cornerPositions.get(c + 1 < end ? c + 1 : start);
                double ax = obj.positions.get(a);
                double ay = obj.positions.get(a + 1);
                double az = obj.positions.get(a + 2);
                double bx = obj.positions.get(b);
                double by = obj.positions.get(b + 1);
                double bz = obj.positions.get(b + 2);
                nx += (ay - by) * (az + bz);
                ny += (az - bz) * (ax + bx);
                nz += (ax - bx) * (ay + by);
            }
            faceNormals[3 * f] = nx;
            faceNormals[3 * f + 1] = ny;
            faceNormals[3 * f + 2] = nz;
        }
    }

    private void computeSmoothNormals(int faces, int corners) {
        smoothKeys = new IntTripleMap(16);
        double[] accumulated = new double[0];
        for (int f = 0; f < faces; f++) {
            int group = obj.faceSmoothing.get(f);
            if (group == 0 || !drawn[f]) {
                continue;
            }
            int start = obj.faceStarts.get(f);
            int end = f + 1 < faces ? obj.faceStarts.get(f + 1) : corners;
            for (int c = start; c < end; c++) {
                if (obj.cornerNormals.get(c) >= 0 && fileNormalUsable(obj.cornerNormals.get(c))) {
                    continue;
                }
                int slot = smoothKeys.indexOf(obj.cornerPositions.get(c), group, 0);
                if (3 * slot + 2 >= accumulated.length) {
                    accumulated = java.util.Arrays.copyOf(accumulated, Math.max(48, accumulated.length * 2));
                }
                accumulated[3 * slot] += faceNormals[3 * f];
                accumulated[3 * slot + 1] += faceNormals[3 * f + 1];
                accumulated[3 * slot + 2] += faceNormals[3 * f + 2];
            }
        }
        smoothNormals = accumulated;
    }
}
