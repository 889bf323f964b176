package io.github.iksolver.ik;

import io.github.iksolver.math.Matrix4f;

/**
 * Something that can be drawn for a bone, such as the viewer's {@code Mesh}: it says where it
 * sits on the bone, and a {@link ChainView} draws it there. The library only carries it, so it
 * stays free of any graphics code.
 */
public interface BoneShape {
    /**
     * Where the shape sits on a bone of a given length: the transform from the shape's own
     * coordinates to the bone's frame (whose origin is the joint and whose +X runs along the
     * bone), applied before the bone's world pose.
     *
     * @param boneLength the bone's length, non-negative
     * @return the placement
     */
    Matrix4f getPlacement(float boneLength);
}
