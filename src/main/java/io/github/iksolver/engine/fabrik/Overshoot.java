package io.github.iksolver.engine.fabrik;

import io.github.iksolver.engine.goals.GoalSet;

/**
 * How far beyond its goal FABRIK aims each effector, as a multiple of its way there. On a
 * constrained chain a pass realises only a fraction of its aim, and less the nearer it gets: on
 * the snake's ±90° hinges the error then falls as one over the passes, thousands of them to
 * 1e-5. Aiming beyond by the inverse of that fraction, measured pass by pass (a secant step),
 * makes it fall geometrically again. The factor starts at 1 (the goal itself) for each new goal,
 * grows at most {@value #GROWTH}-fold a pass, and after a pass it made worse is halved and kept
 * below three quarters of what failed (a ceiling that then recovers by a tenth each kept pass).
 * One per {@link Fabrik}.
 */
public final class Overshoot {
    static final double MAX = 16;
    /**
     * The most the factor grows in one pass. 8 solved the snake in a fifth fewer passes, but an
     * unconstrained chain then met passes that failed at the factor and at its half alike, where
     * FABRIK alone would have gone on: doubling keeps every such retry near the plain pass.
     */
    static final double GROWTH = 2;
    private double factor = 1;
    private double ceiling = MAX;
    private GoalSet goals;
    private long goalsRevision;

    /** The factor for a pass toward {@code goals}: back to 1 if they are new or changed. */
    double factor(GoalSet goals) {
        if (goals != this.goals || goals.revision() != goalsRevision) {
            this.goals = goals;
            goalsRevision = goals.revision();
            factor = 1;
            ceiling = MAX;
        }
        return factor;
    }

    /** The pass at the present factor made the error worse: aim less far, and never as far again soon. */
    void failed() {
        ceiling = Math.max(1, 0.75 * factor);
        factor = Math.max(1, factor / 2);
    }

    /**
     * A pass at the present factor, not cut short by the step bound, was kept and removed the
     * fraction {@code removed} of the error: aiming {@code factor / removed} as far would have
     * removed all of it, were the pass linear in its aim.
     */
    void kept(double removed) {
        double secant = factor / Math.max(removed, 1 / MAX);
        ceiling = Math.min(MAX, 1.1 * ceiling);
        factor = Math.max(1, Math.min(Math.min(ceiling, GROWTH * factor), secant));
    }
}
