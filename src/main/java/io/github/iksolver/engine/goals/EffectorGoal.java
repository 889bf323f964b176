package io.github.iksolver.engine.goals;

/**
 * The engine's mutable copy of a {@code Goal}: what {@link TaskStepper} aims at. A solver owns one
 * and refills it for every goal, so that changing targets allocates nothing.
 *
 * <p>A goal is on an end effector ({@link #effector}), or on the tree's centre of mass
 * ({@link #centerOfMass}): a point, its ground projection alone ({@link #onGround}: the z row's
 * error and Jacobian are zero), or, for balance, the projection kept inside a support polygon
 * ({@link #support}: aimed at the polygon's nearest point, so the error is zero inside). Or a
 * gaze ({@link #gaze}): the effector's own axis {@link #gazeAxis} pointed at the point
 * {@code (x, y, z)}, judged by the angle between them alone.
 */
public final class EffectorGoal {
    /** The default distance tolerance, in length units (the public {@code Goal.DEFAULT_DISTANCE_TOLERANCE}). */
    public static final double DEFAULT_DISTANCE_TOLERANCE = 1e-5;
    /** The default angle tolerance, in radians (the public {@code Goal.DEFAULT_ANGLE_TOLERANCE}). */
    public static final double DEFAULT_ANGLE_TOLERANCE = 1e-4;
    /** The lowest priority level (the public {@code Goal.MAX_PRIORITY}): levels run from 0, the highest, to this. */
    public static final int MAX_PRIORITY = 15;

    public boolean hasPosition;
    public boolean hasOrientation;
    public double x;
    public double y;
    public double z;
    /** The target orientation, row-major. */
    public final double[] rotation = new double[9];
    public double distanceTolerance;
    double angleTolerance;
    final double[] axisTolerances = new double[6];
    /** Whether every axis tolerance is infinite, so that a refill of a plain position need not write them. */
    boolean axesFree;
    /** The end effector this goal is for; {@link #CENTER_OF_MASS} for a goal on the centre of mass. */
    public int effector;
    /** The {@link #effector} of a goal on the centre of mass: no end effector's. */
    public static final int CENTER_OF_MASS = -1;
    /** Whether this goal is on the centre of mass, not an end effector: three position rows. */
    public boolean centerOfMass;
    /** For a goal on the centre of mass: whether only its ground projection (x, y) counts. */
    public boolean onGround;
    /** For balance: the support polygon, x, y pairs counter-clockwise ({@link SupportPolygon}); else null. */
    public double[] support;
    /** A gaze: the effector's axis {@link #gazeAxis} points at {@code (x, y, z)}; neither position nor orientation. */
    public boolean gaze;
    /** A gaze's axis, a unit vector in the effector's frame. */
    public final double[] gazeAxis = new double[3];
    public double weight = 1;
    int priority;
    /** Counts changes, so that an evaluation against this target can be reused. */
    long revision;
    /** Counts changes to what sets a step's rows (position, orientation, priority), not to the values. */
    long shape;

    public int rows() {
        return gaze ? 3 : (hasPosition ? 3 : 0) + (hasOrientation ? 3 : 0);
    }

    /**
     * Takes a public goal's terms (the API hands them over: {@code Goal.writeTo}); the rotation is
     * row-major, {@code axisTolerances} the six per-axis tolerances.
     */
    public void set(boolean position, boolean orientation, double targetX, double targetY, double targetZ,
             double[] targetRotation, double distance, double angle, double[] axes, double goalWeight, int level) {
        revision++;
        if (hasPosition != position || hasOrientation != orientation || priority != level || centerOfMass || gaze) {
            shape++;
        }
        onEffector(false);
        hasPosition = position;
        hasOrientation = orientation;
        x = targetX;
        y = targetY;
        z = targetZ;
        if (hasOrientation) {
            System.arraycopy(targetRotation, 0, rotation, 0, 9);
        }
        distanceTolerance = distance;
        angleTolerance = angle;
        boolean free = true;
        for (int i = 0; i < 6; i++) {
            axisTolerances[i] = axes[i];
            free &= axisTolerances[i] == Double.POSITIVE_INFINITY;
        }
        axesFree = free;
        weight = goalWeight;
        priority = level;
    }

    /**
     * Becomes {@code source} with every tolerance divided by {@code factor}: the same goal, met more
     * closely (a solution polished before it is compared with others).
     */
    public void setTightened(EffectorGoal source, double factor) {
        copyFrom(source);
        distanceTolerance /= factor;
        angleTolerance /= factor;
        for (int i = 0; i < 6; i++) {
            axisTolerances[i] /= factor;
        }
    }

    /**
     * Becomes a goal on the centre of mass: at {@code (targetX, targetY, targetZ)}; with
     * {@code ground}, its ground projection at {@code (targetX, targetY)}; with a
     * {@code supportPolygon} (vertices counter-clockwise, as {@link SupportPolygon#hull} gives), its
     * projection anywhere inside that polygon. Within {@code tolerance} (length units).
     */
    public void setCenterOfMass(double targetX, double targetY, double targetZ, boolean ground,
            double[] supportPolygon, double tolerance, double goalWeight, int level) {
        revision++;
        if (!centerOfMass || !hasPosition || hasOrientation || priority != level || gaze) {
            shape++;
        }
        hasPosition = true;
        hasOrientation = false;
        centerOfMass = true;
        gaze = false;
        onGround = ground || supportPolygon != null;
        support = supportPolygon;
        effector = CENTER_OF_MASS;
        x = targetX;
        y = targetY;
        z = targetZ;
        distanceTolerance = tolerance;
        angleTolerance = DEFAULT_ANGLE_TOLERANCE;
        java.util.Arrays.fill(axisTolerances, Double.POSITIVE_INFINITY);
        axesFree = true;
        weight = goalWeight;
        priority = level;
    }

    /** A goal on the effector again, not on the centre of mass: a gaze or not. */
    private void onEffector(boolean gazing) {
        centerOfMass = false;
        onGround = false;
        support = null;
        gaze = gazing;
    }

    /**
     * Becomes a gaze: the effector's unit axis {@code axis} (its own frame) pointed at
     * {@code (targetX, targetY, targetZ)}, within {@code angle} radians.
     */
    public void setGaze(double targetX, double targetY, double targetZ, double[] axis, double angle,
            double goalWeight, int level) {
        revision++;
        if (!gaze || priority != level) {
            shape++;
        }
        onEffector(true);
        hasPosition = false;
        hasOrientation = false;
        x = targetX;
        y = targetY;
        z = targetZ;
        System.arraycopy(axis, 0, gazeAxis, 0, 3);
        // A gaze has no distance to judge; the default keeps the smallest tolerance of a solve finite.
        distanceTolerance = DEFAULT_DISTANCE_TOLERANCE;
        angleTolerance = angle;
        java.util.Arrays.fill(axisTolerances, Double.POSITIVE_INFINITY);
        axesFree = true;
        weight = goalWeight;
        priority = level;
    }

    /** A position, in any orientation, within {@code tolerance}. */
    public void setPosition(double targetX, double targetY, double targetZ, double tolerance) {
        setPosition(targetX, targetY, targetZ, tolerance, 0);
    }

    /** A position, in any orientation, within {@code tolerance}, at priority {@code level}. */
    public void setPosition(double targetX, double targetY, double targetZ, double tolerance, int level) {
        revision++;
        if (!hasPosition || hasOrientation || priority != level || centerOfMass || gaze) {
            shape++;
        }
        onEffector(false);
        hasPosition = true;
        hasOrientation = false;
        x = targetX;
        y = targetY;
        z = targetZ;
        distanceTolerance = tolerance;
        angleTolerance = DEFAULT_ANGLE_TOLERANCE;
        if (!axesFree) {
            java.util.Arrays.fill(axisTolerances, Double.POSITIVE_INFINITY);
            axesFree = true;
        }
        weight = 1;
        priority = level;
    }

    /** Adds an orientation, a row-major rotation, within {@code tolerance} radians. */
    void setOrientation(double[] rowMajor, double tolerance) {
        revision++;
        if (!hasOrientation) {
            shape++;
        }
        hasOrientation = true;
        System.arraycopy(rowMajor, 0, rotation, 0, 9);
        angleTolerance = tolerance;
    }

    /** Makes this target the same goal as {@code other}. */
    public void copyFrom(EffectorGoal other) {
        revision++;
        if (hasPosition != other.hasPosition || hasOrientation != other.hasOrientation || priority != other.priority
                || centerOfMass != other.centerOfMass || gaze != other.gaze) {
            shape++;
        }
        centerOfMass = other.centerOfMass;
        gaze = other.gaze;
        System.arraycopy(other.gazeAxis, 0, gazeAxis, 0, 3);
        onGround = other.onGround;
        support = other.support;
        hasPosition = other.hasPosition;
        hasOrientation = other.hasOrientation;
        x = other.x;
        y = other.y;
        z = other.z;
        System.arraycopy(other.rotation, 0, rotation, 0, 9);
        distanceTolerance = other.distanceTolerance;
        angleTolerance = other.angleTolerance;
        System.arraycopy(other.axisTolerances, 0, axisTolerances, 0, 6);
        axesFree = other.axesFree;
        effector = other.effector;
        weight = other.weight;
        priority = other.priority;
    }

    /** Moves the position, keeping everything else (the rows stay as they are). */
    public void moveTo(double targetX, double targetY, double targetZ) {
        revision++;
        x = targetX;
        y = targetY;
        z = targetZ;
    }
}
