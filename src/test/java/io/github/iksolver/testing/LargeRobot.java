package io.github.iksolver.testing;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Writes a deterministic Z-up robot for the viewer's benchmarks: a chain of links, each drawn
 * with its own binary STL of a finely tessellated, gently bulging tube (so its triangles are
 * small and many, as CAD exports are), in a package folder with a package.xml.
 */
public final class LargeRobot {
    private LargeRobot() {
    }

    /**
     * Writes {@code links} links of {@code trianglesPerLink} triangles each (a multiple of 200)
     * under {@code folder}; returns the URDF. Each STL is {@code 84 + 50 · trianglesPerLink} bytes.
     */
    public static Path write(Path folder, int links, int trianglesPerLink) throws IOException {
        Path meshes = folder.resolve("large_robot/meshes");
        Path urdfFolder = folder.resolve("large_robot/urdf");
        Files.createDirectories(meshes);
        Files.createDirectories(urdfFolder);
        Files.writeString(folder.resolve("large_robot/package.xml"), "<package><name>large_robot</name></package>\n");
        double length = 0.9 / links;
        StringBuilder urdf = new StringBuilder("<?xml version=\"1.0\"?>\n<robot name=\"large_robot\">\n");
        for (int i = 0; i < links; i++) {
            writeTube(meshes.resolve("link" + i + ".stl"), 0.05 - 0.03 * i / links, length, trianglesPerLink);
            urdf.append("<link name=\"link").append(i).append(
                    "\"><visual><geometry><mesh filename=\"package://large_robot/meshes/link")
                    .append(i).append(".stl\"/></geometry><material name=\"m").append(i).append("\"><color rgba=\"")
                    .append(0.3 + 0.6 * i / links).append(" 0.5 ").append(0.9 - 0.6
                            * i / links).append(" 1\"/></material>")
                    .append("</visual></link>\n");
            if (i > 0) {
                urdf.append("<joint name=\"joint").append(i).append("\" type=\"revolute\"><parent link=\"link").append(
                        i - 1)
                        .append("\"/><child link=\"link").append(i).append("\"/><origin xyz=\"0 0 ")
                        .append(i == 1 ? 0.1 : length).append("\"/><axis xyz=\"").append(i % 2 == 0 ? "0 0 1" : "0 1 0")
                        .append("\"/><limit lower=\"-2.5\" upper=\"2.5\" effort=\"1\" velocity=\"1\"/></joint>\n");
            }
        }
        urdf.append("<link name=\"tool0\"/><joint name=\"tool\" type=\"fixed\"><parent link=\"link").append(links - 1)
                .append("\"/><child link=\"tool0\"/><origin xyz=\"0 0 ").append(length).append(
                        "\"/></joint>\n</robot>\n");
        Path file = urdfFolder.resolve("large_robot.urdf");
        Files.writeString(file, urdf.toString());
        return file;
    }

    /**
     * A tube along z from 0 to {@code length}, bulging in the middle: {@code triangles / 200} rings of 100 segments.
     */
    private static void writeTube(Path file, double radius, double length, int triangles) throws IOException {
        int segments = 100;
        int rings = triangles / (2 * segments);
        ByteBuffer record = ByteBuffer.allocate(50).order(ByteOrder.LITTLE_ENDIAN);
        try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(file), 1 << 16)) {
            byte[] header = new byte[80];
            byte[] text = "large_robot benchmark tube".getBytes(StandardCharsets.US_ASCII);
            System.arraycopy(text, 0, header, 0, text.length);
            out.write(header);
            out.write(ByteBuffer.allocate(4).order(ByteOrder.LITTLE_ENDIAN).putInt(rings * segments * 2).array());
            for (int r = 0; r < rings; r++) {
                for (int s = 0; s < segments; s++) {
                    double[] a = tube(radius, length, r, s, rings, segments);
                    double[] b = tube(radius, length, r, s + 1, rings, segments);
                    double[] c = tube(radius, length, r + 1, s + 1, rings, segments);
                    double[] d = tube(radius, length, r + 1, s, rings, segments);
                    triangle(out, record, a, b, c);
                    triangle(out, record, a, c, d);
                }
            }
        }
    }

    private static double[] tube(double radius, double length, int ring, int segment, int rings, int segments) {
        double t = (double) ring / rings;
        double angle = 2 * Math.PI * segment / segments;
        double r = radius * (1 + 0.25 * Math.sin(Math.PI * t));
        return new double[] {r * Math.cos(angle), r * Math.sin(angle), t * length};
    }

    private static void triangle(OutputStream out, ByteBuffer record, double[] a, double[] b, double[] c)
            throws IOException {
        record.clear();
        record.putFloat(0).putFloat(0).putFloat(0);
        for (double[] v : new double[][] {a, b, c}) {
            record.putFloat((float) v[0]).putFloat((float) v[1]).putFloat((float) v[2]);
        }
        record.putShort((short) 0);
        out.write(record.array());
    }
}
