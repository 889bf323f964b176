package io.github.iksolver.ik;

import io.github.iksolver.testing.ChildJvm;
import io.github.iksolver.testing.FirstSolve;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import java.util.Arrays;
import java.util.List;
import java.util.Random;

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
        ChildJvm.Result fresh = ChildJvm.run(ChildJvm.onClassPath(List.of(), FirstSolve.class.getName()));
        List<String> cold = Arrays.asList(fresh.output().trim().split("\\R"));
        assertEquals(0, fresh.status(), fresh.output());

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
