package io.github.iksolver.ik;

/** A frame that is one bounded Jacobian step by a {@link StepRule} ({@link TaskStepper#step}). */
final class JacobianMove implements MoveRule {
    private final StepRule rule;

    JacobianMove(StepRule rule) {
        this.rule = rule;
    }

    @Override
    public TaskStepper.Outcome move(MoveWorkspace workspace, KinematicChain chain, TargetSet goals, double damping,
                                    double maxStep, double rotationScale) {
        return workspace.stepper().step(chain, goals, rule, damping, maxStep, rotationScale);
    }
}
