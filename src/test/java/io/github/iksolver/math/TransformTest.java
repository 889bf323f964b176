package io.github.iksolver.math;

import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

class TransformTest {
    @Test
    void worldPositionComposesParentAndLocalByHand() {
        Transform root = new Transform();
        root.setTranslation(new Vector3f(1, 0, 0));
        root.setRotation(new Quaternion(Vector3f.UNIT_Z, (float) (Math.PI / 2)));
        Transform child = new Transform(root);
        child.setTranslation(new Vector3f(2, 0, 0));
        // The child's origin is 2 along the root's X, which points along world +Y.
        Point3Df p = child.getWorldPosition();
        assertEquals(1, p.getX(), 1e-6);
        assertEquals(2, p.getY(), 1e-6);
        assertEquals(0, p.getZ(), 1e-6);
        Point3Df q = child.toWorld(new Point3Df(1, 0, 0));
        assertEquals(1, q.getX(), 1e-6);
        assertEquals(3, q.getY(), 1e-6);
    }

    @Test
    void theWorldMatrixIsCachedUntilTheTransformOrAnAncestorChanges() {
        Transform root = new Transform();
        Transform middle = new Transform(root);
        Transform leaf = new Transform(middle);
        Transform sibling = new Transform(root);
        Matrix4f first = leaf.getWorldMatrix();
        Matrix4f siblingFirst = sibling.getWorldMatrix();
        assertSame(first, leaf.getWorldMatrix());

        root.setTranslation(new Vector3f(0, 1, 0));
        Matrix4f second = leaf.getWorldMatrix();
        assertNotSame(first, second);
        assertEquals(1, second.get(1, 3), 1e-7);
        assertSame(second, leaf.getWorldMatrix());

        Matrix4f siblingSecond = sibling.getWorldMatrix();
        assertNotSame(siblingFirst, siblingSecond);
        leaf.setTranslation(new Vector3f(0, 0, 1));
        assertSame(siblingSecond, sibling.getWorldMatrix(), "a change below a sibling does not touch it");
        assertSame(middle.getWorldMatrix(), middle.getWorldMatrix());
    }

    @Test
    void badInputIsRefused() {
        assertThrows(IllegalArgumentException.class, () -> new Transform(null));
        Transform t = new Transform();
        assertThrows(IllegalArgumentException.class, () -> t.setRotation(new Quaternion(0, 0, 0, 0)));
        assertEquals(Quaternion.IDENTITY, t.getRotation());
    }
}
