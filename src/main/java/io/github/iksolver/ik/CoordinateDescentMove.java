package io.github.iksolver.ik;

/** CCD: a frame is one pass of cyclic coordinate descent ({@link CoordinateDescent}, the stepper's own). */
final class CoordinateDescentMove implements MoveRule {
    static final CoordinateDescentMove INSTANCE = new CoordinateDescentMove();

    private CoordinateDescentMove() {
    }

    @Override
    public TaskStepper.Outcome move(TaskStepper stepper, KinematicChain chain, TargetSet goals, double damping,
                                    double maxStep, double rotationScale) {
        return stepper.coordinateDescent().pass(stepper.errors(), chain, goals, maxStep, rotationScale);
    }
}
