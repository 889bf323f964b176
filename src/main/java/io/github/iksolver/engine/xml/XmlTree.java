package io.github.iksolver.engine.xml;

import io.github.iksolver.engine.numbers.DecimalNumbers;

import java.nio.charset.Charset;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.Locale;

/**
 * A read-only XML element tree kept as flat arrays over the document's bytes: an element is an
 * index, with its name, parent, first child, next sibling, attributes and the byte range of its
 * content; text is not copied until asked for. Files of tens of megabytes of numbers (a COLLADA
 * mesh's float arrays) cost a few integers per element and are read at the speed of one pass over
 * their bytes, and the numbers are parsed straight from the range.
 *
 * <p>It reads the XML declaration's {@code encoding} (UTF-8, UTF-16 with a byte-order mark,
 * ISO-8859-1 or US-ASCII), elements and attributes (quoted with {@code "} or {@code '}), the five
 * predefined entities and character references, comments, processing instructions and CDATA
 * sections. It refuses, with {@link XmlFormatException} naming the line and column, anything not
 * well-formed and any DOCTYPE: with no DTD there is no entity to expand and nothing outside the
 * file to fetch, so XXE and billion-laughs documents cannot harm. A tree is read by one thread at
 * a time (it builds its line index on first use).
 *
 * <p>Long because the parser, the name table and the queries share the flat arrays; each part
 * is short.
 */
public final class XmlTree {
    /** No element: what {@link #firstChild}, {@link #nextSibling}, {@link #child} and {@link #parent} say at an end. */
    public static final int NONE = -1;

    private final byte[] data;
    private final int limit;
    private final Charset charset;
    private final Names names = new Names();

    private int count;
    private int[] nameOf;
    private int[] parentOf;
    private int[] firstChildOf;
    private int[] lastChildOf;
    private int[] nextSiblingOf;
    private int[] contentStartOf;
    private int[] contentEndOf;
    private int[] offsetOf;
    /** The first attribute of each element; its attributes run to the next element's first. */
    private int[] firstAttributeOf;

    private int attributeCount;
    private int[] attributeNameOf;
    private int[] valueStartOf;
    /** The end of each value, bit-inverted where the value holds a reference to replace. */
    private int[] valueEndOf;

    /**
     * Bytes of a document per element and per attribute, about, in robot descriptions (a big one's
     * elements are some 30 bytes each): the tables start at the size the document asks for, since
     * doubling them from a few dozen allocated as much again as they hold.
     */
    private static final int BYTES_PER_ELEMENT = 24;
    private static final int BYTES_PER_ATTRIBUTE = 12;

    /** Offsets of line starts, built the first time a line is asked for. */
    private int[] lineStarts;

    private int at;

    private XmlTree(byte[] data, int start, int limit, Charset charset) {
        this.data = data;
        this.limit = limit;
        this.charset = charset;
        this.at = start;
        int elements = 64 + (limit - start) / BYTES_PER_ELEMENT;
        nameOf = new int[elements];
        parentOf = new int[elements];
        firstChildOf = new int[elements];
        lastChildOf = new int[elements];
        nextSiblingOf = new int[elements];
        contentStartOf = new int[elements];
        contentEndOf = new int[elements];
        offsetOf = new int[elements];
        firstAttributeOf = new int[elements];
        int attributes = 64 + (limit - start) / BYTES_PER_ATTRIBUTE;
        attributeNameOf = new int[attributes];
        valueStartOf = new int[attributes];
        valueEndOf = new int[attributes];
    }

    /**
     * Reads a document.
     *
     * @param bytes the document; its first {@code length} bytes are read, and kept (not copied) by the tree
     * @throws XmlFormatException if the bytes are not well-formed XML, declare a DTD, or are in an encoding this reader
     *     does not decode
     */
    public static XmlTree parse(byte[] bytes, int length) throws XmlFormatException {
        if (length >= 2 && ((bytes[0] & 0xFF) == 0xFE && (bytes[1] & 0xFF) == 0xFF
                || (bytes[0] & 0xFF) == 0xFF && (bytes[1] & 0xFF) == 0xFE)) {
            Charset utf16 = (bytes[0] & 0xFF) == 0xFE ? StandardCharsets.UTF_16BE : StandardCharsets.UTF_16LE;
            byte[] utf8 = new String(bytes, 2, length - 2, utf16).getBytes(StandardCharsets.UTF_8);
            return parse(utf8, utf8.length, 0, StandardCharsets.UTF_8);
        }
        int start = length >= 3 && (bytes[0] & 0xFF) == 0xEF && (bytes[1] & 0xFF) == 0xBB
                && (bytes[2] & 0xFF) == 0xBF ? 3 : 0;
        return parse(bytes, length, start, declaredCharset(bytes, start, length));
    }

    private static XmlTree parse(byte[] bytes, int length, int start, Charset charset) throws XmlFormatException {
        XmlTree tree = new XmlTree(bytes, start, length, charset);
        tree.document();
        return tree;
    }

    private static Charset declaredCharset(byte[] bytes, int start, int length) throws XmlFormatException {
        String head = new String(bytes, start, Math.min(length - start, 200), StandardCharsets.ISO_8859_1);
        if (!head.startsWith("<?xml")) {
            return StandardCharsets.UTF_8;
        }
        int end = head.indexOf("?>");
        String declaration = end < 0 ? head : head.substring(0, end);
        int found = declaration.indexOf("encoding");
        if (found < 0) {
            return StandardCharsets.UTF_8;
        }
        String rest = declaration.substring(found + "encoding".length()).trim();
        if (rest.startsWith("=")) {
            rest = rest.substring(1).trim();
        }
        if (rest.isEmpty() || rest.charAt(0) != '"' && rest.charAt(0) != '\'') {
            throw new XmlFormatException(1, "line 1: the encoding declaration needs a quoted name");
        }
        int close = rest.indexOf(rest.charAt(0), 1);
        String name = close < 0 ? rest.substring(1) : rest.substring(1, close);
        return switch (name.toUpperCase(Locale.ROOT)) {
            case "UTF-8", "UTF8" -> StandardCharsets.UTF_8;
            case "ISO-8859-1", "LATIN1", "ISO8859-1" -> StandardCharsets.ISO_8859_1;
            case "US-ASCII", "ASCII" -> StandardCharsets.US_ASCII;
            default -> throw new XmlFormatException(1, "line 1: the encoding \"" + name + "\" is not one this reader "
                    + "decodes (UTF-8, UTF-16 with a byte-order mark, ISO-8859-1, US-ASCII)");
        };
    }

    // ---- queries

    /** @return the root element */
    public int root() {
        return 0;
    }

    /** @return the number of elements; they are numbered in document order from 0, the root */
    public int elementCount() {
        return count;
    }

    /** @return the element's name, as written (with any prefix) */
    public String name(int element) {
        return names.name(nameOf[element]);
    }

    /** @return whether the element has this name */
    public boolean is(int element, String name) {
        return nameOf[element] == names.find(name);
    }

    /** @return the element's parent, or {@link #NONE} for the root */
    public int parent(int element) {
        return parentOf[element];
    }

    /** @return the element's first child element, or {@link #NONE} */
    public int firstChild(int element) {
        return firstChildOf[element];
    }

    /** @return the element's next sibling element, or {@link #NONE} */
    public int nextSibling(int element) {
        return nextSiblingOf[element];
    }

    /** @return the element's first child element with this name, or {@link #NONE} */
    public int child(int element, String name) {
        int id = names.find(name);
        for (int child = firstChildOf[element]; child != NONE; child = nextSiblingOf[child]) {
            if (nameOf[child] == id) {
                return child;
            }
        }
        return NONE;
    }

    /** @return the attribute's value, references replaced, or "" if the element has none of that name */
    public String attribute(int element, String name) {
        int index = attributeIndex(element, name);
        return index < 0 ? "" : value(index);
    }

    private String value(int index) {
        int end = valueEndOf[index];
        if (end >= 0) {
            return new String(data, valueStartOf[index], end - valueStartOf[index], charset);
        }
        return decode(valueStartOf[index], ~end, false);
    }

    /**
     * Reads the attribute's white-space separated numbers straight from its bytes into
     * {@code into}, as {@link DecimalNumbers} reads them: a robot description is mostly such
     * attributes, and making a string of each value and of each of its words was a good part of
     * reading one in a fresh JVM.
     *
     * @return {@code into.length} when the value is that many finite numbers; 0 when the element
     *     has no such attribute or its value is blank; -1 for anything else (another count, a word
     *     that is not a finite number, a reference), which the caller reads from the
     *     {@link #attribute} text to say what is wrong
     */
    public int attributeNumbers(int element, String name, double[] into) {
        int index = attributeIndex(element, name);
        if (index < 0) {
            return 0;
        }
        int end = valueEndOf[index];
        if (end < 0) {
            return -1;
        }
        int count = 0;
        int i = valueStartOf[index];
        while (true) {
            while (i < end && isSpace(data[i])) {
                i++;
            }
            if (i == end) {
                return count == into.length || count == 0 ? count : -1;
            }
            int start = i;
            while (i < end && data[i] > ' ') {
                i++;
            }
            if (count == into.length) {
                return -1;
            }
            double value;
            try {
                value = DecimalNumbers.parse(data, start, i);
            } catch (NumberFormatException e) {
                return -1;
            }
            if (!Double.isFinite(value) || i < end && !isSpace(data[i])) {
                return -1;
            }
            into[count++] = value;
        }
    }

    /** @return how many attributes the element has */
    public int attributeCount(int element) {
        return (element + 1 < count ? firstAttributeOf[element + 1] : attributeCount) - firstAttributeOf[element];
    }

    /** @return the name of the element's attribute {@code index} (0-based, in the order written) */
    public String attributeName(int element, int index) {
        return names.name(attributeNameOf[firstAttributeOf[element] + index]);
    }

    /** @return the value of the element's attribute {@code index}, references replaced */
    public String attributeValue(int element, int index) {
        return value(firstAttributeOf[element] + index);
    }

    /** @return whether the element has an attribute of that name */
    public boolean hasAttribute(int element, String name) {
        return attributeIndex(element, name) >= 0;
    }

    private int attributeIndex(int element, String name) {
        int id = names.find(name);
        int end = element + 1 < count ? firstAttributeOf[element + 1] : attributeCount;
        for (int i = firstAttributeOf[element]; i < end; i++) {
            if (attributeNameOf[i] == id) {
                return i;
            }
        }
        return -1;
    }

    /** @return the document's bytes, which the content ranges index (UTF-8, or the declared single-byte encoding) */
    public byte[] bytes() {
        return data;
    }

    /** @return the offset of the element's content: just after its start tag */
    public int contentStart(int element) {
        return contentStartOf[element];
    }

    /** @return the end of the element's content (exclusive): where its end tag starts */
    public int contentEnd(int element) {
        return contentEndOf[element];
    }

    /**
     * @return the element's text, trimmed: its character data (child elements' too), references replaced, CDATA
     *     sections as written, comments and processing instructions left out
     */
    public String text(int element) {
        return decode(contentStartOf[element], contentEndOf[element], true).strip();
    }

    /** @return the 1-based line of the element's start tag */
    public int line(int element) {
        return lineAt(offsetOf[element]);
    }

    /** @return the 1-based line of a byte offset */
    public int lineAt(int offset) {
        if (lineStarts == null) {
            int[] starts = new int[64];
            int lines = 1;
            for (int i = 0; i < limit; i++) {
                if (data[i] == '\n') {
                    if (lines == starts.length) {
                        starts = Arrays.copyOf(starts, 2 * lines);
                    }
                    starts[lines++] = i + 1;
                }
            }
            lineStarts = Arrays.copyOf(starts, lines);
        }
        int found = Arrays.binarySearch(lineStarts, offset);
        return found >= 0 ? found + 1 : -found - 1;
    }

    /** Character data from {@code from} to {@code to}, references replaced; markup skipped where {@code markup}. */
    private String decode(int from, int to, boolean markup) {
        StringBuilder out = new StringBuilder();
        int run = from;
        int i = from;
        while (i < to) {
            byte b = data[i];
            if (b == '&') {
                out.append(new String(data, run, i - run, charset));
                int semicolon = indexOf((byte) ';', i, to);
                appendReference(out, i + 1, semicolon);
                i = semicolon + 1;
                run = i;
            } else if (b == '<' && markup) {
                out.append(new String(data, run, i - run, charset));
                if (startsWith("<![CDATA[", i)) {
                    int close = find("]]>", i);
                    out.append(new String(data, i + 9, close - i - 9, charset));
                    i = close + 3;
                } else if (startsWith("<!--", i)) {
                    i = find("-->", i) + 3;
                } else {
                    i = indexOf((byte) '>', i, to) + 1;
                }
                run = i;
            } else {
                i++;
            }
        }
        out.append(new String(data, run, Math.max(0, to - run), charset));
        return out.toString();
    }

    /** The reference between {@code &} and {@code ;}, which the parser has checked. */
    private void appendReference(StringBuilder out, int from, int to) {
        String entity = new String(data, from, to - from, StandardCharsets.US_ASCII);
        switch (entity) {
            case "lt" -> out.append('<');
            case "gt" -> out.append('>');
            case "amp" -> out.append('&');
            case "quot" -> out.append('"');
            case "apos" -> out.append('\'');
            default -> out.appendCodePoint(entity.startsWith("#x") ? Integer.parseInt(entity.substring(2), 16)
                    : Integer.parseInt(entity.substring(1)));
        }
    }

    // ---- the parser: one pass, with the line and column of every error

    private void document() throws XmlFormatException {
        int[] open = new int[16];
        int depth = 0;
        while (true) {
            int lt = depth == 0 ? outsideText() : insideText();
            if (lt >= limit) {
                break;
            }
            at = lt;
            if (data[at + 1 < limit ? at + 1 : at] == '/') {
                if (depth == 0) {
                    throw error("an end tag closes nothing");
                }
                endTag(open[--depth]);
            } else if (markupOtherThanElement(depth)) {
                continue;
            } else {
                if (depth == 0 && count > 0) {
                    throw error("a second root element");
                }
                int element = startTag(depth == 0 ? NONE : open[depth - 1]);
                if (contentEndOf[element] < 0) {
                    if (depth == open.length) {
                        open = Arrays.copyOf(open, 2 * depth);
                    }
                    open[depth++] = element;
                }
            }
        }
        if (depth > 0) {
            at = limit;
            throw error("<" + name(open[depth - 1]) + "> is never closed");
        }
        if (count == 0) {
            throw error("no root element");
        }
    }

    /** Outside the root only white space may stand: @return the next '<', or the limit. */
    private int outsideText() throws XmlFormatException {
        int i = at;
        while (i < limit && data[i] != '<') {
            if (!isSpace(data[i])) {
                at = i;
                throw error("text outside the root element");
            }
            i++;
        }
        return i;
    }

    /**
     * Character data inside an element, which may hold only the references this reader knows: @return the next '<',
     * or the limit. A method of its own, so that the JIT compiles this loop, where a large file spends its time.
     */
    private int insideText() throws XmlFormatException {
        int i = at;
        while (i < limit) {
            byte b = data[i];
            if (b == '<') {
                return i;
            }
            i = b == '&' ? reference(i) : i + 1;
        }
        return i;
    }

    /** Checks the reference at {@code &}: @return the offset after its {@code ;}. */
    private int reference(int ampersand) throws XmlFormatException {
        at = ampersand;
        int semicolon = indexOf((byte) ';', ampersand, Math.min(limit, ampersand + 12));
        if (semicolon >= limit || semicolon >= ampersand + 12) {
            throw error("'&' without ';'");
        }
        String entity = new String(data, ampersand + 1, semicolon - ampersand - 1, StandardCharsets.ISO_8859_1);
        switch (entity) {
            case "lt", "gt", "amp", "quot", "apos" -> {
                return semicolon + 1;
            }
            default -> {
                if (!entity.startsWith("#")) {
                    throw error("the entity reference &" + entity + "; is not accepted: no DTD, no entities");
                }
                try {
                    int code = entity.startsWith("#x") ? Integer.parseInt(entity.substring(2), 16)
                            : Integer.parseInt(entity.substring(1));
                    if (!Character.isValidCodePoint(code) || code == 0) {
                        throw new NumberFormatException();
                    }
                } catch (NumberFormatException e) {
                    throw error("a bad character reference &" + entity + ";");
                }
                return semicolon + 1;
            }
        }
    }

    /** Skips a comment, processing instruction or CDATA section at {@code at}: @return false if it is none. */
    private boolean markupOtherThanElement(int depth) throws XmlFormatException {
        byte next = at + 1 < limit ? data[at + 1] : 0;
        if (next != '!' && next != '?') {
            // A start tag, as most are: none of the markup below begins otherwise.
            return false;
        }
        if (startsWith("<!--", at)) {
            at = end(find("-->", at), 3, "a comment");
        } else if (startsWith("<?", at)) {
            at = end(find("?>", at), 2, "a processing instruction");
        } else if (startsWith("<![CDATA[", at)) {
            if (depth == 0) {
                throw error("a CDATA section outside the root element");
            }
            at = end(find("]]>", at), 3, "a CDATA section");
        } else if (startsWith("<!", at)) {
            throw error("a DOCTYPE (or other declaration) is not accepted: no DTD, no entities");
        } else {
            return false;
        }
        return true;
    }

    private int end(int found, int length, String what) throws XmlFormatException {
        if (found >= limit) {
            throw error(what + " is never closed");
        }
        return found + length;
    }

    private void endTag(int element) throws XmlFormatException {
        int lt = at;
        at += 2;
        int name = name();
        space();
        expect('>');
        if (name != nameOf[element]) {
            at = lt;
            throw error("</" + names.name(name) + "> closes <" + name(element) + ">");
        }
        contentEndOf[element] = lt;
    }

    /** Reads a start tag at {@code at}: @return the new element, its content end still -1 unless it is empty. */
    private int startTag(int parent) throws XmlFormatException {
        int lt = at;
        at++;
        int element = newElement(name(), parent, lt);
        while (true) {
            boolean spaced = space();
            if (at >= limit) {
                throw error("a start tag is never closed");
            }
            if (data[at] == '>') {
                at++;
                contentStartOf[element] = at;
                return element;
            }
            if (data[at] == '/') {
                at++;
                expect('>');
                contentStartOf[element] = at;
                contentEndOf[element] = at;
                return element;
            }
            if (!spaced) {
                throw error("white space is needed before an attribute");
            }
            attribute(element);
        }
    }

    private void attribute(int element) throws XmlFormatException {
        int name = name();
        space();
        expect('=');
        space();
        if (at >= limit || data[at] != '"' && data[at] != '\'') {
            throw error("an attribute value must be quoted");
        }
        byte quote = data[at++];
        int start = at;
        boolean references = false;
        while (at < limit && data[at] != quote) {
            if (data[at] == '<') {
                throw error("'<' in an attribute value");
            }
            if (data[at] == '&') {
                at = reference(at);
                references = true;
            } else {
                at++;
            }
        }
        if (at >= limit) {
            throw error("an attribute value is never closed");
        }
        for (int i = firstAttributeOf[element]; i < attributeCount; i++) {
            if (attributeNameOf[i] == name) {
                throw error("attribute " + names.name(name) + " appears twice in <" + name(element) + ">");
            }
        }
        if (attributeCount == attributeNameOf.length) {
            int grown = 2 * attributeCount;
            attributeNameOf = Arrays.copyOf(attributeNameOf, grown);
            valueStartOf = Arrays.copyOf(valueStartOf, grown);
            valueEndOf = Arrays.copyOf(valueEndOf, grown);
        }
        attributeNameOf[attributeCount] = name;
        valueStartOf[attributeCount] = start;
        valueEndOf[attributeCount] = references ? ~at : at;
        attributeCount++;
        at++;
    }

    private int newElement(int name, int parent, int offset) {
        if (count == nameOf.length) {
            int grown = 2 * count;
            nameOf = Arrays.copyOf(nameOf, grown);
            parentOf = Arrays.copyOf(parentOf, grown);
            firstChildOf = Arrays.copyOf(firstChildOf, grown);
            lastChildOf = Arrays.copyOf(lastChildOf, grown);
            nextSiblingOf = Arrays.copyOf(nextSiblingOf, grown);
            contentStartOf = Arrays.copyOf(contentStartOf, grown);
            contentEndOf = Arrays.copyOf(contentEndOf, grown);
            offsetOf = Arrays.copyOf(offsetOf, grown);
            firstAttributeOf = Arrays.copyOf(firstAttributeOf, grown);
        }
        int element = count++;
        nameOf[element] = name;
        parentOf[element] = parent;
        firstChildOf[element] = NONE;
        lastChildOf[element] = NONE;
        nextSiblingOf[element] = NONE;
        contentEndOf[element] = -1;
        offsetOf[element] = offset;
        firstAttributeOf[element] = attributeCount;
        if (parent != NONE) {
            if (lastChildOf[parent] == NONE) {
                firstChildOf[parent] = element;
            } else {
                nextSiblingOf[lastChildOf[parent]] = element;
            }
            lastChildOf[parent] = element;
        }
        return element;
    }

    private int name() throws XmlFormatException {
        int start = at;
        while (at < limit && isNameByte(data[at])) {
            at++;
        }
        if (at == start || data[start] >= '0' && data[start] <= '9' || data[start] == '-' || data[start] == '.') {
            throw error("a name is expected");
        }
        return names.intern(data, start, at, charset);
    }

    private static boolean isNameByte(byte b) {
        return b >= 'a' && b <= 'z' || b >= 'A' && b <= 'Z' || b >= '0' && b <= '9' || b == '_' || b == ':'
                || b == '-' || b == '.' || b < 0;
    }

    private boolean space() {
        int start = at;
        while (at < limit && isSpace(data[at])) {
            at++;
        }
        return at > start;
    }

    private static boolean isSpace(byte b) {
        return b == ' ' || b == '\t' || b == '\n' || b == '\r';
    }

    private void expect(char c) throws XmlFormatException {
        if (at >= limit || data[at] != c) {
            throw error("'" + c + "' is expected");
        }
        at++;
    }

    private boolean startsWith(String text, int offset) {
        if (offset + text.length() > limit) {
            return false;
        }
        for (int i = 0; i < text.length(); i++) {
            if (data[offset + i] != text.charAt(i)) {
                return false;
            }
        }
        return true;
    }

    /** @return where {@code text} next starts after the two bytes at {@code from}, or the limit */
    private int find(String text, int from) {
        for (int i = from + 2; i + text.length() <= limit; i++) {
            if (data[i] == text.charAt(0) && startsWith(text, i)) {
                return i;
            }
        }
        return limit;
    }

    private int indexOf(byte b, int from, int to) {
        for (int i = from; i < to; i++) {
            if (data[i] == b) {
                return i;
            }
        }
        return limit;
    }

    private XmlFormatException error(String problem) {
        int offset = Math.min(at, limit);
        int lineStart = offset;
        while (lineStart > 0 && data[lineStart - 1] != '\n') {
            lineStart--;
        }
        int line = lineAt(offset);
        return new XmlFormatException(line, "line " + line + ", column " + (offset - lineStart + 1) + ": "
                + problem);
    }
}
