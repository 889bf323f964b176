package io.github.iksolver.ik;

/** Where the arm stands after one {@link JointSystem#moveToTarget()}: the manual's main loop can show it. */
public enum StepStatus {
    /** The end effector is within tolerance of the desired position (or pose); nothing moves any more. */
    REACHED,
    /** The arm is on its way: this call moved it, and later calls will move it on. */
    MOVING,
    /**
     * No configuration the solver can find reaches the target, so the arm rests at the closest one
     * it found (for a position out of reach: stretched toward it); it moves again when the target,
     * or the arm, changes.
     */
    UNREACHABLE
}
