package io.github.iksolver.viewer;

import java.util.Arrays;

/** A growable array of floats, without boxing. */
final class FloatList {
    private float[] values = new float[64];
    private int size;

    void add(float value) {
        if (size == values.length) {
            values = Arrays.copyOf(values, size * 2);
        }
        values[size++] = value;
    }

    float get(int index) {
        return values[index];
    }

    int size() {
        return size;
    }
}
