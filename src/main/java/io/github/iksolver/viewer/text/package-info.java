/**
 * Reading mesh files' text: decimal numbers straight from bytes, exactly as the JDK reads them,
 * and runs of numbers in an XML element's content.
 *
 * <h2>Conventions</h2>
 * A text is a byte range {@code [from, to)} of a file's bytes; nothing is copied. Malformed
 * numbers are refused with a {@code NumberFormatException}, which each format turns into its own
 * exception naming the file and place. Uses only the JDK and the engine's XML reader.
 */
package io.github.iksolver.viewer.text;
