package io.github.iksolver.math;

import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class VectorAndPointTest {
    @Test
    void pointKeepsItsCoordinates() {
        Point3Df p = new Point3Df(3, 4, 5);
        assertEquals(3f, p.getX());
        assertEquals(4f, p.getY());
        assertEquals(5f, p.getZ());
    }

    @Test
    void nonFiniteCoordinatesAreRefusedWithTheirName() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new Point3Df(0, Float.NaN, 0));
        assertTrue(e.getMessage().contains("y") && e.getMessage().contains("NaN"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> new Vector3f(0, 0, Float.POSITIVE_INFINITY));
        assertTrue(e.getMessage().contains("z") && e.getMessage().contains("Infinity"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> Point3Df.of(Double.NaN, 0, 0));
        assertThrows(ArithmeticException.class, () -> Vector3f.of(1e300, 0, 0));
    }

    @Test
    void pointArithmetic() {
        Point3Df a = new Point3Df(1, 2, 3);
        Point3Df b = new Point3Df(4, 6, 3);
        assertEquals(new Vector3f(3, 4, 0), b.subtract(a));
        assertEquals(5.0, a.distance(b), 1e-12);
        assertEquals(b, a.add(new Vector3f(3, 4, 0)));
    }

    @Test
    void vectorArithmeticIsRightHanded() {
        assertEquals(Vector3f.UNIT_Z, Vector3f.UNIT_X.cross(Vector3f.UNIT_Y));
        assertEquals(Vector3f.UNIT_X, Vector3f.UNIT_Y.cross(Vector3f.UNIT_Z));
        assertEquals(32f, new Vector3f(1, 2, 3).dot(new Vector3f(4, 5, 6)));
        assertEquals(5f, new Vector3f(3, 0, 4).length());
        assertEquals(new Vector3f(0.6f, 0, 0.8f), new Vector3f(3, 0, 4).normalize());
        assertEquals(new Vector3f(2, 4, 6), new Vector3f(1, 2, 3).scale(2));
        assertEquals(new Vector3f(-1, -2, -3), new Vector3f(1, 2, 3).negate());
        assertEquals(new Vector3f(5, 7, 9), new Vector3f(1, 2, 3).add(new Vector3f(4, 5, 6)));
        assertEquals(new Vector3f(-3, -3, -3), new Vector3f(1, 2, 3).subtract(new Vector3f(4, 5, 6)));
    }

    @Test
    void theZeroVectorHasNoDirection() {
        assertThrows(IllegalStateException.class, Vector3f.ZERO::normalize);
    }

    @Test
    void nullArgumentsAreNamed() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Point3Df.ORIGIN.distance(null));
        assertTrue(e.getMessage().contains("other"), e.getMessage());
    }
}
