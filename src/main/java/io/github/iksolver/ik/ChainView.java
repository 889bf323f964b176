package io.github.iksolver.ik;

/**
 * A vantage point that can draw a chain, such as the viewer's {@code Camera}:
 * {@link JointSystem#draw(double, ChainView)} hands it every bone.
 */
public interface ChainView {
    /**
     * Draws one bone, whose pose can be read from it ({@link Bone#getJointPos()},
     * {@link Bone#getWorldOrientation()}, {@link Bone#getLength()}, {@link Bone#getMesh()}).
     *
     * @param bone the bone to draw
     */
    void drawBone(Bone bone);
}
