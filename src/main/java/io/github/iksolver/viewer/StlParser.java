package io.github.iksolver.viewer;

import io.github.iksolver.viewer.arrays.FloatList;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;

/**
 * Reads STL, binary or ASCII, into triangles. Which one a file is, is decided by its size, not by
 * its first word: many binary files begin their 80-byte header with {@code solid}, the word ASCII
 * files begin with. A binary file is exactly {@code 84 + 50 n} bytes for the {@code n} triangles
 * it declares; a shorter one is refused (truncated), a longer one read for its {@code n}
 * triangles with a warning; one that declares 0 triangles, or begins {@code solid} but is not
 * text, is read for as many whole triangles as its size holds, with a warning. ASCII STL is read by its keywords
 * ({@code solid}, {@code facet
 * normal}, {@code outer loop}, {@code vertex}, {@code endloop}, {@code endfacet},
 * {@code endsolid}), any case, any white space, several solids one after another; a loop of more
 * than three vertices is fanned. The files' normals are not used (many are zero or wrong):
 * each triangle is shaded flat by its winding. A triangle with a coordinate that is not a finite
 * float is left out with a warning.
 */
final class StlParser {
    private static final int HEADER = 80;
    private static final int RECORD = 50;

    private final byte[] data;
    private final int length;
    private final String fileName;
    private final MeshWarnings warnings;
    final FloatList positions;
    private int pos;
    private int wordStart;
    private int line = 1;

    private StlParser(byte[] data, int length, String fileName, MeshWarnings warnings, int expectedTriangles) {
        this.data = data;
        this.length = length;
        this.fileName = fileName;
        this.warnings = warnings;
        this.positions = new FloatList(Math.max(9, 9 * expectedTriangles));
    }

    /** Three positions (nine floats) a triangle; the triangles are {@code 0 1 2, 3 4 5, ...}. */
    static FloatList parse(byte[] data, int length, String fileName, MeshWarnings warnings) throws StlFormatException {
        if (length < HEADER + 4) {
            if (startsWithSolid(data, length)) {
                return new StlParser(data, length, fileName, warnings, 0).ascii();
            }
            throw new StlFormatException(fileName, length, 0,
                    "an STL file needs at least 84 bytes (a binary one's header"
                    + " and count) or ASCII text starting 'solid'; this one has " + length + " bytes");
        }
        long count = Integer.toUnsignedLong(ByteBuffer.wrap(data, HEADER, 4).order(ByteOrder.LITTLE_ENDIAN).getInt());
        long expected = HEADER + 4 + RECORD * count;
        boolean wholeRecords = (length - HEADER - 4) % RECORD == 0;
        if (count == 0 && length > HEADER + 4 && wholeRecords && !startsWithSolid(data, length)) {
            // Some exporters leave the count at 0: the size says how many triangles follow.
            long counted = (length - HEADER - 4) / RECORD;
            warnings.add(MeshWarning.Kind.TRAILING_DATA, fileName, 0, "binary STL declares 0 triangles but holds "
                    + counted + ": read by its size");
            return binary(data, length, fileName, warnings, counted, length);
        }
        if (expected == length || !startsWithSolid(data, length)) {
            return binary(data, length, fileName, warnings, count, expected);
        }
        try {
            return new StlParser(data, length, fileName, warnings, length / 200).ascii();
        } catch (StlFormatException notText) {
            if (!wholeRecords || !binaryLooking(data, length)) {
                throw notText;
            }
            // A binary file that begins 'solid' and whose count is wrong: its size still says how many records follow.
            long counted = (length - HEADER - 4) / RECORD;
            warnings.add(MeshWarning.Kind.TRAILING_DATA, fileName, 0, "binary STL starting 'solid' declares " + count
                    + " triangles but holds " + counted + ": read by its size");
            return binary(data, length, fileName, warnings, counted, length);
        }
    }

    /** Whether bytes after the header hold a zero byte or a byte above 0x7E, as binary records do and text does not. */
    private static boolean binaryLooking(byte[] data, int length) {
        for (int i = HEADER; i < Math.min(length, HEADER + 4096); i++) {
            if (data[i] == 0 || (data[i] & 0xFF) > 0x7E) {
                return true;
            }
        }
        return false;
    }

    private static boolean startsWithSolid(byte[] data, int length) {
        int i = 0;
        while (i < length && (data[i] == ' ' || data[i] == '\t' || data[i] == '\r' || data[i] == '\n')) {
            i++;
        }
        String word = "solid";
        if (i + word.length() > length) {
            return false;
        }
        for (int k = 0; k < word.length(); k++) {
            if (Character.toLowerCase(data[i + k]) != word.charAt(k)) {
                return false;
            }
        }
        return i + word.length() == length || data[i + word.length()] <= ' ';
    }

    private static FloatList binary(byte[] data, int length, String fileName, MeshWarnings warnings, long count,
                                    long expected) throws StlFormatException {
        if (expected > length) {
            long whole = (length - HEADER - 4) / RECORD;
            throw new StlFormatException(fileName, HEADER + 4 + RECORD * whole, 0, "binary STL declares " + count
                    + " triangles (" + expected + " bytes) but the file has " + length + " bytes: truncated after "
                    + whole + " whole triangles");
        }
        if (expected < length) {
            warnings.add(MeshWarning.Kind.TRAILING_DATA, fileName, 0, (length - expected) + " bytes after the "
                    + count + " triangles the binary STL declares: not read");
        }
        StlParser parser = new StlParser(data, length, fileName, warnings, (int) count);
        ByteBuffer buffer = ByteBuffer.wrap(data, 0, length).order(ByteOrder.LITTLE_ENDIAN);
        FloatList positions = parser.positions;
        for (int t = 0; t < count; t++) {
            int o = HEADER + 4 + RECORD * t + 12;
            boolean finite = true;
            for (int k = 0; k < 9; k++) {
                finite &= Float.isFinite(buffer.getFloat(o + 4 * k));
            }
            if (!finite) {
                warnings.add(MeshWarning.Kind.FACE_WITH_NON_FINITE_VERTEX, fileName, 0, "triangle " + t + " at byte "
                        + (o - 12) + " has a coordinate that is not a finite number: left out");
                continue;
            }
            for (int k = 0; k < 9; k++) {
                positions.add(buffer.getFloat(o + 4 * k));
            }
        }
        return positions;
    }

    private FloatList ascii() throws StlFormatException {
        float[] loop = new float[9];
        float[] first = new float[3];
        float[] previous = new float[3];
        String word = word();
        if (word == null) {
            throw error("an empty file");
        }
        while (word != null) {
            expect(word, "solid");
            skipLine();
            word = word();
            while (word != null && !word.equalsIgnoreCase("endsolid")) {
                expect(word, "facet");
                expect(word(), "normal");
                for (int k = 0; k < 3; k++) {
                    number();
                }
                expect(word(), "outer");
                expect(word(), "loop");
                int corners = 0;
                int facetStart = positions.size();
                boolean finite = true;
                int facetLine = line;
                word = word();
                while (word != null && word.equalsIgnoreCase("vertex")) {
                    float x = number();
                    float y = number();
                    float z = number();
                    finite &= Float.isFinite(x) && Float.isFinite(y) && Float.isFinite(z);
                    if (corners == 0) {
                        first[0] = x; first[1] = y; first[2] = z;
                    } else if (corners >= 2) {
                        positions.add(first[0]); positions.add(first[1]); positions.add(first[2]);
                        positions.add(previous[0]); positions.add(previous[1]); positions.add(previous[2]);
                        positions.add(x); positions.add(y); positions.add(z);
                    }
                    previous[0] = x; previous[1] = y; previous[2] = z;
                    corners++;
                    word = word();
                }
                if (corners < 3) {
                    throw error("a facet needs at least three vertices, this one has " + corners);
                }
                if (!finite) {
                    warnings.add(MeshWarning.Kind.FACE_WITH_NON_FINITE_VERTEX, fileName, facetLine,
                            "a facet with a coordinate that is not a finite number: left out");
                    positions.truncate(facetStart); // what its finite corners fanned already
                }
                expect(word, "endloop");
                expect(word(), "endfacet");
                word = word();
            }
            if (word == null) {
                throw error("the file ends inside a solid: 'endsolid' is missing");
            }
            skipLine();
            word = word();
        }
        return positions;
    }

    private void expect(String word, String keyword) throws StlFormatException {
        if (word == null) {
            throw error("the file ends where '" + keyword + "' was expected");
        }
        if (!word.equalsIgnoreCase(keyword)) {
            throw error("expected '" + keyword + "', found '" + shorten(word) + "'");
        }
    }

    private static String shorten(String word) {
        return word.length() > 40 ? word.substring(0, 40) + "..." : word;
    }

    private StlFormatException error(String problem) {
        return new StlFormatException(fileName, pos, line, problem);
    }

    /** The next white-space separated word, or null at the end; {@link #pos} at its start until the next call. */
    private String word() {
        skipSpace();
        if (pos >= length) {
            return null;
        }
        int start = pos;
        wordStart = start;
        int end = start;
        while (end < length && data[end] > ' ') {
            end++;
        }
        String word = new String(data, start, Math.min(end - start, 256), java.nio.charset.StandardCharsets.ISO_8859_1);
        pos = end;
        return word;
    }

    private void skipSpace() {
        while (pos < length && data[pos] <= ' ') {
            if (data[pos] == '\n') {
                line++;
            }
            pos++;
        }
    }

    private void skipLine() {
        while (pos < length && data[pos] != '\n') {
            pos++;
        }
    }

    private float number() throws StlFormatException {
        int before = pos;
        String word = word();
        if (word == null) {
            pos = before;
            throw error("the file ends where a number was expected");
        }
        try {
            return Float.parseFloat(word);
        } catch (NumberFormatException e) {
            pos = wordStart;
            throw error("expected a number, found '" + shorten(word) + "'");
        }
    }
}
