package io.github.iksolver.ik;

import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Point3Df;

import java.util.ArrayList;
import java.util.List;

/**
 * Where bodies in contact touch the ground: of each body's points (world frame, z up), those within
 * {@link #BAND} of its lowest; and a contact link's body's points from its collision geometry (the
 * link and the links fixed to it: a sole frame and the foot above it), its boxes' corners, its
 * cylinders' rims and its spheres' lowest points, in the system's present pose.
 */
final class ContactPoints {
    /** A body's points within this height of its lowest (length units) are in contact: a sole's face, a tilted edge. */
    static final double BAND = 0.005;
    /** Points on a cylinder's rim, each end. */
    private static final int RIM = 16;

    private ContactPoints() {
    }

    /**
     * @return per link, its body's collision primitives' candidate points, x, y, z triples
     * @throws IllegalArgumentException if a link is not the system's, or a contact's body has no
     *     collision box, cylinder or sphere (a mesh is not read here)
     */
    static double[][] of(UrdfRobot robot, JointSystem system, String[] links) {
        double[][] bodies = new double[links.length][];
        for (int i = 0; i < links.length; i++) {
            List<double[]> points = new ArrayList<>();
            List<String> body = system.getBodyLinks(links[i]);
            for (String part : body) {
                Matrix4f placed = system.getLinkTransform(part);
                for (UrdfShape shape : robot.getCollisions(part)) {
                    add(points, placed.multiply(shape.origin()), shape.geometry());
                }
            }
            if (points.isEmpty()) {
                throw new IllegalArgumentException("link '" + links[i] + "' has no collision box, cylinder or sphere "
                        + "on its body " + body + ": give its contact points to CenterOfMassGoal.inside");
            }
            bodies[i] = new double[3 * points.size()];
            for (int p = 0; p < points.size(); p++) {
                System.arraycopy(points.get(p), 0, bodies[i], 3 * p, 3);
            }
        }
        return bodies;
    }

    /**
     * Of each body's x, y, z triples, the x, y of those within {@link #BAND} of its lowest: where
     * it touches the ground.
     */
    static double[] lowest(double[][] bodies) {
        int count = 0;
        double[] ground = new double[0];
        for (double[] body : bodies) {
            double floor = Double.POSITIVE_INFINITY;
            for (int i = 2; i < body.length; i += 3) {
                floor = Math.min(floor, body[i]);
            }
            for (int i = 0; i + 2 < body.length; i += 3) {
                if (body[i + 2] <= floor + BAND) {
                    if (2 * count + 2 > ground.length) {
                        ground = java.util.Arrays.copyOf(ground, Math.max(16, 2 * ground.length));
                    }
                    ground[2 * count] = body[i];
                    ground[2 * count + 1] = body[i + 1];
                    count++;
                }
            }
        }
        return java.util.Arrays.copyOf(ground, 2 * count);
    }

    /** A shape's candidate points, world frame, for a shape placed by {@code frame}. */
    private static void add(List<double[]> points, Matrix4f frame, UrdfGeometry geometry) {
        if (geometry instanceof UrdfGeometry.Box box) {
            for (int corner = 0; corner < 8; corner++) {
                points.add(at(frame, ((corner & 1) == 0 ? -0.5 : 0.5) * box.x(),
                        ((corner & 2) == 0 ? -0.5 : 0.5) * box.y(), ((corner & 4) == 0 ? -0.5 : 0.5) * box.z()));
            }
        } else if (geometry instanceof UrdfGeometry.Cylinder cylinder) {
            for (int i = 0; i < RIM; i++) {
                double turn = 2 * Math.PI * i / RIM;
                double x = cylinder.radius() * Math.cos(turn);
                double y = cylinder.radius() * Math.sin(turn);
                points.add(at(frame, x, y, -cylinder.length() / 2));
                points.add(at(frame, x, y, cylinder.length() / 2));
            }
        } else if (geometry instanceof UrdfGeometry.Sphere sphere) {
            double[] centre = at(frame, 0, 0, 0);
            points.add(new double[] {centre[0], centre[1], centre[2] - sphere.radius()});
        }
        // A mesh is read by the viewer's formats, not here; an unsupported geometry has no points.
    }

    private static double[] at(Matrix4f frame, double x, double y, double z) {
        Point3Df p = frame.transformPoint(Point3Df.of(x, y, z));
        return new double[] {p.getX(), p.getY(), p.getZ()};
    }
}
