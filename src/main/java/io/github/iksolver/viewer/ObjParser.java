package io.github.iksolver.viewer;

import io.github.iksolver.viewer.arrays.FloatList;
import io.github.iksolver.viewer.arrays.IntList;
import io.github.iksolver.viewer.text.DecimalFloat;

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
 * ends, a missing final line end, a UTF-8 byte-order mark, exponents and {@code \} line
 * continuations (a backslash right before the line end, anywhere white space may stand, even
 * straight after a number or a keyword) are all fine. Numbers are read exactly: each is the float
 * {@link Float#parseFloat} gives for its text. Real files are read leniently where widely used
 * loaders are, and each leniency is recorded as a {@link MeshWarning}: {@code nan} and
 * {@code inf} coordinates (and numbers beyond the float range) are kept, to be left out of the
 * drawing; a face of fewer than three corners is skipped. Anything else malformed throws
 * {@link ObjFormatException} with the line.
 *
 * <p>Long because it reads the file's bytes in one pass with its own number reader, for speed
 * (the fast paths and their exact fallback stay together, so that one can be checked against the
 * other); the materials and the assembly into drawing arrays stand apart ({@link MaterialLibrary},
 * {@link MeshAssembler}).
 */
final class ObjParser {
    private static final byte NEWLINE = '\n';
    /** The largest file whose lists are sized by counting the whole of it (see the constructor). */
    private static final int EXACT_BYTES = 2 << 20;
    /** How many windows, and how long, the sizing pass counts along a larger file. */
    private static final int WINDOWS = 16;
    private static final int WINDOW_BYTES = 32 << 10;
    /**
     * How much more than the windows' counts, scaled, the lists are made for: a list that falls short doubles, and
     * on the simulator corpus's largest file a twentieth fell short where three twentieths did not.
     */
    private static final double MARGIN = 1.15;
    private static final byte RETURN = '\r';

    /**
     * The text, while parsing; released afterwards, so that a mesh keeping the lists until it is drawn does not keep a
     * reused read buffer.
     */
    private byte[] data;
    /** The end of the text in {@link #data}, which may be a reused buffer longer than the file. */
    private final int limit;
    private final String fileName;
    private final MeshWarnings warnings;
    private int position;
    private final DecimalFloat decimals = new DecimalFloat();
    private int lineNumber = 1;
    private int lineStartOffset;
    private int lineStartNumber;

    final FloatList positions;
    final FloatList normals;
    int textureCoordinateCount;
    /** Whether some position is not finite: only then do faces check their corners for it. */
    private boolean nonFinitePositions;
    /** Per face corner: 0-based position index and normal index (-1 for none). */
    final IntList cornerPositions;
    final IntList cornerNormals;
    /** Per face: its first corner. */
    final IntList faceStarts;
    /**
     * Runs of faces with one material (index into materialNames, -1 for none) and one smoothing
     * group (0 = off): the first face of each run. Materials and groups change rarely, so a run
     * costs far less than a value per face.
     */
    final IntList runStarts = new IntList(4);
    final IntList runMaterials = new IntList(4);
    final IntList runSmoothing = new IntList(4);
    final List<String> materialNames = new ArrayList<>();
    final List<String> materialLibraries = new ArrayList<>();
    /** The line of each entry of {@link #materialLibraries}. */
    final IntList materialLibraryLines = new IntList(4);
    private final Map<String, Integer> materialIndex = new HashMap<>();
    private int currentMaterial = -1;
    private int currentSmoothing;

    /**
     * @param data the file's bytes: ASCII or UTF-8, with or without a byte-order mark (see
     *     {@link #text} for other encodings)
     */
    ObjParser(byte[] data, int length, String fileName, MeshWarnings warnings) {
        this.data = data;
        this.limit = length;
        this.fileName = fileName;
        this.warnings = warnings;
        if (length >= 3 && (data[0] & 0xFF) == 0xEF && (data[1] & 0xFF) == 0xBB && (data[2] & 0xFF) == 0xBF) {
            position = 3;
        }
        // A quick pass sizes every list, so that none grows (and copies) while parsing: over the whole of a file of
        // up to EXACT_BYTES, exactly; over windows spread along a larger one (vertices come first in most files,
        // faces last), scaled to its length with a margin: counting the whole of a large file cost its first, cold
        // read a tenth of its time.
        Counts counts = length - position <= EXACT_BYTES ? Counts.of(data, position, length)
                : Counts.sampled(data, position, length);
        positions = new FloatList(3 * counts.vertices);
        normals = new FloatList(3 * counts.normals);
        cornerPositions = new IntList(counts.corners);
        cornerNormals = new IntList(counts.corners);
        faceStarts = new IntList(counts.faces);
    }

    /**
     * Indexed faces another format read, adopted as they are: the same form the renderer's arrays are assembled
     * from, with no text behind them.
     */
    ObjParser(String fileName, FloatList positions, FloatList normals, IntList cornerPositions, IntList cornerNormals,
            IntList faceStarts, MeshWarnings warnings) {
        this.data = new byte[0];
        this.limit = 0;
        this.fileName = fileName;
        this.warnings = warnings;
        this.positions = positions;
        this.normals = normals;
        this.cornerPositions = cornerPositions;
        this.cornerNormals = cornerNormals;
        this.faceStarts = faceStarts;
    }

    /**
     * How many {@code v}, {@code vn} and {@code f} lines, and face corners, a text has: an estimate where lines are
     * continued.
     */
    private record Counts(int vertices, int normals, int faces, int corners) {
        /** The counts of {@link #WINDOWS} windows spread evenly along the text, scaled to its length, with a margin. */
        static Counts sampled(byte[] data, int from, int to) {
            long vertices = 0;
            long normals = 0;
            long faces = 0;
            long corners = 0;
            long sampled = 0;
            for (int w = 0; w < WINDOWS; w++) {
                int start = (int) (from + (long) (to - from) * w / WINDOWS);
                while (start > from && start < to && data[start - 1] != '\n' && data[start - 1] != '\r') {
                    start++;
                }
                int end = Math.min(to, start + WINDOW_BYTES);
                Counts window = of(data, start, end);
                vertices += window.vertices;
                normals += window.normals;
                faces += window.faces;
                corners += window.corners;
                sampled += end - start;
            }
            double scale = MARGIN * (to - from) / Math.max(1, sampled);
            return new Counts(bounded(vertices * scale), bounded(normals * scale), bounded(faces * scale),
                    bounded(corners * scale));
        }

        private static int bounded(double count) {
            return (int) Math.min(Integer.MAX_VALUE / 4, count);
        }

        static Counts of(byte[] data, int from, int to) {
            int vertices = 0;
            int normals = 0;
            int faces = 0;
            int corners = 0;
            int i = from;
            while (i < to) {
                while (i < to && (data[i] == ' ' || data[i] == '\t')) {
                    i++;
                }
                if (i + 1 < to && data[i] == 'v' && (data[i + 1] == ' ' || data[i + 1] == '\t')) {
                    vertices++;
                } else if (i + 2 < to && data[i] == 'v' && data[i + 1] == 'n'
                        && (data[i + 2] == ' ' || data[i + 2] == '\t')) {
                    normals++;
                } else if (i + 1 < to && data[i] == 'f' && (data[i + 1] == ' ' || data[i + 1] == '\t')) {
                    faces++;
                    i++;
                    boolean inToken = false;
                    while (i < to && data[i] != '\n' && data[i] != '\r') {
                        boolean space = data[i] == ' ' || data[i] == '\t';
                        if (!space && !inToken) {
                            corners++;
                        }
                        inToken = !space;
                        i++;
                    }
                }
                while (i < to && data[i] != '\n' && data[i] != '\r') {
                    i++;
                }
                i++;
            }
            return new Counts(vertices, normals, faces, corners);
        }
    }

    /**
     * Parses a file's first {@code length} bytes: ASCII or UTF-8 as they are, UTF-16 with a
     * byte-order mark decoded into UTF-8 first.
     *
     * @throws ObjFormatException for malformed text, for UTF-16 without a byte-order mark, or any
     *     text with NUL bytes at its start (a binary file, or an encoding this loader cannot tell)
     */
    static ObjParser parse(byte[] bytes, int length, String fileName, MeshWarnings warnings) throws ObjFormatException {
        if (length >= 2) {
            int first = bytes[0] & 0xFF;
            int second = bytes[1] & 0xFF;
            if (first == 0xFF && second == 0xFE || first == 0xFE && second == 0xFF) {
                java.nio.charset.Charset utf16 = first == 0xFF ? StandardCharsets.UTF_16LE : StandardCharsets.UTF_16BE;
                byte[] utf8 = new String(bytes, 2, length - 2, utf16).getBytes(StandardCharsets.UTF_8);
                return new ObjParser(utf8, utf8.length, fileName, warnings).parse();
            }
        }
        for (int i = 0; i < Math.min(length, 4096); i++) {
            if (bytes[i] == 0) {
                throw new ObjFormatException(fileName, 1, "", "NUL bytes: not ASCII or UTF-8 text (UTF-16 without a "
                        + "byte-order mark, or a binary file); save it as UTF-8");
            }
        }
        return new ObjParser(bytes, length, fileName, warnings).parse();
    }

    ObjParser parse() throws ObjFormatException {
        while (position < limit) {
            lineStartOffset = position;
            lineStartNumber = lineNumber;
            skipSpace();
            if (atLineEnd()) {
                endLine();
                continue;
            }
            int start = position;
            while (position < limit && !isSpace(data[position]) && !isLineEnd(data[position])
                    && !continuationAt(position)) {
                position++;
            }
            statement(start, position - start);
            skipSpace();
            if (!atLineEnd()) {
                throw error("unexpected text after the statement");
            }
            endLine();
        }
        data = null;
        return this;
    }

    private void statement(int start, int length) throws ObjFormatException {
        if (data[start] == '#') {
            skipToLineEnd();
        } else if (is(start, length, "v")) {
            vertex();
        } else if (is(start, length, "vn")) {
            boolean finite = true;
            for (int i = 0; i < 3; i++) {
                float value = number("a normal needs three numbers");
                finite &= Float.isFinite(value);
                normals.add(value);
            }
            if (!finite) {
                warn(MeshWarning.Kind.NON_FINITE_NORMAL, "normal " + normals.size() / 3 + " is not finite");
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
                    materialLibraryLines.add(lineStartNumber);
                }
            }
        } else {
            // o, g, l, p, vp, curves and whatever else: accepted, and not drawn.
            skipToLineEnd();
        }
    }

    private void vertex() throws ObjFormatException {
        boolean finite = true;
        for (int i = 0; i < 3; i++) {
            float value = number("a vertex needs three numbers");
            finite &= Float.isFinite(value);
            positions.add(value);
        }
        skipOptionalNumbers(3);
        if (!finite) {
            nonFinitePositions = true;
            warn(MeshWarning.Kind.NON_FINITE_VERTEX, "vertex " + positions.size() / 3
                    + " is not finite: kept, not drawn");
        }
    }

    private void warn(MeshWarning.Kind kind, String detail) {
        warnings.add(kind, fileName, lineStartNumber, detail);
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
            if (position < limit && data[position] == '/') {
                position++;
                if (position < limit && data[position] != '/') {
                    index(textureCoordinateCount, "texture coordinate");
                }
                if (position < limit && data[position] == '/') {
                    position++;
                    normal = index(normals.size() / 3, "normal");
                }
            }
            if (!atTokenEnd()) {
                throw error("a face corner is v, v/vt, v//vn or v/vt/vn");
            }
            cornerPositions.add(vertex);
            cornerNormals.add(normal);
        }
        int corners = cornerPositions.size() - first;
        if (corners < 3) {
            cornerPositions.truncate(first);
            cornerNormals.truncate(first);
            warn(MeshWarning.Kind.DEGENERATE_FACE, "a face of " + corners + (corners == 1 ? " corner" : " corners")
                    + ": skipped");
            return;
        }
        if (nonFinitePositions && usesNonFinitePosition(first)) {
            cornerPositions.truncate(first);
            cornerNormals.truncate(first);
            warn(MeshWarning.Kind.FACE_WITH_NON_FINITE_VERTEX, "a face that uses a non-finite vertex: skipped");
            return;
        }
        int runs = runStarts.size();
        if (runs == 0 || runMaterials.get(runs - 1) != currentMaterial
                || runSmoothing.get(runs - 1) != currentSmoothing) {
            runStarts.add(faceStarts.size());
            runMaterials.add(currentMaterial);
            runSmoothing.add(currentSmoothing);
        }
        faceStarts.add(first);
    }

    private boolean usesNonFinitePosition(int firstCorner) {
        for (int c = firstCorner; c < cornerPositions.size(); c++) {
            int p = 3 * cornerPositions.get(c);
            if (!(Float.isFinite(positions.get(p)) && Float.isFinite(positions.get(p + 1))
                    && Float.isFinite(positions.get(p + 2)))) {
                return true;
            }
        }
        return false;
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
        boolean negative = position < limit && data[position] == '-';
        if (negative) {
            position++;
        }
        int start = position;
        long value = 0;
        while (position < limit && data[position] >= '0' && data[position] <= '9') {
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

    /** A decimal number, as {@link DecimalFloat} reads it: exactly as {@link Float#parseFloat} reads its text. */
    private float number(String expectation) throws ObjFormatException {
        skipSpace();
        float value;
        try {
            value = decimals.read(data, position, limit);
        } catch (NumberFormatException e) {
            throw error(DecimalFloat.EXPONENT_WITHOUT_DIGITS.equals(e.getMessage()) ? e.getMessage() : expectation);
        }
        position = decimals.end();
        if (!atTokenEnd()) {
            throw error(expectation);
        }
        return value;
    }

    /** Whether the token read so far ends here: at white space, a line end, a comment or a continuation. */
    private boolean atTokenEnd() {
        return position >= limit || isSpace(data[position]) || isLineEnd(data[position]) || data[position] == '#'
                || continuationAt(position);
    }

    private String restOfLine() {
        skipSpace();
        int start = position;
        StringBuilder text = new StringBuilder();
        while (position < limit && !isLineEnd(data[position]) && data[position] != '#') {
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
        while (position < limit && !isLineEnd(data[position])) {
            if (continuationAt(position)) {
                skipContinuation();
            } else {
                position++;
            }
        }
    }

    /** Skips spaces, tabs and line continuations ({@code \} at the end of a line). */
    private void skipSpace() {
        while (position < limit) {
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
        return data[at] == '\\' && (at + 1 == limit || isLineEnd(data[at + 1]));
    }

    private void skipContinuation() {
        position++;
        if (position < limit) {
            skipLineEnd();
        }
    }

    private boolean atLineEnd() {
        if (position < limit && data[position] == '#') {
            skipToLineEnd();
        }
        return position >= limit || isLineEnd(data[position]);
    }

    private void endLine() {
        if (position < limit) {
            skipLineEnd();
        }
    }

    private void skipLineEnd() {
        if (data[position] == RETURN && position + 1 < limit && data[position + 1] == NEWLINE) {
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
        while (end < limit && !isLineEnd(data[end])) {
            if (continuationAt(end)) {
                line.append(new String(data, segment, end - segment, StandardCharsets.UTF_8)).append(' ');
                end++;
                if (end < limit) {
                    end += data[end] == RETURN && end + 1 < limit && data[end + 1] == NEWLINE ? 2 : 1;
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
