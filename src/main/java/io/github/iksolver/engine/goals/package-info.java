/**
 * Goals inside the engine: one mutable goal an end effector ({@code EffectorGoal}: a position, an
 * orientation or both, or a gaze; tolerances, a weight and a priority level) or the centre of mass has (a
 * point, its ground projection, or balance inside a {@code SupportPolygon}), the set a solve aims
 * at, how their rows lie in a step's linear problem ({@code GoalLayout}), the error of a pose
 * against them ({@code GoalErrors}), and the desired goals of the manual's face kept per bone,
 * with its held contacts.
 *
 * <h2>Conventions</h2>
 * Positions in the chain's length unit, orientations as row-major rotations, errors in the world
 * frame; refilled in place, so that changing goals allocates nothing. May use {@code kinematics},
 * {@code math} and the JDK.
 */
package io.github.iksolver.engine.goals;
