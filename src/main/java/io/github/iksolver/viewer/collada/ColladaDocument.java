package io.github.iksolver.viewer.collada;

import io.github.iksolver.engine.xml.XmlTree;
import io.github.iksolver.viewer.arrays.FloatList;
import io.github.iksolver.viewer.arrays.IntList;
import io.github.iksolver.viewer.text.DecimalFloat;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * A COLLADA document's XML with what every part of the reader needs from it: elements by id and
 * by URL ({@code #id}), the numbers in an element's content, and errors and warnings that name
 * the element and its line.
 */
final class ColladaDocument {
    final XmlTree tree;
    private final Map<String, Integer> ids = new HashMap<>();
    private final ColladaWarning.Sink warnings;
    /** What was said once a file. */
    private final Set<String> saidOnce = new HashSet<>();
    private final DecimalFloat decimals = new DecimalFloat();

    ColladaDocument(XmlTree tree, ColladaWarning.Sink warnings) {
        this.tree = tree;
        this.warnings = warnings;
        for (int element = 0; element < tree.elementCount(); element++) {
            String id = tree.attribute(element, "id");
            if (!id.isEmpty()) {
                ids.putIfAbsent(id, element);
            }
        }
    }

    /**
     * The element a URL attribute names within this file, which must have the name {@code expected}.
     *
     * @return the element, or {@link XmlTree#NONE} for a URL into another file (with a warning)
     * @throws ColladaException if the URL is missing, names no element, or one of another kind
     */
    int resolve(int element, String attribute, String expected) throws ColladaException {
        String url = tree.attribute(element, attribute);
        if (url.isEmpty()) {
            throw error(element, "the " + attribute + " attribute is missing");
        }
        if (!url.startsWith("#")) {
            warn(ColladaWarning.Kind.NOT_DRAWN, element, attribute + "=\"" + url + "\" names another file: not read");
            return XmlTree.NONE;
        }
        Integer target = ids.get(url.substring(1));
        if (target == null) {
            throw error(element, attribute + "=\"" + url + "\" names no element of the file");
        }
        if (!tree.is(target, expected)) {
            throw error(element, attribute + "=\"" + url + "\" names a <" + tree.name(target) + ">, not a <" + expected
                    + ">");
        }
        return target;
    }

    /** @return the element of this id and name, or null where there is none */
    Integer byId(String id, String expected) {
        Integer element = ids.get(id);
        return element != null && tree.is(element, expected) ? element : null;
    }

    /** @return the elements among {@code parent}'s children with this name, in order */
    List<Integer> children(int parent, String name) {
        List<Integer> found = new ArrayList<>();
        for (int child = tree.firstChild(parent); child != XmlTree.NONE; child = tree.nextSibling(child)) {
            if (tree.is(child, name)) {
                found.add(child);
            }
        }
        return found;
    }

    /** @return the element down a path of first children with these names, or {@link XmlTree#NONE} */
    int path(int from, String... names) {
        int element = from;
        for (String name : names) {
            if (element == XmlTree.NONE) {
                return XmlTree.NONE;
            }
            element = tree.child(element, name);
        }
        return element;
    }

    /** @return the element's floats, exactly as {@link Float#parseFloat} reads each */
    FloatList floats(int element, int expected) throws ColladaException {
        int from = tree.contentStart(element);
        int to = tree.contentEnd(element);
        FloatList values = new FloatList(Math.max(4, Math.min(expected, (to - from) / 2 + 1)));
        byte[] data = tree.bytes();
        int at = from;
        while ((at = tokenStart(element, at, to)) < to) {
            try {
                values.add(decimals.read(data, at, to));
            } catch (NumberFormatException e) {
                throw error(element, "'" + token(at, tokenEnd(at, to)) + "' is not a number");
            }
            int end = decimals.end();
            if (end < to && !isSpace(data[end]) && data[end] != '<') {
                throw error(element, "'" + token(at, tokenEnd(at, to)) + "' is not a number");
            }
            at = end;
        }
        return values;
    }

    /** @return the element's numbers in double precision (a transform's, a colour's), at least {@code count} */
    double[] doubles(int element, int count) throws ColladaException {
        int to = tree.contentEnd(element);
        double[] values = new double[count];
        int found = 0;
        int at = tree.contentStart(element);
        while ((at = tokenStart(element, at, to)) < to && found < count) {
            int end = tokenEnd(at, to);
            try {
                values[found++] = Double.parseDouble(token(at, end));
            } catch (NumberFormatException e) {
                throw error(element, "'" + token(at, end) + "' is not a number");
            }
            at = end;
        }
        if (found < count) {
            throw error(element, "needs " + count + " numbers, has " + found);
        }
        return values;
    }

    /** Appends the element's non-negative integers (indices, polygon sizes) to {@code out}. */
    void indices(int element, IntList out) throws ColladaException {
        int to = tree.contentEnd(element);
        byte[] data = tree.bytes();
        int at = tree.contentStart(element);
        while ((at = tokenStart(element, at, to)) < to) {
            long value = 0;
            int start = at;
            while (at < to && data[at] >= '0' && data[at] <= '9' && value <= Integer.MAX_VALUE) {
                value = value * 10 + (data[at++] - '0');
            }
            if (at == start || at < to && !isSpace(data[at]) && data[at] != '<' || value > Integer.MAX_VALUE) {
                throw error(element, "'" + token(start, tokenEnd(start, to)) + "' is not an index");
            }
            out.add((int) value);
        }
    }

    /** @return the start of the next number at or after {@code at}, past white space and comments, or {@code to} */
    private int tokenStart(int element, int at, int to) throws ColladaException {
        byte[] data = tree.bytes();
        int i = at;
        while (i < to) {
            byte b = data[i];
            if (isSpace(b)) {
                i++;
            } else if (b == '<') {
                if (i + 4 <= to && data[i + 1] == '!' && data[i + 2] == '-' && data[i + 3] == '-') {
                    i = commentEnd(i + 4, to);
                } else {
                    throw error(element, "holds markup where numbers are expected");
                }
            } else {
                return i;
            }
        }
        return to;
    }

    private int commentEnd(int from, int to) {
        byte[] data = tree.bytes();
        for (int i = from; i + 3 <= to; i++) {
            if (data[i] == '-' && data[i + 1] == '-' && data[i + 2] == '>') {
                return i + 3;
            }
        }
        return to;
    }

    private int tokenEnd(int at, int to) {
        byte[] data = tree.bytes();
        int i = at;
        while (i < to && !isSpace(data[i]) && data[i] != '<') {
            i++;
        }
        return i;
    }

    private String token(int from, int to) {
        return new String(tree.bytes(), from, Math.min(to - from, 40), java.nio.charset.StandardCharsets.UTF_8);
    }

    private static boolean isSpace(byte b) {
        return b == ' ' || b == '\t' || b == '\n' || b == '\r';
    }

    /** @return an integer attribute, or {@code fallback} where there is none */
    int integer(int element, String attribute, int fallback) throws ColladaException {
        String text = tree.attribute(element, attribute).strip();
        if (text.isEmpty()) {
            return fallback;
        }
        try {
            int value = Integer.parseInt(text);
            if (value < 0) {
                throw new NumberFormatException();
            }
            return value;
        } catch (NumberFormatException e) {
            throw error(element, attribute + "=\"" + text + "\" is not a count");
        }
    }

    void warn(ColladaWarning.Kind kind, int element, String detail) {
        warnings.warn(new ColladaWarning(kind, tree.line(element), describe(element) + ": " + detail));
    }

    /** Warns the first time only: a texture on every material, or lines in every mesh, is one fact. */
    void warnOnce(ColladaWarning.Kind kind, int element, String detail) {
        if (saidOnce.add(detail)) {
            warn(kind, element, detail);
        }
    }

    ColladaException error(int element, String problem) {
        return new ColladaException(describe(element), tree.line(element), problem);
    }

    /** @return the element's path from the root, with ids: {@code library_geometries/geometry[arm]/mesh} */
    String describe(int element) {
        StringBuilder path = new StringBuilder();
        for (int e = element; e != XmlTree.NONE && e != tree.root(); e = tree.parent(e)) {
            String id = tree.attribute(e, "id");
            path.insert(0, "/" + tree.name(e) + (id.isEmpty() ? "" : "[" + id + "]"));
        }
        return path.length() == 0 ? tree.name(element) : path.substring(1);
    }
}
