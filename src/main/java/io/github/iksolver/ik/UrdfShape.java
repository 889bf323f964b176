package io.github.iksolver.ik;

import io.github.iksolver.math.Matrix4f;

/**
 * One {@code <visual>} or {@code <collision>} element of a URDF link.
 *
 * @param link the link it belongs to
 * @param origin the shape frame in the link's frame (the element's {@code <origin>}: {@code xyz}
 *     and {@code rpy}); applied after the geometry's own scale, before the link's transform
 * @param geometry what to draw
 * @param colour the material's colour (given in place or by name at the robot's top level), or
 *     null where the file gives none
 * @param material the material's name, or the empty string
 */
public record UrdfShape(String link, Matrix4f origin, UrdfGeometry geometry, UrdfColour colour, String material) {
}
