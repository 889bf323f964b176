/**
 * Reading robot descriptions: their XML as elements (read by {@code engine.xml}: no DTD, no
 * entities, nothing fetched; bounded sizes), URDF origins
 * (roll-pitch-yaw or version 1.1's quaternions), and the reader that folds fixed joints away and
 * builds the engine's tree, with every link's placement.
 *
 * <h2>Conventions</h2>
 * SI units as the file gives them: metres and radians. A file that cannot be used is refused
 * with a {@code UrdfReadException} naming the element, which the API hands on as the public
 * {@code UrdfException}. May use {@code engine.xml}, {@code engine.numbers}, {@code kinematics},
 * {@code math} and the JDK.
 */
package io.github.iksolver.engine.urdf;
