package io.github.iksolver.testing;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;

/** STL files made byte by byte, for the readers' and the robot viewer's tests. */
public final class StlFiles {
    private StlFiles() {
    }

    /** A binary STL of {@code triangles} copies of one triangle, with the given header text. */
    public static byte[] binary(String header, int triangles, float[] corners) {
        ByteBuffer buffer = ByteBuffer.allocate(84 + 50 * triangles).order(ByteOrder.LITTLE_ENDIAN);
        byte[] text = header.getBytes(StandardCharsets.US_ASCII);
        buffer.put(text, 0, Math.min(80, text.length));
        buffer.position(80);
        buffer.putInt(triangles);
        for (int t = 0; t < triangles; t++) {
            buffer.putFloat(0).putFloat(0).putFloat(0);
            for (int k = 0; k < 9; k++) {
                buffer.putFloat(corners[k] + t);
            }
            buffer.putShort((short) 0);
        }
        return buffer.array();
    }
}
