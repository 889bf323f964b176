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

    public int size() {
        return size;
    }

    public void truncate(int newSize) {
        size = Math.min(size, newSize);
    }
}
