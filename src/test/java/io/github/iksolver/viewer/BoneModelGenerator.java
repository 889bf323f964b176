package io.github.iksolver.viewer;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Writes {@code assets/Bone.obj}, our own bone model: a ball joint of radius 0.12 at the origin
 * and a body tapering along +X to unit length, with normals. {@code BoneAssetTest} checks that
 * the committed asset is what this program writes.
 *
 * <p>Run: {@code java -cp target/test-classes io.github.iksolver.viewer.BoneModelGenerator assets/Bone.obj}
 */
public final class BoneModelGenerator {
    static final double BALL_RADIUS = 0.12;
    private static final int STACKS = 10;
    private static final int SLICES = 16;
    private static final double BODY_START = 0.09;
    private static final double BODY_START_RADIUS = 0.075;
    private static final double BODY_END_RADIUS = 0.02;

    private final List<double[]> vertices = new ArrayList<>();
    private final List<int[]> faces = new ArrayList<>();

    private BoneModelGenerator() {
    }

    public static void main(String[] args) throws IOException {
        Path out = Path.of(args.length > 0 ? args[0] : "assets/Bone.obj");
        Files.writeString(out, generate(), StandardCharsets.US_ASCII);
    }

    static String generate() {
        BoneModelGenerator model = new BoneModelGenerator();
        model.ball();
        model.body();
        return model.format();
    }

    /** Adds a vertex {x, y, z, nx, ny, nz}; returns its 1-based index. */
    private int vertex(double x, double y, double z, double nx, double ny, double nz) {
        double length = Math.sqrt(nx * nx + ny * ny + nz * nz);
        vertices.add(new double[] {x, y, z, nx / length, ny / length, nz / length});
        return vertices.size();
    }

    /** Adds a face, wound counter-clockwise seen from outside (along the first corner's normal). */
    private void face(int... corners) {
        double[] a = vertices.get(corners[0] - 1);
        double[] b = vertices.get(corners[1] - 1);
        double[] c = vertices.get(corners[2] - 1);
        double nx = (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]);
        double ny = (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]);
        double nz = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        double outward = nx * (a[3] + b[3] + c[3]) + ny * (a[4] + b[4] + c[4]) + nz * (a[5] + b[5] + c[5]);
        if (outward < 0) {
            for (int i = 0, j = corners.length - 1; i < j; i++, j--) {
                int held = corners[i];
                corners[i] = corners[j];
                corners[j] = held;
            }
        }
        faces.add(corners);
    }

    /** A UV sphere with its poles on the x axis. */
    private void ball() {
        int north = vertex(BALL_RADIUS, 0, 0, 1, 0, 0);
        int[][] ring = new int[STACKS - 1][SLICES];
        for (int i = 1; i < STACKS; i++) {
            double theta = Math.PI * i / STACKS;
            for (int j = 0; j < SLICES; j++) {
                double phi = 2 * Math.PI * j / SLICES;
                double nx = Math.cos(theta);
                double ny = Math.sin(theta) * Math.cos(phi);
                double nz = Math.sin(theta) * Math.sin(phi);
                ring[i - 1][j] = vertex(BALL_RADIUS * nx, BALL_RADIUS * ny, BALL_RADIUS * nz, nx, ny, nz);
            }
        }
        int south = vertex(-BALL_RADIUS, 0, 0, -1, 0, 0);
        for (int j = 0; j < SLICES; j++) {
            int next = (j + 1) % SLICES;
            face(north, ring[0][j], ring[0][next]);
            for (int i = 0; i + 1 < STACKS - 1; i++) {
                face(ring[i][j], ring[i + 1][j], ring[i + 1][next], ring[i][next]);
            }
            face(south, ring[STACKS - 2][next], ring[STACKS - 2][j]);
        }
    }

    /** A tapered sixteen-sided frustum from the ball to x = 1, closed at the end. */
    private void body() {
        double slope = (BODY_START_RADIUS - BODY_END_RADIUS) / (1 - BODY_START);
        int[] start = new int[SLICES];
        int[] end = new int[SLICES];
        int[] cap = new int[SLICES];
        for (int j = 0; j < SLICES; j++) {
            double phi = 2 * Math.PI * j / SLICES;
            double cy = Math.cos(phi);
            double cz = Math.sin(phi);
            start[j] = vertex(BODY_START, BODY_START_RADIUS * cy, BODY_START_RADIUS * cz, slope, cy, cz);
            end[j] = vertex(1, BODY_END_RADIUS * cy, BODY_END_RADIUS * cz, slope, cy, cz);
            cap[j] = vertex(1, BODY_END_RADIUS * cy, BODY_END_RADIUS * cz, 1, 0, 0);
        }
        int tip = vertex(1, 0, 0, 1, 0, 0);
        for (int j = 0; j < SLICES; j++) {
            int next = (j + 1) % SLICES;
            face(start[j], start[next], end[next], end[j]);
            face(tip, cap[j], cap[next]);
        }
    }

    private String format() {
        StringBuilder obj = new StringBuilder();
        obj.append("# Bone.obj: iksolver's bone model, written by BoneModelGenerator.\n")
                .append("# A ball joint of radius ").append(BALL_RADIUS)
                .append(" at the origin and a body tapering along +X to x = 1.\n")
                .append("mtllib Bone.mtl\no bone\nusemtl bone\ns off\n");
        for (double[] v : vertices) {
            obj.append(String.format(Locale.ROOT, "v %.6f %.6f %.6f%n", v[0], v[1], v[2]));
        }
        for (double[] v : vertices) {
            obj.append(String.format(Locale.ROOT, "vn %.6f %.6f %.6f%n", v[3], v[4], v[5]));
        }
        for (int[] face : faces) {
            obj.append('f');
            for (int corner : face) {
                obj.append(' ').append(corner).append("//").append(corner);
            }
            obj.append('\n');
        }
        return obj.toString().replace(System.lineSeparator(), "\n");
    }
}
