/**
 * The kinematic tree the engine solves on: what it is ({@code TreeModel}: joints with their
 * parents, origins, axes and limits, end effectors; shared by a tree's copies, never changed once
 * shared), and what one solver does with it ({@code KinematicTree}: the joint values and every
 * frame and end-effector pose they give, recomputed only from the first changed joint), with
 * forward kinematics, Jacobians, the centre of mass and the FABRIK hand-over in classes of their
 * own; ball-joint rotations, orientation errors, and the argument checks every public entry makes.
 * A floating base is the tree's first six joints: slides along the world's x, y and z, then a
 * ball.
 *
 * <h2>Conventions</h2>
 * Joints are numbered depth first from the base, so a parent always comes before its children
 * and every subtree is a run of indices; values are radians (metres for a prismatic joint), a
 * ball joint three values (its rotation vector). Rotations are row-major 3 × 3 {@code double}
 * arrays, frames world-frame. May use {@code math} and the JDK only.
 */
package io.github.iksolver.engine.kinematics;
