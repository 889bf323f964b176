package io.github.iksolver.ik;

/** CCD: a frame is one pass of cyclic coordinate descent ({@link CoordinateDescent}, the stepper's own). */
final class CoordinateDescentMove implements MoveRule {
    static final CoordinateDescentMove INSTANCE = new CoordinateDescentMove();

    private CoordinateDescentMove() {
    }

    @Override
    public TaskStepper.Outcome move(MoveWorkspace workspace, KinematicChain chain, TargetSet goals, double damping,
                                    double maxStep, double rotationScale) {
        return workspace.coordinateDescent().pass(workspace.stepper().errors(), chain, goals, maxStep, rotationScale);
    }
}
