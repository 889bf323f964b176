package io.github.iksolver.viewer.collada;

import io.github.iksolver.viewer.arrays.FloatList;
import io.github.iksolver.viewer.arrays.IntList;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * What a COLLADA file draws, flattened into one indexed mesh in metres with z up: every instance
 * of every geometry placed by its node's transform, as polygons over positions and normals, each
 * polygon with its material.
 */
public final class ColladaMesh {
    /**
     * The most triangles a file may instance, in all (16 million): nodes instancing nodes can
     * multiply a small file's geometry beyond any memory.
     */
    public static final long MAX_TRIANGLES = 16_000_000;

    private final FloatList positions = new FloatList(1024);
    private final FloatList normals = new FloatList(1024);
    private final IntList cornerPositions = new IntList(1024);
    private final IntList cornerNormals = new IntList(1024);
    private final IntList faceStarts = new IntList(256);
    private final IntList faceMaterials = new IntList(256);
    private final List<String> materialNames = new ArrayList<>();
    private final List<float[]> materialColours = new ArrayList<>();
    private final Map<String, Integer> materialIndex = new HashMap<>();
    private long triangles;

    ColladaMesh() {
    }

    /** @return three floats a position */
    public FloatList positions() {
        return positions;
    }

    /** @return three floats a normal, of unit length */
    public FloatList normals() {
        return normals;
    }

    /** @return the position of each polygon corner */
    public IntList cornerPositions() {
        return cornerPositions;
    }

    /** @return the normal of each polygon corner, -1 where the file gives none (a normal is to be computed) */
    public IntList cornerNormals() {
        return cornerNormals;
    }

    /** @return the first corner of each polygon */
    public IntList faceStarts() {
        return faceStarts;
    }

    /** @return the material of each polygon: an index into {@link #materialNames()}, or -1 for none */
    public IntList faceMaterials() {
        return faceMaterials;
    }

    /** @return the materials' ids */
    public List<String> materialNames() {
        return materialNames;
    }

    /** @return each material's colour (red, green, blue), null for one without */
    public List<float[]> materialColours() {
        return materialColours;
    }

    int material(String name, float[] colour) {
        Integer index = materialIndex.get(name);
        if (index == null) {
            index = materialNames.size();
            materialIndex.put(name, index);
            materialNames.add(name);
            materialColours.add(colour);
        }
        return index;
    }

    /** Makes room for this many more positions, normals, polygons and corners: each list grows once to its size. */
    void reserve(int positionCount, int normalCount, int faceCount, int cornerCount) {
        positions.reserve(3 * positionCount);
        normals.reserve(3 * normalCount);
        faceStarts.reserve(faceCount);
        faceMaterials.reserve(faceCount);
        cornerPositions.reserve(cornerCount);
        cornerNormals.reserve(cornerCount);
    }

    int addPosition(double x, double y, double z) {
        positions.add((float) x);
        positions.add((float) y);
        positions.add((float) z);
        return positions.size() / 3 - 1;
    }

    int addNormal(double x, double y, double z) {
        normals.add((float) x);
        normals.add((float) y);
        normals.add((float) z);
        return normals.size() / 3 - 1;
    }

    /**
     * Adds a polygon of the corners {@code from} to {@code to} of the given arrays, reversed where {@code mirrored}.
     *
     * @return false where the triangle budget is spent
     */
    boolean addFace(int material, int[] cornerPosition, int[] cornerNormal, int from, int to, boolean mirrored) {
        triangles += to - from - 2;
        if (triangles > MAX_TRIANGLES) {
            return false;
        }
        faceStarts.add(cornerPositions.size());
        faceMaterials.add(material);
        for (int i = 0; i < to - from; i++) {
            int corner = mirrored ? to - 1 - i : from + i;
            cornerPositions.add(cornerPosition[corner]);
            cornerNormals.add(cornerNormal[corner]);
        }
        return true;
    }

    /** @return whether a position budget is left: instancing multiplies positions as it multiplies triangles */
    boolean roomFor(int positionCount) {
        return positions.size() / 3 + (long) positionCount <= 3 * MAX_TRIANGLES;
    }
}
