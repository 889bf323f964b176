/**
 * Immutable value types for 3D kinematics and graphics, and the {@link io.github.iksolver.math.Transform}
 * frame hierarchy.
 *
 * <h2>Conventions, stated once for the whole library</h2>
 * <ul>
 *   <li><b>Axes</b> are right-handed. A positive rotation about an axis turns counter-clockwise when
 *       the axis points at the viewer (right-hand rule).</li>
 *   <li><b>Vectors are columns.</b> A matrix acts on a point as {@code p' = M p}. In a product
 *       {@code A.multiply(B)} = {@code A B}, <b>{@code B} is applied first</b>.</li>
 *   <li><b>Quaternions</b> are written and constructed in the order {@code (w, x, y, z)}, scalar first.
 *       {@code q.multiply(r)} is the Hamilton product {@code q r}: rotating by it applies {@code r}
 *       first, then {@code q}.</li>
 *   <li><b>Angles</b> in this package are radians. (The manual's {@code Bone} API in
 *       {@code io.github.iksolver.ik} takes degrees; it says so where it does.)</li>
 *   <li><b>Precision</b>: the types named {@code ...f} hold {@code float} components, as the original
 *       API did; {@link io.github.iksolver.math.Matrix} holds {@code double}s.</li>
 *   <li><b>Bad input</b>: a NaN or infinite component, a null, or a shape mismatch is refused with an
 *       {@link java.lang.IllegalArgumentException} naming the parameter and its value. No value type
 *       can hold a NaN or an infinity.</li>
 * </ul>
 * It uses the JDK alone; every other package may use it.
 */
package io.github.iksolver.math;
