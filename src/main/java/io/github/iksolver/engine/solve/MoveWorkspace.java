package io.github.iksolver.engine.solve;

import io.github.iksolver.engine.coordinatedescent.CoordinateDescent;
import io.github.iksolver.engine.fabrik.Fabrik;
import io.github.iksolver.engine.step.TaskStepper;

/**
 * What the moves of one main loop keep between frames: the Jacobian stepper (its errors and its
 * line search), and the workspaces of the FABRIK and CCD passes, each made on first use. One per
 * main loop, shared by its frames and its method solves; allocation-free once grown.
 */
public final class MoveWorkspace {
    private final TaskStepper stepper;
    private CoordinateDescent coordinateDescent;
    private Fabrik fabrik;

    public MoveWorkspace(TaskStepper stepper) {
        this.stepper = stepper;
    }

    TaskStepper stepper() {
        return stepper;
    }

    /** The workspace of {@link FabrikMove}. */
    Fabrik fabrik() {
        if (fabrik == null) {
            fabrik = new Fabrik();
        }
        return fabrik;
    }

    /** The workspace of {@link CoordinateDescentMove}. */
    CoordinateDescent coordinateDescent() {
        if (coordinateDescent == null) {
            coordinateDescent = new CoordinateDescent();
        }
        return coordinateDescent;
    }
}
