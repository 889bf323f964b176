package io.github.iksolver.ik;

/**
 * A material colour of a URDF file: red, green, blue and alpha, each in [0, 1] (the file's
 * {@code rgba}, clamped).
 */
public record UrdfColour(float red, float green, float blue, float alpha) {
}
