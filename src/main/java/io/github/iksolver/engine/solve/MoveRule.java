package io.github.iksolver.engine.solve;

import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.step.TaskStepper;

/**
 * How one frame of the main loop ({@code JointSystem.moveToTarget()}) moves the joints toward
 * the goals: a Jacobian step ({@link JacobianMove}, one per {@link StepRule}) or a pass of
 * another kind ({@link CoordinateDescentMove}). A method that is not a Jacobian rule is a new
 * class here and a constant of {@code SolverMethod}. The main loop's plans, which keep it from
 * resting short of a reachable target, work the same over every kind.
 *
 * <p>Rules hold no state: what a move needs between frames lives in the {@link MoveWorkspace}.
 */
public interface MoveRule {
    /**
     * Moves the chain one frame toward the goals, leaving {@code workspace.stepper().errors()} evaluated at
     * the new configuration.
     *
     * @param maxStep the farthest an effector is aimed in one frame (length units)
     * @return {@link TaskStepper.Outcome#STALLED} if nothing it could do reduced the error (the
     *     chain then stays as it was)
     */
    TaskStepper.Outcome move(MoveWorkspace workspace, KinematicTree chain, GoalSet goals, double damping,
            double maxStep,
                             double rotationScale);
}
