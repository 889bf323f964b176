package io.github.iksolver.viewer;

import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Point3Df;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Pixel facts on small buffers. With w = 1, a vertex lands at screen ((x + 1) W / 2, (1 - y) H / 2). */
class RasterizerTest {
    private static final int SIZE = 40;
    private static final int RED = 0xFF0000;
    private static final int GREEN = 0x00FF00;

    /** A vertex at screen position (sx, sy) of a SIZE × SIZE buffer, with depth z and colour rgb. */
    private static float[] at(double sx, double sy, double z, int rgb) {
        return new float[] {(float) (sx * 2 / SIZE - 1), (float) (1 - sy * 2 / SIZE), (float) z, 1,
            (rgb >> 16 & 255) / 255f, (rgb >> 8 & 255) / 255f, (rgb & 255) / 255f};
    }

    private static int count(FrameBuffer buffer, int rgb) {
        int n = 0;
        for (int y = 0; y < buffer.getHeight(); y++) {
            for (int x = 0; x < buffer.getWidth(); x++) {
                if (buffer.getPixel(x, y) == rgb) {
                    n++;
                }
            }
        }
        return n;
    }

    @Test
    void coversPixelsInsideAndNotOutside() {
        FrameBuffer buffer = new FrameBuffer(SIZE, SIZE);
        // Counter-clockwise with y up is clockwise-looking on a y-down screen: (5,5), (5,35), (35,5).
        new Rasterizer(buffer).drawTriangle(at(5, 5, 0, RED), at(5, 35, 0, RED), at(35, 5, 0, RED));
        assertEquals(RED, buffer.getPixel(10, 10));
        assertEquals(RED, buffer.getPixel(5, 5));
        assertEquals(RED, buffer.getPixel(28, 5));
        assertEquals(0, buffer.getPixel(30, 30));
        assertEquals(0, buffer.getPixel(4, 10));
        assertEquals(0, buffer.getPixel(10, 4));
        // Pixel centres with x + y < 40 - 1 inside the right angle at (5, 5): a staircase of 30 rows.
        int expected = 0;
        for (int y = 5; y < 35; y++) {
            for (int x = 5; x < 35; x++) {
                double cx = x + 0.5;
                double cy = y + 0.5;
                if (cx + cy < 40) {
                    expected++;
                }
            }
        }
        assertEquals(expected, count(buffer, RED));
    }

    @Test
    void backFacesAreCulledUnlessCullingIsOff() {
        FrameBuffer buffer = new FrameBuffer(SIZE, SIZE);
        Rasterizer rasterizer = new Rasterizer(buffer);
        rasterizer.drawTriangle(at(5, 5, 0, RED), at(35, 5, 0, RED), at(5, 35, 0, RED));
        assertEquals(0, count(buffer, RED));
        rasterizer.setBackFaceCulling(false);
        rasterizer.drawTriangle(at(5, 5, 0, RED), at(35, 5, 0, RED), at(5, 35, 0, RED));
        assertEquals(RED, buffer.getPixel(10, 10));
    }

    @Test
    void aSharedEdgeThroughPixelCentresIsDrawnExactlyOnce() {
        // A square with corners on pixel centres, split along the diagonal through pixel centres.
        double lo = 10.5;
        double hi = 30.5;
        FrameBuffer first = new FrameBuffer(SIZE, SIZE);
        FrameBuffer second = new FrameBuffer(SIZE, SIZE);
        Rasterizer a = new Rasterizer(first);
        Rasterizer b = new Rasterizer(second);
        a.setBackFaceCulling(false);
        b.setBackFaceCulling(false);
        a.drawTriangle(at(lo, lo, 0, RED), at(hi, hi, 0, RED), at(hi, lo, 0, RED));
        b.drawTriangle(at(lo, lo, 0, GREEN), at(lo, hi, 0, GREEN), at(hi, hi, 0, GREEN));
        int union = 0;
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) {
                boolean inFirst = first.getPixel(x, y) == RED;
                boolean inSecond = second.getPixel(x, y) == GREEN;
                assertFalse(inFirst && inSecond, "pixel (" + x + ", " + y + ") drawn twice");
                boolean inSquare = x >= 10 && x < 30 && y >= 10 && y < 30;
                assertEquals(inSquare, inFirst || inSecond, "pixel (" + x + ", " + y + ")");
                union += inFirst || inSecond ? 1 : 0;
            }
        }
        // The top-left rule: centres on the left and top sides count, on the right and bottom do not.
        assertEquals(400, union);
    }

    @Test
    void theNearerTriangleWinsInEitherDrawOrder() {
        for (boolean nearFirst : new boolean[] {true, false}) {
            FrameBuffer buffer = new FrameBuffer(SIZE, SIZE);
            Rasterizer rasterizer = new Rasterizer(buffer);
            float[][] near = {at(2, 2, 0.2, RED), at(2, 38, 0.2, RED), at(38, 2, 0.2, RED)};
            float[][] far = {at(4, 4, 0.5, GREEN), at(4, 38, 0.5, GREEN), at(38, 4, 0.5, GREEN)};
            float[][][] order = nearFirst ? new float[][][] {near, far} : new float[][][] {far, near};
            for (float[][] t : order) {
                rasterizer.drawTriangle(t[0], t[1], t[2]);
            }
            assertEquals(RED, buffer.getPixel(10, 10), "near first: " + nearFirst);
            assertEquals(0.2f, buffer.getDepth(10, 10), 1e-6f);
        }
    }

    @Test
    void aDegenerateTriangleDrawsNothing() {
        FrameBuffer buffer = new FrameBuffer(SIZE, SIZE);
        Rasterizer rasterizer = new Rasterizer(buffer);
        rasterizer.setBackFaceCulling(false);
        rasterizer.drawTriangle(at(5, 5, 0, RED), at(20, 20, 0, RED), at(35, 35, 0, RED));
        rasterizer.drawTriangle(at(7, 9, 0, RED), at(7, 9, 0, RED), at(30, 2, 0, RED));
        rasterizer.drawTriangle(at(7.5, 9.5, 0, RED), at(7.5, 9.5, 0, RED), at(7.5, 9.5, 0, RED));
        assertEquals(0, count(buffer, RED));
    }

    /** Clip-space vertex of an eye-space point under the given projection. */
    private static float[] clip(Matrix4f projection, double x, double y, double z, float r, float g, float b) {
        float[] v = new float[Rasterizer.STRIDE];
        for (int row = 0; row < 4; row++) {
            v[row] = (float) (projection.get(row, 0) * x + projection.get(row, 1) * y + projection.get(row, 2) * z
                    + projection.get(row, 3));
        }
        v[4] = r;
        v[5] = g;
        v[6] = b;
        return v;
    }

    @Test
    void aTriangleCrossingTheNearPlaneIsClippedCleanly() {
        Matrix4f projection = Matrix4f.perspective((float) Math.toRadians(70), 1, 0.4f, 100);
        FrameBuffer buffer = new FrameBuffer(SIZE, SIZE);
        Rasterizer rasterizer = new Rasterizer(buffer);
        rasterizer.setBackFaceCulling(false);
        // A floor 1 below the eye, from 20 in front to 5 behind the eye.
        rasterizer.drawTriangle(clip(projection, -10, -1, -20, 1, 0, 0), clip(projection, 10, -1, -20, 1, 0, 0),
                clip(projection, 0, -1, 5, 1, 0, 0));
        int drawn = count(buffer, RED);
        assertTrue(drawn > 100, "drawn " + drawn);
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) {
                int pixel = buffer.getPixel(x, y);
                assertTrue(pixel == 0 || pixel == RED, "artefact colour " + Integer.toHexString(pixel));
                if (pixel == RED) {
                    assertTrue(y >= SIZE / 2, "the floor shows only below the horizon, not at row " + y);
                    float depth = buffer.getDepth(x, y);
                    assertTrue(depth >= -1 && depth <= 1, "depth " + depth);
                }
            }
        }
        // Straight down at the bottom centre: the floor is there (just past the near plane).
        assertEquals(RED, buffer.getPixel(SIZE / 2, SIZE - 1));
        assertEquals(0, buffer.getPixel(SIZE / 2, SIZE / 2 - 2));
    }

    @Test
    void colourIsInterpolatedPerspectiveCorrectly() {
        Matrix4f projection = Matrix4f.perspective((float) Math.toRadians(90), 1, 0.5f, 50);
        int size = 200;
        FrameBuffer buffer = new FrameBuffer(size, size);
        Rasterizer rasterizer = new Rasterizer(buffer);
        rasterizer.setBackFaceCulling(false);
        // A wall receding from z = -1 (black) to z = -9 (red), spanning x from -1 to 1... as two triangles.
        float[] nearLeft = clip(projection, -1, -1, -1, 0, 0, 0);
        float[] nearRight = clip(projection, 1, -1, -1, 0, 0, 0);
        float[] farLeft = clip(projection, -1, -1, -9, 1, 0, 0);
        float[] farRight = clip(projection, 1, -1, -9, 1, 0, 0);
        rasterizer.drawTriangle(nearLeft, nearRight, farRight);
        rasterizer.drawTriangle(nearLeft, farRight, farLeft);
        // The 3D midpoint (0, -1, -5) is half-way red; in screen space it sits far from half-way.
        Point3Df ndc = projection.transformPoint(new Point3Df(0, -1, -5));
        int px = (int) Math.floor((ndc.getX() + 1) / 2 * size);
        int py = (int) Math.floor((1 - ndc.getY()) / 2 * size);
        int red = buffer.getPixel(px, py) >> 16 & 255;
        assertEquals(128, red, 4, "perspective-correct midpoint colour");
    }

    @Test
    void linesAreDepthTestedAndPointsAreSquares() {
        FrameBuffer buffer = new FrameBuffer(SIZE, SIZE);
        Rasterizer rasterizer = new Rasterizer(buffer);
        rasterizer.drawTriangle(at(0, 0, 0.0, RED), at(0, 20, 0.0, RED), at(40, 0, 0.0, RED));
        rasterizer.drawLine(at(0.5, 5.5, 0.5, GREEN), at(39.5, 5.5, 0.5, GREEN), 0);
        assertEquals(RED, buffer.getPixel(5, 5), "the line is behind the triangle");
        rasterizer.drawLine(at(0.5, 30.5, 0.5, GREEN), at(39.5, 30.5, 0.5, GREEN), 0);
        for (int x = 0; x < SIZE; x++) {
            assertEquals(GREEN, buffer.getPixel(x, 30), "line pixel " + x);
            assertEquals(0, buffer.getPixel(x, 31));
        }
        rasterizer.drawPoint(at(20.5, 35.5, -0.5, GREEN), 3, 0);
        assertEquals(GREEN, buffer.getPixel(19, 34));
        assertEquals(GREEN, buffer.getPixel(21, 36));
        assertEquals(0, buffer.getPixel(22, 35));
        assertEquals(0, buffer.getPixel(20, 37));
    }

    @Test
    void aVertexThatIsNotFiniteDrawsNothingAndHarmsNothing() {
        FrameBuffer buffer = new FrameBuffer(SIZE, SIZE);
        Rasterizer rasterizer = new Rasterizer(buffer);
        float[] good = at(5, 5, 0, RED);
        float[] other = at(35, 5, 0, RED);
        for (float bad : new float[] {Float.NaN, Float.POSITIVE_INFINITY, Float.NEGATIVE_INFINITY}) {
            for (int k = 0; k < Rasterizer.STRIDE; k++) {
                float[] broken = at(5, 35, 0, RED);
                broken[k] = bad;
                rasterizer.drawTriangle(good, broken, other);
                rasterizer.drawLine(good, broken, 0);
                rasterizer.drawPoint(broken, 3, 0);
            }
        }
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) {
                assertEquals(0, buffer.getPixel(x, y), "pixel " + x + ", " + y);
                assertEquals(Float.POSITIVE_INFINITY, buffer.getDepth(x, y));
            }
        }
        rasterizer.drawTriangle(good, at(5, 35, 0, RED), other);
        assertEquals(0xFF0000, buffer.getPixel(10, 10) & 0xFF0000, "a finite triangle still draws");
    }
}
