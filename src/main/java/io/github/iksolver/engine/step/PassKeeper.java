package io.github.iksolver.engine.step;

import io.github.iksolver.engine.goals.GoalErrors;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;

/**
 * What every pass of a non-Jacobian frame ({@link CoordinateDescent}, {@link Fabrik}) does around
 * its sweeps: start within the limits and measured, and keep the pass only if the weighted error
 * fell, otherwise put the chain back and say {@link TaskStepper.Outcome#STALLED}, so that the main
 * loop's plans take over. Allocation-free once grown.
 */
public final class PassKeeper {
    private final KinematicTree.Saved before = new KinematicTree.Saved();
    private double start;

    /**
     * Brings the chain within its limits and measures it; returns false if every goal is reached
     * already (nothing to do), else remembers the values to go back to.
     */
    public boolean begin(GoalErrors errors, KinematicTree chain, GoalSet goals, double rotationScale) {
        chain.clampIntoLimits();
        start = errors.evaluate(chain, goals, rotationScale);
        if (errors.allReached()) {
            return false;
        }
        chain.save(before);
        return true;
    }

    /**
     * Keeps the pass if the error fell, else restores the chain; leaves {@code errors} measured at the chain as it
     * ends.
     */
    public TaskStepper.Outcome finish(GoalErrors errors, KinematicTree chain, GoalSet goals, double rotationScale) {
        double end = errors.evaluate(chain, goals, rotationScale);
        if (end < start) {
            return errors.allReached() ? TaskStepper.Outcome.WITHIN_TOLERANCE : TaskStepper.Outcome.MOVED;
        }
        chain.restore(before);
        errors.evaluate(chain, goals, rotationScale);
        return TaskStepper.Outcome.STALLED;
    }
}
