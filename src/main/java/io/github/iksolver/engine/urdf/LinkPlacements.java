package io.github.iksolver.engine.urdf;

import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.math.Matrix4f;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Where every link of a URDF robot sits on a joint system read from it: on the frame of the
 * last movable joint above it (or on the base's frame, the world) at a fixed offset. The
 * offset folds in the fixed joints between, and joints the system does not span (another
 * branch, links above the base) at their rest values. So the whole robot can be drawn from the
 * frames the engine computes.
 */
public final class LinkPlacements {
    /** No links: a system built from bones. */
    public static final LinkPlacements NONE = new LinkPlacements(0);

    private final List<String> names;
    /** The names in the file's order, for {@link #names()}; the placing order until {@link #orderAs} is called. */
    private List<String> ordered;
    private final Map<String, Integer> index;
    private int[] joints;
    /** Per link: a row-major rotation (9) and a translation (3), from the link to its joint's frame. */
    private double[] offsets;

    /** Room for {@code links} links at once, so that a robot of thousands is not placed into growing tables. */
    LinkPlacements(int links) {
        int room = Math.max(8, links);
        names = new ArrayList<>(room);
        ordered = names;
        index = new HashMap<>(2 * room);
        joints = new int[room];
        offsets = new double[12 * room];
    }

    /**
     * Places {@code link} on {@code joint}'s frame (-1: the base) at {@code rotation} and {@code translation}; a link
     * placed twice keeps its first place.
     */
    void add(String link, int joint, double[] rotation, double[] translation) {
        if (index.containsKey(link)) {
            return;
        }
        int i = names.size();
        if (i == joints.length) {
            joints = java.util.Arrays.copyOf(joints, 2 * i);
            offsets = java.util.Arrays.copyOf(offsets, 24 * i);
        }
        names.add(link);
        index.put(link, i);
        joints[i] = joint;
        System.arraycopy(rotation, 0, offsets, 12 * i, 9);
        System.arraycopy(translation, 0, offsets, 12 * i + 9, 3);
    }

    boolean contains(String link) {
        return index.containsKey(link);
    }

    /** The joint whose frame {@code link} rides on (-1: the base); links of one joint move as one body. */
    public int joint(String link) {
        return joints[index.get(link)];
    }

    /** The link's offset as {rotation (9), translation (3)}. */
    double[] offset(String link) {
        int i = index.get(link);
        return java.util.Arrays.copyOfRange(offsets, 12 * i, 12 * i + 12);
    }

    public List<String> names() {
        return List.copyOf(ordered);
    }

    /** Lists the names in {@code order} (the file's), leaving out the links not placed. */
    void orderAs(List<String> order) {
        List<String> placed = new ArrayList<>();
        for (String link : order) {
            if (index.containsKey(link)) {
                placed.add(link);
            }
        }
        ordered = placed;
    }

    /**
     * The link's world transform with the chain as it is now ({@link KinematicTree#update()} done).
     *
     * @throws IllegalArgumentException if there is no such link
     */
    public Matrix4f transform(KinematicTree chain, String link) {
        Integer i = link == null ? null : index.get(link);
        if (i == null) {
            throw new IllegalArgumentException("link must be one of the robot's links " + names + ", was "
                    + (link == null ? "null" : "'" + link + "'"));
        }
        int j = joints[i];
        int o = 12 * i;
        float[] m = new float[16];
        for (int row = 0; row < 3; row++) {
            double fx = j < 0 ? (row == 0 ? 1 : 0) : chain.rotation(j, row, 0);
            double fy = j < 0 ? (row == 1 ? 1 : 0) : chain.rotation(j, row, 1);
            double fz = j < 0 ? (row == 2 ? 1 : 0) : chain.rotation(j, row, 2);
            for (int column = 0; column < 3; column++) {
                m[4 * row + column] = (float) (fx * offsets[o + column] + fy * offsets[o + 3 + column]
                        + fz * offsets[o + 6 + column]);
            }
            double base = j < 0 ? 0 : chain.position(j, row);
            m[4 * row + 3] = (float) (base + fx * offsets[o + 9] + fy * offsets[o + 10] + fz * offsets[o + 11]);
        }
        m[15] = 1;
        return new Matrix4f(m);
    }
}
