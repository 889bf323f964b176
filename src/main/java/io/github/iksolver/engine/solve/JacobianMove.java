package io.github.iksolver.engine.solve;

import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.step.StepRule;
import io.github.iksolver.engine.step.TaskStepper;

/** A frame that is one bounded Jacobian step by a {@link StepRule} ({@link TaskStepper#step}). */
public final class JacobianMove implements MoveRule {
    private final StepRule rule;

    public JacobianMove(StepRule rule) {
        this.rule = rule;
    }

    @Override
    public TaskStepper.Outcome move(MoveWorkspace workspace, KinematicTree chain, GoalSet goals, double damping,
                                    double maxStep, double rotationScale) {
        return workspace.stepper().step(chain, goals, rule, damping, maxStep, rotationScale);
    }
}
