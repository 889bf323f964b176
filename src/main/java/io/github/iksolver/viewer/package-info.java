/**
 * The viewer: a software rasteriser that draws a chain into off-screen images, the manual's
 * {@link io.github.iksolver.viewer.Camera} and {@link io.github.iksolver.viewer.Mesh}, robust
 * Wavefront OBJ and STL loaders (one {@code MeshFormat} class each), a Swing window with the
 * manual's mouse and keyboard controls, and a window and headless renderer for whole URDF robots
 * with their meshes ({@code RobotScene}). No OpenGL: everything runs headless, so tests can look
 * at pixels.
 *
 * <h2>Conventions</h2>
 * <ul>
 *   <li>World space follows {@link io.github.iksolver.math}: right-handed, column vectors; +Y up
 *       for the manual's scene, +Z up (metres) for a URDF robot: a camera takes its up axis.</li>
 *   <li>Projections follow OpenGL: the camera looks down its −Z axis; clip space is homogeneous;
 *       normalised device coordinates span {@code [-1, 1]³}, depth −1 at the near plane.</li>
 *   <li>Screen coordinates are pixels from the top-left corner of the render target, x right and y
 *       down; pixel {@code (i, j)} covers {@code [i, i + 1) × [j, j + 1)}, its centre at
 *       {@code (i + 0.5, j + 0.5)}.</li>
 *   <li>Front faces wind counter-clockwise as seen from outside; back faces are culled.</li>
 *   <li>Colours are opaque {@code 0xRRGGBB} ints, or float components in {@code [0, 1]}.</li>
 *   <li>Angles are radians (the manual's {@code Camera(fov, ...)} included).</li>
 * </ul>
 * The library packages never depend on this one: a {@link io.github.iksolver.viewer.Mesh} is a
 * {@link io.github.iksolver.ik.BoneShape} and a {@link io.github.iksolver.viewer.Camera} a
 * {@link io.github.iksolver.ik.ChainView}. It may use the library's API ({@code math}, {@code ik}),
 * {@code viewer.arrays}, {@code viewer.files}, {@code viewer.projection} and AWT; the windows and
 * scenes above it live in {@code viewer.app}, reached only by the entry point {@code Main}.
 */
package io.github.iksolver.viewer;
