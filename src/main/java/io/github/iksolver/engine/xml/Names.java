package io.github.iksolver.engine.xml;

import java.nio.charset.Charset;
import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;

/**
 * The element and attribute names of one document, each kept once and numbered: a document of a
 * hundred thousand elements has a few dozen names, so an element stores a number, and comparing
 * names is comparing numbers. Looked up by their bytes while parsing (an open-addressing table),
 * by their text when queried.
 */
final class Names {
    /** What {@link #find} says of a name the document does not use: no element's name. */
    static final int UNUSED = -2;

    private byte[][] bytes = new byte[16][];
    private String[] texts = new String[16];
    private int size;
    /** Slots of name numbers plus one (0: empty), by hash of the bytes. */
    private int[] slots = new int[64];
    private final Map<String, Integer> byText = new HashMap<>();

    int intern(byte[] data, int from, int to, Charset charset) {
        int hash = 1;
        for (int i = from; i < to; i++) {
            hash = 31 * hash + data[i];
        }
        int mask = slots.length - 1;
        for (int slot = mix(hash) & mask; ; slot = (slot + 1) & mask) {
            int entry = slots[slot];
            if (entry == 0) {
                return add(data, from, to, charset, slot);
            }
            if (Arrays.equals(bytes[entry - 1], 0, bytes[entry - 1].length, data, from, to)) {
                return entry - 1;
            }
        }
    }

    private int add(byte[] data, int from, int to, Charset charset, int slot) {
        if (size == bytes.length) {
            bytes = Arrays.copyOf(bytes, 2 * size);
            texts = Arrays.copyOf(texts, 2 * size);
        }
        int id = size++;
        bytes[id] = Arrays.copyOfRange(data, from, to);
        texts[id] = new String(data, from, to - from, charset);
        byText.putIfAbsent(texts[id], id);
        slots[slot] = id + 1;
        if (2 * size > slots.length) {
            rehash();
        }
        return id;
    }

    private void rehash() {
        slots = new int[2 * slots.length];
        int mask = slots.length - 1;
        for (int id = 0; id < size; id++) {
            int hash = 1;
            for (byte b : bytes[id]) {
                hash = 31 * hash + b;
            }
            int slot = mix(hash) & mask;
            while (slots[slot] != 0) {
                slot = (slot + 1) & mask;
            }
            slots[slot] = id + 1;
        }
    }

    private static int mix(int hash) {
        return hash ^ (hash >>> 16);
    }

    /** A string looked up and its number. */
    private record Found(String text, int id) {
    }

    /**
     * The strings last looked up, by the string's hash: a reader asks for the same few names (its
     * literals, the same objects each time) tens of thousands of times, and an identity hit skips
     * the map. Each slot is one immutable pair, so threads that query one tree at once (the links
     * of a robot read by several) each see a whole pair or another, never a text with the wrong number.
     * The URDF reader's two dozen literals collided in 32 slots by their low bits (some 99,000
     * misses reading a 10,000-link chain): 128 slots, the hash's higher bits folded in (18,000).
     */
    private final Found[] recent = new Found[128];

    /** @return the number of the name, or {@link #UNUSED} */
    int find(String text) {
        int hash = text.hashCode();
        int slot = (hash ^ hash >>> 7 ^ hash >>> 16) & (recent.length - 1);
        Found last = recent[slot];
        if (last != null && last.text == text) {
            return last.id;
        }
        Integer id = byText.get(text);
        int found = id == null ? UNUSED : id;
        recent[slot] = new Found(text, found);
        return found;
    }

    String name(int id) {
        return texts[id];
    }
}
