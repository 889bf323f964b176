package io.github.iksolver.viewer.arrays;

import java.util.Arrays;

/** A growable array of floats, without boxing. */
public final class FloatList {
    private float[] values;
    private int size;

    public FloatList(int capacity) {
        values = new float[Math.max(capacity, 4)];
    }

    public void add(float value) {
        if (size == values.length) {
            values = Arrays.copyOf(values, size * 2);
        }
        values[size++] = value;
    }

    public float get(int index) {
        return values[index];
    }

    /**
     * Makes room for {@code more} values beyond the size: a list whose final size is known grows once, to that
     * size; one grown by many small steps still grows by a quarter at least.
     */
    public void reserve(int more) {
        long needed = (long) size + more;
        if (needed > values.length) {
            values = Arrays.copyOf(values, (int) Math.min(Integer.MAX_VALUE - 8, Math.max(needed, size + (size >> 2))));
        }
    }

    public int size() {
        return size;
    }

    public void truncate(int newSize) {
        size = Math.min(size, newSize);
    }
}
