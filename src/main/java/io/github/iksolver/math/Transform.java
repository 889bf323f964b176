package io.github.iksolver.math;

import java.util.ArrayList;
import java.util.List;

/**
 * A node in a hierarchy of coordinate frames: a rotation and a translation relative to a parent
 * frame (or to the world, for a root).
 *
 * <p>The local matrix is {@code T R}: a point in this frame is rotated first, then translated into
 * the parent's frame. The world matrix is {@code parent.world · local}. It is cached, and
 * recomputed only when this transform or one of its ancestors changed since it was last asked
 * for; {@link #getWorldMatrix()} returns the same instance while nothing changed.
 *
 * <p>A transform is mutable and not thread-safe. It keeps its children, so a change can mark
 * their cached matrices stale.
 */
public final class Transform {
    private final Transform parent;
    private final List<Transform> children = new ArrayList<>();
    private Vector3f translation = Vector3f.ZERO;
    private Quaternion rotation = Quaternion.IDENTITY;
    /** Null while stale. Invariant: a stale transform has only stale descendants. */
    private Matrix4f world;

    /** Creates a root transform at the world origin with no rotation. */
    public Transform() {
        this.parent = null;
    }

    /**
     * Creates a transform attached to {@code parent}, coincident with it.
     *
     * @param parent the frame this one is given in
     * @throws IllegalArgumentException if {@code parent} is null
     */
    public Transform(Transform parent) {
        this.parent = Arguments.notNull("parent", parent);
        parent.children.add(this);
    }

    /** @return the parent frame, or null for a root */
    public Transform getParent() {
        return parent;
    }

    /** @return the translation of this frame's origin in the parent's frame */
    public Vector3f getTranslation() {
        return translation;
    }

    /** @return the rotation of this frame relative to the parent's frame */
    public Quaternion getRotation() {
        return rotation;
    }

    /**
     * Moves this frame's origin to {@code translation} in the parent's frame.
     *
     * @param translation the origin, in the parent's frame
     */
    public void setTranslation(Vector3f translation) {
        this.translation = Arguments.notNull("translation", translation);
        invalidate();
    }

    /**
     * Sets this frame's rotation relative to the parent's frame.
     *
     * @param rotation the rotation from the parent's frame (normalised)
     * @throws IllegalArgumentException if {@code rotation} is null or the zero quaternion
     */
    public void setRotation(Quaternion rotation) {
        Arguments.notNull("rotation", rotation);
        if (rotation.norm() == 0) {
            throw new IllegalArgumentException("rotation must not be the zero quaternion, was " + rotation);
        }
        this.rotation = rotation;
        invalidate();
    }

    /** @return the local matrix {@code T R}, mapping this frame's coordinates to the parent's */
    public Matrix4f getLocalMatrix() {
        return Matrix4f.translation(translation).multiply(Matrix4f.rotation(rotation));
    }

    /** @return the world matrix, mapping this frame's coordinates to world coordinates; cached */
    public Matrix4f getWorldMatrix() {
        if (world == null) {
            Matrix4f local = getLocalMatrix();
            world = parent == null ? local : parent.getWorldMatrix().multiply(local);
        }
        return world;
    }

    /** @return where this frame's origin lies in world coordinates */
    public Point3Df getWorldPosition() {
        return getWorldMatrix().transformPoint(Point3Df.ORIGIN);
    }

    /**
     * @param point a point in this frame
     * @return {@code point}, given in this frame, in world coordinates
     */
    public Point3Df toWorld(Point3Df point) {
        return getWorldMatrix().transformPoint(Arguments.notNull("point", point));
    }

    private void invalidate() {
        if (world == null) {
            return;
        }
        world = null;
        for (Transform child : children) {
            child.invalidate();
        }
    }
}
