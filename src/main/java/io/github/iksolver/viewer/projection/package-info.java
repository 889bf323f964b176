/**
 * The camera's arithmetic: 4 × 4 matrices on flat {@code double} arrays (products, inverses,
 * normal matrices, points transformed) and the framing that fits a set of points into a view.
 *
 * <h2>Conventions</h2>
 * Those of {@code io.github.iksolver.viewer}: OpenGL's projections, column vectors, row-major
 * arrays. May use {@code math} and the JDK.
 */
package io.github.iksolver.viewer.projection;
