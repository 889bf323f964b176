package io.github.iksolver.engine.step;

import io.github.iksolver.engine.goals.GoalErrors;
import io.github.iksolver.engine.goals.GoalLayout;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;

/**
 * The line search of a step (see {@link TaskStepper}): from the pose the step began at, tries the
 * step and halves it until it reduces the error and moves no end effector farther than the
 * clamp. With one level, "reduces" is the weighted error; with several, it is lexicographic (the
 * first level not yet reached must fall while every level above stays reached, or, at its
 * least-squares best, within {@value #HOLD_SLACK} of the best it has had); goals in independent
 * components are searched apart, each on its own error. Allocation-free once grown.
 */
public final class StepSearch {
    /** Halvings of a step before the search gives the direction up. */
    static final int MAX_HALVINGS = 8;
    /**
     * How much a level above the one a step works on may worsen when it cannot itself improve (it
     * is at its least-squares best): the null space is a first-order notion, and a second-order
     * drift of a millionth lets the lower levels progress. The drift is measured from the best
     * error the level has had toward these goals ({@link #held}), so it cannot accumulate.
     */
    static final double HOLD_SLACK = 1e-6;

    private final GoalErrors errors;
    private final GoalLayout layout;
    private double[] saved = new double[0];
    private double[] startLevelError = new double[1];
    /** Per level, the least error it has had toward the current goals: what a held level must stay near. */
    private double[] held = new double[1];
    private GoalSet heldGoals;
    private long heldRevision;
    /**
     * Per independent component of the goals: the squared weighted error at the step's start, and its step's fraction.
     */
    private double[] startComponentError = new double[1];
    /**
     * Per component, whether every goal of it was reached when the step began: its joints then stay
     * where they are, so that the trials of the others recompute only their own frames.
     */
    private boolean[] componentReached = new boolean[1];
    private double[] componentFraction = new double[1];
    private boolean[] componentDone = new boolean[1];
    /** The trial change of each joint in a line search by components. */
    private double[] trial = new double[0];
    private boolean[] startLevelReached = new boolean[1];
    /** Where each end effector was before the step under way, and how far the step may move it. */
    private double[] startPosition = new double[3];
    private double maxDisplacement;
    /** The effector of the one goal, when there is one: the hot path's displacement check. */
    private int singleEffector;

    StepSearch(GoalErrors errors) {
        this.errors = errors;
        this.layout = errors.layout;
    }

    /** Before a step: what the search compares against, the error and where every effector is. */
    void remember(KinematicTree chain, double maxStep) {
        if (saved.length < chain.size()) {
            saved = new double[chain.size()];
        }
        maxDisplacement = maxStep;
        if (layout.count == 1 && chain.effectorCount() == 1 && !layout.target(0).centerOfMass) {
            startLevelError[0] = errors.levelError[0];
            startLevelReached[0] = errors.levelReached[0];
            if (maxStep != Double.POSITIVE_INFINITY) {
                int e = layout.target(0).effector;
                singleEffector = e;
                startPosition[0] = chain.effector(e, 0);
                startPosition[1] = chain.effector(e, 1);
                startPosition[2] = chain.effector(e, 2);
            }
            return;
        }
        rememberMany(chain, maxStep);
    }

    private void rememberMany(KinematicTree chain, double maxStep) {
        int levels = layout.levels;
        if (startLevelError.length < levels) {
            startLevelError = new double[levels];
            startLevelReached = new boolean[levels];
        }
        int components = layout.components;
        if (startComponentError.length < components) {
            startComponentError = new double[components];
            componentFraction = new double[components];
            componentDone = new boolean[components];
        }
        if (components > 1 && trial.length < chain.size()) {
            trial = new double[chain.size()];
        }
        if (layout.levels > 1) {
            if (held.length < layout.levels) {
                held = new double[layout.levels];
                heldGoals = null;
            }
            boolean sameGoals = errors.evaluatedTargets() == heldGoals
                    && errors.evaluatedTargetsRevision() == heldRevision;
            heldGoals = errors.evaluatedTargets();
            heldRevision = errors.evaluatedTargetsRevision();
            for (int l = 0; l < layout.levels; l++) {
                startLevelError[l] = errors.levelError[l];
                startLevelReached[l] = errors.levelReached[l];
                held[l] = sameGoals ? Math.min(held[l], errors.levelError[l]) : errors.levelError[l];
            }
        } else {
            startLevelError[0] = errors.levelError[0];
            startLevelReached[0] = errors.levelReached[0];
        }
        if (layout.components > 1) {
            System.arraycopy(errors.componentError, 0, startComponentError, 0, layout.components);
            if (componentReached.length < components) {
                componentReached = new boolean[components];
            }
            java.util.Arrays.fill(componentReached, 0, components, true);
            for (int k = 0; k < layout.count; k++) {
                if (!errors.reached(k)) {
                    componentReached[layout.componentOf[k]] = false;
                }
            }
        }
        if (maxStep == Double.POSITIVE_INFINITY) {
            return;
        }
        // Every end effector, with a goal or not: a frame moves none farther than the clamp.
        int effectors = chain.effectorCount();
        if (startPosition.length < 3 * effectors) {
            startPosition = new double[3 * effectors];
        }
        for (int e = 0; e < effectors; e++) {
            startPosition[3 * e] = chain.effector(e, 0);
            startPosition[3 * e + 1] = chain.effector(e, 1);
            startPosition[3 * e + 2] = chain.effector(e, 2);
        }
    }

    /**
     * Whether no end effector (with a goal or not) moved farther than {@code maxStep} in this step: the
     * error clamp aims there, and this holds the nonlinear remainder to it too, so that a frame
     * never jumps.
     */
    private boolean withinDisplacement(KinematicTree chain) {
        if (maxDisplacement == Double.POSITIVE_INFINITY) {
            return true;
        }
        if (layout.count == 1 && chain.effectorCount() == 1 && !layout.target(0).centerOfMass) {
            return chain.effectorDistanceSquared(singleEffector, startPosition, 0) <= maxDisplacement * maxDisplacement;
        }
        return withinDisplacement(chain, -1);
    }

    /** The same for the goals of component {@code component} alone, or of all for -1. */
    private boolean withinDisplacement(KinematicTree chain, int component) {
        if (maxDisplacement == Double.POSITIVE_INFINITY) {
            return true;
        }
        for (int e = 0; e < chain.effectorCount(); e++) {
            int own = layout.effectorComponent[e];
            if (own < 0 || component >= 0 && own != component) {
                continue;
            }
            if (chain.effectorDistanceSquared(e, startPosition, 3 * e) > maxDisplacement * maxDisplacement) {
                return false;
            }
        }
        return true;
    }

    /**
     * Searches along the step {@code delta} (a joint change) from the remembered pose; with several
     * levels, for one that improves level {@code firstWorking} or a later one. Leaves the chain at
     * the pose taken, or where it began.
     */
    TaskStepper.Outcome search(KinematicTree chain, GoalSet goals, double rotationScale, double start,
                               int firstWorking, double[] delta) {
        chain.copyValuesTo(saved);
        int levels = layout.levels;
        if (levels == 1 && layout.components > 1) {
            return componentSearch(chain, goals, rotationScale, delta);
        }
        // With one level: the error must fall. With several: the first level not reached must fall
        // with those above staying reached; if it cannot (it is at its least-squares best), the next
        // level may, with this one held.
        int focus = 0;
        while (focus < levels && startLevelReached[focus]) {
            focus++;
        }
        for (int working = Math.max(focus, firstWorking); working < levels; working++) {
            double fraction = 1;
            for (int attempt = 0; attempt <= MAX_HALVINGS; attempt++) {
                chain.setValues(saved, delta, fraction);
                double error = errors.evaluate(chain, goals, rotationScale);
                boolean better = levels == 1 ? error < start : improves(focus, working);
                if (better && withinDisplacement(chain)) {
                    return TaskStepper.Outcome.MOVED;
                }
                fraction *= 0.5;
            }
            if (levels == 1) {
                break;
            }
        }
        chain.setValues(saved);
        errors.evaluate(chain, goals, rotationScale);
        return TaskStepper.Outcome.STALLED;
    }

    /**
     * The line search of goals in independent components (no joint moves goals of two): each
     * component's share of the step is accepted or halved on its own error alone, since no other
     * component's joints change it. So a humanoid's legs and arms converge as fast as each alone,
     * not held back by whichever overshoots. A component whose goals were all reached when the
     * step began stays where it is, and the trials recompute only the frames of the joints they
     * move.
     */
    private TaskStepper.Outcome componentSearch(KinematicTree chain, GoalSet goals, double rotationScale,
                                                double[] delta) {
        int n = chain.size();
        int components = layout.components;
        int open = 0;
        for (int c = 0; c < components; c++) {
            componentDone[c] = componentReached[c];
            componentFraction[c] = componentReached[c] ? 0 : 1;
            open += componentReached[c] ? 0 : 1;
        }
        int moving = open;
        for (int attempt = 0; attempt <= MAX_HALVINGS && open > 0; attempt++) {
            for (int j = 0; j < n; j++) {
                int c = layout.jointComponent[j];
                trial[j] = c < 0 ? 0 : componentFraction[c] * delta[j];
            }
            chain.setValues(saved, trial, 1);
            errors.evaluate(chain, goals, rotationScale);
            for (int c = 0; c < components; c++) {
                if (componentDone[c]) {
                    continue;
                }
                if (errors.componentError[c] < startComponentError[c] && withinDisplacement(chain, c)) {
                    componentDone[c] = true;
                    open--;
                } else {
                    componentFraction[c] = attempt == MAX_HALVINGS ? 0 : componentFraction[c] * 0.5;
                }
            }
        }
        if (open == moving) {
            chain.setValues(saved);
            errors.evaluate(chain, goals, rotationScale);
            return TaskStepper.Outcome.STALLED;
        }
        if (open > 0) {
            // The components that found no better point stay where they were.
            for (int j = 0; j < n; j++) {
                int c = layout.jointComponent[j];
                trial[j] = c < 0 || !componentDone[c] ? 0 : componentFraction[c] * delta[j];
            }
            chain.setValues(saved, trial, 1);
            errors.evaluate(chain, goals, rotationScale);
        }
        return TaskStepper.Outcome.MOVED;
    }

    /** Whether the evaluated pose improves level {@code working}, holding the levels above it. */
    private boolean improves(int focus, int working) {
        for (int l = 0; l < working; l++) {
            if (l < focus ? !errors.levelReached[l] : errors.levelError[l] > held[l] * (1 + HOLD_SLACK)) {
                return false;
            }
        }
        return errors.levelReached[working] || errors.levelError[working] < startLevelError[working];
    }
}
