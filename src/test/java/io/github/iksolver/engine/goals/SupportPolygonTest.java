package io.github.iksolver.engine.goals;

import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

/** The support polygon: the convex hull of contact points, and the point of it nearest a point. */
class SupportPolygonTest {
    @Test
    void theHullOfASquaresCornersAndInnerPointsIsTheSquareCounterClockwise() {
        double[] points = {1, 1, 0, 0, 0.5, 0.5, 1, 0, 0, 1, 0.2, 0.7, 0.5, 0, 1, 1};
        // From the lowest x (then y), counter-clockwise; the edge's midpoint and the repeat left out.
        assertArrayEquals(new double[] {0, 0, 1, 0, 1, 1, 0, 1}, SupportPolygon.hull(points), 0);
    }

    @Test
    void pointsOnALineMakeTheirTwoEndsAndOnePointItself() {
        assertArrayEquals(new double[] {0, 0, 3, 3}, SupportPolygon.hull(new double[] {2, 2, 0, 0, 3, 3, 1, 1}), 0);
        assertArrayEquals(new double[] {4, -1}, SupportPolygon.hull(new double[] {4, -1}), 0);
        assertArrayEquals(new double[] {4, -1}, SupportPolygon.hull(new double[] {4, -1, 4, -1}), 0);
    }

    @Test
    void theNearestPointIsThePointInsideTheEdgesFootOutsideAndTheCornerBeyondIt() {
        double[] square = {0, 0, 2, 0, 2, 2, 0, 2};
        double[] out = new double[2];
        SupportPolygon.nearest(square, 0.5, 1.5, out);
        assertArrayEquals(new double[] {0.5, 1.5}, out, 0);
        SupportPolygon.nearest(square, 2, 1, out);
        assertArrayEquals(new double[] {2, 1}, out, 0, "on an edge counts as inside");
        SupportPolygon.nearest(square, 3, 1.25, out);
        assertArrayEquals(new double[] {2, 1.25}, out, 1e-15);
        SupportPolygon.nearest(square, -1, -2, out);
        assertArrayEquals(new double[] {0, 0}, out, 1e-15);
        double[] segment = {0, 0, 2, 0};
        SupportPolygon.nearest(segment, 1, 0.5, out);
        assertArrayEquals(new double[] {1, 0}, out, 1e-15, "a segment has no inside");
        SupportPolygon.nearest(new double[] {1, 1}, 5, 5, out);
        assertArrayEquals(new double[] {1, 1}, out, 0);
    }

    @Test
    void howFarInsideIsTheLeastDistanceToAnEdgeNegativeOutside() {
        double[] square = {0, 0, 2, 0, 2, 2, 0, 2};
        assertEquals(1, SupportPolygon.insideBy(square, 1, 1), 1e-15);
        assertEquals(0.5, SupportPolygon.insideBy(square, 0.5, 1.2), 1e-15);
        assertEquals(-1, SupportPolygon.insideBy(square, 3, 1), 1e-15);
        assertEquals(-0.5, SupportPolygon.insideBy(new double[] {0, 0, 2, 0}, 1, 0.5), 1e-15);
        assertEquals(-5, SupportPolygon.insideBy(new double[] {1, 1}, 4, 5), 1e-15);
    }
}
