package io.github.iksolver.engine.urdf;

import io.github.iksolver.engine.xml.XmlFormatException;
import org.junit.jupiter.api.Test;

import java.nio.charset.StandardCharsets;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Our small XML reader: what robot descriptions use is read, anything not well-formed is refused with its place. */
class XmlElementTest {
    private static XmlElement parse(String text) throws XmlFormatException {
        return XmlElement.parse(text.getBytes(StandardCharsets.UTF_8));
    }

    @Test
    void readsElementsAttributesAndSkipsWhatDoesNotMatter() throws Exception {
        XmlElement robot = parse(
                "<?xml version='1.0' encoding='UTF-8'?>\n<!-- a robot -->\n<robot name=\"r &amp; &lt;2&gt; "
                        + "&#65;&#x42;\">"
                + "<link name='a'><visual><![CDATA[ <not> parsed ]]>text &quot;here&quot;</visual></link>"
                + "<?pi ignored?><joint name=\"j\" type=\"fixed\"/>\n</robot>\n");
        assertEquals("robot", robot.tag());
        assertEquals("r & <2> AB", robot.attribute("name"));
        assertEquals(2, robot.children().size());
        assertEquals("a", robot.child("link").attribute("name"));
        assertEquals("visual", robot.child("link").children().get(0).tag());
        assertEquals("fixed", robot.child("joint").attribute("type"));
        assertEquals("", robot.child("joint").attribute("missing"));
        assertNull(robot.child("nothing"));
        byte[] latin = "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?><r n=\"\u00e9\"/>".getBytes(
                StandardCharsets.ISO_8859_1);
        assertEquals("\u00e9", XmlElement.parse(latin).attribute("n"));
        byte[] utf16 = "\uFEFF<r n=\"x\"/>".getBytes(StandardCharsets.UTF_16LE);
        assertEquals("x", XmlElement.parse(utf16).attribute("n"));
    }

    @Test
    void refusesWhatIsNotWellFormedNamingTheLine() {
        String[] bad = {"<a><b></a>", "<a>", "<a/><b/>", "text<a/>", "<a x=1/>", "<a x='1' x='2'/>", "<a x='1'y='2'/>",
            "<a x='&bogus;'/>", "<a>&bogus;</a>", "<a x='1/>", "<a><!-- never closed</a>", "", "<1a/>", "</a>",
            "<!DOCTYPE a><a/>", "<a x='<'/>", "<?xml version='1.0' encoding='EBCDIC'?><a/>"};
        for (String text : bad) {
            XmlFormatException e = assertThrows(XmlFormatException.class, () -> parse(text),
                    text);
            assertTrue(e.getMessage().startsWith("line "), e.getMessage());
        }
        XmlFormatException e = assertThrows(XmlFormatException.class,
                () -> parse("<a>\n  <b>\n</a>"));
        assertTrue(e.getMessage().startsWith("line 3"), e.getMessage());
    }
}
