package io.github.iksolver.viewer.app;

import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Anti-aliasing follows settled frame times, with a gap between off and on that keeps it from flickering. */
class AntiAliasingSwitchTest {
    /** Feeds {@code frames} frames of {@code millis} each; returns whether anti-aliasing is on after them. */
    private static boolean run(AntiAliasingSwitch rule, boolean on, double millis, int frames) {
        boolean now = on;
        for (int f = 0; f < frames; f++) {
            now = rule.next(millis, now);
        }
        return now;
    }

    @Test
    void slowFirstFramesOfAFreshJvmDoNotTurnItOff() {
        AntiAliasingSwitch rule = new AntiAliasingSwitch();
        boolean on = run(rule, true, 80, AntiAliasingSwitch.SETTLING_FRAMES);
        assertTrue(on, "the JIT's first frames are not counted");
        assertTrue(run(rule, on, 4, 200), "a light robot drawing in 4 ms a frame stays anti-aliased");
    }

    @Test
    void aHeavyRobotDropsItAndGetsItBackWhenFramesAreCheapAgain() {
        AntiAliasingSwitch rule = new AntiAliasingSwitch();
        boolean on = run(rule, true, 4, AntiAliasingSwitch.SETTLING_FRAMES);
        on = run(rule, on, 14, 40);
        assertFalse(on, "settled frames of 14 ms turn it off");
        // Without it the same robot draws in 8 ms: between the two bounds, so it stays off, no flicker.
        for (int f = 0; f < 300; f++) {
            on = rule.next(8, on);
            assertFalse(on, "frame " + f);
        }
        on = run(rule, on, 3, AntiAliasingSwitch.SETTLING_FRAMES + 20);
        assertTrue(on, "frames of 3 ms without it turn it on again");
        assertEquals(3, rule.meanMillis(), 1e-9, "the mean since the switch is of the frames after it alone");
    }

    @Test
    void oneSlowFrameAmongFastOnesIsNotEnough() {
        AntiAliasingSwitch rule = new AntiAliasingSwitch();
        boolean on = run(rule, true, 4, AntiAliasingSwitch.SETTLING_FRAMES + 10);
        on = rule.next(30, on);
        assertTrue(on, "a single 30 ms frame moves the mean to 9.2 ms, under the bound");
        assertTrue(run(rule, on, 4, 50));
    }
}
