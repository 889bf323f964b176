package io.github.iksolver.viewer.arrays;

import java.util.Arrays;

/** An open-addressing map from three ints to a dense index 0, 1, 2, ..., in insertion order. */
public final class IntTripleMap {
    private int[] keys;
    private int[] values;
    private int mask;
    private int size;

    public IntTripleMap(int expected) {
        int capacity = Integer.highestOneBit(Math.max(16, expected * 2 - 1)) << 1;
        keys = new int[3 * capacity];
        values = new int[capacity];
        Arrays.fill(values, -1);
        mask = capacity - 1;
    }

    public int size() {
        return size;
    }

    /** @return the index of the key, adding it with the next index if it is new */
    public int indexOf(int a, int b, int c) {
        int slot = hash(a, b, c) & mask;
        while (values[slot] >= 0) {
            int k = 3 * slot;
            if (keys[k] == a && keys[k + 1] == b && keys[k + 2] == c) {
                return values[slot];
            }
            slot = (slot + 1) & mask;
        }
        if (2 * (size + 1) > values.length) {
            grow();
            return indexOf(a, b, c);
        }
        keys[3 * slot] = a;
        keys[3 * slot + 1] = b;
        keys[3 * slot + 2] = c;
        values[slot] = size;
        return size++;
    }

    private static int hash(int a, int b, int c) {
        int h = a * 0x9E3779B1 + b * 0x85EBCA77 + c * 0xC2B2AE3D;
        return h ^ (h >>> 15);
    }

    private void grow() {
        int[] oldKeys = keys;
        int[] oldValues = values;
        keys = new int[oldKeys.length * 2];
        values = new int[oldValues.length * 2];
        Arrays.fill(values, -1);
        mask = values.length - 1;
        for (int slot = 0; slot < oldValues.length; slot++) {
            if (oldValues[slot] >= 0) {
                int k = 3 * slot;
                int target = hash(oldKeys[k], oldKeys[k + 1], oldKeys[k + 2]) & mask;
                while (values[target] >= 0) {
                    target = (target + 1) & mask;
                }
                keys[3 * target] = oldKeys[k];
                keys[3 * target + 1] = oldKeys[k + 1];
                keys[3 * target + 2] = oldKeys[k + 2];
                values[target] = oldValues[slot];
            }
        }
    }
}
