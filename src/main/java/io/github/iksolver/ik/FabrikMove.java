package io.github.iksolver.ik;

/** FABRIK: a frame is one backward and forward pass ({@link Fabrik}, the workspace's own). */
final class FabrikMove implements MoveRule {
    static final FabrikMove INSTANCE = new FabrikMove();

    private FabrikMove() {
    }

    @Override
    public TaskStepper.Outcome move(MoveWorkspace workspace, KinematicChain chain, TargetSet goals, double damping,
                                    double maxStep, double rotationScale) {
        return workspace.fabrik().pass(workspace.stepper().errors(), chain, goals, maxStep, rotationScale);
    }
}
