package io.github.iksolver.engine.numbers;

import org.junit.jupiter.api.Test;

import java.math.BigDecimal;
import java.math.BigInteger;
import java.math.MathContext;
import java.math.RoundingMode;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The shortest decimal is checked against exact decimal arithmetic: it reads back as the same
 * double, no decimal with a digit fewer does (but for two digits, nearer than one), it is the
 * nearest of its length, and it is laid out as {@link Double#toString} lays out its own.
 */
class ShortestDecimalTest {
    @Test
    void knownNumbersAreWrittenAsTheirShortestDecimals() {
        Object[][] cases = {
            {1.0, "1.0"}, {-1.0, "-1.0"}, {0.0, "0.0"}, {-0.0, "-0.0"}, {100.0, "100.0"}, {0.5, "0.5"},
            {1e7, "1.0E7"}, {9999999.0, "9999999.0"}, {1e-3, "0.001"}, {9.999e-4, "9.999E-4"}, {0.002, "0.002"},
            {0.1 + 0.2, "0.30000000000000004"}, {1e23, "1.0E23"}, {123456.789, "123456.789"},
            {Double.MIN_VALUE, "4.9E-324"}, {2 * Double.MIN_VALUE, "9.9E-324"}, {Double.MAX_VALUE,
                "1.7976931348623157E308"}, {Double.MIN_NORMAL, "2.2250738585072014E-308"},
            // The JDK 17 writes 5.6843418860808015E-14, a digit more than needed.
            {Math.scalb(1.0, -44), "5.684341886080802E-14"},
            {Double.NaN, "NaN"}, {Double.POSITIVE_INFINITY, "Infinity"}, {Double.NEGATIVE_INFINITY, "-Infinity"},
        };
        for (Object[] c : cases) {
            assertEquals(c[1], ShortestDecimal.toString((double) c[0]));
        }
    }

    /** Doubles of every kind: any bits, decimals of every size, float-made, powers of two, subnormals. */
    private static double any(Random random, int kind) {
        return switch (kind % 5) {
            case 0 -> Double.longBitsToDouble(random.nextLong());
            case 1 -> random.nextDouble() * Math.pow(10, random.nextInt(40) - 20);
            case 2 -> (float) (random.nextDouble() * 4 - 2);
            case 3 -> Math.scalb(1.0, random.nextInt(2098) - 1074);
            default -> Double.longBitsToDouble(random.nextLong() >>> 12);
        };
    }

    @Test
    void everyDoubleReadsBackAndNoShorterDecimalWouldAndItIsTheNearestOfItsLength() {
        Random random = new Random(11);
        int checked = 0;
        for (int i = 0; i < 60_000; i++) {
            double value = any(random, i);
            if (!Double.isFinite(value) || value == 0) {
                continue;
            }
            String text = ShortestDecimal.toString(value);
            assertEquals(Double.doubleToRawLongBits(value), Double.doubleToRawLongBits(Double.parseDouble(text)), text);
            BigDecimal written = new BigDecimal(text).stripTrailingZeros();
            BigDecimal exact = new BigDecimal(value);
            int digits = written.precision();
            // Two digits where one would do are allowed when they are nearer (9.9E-324, not 1.0E-323).
            if (digits > 2) {
                for (RoundingMode mode : new RoundingMode[] {RoundingMode.FLOOR, RoundingMode.CEILING}) {
                    BigDecimal shorter = exact.round(new MathContext(digits - 1, mode));
                    assertNotEquals(value, shorter.doubleValue(), text + " has a shorter form " + shorter);
                }
            }
            BigDecimal nearest = exact.round(new MathContext(digits, RoundingMode.HALF_EVEN));
            if (nearest.doubleValue() == value) {
                assertEquals(0, nearest.compareTo(written), text + " is not the nearest " + nearest);
            }
            String jdk = Double.toString(value);
            if (new BigDecimal(jdk).stripTrailingZeros().precision() == digits) {
                assertEquals(jdk, text, "laid out as the JDK lays out the same digits");
            }
            checked++;
        }
        assertTrue(checked > 55_000, "finite non-zero doubles checked: " + checked);
    }

    @Test
    void theFloorsOfLogarithmsAreExactOverTheRangeUsed() {
        for (int q = -1074; q <= 1023; q++) {
            BigDecimal power = new BigDecimal(Math.scalb(1.0, q));
            assertEquals(floorLog10(power), ShortestDecimal.floorLog10OfPowerOfTwo(q), "log10 2^" + q);
            assertEquals(floorLog10(power.multiply(new BigDecimal("0.75"))),
                    ShortestDecimal.floorLog10OfThreeQuartersPowerOfTwo(q), "log10 3/4 2^" + q);
        }
        for (int e = -330; e <= 330; e++) {
            // 10^|e| is no power of two but for e = 0: its bit length less one is its floor, and for
            // a negative e, 2^f <= 10^e exactly when 2^-f >= 10^|e|.
            int bits = BigInteger.TEN.pow(Math.abs(e)).bitLength();
            assertEquals(e >= 0 ? bits - 1 : -bits, ShortestDecimal.floorLog2OfPowerOfTen(e), "log2 10^" + e);
        }
    }

    /** ⌊log₁₀ x⌋ of a positive x, exactly: its digits before the point, less one. */
    private static int floorLog10(BigDecimal x) {
        return x.precision() - x.scale() - 1;
    }
}
