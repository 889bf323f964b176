/**
 * Small dense linear algebra on flat {@code double} arrays: Cholesky factorisation, the
 * symmetric eigenproblem, and a symmetric solve that falls back to the eigen form when the
 * factorisation fails. The kernels the step rules and the Newton step stand on.
 *
 * <h2>Conventions</h2>
 * Matrices are row-major {@code double[]} with their dimension passed beside them; workspaces
 * are owned by the caller and grown, never shrunk, so that a warm call allocates nothing. Uses
 * nothing but the JDK.
 */
package io.github.iksolver.engine.linalg;
