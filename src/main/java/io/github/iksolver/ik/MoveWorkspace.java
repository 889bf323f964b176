package io.github.iksolver.ik;

/**
 * What the moves of one main loop keep between frames: the Jacobian stepper (its errors and its
 * line search), and the workspaces of the FABRIK and CCD passes, each made on first use. One per
 * main loop, shared by its frames and its method solves; allocation-free once grown.
 */
final class MoveWorkspace {
    private final TaskStepper stepper;
    private CoordinateDescent coordinateDescent;
    private Fabrik fabrik;

    MoveWorkspace(TaskStepper stepper) {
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
