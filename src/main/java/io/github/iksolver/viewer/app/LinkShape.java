package io.github.iksolver.viewer.app;

import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.viewer.Mesh;

/**
 * One thing drawn for a robot's link.
 *
 * @param mesh the triangles
 * @param placement from the mesh's coordinates to the link's frame: the shape's origin times its scale
 * @param rgb the colour it is drawn in ({@code 0xRRGGBB}), or {@link #OWN_COLOURS} for the mesh's own
 */
public record LinkShape(Mesh mesh, Matrix4f placement, int rgb) {
    /** Draw the mesh in its own colours (its materials'). */
    static final int OWN_COLOURS = -1;
}
