package io.github.iksolver.demo;

import io.github.iksolver.math.Point3Df;
import org.junit.jupiter.api.Test;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class MainTest {
    @Test
    void theDemoSolvesTheDefaultTargetAndSaysSo() {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        Main.run(new Point3Df(3, 0, -4), new PrintStream(bytes, true, StandardCharsets.UTF_8));
        String text = bytes.toString(StandardCharsets.UTF_8);
        assertTrue(text.contains("reached the target"), text);
        assertTrue(text.contains("converged"), text);
        assertTrue(text.contains("end effector (3.0000, 0.0000, -4.0000)"), text);
    }

    @Test
    void theManualsOwnTargetIsOutOfThePlaneAndTheDemoSaysSo() {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        Main.run(new Point3Df(3, 4, 5), new PrintStream(bytes, true, StandardCharsets.UTF_8));
        String text = bytes.toString(StandardCharsets.UTF_8);
        assertTrue(text.contains("closest pose found"), text);
    }

    @Test
    void targetArguments() {
        assertEquals(new Point3Df(1, -2.5f, 3), Main.parseTarget(new String[] {"--target", "1, -2.5,3"}));
        assertThrows(IllegalArgumentException.class, () -> Main.parseTarget(new String[] {"--target", "1,2"}));
        assertThrows(IllegalArgumentException.class, () -> Main.parseTarget(new String[] {"--target", "a,b,c"}));
        assertThrows(IllegalArgumentException.class, () -> Main.parseTarget(new String[] {"--frobnicate"}));
    }
}
