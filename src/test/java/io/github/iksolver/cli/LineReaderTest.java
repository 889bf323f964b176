package io.github.iksolver.cli;

import org.junit.jupiter.api.Test;

import java.io.BufferedReader;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;

/** The batch's line reader splits lines as the JDK's {@code BufferedReader} does, however the bytes arrive. */
class LineReaderTest {
    private static List<String> read(LineReader reader) throws IOException {
        List<String> lines = new ArrayList<>();
        for (String line = reader.next(); line != null; line = reader.next()) {
            lines.add(line);
        }
        return lines;
    }

    private static List<String> jdk(String text) throws IOException {
        BufferedReader reader = new BufferedReader(new StringReader(text));
        List<String> lines = new ArrayList<>();
        for (String line = reader.readLine(); line != null; line = reader.readLine()) {
            lines.add(line);
        }
        return lines;
    }

    /** Gives at most {@code most} bytes a read, so that line ends fall on every boundary. */
    private static InputStream trickle(byte[] bytes, int most) {
        return new ByteArrayInputStream(bytes) {
            @Override
            public synchronized int read(byte[] into, int offset, int length) {
                return super.read(into, offset, Math.min(length, most));
            }
        };
    }

    @Test
    void linesEndAtLineFeedsCarriageReturnsAndBothAsTheJdkReadsThem() throws IOException {
        Random random = new Random(5);
        String[] pieces = {"\n", "\r", "\r\n", "\n\r", "", "a", "--pose 1,2,3", "é", " ", "\u20ac"};
        for (int trial = 0; trial < 300; trial++) {
            StringBuilder text = new StringBuilder();
            for (int i = random.nextInt(30); i > 0; i--) {
                text.append(pieces[random.nextInt(pieces.length)]);
            }
            byte[] bytes = text.toString().getBytes(StandardCharsets.UTF_8);
            List<String> expected = jdk(text.toString());
            assertEquals(expected, read(new LineReader(new ByteArrayInputStream(bytes))), text.toString());
            assertEquals(expected, read(new LineReader(trickle(bytes, 1 + random.nextInt(3)))), text.toString());
        }
    }

    @Test
    void aLineLongerThanTheBufferIsReadWhole() throws IOException {
        String longLine = "x".repeat(200_000);
        byte[] bytes = ("a\n" + longLine + "\r\nb").getBytes(StandardCharsets.US_ASCII);
        assertEquals(List.of("a", longLine, "b"), read(new LineReader(trickle(bytes, 7_000))));
    }

    @Test
    void aByteThatIsNotUtf8BecomesAReplacementCharacterInItsLineOnly() throws IOException {
        byte[] bytes = {'a', (byte) 0xff, 'b', '\n', (byte) 0xc3, (byte) 0xa9};
        assertEquals(List.of("a\ufffdb", "\u00e9"), read(new LineReader(new ByteArrayInputStream(bytes))));
    }
}
