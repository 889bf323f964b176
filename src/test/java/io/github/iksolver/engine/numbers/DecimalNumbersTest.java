package io.github.iksolver.engine.numbers;

import org.junit.jupiter.api.Test;

import java.util.Locale;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

/** The fast decimal reader gives the JDK's double to the bit, on every form a number can take, from text or bytes. */
class DecimalNumbersTest {
    private static void same(String text) {
        double expected;
        try {
            expected = Double.parseDouble(text);
        } catch (NumberFormatException e) {
            assertThrows(NumberFormatException.class, () -> DecimalNumbers.parse(text), text);
            byte[] bytes = text.getBytes(java.nio.charset.StandardCharsets.ISO_8859_1);
            assertThrows(NumberFormatException.class, () -> DecimalNumbers.parse(bytes, 0, bytes.length), text);
            return;
        }
        assertEquals(Double.doubleToRawLongBits(expected), Double.doubleToRawLongBits(DecimalNumbers.parse(text)),
                text);
        // The same characters as a file's bytes, amid others.
        byte[] bytes = ("x" + text + "y").getBytes(java.nio.charset.StandardCharsets.ISO_8859_1);
        assertEquals(Double.doubleToRawLongBits(expected),
                Double.doubleToRawLongBits(DecimalNumbers.parse(bytes, 1, bytes.length - 1)), text);
    }

    @Test
    void everyFormReadsAsTheJdkReadsIt() {
        String[] cases = {"0", "-0", "+0", "0.0", "-0.0", "1", "-1.5708", "0.01", "1e-5", "1E5", "1e+5", "3.14159",
            ".5", "5.", "-.5", ".", "", "-", "+", "e5", "1e", "1e+", "1e-", "1.5e308", "4.9e-324", "1e400", "1e-400",
            "123456789012345678", "1234567890123456789", "12345678901234567890123", "0.1234567890123456789",
            "9007199254740993", "9007199254740992", "1e22", "1e23", "1e-22", "1e-23", "  1", "1 ", "1d", "1f", "0x1p3",
            "NaN", "Infinity", "-Infinity", "00001.0000", "1..2", "1e5e5", "--1", "1-", "0.000000000000000000001",
            "100000000000000000000", "1e99999999999"};
        for (String text : cases) {
            same(text);
        }
    }

    @Test
    void randomNumbersReadAsTheJdkReadsThem() {
        Random random = new Random(20261218);
        for (int i = 0; i < 200_000; i++) {
            double value = switch (i % 4) {
                case 0 -> random.nextGaussian();
                case 1 -> Double.longBitsToDouble(random.nextLong());
                case 2 -> (random.nextInt(2_000_001) - 1_000_000) / Math.pow(10, random.nextInt(12));
                default -> random.nextDouble() * Math.pow(10, random.nextInt(60) - 30);
            };
            same(Double.toString(value));
            same(String.format(Locale.ROOT, "%." + random.nextInt(19) + "f", value));
            same(String.format(Locale.ROOT, "%." + random.nextInt(19) + "e", value));
            StringBuilder digits = new StringBuilder(random.nextBoolean() ? "-" : "");
            for (int d = random.nextInt(25); d >= 0; d--) {
                digits.append((char) ('0' + random.nextInt(10)));
                if (random.nextInt(8) == 0) {
                    digits.append('.');
                }
            }
            same(digits.toString());
        }
    }
}
