package io.github.iksolver.engine.solve;

import io.github.iksolver.engine.goals.GoalErrors;
import io.github.iksolver.engine.goals.GoalLayout;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.step.OutOfReachGoals;

/**
 * A prioritised search with a goal clearly out of reach ({@link OutOfReachGoals#floor}): its
 * total error is that goal's, metres long, so a window judged by the total never shows the
 * progress of the levels above it, and every window ended in a restart (a hand of priority 0 left
 * unmet beside a far one of priority 1 on the same torso, after the whole work bound). Here a
 * window is judged by the first level not yet met, and the search ends once descents come to rest
 * with every level above the far goal's met and the same level errors again, or such rests in a
 * row do no better ({@link RepeatedRests}, which counts the rests this says count; one short of a
 * goal that can be met searches on). Two kinds of rest count: with the far goal in the last level,
 * its best below the levels it must not disturb; with it in the first level above others, its
 * rest taken to that level's own optimum by Newton's method first ({@link #topGoals}), since that
 * best is often a stretched, singular pose the steps approach only linearly, and the levels below
 * live in what it leaves free. A far goal of a level between others is searched for until the
 * work bound. Allocation-free once grown; confined to its solver's thread.
 */
final class FarGoalLevels {
    /** Per level: whether it holds a goal clearly out of reach. */
    private boolean[] far = new boolean[1];
    /** The goals of the first level. */
    private final GoalSet topGoals = new GoalSet();
    private int levels;
    private int windowLevel;
    private double windowError;

    /** Looks at a prioritised solve's goals as evaluated; returns whether one lies clearly out of reach. */
    boolean begin(KinematicTree chain, GoalErrors evaluated) {
        GoalLayout layout = evaluated.layout;
        levels = layout.levels;
        if (far.length < levels) {
            far = new boolean[levels];
        }
        java.util.Arrays.fill(far, 0, levels, false);
        boolean any = false;
        topGoals.clear();
        for (int k = 0; k < layout.count; k++) {
            if (OutOfReachGoals.floor(chain, layout.target(k)) > 0) {
                far[layout.level[k]] = true;
                any = true;
            }
            if (layout.level[k] == 0) {
                topGoals.add(layout.target(k));
            }
        }
        return any;
    }

    /** The first level not yet met in {@code levelErrors} (a met level's error is 0), {@code levels} for none. */
    private int firstUnmet(double[] levelErrors) {
        int l = 0;
        while (l < levels && levelErrors[l] == 0) {
            l++;
        }
        return l;
    }

    /**
     * Whether {@code levelErrors} have every level met but the last, which holds a far goal, or
     * the first level (then {@code firstPolished}: taken to its own optimum, {@link #topGoals})
     * holds one: a rest that counts toward the end.
     */
    boolean atFarLevel(double[] levelErrors, boolean firstPolished) {
        int level = firstUnmet(levelErrors);
        return level == levels - 1 && far[level] || level == 0 && far[0] && firstPolished;
    }

    /**
     * Whether a rest at {@code levelErrors} is one of the first level, holding a far goal, above
     * others: its best is often a stretched, singular pose the steps approach only linearly, and
     * the levels below live in what that best leaves free, so it is taken there by Newton's method
     * ({@link #topGoals}) before it is judged.
     */
    boolean firstToPolish(double[] levelErrors) {
        return levels > 1 && far[0] && firstUnmet(levelErrors) == 0;
    }

    /** The goals of the first priority level. */
    GoalSet topGoals() {
        return topGoals;
    }

    /** Starts a window of progress at the level errors of the present pose. */
    void startWindow(double[] levelErrors) {
        windowLevel = firstUnmet(levelErrors);
        windowError = windowLevel < levels ? levelErrors[windowLevel] : 0;
    }

    /**
     * At a window's end: whether the first level not yet met removed less than {@code fraction}
     * of its error since the window began (or a level above it came unmet); starts the next window.
     */
    boolean slow(double[] levelErrors, double fraction) {
        int level = firstUnmet(levelErrors);
        double error = level < levels ? levelErrors[level] : 0;
        boolean slow = level < windowLevel || level == windowLevel && error > (1 - fraction) * windowError;
        windowLevel = level;
        windowError = error;
        return slow;
    }
}
