package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.CenterOfMassGoal;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.SolverMethod;
import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.viewer.Camera;
import io.github.iksolver.viewer.arrays.FloatList;

import java.util.List;
import java.util.Locale;

/**
 * How a robot stands in the robot window: the tips held as contacts where they stand (a humanoid's
 * soles, a quadruped's feet), and optionally balance, the centre of mass's ground projection kept
 * inside the support polygon: each held tip's rectangle of the given length and width on the
 * ground or, without one, where the shapes drawn for its body touch the ground (their vertices
 * within 5 mm of the body's lowest, {@code CenterOfMassGoal.insideLowestPoints}), or its point
 * where its body draws nothing. Draws the contacts, the polygon on the floor, the centre of mass and its
 * projection. A robot with no held tips has no stance, and draws nothing of it.
 */
final class Stance {
    static final int CONTACT = 0x20c040;
    static final int POLYGON = 0x30a0ff;
    static final int CENTER = 0xffc020;
    private static final int CONTACT_SIZE = 9;
    private static final int CENTER_SIZE = 11;
    /** Within this of an edge (metres), the centre of mass is said to be held at it. */
    private static final double EDGE = 1e-3;
    /** The balance goal set, or null. */
    private CenterOfMassGoal goal;

    /** The held tips' indices among the system's end effectors. */
    private final int[] held;
    private final boolean balance;
    /** The balance goal's polygon, counter-clockwise x, y pairs, read once for the frames; empty without balance. */
    private double[] polygon = new double[0];
    private final double footLength;
    private final double footWidth;
    /** The shapes drawn, whose vertices give a held body's contact points without a foot size; null for none. */
    private final RobotShapes shapes;

    static final Stance NONE = new Stance(new int[0], false, 0, 0, null);

    private Stance(int[] held, boolean balance, double footLength, double footWidth, RobotShapes shapes) {
        this.held = held;
        this.balance = balance;
        this.footLength = footLength;
        this.footWidth = footWidth;
        this.shapes = shapes;
    }

    /**
     * @param links the tip links to hold, each one of the system's end effectors
     * @param balance whether to keep the centre of mass over the held tips
     * @throws IllegalArgumentException if a link is not an end effector, or balance is asked of a robot without mass
     *     or without held tips
     */
    static Stance of(JointSystem system, List<String> links, boolean balance, double footLength, double footWidth,
            RobotShapes shapes) {
        List<String> names = system.getEndEffectorNames();
        int[] held = new int[links.size()];
        for (int i = 0; i < held.length; i++) {
            held[i] = names.indexOf(links.get(i));
            if (held[i] < 0) {
                throw new IllegalArgumentException("--hold " + links.get(i) + " is not one of the tips " + names);
            }
        }
        if (balance && held.length == 0) {
            throw new IllegalArgumentException("--balance needs the contacts to stand on: give --hold LINK");
        }
        if (balance && !(system.getMass() > 0)) {
            throw new IllegalArgumentException("--balance needs the links' masses, and " + names
                    + " belong to a robot whose URDF gives none (<inertial> <mass>)");
        }
        return new Stance(held, balance, footLength, footWidth, shapes);
    }

    /** Whether {@code method} can keep this stance: balance needs a method that pursues the centre of mass. */
    boolean takes(SolverMethod method) {
        return !balance || method.pursuesCenterOfMass();
    }

    boolean isHeld(int k) {
        for (int h : held) {
            if (h == k) {
                return true;
            }
        }
        return false;
    }

    /** Holds the contacts where they are now and, with balance, sets the support polygon under them. */
    void apply(JointSystem system) {
        if (held.length == 0) {
            return;
        }
        List<Bone> tips = system.getEndEffectors();
        List<String> links = system.getEndEffectorNames();
        double[][] bodies = new double[held.length][];
        for (int h = 0; h < held.length; h++) {
            system.holdEndEffector(tips.get(held[h]));
            bodies[h] = contactBody(system, tips.get(held[h]), links.get(held[h]));
        }
        if (balance) {
            CenterOfMassGoal goal = CenterOfMassGoal.insideLowestPoints(bodies);
            system.setDesiredCenterOfMass(goal);
            polygon = goal.getSupportPolygon();
            this.goal = goal;
        }
    }

    /**
     * A held tip's body (its link's) as points, x, y, z triples: the corners of its foot rectangle on its level;
     * without a foot size, the vertices drawn for its body's links, in the present pose; its point
     * where they draw nothing.
     */
    private double[] contactBody(JointSystem system, Bone tip, String link) {
        Point3Df p = system.getEndEffectorPos(tip);
        if (footLength > 0 || footWidth > 0 || shapes == null) {
            double[] corners = new double[12];
            int c = 0;
            for (int sx = -1; sx <= 1; sx += 2) {
                for (int sy = -1; sy <= 1; sy += 2) {
                    corners[c++] = p.getX() + sx * footLength / 2;
                    corners[c++] = p.getY() + sy * footWidth / 2;
                    corners[c++] = p.getZ();
                }
            }
            return corners;
        }
        FloatList points = new FloatList(0);
        for (String part : system.getBodyLinks(link)) {
            Matrix4f frame = system.getLinkTransform(part);
            for (LinkShape shape : shapes.of(part)) {
                if (RobotShapes.isStandIn(shape)) {
                    continue;
                }
                Matrix4f placed = frame.multiply(shape.placement());
                float[] vertices = shape.mesh().vertexPositions();
                points.reserve(vertices.length);
                for (int v = 0; v + 2 < vertices.length; v += 3) {
                    Point3Df world = placed.transformPoint(Point3Df.of(vertices[v], vertices[v + 1], vertices[v + 2]));
                    points.add(world.getX());
                    points.add(world.getY());
                    points.add(world.getZ());
                }
            }
        }
        if (points.size() == 0) {
            return new double[] {p.getX(), p.getY(), p.getZ()};
        }
        double[] body = new double[points.size()];
        for (int i = 0; i < body.length; i++) {
            body[i] = points.get(i);
        }
        return body;
    }

    /** Draws the contacts, and with balance the polygon on the floor and the centre of mass over it. */
    void draw(Camera camera, JointSystem system, double floor) {
        List<Bone> tips = system.getEndEffectors();
        for (int k : held) {
            camera.drawPointOverMarkers(system.getEndEffectorPos(tips.get(k)), CONTACT, CONTACT_SIZE);
        }
        if (!balance) {
            return;
        }
        int n = polygon.length / 2;
        for (int i = 0; i < n; i++) {
            int next = (i + 1) % n;
            camera.drawLine(Point3Df.of(polygon[2 * i], polygon[2 * i + 1], floor),
                    Point3Df.of(polygon[2 * next], polygon[2 * next + 1], floor), POLYGON);
        }
        double[] centre = system.getCenterOfMass();
        Point3Df above = Point3Df.of(centre[0], centre[1], centre[2]);
        Point3Df below = Point3Df.of(centre[0], centre[1], floor);
        camera.drawLine(above, below, CENTER);
        camera.drawPointOverMarkers(above, CENTER, CENTER_SIZE);
        camera.drawPointOverMarkers(below, CENTER, CENTER_SIZE);
    }

    /** The heads-up display's line, or null without balance. */
    String hudLine(JointSystem system) {
        if (!balance) {
            return null;
        }
        double[] centre = system.getCenterOfMass();
        double by = insideBy(centre[0], centre[1]);
        String state = by < -goal.getTolerance() ? "outside the support polygon" : by < EDGE
                ? "held at the support polygon's edge" : "over the support polygon";
        return String.format(Locale.ROOT, "balance %s (centre of mass over %.3f, %.3f)", state, centre[0],
                centre[1]);
    }

    /** How far (x, y) lies inside the support polygon, negative outside; without balance, -∞. */
    double insideBy(double x, double y) {
        return goal == null ? Double.NEGATIVE_INFINITY : goal.distanceInside(x, y);
    }

    double[] polygon() {
        return polygon.clone();
    }
}
