package io.github.iksolver.viewer;

import io.github.iksolver.viewer.arrays.IntTripleMap;

import java.util.Arrays;

/**
 * Turns parsed OBJ faces into the renderer's arrays: fan-triangulated faces over vertices that
 * each carry a position, a unit normal and a diffuse colour. Corners that share a position, a
 * normal and a material share a vertex. Where the file gives no (usable) normal, the corner gets
 * its face's normal (flat), or, in a smoothing group, the area-weighted average of the normals of
 * the faces around its position in that group (smooth). Normals are computed in double and
 * scaled before they are normalised, so that coordinates near the float range cannot overflow
 * them into a NaN.
 *
 * <p>Built for speed and little garbage: vertices are found through a chain per position (most
 * positions make one or a few vertices), every output array is allocated once at its final size,
 * and face normals are computed only where a corner needs one.
 */
final class MeshAssembler {
    /** The colour of faces without a material or whose material has no readable Kd. */
    static final float[] DEFAULT_COLOUR = {0.86f, 0.82f, 0.72f};

    private final ObjParser obj;
    private final float[][] materialColours;
    /** Smooth-normal slots, one per (position, smoothing group) that needs one; null if none does. */
    private IntTripleMap smoothKeys;
    private double[] smoothNormals;
    private final double[] newell = new double[3];

    /**
     * Per vertex: its position, normal key, material, first face (for a flat normal) and the next vertex at its
     * position.
     */
    private int[] vertexPosition;
    private int[] vertexKey;
    private int[] vertexMaterial;
    private int[] vertexFace;
    private int[] vertexNext;
    private int vertexCount;

    float[] positions;
    float[] normals;
    float[] colours;
    int[] triangles;

    MeshAssembler(ObjParser obj, MaterialLibrary materials) {
        this.obj = obj;
        this.materialColours = new float[obj.materialNames.size()][];
        for (int m = 0; m < materialColours.length; m++) {
            materialColours[m] = materials.diffuse(obj.materialNames.get(m), DEFAULT_COLOUR);
        }
    }

    private int faceEnd(int face) {
        return face + 1 < obj.faceStarts.size() ? obj.faceStarts.get(face + 1) : obj.cornerPositions.size();
    }

    MeshAssembler assemble() {
        int faces = obj.faceStarts.size();
        accumulateSmoothNormals(faces);
        int slots = smoothKeys == null ? 0 : smoothKeys.size();
        int positionCount = obj.positions.size() / 3;
        int[] head = new int[positionCount];
        Arrays.fill(head, -1);
        int expected = Math.max(16, Math.max(positionCount, obj.normals.size() / 3));
        vertexPosition = new int[expected];
        vertexKey = new int[expected];
        vertexMaterial = new int[expected];
        vertexFace = new int[expected];
        vertexNext = new int[expected];
        triangles = new int[3 * (obj.cornerPositions.size() - 2 * faces)];
        int t = 0;
        int run = 0;
        int material = -1;
        int group = 0;
        for (int f = 0; f < faces; f++) {
            while (run < obj.runStarts.size() && obj.runStarts.get(run) == f) {
                material = obj.runMaterials.get(run);
                group = obj.runSmoothing.get(run);
                run++;
            }
            int start = obj.faceStarts.get(f);
            int end = faceEnd(f);
            int first = -1;
            int previous = -1;
            for (int c = start; c < end; c++) {
                int p = obj.cornerPositions.get(c);
                int key = normalKey(c, p, group, slots, f);
                int vertex = head[p];
                while (vertex >= 0 && (vertexKey[vertex] != key || vertexMaterial[vertex] != material)) {
                    vertex = vertexNext[vertex];
                }
                if (vertex < 0) {
                    vertex = addVertex(p, key, material, f, head);
                }
                if (first < 0) {
                    first = vertex;
                } else if (previous >= 0 && c >= start + 2) {
                    triangles[t++] = first;
                    triangles[t++] = previous;
                    triangles[t++] = vertex;
                }
                previous = vertex;
            }
        }
        writeVertices(slots);
        return this;
    }

    private int addVertex(int position, int key, int material, int face, int[] head) {
        if (vertexCount == vertexKey.length) {
            int capacity = 2 * vertexCount;
            vertexPosition = Arrays.copyOf(vertexPosition, capacity);
            vertexKey = Arrays.copyOf(vertexKey, capacity);
            vertexMaterial = Arrays.copyOf(vertexMaterial, capacity);
            vertexFace = Arrays.copyOf(vertexFace, capacity);
            vertexNext = Arrays.copyOf(vertexNext, capacity);
        }
        int vertex = vertexCount++;
        vertexPosition[vertex] = position;
        vertexKey[vertex] = key;
        vertexMaterial[vertex] = material;
        vertexFace[vertex] = face;
        vertexNext[vertex] = head[position];
        head[position] = vertex;
        return vertex;
    }

    /**
     * What makes a corner's normal: a file normal (its index, >= 0), a smooth normal (-2 minus its
     * slot) or a flat one (-2 minus the count of smooth slots minus its face), so that equal keys
     * mean equal normals.
     */
    private int normalKey(int corner, int position, int group, int slots, int face) {
        int fileNormal = obj.cornerNormals.get(corner);
        if (fileNormal >= 0 && fileNormalUsable(fileNormal)) {
            return fileNormal;
        }
        if (group != 0) {
            return -2 - smoothKeys.indexOf(position, group, 0);
        }
        return -2 - slots - face;
    }

    private boolean fileNormalUsable(int normal) {
        double x = obj.normals.get(3 * normal);
        double y = obj.normals.get(3 * normal + 1);
        double z = obj.normals.get(3 * normal + 2);
        double squared = x * x + y * y + z * z;
        return squared > 0 && squared < Double.POSITIVE_INFINITY;
    }

    private void writeVertices(int slots) {
        int count = vertexCount;
        positions = new float[3 * count];
        normals = new float[3 * count];
        colours = new float[3 * count];
        int flatFace = -1;
        for (int v = 0; v < count; v++) {
            int o = 3 * v;
            int p = 3 * vertexPosition[v];
            positions[o] = obj.positions.get(p);
            positions[o + 1] = obj.positions.get(p + 1);
            positions[o + 2] = obj.positions.get(p + 2);
            int key = vertexKey[v];
            if (key >= 0) {
                setUnit(o, obj.normals.get(3 * key), obj.normals.get(3 * key + 1), obj.normals.get(3 * key + 2));
            } else if (-2 - key < slots) {
                int s = 3 * (-2 - key);
                setUnit(o, smoothNormals[s], smoothNormals[s + 1], smoothNormals[s + 2]);
            } else {
                // A flat face's vertices are made one after another: its normal is computed once.
                if (vertexFace[v] != flatFace) {
                    flatFace = vertexFace[v];
                    faceNormal(flatFace);
                }
                setUnit(o, newell[0], newell[1], newell[2]);
            }
            int material = vertexMaterial[v];
            float[] colour = material >= 0 ? materialColours[material] : DEFAULT_COLOUR;
            colours[o] = colour[0];
            colours[o + 1] = colour[1];
            colours[o + 2] = colour[2];
        }
    }

    private void setUnit(int o, double x, double y, double z) {
        // Scaled first: a normal of coordinates near the float range squares beyond even a double.
        double largest = Math.max(Math.abs(x), Math.max(Math.abs(y), Math.abs(z)));
        if (largest > 0 && largest < Double.POSITIVE_INFINITY) {
            x /= largest;
            y /= largest;
            z /= largest;
            double length = Math.sqrt(x * x + y * y + z * z);
            normals[o] = (float) (x / length);
            normals[o + 1] = (float) (y / length);
            normals[o + 2] = (float) (z / length);
        } else {
            normals[o + 1] = 1;
        }
    }

    /**
     * Newell's method into {@link #newell}: a polygon's normal, of length twice its area, robust for non-planar faces.
     */
    private void faceNormal(int face) {
        int start = obj.faceStarts.get(face);
        int end = faceEnd(face);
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
        newell[0] = nx;
        newell[1] = ny;
        newell[2] = nz;
    }

    /** Sums the face normals around each (position, group) whose corners need a smooth normal. */
    private void accumulateSmoothNormals(int faces) {
        int run = 0;
        int group = 0;
        double[] accumulated = null;
        for (int f = 0; f < faces; f++) {
            while (run < obj.runStarts.size() && obj.runStarts.get(run) == f) {
                group = obj.runSmoothing.get(run);
                run++;
            }
            if (group == 0) {
                continue;
            }
            int start = obj.faceStarts.get(f);
            int end = faceEnd(f);
            boolean computed = false;
            for (int c = start; c < end; c++) {
                if (obj.cornerNormals.get(c) >= 0 && fileNormalUsable(obj.cornerNormals.get(c))) {
                    continue;
                }
                if (!computed) {
                    faceNormal(f);
                    computed = true;
                }
                if (smoothKeys == null) {
                    smoothKeys = new IntTripleMap(Math.max(16, obj.positions.size() / 3));
                    accumulated = new double[48];
                }
                int slot = smoothKeys.indexOf(obj.cornerPositions.get(c), group, 0);
                if (3 * slot + 2 >= accumulated.length) {
                    accumulated = Arrays.copyOf(accumulated, accumulated.length * 2);
                }
                accumulated[3 * slot] += newell[0];
                accumulated[3 * slot + 1] += newell[1];
                accumulated[3 * slot + 2] += newell[2];
            }
        }
        smoothNormals = accumulated;
    }
}
