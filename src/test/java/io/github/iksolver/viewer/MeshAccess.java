package io.github.iksolver.viewer;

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
}
