package io.github.iksolver.viewer;

/**
 * Draws triangles, lines and points given in homogeneous clip space into a {@link FrameBuffer},
 * with a depth test.
 *
 * <p>A vertex is seven floats {@code (x, y, z, w, r, g, b)}: clip-space position, as a projection
 * matrix produces it, and a colour with components in {@code [0, 1]}. Triangles are clipped
 * against the near plane ({@code z >= -w}) and a guard band in homogeneous clip space, culled when
 * they face away (front faces wind counter-clockwise on screen, as in OpenGL), and filled by the
 * top-left rule at 1/256-pixel precision, so a pixel on an edge shared by two triangles is
 * drawn exactly once. Colour is interpolated perspective-correctly; depth linearly in screen
 * space, which is correct for {@code z/w}. Nothing is allocated per draw.
 */
public final class Rasterizer {
    /** Floats per vertex: x, y, z, w, r, g, b. */
    public static final int STRIDE = 7;
    private static final int SUBPIXEL = 256;
    /** Clip-space guard band, in multiples of the view volume, that keeps fixed-point sums small. */
    private static final float GUARD = 64;
    private static final int MAX_POLYGON = 12;

    private final FrameBuffer target;
    private final int width;
    private final int height;
    private final int[] colours;
    private final float[] depths;
    private boolean culling = true;
    private int lineWidth = 1;

    private final float[] triangle = new float[3 * STRIDE];
    private float[] polygon = new float[MAX_POLYGON * STRIDE];
    private float[] clipped = new float[MAX_POLYGON * STRIDE];
    /** Screen vertices: x, y, z, 1/w, r/w, g/w, b/w. */
    private final float[] screen = new float[MAX_POLYGON * STRIDE];

    /** @param target the buffer to draw into */
    public Rasterizer(FrameBuffer target) {
        if (target == null) {
            throw new IllegalArgumentException("target must not be null");
        }
        this.target = target;
        this.width = target.getWidth();
        this.height = target.getHeight();
        this.colours = target.colours();
        this.depths = target.depths();
    }

    /** @return the buffer drawn into */
    public FrameBuffer getTarget() {
        return target;
    }

    /**
     * @param width how many pixels wide lines are drawn, at least 1; 1 by default (a supersampled
     *     target draws them as wide as one pixel of the image it resolves to)
     * @throws IllegalArgumentException if it is below 1
     */
    public void setLineWidth(int width) {
        if (width < 1) {
            throw new IllegalArgumentException("width must be at least 1, was " + width);
        }
        this.lineWidth = width;
    }

    /** @param enabled whether triangles that face away are skipped; on by default */
    public void setBackFaceCulling(boolean enabled) {
        this.culling = enabled;
    }

    /**
     * Draws one triangle.
     *
     * @param a the first vertex, seven floats
     * @param b the second vertex
     * @param c the third vertex
     * @throws IllegalArgumentException if a vertex does not have seven floats
     */
    public void drawTriangle(float[] a, float[] b, float[] c) {
        copyVertex(a, 0, "a");
        copyVertex(b, 1, "b");
        copyVertex(c, 2, "c");
        drawTriangle(triangle, 0, 1, 2);
    }

    private void copyVertex(float[] vertex, int slot, String name) {
        if (vertex == null || vertex.length != STRIDE) {
            throw new IllegalArgumentException(name + " must have " + STRIDE + " floats (x, y, z, w, r, g, b)");
        }
        System.arraycopy(vertex, 0, triangle, slot * STRIDE, STRIDE);
    }

    /** Draws the triangle of vertices {@code a}, {@code b}, {@code c} of a stride-7 vertex array. */
    void drawTriangle(float[] vertices, int a, int b, int c) {
        int oa = outcode(vertices, a * STRIDE);
        int ob = outcode(vertices, b * STRIDE);
        int oc = outcode(vertices, c * STRIDE);
        if ((oa & ob & oc) != 0 || ((oa | ob | oc) & INVALID) != 0) {
            return;
        }
        if (((oa | ob | oc) & MUST_CLIP) == 0) {
            toScreen(vertices, a * STRIDE, 0);
            toScreen(vertices, b * STRIDE, 1);
            toScreen(vertices, c * STRIDE, 2);
            fill(0, 1, 2);
            return;
        }
        System.arraycopy(vertices, a * STRIDE, polygon, 0, STRIDE);
        System.arraycopy(vertices, b * STRIDE, polygon, STRIDE, STRIDE);
        System.arraycopy(vertices, c * STRIDE, polygon, 2 * STRIDE, STRIDE);
        int count = 3;
        for (int plane = 0; plane < PLANES && count >= 3; plane++) {
            count = clip(count, plane);
        }
        if (count < 3) {
            return;
        }
        for (int i = 0; i < count; i++) {
            toScreen(polygon, i * STRIDE, i);
        }
        for (int i = 1; i + 1 < count; i++) {
            fill(0, i, i + 1);
        }
    }

    // Outcode bits: outside the near plane or a guard-band plane (these need clipping), and
    // outside the view volume's sides or far plane (these only allow a trivial rejection).
    private static final int NEAR = 1;
    private static final int GUARD_BITS = 2 | 4 | 8 | 16;
    private static final int MUST_CLIP = NEAR | GUARD_BITS;
    private static final int PLANES = 5;
    /** A vertex with a coordinate or colour that is not finite: whatever uses it is not drawn. */
    private static final int INVALID = 1 << 30;

    private static int outcode(float[] v, int o) {
        float x = v[o];
        float y = v[o + 1];
        float z = v[o + 2];
        float w = v[o + 3];
        // x - x is 0 for a finite x and NaN otherwise: one test for all seven values.
        if (x - x + (y - y) + (z - z) + (w - w) + (v[o + 4] - v[o + 4]) + (v[o + 5] - v[o + 5])
                + (v[o + 6] - v[o + 6]) != 0) {
            return INVALID;
        }
        int code = 0;
        if (z < -w) {
            code |= NEAR;
        }
        if (x > GUARD * w) {
            code |= 2;
        }
        if (x < -GUARD * w) {
            code |= 4;
        }
        if (y > GUARD * w) {
            code |= 8;
        }
        if (y < -GUARD * w) {
            code |= 16;
        }
        if (x > w) {
            code |= 32;
        }
        if (x < -w) {
            code |= 64;
        }
        if (y > w) {
            code |= 128;
        }
        if (y < -w) {
            code |= 256;
        }
        if (z > w) {
            code |= 512;
        }
        return code;
    }

    /** Signed distance of a clip-space vertex to a clipping plane: inside where it is >= 0. */
    private static float distance(float[] v, int o, int plane) {
        float w = v[o + 3];
        return switch (plane) {
            case 0 -> v[o + 2] + w;
            case 1 -> GUARD * w - v[o];
            case 2 -> GUARD * w + v[o];
            case 3 -> GUARD * w - v[o + 1];
            default -> GUARD * w + v[o + 1];
        };
    }

    /** Sutherland-Hodgman against one plane, from polygon into clipped; then swaps them. */
    private int clip(int count, int plane) {
        int out = 0;
        for (int i = 0; i < count; i++) {
            int current = i * STRIDE;
            int next = ((i + 1) % count) * STRIDE;
            float dc = distance(polygon, current, plane);
            float dn = distance(polygon, next, plane);
            if (dc >= 0 && out < MAX_POLYGON) {
                System.arraycopy(polygon, current, clipped, out++ * STRIDE, STRIDE);
            }
            if ((dc >= 0) != (dn >= 0) && out < MAX_POLYGON) {
                float t = dc / (dc - dn);
                int o = out++ * STRIDE;
                for (int k = 0; k < STRIDE; k++) {
                    clipped[o + k] = polygon[current + k] + t * (polygon[next + k] - polygon[current + k]);
                }
            }
        }
        float[] swap = polygon;
        polygon = clipped;
        clipped = swap;
        return out;
    }

    private void toScreen(float[] v, int o, int slot) {
        float q = 1 / v[o + 3];
        int s = slot * STRIDE;
        screen[s] = (v[o] * q + 1) * 0.5f * width;
        screen[s + 1] = (1 - v[o + 1] * q) * 0.5f * height;
        screen[s + 2] = v[o + 2] * q;
        screen[s + 3] = q;
        screen[s + 4] = v[o + 4] * q;
        screen[s + 5] = v[o + 5] * q;
        screen[s + 6] = v[o + 6] * q;
    }

    private void fill(int first, int second, int third) {
        int s0 = first * STRIDE;
        int s1 = second * STRIDE;
        int s2 = third * STRIDE;
        long x0 = subpixel(screen[s0]);
        long y0 = subpixel(screen[s0 + 1]);
        long x1 = subpixel(screen[s1]);
        long y1 = subpixel(screen[s1 + 1]);
        long x2 = subpixel(screen[s2]);
        long y2 = subpixel(screen[s2 + 1]);
        long area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
        if (area == 0 || (area > 0 && culling)) {
            return;
        }
        if (area < 0) {
            // Front-facing (counter-clockwise with y up): reorder so that inside is positive.
            long tx = x1;
            long ty = y1;
            x1 = x2;
            y1 = y2;
            x2 = tx;
            y2 = ty;
            int ts = s1;
            s1 = s2;
            s2 = ts;
            area = -area;
        }
        int minX = (int) Math.max(0, Math.min(x0, Math.min(x1, x2)) >> 8);
        int maxX = (int) Math.min(width - 1, Math.max(x0, Math.max(x1, x2)) >> 8);
        int minY = (int) Math.max(0, Math.min(y0, Math.min(y1, y2)) >> 8);
        int maxY = (int) Math.min(height - 1, Math.max(y0, Math.max(y1, y2)) >> 8);
        if (minX > maxX || minY > maxY) {
            return;
        }
        // Edge e_ab(p) = (b - a) × (p - a); positive inside. Pixels exactly on an edge belong to
        // the triangle only if the edge is a top edge (horizontal, going right) or a left edge
        // (going up): the top-left rule.
        long px = (long) minX * SUBPIXEL + SUBPIXEL / 2;
        long py = (long) minY * SUBPIXEL + SUBPIXEL / 2;
        long e12 = (x2 - x1) * (py - y1) - (y2 - y1) * (px - x1) + bias(x2 - x1, y2 - y1);
        long e20 = (x0 - x2) * (py - y2) - (y0 - y2) * (px - x2) + bias(x0 - x2, y0 - y2);
        long e01 = (x1 - x0) * (py - y0) - (y1 - y0) * (px - x0) + bias(x1 - x0, y1 - y0);
        long step12x = -(y2 - y1) * SUBPIXEL;
        long step20x = -(y0 - y2) * SUBPIXEL;
        long step01x = -(y1 - y0) * SUBPIXEL;
        long step12y = (x2 - x1) * SUBPIXEL;
        long step20y = (x0 - x2) * SUBPIXEL;
        long step01y = (x1 - x0) * SUBPIXEL;
        // The biases are -1 or 0, so the barycentrics they skew are off by under 1/area: invisible.
        float inverseArea = 1f / area;
        float z0 = screen[s0 + 2];
        float z1 = screen[s1 + 2];
        float z2 = screen[s2 + 2];
        for (int y = minY; y <= maxY; y++) {
            long a = e12;
            long b = e20;
            long c = e01;
            int row = y * width;
            for (int x = minX; x <= maxX; x++) {
                if ((a | b | c) >= 0) {
                    float l0 = a * inverseArea;
                    float l1 = b * inverseArea;
                    float l2 = c * inverseArea;
                    float z = l0 * z0 + l1 * z1 + l2 * z2;
                    int index = row + x;
                    if (z < depths[index] && z <= 1 && z >= -1) {
                        depths[index] = z;
                        colours[index] = shade(s0, s1, s2, l0, l1, l2);
                    }
                }
                a += step12x;
                b += step20x;
                c += step01x;
            }
            e12 += step12y;
            e20 += step20y;
            e01 += step01y;
        }
    }

    /**
     * A screen coordinate in 1/256 pixels, rounded half up: {@code Math.round}'s value (the
     * product and the half are exact in double), by one floor instruction instead of its bit
     * manipulation: a tenth off a frame of 200,000 small triangles.
     */
    private static long subpixel(float coordinate) {
        return (long) Math.floor(coordinate * (double) SUBPIXEL + 0.5);
    }

    private static long bias(long dx, long dy) {
        boolean topLeft = dy < 0 || (dy == 0 && dx > 0);
        return topLeft ? 0 : -1;
    }

    private int shade(int s0, int s1, int s2, float l0, float l1, float l2) {
        float q = l0 * screen[s0 + 3] + l1 * screen[s1 + 3] + l2 * screen[s2 + 3];
        float inverse = 1 / q;
        float r = (l0 * screen[s0 + 4] + l1 * screen[s1 + 4] + l2 * screen[s2 + 4]) * inverse;
        float g = (l0 * screen[s0 + 5] + l1 * screen[s1 + 5] + l2 * screen[s2 + 5]) * inverse;
        float b = (l0 * screen[s0 + 6] + l1 * screen[s1 + 6] + l2 * screen[s2 + 6]) * inverse;
        return pack(r, g, b);
    }

    static int pack(float r, float g, float b) {
        return channel(r) << 16 | channel(g) << 8 | channel(b);
    }

    private static int channel(float value) {
        int scaled = (int) (value * 255 + 0.5f);
        return scaled < 0 ? 0 : Math.min(scaled, 255);
    }

    /**
     * Draws a line of {@link #setLineWidth} pixels with a depth test that passes at equal depth, so a line drawn later
     * over an earlier one at the same place wins.
     *
     * @param a one end, seven floats
     * @param b the other end
     * @param depthBias how much nearer than its true depth the line counts, in normalised device z
     *     (a small positive value keeps a line on a surface visible)
     */
    public void drawLine(float[] a, float[] b, float depthBias) {
        copyVertex(a, 0, "a");
        copyVertex(b, 1, "b");
        drawLine(triangle, 0, 1, depthBias);
    }

    void drawLine(float[] vertices, int a, int b, float depthBias) {
        int oa = a * STRIDE;
        int ob = b * STRIDE;
        if (((outcode(vertices, oa) | outcode(vertices, ob)) & INVALID) != 0) {
            return;
        }
        float t0 = 0;
        float t1 = 1;
        for (int plane = 0; plane < PLANES; plane++) {
            float da = distance(vertices, oa, plane);
            float db = distance(vertices, ob, plane);
            if (da < 0 && db < 0) {
                return;
            }
            if (da < 0) {
                t0 = Math.max(t0, da / (da - db));
            } else if (db < 0) {
                t1 = Math.min(t1, da / (da - db));
            }
        }
        if (t0 > t1) {
            return;
        }
        for (int k = 0; k < STRIDE; k++) {
            float va = vertices[oa + k];
            float vb = vertices[ob + k];
            polygon[k] = va + t0 * (vb - va);
            polygon[STRIDE + k] = va + t1 * (vb - va);
        }
        toScreen(polygon, 0, 0);
        toScreen(polygon, STRIDE, 1);
        float dx = screen[STRIDE] - screen[0];
        float dy = screen[STRIDE + 1] - screen[1];
        int steps = Math.max(1, (int) Math.ceil(Math.max(Math.abs(dx), Math.abs(dy))));
        float half = lineWidth / 2f - 0.5f;
        for (int i = 0; i <= steps; i++) {
            float t = (float) i / steps;
            int x0 = (int) Math.floor(screen[0] + t * dx - half);
            int y0 = (int) Math.floor(screen[1] + t * dy - half);
            float z = screen[2] + t * (screen[STRIDE + 2] - screen[2]) - depthBias;
            for (int y = Math.max(0, y0); y < Math.min(height, y0 + lineWidth); y++) {
                for (int x = Math.max(0, x0); x < Math.min(width, x0 + lineWidth); x++) {
                    plot(x, y, z, 1 - t, t, 0, STRIDE);
                }
            }
        }
    }

    private void plot(int x, int y, float z, float la, float lb, int sa, int sb) {
        int index = y * width + x;
        if (z <= depths[index] && z <= 1) {
            depths[index] = z;
            float q = la * screen[sa + 3] + lb * screen[sb + 3];
            float inverse = 1 / q;
            colours[index] = pack((la * screen[sa + 4] + lb * screen[sb + 4]) * inverse,
                    (la * screen[sa + 5] + lb * screen[sb + 5]) * inverse,
                    (la * screen[sa + 6] + lb * screen[sb + 6]) * inverse);
        }
    }

    /**
     * Draws a square point of {@code size × size} pixels centred on the vertex, depth-tested like a line.
     *
     * @param p the point, seven floats
     * @param size the side in pixels, at least 1
     * @param depthBias how much nearer than its true depth the point counts, in normalised device z
     */
    public void drawPoint(float[] p, int size, float depthBias) {
        copyVertex(p, 0, "p");
        drawPoint(triangle, 0, size, depthBias);
    }

    void drawPoint(float[] vertices, int index, int size, float depthBias) {
        if (size < 1) {
            throw new IllegalArgumentException("size must be at least 1, was " + size);
        }
        int o = index * STRIDE;
        if ((outcode(vertices, o) & (NEAR | INVALID)) != 0 || !(vertices[o + 3] > 0)) {
            return;
        }
        toScreen(vertices, o, 0);
        int left = (int) Math.floor(screen[0] - size / 2f + 0.5f);
        int top = (int) Math.floor(screen[1] - size / 2f + 0.5f);
        float z = screen[2] - depthBias;
        for (int y = Math.max(0, top); y < Math.min(height, top + size); y++) {
            for (int x = Math.max(0, left); x < Math.min(width, left + size); x++) {
                plot(x, y, z, 1, 0, 0, 0);
            }
        }
    }
}
