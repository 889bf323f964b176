package io.github.iksolver.engine.urdf;

import io.github.iksolver.engine.xml.XmlFormatException;
import io.github.iksolver.engine.xml.XmlTree;

import java.util.ArrayList;
import java.util.List;

/**
 * A robot description's XML as objects: tag, attributes, child elements (text is skipped), made
 * from the engine's {@link XmlTree} (its bytes read once by our own reader: no DTD, no entities,
 * nothing fetched). The URDF reader walks these; the JDK's XML parsers are slow to start in a
 * fresh JVM, which was most of what a user waited for a robot to load.
 */
public final class XmlElement {
    private static final String[] NONE = new String[0];

    private final String tag;
    /**
     * Names and values side by side ({@code name, value, name, value, …}): an element has a few,
     * and a map for each of a large file's hundred thousand elements cost more than reading them.
     */
    private final String[] attributes;
    private final List<XmlElement> children;

    private XmlElement(String tag, String[] attributes, int childCount) {
        this.tag = tag;
        this.attributes = attributes;
        this.children = new ArrayList<>(childCount);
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
     *     encoding the reader does not decode
     */
    static XmlElement parse(byte[] bytes) throws XmlFormatException {
        XmlTree tree = XmlTree.parse(bytes, bytes.length);
        int count = tree.elementCount();
        XmlElement[] elements = new XmlElement[count];
        // Elements are numbered in document order, so that a parent always comes before its children.
        for (int e = 0; e < count; e++) {
            int attributeCount = tree.attributeCount(e);
            String[] attributes = attributeCount == 0 ? NONE : new String[2 * attributeCount];
            for (int a = 0; a < attributeCount; a++) {
                attributes[2 * a] = tree.attributeName(e, a);
                attributes[2 * a + 1] = tree.attributeValue(e, a);
            }
            int childCount = 0;
            for (int child = tree.firstChild(e); child != XmlTree.NONE; child = tree.nextSibling(child)) {
                childCount++;
            }
            elements[e] = new XmlElement(tree.name(e), attributes, childCount);
            if (tree.parent(e) != XmlTree.NONE) {
                elements[tree.parent(e)].children.add(elements[e]);
            }
        }
        return elements[tree.root()];
    }
}
