package io.github.iksolver.viewer;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.viewer.projection.Matrices;

/**
 * Transforms and lights meshes, lines and points in world space and hands them to a
 * {@link Rasterizer}. Gouraud shading: ambient, diffuse and Blinn-Phong specular light from one
 * directional light toward (10, 10, 10), as the original scene had, computed per vertex, with
 * OpenGL's default infinite viewer (the original's fixed-function light): one half vector for a
 * whole mesh, so a vertex costs no square root.
 */
final class Renderer {
    private static final float AMBIENT = 0.22f;
    private static final float DIFFUSE = 0.72f;
    private static final float SPECULAR = 0.35f;
    private static final float LIGHT_X = (float) (1 / Math.sqrt(3));
    private static final float LIGHT_Y = LIGHT_X;
    private static final float LIGHT_Z = LIGHT_X;
    /** Lines lie on surfaces (the grid on the floor), so they count this much nearer. */
    static final float LINE_BIAS = 2e-6f;
    /** Markers must show even where a surface passes through them. */
    static final float MARKER_BIAS = 2e-3f;
    private static final int STRIDE = Rasterizer.STRIDE;

    private final Rasterizer rasterizer;
    private float[] vertices = new float[STRIDE * 64];
    private final float[] line = new float[2 * STRIDE];
    /** The current mesh's projection (16 floats), normal matrix (9) and half vector (3), for {@link #transform}. */
    private final float[] stage = new float[28];

    Renderer(FrameBuffer target) {
        this.rasterizer = new Rasterizer(target);
    }

    void setLineWidth(int width) {
        rasterizer.setLineWidth(width);
    }

    /**
     * @param model the mesh's model matrix, row-major
     * @param viewProjection projection · view, row-major
     * @param toEye the unit direction from the scene toward the eye, in world coordinates: the
     *     specular highlight is OpenGL's default, an infinite viewer's (one half vector a mesh)
     * @param colour the diffuse colour of every vertex (red, green, blue in [0, 1]), or null for the mesh's own
     */
    void drawMesh(Mesh mesh, double[] model, double[] viewProjection, double[] toEye, float[] colour) {
        int count = mesh.vertexCount();
        if (vertices.length < STRIDE * count) {
            vertices = new float[STRIDE * count];
        }
        double[] mvp = Matrices.multiply(viewProjection, model);
        double[] normalMatrix = Matrices.normalMatrix(model);
        // A rotation times an even scale (every rigid placement, every URDF scale "s s s") keeps
        // unit normals unit once the matrix is made orthonormal: then no vertex needs a square root.
        boolean orthonormal = makeOrthonormal(normalMatrix);
        float hx = (float) (LIGHT_X + toEye[0]);
        float hy = (float) (LIGHT_Y + toEye[1]);
        float hz = (float) (LIGHT_Z + toEye[2]);
        float hLength = (float) Math.sqrt(hx * hx + hy * hy + hz * hz);
        if (hLength > 0) {
            hx /= hLength;
            hy /= hLength;
            hz /= hLength;
        }
        for (int i = 0; i < 16; i++) {
            stage[i] = (float) mvp[i];
        }
        for (int i = 0; i < 9; i++) {
            stage[16 + i] = (float) normalMatrix[i];
        }
        stage[25] = hx;
        stage[26] = hy;
        stage[27] = hz;
        // A mirroring model (a negative mesh scale) turns every triangle's winding: turn it back,
        // so that back-face culling still drops the faces that face away.
        double determinant = model[0] * (model[5] * model[10] - model[6] * model[9])
                - model[1] * (model[4] * model[10] - model[6] * model[8])
                + model[2] * (model[4] * model[9] - model[5] * model[8]);
        int second = determinant < 0 ? 2 : 1;
        int third = determinant < 0 ? 1 : 2;
        // All vertices first, then the triangles. Transforming a block of vertices just before
        // the triangles that use it was tried, to keep them in the cache: it measured 20% slower.
        transform(mesh, 0, count, orthonormal, colour);
        int[] triangles = mesh.triangles();
        for (int t = 0; t < triangles.length; t += 3) {
            rasterizer.drawTriangle(vertices, triangles[t], triangles[t + second], triangles[t + third]);
        }
    }

    /** Transforms and lights vertices {@code [from, to)} by the matrices and half vector in {@link #stage}. */
    private void transform(Mesh mesh, int from, int to, boolean orthonormal, float[] colour) {
        float[] m = stage;
        float p0 = m[0], p1 = m[1], p2 = m[2], p3 = m[3], p4 = m[4], p5 = m[5], p6 = m[6], p7 = m[7];
        float p8 = m[8], p9 = m[9], p10 = m[10], p11 = m[11], p12 = m[12], p13 = m[13], p14 = m[14], p15 = m[15];
        float n0 = m[16], n1 = m[17], n2 = m[18], n3 = m[19], n4 = m[20], n5 = m[21], n6 = m[22], n7 = m[23];
        float n8 = m[24];
        float hx = m[25], hy = m[26], hz = m[27];
        float[] p = mesh.positions();
        float[] n = mesh.normals();
        float[] c = colour == null ? mesh.colours() : null;
        float kr = colour == null ? 0 : colour[0];
        float kg = colour == null ? 0 : colour[1];
        float kb = colour == null ? 0 : colour[2];
        float[] out = vertices;
        for (int i = from; i < to; i++) {
            int o = 3 * i;
            float x = p[o];
            float y = p[o + 1];
            float z = p[o + 2];
            int v = STRIDE * i;
            out[v] = p0 * x + p1 * y + p2 * z + p3;
            out[v + 1] = p4 * x + p5 * y + p6 * z + p7;
            out[v + 2] = p8 * x + p9 * y + p10 * z + p11;
            out[v + 3] = p12 * x + p13 * y + p14 * z + p15;
            float ux = n[o];
            float uy = n[o + 1];
            float uz = n[o + 2];
            float nx = n0 * ux + n1 * uy + n2 * uz;
            float ny = n3 * ux + n4 * uy + n5 * uz;
            float nz = n6 * ux + n7 * uy + n8 * uz;
            if (!orthonormal) {
                float length = (float) Math.sqrt(nx * nx + ny * ny + nz * nz);
                if (length > 0) {
                    nx /= length;
                    ny /= length;
                    nz /= length;
                }
            }
            if (c != null) {
                light(out, v + 4, nx, ny, nz, hx, hy, hz, c[o], c[o + 1], c[o + 2]);
            } else {
                light(out, v + 4, nx, ny, nz, hx, hy, hz, kr, kg, kb);
            }
        }
    }

    /**
     * Scales a 3 × 3 matrix to orthonormal if it is a rotation times an even scale (its columns
     * orthogonal and of one length, to a part in 10⁵); returns whether it was.
     */
    private static boolean makeOrthonormal(double[] m) {
        double a = m[0] * m[0] + m[3] * m[3] + m[6] * m[6];
        double b = m[1] * m[1] + m[4] * m[4] + m[7] * m[7];
        double c = m[2] * m[2] + m[5] * m[5] + m[8] * m[8];
        double ab = m[0] * m[1] + m[3] * m[4] + m[6] * m[7];
        double bc = m[1] * m[2] + m[4] * m[5] + m[7] * m[8];
        double ca = m[2] * m[0] + m[5] * m[3] + m[8] * m[6];
        double tolerance = 1e-5 * a;
        if (!(a > 0) || Math.abs(a - b) > tolerance || Math.abs(a - c) > tolerance || Math.abs(ab) > tolerance
                || Math.abs(bc) > tolerance || Math.abs(ca) > tolerance) {
            return false;
        }
        double scale = 1 / Math.sqrt(a);
        for (int i = 0; i < 9; i++) {
            m[i] *= scale;
        }
        return true;
    }

    /**
     * Writes the lit colour of a surface point with unit normal n, of diffuse colour k, for the
     * unit half vector h between the light and the eye.
     */
    private static void light(float[] out, int o, float nx, float ny, float nz, float hx, float hy, float hz,
                              float kr, float kg, float kb) {
        float diffuse = Math.max(0, nx * LIGHT_X + ny * LIGHT_Y + nz * LIGHT_Z);
        float specular = 0;
        if (diffuse > 0) {
            float cosine = Math.max(0, nx * hx + ny * hy + nz * hz);
            // cosine^32 by five squarings.
            float power = cosine * cosine;
            power *= power;
            power *= power;
            power *= power;
            power *= power;
            specular = SPECULAR * power;
        }
        float shade = AMBIENT + DIFFUSE * diffuse;
        out[o] = kr * shade + specular;
        out[o + 1] = kg * shade + specular;
        out[o + 2] = kb * shade + specular;
    }

    void drawLine(double[] viewProjection, Point3Df a, Point3Df b, int rgb, float depthBias) {
        toClip(viewProjection, a, rgb, line, 0);
        toClip(viewProjection, b, rgb, line, STRIDE);
        rasterizer.drawLine(line, 0, 1, depthBias);
    }

    void drawPoint(double[] viewProjection, Point3Df p, int rgb, int size, float depthBias) {
        toClip(viewProjection, p, rgb, line, 0);
        rasterizer.drawPoint(line, 0, size, depthBias);
    }

    private static void toClip(double[] viewProjection, Point3Df p, int rgb, float[] out, int o) {
        double x = p.getX();
        double y = p.getY();
        double z = p.getZ();
        for (int row = 0; row < 4; row++) {
            out[o + row] = (float) (viewProjection[4 * row] * x + viewProjection[4 * row + 1] * y
                    + viewProjection[4 * row + 2] * z + viewProjection[4 * row + 3]);
        }
        out[o + 4] = (rgb >> 16 & 255) / 255f;
        out[o + 5] = (rgb >> 8 & 255) / 255f;
        out[o + 6] = (rgb & 255) / 255f;
    }
}
