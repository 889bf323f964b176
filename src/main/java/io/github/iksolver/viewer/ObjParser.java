package io.github.iksolver.viewer;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Reads the geometry of a Wavefront OBJ file straight from its bytes, in one pass.
 *
 * <p>It takes {@code v} (3 to 6 numbers: a {@code w} or a vertex colour after x, y, z is
 * ignored), {@code vt}, {@code vn}, and {@code f} with polygons of any size in all four corner
 * forms ({@code v}, {@code v/vt}, {@code v//vn}, {@code v/vt/vn}) and with negative (relative)
 * indices; {@code s}, {@code usemtl} and {@code mtllib}. {@code o}, {@code g} and other statements
 * are accepted and ignored. Comments, blank lines, leading white space, LF, CRLF and CR line
 * ends, a missing final line end, exponents and {@code \} line continuations are all fine.
 * Anything malformed throws {@link ObjFormatException} with the line.
 */
final class ObjParser {
    private static final byte NEWLINE = '\n';
    private static final byte RETURN = '\r';

    private final byte[] data;
    private final String fileName;
    private int position;
    private int lineNumber = 1;
    private int lineStartOffset;
    private int lineStartNumber;

    final FloatList positions = new FloatList();
    final FloatList normals = new FloatList();
    int textureCoordinateCount;
    /** Per face corner: 0-based position index and normal index (-1 for none). */
    final IntList cornerPositions = new IntList();
    final IntList cornerNormals = new IntList();
    /** Per face: its first corner, material (index into materialNames, -1 for none) and smoothing group (0 = off). */
    final IntList faceStarts = new IntList();
    final IntList faceMaterials = new IntList();
    final IntList faceSmoothing = new IntList();
    final List<String> materialNames = new ArrayList<>();
    final List<String> materialLibraries = new ArrayList<>();
    private final Map<String, Integer> materialIndex = new HashMap<>();
    private int currentMaterial = -1;
    private int currentSmoothing;

    ObjParser(byte[] data, String fileName) {
        this.data = data;
        this.fileName = fileName;
    }

    ObjParser parse() throws ObjFormatException {
        while (position < data.length) {
            lineStartOffset = position;
            lineStartNumber = lineNumber;
            skipSpace();
            if (atLineEnd()) {
                endLine();
                continue;
            }
            int start = position;
            while (position < data.length && !isSpace(data[position]) && !isLineEnd(data[position])) {
                position++;
            }
            statement(start, position - start);
            skipSpace();
            if (!atLineEnd()) {
                throw error("unexpected text after the statement");
            }
            endLine();
        }
        return this;
    }

    private void statement(int start, int length) throws ObjFormatException {
        if (data[start] == '#') {
            skipToLineEnd();
        } else if (is(start, length, "v")) {
            vertex();
        } else if (is(start, length, "vn")) {
            for (int i = 0; i < 3; i++) {
                normals.add(number("a normal needs three numbers"));
            }
        } else if (is(start, length, "vt")) {
            number("a texture coordinate needs at least one number");
            skipOptionalNumbers(2);
            textureCoordinateCount++;
        } else if (is(start, length, "f")) {
            face();
        } else if (is(start, length, "s")) {
            smoothing();
        } else if (is(start, length, "usemtl")) {
            String name = restOfLine();
            if (name.isEmpty()) {
                throw error("usemtl needs a material name");
            }
            currentMaterial = materialIndex.computeIfAbsent(name, n -> {
                materialNames.add(n);
                return materialNames.size() - 1;
            });
        } else if (is(start, length, "mtllib")) {
            for (String library : restOfLine().split("\\s+")) {
                if (!library.isEmpty()) {
                    materialLibraries.add(library);
                }
            }
        } else {
            // o, g, l, p, vp, curves and whatever else: accepted, and not drawn.
            skipToLineEnd();
        }
    }

    private void vertex() throws ObjFormatException {
        for (int i = 0; i < 3; i++) {
            positions.add(number("a vertex needs three numbers"));
        }
        skipOptionalNumbers(3);
    }

    private void skipOptionalNumbers(int most) throws ObjFormatException {
        for (int i = 0; i < most; i++) {
            skipSpace();
            if (atLineEnd()) {
                return;
            }
            number("a number");
        }
    }

    private void face() throws ObjFormatException {
        int first = cornerPositions.size();
        while (true) {
            skipSpace();
            if (atLineEnd()) {
                break;
            }
            int vertex = index(positions.size() / 3, "position");
            int normal = -1;
            if (position < data.length && data[position] == '/') {
                position++;
                if (position < data.length && data[position] != '/') {
                    index(textureCoordinateCount, "texture coordinate");
                }
                if (position < data.length && data[position] == '/') {
                    position++;
                    normal = index(normals.size() / 3, "normal");
                }
            }
            if (position < data.length && !isSpace(data[position]) && !isLineEnd(data[position])) {
                throw error("a face corner is v, v/vt, v//vn or v/vt/vn");
            }
            cornerPositions.add(vertex);
            cornerNormals.add(normal);
        }
        if (cornerPositions.size() - first < 3) {
            throw error("a face needs at least three corners");
        }
        faceStarts.add(first);
        faceMaterials.add(currentMaterial);
        faceSmoothing.add(currentSmoothing);
    }

    private void smoothing() throws ObjFormatException {
        String value = restOfLine();
        if (value.equals("off")) {
            currentSmoothing = 0;
            return;
        }
        if (value.equals("on")) {
            currentSmoothing = 1;
            return;
        }
        try {
            currentSmoothing = Integer.parseInt(value);
        } catch (NumberFormatException e) {
            throw error("s takes off or a group number");
        }
        if (currentSmoothing < 0) {
            throw error("s takes off or a group number");
        }
    }

    /** A 1-based or negative (relative) index, returned 0-based and checked against {@code count}. */
    private int index(int count, String what) throws ObjFormatException {
        boolean negative = position < data.length && data[position] == '-';
        if (negative) {
            position++;
        }
        int start = position;
        long value = 0;
        while (position < data.length && data[position] >= '0' && data[position] <= '9') {
            value = value * 10 + (data[position++] - '0');
            if (value > Integer.MAX_VALUE) {
                throw error(what + " index too large");
            }
        }
        if (position == start) {
            throw error("a face corner needs a " + what + " index");
        }
        long resolved = negative ? count - value : value - 1;
        if (value == 0 || resolved < 0 || resolved >= count) {
            throw error(what + " index " + (negative ? "-" : "") + value + " out of range (" + count + " "
                    + what + "s so far)");
        }
        return (int) resolved;
    }

    /** A decimal number, with the exact fast path where it applies and the JDK's parser elsewhere. */
    private float number(String expectation) throws ObjFormatException {
        skipSpace();
        int start = position;
        boolean negative = false;
        if (position < data.length && (data[position] == '-' || data[position] == '+')) {
            negative = data[position++] == '-';
        }
        long mantissa = 0;
        int digits = 0;
        int scale = 0;
        boolean any = false;
        boolean fraction = false;
        for (; position < data.length; position++) {
            byte b = data[position];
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
            throw error(expectation);
        }
        if (position < data.length && (data[position] == 'e' || data[position] == 'E')) {
            position++;
            boolean negativeExponent = false;
            if (position < data.length && (data[position] == '-' || data[position] == '+')) {
                negativeExponent = data[position++] == '-';
            }
            int exponent = 0;
            int exponentStart = position;
            while (position < data.length && data[position] >= '0' && data[position] <= '9') {
                exponent = Math.min(100_000, exponent * 10 + (data[position++] - '0'));
            }
            if (position == exponentStart) {
                throw error("an exponent needs digits");
            }
            scale += negativeExponent ? -exponent : exponent;
        }
        if (position < data.length && !isSpace(data[position]) && !isLineEnd(data[position])
                && data[position] != '#') {
            throw error(expectation);
        }
        double value;
        if (digits <= 15 && scale >= -22 && scale <= 22) {
            // Both factors are exact doubles, so one rounding: the correctly rounded value.
            value = scale < 0 ? mantissa / POWERS[-scale] : mantissa * POWERS[scale];
        } else {
            value = Double.parseDouble(new String(data, start, position - start, StandardCharsets.US_ASCII));
        }
        float result = (float) (negative ? -value : value);
        if (!Float.isFinite(result)) {
            throw error("a number beyond the float range");
        }
        return result;
    }

    private static final double[] POWERS = new double[23];

    static {
        POWERS[0] = 1;
        for (int i = 1; i < POWERS.length; i++) {
            POWERS[i] = POWERS[i - 1] * 10;
        }
    }

    private String restOfLine() {
        skipSpace();
        int start = position;
        StringBuilder text = new StringBuilder();
        while (position < data.length && !isLineEnd(data[position]) && data[position] != '#') {
            if (continuationAt(position)) {
                text.append(new String(data, start, position - start, StandardCharsets.UTF_8)).append(' ');
                skipContinuation();
                start = position;
            } else {
                position++;
            }
        }
        text.append(new String(data, start, position - start, StandardCharsets.UTF_8));
        return text.toString().trim();
    }

    private void skipToLineEnd() {
        while (position < data.length && !isLineEnd(data[position])) {
            if (continuationAt(position)) {
                skipContinuation();
            } else {
                position++;
            }
        }
    }

    /** Skips spaces, tabs and line continuations ({@code \} at the end of a line). */
    private void skipSpace() {
        while (position < data.length) {
            byte b = data[position];
            if (isSpace(b)) {
                position++;
            } else if (continuationAt(position)) {
                skipContinuation();
            } else {
                return;
            }
        }
    }

    private boolean continuationAt(int at) {
        return data[at] == '\\' && (at + 1 == data.length || isLineEnd(data[at + 1]));
    }

    private void skipContinuation() {
        position++;
        if (position < data.length) {
            skipLineEnd();
        }
    }

    private boolean atLineEnd() {
        if (position < data.length && data[position] == '#') {
            skipToLineEnd();
        }
        return position >= data.length || isLineEnd(data[position]);
    }

    private void endLine() {
        if (position < data.length) {
            skipLineEnd();
        }
    }

    private void skipLineEnd() {
        if (data[position] == RETURN && position + 1 < data.length && data[position + 1] == NEWLINE) {
            position++;
        }
        position++;
        lineNumber++;
    }

    private boolean is(int start, int length, String keyword) {
        if (length != keyword.length()) {
            return false;
        }
        for (int i = 0; i < length; i++) {
            if (data[start + i] != keyword.charAt(i)) {
                return false;
            }
        }
        return true;
    }

    private static boolean isSpace(byte b) {
        return b == ' ' || b == '\t' || b == '\f' || b == 0x0B;
    }

    private static boolean isLineEnd(byte b) {
        return b == NEWLINE || b == RETURN;
    }

    private ObjFormatException error(String problem) {
        int end = lineStartOffset;
        StringBuilder line = new StringBuilder();
        int segment = lineStartOffset;
        while (end < data.length && !isLineEnd(data[end])) {
            if (continuationAt(end)) {
                line.append(new String(data, segment, end - segment, StandardCharsets.UTF_8)).append(' ');
                end++;
                if (end < data.length) {
                    end += data[end] == RETURN && end + 1 < data.length && data[end + 1] == NEWLINE ? 2 : 1;
                }
                segment = end;
            } else {
                end++;
            }
        }
        line.append(new String(data, segment, end - segment, StandardCharsets.UTF_8));
        return new ObjFormatException(fileName, lineStartNumber, line.toString().trim(), problem);
    }
}
