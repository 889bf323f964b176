package io.github.iksolver.viewer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * What the application's tests read of a mesh beyond its public face: its drawing arrays. The
 * API keeps them package-private (a mesh is drawn, not edited); tests of the scenes and shapes,
 * which live beside the classes they test, come here for them.
 */
public final class MeshAccess {
    private MeshAccess() {
    }

    /** @return the mesh's vertex positions, x, y, z a vertex */
    public static float[] positions(Mesh mesh) {
        return mesh.positions();
    }

    /** @return the mesh's triangles, three vertex indices each */
    public static int[] triangles(Mesh mesh) {
        return mesh.triangles();
    }

    /** Asserts that every triangle's winding faces away from the centre given: its front is outside. */
    public static void assertTurnedOutwards(Mesh mesh, double cx, double cy, double cz) {
        float[] p = mesh.positions();
        int[] t = mesh.triangles();
        for (int i = 0; i < t.length; i += 3) {
            double[] a = {p[3 * t[i]], p[3 * t[i] + 1], p[3 * t[i] + 2]};
            double[] b = {p[3 * t[i + 1]], p[3 * t[i + 1] + 1], p[3 * t[i + 1] + 2]};
            double[] c = {p[3 * t[i + 2]], p[3 * t[i + 2] + 1], p[3 * t[i + 2] + 2]};
            double[] u = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
            double[] v = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
            double[] n = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
            double outward = n[0] * ((a[0] + b[0] + c[0]) / 3 - cx) + n[1] * ((a[1] + b[1] + c[1]) / 3 - cy)
                    + n[2] * ((a[2] + b[2] + c[2]) / 3 - cz);
            assertTrue(outward > 0, mesh + " triangle " + i / 3 + " faces inwards");
        }
    }

    /**
     * Asserts that a mesh is safe to draw, whatever file it came from: every position, normal and colour finite,
     * normals of unit length, every triangle's indices in range.
     */
    public static void assertSafeToDraw(Mesh mesh) {
        float[] positions = mesh.positions();
        float[] normals = mesh.normals();
        float[] colours = mesh.colours();
        for (int i = 0; i < positions.length; i++) {
            assertTrue(Float.isFinite(positions[i]) && Float.isFinite(normals[i]) && Float.isFinite(colours[i]),
                    "finite at " + i);
        }
        for (int v = 0; v < mesh.vertexCount(); v++) {
            double length = Math.sqrt(normals[3 * v] * normals[3 * v] + normals[3 * v + 1] * normals[3 * v + 1]
                    + normals[3 * v + 2] * normals[3 * v + 2]);
            assertTrue(Math.abs(length - 1) < 1e-5, "unit normal at " + v + ": " + length);
        }
        for (int index : mesh.triangles()) {
            assertTrue(index >= 0 && index < mesh.vertexCount(), "triangle index " + index + " of "
                    + mesh.vertexCount());
        }
        assertEquals(3 * mesh.triangleCount(), mesh.triangles().length);
    }
}
