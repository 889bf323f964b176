package io.github.iksolver.ik;

import io.github.iksolver.engine.goals.EffectorGoal;
import io.github.iksolver.engine.goals.SupportPolygon;
import io.github.iksolver.engine.kinematics.Validation;

import java.util.Arrays;

/**
 * A goal on a robot's centre of mass (the mass-weighted mean of its links' {@code <inertial>}
 * masses, or of its bones' masses), in the world frame, z up: a point ({@link #at}), a point of its
 * ground projection with its height free ({@link #over}), or balance ({@link #inside}): its ground
 * projection anywhere inside the support polygon, the convex hull of the contact points given
 * (or of the links in contact, from their collision geometry: {@link #insideContacts}).
 * Balance is an inequality: inactive while the projection lies inside, it holds the projection at
 * the polygon's edge when the other goals would take it out, and is not a pull toward the middle.
 * Set it on a solver with {@link IkSolver#setCenterOfMassGoal}; like a {@link Goal} it has a
 * tolerance, a weight and a priority (contacts first, balance with them or next, hands below).
 * Immutable.
 */
public final class CenterOfMassGoal {
    private final double x;
    private final double y;
    private final double z;
    private final boolean onGround;
    /** The support polygon, counter-clockwise x, y pairs; null for a point goal. */
    private final double[] support;
    private final double tolerance;
    private final double weight;
    private final int priority;

    private CenterOfMassGoal(double x, double y, double z, boolean onGround, double[] support, double tolerance,
            double weight, int priority) {
        this.x = x;
        this.y = y;
        this.z = z;
        this.onGround = onGround;
        this.support = support;
        this.tolerance = tolerance;
        this.weight = weight;
        this.priority = priority;
    }

    /**
     * @param x the centre of mass's target, world frame, in the robot's length unit
     * @param y likewise
     * @param z likewise
     * @return the goal of the centre of mass at that point
     * @throws IllegalArgumentException if a coordinate is not finite or beyond the float range
     */
    public static CenterOfMassGoal at(double x, double y, double z) {
        Goal.coordinate("x", x);
        Goal.coordinate("y", y);
        Goal.coordinate("z", z);
        return new CenterOfMassGoal(x, y, z, false, null, Goal.DEFAULT_DISTANCE_TOLERANCE, 1, 0);
    }

    /**
     * @param x the ground point the centre of mass should stand over, world frame
     * @param y likewise
     * @return the goal of the centre of mass's ground projection (x, y) at that point, at any height
     * @throws IllegalArgumentException if a coordinate is not finite or beyond the float range
     */
    public static CenterOfMassGoal over(double x, double y) {
        Goal.coordinate("x", x);
        Goal.coordinate("y", y);
        return new CenterOfMassGoal(x, y, 0, true, null, Goal.DEFAULT_DISTANCE_TOLERANCE, 1, 0);
    }

    /**
     * Balance: the centre of mass's ground projection inside the convex hull of
     * {@code groundPoints} (the contact points of the links in contact, or any polygon's corners,
     * in any order).
     *
     * @param groundPoints x, y pairs, world frame: at least one point
     * @return the goal of the projection lying inside that hull (on its edge counts)
     * @throws IllegalArgumentException if the array is null, empty, of odd length, or holds a
     *     non-finite value or one beyond the float range
     */
    public static CenterOfMassGoal inside(double... groundPoints) {
        Validation.notNull("groundPoints", groundPoints);
        if (groundPoints.length < 2 || groundPoints.length % 2 != 0) {
            throw new IllegalArgumentException("groundPoints must hold x, y pairs, at least one, had "
                    + groundPoints.length + " values");
        }
        Goal.coordinates("groundPoints", groundPoints);
        double[] hull = SupportPolygon.hull(groundPoints.clone());
        return new CenterOfMassGoal(hull[0], hull[1], 0, true, hull, Goal.DEFAULT_DISTANCE_TOLERANCE, 1, 0);
    }

    /**
     * Balance over links in contact as they stand: {@link #inside} the contact points of each
     * link's body (the link and the links fixed to it, such as a foot under its sole frame), taken
     * from its URDF collision geometry at the system's present pose: of its boxes' corners, its
     * cylinders' rims and its spheres' lowest points, those within 5 mm of the body's lowest. Call
     * it with the robot standing; a collision mesh is not read here (give its points to
     * {@link #inside}; the viewer's robot window takes them from the meshes it draws).
     *
     * @param robot the URDF the system was read from
     * @param system the system, in its present pose (world frame, z up)
     * @param links the links in contact: at least one
     * @return the balance goal over those contacts
     * @throws IllegalArgumentException if an argument is null, {@code links} is empty, a link is not
     *     the system's, or a contact's body has no collision box, cylinder or sphere
     */
    public static CenterOfMassGoal insideContacts(UrdfRobot robot, JointSystem system, String... links) {
        Validation.notNull("robot", robot);
        Validation.notNull("system", system);
        Validation.notNull("links", links);
        if (links.length == 0) {
            throw new IllegalArgumentException("links must name at least one link in contact, was empty");
        }
        for (int i = 0; i < links.length; i++) {
            Validation.notNull("links[" + i + "]", links[i]);
        }
        return insideLowestPoints(ContactPoints.of(robot, system, links));
    }

    /**
     * Balance over bodies in contact given by points of their surfaces (a foot mesh's vertices,
     * say): of each body, the points within 5 mm of its lowest touch the ground, and the goal is
     * {@link #inside} them all.
     *
     * @param bodies per body in contact, x, y, z triples, world frame, z up: at least one body, each
     *     with at least one point
     * @return the balance goal over those contacts
     * @throws IllegalArgumentException if an argument is null or empty, a body's length is not a
     *     positive multiple of 3, or a value is not finite or beyond the float range
     */
    public static CenterOfMassGoal insideLowestPoints(double[]... bodies) {
        Validation.notNull("bodies", bodies);
        if (bodies.length == 0) {
            throw new IllegalArgumentException("bodies must hold at least one body in contact, was empty");
        }
        for (int b = 0; b < bodies.length; b++) {
            Validation.notNull("bodies[" + b + "]", bodies[b]);
            if (bodies[b].length == 0 || bodies[b].length % 3 != 0) {
                throw new IllegalArgumentException("bodies[" + b + "] must hold x, y, z triples, at least one, had "
                        + bodies[b].length + " values");
            }
            Goal.coordinates("bodies[" + b + "]", bodies[b]);
        }
        return inside(ContactPoints.lowest(bodies));
    }

    /**
     * @param distance how far the centre of mass (or its projection, or the polygon) may be from the
     *     target and count as reached, in length units: positive and finite
     * @return this goal with that tolerance
     * @throws IllegalArgumentException if the tolerance is not positive and finite
     */
    public CenterOfMassGoal withTolerance(double distance) {
        Validation.positive("distance", distance);
        return new CenterOfMassGoal(x, y, z, onGround, support, distance, weight, priority);
    }

    /**
     * @param weight how much this goal counts against the others of its priority level when they
     *     cannot all be met: positive and finite; 1 by default
     * @return this goal with that weight
     * @throws IllegalArgumentException if the weight is not positive and finite
     */
    public CenterOfMassGoal withWeight(double weight) {
        Validation.positive("weight", weight);
        return new CenterOfMassGoal(x, y, z, onGround, support, tolerance, weight, priority);
    }

    /**
     * @param priority this goal's level, as {@link Goal#withPriority}: 0 (the default) first
     * @return this goal with that priority
     * @throws IllegalArgumentException if the priority is not from 0 to {@link Goal#MAX_PRIORITY}
     */
    public CenterOfMassGoal withPriority(int priority) {
        Goal.checkPriority(priority);
        return new CenterOfMassGoal(x, y, z, onGround, support, tolerance, weight, priority);
    }

    /** @return whether this is balance: the projection inside a support polygon ({@link #inside}) */
    public boolean isBalance() {
        return support != null;
    }

    /** @return whether only the ground projection counts ({@link #over} and {@link #inside}) */
    public boolean isOnGround() {
        return onGround;
    }

    /**
     * @return the support polygon's corners, counter-clockwise x, y pairs (the convex hull of the
     *     points given); empty for a point goal
     */
    public double[] getSupportPolygon() {
        return support == null ? new double[0] : support.clone();
    }

    /**
     * How far a ground point lies inside this goal's support polygon: its least distance to an
     * edge, in length units, negative outside (a balance check of any answer: pass the
     * {@link IkSolver#getCenterOfMass centre of mass}'s x and y).
     *
     * @param x the point, world frame
     * @param y likewise
     * @return the distance inside (negative: outside); for a goal that is not balance, minus the
     *     distance to its target's ground point
     */
    public double distanceInside(double x, double y) {
        return SupportPolygon.insideBy(support != null ? support : new double[] {this.x, this.y}, x, y);
    }

    /**
     * @return the target: x, y, z for {@link #at}, x, y (z 0) for {@link #over}; the polygon's first corner for
     *     balance
     */
    public double[] getTarget() {
        return new double[] {x, y, z};
    }

    /** @return the tolerance, in length units */
    public double getTolerance() {
        return tolerance;
    }

    /** @return the weight within its priority level */
    public double getWeight() {
        return weight;
    }

    /** @return the priority level, 0 the highest */
    public int getPriority() {
        return priority;
    }

    void writeTo(EffectorGoal target) {
        target.setCenterOfMass(x, y, z, onGround, support, tolerance, weight, priority);
    }

    @Override
    public String toString() {
        String what = support != null ? "inside " + Arrays.toString(support)
                : onGround ? "over (" + x + ", " + y + ")" : "at (" + x + ", " + y + ", " + z + ")";
        return "CenterOfMassGoal(" + what + (weight != 1 ? ", weight " + weight : "")
                + (priority != 0 ? ", priority " + priority : "") + ")";
    }
}
