/**
 * Reading COLLADA ({@code .dae}) files: the visual scene's node tree flattened into one indexed
 * mesh with each face's material colour; the viewer's {@code ColladaFormat} turns it into a
 * {@code Mesh}.
 *
 * <h2>Conventions</h2>
 * Metres (the file's {@code <unit>} applied), the file's geometry as written (its up axis read as
 * ROS tools read it); transforms 4 × 4, row-major, in double. An element the drawing needs that
 * is malformed or missing is refused with a {@code ColladaException} naming it and its line;
 * what is read leniently is said as a {@code ColladaWarning}. Element numbers are the engine's
 * {@code XmlTree}'s. May use {@code viewer.projection}, {@code viewer.text}, {@code viewer.arrays},
 * {@code engine.xml} and the JDK.
 */
package io.github.iksolver.viewer.collada;
