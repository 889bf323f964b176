package io.github.iksolver.viewer.text;

import java.nio.charset.StandardCharsets;
import java.util.Locale;

/**
 * A decimal number read from bytes, exactly as {@link Float#parseFloat} reads its text: Clinger's
 * fast paths where both factors are exact (in float for up to 7 digits and a power of ten up to
 * 10, in double for up to 15 digits and a power up to 22, with a check that the double is not a
 * float's halfway point, where a second rounding could go the other way), the JDK's parser
 * elsewhere. {@code nan} and {@code inf} (any case, {@code nan(...)} and {@code infinity} too) are
 * read as such; so is a number beyond the float range, as an infinity. Every mesh format reads its
 * numbers here: one reader a parser, which says where each number it read ended, so that the text
 * is passed over once.
 */
public final class DecimalFloat {
    /** The message of the exception for an exponent sign or letter without digits. */
    public static final String EXPONENT_WITHOUT_DIGITS = "an exponent needs digits";

    private static final float[] FLOAT_POWERS = {1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f, 1e10f};
    private static final double[] POWERS = new double[23];

    static {
        POWERS[0] = 1;
        for (int i = 1; i < POWERS.length; i++) {
            POWERS[i] = POWERS[i - 1] * 10;
        }
    }

    /** Where the last number read ended. */
    private int end;

    /** @return the offset just after the last number read */
    public int end() {
        return end;
    }

    /**
     * Reads the number that starts at {@code from}: as many bytes before {@code to} as can continue it. The caller
     * checks that the number ends where a number may end ({@link #end()}).
     *
     * @throws NumberFormatException if no number starts there: its message is {@link #EXPONENT_WITHOUT_DIGITS} for
     *     that fault, null for any other
     */
    public float read(byte[] data, int from, int to) {
        int at = from;
        boolean negative = false;
        if (at < to && (data[at] == '-' || data[at] == '+')) {
            negative = data[at++] == '-';
        }
        int unsigned = at;
        if (at < to && ((data[at] | 0x20) == 'n' || (data[at] | 0x20) == 'i')) {
            int wordEnd = at;
            while (wordEnd < to && isWordByte(data[wordEnd])) {
                wordEnd++;
            }
            float special = special(data, at, wordEnd);
            end = wordEnd;
            return negative ? -special : special;
        }
        long mantissa = 0;
        int digits = 0;
        int scale = 0;
        boolean any = false;
        boolean fraction = false;
        for (; at < to; at++) {
            byte b = data[at];
            if (b == '.' && !fraction) {
                fraction = true;
                continue;
            }
            if (b < '0' || b > '9') {
                break;
            }
            any = true;
            // Past 18 significant digits a long would overflow: integer digits then only scale the
            // value and fraction digits are dropped (such a number takes the JDK's parser anyway).
            if (digits < 18) {
                mantissa = mantissa * 10 + (b - '0');
                if (mantissa != 0) {
                    digits++;
                }
                if (fraction) {
                    scale--;
                }
            } else if (!fraction) {
                scale++;
            }
        }
        if (!any) {
            throw new NumberFormatException();
        }
        if (at < to && (data[at] == 'e' || data[at] == 'E')) {
            at++;
            boolean negativeExponent = false;
            if (at < to && (data[at] == '-' || data[at] == '+')) {
                negativeExponent = data[at++] == '-';
            }
            int exponent = 0;
            int exponentStart = at;
            while (at < to && data[at] >= '0' && data[at] <= '9') {
                exponent = Math.min(100_000, exponent * 10 + (data[at++] - '0'));
            }
            if (at == exponentStart) {
                throw new NumberFormatException(EXPONENT_WITHOUT_DIGITS);
            }
            scale += negativeExponent ? -exponent : exponent;
        }
        end = at;
        float value;
        if (digits <= 7 && scale >= -10 && scale <= 10) {
            value = scale < 0 ? (float) mantissa / FLOAT_POWERS[-scale] : (float) mantissa * FLOAT_POWERS[scale];
        } else if (digits <= 15 && scale >= -22 && scale <= 22) {
            double exact = scale < 0 ? mantissa / POWERS[-scale] : mantissa * POWERS[scale];
            value = roundsOnce(exact) ? (float) exact : Float.parseFloat(ascii(data, unsigned, at));
        } else {
            value = Float.parseFloat(ascii(data, unsigned, at));
        }
        return negative ? -value : value;
    }

    /**
     * Whether rounding the correctly rounded double {@code value} to float gives the float nearest
     * the decimal itself: always, unless the double is exactly halfway between two floats (or in
     * the subnormal or overflowing ranges, which the JDK's parser takes).
     */
    private static boolean roundsOnce(double value) {
        double magnitude = Math.abs(value);
        if (magnitude != 0 && (magnitude < 2.0 * Float.MIN_NORMAL || magnitude > Float.MAX_VALUE / 2)) {
            return false;
        }
        return (Double.doubleToRawLongBits(value) & 0x1FFF_FFFFL) != 0x1000_0000L;
    }

    /** {@code nan}, {@code nan(...)}, {@code inf} or {@code infinity}, in any case. */
    private static float special(byte[] data, int from, int to) {
        String word = ascii(data, from, to).toLowerCase(Locale.ROOT);
        if (word.equals("inf") || word.equals("infinity")) {
            return Float.POSITIVE_INFINITY;
        }
        if (word.equals("nan") || word.startsWith("nan(") && word.endsWith(")")) {
            return Float.NaN;
        }
        throw new NumberFormatException();
    }

    /** What a word such as {@code nan(0x7fc)} or {@code Infinity} is made of. */
    private static boolean isWordByte(byte b) {
        return b >= 'a' && b <= 'z' || b >= 'A' && b <= 'Z' || b >= '0' && b <= '9' || b == '(' || b == ')'
                || b == '_';
    }

    private static String ascii(byte[] data, int from, int to) {
        return new String(data, from, to - from, StandardCharsets.US_ASCII);
    }
}
