/**
 * Inverse kinematics: the manual's {@link io.github.iksolver.ik.Bone} and
 * {@link io.github.iksolver.ik.JointSystem}, and the solvers behind them.
 *
 * <h2>Conventions</h2>
 * The axes, vectors and quaternions follow {@link io.github.iksolver.math}: right-handed, column
 * vectors, {@code (w, x, y, z)}. In addition:
 * <ul>
 *   <li><b>A chain</b> is serial. The root bone starts at its world position; a child starts at its
 *       parent's end, {@code (L_parent, 0, 0)} in the parent's frame. A bone's frame is its
 *       parent's frame turned by the joint angle about the bone's axis of rotation, given in the
 *       parent's frame (the world's, for the root); the bone extends along its own +X. The end
 *       effector is the end of the last bone.</li>
 *   <li><b>Angles are degrees</b> in {@code Bone} and {@code JointSystem}, as in the manual, except
 *       where a method says radians ({@code getJointValues}, {@code setJointValues},
 *       {@code getJacobian}, whose columns are per radian).</li>
 *   <li><b>Indices</b> are 0-based from the root.</li>
 *   <li><b>Limits</b> bind every solver step: after a step every angle lies within its limits.</li>
 *   <li><b>Bad input</b> throws {@link java.lang.IllegalArgumentException} (or
 *       {@link java.lang.IndexOutOfBoundsException}) naming the parameter and the value, and changes
 *       nothing. No step produces a NaN or an infinity. Nothing here prints, and nothing here
 *       depends on graphics: a viewer plugs in through {@link io.github.iksolver.ik.BoneShape} and
 *       {@link io.github.iksolver.ik.ChainView}.</li>
 *   <li><b>Threads</b>: a chain and its joint system are not thread-safe; use one per thread.</li>
 * </ul>
 */
package io.github.iksolver.ik;
