package io.github.iksolver.ik;

import io.github.iksolver.engine.goals.EffectorGoal;
import io.github.iksolver.engine.kinematics.Orientations;
import io.github.iksolver.engine.kinematics.Validation;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.math.Vector3f;

import java.util.Arrays;

/**
 * What the end effector should reach: a position, an orientation, or both (a pose), in world
 * coordinates, or where it should look ({@link #gaze}: one of its axes pointed at a point), and
 * how close counts as reached. Immutable; build goals ahead and reuse them, so
 * that solving allocates nothing.
 *
 * <p>Errors are measured in the world frame: the position error is {@code target − effector}; the
 * orientation error is the rotation vector (axis times angle, radians) that turns the effector's
 * orientation into the target's. A goal is reached when the position error's length is within the
 * distance tolerance, its angle within the angle tolerance, and each of the six components within
 * its own tolerance ({@link #withAxisTolerances}): an infinite one leaves that axis free.
 *
 * <p>Where several end effectors have goals at once (a tree, {@link IkSolver#solve(double[],
 * Goal[], double[])}), each goal also has a <b>priority</b> ({@link #withPriority}, level 0, the
 * default, is met first; each lower level moves the joints only within the null space of the
 * levels above) and a <b>weight</b> ({@link #withWeight}, 1 by default): goals of one level that
 * cannot all be met trade off as weighted least squares, minimising Σ weight·|error|² (the
 * orientation error in radians times the solver's length per radian).
 */
public final class Goal {
    /** Default distance tolerance, in length units (metres for a URDF robot). */
    public static final double DEFAULT_DISTANCE_TOLERANCE = EffectorGoal.DEFAULT_DISTANCE_TOLERANCE;
    /** Default angle tolerance, in radians. */
    public static final double DEFAULT_ANGLE_TOLERANCE = EffectorGoal.DEFAULT_ANGLE_TOLERANCE;
    /** The lowest priority level a goal may have (levels run from 0, the highest, to this). */
    public static final int MAX_PRIORITY = EffectorGoal.MAX_PRIORITY;

    private final boolean hasPosition;
    private final boolean hasOrientation;
    private final double x;
    private final double y;
    private final double z;
    private final double[] rotation;
    private final Quaternion orientation;
    private final double distanceTolerance;
    private final double angleTolerance;
    private final double[] axisTolerances;
    private final double weight;
    private final int priority;
    /** A gaze's axis, unit, in the effector's frame; null for any other goal (then x, y, z are the position). */
    private final double[] gazeAxis;

    /**
     * A new goal of the default tolerances, weight and priority; {@code rotation} is {@code orientation}'s, row-major.
     */
    private Goal(boolean hasPosition, double x, double y, double z, Quaternion orientation, double[] rotation) {
        this(hasPosition, x, y, z, orientation, rotation, DEFAULT_DISTANCE_TOLERANCE, DEFAULT_ANGLE_TOLERANCE, free(),
                1, 0, null);
    }

    /**
     * @param orientation the orientation as a float quaternion, for {@link #getOrientation()}
     * @param rotation the same orientation in double, row-major: what the solver aims at
     */
    private Goal(boolean hasPosition, double x, double y, double z, Quaternion orientation, double[] rotation,
                 double distanceTolerance, double angleTolerance, double[] axisTolerances, double weight,
                         int priority, double[] gazeAxis) {
        this.gazeAxis = gazeAxis;
        this.weight = weight;
        this.priority = priority;
        this.hasPosition = hasPosition;
        this.hasOrientation = orientation != null;
        this.x = x;
        this.y = y;
        this.z = z;
        this.orientation = orientation;
        this.rotation = rotation;
        this.distanceTolerance = distanceTolerance;
        this.angleTolerance = angleTolerance;
        this.axisTolerances = axisTolerances;
    }

    private static double[] free() {
        double[] tolerances = new double[6];
        Arrays.fill(tolerances, Double.POSITIVE_INFINITY);
        return tolerances;
    }

    /**
     * @param position the target position, world frame
     * @return the goal of reaching {@code position}, in any orientation
     * @throws IllegalArgumentException if {@code position} is null
     */
    public static Goal position(Point3Df position) {
        Validation.notNull("position", position);
        return new Goal(true, position.getX(), position.getY(), position.getZ(), null, null);
    }

    /**
     * @param orientation the target orientation, world frame (normalised)
     * @return the goal of turning the end effector to {@code orientation}, anywhere
     * @throws IllegalArgumentException if {@code orientation} is null or the zero quaternion
     */
    public static Goal orientation(Quaternion orientation) {
        Quaternion checked = Orientations.checked("orientation", orientation);
        return new Goal(false, 0, 0, 0, checked, checked.toRotationMatrix());
    }

    /**
     * @param position the target position, world frame
     * @param orientation the target orientation, world frame
     * @return the goal of reaching {@code position} in {@code orientation} (normalised)
     * @throws IllegalArgumentException if an argument is null, or the quaternion is zero
     */
    public static Goal pose(Point3Df position, Quaternion orientation) {
        Validation.notNull("position", position);
        Quaternion checked = Orientations.checked("orientation", orientation);
        return new Goal(true, position.getX(), position.getY(), position.getZ(), checked, checked.toRotationMatrix());
    }

    /**
     * A position goal in double precision, for targets a float would round (about 6e-8 at 1 m).
     *
     * @param x the target's x, world frame
     * @param y the target's y
     * @param z the target's z
     * @return the goal of reaching {@code (x, y, z)}, in any orientation
     * @throws IllegalArgumentException if a coordinate is not finite or lies beyond the float range
     *     (so that {@link #getPosition()} can show it)
     */
    public static Goal position(double x, double y, double z) {
        return new Goal(true, coordinate("x", x), coordinate("y", y), coordinate("z", z), null, null);
    }

    /**
     * An orientation goal in double precision.
     *
     * @param w the quaternion's real part, world frame
     * @param x its i component
     * @param y its j component
     * @param z its k component
     * @return the goal of turning the end effector to the quaternion (of any non-zero length, normalised), anywhere
     * @throws IllegalArgumentException if a component is not finite, or all are zero
     */
    public static Goal orientation(double w, double x, double y, double z) {
        double[] rotation = Quaternion.rotationMatrix(w, x, y, z);
        return new Goal(false, 0, 0, 0, rounded(w, x, y, z), rotation);
    }

    /**
     * A pose goal in double precision: position and quaternion {@code (qw, qx, qy, qz)}.
     *
     * @param x the target's x, world frame
     * @param y the target's y
     * @param z the target's z
     * @param qw the orientation's real part, world frame
     * @param qx its i component
     * @param qy its j component
     * @param qz its k component
     * @return the goal of reaching {@code (x, y, z)} in that orientation (normalised)
     * @throws IllegalArgumentException if a value is not finite, a coordinate lies beyond the float
     *     range, or the quaternion is zero
     */
    public static Goal pose(double x, double y, double z, double qw, double qx, double qy, double qz) {
        double[] rotation = Quaternion.rotationMatrix(qw, qx, qy, qz);
        return new Goal(true, coordinate("x", x), coordinate("y", y), coordinate("z", z), rounded(qw, qx, qy, qz),
                rotation);
    }

    /**
     * A pose goal in double precision: position and a rotation matrix.
     *
     * @param x the target's x, world frame
     * @param y the target's y
     * @param z the target's z
     * @param rotationRowMajor nine values, row by row: a rotation (orthonormal, determinant +1) to within 1e-6
     * @return the goal of reaching {@code (x, y, z)} in that orientation
     * @throws IllegalArgumentException if a value is not finite, a coordinate lies beyond the float
     *     range, or the nine values are not a rotation
     */
    public static Goal pose(double x, double y, double z, double[] rotationRowMajor) {
        double[] q = Quaternion.componentsOf(rotationRowMajor);
        return pose(x, y, z, q[0], q[1], q[2], q[3]);
    }

    /**
     * A gaze: the end effector's own axis {@code axis} pointed at {@code target}, wherever the
     * effector stands and however it turns about that axis (a head or a camera looking at a point,
     * a torch aimed). Reached when the angle between the axis and the direction from the effector's
     * origin to the target is within the angle tolerance ({@link #withTolerances}; the distance
     * tolerance plays no part); a target at the effector's origin counts as met. Solved by every
     * {@link IkSolver} solve but {@link IkSolver#solvePath}, at the goal's priority and weight like
     * any other (two rows' worth of freedom: the turn about the axis is left free).
     *
     * @param target the point to look at, world frame
     * @param axis the axis that looks, in the end effector's frame (any non-zero length; normalised)
     * @return the goal
     * @throws IllegalArgumentException if an argument is null, or the axis is zero
     */
    public static Goal gaze(Point3Df target, Vector3f axis) {
        Validation.notNull("target", target);
        Validation.notNull("axis", axis);
        return gaze(target.getX(), target.getY(), target.getZ(), axis.getX(), axis.getY(), axis.getZ());
    }

    /**
     * {@link #gaze(Point3Df, Vector3f)} in double precision.
     *
     * @param x the target's x, world frame
     * @param y the target's y
     * @param z the target's z
     * @param axisX the looking axis's x, in the end effector's frame
     * @param axisY its y
     * @param axisZ its z
     * @return the goal
     * @throws IllegalArgumentException if a value is not finite, a coordinate lies beyond the float
     *     range, or the axis is zero
     */
    public static Goal gaze(double x, double y, double z, double axisX, double axisY, double axisZ) {
        double length = Math.sqrt(axisX * axisX + axisY * axisY + axisZ * axisZ);
        if (!(length > 0) || !Double.isFinite(length)) {
            throw new IllegalArgumentException("axis must be a finite, non-zero vector, was (" + axisX + ", " + axisY
                    + ", " + axisZ + ")");
        }
        double[] axis = {axisX / length, axisY / length, axisZ / length};
        return new Goal(false, coordinate("x", x), coordinate("y", y), coordinate("z", z), null, null,
                DEFAULT_DISTANCE_TOLERANCE, DEFAULT_ANGLE_TOLERANCE, free(), 1, 0, axis);
    }

    /** A goal's coordinate (this one's, a {@link CenterOfMassGoal}'s): finite and within the float range. */
    static double coordinate(String name, double value) {
        if (!(Math.abs(value) <= Float.MAX_VALUE)) {
            throw new IllegalArgumentException(name + " must be finite and within the float range, was " + value);
        }
        return value;
    }

    /**
     * Each of {@code values} a {@link #coordinate}, named {@code name[i]} when it is not: the name
     * is made only for the value refused (a mesh's vertices are tens of thousands).
     */
    static void coordinates(String name, double[] values) {
        for (int i = 0; i < values.length; i++) {
            if (!(Math.abs(values[i]) <= Float.MAX_VALUE)) {
                coordinate(name + "[" + i + "]", values[i]);
            }
        }
    }

    /** A goal's priority level (this one's, a {@link CenterOfMassGoal}'s): from 0 to {@link #MAX_PRIORITY}. */
    static void checkPriority(int priority) {
        if (priority < 0 || priority > MAX_PRIORITY) {
            throw new IllegalArgumentException("priority must be from 0 to " + MAX_PRIORITY + ", was " + priority);
        }
    }

    /** The unit float quaternion nearest {@code (w, x, y, z)}, for {@link #getOrientation()}. */
    private static Quaternion rounded(double w, double x, double y, double z) {
        double length = Math.sqrt(w * w + x * x + y * y + z * z);
        return new Quaternion((float) (w / length), (float) (x / length), (float) (y / length), (float) (z / length));
    }

    /**
     * @param distance the largest position error that counts as reached, positive
     * @param angle the largest orientation error that counts as reached, radians, positive
     * @return this goal with those tolerances
     * @throws IllegalArgumentException if a tolerance is not positive, or NaN
     */
    public Goal withTolerances(double distance, double angle) {
        positiveOrInfinite("distance", distance);
        positiveOrInfinite("angle", angle);
        return new Goal(hasPosition, x, y, z, orientation, rotation, distance, angle, axisTolerances, weight, priority,
                gazeAxis);
    }

    /**
     * Per-axis tolerances in the world frame: position along x, y, z, and rotation about x, y, z
     * (radians). {@code Double.POSITIVE_INFINITY} leaves an axis free.
     *
     * @param positionX the tolerance along x, length units
     * @param positionY the tolerance along y, length units
     * @param positionZ the tolerance along z, length units
     * @param rotationX the tolerance about x, radians
     * @param rotationY the tolerance about y, radians
     * @param rotationZ the tolerance about z, radians
     * @return this goal with those tolerances
     * @throws IllegalArgumentException if a tolerance is not positive, or NaN
     * @throws IllegalStateException for a gaze, which is judged by its angle alone
     */
    public Goal withAxisTolerances(double positionX, double positionY, double positionZ, double rotationX,
                                   double rotationY, double rotationZ) {
        if (gazeAxis != null) {
            throw new IllegalStateException("a gaze is judged by the angle between its axis and the target alone: "
                    + "give it withTolerances(distance, angle)");
        }
        double[] tolerances = {positionX, positionY, positionZ, rotationX, rotationY, rotationZ};
        String[] names = {"positionX", "positionY", "positionZ", "rotationX", "rotationY", "rotationZ"};
        for (int i = 0; i < 6; i++) {
            positiveOrInfinite(names[i], tolerances[i]);
        }
        return new Goal(hasPosition, x, y, z, orientation, rotation, distanceTolerance, angleTolerance, tolerances,
                weight, priority, gazeAxis);
    }

    /**
     * @param weight how much this goal counts against the others of its priority level when they
     *     cannot all be met: positive and finite; 1 by default
     * @return this goal with that weight
     * @throws IllegalArgumentException if the weight is not positive and finite
     */
    public Goal withWeight(double weight) {
        Validation.positive("weight", weight);
        return new Goal(hasPosition, x, y, z, orientation, rotation, distanceTolerance, angleTolerance, axisTolerances,
                weight, priority, gazeAxis);
    }

    /**
     * @param priority this goal's level: 0 (the default) is met first, and a goal of level
     *     {@code k + 1} is pursued only in the null space of levels 0 to {@code k}; from 0 to
     *     {@value #MAX_PRIORITY}
     * @return this goal with that priority
     * @throws IllegalArgumentException if the priority is out of that range
     */
    public Goal withPriority(int priority) {
        checkPriority(priority);
        return new Goal(hasPosition, x, y, z, orientation, rotation, distanceTolerance, angleTolerance, axisTolerances,
                weight, priority, gazeAxis);
    }

    /** @return the weight within its priority level, 1 unless set */
    public double getWeight() {
        return weight;
    }

    /** @return the priority level, 0 (the highest) unless set */
    public int getPriority() {
        return priority;
    }

    private static void positiveOrInfinite(String name, double value) {
        if (!(value > 0)) {
            throw new IllegalArgumentException(name + " must be positive (or infinite, for free), was " + value);
        }
    }

    /** @return whether the goal includes a position */
    public boolean hasPosition() {
        return hasPosition;
    }

    /** @return whether the goal includes an orientation */
    public boolean hasOrientation() {
        return hasOrientation;
    }

    /** @return whether the goal is a gaze ({@link #gaze}) */
    public boolean isGaze() {
        return gazeAxis != null;
    }

    /** @return the point a gaze looks at, world frame, or null for any other goal */
    public Point3Df getGazeTarget() {
        return gazeAxis != null ? Point3Df.of(x, y, z) : null;
    }

    /** @return a gaze's looking axis, unit, in the end effector's frame, or null for any other goal */
    public Vector3f getGazeAxis() {
        return gazeAxis != null ? new Vector3f((float) gazeAxis[0], (float) gazeAxis[1], (float) gazeAxis[2]) : null;
    }

    /** @return the target position, or null for an orientation goal or a gaze */
    public Point3Df getPosition() {
        return hasPosition ? Point3Df.of(x, y, z) : null;
    }

    /** @return the target orientation, or null for a position goal */
    public Quaternion getOrientation() {
        return orientation;
    }

    /** @return the distance tolerance */
    public double getDistanceTolerance() {
        return distanceTolerance;
    }

    /** @return the angle tolerance, in radians */
    public double getAngleTolerance() {
        return angleTolerance;
    }

    /** Hands this goal's terms to the engine's form of a goal. */
    void writeTo(EffectorGoal target) {
        if (gazeAxis != null) {
            target.setGaze(x, y, z, gazeAxis, angleTolerance, weight, priority);
            return;
        }
        target.set(hasPosition, hasOrientation, x, y, z, rotation, distanceTolerance, angleTolerance, axisTolerances,
                weight, priority);
    }

    @Override
    public String toString() {
        if (gazeAxis != null) {
            return "Goal(gaze at " + getGazeTarget() + " along " + getGazeAxis()
                    + (weight != 1 ? ", weight " + weight : "") + (priority != 0 ? ", priority " + priority : "") + ")";
        }
        return "Goal(" + (hasPosition ? "position " + getPosition() : "") + (hasPosition && hasOrientation ? ", " : "")
                + (hasOrientation ? "orientation " + orientation : "")
                + (weight != 1 ? ", weight " + weight : "") + (priority != 0 ? ", priority " + priority : "") + ")";
    }

    /**
     * The goal a fraction {@code t} of the way from {@code from} to this one: the position on the
     * straight line, the orientation by spherical interpolation (the shorter way round), this
     * goal's tolerances, weight and priority. Both goals of one kind (position, orientation or both).
     */
    Goal interpolatedFrom(Goal from, double t) {
        double px = from.x + t * (x - from.x);
        double py = from.y + t * (y - from.y);
        double pz = from.z + t * (z - from.z);
        Quaternion turned = null;
        double[] turnedRotation = null;
        if (hasOrientation) {
            double[] a = Quaternion.componentsOf(from.rotation);
            double[] b = Quaternion.componentsOf(rotation);
            double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
            double sign = dot < 0 ? -1 : 1;
            dot = Math.min(1, Math.abs(dot));
            double angle = Math.acos(dot);
            double wa = angle < 1e-9 ? 1 - t : Math.sin((1 - t) * angle) / Math.sin(angle);
            double wb = sign * (angle < 1e-9 ? t : Math.sin(t * angle) / Math.sin(angle));
            double[] q = new double[4];
            for (int i = 0; i < 4; i++) {
                q[i] = wa * a[i] + wb * b[i];
            }
            turnedRotation = Quaternion.rotationMatrix(q[0], q[1], q[2], q[3]);
            turned = rounded(q[0], q[1], q[2], q[3]);
        }
        return new Goal(hasPosition, px, py, pz, turned, turnedRotation, distanceTolerance, angleTolerance,
                axisTolerances, weight, priority, gazeAxis);
    }

    /** @return how far this goal lies from {@code other}: metres between positions, and radians between rotations */
    double[] distanceFrom(Goal other) {
        double metres = Math.sqrt((x - other.x) * (x - other.x) + (y - other.y) * (y - other.y)
                + (z - other.z) * (z - other.z));
        double radians = 0;
        if (hasOrientation && other.hasOrientation) {
            double trace = 0;
            for (int r = 0; r < 3; r++) {
                for (int c = 0; c < 3; c++) {
                    trace += rotation[3 * r + c] * other.rotation[3 * r + c];
                }
            }
            radians = Math.acos(Math.max(-1, Math.min(1, (trace - 1) / 2)));
        }
        return new double[] {metres, radians};
    }

    /** @return whether this goal aims at what {@code other} aims at: a position, an orientation, or both */
    boolean sameKindAs(Goal other) {
        return hasPosition == other.hasPosition && hasOrientation == other.hasOrientation;
    }
}
