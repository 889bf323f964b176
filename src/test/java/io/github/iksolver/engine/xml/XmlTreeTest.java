package io.github.iksolver.engine.xml;

import org.junit.jupiter.api.Test;

import java.nio.charset.StandardCharsets;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The flat XML tree: elements in document order with their links, attributes, content ranges
 * and lines, checked on documents whose answers are counted by hand. (What is refused is
 * {@code XmlElementTest}'s, which reads through this tree.)
 */
class XmlTreeTest {
    private static XmlTree parse(String text) throws XmlFormatException {
        byte[] bytes = text.getBytes(StandardCharsets.UTF_8);
        return XmlTree.parse(bytes, bytes.length);
    }

    @Test
    void elementsAreNumberedInDocumentOrderWithTheirParentsChildrenAndSiblings() throws Exception {
        XmlTree tree = parse("<a>\n <b x='1'/>\n <c><d/><!-- skipped --><e/></c>\n</a>");
        assertEquals(5, tree.elementCount());
        assertEquals("a", tree.name(0));
        assertEquals(1, tree.firstChild(0));
        assertEquals(2, tree.nextSibling(1));
        assertEquals(XmlTree.NONE, tree.nextSibling(2));
        assertEquals(3, tree.firstChild(2));
        assertEquals(4, tree.nextSibling(3));
        assertEquals(2, tree.parent(4));
        assertEquals(XmlTree.NONE, tree.parent(0));
        assertEquals(2, tree.child(0, "c"));
        assertEquals(XmlTree.NONE, tree.child(0, "z"), "a name the document never uses");
        assertTrue(tree.is(4, "e"));
        assertFalse(tree.is(4, "d"));
        assertEquals(3, tree.line(2));
        assertEquals(4, tree.lineAt(tree.contentEnd(0)));
    }

    @Test
    void attributesAndTextAreDecodedOnlyWhenAsked() throws Exception {
        XmlTree tree = parse("<r a=\"x &amp; y\" b='&#x41;&#66;'>\n  12 &lt; 13 <![CDATA[<raw>]]><!-- no -->\n</r>");
        assertEquals("x & y", tree.attribute(0, "a"));
        assertEquals("AB", tree.attribute(0, "b"));
        assertEquals("", tree.attribute(0, "c"));
        assertTrue(tree.hasAttribute(0, "b"));
        assertEquals(2, tree.attributeCount(0));
        assertEquals("b", tree.attributeName(0, 1));
        assertEquals("12 < 13 <raw>", tree.text(0));
        String content = new String(tree.bytes(), tree.contentStart(0), tree.contentEnd(0) - tree.contentStart(0),
                StandardCharsets.UTF_8);
        assertTrue(content.startsWith("\n  12 &lt; 13") && content.endsWith("-->\n"), content);
    }

    @Test
    void anAttributesNumbersAreReadFromItsBytesOrLeftToItsText() throws Exception {
        XmlTree tree = parse("<r a=' 0.1 -2\t3e-1\n' blank='  ' two='1 2' word='1 x 3' four='1 2 3 4' comma='1,2,3'"
                + " reference='1 &#x32; 3' nan='NaN 1 2' huge='1e400 0 0' utf='1 2 \u00b3'/>");
        double[] three = new double[3];
        assertEquals(3, tree.attributeNumbers(0, "a", three));
        assertEquals(Double.parseDouble("0.1"), three[0]);
        assertEquals(-2.0, three[1]);
        assertEquals(Double.parseDouble("3e-1"), three[2]);
        assertEquals(0, tree.attributeNumbers(0, "missing", three), "no attribute");
        assertEquals(0, tree.attributeNumbers(0, "blank", three), "white space only, as the text trimmed is empty");
        for (String name : new String[] {"two", "word", "four", "comma", "reference", "nan", "huge", "utf"}) {
            assertEquals(-1, tree.attributeNumbers(0, name, three), name + ": the text decides");
        }
        assertEquals(2, tree.attributeNumbers(0, "two", new double[2]));
    }

    @Test
    void anEmptyElementHasAnEmptyContentRange() throws Exception {
        XmlTree tree = parse("<a><b/></a>");
        assertEquals(tree.contentStart(1), tree.contentEnd(1));
        assertEquals("", tree.text(1));
    }

    @Test
    void aByteOrderMarkOrADeclaredEncodingIsRead() throws Exception {
        byte[] utf16 = "\uFEFF<r n=\"\u00e9\"/>".getBytes(StandardCharsets.UTF_16BE);
        assertEquals("\u00e9", XmlTree.parse(utf16, utf16.length).attribute(0, "n"));
        byte[] latin = "<?xml version='1.0' encoding='latin1'?><r n=\"\u00e9\"/>".getBytes(StandardCharsets.ISO_8859_1);
        assertEquals("\u00e9", XmlTree.parse(latin, latin.length).attribute(0, "n"));
        byte[] bom = "\uFEFF<r/>".getBytes(StandardCharsets.UTF_8);
        assertEquals("r", XmlTree.parse(bom, bom.length).name(0));
    }

    @Test
    void onlyTheGivenLengthIsRead() throws Exception {
        byte[] bytes = "<a/>garbage after the length".getBytes(StandardCharsets.UTF_8);
        assertEquals(1, XmlTree.parse(bytes, 4).elementCount());
        assertThrows(XmlFormatException.class, () -> XmlTree.parse(bytes, bytes.length));
    }

    @Test
    void anErrorSaysItsLineAndColumn() {
        XmlFormatException e = assertThrows(XmlFormatException.class, () -> parse("<a>\n  <b x='1' x='2'/>\n</a>"));
        assertEquals(2, e.line());
        assertTrue(e.getMessage().startsWith("line 2, column ") && e.getMessage().contains("appears twice"),
                e.getMessage());
    }
}
