package io.github.iksolver.viewer;

import io.github.iksolver.math.Point3Df;

/**
 * Transforms and lights meshes, lines and points in world space and hands them to a
 * {@link Rasterizer}. Gouraud shading: ambient, diffuse and Blinn-Phong specular light from one
 * directional light toward (10, 10, 10), as the original scene had, computed per vertex.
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

    Renderer(FrameBuffer target) {
        this.rasterizer = new Rasterizer(target);
    }

    void setLineWidth(int width) {
        rasterizer.setLineWidth(width);
    }

    /**
     * @param model the mesh's model matrix, row-major
     * @param viewProjection projection · view, row-major
     * @param eye the eye position in world coordinates, for specular light
     * @param colour the diffuse colour of every vertex (red, green, blue in [0, 1]), or null for the mesh's own
     */
    void drawMesh(Mesh mesh, double[] model, double[] viewProjection, double[] eye, float[] colour) {
        int count = mesh.vertexCount();
        if (vertices.length < STRIDE * count) {
            vertices = new float[STRIDE * count];
        }
        double[] mvp = Matrices.multiply(viewProjection, model);
        double[] normalMatrix = Matrices.normalMatrix(model);
        float[] p = mesh.positions();
        float[] n = mesh.normals();
        float[] c = mesh.colours();
        float kr = colour == null ? 0 : colour[0];
        float kg = colour == null ? 0 : colour[1];
        float kb = colour == null ? 0 : colour[2];
        float m0 = (float) model[0], m1 = (float) model[1], m2 = (float) model[2], m3 = (float) model[3];
        float m4 = (float) model[4], m5 = (float) model[5], m6 = (float) model[6], m7 = (float) model[7];
        float m8 = (float) model[8], m9 = (float) model[9], m10 = (float) model[10], m11 = (float) model[11];
        float ex = (float) eye[0];
        float ey = (float) eye[1];
        float ez = (float) eye[2];
        for (int i = 0; i < count; i++) {
            int o = 3 * i;
            float x = p[o];
            float y = p[o + 1];
            float z = p[o + 2];
            int v = STRIDE * i;
            for (int row = 0; row < 4; row++) {
                vertices[v + row] = (float) (mvp[4 * row] * x + mvp[4 * row + 1] * y + mvp[4 * row + 2] * z
                        + mvp[4 * row + 3]);
            }
            float wx = m0 * x + m1 * y + m2 * z + m3;
            float wy = m4 * x + m5 * y + m6 * z + m7;
            float wz = m8 * x + m9 * y + m10 * z + m11;
            float nx = (float) (normalMatrix[0] * n[o] + normalMatrix[1] * n[o + 1] + normalMatrix[2] * n[o + 2]);
            float ny = (float) (normalMatrix[3] * n[o] + normalMatrix[4] * n[o + 1] + normalMatrix[5] * n[o + 2]);
            float nz = (float) (normalMatrix[6] * n[o] + normalMatrix[7] * n[o + 1] + normalMatrix[8] * n[o + 2]);
            if (colour == null) {
                light(vertices, v + 4, nx, ny, nz, ex - wx, ey - wy, ez - wz, c[o], c[o + 1], c[o + 2]);
            } else {
                light(vertices, v + 4, nx, ny, nz, ex - wx, ey - wy, ez - wz, kr, kg, kb);
            }
        }
        int[] triangles = mesh.triangles();
        // A mirroring model (a negative mesh scale) turns every triangle's winding: turn it back,
        // so that back-face culling still drops the faces that face away.
        boolean mirrored = m0 * (m5 * m10 - m6 * m9) - m1 * (m4 * m10 - m6 * m8) + m2 * (m4 * m9 - m5 * m8) < 0;
        int second = mirrored ? 2 : 1;
        int third = mirrored ? 1 : 2;
        for (int t = 0; t < triangles.length; t += 3) {
            rasterizer.drawTriangle(vertices, triangles[t], triangles[t + second], triangles[t + third]);
        }
    }

    /** Writes the lit colour of a surface point with normal n, seen along v (toward the eye), of diffuse colour k. */
    private static void light(float[] out, int o, float nx, float ny, float nz, float vx, float vy, float vz,
                              float kr, float kg, float kb) {
        float nLength = (float) Math.sqrt(nx * nx + ny * ny + nz * nz);
        if (nLength > 0) {
            nx /= nLength;
            ny /= nLength;
            nz /= nLength;
        }
        float diffuse = Math.max(0, nx * LIGHT_X + ny * LIGHT_Y + nz * LIGHT_Z);
        float specular = 0;
        if (diffuse > 0) {
            float vLength = (float) Math.sqrt(vx * vx + vy * vy + vz * vz);
            float hx = LIGHT_X + (vLength > 0 ? vx / vLength : 0);
            float hy = LIGHT_Y + (vLength > 0 ? vy / vLength : 0);
            float hz = LIGHT_Z + (vLength > 0 ? vz / vLength : 0);
            float hLength = (float) Math.sqrt(hx * hx + hy * hy + hz * hz);
            float cosine = hLength > 0 ? Math.max(0, (nx * hx + ny * hy + nz * hz) / hLength) : 0;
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
