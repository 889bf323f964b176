/**
 * Growable arrays of primitives for the mesh readers: {@code float} and {@code int} lists and a
 * map from index triples to ints, so that reading a large mesh boxes nothing.
 *
 * <h2>Conventions</h2>
 * Capacity doubles and never shrinks; indices are not checked beyond what the JVM checks. May
 * use the JDK only.
 */
package io.github.iksolver.viewer.arrays;
