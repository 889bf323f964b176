package io.github.iksolver.engine.solve;

import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.step.TaskStepper;

/** FABRIK: a frame is one backward and forward pass ({@link Fabrik}, the workspace's own). */
public final class FabrikMove implements MoveRule {
    public static final FabrikMove INSTANCE = new FabrikMove();

    private FabrikMove() {
    }

    @Override
    public TaskStepper.Outcome move(MoveWorkspace workspace, KinematicTree chain, GoalSet goals, double damping,
                                    double maxStep, double rotationScale) {
        return workspace.fabrik().pass(workspace.stepper().errors(), chain, goals, maxStep, rotationScale);
    }
}
