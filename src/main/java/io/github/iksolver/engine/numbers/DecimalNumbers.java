package io.github.iksolver.engine.numbers;

/**
 * Reads decimal numbers as {@link Double#parseDouble} does, to the same bit, from text or from a
 * file's ASCII bytes, faster for the plain ones robot descriptions and batches are made of
 * ({@code -1.5708}, {@code 0.01}, {@code 1e-5}): at most 19
 * digits whose value is below 2⁵³, and a power of ten within ±22, are read as one exact long
 * multiplied or divided by one exact power of ten, a single correctly rounded operation (Clinger's
 * fast path); anything else goes to the JDK. A 10,000-link description has over 100,000 numbers,
 * and the JDK's general reader was a good part of loading it in a fresh JVM.
 */
public final class DecimalNumbers {
    /** The powers of ten a double holds exactly. */
    private static final double[] TEN_TO_THE = {
        1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
        1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
    };
    private static final long EXACT = 1L << 53;
    /** Texts longer than this are rare enough to leave to the JDK. */
    private static final int SHORT = 64;

    private DecimalNumbers() {
    }

    /** The mantissa with one more digit; past 18 digits it stops growing (the JDK reads such numbers). */
    private static long digit(long mantissa, int c) {
        return mantissa < 100_000_000_000_000_000L ? mantissa * 10 + (c - '0') : mantissa;
    }

    /** @throws NumberFormatException as {@link Double#parseDouble} does */
    public static double parse(String text) {
        int length = text.length();
        if (length > SHORT) {
            return Double.parseDouble(text);
        }
        byte[] bytes = new byte[length];
        for (int i = 0; i < length; i++) {
            char c = text.charAt(i);
            // Any character a plain number does not have: the JDK decides.
            bytes[i] = c < 0x80 ? (byte) c : (byte) ' ';
        }
        return parse(bytes, 0, length, text);
    }

    /**
     * The number written in ASCII in {@code bytes[from, to)}, read as {@link Double#parseDouble}
     * reads that text.
     *
     * @throws NumberFormatException as {@link Double#parseDouble} does
     */
    public static double parse(byte[] bytes, int from, int to) {
        return parse(bytes, from, to, null);
    }

    /** {@code text}: the same characters as a string, or null to make one if the JDK must decide. */
    private static double parse(byte[] bytes, int from, int to, String text) {
        int i = from;
        boolean negative = false;
        if (i < to && (bytes[i] == '-' || bytes[i] == '+')) {
            negative = bytes[i] == '-';
            i++;
        }
        long mantissa = 0;
        int digits = 0;
        int scale = 0;
        int start = i;
        while (i < to && bytes[i] >= '0' && bytes[i] <= '9') {
            mantissa = digit(mantissa, bytes[i++]);
            digits += mantissa > 0 || digits > 0 ? 1 : 0;
        }
        boolean whole = i > start;
        if (i < to && bytes[i] == '.') {
            i++;
            int fraction = i;
            while (i < to && bytes[i] >= '0' && bytes[i] <= '9') {
                mantissa = digit(mantissa, bytes[i++]);
                digits += mantissa > 0 || digits > 0 ? 1 : 0;
            }
            scale = fraction - i;
            whole |= i > fraction;
        }
        if (!whole) {
            return jdk(bytes, from, to, text);
        }
        if (i < to && (bytes[i] == 'e' || bytes[i] == 'E')) {
            i++;
            boolean down = false;
            if (i < to && (bytes[i] == '-' || bytes[i] == '+')) {
                down = bytes[i] == '-';
                i++;
            }
            int exponentStart = i;
            int exponent = 0;
            while (i < to && bytes[i] >= '0' && bytes[i] <= '9' && exponent < 1000) {
                exponent = exponent * 10 + (bytes[i++] - '0');
            }
            if (i == exponentStart) {
                return jdk(bytes, from, to, text);
            }
            scale += down ? -exponent : exponent;
        }
        if (i != to || digits > 18 || mantissa >= EXACT || scale < -22 || scale > 22) {
            // Trailing letters (a "d" or "f" suffix), white space, or too many digits: the JDK decides.
            return jdk(bytes, from, to, text);
        }
        double value = scale >= 0 ? mantissa * TEN_TO_THE[scale] : mantissa / TEN_TO_THE[-scale];
        return negative ? -value : value;
    }

    private static double jdk(byte[] bytes, int from, int to, String text) {
        return Double.parseDouble(text != null ? text
                : new String(bytes, from, to - from, java.nio.charset.StandardCharsets.ISO_8859_1));
    }
}
