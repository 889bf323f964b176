/**
 * The command line: the jar's entry point ({@link io.github.iksolver.cli.Launcher}), the
 * {@code solve} command, which answers inverse kinematics for a URDF robot without any Java code,
 * one goal or a batch on every core, and {@code fk}, each tip's pose at given joint values. It
 * depends on the library; the viewer is reached only
 * when no command is named.
 *
 * <h2>Conventions</h2>
 * Values are SI: metres and radians; joint values in the URDF's joint order, named after the
 * joints (a floating base's six first); quaternions {@code (w, x, y, z)}. Every error is one line
 * naming the option (or the batch line) and the value, then a one-line hint, with exit status 2.
 */
package io.github.iksolver.cli;
