package io.github.iksolver.engine.goals;

import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.kinematics.Orientations;

/**
 * The error of a tree's pose against its goals (a {@link GoalSet}): each goal's rows (position
 * {@code target − effector}, orientation the rotation vector to the target, scaled by a length per
 * radian), each goal's distance and angle, whether it is reached (its tolerances, and each axis's),
 * and the weighted sums per priority level and per independent component that the stepper's line
 * search compares. An evaluation is cached: the same tree, pose and goals give it back at once, as
 * the steps of a solve ask for it again and again. Allocation-free once grown.
 */
public final class GoalErrors {
    public final GoalLayout layout = new GoalLayout();
    /** Unweighted error rows of the last evaluation, in the layout's order. */
    public double[] error = new double[6];
    private final double[] quaternion = new double[4];
    /** What the last evaluation was of, so that the next one can be reused. */
    private KinematicTree evaluatedChain;
    private long evaluatedChainRevision;
    private long evaluatedStructure = -1;
    private GoalSet evaluatedTargets;
    private long evaluatedTargetsRevision;
    private double evaluatedScale;
    private double weightedError;
    private double positionError;
    private double orientationError;
    /** Per priority level: the weighted error and whether every goal of it is reached. */
    public double[] levelError = new double[1];
    public boolean[] levelReached = new boolean[1];
    /** Per independent component: the squared weighted error. */
    public double[] componentError = new double[1];

    /**
     * Takes every goal as one priority level ({@code true}) or each at its own ({@code false}); the
     * next evaluation arranges the goals again. Goals that can all be met are met the same either
     * way, and one level converges in far fewer steps: the solver tries that first.
     */
    public void mergeLevels(boolean merge) {
        if (layout.merged != merge) {
            layout.merged = merge;
            evaluatedTargets = null;
        }
    }

    /** The goal set and its revision the last evaluation was of: a new solve's goals show as a change here. */
    public GoalSet evaluatedTargets() {
        return evaluatedTargets;
    }

    public long evaluatedTargetsRevision() {
        return evaluatedTargetsRevision;
    }

    /** The weighted error (length units, orientation rows scaled) after the last step or evaluation. */
    public double weightedError() {
        return weightedError;
    }

    /** The largest distance from an end effector to its goal's position after the last step; 0 without one. */
    public double positionError() {
        return positionError;
    }

    /** The largest angle between an end effector's and its goal's orientation after the last step; 0 without one. */
    public double orientationError() {
        return orientationError;
    }

    /** After an evaluation: the distance of goal {@code i}'s effector from its position (0 without one). */
    public double positionError(int i) {
        return layout.positionError[i];
    }

    /** After an evaluation: the orientation error of goal {@code i} in radians (0 without one). */
    public double orientationError(int i) {
        return layout.orientationError[i];
    }

    /** After an evaluation: whether goal {@code i} (in the layout's order) is reached. */
    public boolean reached(int i) {
        return reached(layout.target(i), layout.rowStart[i], layout.positionError[i], layout.orientationError[i],
                evaluatedScale);
    }

    /** After an evaluation: how many goals there are. */
    public int goalCount() {
        return layout.count;
    }

    /** After an evaluation: goal {@code i}, in the order of the per-goal accessors. */
    public EffectorGoal goal(int i) {
        return layout.target(i);
    }

    /** After an evaluation: whether joint {@code joint} moves some goal's effector. */
    public boolean movesGoal(int joint) {
        return layout.rowFrom[joint] < layout.rowTo[joint];
    }

    /** After an evaluation: how many priority levels the goals have. */
    public int levels() {
        return layout.levels;
    }

    /**
     * After an evaluation: writes each level's weighted error into {@code out}, 0 for a level
     * whose goals are all reached, so that two configurations compare lexicographically.
     */
    public void levelErrors(double[] out) {
        allReached();
        for (int l = 0; l < layout.levels; l++) {
            out[l] = levelReached[l] ? 0 : levelError[l];
        }
    }

    /** Evaluates the error of the tree's current pose against its goals; returns the weighted error. */
    public double evaluate(KinematicTree chain, GoalSet goals, double rotationScale) {
        long goalsRevision = goals.revision();
        // The same goals on the same tree (a line search's trials): the layout stands.
        boolean sameGoals = chain == evaluatedChain && goals == evaluatedTargets
                && goalsRevision == evaluatedTargetsRevision && chain.structureRevision() == evaluatedStructure;
        if (sameGoals && chain.revision() == evaluatedChainRevision && rotationScale == evaluatedScale) {
            return weightedError;
        }
        // Kept apart, so that this check, the common case of the steps' own evaluations, inlines.
        return recompute(chain, goals, rotationScale, goalsRevision, sameGoals);
    }

    private double recompute(KinematicTree chain, GoalSet goals, double rotationScale, long goalsRevision,
                             boolean sameGoals) {
        evaluatedChain = chain;
        evaluatedChainRevision = chain.revision();
        evaluatedStructure = chain.structureRevision();
        evaluatedTargets = goals;
        evaluatedTargetsRevision = goalsRevision;
        evaluatedScale = rotationScale;
        chain.update();
        if (!sameGoals) {
            layout.arrange(chain, goals, goalsRevision);
        }
        if (error.length < layout.rows) {
            error = new double[layout.rows];
        }
        return layout.count == 1 ? evaluateOne(chain, rotationScale) : evaluateMany(chain, rotationScale);
    }

    /** One goal, the manual's case and every chain's: no levels or components to add up. */
    private double evaluateOne(KinematicTree chain, double rotationScale) {
        EffectorGoal goal = layout.target(0);
        double own = goalError(chain, goal, 0, rotationScale);
        positionError = lastDistance;
        orientationError = lastAngle;
        layout.positionError[0] = lastDistance;
        layout.orientationError[0] = lastAngle;
        weightedError = Math.sqrt(goal.weight * own);
        componentError[0] = goal.weight * own;
        levelError[0] = weightedError;
        judged = false;
        return weightedError;
    }

    private double evaluateMany(KinematicTree chain, double rotationScale) {
        int levels = layout.levels;
        if (levelError.length < levels) {
            levelError = new double[levels];
            levelReached = new boolean[levels];
        }
        for (int l = 0; l < levels; l++) {
            levelError[l] = 0;
            levelReached[l] = true;
        }
        int components = layout.components;
        if (componentError.length < components) {
            componentError = new double[components];
        }
        for (int c = 0; c < components; c++) {
            componentError[c] = 0;
        }
        positionError = 0;
        orientationError = 0;
        double squared = 0;
        for (int k = 0; k < layout.count; k++) {
            EffectorGoal goal = layout.target(k);
            double own = goalError(chain, goal, layout.rowStart[k], rotationScale);
            layout.positionError[k] = lastDistance;
            layout.orientationError[k] = lastAngle;
            positionError = Math.max(positionError, lastDistance);
            orientationError = Math.max(orientationError, lastAngle);
            squared += goal.weight * own;
            componentError[layout.componentOf[k]] += goal.weight * own;
            if (levels > 1) {
                // Reached-ness is judged lazily with one level; the line search needs it per level with several.
                int level = layout.level[k];
                levelError[level] += goal.weight * own;
                levelReached[level] &= reached(goal, layout.rowStart[k], lastDistance, lastAngle, rotationScale);
            }
        }
        if (levels > 1) {
            for (int l = 0; l < levels; l++) {
                levelError[l] = Math.sqrt(levelError[l]);
            }
        }
        weightedError = Math.sqrt(squared);
        if (levels == 1) {
            levelError[0] = weightedError;
            judged = false;
        }
        return weightedError;
    }

    private double lastDistance;
    private double lastAngle;
    /** With one level, whether {@link #levelReached} has been judged since the last evaluation. */
    private boolean judged;

    /**
     * Writes one goal's error rows from {@code row}; returns its squared (unweighted) length, leaves distance and angle
     * in the fields.
     */
    private double goalError(KinematicTree chain, EffectorGoal goal, int row, double rotationScale) {
        int e = goal.effector;
        double own = 0;
        lastDistance = 0;
        lastAngle = 0;
        if (goal.centerOfMass) {
            return centerOfMassError(chain, goal, row);
        }
        if (goal.gaze) {
            return gazeError(chain, goal, row, rotationScale);
        }
        if (goal.hasPosition) {
            double ex = goal.x - chain.effector(e, 0);
            double ey = goal.y - chain.effector(e, 1);
            double ez = goal.z - chain.effector(e, 2);
            error[row] = ex;
            error[row + 1] = ey;
            error[row + 2] = ez;
            own = ex * ex + ey * ey + ez * ez;
            lastDistance = Math.sqrt(own);
            row += 3;
        }
        if (goal.hasOrientation) {
            lastAngle = Orientations.error(goal.rotation, chain, e, error, row, rotationScale, quaternion);
            own += error[row] * error[row] + error[row + 1] * error[row + 1] + error[row + 2] * error[row + 2];
        }
        return own;
    }

    /** Scratch of {@link #gazeError}: the gaze's axis in the world, and the way to its target. */
    private final double[] gazeAxis = new double[3];
    private final double[] gazeToward = new double[3];

    /**
     * The unit direction from a gaze's effector to its target, into {@code out}; returns their
     * distance. Below {@link #GAZE_NEAREST} the direction is none, and {@code out} is left as it was.
     */
    public static double gazeDirection(KinematicTree chain, EffectorGoal goal, double[] out) {
        double dx = goal.x - chain.effector(goal.effector, 0);
        double dy = goal.y - chain.effector(goal.effector, 1);
        double dz = goal.z - chain.effector(goal.effector, 2);
        double distance = Math.sqrt(dx * dx + dy * dy + dz * dz);
        if (distance >= GAZE_NEAREST) {
            out[0] = dx / distance;
            out[1] = dy / distance;
            out[2] = dz / distance;
        }
        return distance;
    }

    /** A gaze's axis turned into the world by its effector's present rotation, into {@code out}. */
    public static void gazeAxisInWorld(KinematicTree chain, EffectorGoal goal, double[] out) {
        double[] a = goal.gazeAxis;
        for (int r = 0; r < 3; r++) {
            out[r] = chain.effectorRotation(goal.effector, r, 0) * a[0]
                    + chain.effectorRotation(goal.effector, r, 1) * a[1]
                    + chain.effectorRotation(goal.effector, r, 2) * a[2];
        }
    }

    /** A gaze's target closer than this to the effector's origin (length units) has no direction: it counts as met. */
    public static final double GAZE_NEAREST = 1e-9;

    /**
     * A gaze: the rows {@code u − a}, scaled as an orientation's, where {@code a} is the gaze axis
     * in the world and {@code u} the unit direction from the effector to the target; about the
     * angle between them, which {@code lastAngle} holds exactly. Zero when the target lies at the
     * effector ({@link #GAZE_NEAREST}).
     */
    private double gazeError(KinematicTree chain, EffectorGoal goal, int row, double rotationScale) {
        if (!(gazeDirection(chain, goal, gazeToward) >= GAZE_NEAREST)) {
            error[row] = 0;
            error[row + 1] = 0;
            error[row + 2] = 0;
            return 0;
        }
        gazeAxisInWorld(chain, goal, gazeAxis);
        double ax = gazeAxis[0];
        double ay = gazeAxis[1];
        double az = gazeAxis[2];
        double ux = gazeToward[0];
        double uy = gazeToward[1];
        double uz = gazeToward[2];
        double cx = ay * uz - az * uy;
        double cy = az * ux - ax * uz;
        double cz = ax * uy - ay * ux;
        lastAngle = Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), ax * ux + ay * uy + az * uz);
        error[row] = rotationScale * (ux - ax);
        error[row + 1] = rotationScale * (uy - ay);
        error[row + 2] = rotationScale * (uz - az);
        return error[row] * error[row] + error[row + 1] * error[row + 1] + error[row + 2] * error[row + 2];
    }

    /** Scratch of {@link #centerOfMassError}: the centre, and the support polygon's point nearest its projection. */
    private final double[] center = new double[3];
    private final double[] aim = new double[2];

    /**
     * For balance, after an evaluation: the unit direction from the centre of mass's projection
     * back to the support polygon (0, 0 inside it). A balance goal's rows are its distance outside
     * along that direction, then two zeros: one row of rank one, which the step's equations solve
     * beside the other goals' structure.
     */
    public double balanceDirectionX;
    public double balanceDirectionY;

    /**
     * A goal on the centre of mass: the rows {@code target − centre}, z's 0 for a goal on its
     * ground projection; for balance the target is the support polygon's point nearest the
     * projection, so the error is 0 inside the polygon and pulls back to its edge outside, its
     * rows {@code (distance, 0, 0)} along {@link #balanceDirectionX}.
     */
    private double centerOfMassError(KinematicTree chain, EffectorGoal goal, int row) {
        chain.centerOfMass(center);
        if (goal.support != null) {
            SupportPolygon.nearest(goal.support, center[0], center[1], aim);
            double ex = aim[0] - center[0];
            double ey = aim[1] - center[1];
            double distance = Math.sqrt(ex * ex + ey * ey);
            balanceDirectionX = distance > 0 ? ex / distance : 0;
            balanceDirectionY = distance > 0 ? ey / distance : 0;
            error[row] = distance;
            error[row + 1] = 0;
            error[row + 2] = 0;
            lastDistance = distance;
            return distance * distance;
        }
        double ex = goal.x - center[0];
        double ey = goal.y - center[1];
        double ez = goal.onGround ? 0 : goal.z - center[2];
        error[row] = ex;
        error[row + 1] = ey;
        error[row + 2] = ez;
        double own = ex * ex + ey * ey + ez * ez;
        lastDistance = Math.sqrt(own);
        return own;
    }

    private boolean reached(EffectorGoal goal, int row, double distance, double angle, double rotationScale) {
        if (distance > goal.distanceTolerance || angle > goal.angleTolerance) {
            return false;
        }
        if (goal.axesFree) {
            return true;
        }
        if (goal.hasPosition) {
            for (int i = 0; i < 3; i++) {
                if (Math.abs(error[row + i]) > goal.axisTolerances[i]) {
                    return false;
                }
            }
            row += 3;
        }
        if (goal.hasOrientation) {
            for (int i = 0; i < 3; i++) {
                if (Math.abs(error[row + i]) > goal.axisTolerances[3 + i] * rotationScale) {
                    return false;
                }
            }
        }
        return true;
    }

    /** After {@link #evaluate}: whether every goal counts as reached. */
    public boolean allReached() {
        if (layout.levels == 1 && !judged) {
            boolean all = true;
            for (int k = 0; k < layout.count; k++) {
                all &= reached(layout.target(k), layout.rowStart[k], layout.positionError[k],
                        layout.orientationError[k], evaluatedScale);
            }
            levelReached[0] = all;
            judged = true;
        }
        for (int l = 0; l < layout.levels; l++) {
            if (!levelReached[l]) {
                return false;
            }
        }
        return true;
    }
}
