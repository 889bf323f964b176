/**
 * Reading XML: a small reader of our own that keeps a document as flat arrays over its bytes (no
 * DTD, no entities but the predefined, nothing fetched), for robot descriptions and mesh files of
 * tens of megabytes alike.
 *
 * <h2>Conventions</h2>
 * Elements are numbers in document order ({@code XmlTree.NONE} for none); content is a byte
 * range, turned into text only when asked. Malformed input is refused with an
 * {@code XmlFormatException} naming the line and column. Uses {@code engine.numbers} and the
 * JDK.
 */
package io.github.iksolver.engine.xml;
