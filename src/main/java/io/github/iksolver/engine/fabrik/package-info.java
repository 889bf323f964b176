/**
 * FABRIK (forward and backward reaching, Aristidou and Lasenby 2011): a pass pulls the joints'
 * positions from the tips to the root, several branches meeting at their centroid
 * ({@code BackwardSweep}), then turns each joint from the root out to follow them within its
 * limits ({@code ChainPass}), with the hinge and ball-joint chains' own forms
 * ({@code HingeChainFabrik}, {@code BallChainFabrik}).
 *
 * <h2>Conventions</h2>
 * The conventions of {@code kinematics} and {@code goals}; a pass is kept only if it lowered
 * the error, and reports a {@code TaskStepper} outcome like a Jacobian step. May use
 * {@code coordinatedescent} (its exact turns), {@code step}, {@code goals}, {@code kinematics},
 * {@code math} and the JDK.
 */
package io.github.iksolver.engine.fabrik;
