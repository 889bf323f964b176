package io.github.iksolver.testing;

import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

/** Writes a large, deterministic OBJ: a wavy square grid with positions, texture coordinates, normals and quads. */
public final class LargeObj {
    private LargeObj() {
    }

    /** Writes a grid of about {@code bytes} bytes and returns the file's real size. */
    public static long write(Path file, long bytes) throws IOException {
        // A grid point costs about 164 bytes (a v, a vt and a vn line and one quad); dividing by 160
        // errs on the large side, so the file is at least the size asked.
        int side = (int) Math.sqrt(bytes / 160.0);
        try (BufferedWriter out = Files.newBufferedWriter(file, StandardCharsets.US_ASCII)) {
            out.write("# a generated benchmark grid\no grid\ns 1\n");
            for (int i = 0; i < side; i++) {
                for (int j = 0; j < side; j++) {
                    double x = (double) i / side * 10 - 5;
                    double z = (double) j / side * 10 - 5;
                    double y = 0.3 * Math.sin(x * 1.7) * Math.cos(z * 1.3);
                    out.write(String.format(Locale.ROOT, "v %.6f %.6f %.6f%nvt %.6f %.6f%nvn %.6f %.6f %.6f%n",
                            x, y, z, (double) i / side, (double) j / side, -0.1 * Math.cos(x), 1.0, 0.1 * Math.sin(z)));
                }
            }
            for (int i = 0; i + 1 < side; i++) {
                for (int j = 0; j + 1 < side; j++) {
                    int a = i * side + j + 1;
                    int b = a + side;
                    out.write("f " + a + '/' + a + '/' + a + ' ' + (a + 1) + '/' + (a + 1) + '/' + (a + 1) + ' '
                            + (b + 1) + '/' + (b + 1) + '/' + (b + 1) + ' ' + b + '/' + b + '/' + b + '\n');
                }
            }
        }
        return Files.size(file);
    }
}
