package io.github.iksolver.viewer;

import io.github.iksolver.math.Point3Df;

/**
 * An axis-aligned box.
 *
 * @param min the corner with the smallest coordinates
 * @param max the corner with the largest coordinates
 */
public record Bounds(Point3Df min, Point3Df max) {
    /** @return {@code max.x - min.x} */
    public float width() {
        return max.getX() - min.getX();
    }
}
