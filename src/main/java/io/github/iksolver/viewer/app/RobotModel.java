package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.RobotBase;
import io.github.iksolver.ik.UrdfRobot;
import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.viewer.Bounds;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * A robot loaded for the viewer: its description, the joint system that moves it, every link's
 * shapes, and its size.
 *
 * @param robot the URDF description
 * @param system the joints from the base to the tips
 * @param shapes what each link draws
 * @param size the diagonal of the box of its link origins and shapes at rest, within [{@link #MIN_SIZE}, {@link
 *     #MAX_SIZE}]
 */
public record RobotModel(UrdfRobot robot, JointSystem system, RobotShapes shapes, double size) {
    /** The smallest size a robot is taken to have: a millimetre. */
    static final double MIN_SIZE = 1e-3;
    /** The largest: the reach iksolver takes ({@code JointSystem.MAX_REACH}). */
    static final double MAX_SIZE = JointSystem.MAX_REACH;
    /**
     * Loads a robot: its URDF, the joint system from the base to the tips, and every link's shapes.
     *
     * @param base the base link, or null for the robot's root link
     * @param tipLinks the end effectors' links; none for every leaf of the robot
     * @throws IOException if the URDF cannot be read (its meshes' problems are warnings: {@link
     *     RobotShapes#warnings()})
     * @throws IllegalArgumentException if a link is unknown or no chain leads from the base to a tip
     */
    static RobotModel load(Path urdf, String base, List<String> tipLinks, List<Path> packagePath, boolean collision,
            RobotBase robotBase) throws IOException {
        UrdfRobot robot = UrdfRobot.read(urdf);
        JointSystem system;
        if (base == null && tipLinks.isEmpty()) {
            system = robot.newJointSystem(robotBase);
        } else {
            String from = base != null ? base : onlyRoot(robot);
            List<String> tips = tipLinks.isEmpty() ? leavesBelow(robot, from) : tipLinks;
            system = robot.newJointSystem(robotBase, from, tips.toArray(new String[0]));
        }
        double frameSize = restSize(system) * 0.04;
        RobotShapes shapes = RobotShapes.load(robot, system.getLinkNames(), packagePath, collision, frameSize);
        // Clamped, so that a mesh of absurd coordinates leaves the camera a finite near and far plane.
        return new RobotModel(robot, system, shapes, Math.min(MAX_SIZE, Math.max(MIN_SIZE, sizeOf(system, shapes))));
    }

    private static String onlyRoot(UrdfRobot robot) {
        List<String> roots = robot.getRootLinks();
        if (roots.size() != 1) {
            throw new IllegalArgumentException(robot.getFile() + " has " + roots.size() + " root links " + roots
                    + ": name the base with --base");
        }
        return roots.get(0);
    }

    /** The tips of the whole robot (its leaves with a movable joint above) that lie below {@code base}. */
    private static List<String> leavesBelow(UrdfRobot robot, String base) throws IOException {
        List<String> below = new ArrayList<>();
        for (String leaf : robot.newJointSystem().getEndEffectorNames()) {
            try {
                robot.newJointSystem(base, leaf);
                below.add(leaf);
            } catch (IllegalArgumentException | IOException e) {
                // not below the base, or no movable joint between: not a tip of this base
            }
        }
        if (below.isEmpty()) {
            throw new IllegalArgumentException("no leaf link with a movable joint lies below base '" + base
                    + "': name the tips with --tip");
        }
        return below;
    }

    /** The diagonal of the box of the link origins as they are now. */
    private static double restSize(JointSystem system) {
        List<Point3Df> origins = new ArrayList<>();
        for (String link : system.getLinkNames()) {
            origins.add(system.getLinkTransform(link).transformPoint(Point3Df.ORIGIN));
        }
        return Math.max(0.05, diagonal(origins));
    }

    private static double sizeOf(JointSystem system, RobotShapes shapes) {
        List<Point3Df> points = new ArrayList<>();
        addShown(system, shapes, points);
        return diagonal(points);
    }

    private static double diagonal(List<Point3Df> points) {
        double[] low = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE};
        double[] high = {-Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        for (Point3Df p : points) {
            double[] c = {p.getX(), p.getY(), p.getZ()};
            for (int i = 0; i < 3; i++) {
                low[i] = Math.min(low[i], c[i]);
                high[i] = Math.max(high[i], c[i]);
            }
        }
        if (points.isEmpty()) {
            return 0;
        }
        double dx = high[0] - low[0];
        double dy = high[1] - low[1];
        double dz = high[2] - low[2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /**
     * Adds every link origin, the corners of every shape's box and every effector, in the world, as the robot is now.
     */
    void addShown(List<Point3Df> points) {
        addShown(system, shapes, points);
    }

    private static void addShown(JointSystem system, RobotShapes shapes, List<Point3Df> points) {
        for (String link : system.getLinkNames()) {
            Matrix4f transform = system.getLinkTransform(link);
            points.add(transform.transformPoint(Point3Df.ORIGIN));
            for (LinkShape shape : shapes.of(link)) {
                Matrix4f model = transform.multiply(shape.placement());
                Bounds bounds = shape.mesh().bounds();
                for (int corner = 0; corner < 8; corner++) {
                    points.add(model.transformPoint(new Point3Df(
                            (corner & 1) == 0 ? bounds.min().getX() : bounds.max().getX(),
                            (corner & 2) == 0 ? bounds.min().getY() : bounds.max().getY(),
                            (corner & 4) == 0 ? bounds.min().getZ() : bounds.max().getZ())));
                }
            }
        }
        for (Bone tip : system.getEndEffectors()) {
            points.add(system.getEndEffectorPos(tip));
        }
    }
}
