package io.github.iksolver.math;

import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

class Matrix4fTest {
    private static void assertMatrix(double[] rowMajor, Matrix4f actual, double tolerance) {
        for (int i = 0; i < 16; i++) {
            assertEquals(rowMajor[i], actual.get(i / 4, i % 4), tolerance, "element (" + i / 4 + ", " + i % 4 + ")");
        }
    }

    private static void assertPoint(double x, double y, double z, Point3Df p, double tolerance) {
        assertEquals(x, p.getX(), tolerance, "x of " + p);
        assertEquals(y, p.getY(), tolerance, "y of " + p);
        assertEquals(z, p.getZ(), tolerance, "z of " + p);
    }

    @Test
    void perspectiveMatchesGluPerspective() {
        float fov = (float) Math.toRadians(90);
        Matrix4f p = Matrix4f.perspective(fov, 2, 1, 3);
        // f = cot(45°) = 1.
        assertMatrix(new double[] {0.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, -2, -3, 0, 0, -1, 0}, p, 1e-6);
        // The near plane maps to z = -1 and the far plane to z = +1.
        assertPoint(0, 0, -1, p.transformPoint(new Point3Df(0, 0, -1)), 1e-6);
        assertPoint(0, 0, 1, p.transformPoint(new Point3Df(0, 0, -3)), 1e-6);
        // The top edge of the near plane is at near · tan(fov / 2) = 1.
        assertPoint(0, 1, -1, p.transformPoint(new Point3Df(0, 1, -1)), 1e-6);
    }

    @Test
    void frustumMatchesGlFrustum() {
        Matrix4f f = Matrix4f.frustum(-1, 3, -2, 2, 1, 5);
        assertMatrix(new double[] {0.5, 0, 0.5, 0, 0, 0.5, 0, 0, 0, 0, -1.5, -2.5, 0, 0, -1, 0}, f, 1e-6);
        assertThrows(IllegalArgumentException.class, () -> Matrix4f.frustum(1, 1, -1, 1, 1, 2));
        assertThrows(IllegalArgumentException.class, () -> Matrix4f.frustum(-1, 1, -1, 1, 0, 2));
        assertThrows(IllegalArgumentException.class, () -> Matrix4f.perspective(4, 1, 1, 2));
    }

    @Test
    void lookAtPutsTheEyeAtTheOriginLookingDownMinusZ() {
        Matrix4f view = Matrix4f.lookAt(new Point3Df(0, 5, 5), Point3Df.ORIGIN, Vector3f.UNIT_Y);
        assertPoint(0, 0, 0, view.transformPoint(new Point3Df(0, 5, 5)), 1e-6);
        assertPoint(0, 0, -Math.sqrt(50), view.transformPoint(Point3Df.ORIGIN), 1e-5);
        assertPoint(1, 0, -Math.sqrt(50), view.transformPoint(new Point3Df(1, 0, 0)), 1e-5);
        assertThrows(IllegalArgumentException.class,
                () -> Matrix4f.lookAt(new Point3Df(0, 5, 0), Point3Df.ORIGIN, Vector3f.UNIT_Y));
    }

    @Test
    void theRightFactorIsAppliedFirst() {
        Matrix4f translate = Matrix4f.translation(new Vector3f(1, 0, 0));
        Matrix4f rotate = Matrix4f.rotation(new Quaternion(Vector3f.UNIT_Z, (float) (Math.PI / 2)));
        assertPoint(1, 1, 0, translate.multiply(rotate).transformPoint(new Point3Df(1, 0, 0)), 1e-6);
        assertPoint(0, 2, 0, rotate.multiply(translate).transformPoint(new Point3Df(1, 0, 0)), 1e-6);
        // A direction is rotated but not translated.
        assertPoint(0, 1, 0, Point3Df.ORIGIN.add(translate.multiply(rotate).transformVector(Vector3f.UNIT_X)), 1e-6);
    }

    @Test
    void inverseAndTranspose() {
        Matrix4f m = Matrix4f.translation(new Vector3f(1, 2, 3))
                .multiply(Matrix4f.rotation(new Quaternion(new Vector3f(1, 1, 0), 0.8f)))
                .multiply(Matrix4f.scaling(2, 3, 4));
        Matrix4f product = m.multiply(m.inverse());
        assertMatrix(new double[] {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, product, 1e-5);
        assertEquals(m.get(0, 3), m.transpose().get(3, 0));
        assertEquals(m.get(1, 2), m.toColumnMajorArray()[2 * 4 + 1]);
        assertThrows(ArithmeticException.class, () -> Matrix4f.scaling(1, 0, 1).inverse());
    }
}
