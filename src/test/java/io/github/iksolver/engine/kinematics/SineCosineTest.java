package io.github.iksolver.engine.kinematics;

import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;

class SineCosineTest {
    private static void assertMatchesMath(SineCosine trig, double angle) {
        trig.compute(angle);
        assertEquals(Math.sin(angle), trig.sine(), 2 * Math.ulp(1.0), "sin " + angle);
        assertEquals(Math.cos(angle), trig.cosine(), 2 * Math.ulp(1.0), "cos " + angle);
    }

    @Test
    void matchesMathWithinTwoUlpsOfOne() {
        SineCosine trig = new SineCosine();
        Random random = new Random(17);
        for (int i = 0; i < 200_000; i++) {
            assertMatchesMath(trig, (random.nextDouble() * 2 - 1) * 8 * Math.PI);
        }
        for (int i = 0; i < 20_000; i++) {
            assertMatchesMath(trig, (random.nextDouble() * 2 - 1) * SineCosine.REDUCTION_LIMIT);
        }
        for (int k = -16; k <= 16; k++) {
            assertMatchesMath(trig, k * Math.PI / 4);
            assertMatchesMath(trig, Math.nextUp(k * Math.PI / 4));
        }
        assertMatchesMath(trig, 0);
        assertMatchesMath(trig, 1e-300);
        assertMatchesMath(trig, 3e6);
        assertMatchesMath(trig, -1e300);
    }
}
