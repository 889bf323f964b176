/**
 * Closed-form inverse kinematics for the arms that have one: each family found from a chain's
 * geometry at zero (its joints' axes and positions, not a table of parameters), and solved by
 * the geometric subproblems, every solution of a pose at once.
 *
 * <h2>Conventions</h2>
 * World frame, radians, metres; vectors as {@code double[3]}, rotations as row-major
 * {@code double[9]}. The product of exponentials: joint {@code i} turns about its zero-pose axis
 * {@code h_i} through its zero-pose position, and the effector's rotation is the product of the
 * turns times its rotation at zero. Angles come out in {@code (-π, π]}; the caller fits them to
 * the limits. May use {@code engine.kinematics}, {@code math} and the JDK.
 */
package io.github.iksolver.engine.closedform;
