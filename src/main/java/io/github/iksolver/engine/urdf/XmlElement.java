package io.github.iksolver.engine.urdf;

import io.github.iksolver.engine.xml.XmlFormatException;
import io.github.iksolver.engine.xml.XmlTree;

import java.util.ArrayList;
import java.util.List;

/**
 * A robot description's XML element as the URDF reader walks it: tag, attributes, child elements
 * (text is skipped), a view of one element of the engine's {@link XmlTree} (its bytes read once by
 * our own reader: no DTD, no entities, nothing fetched). Nothing is made until it is asked for:
 * an attribute's text when it is read, a child's view when it is reached, so that the links,
 * visuals and collisions of a robot loaded for its kinematics cost the reader nothing but their
 * place in the tree. The JDK's XML parsers are slow to start in a fresh JVM, which was most of
 * what a user waited for a robot to load.
 */
public final class XmlElement {
    private final XmlTree tree;
    private final int element;

    private XmlElement(XmlTree tree, int element) {
        this.tree = tree;
        this.element = element;
    }

    public String tag() {
        return tree.name(element);
    }

    /** @return the attribute's value, or "" if there is none */
    public String attribute(String name) {
        return tree.attribute(element, name);
    }

    /**
     * {@link XmlTree#attributeNumbers}: the attribute's numbers read from its bytes; 0 without it,
     * -1 if it is not {@code into.length} finite numbers.
     */
    public int numbers(String name, double[] into) {
        return tree.attributeNumbers(element, name, into);
    }

    /**
     * @return the child elements, in order: views made afresh at each call (nothing is cached, so that an element is
     *     as safe to share between threads as the tree it views, which nothing changes after it is read)
     */
    public List<XmlElement> children() {
        List<XmlElement> made = new ArrayList<>();
        for (int child = tree.firstChild(element); child != XmlTree.NONE; child = tree.nextSibling(child)) {
            made.add(new XmlElement(tree, child));
        }
        return made;
    }

    /** @return the first child element with this tag, or null */
    public XmlElement child(String childTag) {
        int child = tree.child(element, childTag);
        return child == XmlTree.NONE ? null : new XmlElement(tree, child);
    }

    /**
     * Reads a document's root element.
     *
     * @throws XmlFormatException if the bytes are not well-formed XML, declare a DTD, or are in an
     *     encoding the reader does not decode
     */
    static XmlElement parse(byte[] bytes) throws XmlFormatException {
        XmlTree tree = XmlTree.parse(bytes, bytes.length);
        return new XmlElement(tree, tree.root());
    }
}
