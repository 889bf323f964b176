package io.github.iksolver.engine.numbers;

import java.math.BigInteger;

/**
 * Writes a double as the shortest decimal that reads back as the same double, the nearest such
 * decimal when several are as short (ties to the even digit; two digits rather than one when they
 * are nearer), the digits {@link Double#toString} gives from Java 19 on, in its layout:
 * plain from 10⁻³ up to below 10⁷ ({@code 0.001}, {@code 1234.5}, {@code 1.0}), scientific beyond
 * ({@code 1.2413882881933434E-16}, {@code 1.0E7}); {@code NaN}, {@code Infinity}, {@code -0.0}.
 * The JDK 17's own writer now and then gives a digit more than needed, and in a fresh JVM costs
 * the command line's batches a good part of their time; this is Giulietti's Schubfach method: the
 * double's rounding interval scaled by one power of ten (a 126-bit approximation, rounded to odd)
 * and the shortest decimal inside it found by at most two comparisons.
 */
public final class ShortestDecimal {
    /** The smallest and largest decimal exponents whose powers of ten the method scales by. */
    private static final int LEAST_POWER = -292;
    private static final int GREATEST_POWER = 324;
    private static final long LOWER_63_BITS = (1L << 63) - 1;
    /** The least significand of a normal double, its hidden bit alone. */
    private static final long LEAST_NORMAL_SIGNIFICAND = 1L << 52;
    /** The binary exponent of the smallest subnormal double's unit. */
    private static final int LEAST_EXPONENT = -1074;
    /** Below this, a subnormal significand has too few digits: it is scaled by ten first. */
    private static final int TINY_SIGNIFICAND = 3;
    /** Powers of ten a block of the table holds. */
    private static final int BLOCK = 16;
    /**
     * The table, in blocks made when first needed: a batch's numbers use a few of them, and making
     * all 617 entries took ~10 ms of a fresh JVM. Two threads may make the same block at once and
     * each store its own: the blocks are equal, and their fields final, so whichever a thread
     * reads is whole (the one race here, on purpose, in place of a lock on every number).
     */
    private static final PowerBlock[] BLOCKS = new PowerBlock[(GREATEST_POWER - LEAST_POWER) / BLOCK + 1];

    /**
     * For the powers of ten 10ᵉ of one block, g with (g − 1)·2ʳ ≤ 10ᵉ < g·2ʳ and
     * 2¹²⁵ ≤ g − 1 < 2¹²⁶, split into its upper and lower 63 bits.
     */
    private static final class PowerBlock {
        final long[] upper = new long[BLOCK];
        final long[] lower = new long[BLOCK];

        PowerBlock(int block) {
            for (int i = 0; i < BLOCK; i++) {
                int e = LEAST_POWER + block * BLOCK + i;
                if (e > GREATEST_POWER) {
                    break;
                }
                BigInteger floor;
                if (e >= 0) {
                    int shift = floorLog2OfPowerOfTen(e) - 125;
                    BigInteger power = BigInteger.TEN.pow(e);
                    floor = shift >= 0 ? power.shiftRight(shift) : power.shiftLeft(-shift);
                } else {
                    floor = BigInteger.ONE.shiftLeft(125 - floorLog2OfPowerOfTen(e)).divide(BigInteger.TEN.pow(-e));
                }
                BigInteger g = floor.add(BigInteger.ONE);
                upper[i] = g.shiftRight(63).longValue();
                lower[i] = g.longValue() & LOWER_63_BITS;
            }
        }
    }

    private ShortestDecimal() {
    }

    private static PowerBlock block(int index) {
        PowerBlock block = BLOCKS[index / BLOCK];
        if (block == null) {
            block = new PowerBlock(index / BLOCK);
            BLOCKS[index / BLOCK] = block;
        }
        return block;
    }

    /** ⌊e·log₂10⌋, exact for |e| ≤ 1,233 (the constant is log₂10·2³⁸, rounded). */
    static int floorLog2OfPowerOfTen(int e) {
        return (int) (e * 913_124_641_741L >> 38);
    }

    /** ⌊q·log₁₀2⌋, exact for |q| ≤ 5,456 (log₁₀2·2⁴¹, rounded). */
    static int floorLog10OfPowerOfTwo(int q) {
        return (int) (q * 661_971_961_083L >> 41);
    }

    /** ⌊log₁₀(¾·2^q)⌋, exact for |q| ≤ 5,456 (log₁₀¾·2⁴¹, rounded down). */
    static int floorLog10OfThreeQuartersPowerOfTwo(int q) {
        return (int) (q * 661_971_961_083L - 274_743_187_321L >> 41);
    }

    /** {@code value} as {@link ShortestDecimal} writes it. */
    public static String toString(double value) {
        return append(new StringBuilder(24), value).toString();
    }

    /** Appends {@code value} to {@code out}, as the class says; returns {@code out}. */
    public static StringBuilder append(StringBuilder out, double value) {
        long bits = Double.doubleToRawLongBits(value);
        long fraction = bits & (LEAST_NORMAL_SIGNIFICAND - 1);
        int biasedExponent = (int) (bits >>> 52) & 0x7ff;
        if (biasedExponent == 0x7ff) {
            return out.append(fraction != 0 ? "NaN" : bits > 0 ? "Infinity" : "-Infinity");
        }
        if (bits < 0) {
            out.append('-');
        }
        if (biasedExponent == 0) {
            if (fraction == 0) {
                return out.append("0.0");
            }
            return fraction < TINY_SIGNIFICAND ? shortest(out, LEAST_EXPONENT, 10 * fraction, -1)
                    : shortest(out, LEAST_EXPONENT, fraction, 0);
        }
        long significand = LEAST_NORMAL_SIGNIFICAND | fraction;
        int exponent = biasedExponent - 1075;
        if (exponent < 0 && exponent > -53) {
            // A whole number: its digits are exact, no interval needed.
            long whole = significand >> -exponent;
            if (whole << -exponent == significand) {
                return digits(out, whole, 0);
            }
        }
        return shortest(out, exponent, significand, 0);
    }

    /**
     * Appends the shortest decimal inside the rounding interval of significand·2^exponent,
     * whose digits are then scaled by 10^{@code extraPower}.
     */
    private static StringBuilder shortest(StringBuilder out, int exponent, long significand, int extraPower) {
        int odd = (int) significand & 1;
        long scaled = significand << 2;
        long upperBound = scaled + 2;
        long lowerBound;
        int power;
        if (significand != LEAST_NORMAL_SIGNIFICAND || exponent == LEAST_EXPONENT) {
            lowerBound = scaled - 2;
            power = floorLog10OfPowerOfTwo(exponent);
        } else {
            // At a power of two the gap below is half the gap above.
            lowerBound = scaled - 1;
            power = floorLog10OfThreeQuartersPowerOfTwo(exponent);
        }
        int shift = exponent + floorLog2OfPowerOfTen(-power) + 2;
        int index = -power - LEAST_POWER;
        PowerBlock block = block(index);
        long upper = block.upper[index % BLOCK];
        long lower = block.lower[index % BLOCK];
        long value = roundToOdd(upper, lower, scaled << shift);
        long low = roundToOdd(upper, lower, lowerBound << shift);
        long high = roundToOdd(upper, lower, upperBound << shift);
        long digits = value >> 2;
        if (digits >= 100) {
            // One digit fewer, when a multiple of ten lies inside the interval.
            long down = Math.multiplyHigh(digits, 115_292_150_460_684_698L << 4) * 10;
            long up = down + 10;
            boolean downInside = low + odd <= down << 2;
            boolean upInside = (up << 2) + odd <= high;
            if (downInside != upInside) {
                return digits(out, downInside ? down : up, power + extraPower);
            }
        }
        long next = digits + 1;
        boolean digitsInside = low + odd <= digits << 2;
        boolean nextInside = (next << 2) + odd <= high;
        if (digitsInside != nextInside) {
            return digits(out, digitsInside ? digits : next, power + extraPower);
        }
        long fromMiddle = value - (digits + next << 1);
        boolean nearer = fromMiddle < 0 || fromMiddle == 0 && (digits & 1) == 0;
        return digits(out, nearer ? digits : next, power + extraPower);
    }

    /** ⌊g·x / 2¹²⁷⌋ with its last bit set when anything was cut off (g = upper·2⁶³ + lower). */
    private static long roundToOdd(long upper, long lower, long x) {
        long lowerHigh = Math.multiplyHigh(lower, x);
        long upperLow = upper * x;
        long upperHigh = Math.multiplyHigh(upper, x);
        long middle = (upperLow >>> 1) + lowerHigh;
        long result = upperHigh + (middle >>> 63);
        return result | (middle & LOWER_63_BITS) + LOWER_63_BITS >>> 63;
    }

    /** Appends decimal·10^power in {@link Double#toString}'s layout. */
    private static StringBuilder digits(StringBuilder out, long decimal, int power) {
        while (decimal % 10 == 0) {
            decimal /= 10;
            power++;
        }
        // The digits are read off from the first by powers of ten: no array a number.
        int count = 1;
        long unit = 1;
        while (decimal / unit >= 10) {
            unit *= 10;
            count++;
        }
        // The exponent of the first digit: decimal·10^power = d.ddd·10^scientific.
        int scientific = power + count - 1;
        if (scientific >= 0 && scientific < 7) {
            int whole = scientific + 1;
            unit = append(out, decimal, unit, Math.min(whole, count));
            for (int i = count; i < whole; i++) {
                out.append('0');
            }
            out.append('.');
            if (count > whole) {
                append(out, decimal, unit, count - whole);
            } else {
                out.append('0');
            }
        } else if (scientific < 0 && scientific >= -3) {
            out.append("0.");
            for (int i = -1; i > scientific; i--) {
                out.append('0');
            }
            append(out, decimal, unit, count);
        } else {
            unit = append(out, decimal, unit, 1);
            out.append('.');
            if (count > 1) {
                append(out, decimal, unit, count - 1);
            } else {
                out.append('0');
            }
            out.append('E').append(scientific);
        }
        return out;
    }

    /**
     * Appends the next {@code n} digits of {@code decimal}, the first of them the one of weight
     * {@code unit}; returns the weight of the digit after them.
     */
    private static long append(StringBuilder out, long decimal, long unit, int n) {
        for (int i = 0; i < n; i++) {
            out.append((char) ('0' + decimal / unit % 10));
            unit /= 10;
        }
        return unit;
    }
}
