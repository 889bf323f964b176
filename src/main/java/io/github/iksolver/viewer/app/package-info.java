/**
 * The viewer's applications: the manual's demo scene and its Swing window, the robot window
 * with its joint panel and handles (and a robot's stance: contacts held, balance and the centre
 * of mass drawn), robots' link shapes and mesh files located as ROS tools
 * locate them, the heads-up display, PNG and animated GIF writing of scenes, and the viewer's
 * command line ({@code ViewerCommand}, behind the public {@code viewer.Main}).
 *
 * <h2>Conventions</h2>
 * Those of {@code io.github.iksolver.viewer}. Swing is touched on the event thread only. May use
 * the viewer's and the library's public API, {@code viewer.files}, {@code viewer.projection},
 * {@code viewer.arrays}, AWT, Swing and the JDK; nothing below uses it.
 */
package io.github.iksolver.viewer.app;
