package io.github.iksolver.math;

import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

class QuaternionTest {
    private static void assertVector(double x, double y, double z, Vector3f actual) {
        assertEquals(x, actual.getX(), 1e-6, "x of " + actual);
        assertEquals(y, actual.getY(), 1e-6, "y of " + actual);
        assertEquals(z, actual.getZ(), 1e-6, "z of " + actual);
    }

    @Test
    void axisAngleFollowsTheRightHandRuleInRadians() {
        Quaternion quarterAboutZ = new Quaternion(Vector3f.UNIT_Z, (float) (Math.PI / 2));
        assertVector(0, 1, 0, quarterAboutZ.rotate(Vector3f.UNIT_X));
        Quaternion quarterAboutY = new Quaternion(new Vector3f(0, 5, 0), (float) (Math.PI / 2));
        assertVector(0, 0, -1, quarterAboutY.rotate(Vector3f.UNIT_X));
        assertEquals(Math.cos(Math.PI / 4), quarterAboutZ.getW(), 1e-7);
        assertEquals(Math.sin(Math.PI / 4), quarterAboutZ.getZ(), 1e-7);
    }

    @Test
    void theRightFactorOfAProductIsAppliedFirst() {
        Quaternion z = new Quaternion(Vector3f.UNIT_Z, (float) (Math.PI / 2));
        Quaternion x = new Quaternion(Vector3f.UNIT_X, (float) (Math.PI / 2));
        // x first: Y -> Z; then z: Z stays Z.
        assertVector(0, 0, 1, z.multiply(x).rotate(Vector3f.UNIT_Y));
        // z first: Y -> -X; then x: -X stays -X.
        assertVector(-1, 0, 0, x.multiply(z).rotate(Vector3f.UNIT_Y));
    }

    @Test
    void conjugateUndoesARotation() {
        Quaternion q = new Quaternion(new Vector3f(1, 2, 3), 0.7f);
        assertVector(0.3, -0.4, 0.5, q.conjugate().rotate(q.rotate(new Vector3f(0.3f, -0.4f, 0.5f))));
        assertEquals(1f, q.norm(), 1e-6);
    }

    @Test
    void angleToIgnoresTheSignOfTheQuaternion() {
        Quaternion q = new Quaternion(Vector3f.UNIT_Y, 0.5f);
        Quaternion r = new Quaternion(Vector3f.UNIT_Y, 1.25f);
        assertEquals(0.75, q.angleTo(r), 1e-6);
        Quaternion negated = new Quaternion(-r.getW(), -r.getX(), -r.getY(), -r.getZ());
        assertEquals(0.75, q.angleTo(negated), 1e-6);
    }

    @Test
    void badInputIsRefused() {
        assertThrows(IllegalArgumentException.class, () -> new Quaternion(Vector3f.ZERO, 1));
        assertThrows(IllegalArgumentException.class, () -> new Quaternion(Vector3f.UNIT_X, Float.NaN));
        assertThrows(IllegalArgumentException.class, () -> new Quaternion(Float.NaN, 0, 0, 0));
        assertThrows(IllegalStateException.class, () -> new Quaternion(0, 0, 0, 0).normalize());
    }
}
