package io.github.iksolver.engine.kinematics;

import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;

class ArctangentTest {
    @Test
    void agreesWithTheJdkWithinTwoUlpsOverEveryQuadrantAndScale() {
        Random random = new Random(7);
        for (int i = 0; i < 1_000_000; i++) {
            double scale = Math.pow(10, -200 + 400 * random.nextDouble());
            double y = scale * (2 * random.nextDouble() - 1);
            double x = scale * (2 * random.nextDouble() - 1) * Math.pow(10, -3 + 6 * random.nextDouble());
            double expected = Math.atan2(y, x);
            assertEquals(expected, Arctangent.atan2(y, x), 2 * Math.ulp(expected) + Double.MIN_NORMAL,
                    () -> "atan2(" + y + ", " + x + ")");
        }
    }

    @Test
    void theTableBoundariesAndTheAxesAreExact() {
        for (int k = 0; k <= 32; k++) {
            double r = k / 32.0;
            assertEquals(Math.atan(r), Arctangent.atan2(r, 1), 2 * Math.ulp(Math.atan(r)) + Double.MIN_VALUE, "r = "
                    + r);
            assertEquals(Math.atan2(1, r), Arctangent.atan2(1, r), 2 * Math.ulp(Math.PI / 2), "1 / r, r = " + r);
        }
        assertEquals(Math.PI, Arctangent.atan2(0.0, -1));
        assertEquals(-Math.PI, Arctangent.atan2(-0.0, -1));
        assertEquals(Math.PI / 2, Arctangent.atan2(3, 0));
        assertEquals(-Math.PI / 2, Arctangent.atan2(-3, 0));
        assertEquals(0.0, Arctangent.atan2(0.0, 5));
        assertEquals(Math.PI / 4, Arctangent.atan2(2, 2), Math.ulp(Math.PI / 4));
        assertEquals(3 * Math.PI / 4, Arctangent.atan2(2, -2), Math.ulp(3 * Math.PI / 4));
    }

    @Test
    void theRareCasesFollowTheJdk() {
        double[] special = {Double.NaN, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, 0.0, -0.0, 1, -1};
        for (double y : special) {
            for (double x : special) {
                assertEquals(Math.atan2(y, x), Arctangent.atan2(y, x), 0, "atan2(" + y + ", " + x + ")");
            }
        }
    }
}
