/**
 * Files as the viewer reads and writes them: bounded reads of model files (a size limit, the
 * buffer reused), files named only from inside a folder, and output files written whole with the
 * mode the umask gives, PNG included.
 *
 * <h2>Conventions</h2>
 * Errors are {@code IOException}s naming the file. May use the JDK only (and {@code javax.imageio}
 * for PNG).
 */
package io.github.iksolver.viewer.files;
