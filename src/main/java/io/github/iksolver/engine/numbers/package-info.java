/**
 * Decimal numbers as text, both ways, bit for bit: {@code DecimalNumbers} reads them as
 * {@link java.lang.Double#parseDouble} does, {@code ShortestDecimal} writes the shortest decimal
 * that reads back as the same double. Both are faster than the JDK 17's for the numbers robot
 * descriptions and the command line's batches are made of, in a fresh JVM as well as a warm one.
 *
 * <h2>Conventions</h2>
 * Stateless static methods, safe on any thread; no allocation but the text itself. Uses only
 * the JDK.
 */
package io.github.iksolver.engine.numbers;
