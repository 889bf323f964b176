/**
 * One bounded Jacobian step toward the goals: the linear problem of a step, the step rules (one
 * class per rule behind {@code StepRule}: J+, JT, DLS, SDLS, Levenberg-Marquardt), priority
 * levels solved in each other's null space, branches solved apart, the Newton step for goals out
 * of reach, and the line search that keeps only steps that help ({@code StepSearch}).
 *
 * <h2>Conventions</h2>
 * A step changes joint values by at most {@code TaskStepper.MAX_JOINT_STEP} radians (a
 * prismatic joint a fraction of the reach), keeps every value within its limits, and leaves the
 * errors evaluated at the pose it ends in. A new Jacobian rule is a new {@code StepRule} class
 * here. May use {@code goals}, {@code kinematics}, {@code linalg}, {@code math} and the JDK.
 */
package io.github.iksolver.engine.step;
