package io.github.iksolver.engine.urdf;

import java.nio.charset.Charset;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * A small, read-only XML element tree (tag, attributes, child elements; text is skipped), read by
 * a parser of our own. The JDK's XML parsers are slow to start in a fresh JVM (their classes are
 * not in the JDK's shared archive), which was most of what a user waited for a robot to load;
 * this one starts at once (the cold load's figures are on the benchmarks page).
 *
 * <p>It reads what robot descriptions use: the XML declaration (its {@code encoding}: UTF-8,
 * UTF-16 with a byte-order mark, ISO-8859-1 or US-ASCII), elements and attributes (quoted with
 * {@code "} or {@code '}), the five predefined entities and character references in attribute
 * values, comments, processing instructions and CDATA sections (skipped). It refuses, with
 * {@link XmlFormatException} naming the line and column, anything not well-formed, and any
 * DOCTYPE: with no DTD there is no entity to expand and nothing outside the file to fetch, so
 * XXE and billion-laughs documents cannot harm.
 */
public final class XmlElement {
    /** Malformed XML, with where. */
    static final class XmlFormatException extends Exception {
        private static final long serialVersionUID = 1L;

        XmlFormatException(String message) {
            super(message);
        }
    }

    private static final String[] NONE = new String[0];

    private final String tag;
    /**
     * Names and values side by side ({@code name, value, name, value, …}): an element has a few,
     * and a map for each of a large file's hundred thousand elements cost more than reading them.
     */
    private final String[] attributes;
    private final List<XmlElement> children = new ArrayList<>(2);

    private XmlElement(String tag, String[] attributes) {
        this.tag = tag;
        this.attributes = attributes;
    }

    public String tag() {
        return tag;
    }

    /** @return the attribute's value, or "" if there is none */
    public String attribute(String name) {
        for (int i = 0; i < attributes.length; i += 2) {
            if (attributes[i].equals(name)) {
                return attributes[i + 1];
            }
        }
        return "";
    }

    public List<XmlElement> children() {
        return children;
    }

    /** @return the first child element with this tag, or null */
    public XmlElement child(String childTag) {
        for (XmlElement child : children) {
            if (child.tag.equals(childTag)) {
                return child;
            }
        }
        return null;
    }

    /**
     * Reads a document's root element.
     *
     * @throws XmlFormatException if the bytes are not well-formed XML, declare a DTD, or are in an
     *     encoding this reader does not decode
     */
    static XmlElement parse(byte[] bytes) throws XmlFormatException {
        return new Reader(decode(bytes)).document();
    }

    private static String decode(byte[] bytes) throws XmlFormatException {
        if (bytes.length >= 2 && (bytes[0] & 0xFF) == 0xFE && (bytes[1] & 0xFF) == 0xFF) {
            return new String(bytes, 2, bytes.length - 2, StandardCharsets.UTF_16BE);
        }
        if (bytes.length >= 2 && (bytes[0] & 0xFF) == 0xFF && (bytes[1] & 0xFF) == 0xFE) {
            return new String(bytes, 2, bytes.length - 2, StandardCharsets.UTF_16LE);
        }
        int start = bytes.length >= 3 && (bytes[0] & 0xFF) == 0xEF && (bytes[1] & 0xFF) == 0xBB
                && (bytes[2] & 0xFF) == 0xBF ? 3 : 0;
        Charset charset = StandardCharsets.UTF_8;
        String head = new String(bytes, start, Math.min(bytes.length - start, 200), StandardCharsets.ISO_8859_1);
        if (head.startsWith("<?xml")) {
            int end = head.indexOf("?>");
            String declaration = end < 0 ? head : head.substring(0, end);
            int at = declaration.indexOf("encoding");
            if (at >= 0) {
                String rest = declaration.substring(at + "encoding".length()).trim();
                if (rest.startsWith("=")) {
                    rest = rest.substring(1).trim();
                }
                if (rest.isEmpty() || rest.charAt(0) != '"' && rest.charAt(0) != '\'') {
                    throw new XmlFormatException("line 1: the encoding declaration needs a quoted name");
                }
                int close = rest.indexOf(rest.charAt(0), 1);
                String name = close < 0 ? rest.substring(1) : rest.substring(1, close);
                charset = switch (name.toUpperCase(Locale.ROOT)) {
                    case "UTF-8", "UTF8" -> StandardCharsets.UTF_8;
                    case "ISO-8859-1", "LATIN1", "ISO8859-1" -> StandardCharsets.ISO_8859_1;
                    case "US-ASCII", "ASCII" -> StandardCharsets.US_ASCII;
                    default -> throw new XmlFormatException("line 1: the encoding \"" + name
                            + "\" is not one this reader decodes (UTF-8, UTF-16 with a byte-order mark, ISO-8859-1, "
                                    + "US-ASCII)");
                };
            }
        }
        return new String(bytes, start, bytes.length - start, charset);
    }

    /** One pass over the text, with the line and column of every error. */
    private static final class Reader {
        private final String text;
        private int at;

        Reader(String text) {
            this.text = text;
        }

        private XmlElement root;
        private final List<XmlElement> open = new ArrayList<>();

        XmlElement document() throws XmlFormatException {
            while (at < text.length()) {
                int lt = text.indexOf('<', at);
                if (lt < 0) {
                    checkText(at, text.length(), open.isEmpty());
                    break;
                }
                checkText(at, lt, open.isEmpty());
                at = lt;
                markup();
            }
            if (!open.isEmpty()) {
                throw error("<" + open.get(open.size() - 1).tag + "> is never closed");
            }
            if (root == null) {
                throw error("no root element");
            }
            return root;
        }

        /**
         * Reads the markup at {@code at}: a method of its own, not the loop's body, so that the JIT
         * compiles it after a few hundred elements; a long loop body runs interpreted until the
         * loop has turned tens of thousands of times (a large file's whole first half).
         */
        private void markup() throws XmlFormatException {
            if (text.startsWith("<!--", at)) {
                skipPast("-->", "a comment");
            } else if (text.startsWith("<?", at)) {
                skipPast("?>", "a processing instruction");
            } else if (text.startsWith("<![CDATA[", at)) {
                if (open.isEmpty()) {
                    throw error("a CDATA section outside the root element");
                }
                skipPast("]]>", "a CDATA section");
            } else if (text.startsWith("<!DOCTYPE", at) || text.startsWith("<!", at)) {
                throw error("a DOCTYPE (or other declaration) is not accepted: no DTD, no entities");
            } else if (text.startsWith("</", at)) {
                at += 2;
                String name = name();
                space();
                expect('>');
                if (open.isEmpty() || !open.get(open.size() - 1).tag.equals(name)) {
                    throw error("</" + name + "> closes " + (open.isEmpty() ? "nothing"
                            : "<" + open.get(open.size() - 1).tag + ">"));
                }
                open.remove(open.size() - 1);
            } else {
                at++;
                XmlElement element = startTag();
                if (open.isEmpty()) {
                    if (root != null) {
                        throw error("a second root element <" + element.tag + ">");
                    }
                    root = element;
                } else {
                    open.get(open.size() - 1).children.add(element);
                }
                if (text.startsWith("/>", at)) {
                    at += 2;
                } else {
                    expect('>');
                    open.add(element);
                }
            }
        }

        private XmlElement startTag() throws XmlFormatException {
            String name = name();
            String[] attributes = NONE;
            int count = 0;
            while (true) {
                boolean spaced = space();
                if (at >= text.length() || text.charAt(at) == '>' || text.charAt(at) == '/') {
                    return new XmlElement(name, count == attributes.length ? attributes
                            : java.util.Arrays.copyOf(attributes, count));
                }
                if (!spaced) {
                    throw error("white space is needed before an attribute");
                }
                String attribute = name();
                space();
                expect('=');
                space();
                String value = quoted();
                for (int i = 0; i < count; i += 2) {
                    if (attributes[i].equals(attribute)) {
                        throw error("attribute " + attribute + " appears twice in <" + name + ">");
                    }
                }
                if (count == attributes.length) {
                    attributes = java.util.Arrays.copyOf(attributes, Math.max(8, 2 * count));
                }
                attributes[count++] = attribute;
                attributes[count++] = value;
            }
        }

        private String quoted() throws XmlFormatException {
            if (at >= text.length() || text.charAt(at) != '"' && text.charAt(at) != '\'') {
                throw error("an attribute value must be quoted");
            }
            char quote = text.charAt(at++);
            int close = text.indexOf(quote, at);
            if (close < 0) {
                throw error("an attribute value is never closed");
            }
            String raw = text.substring(at, close);
            if (raw.indexOf('<') >= 0) {
                throw error("'<' in an attribute value");
            }
            at = close + 1;
            return raw.indexOf('&') < 0 ? raw : references(raw);
        }

        /** Replaces the predefined entities and character references; refuses any other entity. */
        private String references(String raw) throws XmlFormatException {
            StringBuilder out = new StringBuilder(raw.length());
            int i = 0;
            while (i < raw.length()) {
                char c = raw.charAt(i);
                if (c != '&') {
                    out.append(c);
                    i++;
                    continue;
                }
                int semicolon = raw.indexOf(';', i);
                if (semicolon < 0) {
                    throw error("'&' without ';' in an attribute value");
                }
                String entity = raw.substring(i + 1, semicolon);
                switch (entity) {
                    case "lt" -> out.append('<');
                    case "gt" -> out.append('>');
                    case "amp" -> out.append('&');
                    case "quot" -> out.append('"');
                    case "apos" -> out.append('\'');
                    default -> {
                        if (!entity.startsWith("#")) {
                            throw error("the entity reference &" + entity + "; is not accepted: no DTD, no entities");
                        }
                        try {
                            int code = entity.startsWith("#x") ? Integer.parseInt(entity.substring(2), 16)
                                    : Integer.parseInt(entity.substring(1));
                            out.appendCodePoint(code);
                        } catch (IllegalArgumentException e) {
                            throw error("a bad character reference &" + entity + ";");
                        }
                    }
                }
                i = semicolon + 1;
            }
            return out.toString();
        }

        private String name() throws XmlFormatException {
            int start = at;
            while (at < text.length()) {
                char c = text.charAt(at);
                if (c >= 'a' && c <= 'z' || c >= 'A' && c <= 'Z' || c >= '0' && c <= '9' || c == '_' || c == ':'
                        || c == '-' || c == '.' || c > 0x7F) {
                    at++;
                } else {
                    break;
                }
            }
            if (at == start || Character.isDigit(text.charAt(start)) || text.charAt(start) == '-'
                    || text.charAt(start) == '.') {
                throw error("a name is expected");
            }
            return text.substring(start, at);
        }

        private boolean space() {
            int start = at;
            while (at < text.length() && isSpace(text.charAt(at))) {
                at++;
            }
            return at > start;
        }

        private static boolean isSpace(char c) {
            return c == ' ' || c == '\t' || c == '\n' || c == '\r';
        }

        private void expect(char c) throws XmlFormatException {
            if (at >= text.length() || text.charAt(at) != c) {
                throw error("'" + c + "' is expected");
            }
            at++;
        }

        private void skipPast(String end, String what) throws XmlFormatException {
            int close = text.indexOf(end, at + 2);
            if (close < 0) {
                throw error(what + " is never closed");
            }
            at = close + end.length();
        }

        /**
         * Text between tags is skipped; outside the root only white space may stand, and inside no bare entity but the
         * predefined.
         */
        private void checkText(int from, int to, boolean outside) throws XmlFormatException {
            for (int i = from; i < to; i++) {
                char c = text.charAt(i);
                if (outside && !isSpace(c) && c != '\uFEFF') {
                    at = i;
                    throw error("text outside the root element");
                }
                if (c == '&') {
                    int semicolon = text.indexOf(';', i);
                    at = i;
                    if (semicolon < 0 || semicolon > to) {
                        throw error("'&' without ';'");
                    }
                    references(text.substring(i, semicolon + 1));
                    i = semicolon;
                }
            }
            at = to;
        }

        private XmlFormatException error(String problem) {
            int line = 1;
            int column = 1;
            for (int i = 0; i < Math.min(at, text.length()); i++) {
                if (text.charAt(i) == '\n') {
                    line++;
                    column = 1;
                } else {
                    column++;
                }
            }
            return new XmlFormatException("line " + line + ", column " + column + ": " + problem);
        }
    }
}
