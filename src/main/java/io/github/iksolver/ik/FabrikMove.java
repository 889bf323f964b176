package io.github.iksolver.ik;

/** FABRIK: a frame is one backward and forward pass ({@link Fabrik}, the stepper's own). */
final class FabrikMove implements MoveRule {
    static final FabrikMove INSTANCE = new FabrikMove();

    private FabrikMove() {
    }

    @Override
    public TaskStepper.Outcome move(TaskStepper stepper, KinematicChain chain, TargetSet goals, double damping,
                                    double maxStep, double rotationScale) {
        return stepper.fabrik().pass(stepper.errors(), chain, goals, maxStep, rotationScale);
    }
}
