package io.github.iksolver.viewer.app;

import io.github.iksolver.viewer.Mesh;

/**
 * The URDF primitives as unit meshes, made once and shared: a cube of edge 1, a cylinder of
 * radius 1 and length 1 about z, and a sphere of radius 1, all centred on the origin. A shape
 * scales them to its size in its placement (the renderer transforms normals by the inverse
 * transpose, so a stretched box stays lit right).
 */
public final class Primitives {
    /** Segments around a cylinder and a sphere: smooth enough at robot sizes on screen. */
    static final int SEGMENTS = 32;
    static final int STACKS = 16;

    static final Mesh CUBE = cube();
    static final Mesh CYLINDER = cylinder(SEGMENTS);
    static final Mesh SPHERE = sphere(SEGMENTS, STACKS);

    private Primitives() {
    }

    /** Four corners a face, not shared with the next face, so that the smooth normals are the faces'. */
    private static Mesh cube() {
        float[] p = new float[6 * 4 * 3];
        int[] t = new int[6 * 6];
        int v = 0;
        int k = 0;
        for (int axis = 0; axis < 3; axis++) {
            for (int sign = -1; sign <= 1; sign += 2) {
                int u = (axis + 1) % 3;
                int w = (axis + 2) % 3;
                int first = v / 3;
                float[][] corners = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
                for (float[] c : corners) {
                    p[v + axis] = 0.5f * sign;
                    // Counter-clockwise seen from outside: swap the in-plane axes on the negative side.
                    p[v + u] = 0.5f * (sign > 0 ? c[0] : c[1]);
                    p[v + w] = 0.5f * (sign > 0 ? c[1] : c[0]);
                    v += 3;
                }
                int[] quad = {0, 1, 2, 0, 2, 3};
                for (int q : quad) {
                    t[k++] = first + q;
                }
            }
        }
        return Mesh.fromTriangles(p, t);
    }

    /** The side shares its corners around (smooth); each cap has its own centre and rim (flat). */
    private static Mesh cylinder(int segments) {
        float[] p = new float[3 * (4 * segments + 2)];
        int[] t = new int[3 * 4 * segments];
        for (int i = 0; i < segments; i++) {
            double angle = 2 * Math.PI * i / segments;
            float x = (float) Math.cos(angle);
            float y = (float) Math.sin(angle);
            for (int ring = 0; ring < 4; ring++) {
                int o = 3 * (ring * segments + i);
                p[o] = x;
                p[o + 1] = y;
                p[o + 2] = ring % 2 == 0 ? -0.5f : 0.5f;
            }
        }
        int bottomCentre = 4 * segments;
        int topCentre = bottomCentre + 1;
        p[3 * bottomCentre + 2] = -0.5f;
        p[3 * topCentre + 2] = 0.5f;
        int k = 0;
        for (int i = 0; i < segments; i++) {
            int next = (i + 1) % segments;
            int b0 = i;
            int t0 = segments + i;
            int b1 = next;
            int t1 = segments + next;
            t[k++] = b0; t[k++] = b1; t[k++] = t1;
            t[k++] = b0; t[k++] = t1; t[k++] = t0;
            t[k++] = bottomCentre; t[k++] = 2 * segments + next; t[k++] = 2 * segments + i;
            t[k++] = topCentre; t[k++] = 3 * segments + i; t[k++] = 3 * segments + next;
        }
        return Mesh.fromTriangles(p, t);
    }

    /** A UV sphere of radius 1 about z with {@code 2 · slices · (stacks - 1)} triangles. */
    static Mesh sphere(int slices, int stacks) {
        float[] p = new float[3 * (slices * (stacks - 1) + 2)];
        int v = 0;
        for (int i = 1; i < stacks; i++) {
            double theta = Math.PI * i / stacks;
            for (int j = 0; j < slices; j++) {
                double phi = 2 * Math.PI * j / slices;
                p[v++] = (float) (Math.sin(theta) * Math.cos(phi));
                p[v++] = (float) (Math.sin(theta) * Math.sin(phi));
                p[v++] = (float) Math.cos(theta);
            }
        }
        int north = v / 3;
        p[v + 2] = 1;
        int south = north + 1;
        p[v + 5] = -1;
        int[] t = new int[3 * 2 * slices * (stacks - 1)];
        int k = 0;
        for (int j = 0; j < slices; j++) {
            int next = (j + 1) % slices;
            t[k++] = north; t[k++] = j; t[k++] = next;
            for (int i = 0; i + 2 < stacks; i++) {
                int a = i * slices + j;
                int b = i * slices + next;
                int c = (i + 1) * slices + j;
                int d = (i + 1) * slices + next;
                t[k++] = a; t[k++] = c; t[k++] = d;
                t[k++] = a; t[k++] = d; t[k++] = b;
            }
            int last = (stacks - 2) * slices;
            t[k++] = south; t[k++] = last + next; t[k++] = last + j;
        }
        return Mesh.fromTriangles(p, java.util.Arrays.copyOf(t, k));
    }
}
