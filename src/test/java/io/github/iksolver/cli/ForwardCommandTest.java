package io.github.iksolver.cli;

import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.Locale;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** {@code fk}: each tip's pose for joint values, against poses worked out by hand and against {@code solve}. */
class ForwardCommandTest {
    private static final String UR5 = Robots.urdf("ur5").toString();

    /** Runs {@code fk}; returns {status, standard output, standard error}. */
    private static String[] fk(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int status = ForwardCommand.run(args, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
        return new String[] {Integer.toString(status), out.toString(StandardCharsets.UTF_8),
                err.toString(StandardCharsets.UTF_8)};
    }

    /** The numbers after {@code name=} in a text line, in order. */
    private static double[] numbers(String line, String... names) {
        double[] values = new double[names.length];
        for (int i = 0; i < names.length; i++) {
            int at = line.indexOf(" " + names[i] + "=") + names[i].length() + 2;
            int end = line.indexOf(' ', at);
            values[i] = Double.parseDouble(line.substring(at, end < 0 ? line.length() : end).trim());
        }
        return values;
    }

    @Test
    void theUr5sToolIsWhereItsDimensionsPutIt() {
        // At zero the UR5 lies along +x: offsets 0.13585 − 0.1197 + 0.093 + 0.0823 = 0.19145 across,
        // upper arm 0.425 + forearm 0.39225 = 0.81725 along, 0.089159 − 0.09465 = −0.005491 up.
        String[] zero = fk("--urdf", UR5, "--base", "base_link", "--tip", "ee_link", "--joints", "0,0,0,0,0,0");
        assertEquals("0", zero[0], zero[2]);
        double[] p = numbers(zero[1].trim(), "x", "y", "z");
        assertEquals(0.81725, p[0], 1e-12);
        assertEquals(0.19145, p[1], 1e-12);
        assertEquals(-0.005491, p[2], 1e-12);
        // The pan turned a quarter: the same point turned about z.
        String[] turned = fk("--urdf", UR5, "--base", "base_link", "--tip", "ee_link", "--joints",
                Math.PI / 2 + ",0,0,0,0,0");
        double[] q = numbers(turned[1].trim(), "x", "y", "z", "qw", "qx", "qy", "qz");
        assertEquals(-0.19145, q[0], 1e-12);
        assertEquals(0.81725, q[1], 1e-12);
        assertEquals(1, q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6], 1e-12, "a unit quaternion");
    }

    @Test
    void onAFloatingBaseTheFirstSixValuesPlaceAndTurnTheWholeArm() {
        // The base at (1, 2, 3), turned a quarter about z (its rotation vector (0, 0, π/2)): the tool
        // at zero turned so, then moved there.
        String[] moved = fk("--urdf", UR5, "--floating", "--base", "base_link", "--tip", "ee_link", "--joints",
                "1,2,3,0,0," + Math.PI / 2 + ",0,0,0,0,0,0");
        assertEquals("0", moved[0], moved[2]);
        double[] p = numbers(moved[1].trim(), "x", "y", "z");
        assertEquals(1 - 0.19145, p[0], 1e-12);
        assertEquals(2 + 0.81725, p[1], 1e-12);
        assertEquals(3 - 0.005491, p[2], 1e-12);
        String[] twice = fk("--urdf", UR5, "--floating", "--floating", "--base", "base_link", "--tip", "ee_link",
                "--joints", "0,0,0,0,0,0,0,0,0,0,0,0");
        assertEquals("2", twice[0]);
        assertTrue(twice[2].contains("--floating"), twice[2]);
        String[] six = fk("--urdf", UR5, "--floating", "--base", "base_link", "--tip", "ee_link", "--joints",
                "0,0,0,0,0,0");
        assertEquals("2", six[0], "a floating UR5 has twelve values: " + six[2]);
    }

    @Test
    void everyTipNamedGetsALineInItsOrderAndJsonToo() {
        String[] json = fk("--urdf", UR5, "--base", "base_link", "--tip", "ee_link", "--tip", "forearm_link",
                "--joints", "0.1,0.2,0.3,0.4,0.5,0.6", "--json");
        assertEquals("0", json[0], json[2]);
        String[] lines = json[1].trim().split("\n");
        assertEquals(2, lines.length);
        assertTrue(lines[0].startsWith("{\"tip\":\"ee_link\",\"position\":["), lines[0]);
        assertTrue(lines[1].startsWith("{\"tip\":\"forearm_link\",\"position\":["), lines[1]);
        assertTrue(lines[1].contains("],\"orientation\":["), lines[1]);
    }

    @Test
    void solvingThePoseFkPrintsGivesBackThatPose() {
        String joints = "0.3,-1.1,1.4,-0.6,1.2,0.2";
        double[] pose = numbers(fk("--urdf", UR5, "--base", "base_link", "--tip", "ee_link", "--joints", joints)[1]
                .trim(), "x", "y", "z", "qw", "qx", "qy", "qz");
        String goal = String.format(Locale.ROOT, "%s,%s,%s,%s,%s,%s,%s", pose[0], pose[1], pose[2], pose[3], pose[4],
                pose[5], pose[6]);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        int status = SolveCommand.run(new String[] {"--urdf", UR5, "--base", "base_link", "--tip", "ee_link", "--pose",
            goal, "--tolerance", "1e-11,1e-10"}, new ByteArrayInputStream(new byte[0]),
                new PrintStream(out, true, StandardCharsets.UTF_8), System.err);
        assertEquals(0, status);
        String answer = out.toString(StandardCharsets.UTF_8).trim();
        double[] solved = numbers(answer, "shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
                "wrist_2_joint", "wrist_3_joint");
        StringBuilder values = new StringBuilder();
        for (double value : solved) {
            values.append(values.length() == 0 ? "" : ",").append(value);
        }
        double[] back = numbers(fk("--urdf", UR5, "--base", "base_link", "--tip", "ee_link", "--joints",
                values.toString())[1].trim(), "x", "y", "z");
        for (int c = 0; c < 3; c++) {
            assertEquals(pose[c], back[c], 1e-10, "coordinate " + c);
        }
    }

    @Test
    void aCommandLineThatCannotBeRunIsOneLineAndAHint() {
        String[][] refused = {
            {"--urdf", UR5, "--base", "base_link", "--tip", "ee_link", "--joints", "1,2"},
            {"--urdf", UR5, "--base", "base_link", "--tip", "ee_link", "--tip", "ee_link", "--joints", "0,0,0,0,0,0"},
            {"--urdf", UR5, "--base", "base_link", "--tip", "ee_link"},
            {"--urdf", UR5, "--base", "base_link", "--tip", "ee_link", "--joints", "0,0,0,0,0,x"},
            {"--urdf", UR5, "--base", "base_link", "--tip", "nowhere", "--joints", "0,0,0,0,0,0"},
            {"--frobnicate"},
        };
        String[] named = {"--joints takes 6", "--tip ee_link is given twice", "--joints v1,... are all needed",
            "--joints takes numbers", "nowhere", "unknown option --frobnicate"};
        for (int i = 0; i < refused.length; i++) {
            String[] result = fk(refused[i]);
            assertEquals("2", result[0], String.join(" ", refused[i]));
            String[] lines = result[2].split("\n");
            assertEquals(2, lines.length, result[2]);
            assertTrue(lines[0].startsWith("iksolver fk: ") && lines[0].contains(named[i]), lines[0]);
            assertEquals(ForwardCommand.HINT, lines[1].trim());
        }
    }
}
