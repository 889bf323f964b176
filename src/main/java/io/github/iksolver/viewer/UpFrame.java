package io.github.iksolver.viewer;

import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;

/**
 * A camera's own frame: the world turned so that its up axis is +Y. A camera orbits, frames and
 * moves in this frame, where "up" is always y, and turns the world into it first when it draws.
 * Immutable.
 */
final class UpFrame {
    /** The world's own frame: +Y up. */
    static final UpFrame Y_UP = new UpFrame(new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1});

    /** World to own, row-major; its rows are the own frame's axes in the world. */
    private final double[] rotation;

    private UpFrame(double[] rotation) {
        this.rotation = rotation;
    }

    /**
     * The frame whose y is {@code up} and whose x is the world's X made perpendicular to it (the
     * world's Y where up lies near X), z completing a right-handed frame.
     */
    static UpFrame of(Vector3f up) {
        double length = up.length();
        double[] y = {up.getX() / length, up.getY() / length, up.getZ() / length};
        double[] x = Math.abs(y[0]) < 0.9 ? new double[] {1, 0, 0} : new double[] {0, 1, 0};
        double dot = x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
        for (int i = 0; i < 3; i++) {
            x[i] -= dot * y[i];
        }
        double xLength = Math.sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
        for (int i = 0; i < 3; i++) {
            x[i] /= xLength;
        }
        double[] z = {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
        return new UpFrame(new double[] {x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2]});
    }

    /** @return the up axis in the world, a unit vector */
    Vector3f up() {
        return Vector3f.of(rotation[3], rotation[4], rotation[5]);
    }

    /** @return the rotation from the world into this frame */
    Matrix4f matrix() {
        double[] u = rotation;
        return new Matrix4f((float) u[0], (float) u[1], (float) u[2], 0, (float) u[3], (float) u[4], (float) u[5], 0,
                (float) u[6], (float) u[7], (float) u[8], 0, 0, 0, 0, 1);
    }

    /** A world point in this frame. */
    Point3Df toOwn(Point3Df p) {
        double[] u = rotation;
        return Point3Df.of(u[0] * p.getX() + u[1] * p.getY() + u[2] * p.getZ(),
                u[3] * p.getX() + u[4] * p.getY() + u[5] * p.getZ(),
                u[6] * p.getX() + u[7] * p.getY() + u[8] * p.getZ());
    }

    /** A point of this frame in the world. */
    Point3Df toWorld(double x, double y, double z) {
        double[] u = rotation;
        return Point3Df.of(u[0] * x + u[3] * y + u[6] * z, u[1] * x + u[4] * y + u[7] * z, u[2] * x + u[5] * y
                + u[8] * z);
    }

    /** A world ray in this frame. */
    Ray toOwn(Ray world) {
        double[] u = rotation;
        return new Ray(
                u[0] * world.originX() + u[1] * world.originY() + u[2] * world.originZ(),
                u[3] * world.originX() + u[4] * world.originY() + u[5] * world.originZ(),
                u[6] * world.originX() + u[7] * world.originY() + u[8] * world.originZ(),
                u[0] * world.directionX() + u[1] * world.directionY() + u[2] * world.directionZ(),
                u[3] * world.directionX() + u[4] * world.directionY() + u[5] * world.directionZ(),
                u[6] * world.directionX() + u[7] * world.directionY() + u[8] * world.directionZ());
    }
}
