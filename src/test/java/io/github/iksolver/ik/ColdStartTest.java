package io.github.iksolver.ik;

import io.github.iksolver.testing.FirstSolve;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import java.util.concurrent.TimeUnit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * A solve's answer does not depend on the JIT: the first solve of a reachable pose on each
 * shipped robot, in a fresh JVM (interpreted code, then C1, then C2), is bit-identical to the same
 * solve made here after thousands of warm-up solves. The default bound is work, not time.
 */
class ColdStartTest {
    @Test
    void theFirstSolveInAFreshJvmSucceedsAndEqualsTheWarmOneToTheBit() throws Exception {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process process = new ProcessBuilder(java, "-cp", System.getProperty("java.class.path"),
                FirstSolve.class.getName()).redirectErrorStream(true).start();
        assertTrue(process.waitFor(120, TimeUnit.SECONDS), "the fresh JVM finished");
        List<String> cold = Arrays.asList(new String(process.getInputStream().readAllBytes(),
                StandardCharsets.UTF_8).trim().split("\\R"));
        assertEquals(0, process.exitValue(), String.join("\n", cold));

        // Warm the JIT with many solves of other targets first.
        IkSolver warmUp = Robots.panda().newSolver();
        Random random = new Random(5);
        double[] out = new double[7];
        for (int i = 0; i < 3000; i++) {
            double[] values = Robots.randomValues(random, warmUp);
            warmUp.solve(Robots.zerosWithinLimits(warmUp), Goal.pose(warmUp.getEndEffectorPos(values),
                    warmUp.getEndEffectorOrientation(values)), out);
        }
        List<String> warm = FirstSolve.answers();
        assertEquals(6, cold.size(), String.join("\n", cold));
        for (int robot = 0; robot < warm.size(); robot++) {
            assertTrue(cold.get(robot).startsWith("SOLVED "), "robot " + robot + " cold: " + cold.get(robot));
            assertEquals(warm.get(robot), cold.get(robot), "robot " + robot + ": cold and warm, bit for bit");
        }
    }
}
