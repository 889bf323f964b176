package io.github.iksolver.testing;

import java.util.Random;

/** Bytes mutated as a fuzzer mutates them, for the readers' fuzz tests. */
public final class Mutations {
    private Mutations() {
    }

    /**
     * @return a copy of {@code seed} after {@code edits} random edits: a byte replaced by one of {@code alphabet} or
     *     by any byte, one of {@code alphabet} inserted, or a byte deleted
     */
    public static byte[] mutate(byte[] seed, byte[] alphabet, Random random, int edits) {
        byte[] bytes = seed.clone();
        for (int e = 0; e < edits; e++) {
            int at = random.nextInt(bytes.length);
            switch (random.nextInt(4)) {
                case 0 -> bytes[at] = alphabet[random.nextInt(alphabet.length)];
                case 1 -> bytes[at] = (byte) random.nextInt(256);
                case 2 -> {
                    byte[] longer = new byte[bytes.length + 1];
                    System.arraycopy(bytes, 0, longer, 0, at);
                    longer[at] = alphabet[random.nextInt(alphabet.length)];
                    System.arraycopy(bytes, at, longer, at + 1, bytes.length - at);
                    bytes = longer;
                }
                default -> {
                    if (bytes.length > 1) {
                        byte[] shorter = new byte[bytes.length - 1];
                        System.arraycopy(bytes, 0, shorter, 0, at);
                        System.arraycopy(bytes, at + 1, shorter, at, bytes.length - at - 1);
                        bytes = shorter;
                    }
                }
            }
        }
        return bytes;
    }

}
