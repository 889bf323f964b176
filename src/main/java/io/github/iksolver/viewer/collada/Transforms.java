package io.github.iksolver.viewer.collada;

import io.github.iksolver.engine.xml.XmlTree;
import io.github.iksolver.viewer.projection.Matrices;

/**
 * A node's transform: its {@code <matrix>}, {@code <translate>}, {@code <rotate>} (axis, then an
 * angle in degrees), {@code <scale>} and {@code <lookat>} elements composed in the order written,
 * each applied to what follows it (the last written is applied first to the geometry). Matrices
 * are 4 × 4, row-major, in double.
 */
final class Transforms {
    private Transforms() {
    }

    static double[] identity() {
        return new double[] {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    }

    /** @return the node's own transform */
    static double[] of(ColladaDocument document, int node) throws ColladaException {
        XmlTree tree = document.tree;
        double[] result = identity();
        for (int child = tree.firstChild(node); child != XmlTree.NONE; child = tree.nextSibling(child)) {
            double[] step = step(document, child);
            if (step != null) {
                result = Matrices.multiply(result, step);
            }
        }
        return result;
    }

    private static double[] step(ColladaDocument document, int element) throws ColladaException {
        switch (document.tree.name(element)) {
            case "matrix" -> {
                return finite(document, element, document.doubles(element, 16));
            }
            case "translate" -> {
                double[] t = finite(document, element, document.doubles(element, 3));
                return new double[] {1, 0, 0, t[0], 0, 1, 0, t[1], 0, 0, 1, t[2], 0, 0, 0, 1};
            }
            case "scale" -> {
                double[] s = finite(document, element, document.doubles(element, 3));
                return new double[] {s[0], 0, 0, 0, 0, s[1], 0, 0, 0, 0, s[2], 0, 0, 0, 0, 1};
            }
            case "rotate" -> {
                double[] r = finite(document, element, document.doubles(element, 4));
                return rotation(r[0], r[1], r[2], Math.toRadians(r[3]));
            }
            case "lookat" -> {
                return lookAt(document.doubles(element, 9));
            }
            case "skew" -> {
                document.warnOnce(ColladaWarning.Kind.NOT_DRAWN, element, "a <skew> is not applied");
                return null;
            }
            default -> {
                return null;
            }
        }
    }

    private static double[] finite(ColladaDocument document, int element, double[] values) throws ColladaException {
        for (double value : values) {
            if (!Double.isFinite(value)) {
                throw document.error(element, "holds a number that is not finite");
            }
        }
        return values;
    }

    /** The rotation about an axis (of any length but zero) by an angle in radians; the identity about no axis. */
    static double[] rotation(double x, double y, double z, double angle) {
        double length = Math.sqrt(x * x + y * y + z * z);
        if (!(length > 0)) {
            return identity();
        }
        double ux = x / length;
        double uy = y / length;
        double uz = z / length;
        double c = Math.cos(angle);
        double s = Math.sin(angle);
        double t = 1 - c;
        return new double[] {
            t * ux * ux + c, t * ux * uy - s * uz, t * ux * uz + s * uy, 0,
            t * ux * uy + s * uz, t * uy * uy + c, t * uy * uz - s * ux, 0,
            t * ux * uz - s * uy, t * uy * uz + s * ux, t * uz * uz + c, 0,
            0, 0, 0, 1};
    }

    /** A camera-style placement: at the eye, its -z towards the point looked at, its y towards up. */
    private static double[] lookAt(double[] v) {
        double[] z = unit(v[0] - v[3], v[1] - v[4], v[2] - v[5]);
        double[] x = z == null ? null : unit(v[7] * z[2] - v[8] * z[1], v[8] * z[0] - v[6] * z[2],
                v[6] * z[1] - v[7] * z[0]);
        if (x == null) {
            return identity();
        }
        double[] y = {z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]};
        return new double[] {x[0], y[0], z[0], v[0], x[1], y[1], z[1], v[1], x[2], y[2], z[2], v[2], 0, 0, 0, 1};
    }

    private static double[] unit(double x, double y, double z) {
        double length = Math.sqrt(x * x + y * y + z * z);
        return length > 0 && Double.isFinite(length) ? new double[] {x / length, y / length, z / length} : null;
    }

    /** @return the determinant of the matrix's upper-left 3 × 3 part */
    static double determinant(double[] m) {
        return m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8])
                + m[2] * (m[4] * m[9] - m[5] * m[8]);
    }

    /**
     * What turns normals (row-major 3 × 3): the cofactors of the upper-left part, the inverse transpose times the
     * determinant, with the determinant's sign taken off so that a mirrored normal still points out. Unlike the
     * inverse it exists for a flattening scale too.
     */
    static double[] normalMatrix(double[] m) {
        double sign = determinant(m) < 0 ? -1 : 1;
        double[] cofactors = {
            m[5] * m[10] - m[6] * m[9], m[6] * m[8] - m[4] * m[10], m[4] * m[9] - m[5] * m[8],
            m[2] * m[9] - m[1] * m[10], m[0] * m[10] - m[2] * m[8], m[1] * m[8] - m[0] * m[9],
            m[1] * m[6] - m[2] * m[5], m[2] * m[4] - m[0] * m[6], m[0] * m[5] - m[1] * m[4]};
        for (int i = 0; i < cofactors.length; i++) {
            cofactors[i] *= sign;
        }
        return cofactors;
    }
}
