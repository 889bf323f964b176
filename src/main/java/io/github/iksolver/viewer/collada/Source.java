package io.github.iksolver.viewer.collada;

import io.github.iksolver.engine.xml.XmlTree;
import io.github.iksolver.viewer.arrays.FloatList;

/**
 * A {@code <source>}'s vectors: its float array read through its accessor, which says how many
 * vectors there are ({@code count}), how far apart they lie ({@code stride}), where the first
 * starts ({@code offset}) and which of each vector's values are used (its named
 * {@code <param>}s; an unnamed param is a value skipped).
 */
final class Source {
    private final FloatList values;
    private final int count;
    private final int stride;
    private final int offset;
    /** The positions within a vector of the values used, in order. */
    private final int[] used;

    private Source(FloatList values, int count, int stride, int offset, int[] used) {
        this.values = values;
        this.count = count;
        this.stride = stride;
        this.offset = offset;
        this.used = used;
    }

    /** Reads a source of vectors of three values (positions, normals). */
    static Source read(ColladaDocument document, int source) throws ColladaException {
        XmlTree tree = document.tree;
        int accessor = document.path(source, "technique_common", "accessor");
        if (accessor == XmlTree.NONE) {
            throw document.error(source, "has no technique_common/accessor");
        }
        int array = tree.hasAttribute(accessor, "source") ? document.resolve(accessor, "source", "float_array")
                : tree.child(source, "float_array");
        if (array == XmlTree.NONE) {
            throw document.error(source, "has no float_array in this file");
        }
        FloatList values = document.floats(array, document.integer(array, "count", 0));
        int count = document.integer(accessor, "count", 0);
        int stride = Math.max(1, document.integer(accessor, "stride", 1));
        int offset = document.integer(accessor, "offset", 0);
        int[] used = new int[3];
        int found = 0;
        int index = 0;
        for (int param : document.children(accessor, "param")) {
            if (!tree.attribute(param, "name").isEmpty() && found < 3) {
                used[found++] = index;
            }
            index++;
        }
        if (found == 0) {
            for (; found < Math.min(3, stride); found++) {
                used[found] = found;
            }
        }
        if (found < 3 || used[2] >= stride) {
            throw document.error(accessor, "gives " + found + " values a vector within a stride of " + stride
                    + ", where three are needed");
        }
        long last = count == 0 ? 0 : offset + (long) (count - 1) * stride + used[2] + 1;
        if (last > values.size()) {
            throw document.error(accessor, count + " vectors of stride " + stride + " from offset " + offset
                    + " need " + last + " values; the array holds " + values.size());
        }
        return new Source(values, count, stride, offset, used);
    }

    int count() {
        return count;
    }

    /** @return value {@code k} (0, 1 or 2) of vector {@code vector} */
    float value(int vector, int k) {
        return values.get(offset + vector * stride + used[k]);
    }
}
