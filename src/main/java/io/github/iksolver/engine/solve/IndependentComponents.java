package io.github.iksolver.engine.solve;

import io.github.iksolver.engine.goals.GoalErrors;
import io.github.iksolver.engine.goals.GoalLayout;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.step.OutOfReachGoals;

/**
 * A solve's goals cut into their independent components (no joint moves goals of two), each then
 * a search of its own: a robot's legs and arms, a hand's fingers. Solved together, every step of a
 * search works out the rows of every component, and a component still searching (an arm at its
 * restarts) drags the ones already met along; apart, each takes the steps it needs, and a goal
 * out of reach trades nothing of another component for a hair's gain on its own, whose error
 * dwarfs every other. Components with a goal clearly out of reach come last, so that those that
 * can be met take what they need of the work bound first. Allocation-free once grown; confined to
 * its solver's thread.
 */
final class IndependentComponents {
    /** The goals of each component, in the order they are solved. */
    private GoalSet[] parts = new GoalSet[0];
    /** Per component of the layout: whether one of its goals lies clearly out of reach. */
    private boolean[] beyondReach = new boolean[0];

    /**
     * With the goals in several components, returns how many there are, each then a solve of its
     * own ({@link #part}) at its own priority levels; returns 0 otherwise (solve as one).
     *
     * @param evaluated an evaluation of the solve's goals, for their components
     */
    int split(KinematicTree chain, GoalErrors evaluated) {
        GoalLayout layout = evaluated.layout;
        int components = layout.components;
        if (components < 2) {
            return 0;
        }
        if (parts.length < components) {
            GoalSet[] grown = new GoalSet[components];
            System.arraycopy(parts, 0, grown, 0, parts.length);
            for (int c = parts.length; c < components; c++) {
                grown[c] = new GoalSet();
            }
            parts = grown;
            beyondReach = new boolean[components];
        }
        java.util.Arrays.fill(beyondReach, 0, components, false);
        for (int k = 0; k < layout.count; k++) {
            beyondReach[layout.componentOf[k]] |= OutOfReachGoals.floor(chain, layout.target(k)) > 0;
        }
        int part = 0;
        for (int pass = 0; pass < 2; pass++) {
            for (int c = 0; c < components; c++) {
                if (beyondReach[c] == (pass == 1)) {
                    GoalSet goals = parts[part++];
                    goals.clear();
                    for (int k = 0; k < layout.count; k++) {
                        if (layout.componentOf[k] == c) {
                            goals.add(layout.target(k));
                        }
                    }
                }
            }
        }
        return components;
    }

    /** After {@link #split}: the goals of the {@code i}th component to solve. */
    GoalSet part(int i) {
        return parts[i];
    }
}
