/**
 * Cyclic coordinate descent (CCD): passes that turn one joint at a time, from the tips to the
 * root, by the exact angle that best serves the goals below it ({@code ExactTurn}), within its
 * limits; a pass is kept only if it lowered the error.
 *
 * <h2>Conventions</h2>
 * The conventions of {@code kinematics} and {@code goals}; a pass reports a {@code TaskStepper}
 * outcome like a Jacobian step. May use {@code step}, {@code goals}, {@code kinematics},
 * {@code math} and the JDK.
 */
package io.github.iksolver.engine.coordinatedescent;
