package io.github.iksolver.viewer;

import io.github.iksolver.viewer.files.OutputFile;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferInt;
import java.awt.image.DirectColorModel;
import java.awt.image.Raster;
import java.awt.image.SinglePixelPackedSampleModel;
import java.awt.image.WritableRaster;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Arrays;

/**
 * An off-screen render target: a colour and a depth value per pixel, owned by this buffer alone.
 *
 * <p>Pixel {@code (x, y)} counts from the top-left corner, x to the right and y down; its centre
 * is at {@code (x + 0.5, y + 0.5)}. Colours are opaque {@code 0xRRGGBB}. Depth is the normalised
 * device z in {@code [-1, 1]} (near to far); a cleared pixel is infinitely far.
 */
public final class FrameBuffer {
    private final int width;
    private final int height;
    private final int[] colours;
    private final float[] depths;
    private BufferedImage image;

    /**
     * @param width the width in pixels, positive
     * @param height the height in pixels, positive
     * @throws IllegalArgumentException if a dimension is not positive or the buffer would be too large
     */
    public FrameBuffer(int width, int height) {
        if (width <= 0 || height <= 0 || (long) width * height > Integer.MAX_VALUE / 2) {
            throw new IllegalArgumentException("width and height must be positive and modest, were " + width + "×"
                    + height);
        }
        this.width = width;
        this.height = height;
        this.colours = new int[width * height];
        this.depths = new float[width * height];
        Arrays.fill(depths, Float.POSITIVE_INFINITY);
    }

    /** @return the width in pixels */
    public int getWidth() {
        return width;
    }

    /** @return the height in pixels */
    public int getHeight() {
        return height;
    }

    /**
     * Fills every pixel with {@code rgb} and makes it infinitely far.
     *
     * @param rgb the colour, {@code 0xRRGGBB}
     */
    public void clear(int rgb) {
        Arrays.fill(colours, rgb & 0xFFFFFF);
        Arrays.fill(depths, Float.POSITIVE_INFINITY);
    }

    /**
     * @param x pixels from the left edge
     * @param y pixels from the top edge
     * @return the colour of pixel {@code (x, y)} as {@code 0xRRGGBB}
     * @throws IndexOutOfBoundsException if the pixel is outside the buffer
     */
    public int getPixel(int x, int y) {
        return colours[index(x, y)];
    }

    /**
     * @param x pixels from the left edge
     * @param y pixels from the top edge
     * @return the depth of pixel {@code (x, y)}: normalised device z, or +∞ where nothing was drawn
     * @throws IndexOutOfBoundsException if the pixel is outside the buffer
     */
    public float getDepth(int x, int y) {
        return depths[index(x, y)];
    }

    private int index(int x, int y) {
        if (x < 0 || x >= width || y < 0 || y >= height) {
            throw new IndexOutOfBoundsException("pixel (" + x + ", " + y + ") is outside " + width + "×" + height);
        }
        return y * width + x;
    }

    /**
     * Writes the mean of each {@code factor × factor} block of this buffer into the pixel of
     * {@code target} it covers (a box filter, rounded to nearest), with the depth of the block's
     * first sample. This buffer is {@code factor} times the target's size; the factor is 1, 2 or 4,
     * so that the mean is a shift.
     */
    void downsampleInto(FrameBuffer target, int factor) {
        int shift = Integer.numberOfTrailingZeros(factor * factor);
        // Red and blue are summed in one int, green in another: at most 16 × 255 a channel, no overlap.
        int halfRedBlue = (factor * factor / 2) * 0x010001;
        int halfGreen = (factor * factor / 2) << 8;
        int[] out = target.colours;
        float[] outDepths = target.depths;
        int outWidth = target.width;
        for (int y = 0; y < target.height; y++) {
            int row = y * factor * width;
            int outRow = y * outWidth;
            if (factor == 2) {
                int below = row + width;
                for (int x = 0; x < outWidth; x++) {
                    int i = row + 2 * x;
                    int j = below + 2 * x;
                    int c0 = colours[i];
                    int c1 = colours[i + 1];
                    int c2 = colours[j];
                    int c3 = colours[j + 1];
                    int redBlue = (c0 & 0xFF00FF) + (c1 & 0xFF00FF) + (c2 & 0xFF00FF) + (c3 & 0xFF00FF) + halfRedBlue;
                    int green = (c0 & 0xFF00) + (c1 & 0xFF00) + (c2 & 0xFF00) + (c3 & 0xFF00) + halfGreen;
                    out[outRow + x] = (redBlue >>> 2 & 0xFF00FF) | (green >>> 2 & 0xFF00);
                    outDepths[outRow + x] = depths[i];
                }
                continue;
            }
            for (int x = 0; x < outWidth; x++) {
                int first = row + x * factor;
                int redBlue = halfRedBlue;
                int green = halfGreen;
                for (int dy = 0; dy < factor; dy++) {
                    int o = first + dy * width;
                    for (int dx = 0; dx < factor; dx++) {
                        int c = colours[o + dx];
                        redBlue += c & 0xFF00FF;
                        green += c & 0xFF00;
                    }
                }
                out[outRow + x] = (redBlue >>> shift & 0xFF00FF) | (green >>> shift & 0xFF00);
                outDepths[outRow + x] = depths[first];
            }
        }
    }

    int[] colours() {
        return colours;
    }

    float[] depths() {
        return depths;
    }

    /**
     * A {@link BufferedImage} that shares this buffer's colour array: it shows every later change
     * without a copy. Its type is {@link BufferedImage#TYPE_INT_RGB}.
     *
     * @return the image, sharing this buffer's colours
     */
    public BufferedImage asImage() {
        if (image == null) {
            DirectColorModel model = new DirectColorModel(24, 0xFF0000, 0x00FF00, 0x0000FF);
            SinglePixelPackedSampleModel layout = new SinglePixelPackedSampleModel(
                    java.awt.image.DataBuffer.TYPE_INT, width, height, model.getMasks());
            WritableRaster raster = Raster.createWritableRaster(layout, new DataBufferInt(colours, colours.length),
                    null);
            image = new BufferedImage(model, raster, false, null);
        }
        return image;
    }

    /** @return a copy of the current colours as a new image */
    public BufferedImage toImage() {
        BufferedImage copy = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        copy.setRGB(0, 0, width, height, colours, 0, width);
        return copy;
    }

    /**
     * Writes the colours as a PNG file, creating missing parent folders. Only a regular file (or a
     * link to one) is replaced, through a temporary file moved into place; a folder, a pipe or a
     * device at that path is left alone.
     *
     * @param file the PNG file to write
     * @throws IOException if the file cannot be written, naming why
     */
    public void savePng(Path file) throws IOException {
        OutputFile.png(asImage(), file);
    }
}
