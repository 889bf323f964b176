package io.github.iksolver.engine.solve;

import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.step.TaskStepper;

/** CCD: a frame is one pass of cyclic coordinate descent ({@link CoordinateDescent}, the stepper's own). */
public final class CoordinateDescentMove implements MoveRule {
    public static final CoordinateDescentMove INSTANCE = new CoordinateDescentMove();

    private CoordinateDescentMove() {
    }

    @Override
    public TaskStepper.Outcome move(MoveWorkspace workspace, KinematicTree chain, GoalSet goals, double damping,
                                    double maxStep, double rotationScale) {
        return workspace.coordinateDescent().pass(workspace.stepper().errors(), chain, goals, maxStep, rotationScale);
    }
}
