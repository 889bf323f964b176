package io.github.iksolver.viewer;

/**
 * Where a world point lands in a camera's render target.
 *
 * @param x pixels from the left edge (pixel {@code i} covers {@code [i, i + 1)})
 * @param y pixels from the top edge
 * @param depth normalised device z: -1 on the near plane, 1 on the far plane
 */
public record ScreenPoint(double x, double y, double depth) {
    /** @return the column of the pixel this point falls in */
    public int pixelX() {
        return (int) Math.floor(x);
    }

    /** @return the row of the pixel this point falls in */
    public int pixelY() {
        return (int) Math.floor(y);
    }
}
