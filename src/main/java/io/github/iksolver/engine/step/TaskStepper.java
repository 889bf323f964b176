package io.github.iksolver.engine.step;

import io.github.iksolver.engine.goals.EffectorGoal;
import io.github.iksolver.engine.goals.GoalErrors;
import io.github.iksolver.engine.goals.GoalLayout;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;

/**
 * One bounded Jacobian step of a tree toward its goals (a {@link GoalSet}, one {@link EffectorGoal}
 * per end effector with a goal): the heart of {@code JointSystem.moveToTarget()},
 * {@code JointSystem.solve()} and {@code IkSolver}.
 *
 * <p>Each goal has three rows for a position or an orientation and six for a pose; orientation
 * rows are weighted by a length per radian so that both kinds of error compare, and each goal's
 * rows by the square root of its weight. The step aims at most {@code maxStep} of that error
 * toward the goals (target clamping, Buss and Kim), asks a {@link StepRule} for the joint change,
 * keeps every joint within its limits by fixing a joint that would cross at its limit and solving
 * again for the rest, and is taken only if it reduces the error (halving it otherwise, then trying
 * the gradient direction). With several priority levels, "reduces" is lexicographic: the first
 * level not yet reached must fall while every level above stays reached. Accepted steps strictly
 * reduce the error, so a tree never oscillates: it converges, or comes to rest where no step
 * helps. O(N) per step for a chain and allocation-free once the work arrays fit the tree. The
 * error itself is measured by {@link GoalErrors} ({@link #errors()}).
 */
public final class TaskStepper {
    /** What a step did. */
    public enum Outcome {
        /** Every goal was already reached; nothing moved. */
        WITHIN_TOLERANCE,
        /** The joints moved and the error fell. */
        MOVED,
        /** No step in the solved directions reduces the error; nothing moved. */
        STALLED
    }

    /** Largest change of a rotating joint in one step (radians): a linear model means little beyond it. */
    public static final double MAX_JOINT_STEP = Math.PI / 4;
    /** Largest change of a prismatic joint in one step, as a fraction of the reach. */
    public static final double MAX_SLIDE_FRACTION = 0.25;
    /** Each pass fixes at least one more joint at a limit; past this many the rest just clamp. */
    private static final int MAX_LIMIT_PASSES = 6;

    private final StepEquations equations = new StepEquations();
    /** The error of the pose against the goals: what the steps reduce and the line search compares. */
    private final GoalErrors errors = new GoalErrors();
    private final GoalLayout layout = errors.layout;
    /** The line search along a step, and what it remembers of the pose the step began at. */
    private final StepSearch search = new StepSearch(errors);
    /** The error rows weighted as the Jacobian's, for {@link #reducibleError}. */
    private double[] weighted = new double[0];

    /** The error of the pose the last step or evaluation left, against its goals. */
    public GoalErrors errors() {
        return errors;
    }

    /** Every step this stepper has taken, a measure of work that does not depend on the clock. */
    public long stepsTaken() {
        return stepsTaken;
    }

    private long stepsTaken;

    /**
     * Whether {@code a} comes before {@code b} lexicographically in their first {@code levels}
     * entries, two errors within a relative {@value StepSearch#HOLD_SLACK} of each other counting as equal
     * (the drift a held level is allowed), so that a lower level decides between them.
     */
    public static boolean lexicographicallyBelow(double[] a, double[] b, int levels) {
        for (int l = 0; l < levels; l++) {
            double slack = l == levels - 1 ? 0 : StepSearch.HOLD_SLACK * Math.max(a[l], b[l]);
            if (a[l] < b[l] - slack) {
                return true;
            }
            if (a[l] > b[l] + slack) {
                return false;
            }
        }
        return false;
    }

    /**
     * Takes one step.
     *
     * @param rule how the error becomes a joint change
     * @param damping λ of the damped rules (their base, for Levenberg-Marquardt)
     * @param maxStep the largest weighted error one step aims to remove, and the farthest it may
     *     move any end effector
     * @param rotationScale the length per radian that weights orientation rows
     */
    public Outcome step(KinematicTree chain, GoalSet goals, StepRule rule, double damping, double maxStep,
                 double rotationScale) {
        return step(chain, goals, rule, damping, maxStep, rotationScale, 0);
    }

    /**
     * A step for the goals of level {@code level} and below with only the joints that move no
     * effector of a higher level's goal: those levels cannot change, however far it goes. The
     * polish of a prioritised solve, once the higher levels have reached their best.
     */
    public Outcome stepBelow(KinematicTree chain, GoalSet goals, StepRule rule, double damping, double rotationScale,
                      int level) {
        return step(chain, goals, rule, damping, Double.POSITIVE_INFINITY, rotationScale, level);
    }

    private Outcome step(KinematicTree chain, GoalSet goals, StepRule rule, double damping, double maxStep,
                         double rotationScale, int onlyBelow) {
        stepsTaken++;
        int n = chain.size();
        chain.clampIntoLimits();
        double start = errors.evaluate(chain, goals, rotationScale);
        if (errors.allReached()) {
            return Outcome.WITHIN_TOLERANCE;
        }
        int rows = layout.rows;
        equations.resize(n, rows);
        search.remember(chain, maxStep);
        double scale = start > maxStep ? maxStep / start : 1;
        fillJacobian(chain, rotationScale);
        // With several goals, the damping follows the error the joints can remove (see
        // reducibleError): goals that conflict leave a residual no step removes, and damping by
        // it would keep the solve from ever settling at the least-squares optimum. One goal keeps
        // the tuned damping by its whole error.
        double lambda = rule.damping(damping, layout.count > 1 ? Math.min(start, reducibleError(-1)) : start);
        if (layout.levels > 1) {
            if (equations.levelLambda.length < layout.levels) {
                equations.levelLambda = new double[layout.levels];
            }
            for (int l = 0; l < layout.levels; l++) {
                equations.levelLambda[l] = rule.damping(damping, Math.min(errors.levelError[l], reducibleError(l)));
            }
        }
        if (onlyBelow > 0) {
            return solveWithinLimits(chain, n, rule, lambda, scale, onlyBelow)
                    ? search.search(chain, goals, rotationScale, start, onlyBelow, equations.delta) : Outcome.STALLED;
        }
        solveWithinLimits(chain, n, rule, lambda, scale, -1);
        Outcome outcome = search.search(chain, goals, rotationScale, start, 0, equations.delta);
        if (outcome == Outcome.STALLED && rule != TransposeRule.INSTANCE) {
            // The gradient is a descent direction wherever the error can fall at all; a
            // (pseudo)inverse step that overshoots its linear model may not be.
            solveWithinLimits(chain, n, TransposeRule.INSTANCE, lambda, scale, -1);
            outcome = search.search(chain, goals, rotationScale, start, 0, equations.delta);
        }
        for (int working = 1; outcome == Outcome.STALLED && working < layout.levels; working++) {
            // A higher level at a singular least-squares best (an arm stretched toward a point out
            // of reach) has null-space directions that are not free at second order, and a lower
            // level's step that mixes them in is refused. Its joints that move no higher level's
            // effector at all are free at every order: step with those alone.
            if (solveWithinLimits(chain, n, rule, lambda, scale, working)) {
                outcome = search.search(chain, goals, rotationScale, start, working, equations.delta);
            }
        }
        return outcome;
    }

    /**
     * A step toward {@code wanted} (a joint change) that keeps the goals where they are:
     * {@code Δ = d + Jᵀ (JJᵀ + λ²I)⁻¹ (e − J d)}, the part of {@code d} in the goals' null space
     * plus the correction that holds them; returns it, one entry per joint. The chain is not moved.
     */
    public double[] nullSpaceStep(KinematicTree chain, GoalSet goals, double[] wanted, double lambda,
            double rotationScale) {
        int n = chain.size();
        errors.evaluate(chain, goals, rotationScale);
        equations.resize(n, layout.rows);
        fillJacobian(chain, rotationScale);
        fillResidual(1);
        int rows = layout.rows;
        double[] columns = equations.columns;
        if (layout.levels > 1) {
            if (equations.levelLambda.length < layout.levels) {
                equations.levelLambda = new double[layout.levels];
            }
            java.util.Arrays.fill(equations.levelLambda, 0, layout.levels, lambda);
        }
        // A new Jacobian: every block is to be solved afresh.
        equations.freeAll();
        for (int j = 0; j < n; j++) {
            int o = rows * j;
            for (int i = 0; i < rows; i++) {
                equations.residual[i] -= columns[o + i] * wanted[j];
            }
        }
        equations.solveDamped(lambda);
        for (int j = 0; j < n; j++) {
            equations.delta[j] += wanted[j];
        }
        return equations.delta;
    }

    /**
     * The weighted Jacobian of {@code goals} at the chain's values, as a step fills it (a column of
     * {@link GoalErrors#layout} rows a joint): how a goal kind's rows are checked against its
     * errors' finite differences. The array is the stepper's own, valid until its next step.
     */
    double[] jacobian(KinematicTree chain, GoalSet goals, double rotationScale) {
        errors.evaluate(chain, goals, rotationScale);
        equations.resize(chain.size(), layout.rows);
        fillJacobian(chain, rotationScale);
        return equations.columns;
    }

    /** The weighted Jacobian rows of every goal, and where each joint's nonzero rows lie. */
    private void fillJacobian(KinematicTree chain, double rotationScale) {
        int rows = layout.rows;
        double[] columns = equations.columns;
        // The rows are refilled in place: while their goals stand, the zeros of the joints that do
        // not move a goal's effector stand too, and clearing them each step cost a step a twentieth.
        // The arrangement counts every new tree or structure too (the layout ranges its rows again).
        boolean offPathZero = columns == filledColumns && layout.arrangements == filledArrangement;
        filledColumns = columns;
        filledArrangement = layout.arrangements;
        for (int k = 0; k < layout.count; k++) {
            EffectorGoal goal = layout.target(k);
            int row = layout.rowStart[k];
            int first = row;
            if (goal.centerOfMass) {
                centerOfMassRows(chain, goal, columns, rows, row, errors);
                row += 3;
            } else if (goal.gaze) {
                gazeRows(chain, goal, columns, rows, row, rotationScale);
                row += 3;
            } else if (goal.hasPosition) {
                chain.positionJacobian(goal.effector, columns, rows, row, offPathZero);
                row += 3;
            }
            if (goal.hasOrientation) {
                chain.orientationJacobian(goal.effector, columns, rows, row, rotationScale, offPathZero);
                row += 3;
            }
            if (goal.weight != 1) {
                double root = Math.sqrt(goal.weight);
                for (int j = 0; j < chain.size(); j++) {
                    for (int i = first; i < row; i++) {
                        columns[rows * j + i] *= root;
                    }
                }
            }
            if (layout.count > 1) {
                for (int i = first; i < row; i++) {
                    equations.rowLevel[i] = layout.level[k];
                    equations.goalIndex[i] = k;
                }
            }
        }
        if (layout.count > 1) {
            if (equations.goalRow.length < layout.count + 1) {
                equations.goalRow = new int[layout.count + 1];
            }
            System.arraycopy(layout.rowStart, 0, equations.goalRow, 0, layout.count);
            equations.goalRow[layout.count] = rows;
        }
        equations.goals = layout.count;
        equations.levels = layout.levels;
        equations.components = layout.components;
        equations.componentRow = layout.componentRow;
        // An inactive balance goal (the centre inside its polygon) has zero rows: leave them out of
        // every joint's range, so the other goals keep their structure.
        boolean apart = layout.balancePlace >= 0 && inactive(layout.rowStart[layout.balancePlace]);
        equations.rowFrom = apart ? layout.rowFromApart : layout.rowFrom;
        equations.rowTo = apart ? layout.rowToApart : layout.rowTo;
        // An active one is one row of rank one, solved beside the others' structure (see StepEquations).
        equations.bodyRow = layout.balancePlace >= 0 && !apart ? layout.rowStart[layout.balancePlace] : -1;
        equations.rowFromApart = layout.rowFromApart;
        equations.rowToApart = layout.rowToApart;
    }

    /** What the last {@link #fillJacobian} filled: the array and the goals' arrangement of rows. */
    private double[] filledColumns;
    private long filledArrangement = -1;
    /** Scratch of {@link #gazeRows}: each joint's world axis of rotation, three to a joint; the gaze's axis and way. */
    private double[] spin = new double[0];
    private final double[] gazeAxis = new double[3];
    private final double[] gazeToward = new double[3];

    /**
     * The rows of a gaze, the derivative of {@code a − u} (see {@code GoalErrors}): a joint turning
     * at {@code ω} turns the axis by {@code ω × a}, and moving the effector by {@code ṗ} turns
     * the direction to the target by {@code −(I − u uᵀ) ṗ / d}; scaled as an orientation's rows.
     */
    private void gazeRows(KinematicTree chain, EffectorGoal goal, double[] columns, int rows, int row, double scale) {
        int n = chain.size();
        double distance = GoalErrors.gazeDirection(chain, goal, gazeToward);
        if (!(distance >= GoalErrors.GAZE_NEAREST)) {
            // A target at the effector: met, its rows zero, as its error is.
            zeroRows(columns, rows, row, n);
            return;
        }
        int e = goal.effector;
        chain.positionJacobian(e, columns, rows, row);
        if (spin.length < 3 * n) {
            spin = new double[3 * n];
        }
        chain.orientationJacobian(e, spin, 3, 0, 1);
        GoalErrors.gazeAxisInWorld(chain, goal, gazeAxis);
        double ax = gazeAxis[0];
        double ay = gazeAxis[1];
        double az = gazeAxis[2];
        double ux = gazeToward[0];
        double uy = gazeToward[1];
        double uz = gazeToward[2];
        for (int j = 0; j < n; j++) {
            int o = rows * j + row;
            double px = columns[o];
            double py = columns[o + 1];
            double pz = columns[o + 2];
            double along = ux * px + uy * py + uz * pz;
            double wx = spin[3 * j];
            double wy = spin[3 * j + 1];
            double wz = spin[3 * j + 2];
            columns[o] = scale * (wy * az - wz * ay + (px - ux * along) / distance);
            columns[o + 1] = scale * (wz * ax - wx * az + (py - uy * along) / distance);
            columns[o + 2] = scale * (wx * ay - wy * ax + (pz - uz * along) / distance);
        }
    }

    /** Zeroes the three rows from {@code row} in every one of the {@code n} joints' columns. */
    private static void zeroRows(double[] columns, int rows, int row, int n) {
        for (int j = 0; j < n; j++) {
            int o = rows * j + row;
            columns[o] = 0;
            columns[o + 1] = 0;
            columns[o + 2] = 0;
        }
    }

    /** Whether the three error rows from {@code row} are all zero. */
    private boolean inactive(int row) {
        double[] error = errors.error;
        return error[row] == 0 && error[row + 1] == 0 && error[row + 2] == 0;
    }

    /**
     * The rows of a goal on the centre of mass: its Jacobian, z's row zero for a goal on its ground
     * projection. Balance is an inequality: inside the polygon (no error) its rows are zero, so it
     * holds nothing; outside, one row holds the direction n back to the polygon's nearest point
     * ({@code nᵀ J}, then two zero rows, as its error is laid out), so the centre may still slide
     * along the edge.
     */
    private static void centerOfMassRows(KinematicTree chain, EffectorGoal goal, double[] columns, int rows, int row,
            GoalErrors errors) {
        int n = chain.size();
        if (goal.support != null) {
            double nx = errors.balanceDirectionX;
            double ny = errors.balanceDirectionY;
            if (errors.error[row] == 0) {
                zeroRows(columns, rows, row, n);
                return;
            }
            chain.centerOfMassJacobian(columns, rows, row);
            for (int j = 0; j < n; j++) {
                int o = rows * j + row;
                columns[o] = nx * columns[o] + ny * columns[o + 1];
                columns[o + 1] = 0;
                columns[o + 2] = 0;
            }
            return;
        }
        chain.centerOfMassJacobian(columns, rows, row);
        if (goal.onGround) {
            for (int j = 0; j < n; j++) {
                columns[rows * j + row + 2] = 0;
            }
        }
    }

    /**
     * The part of the error of level {@code level} (-1: all) that joint motion can remove, in
     * length units: {@code ‖Jᵀe‖} over the root-mean-square column length of {@code J}. Zero at a
     * least-squares optimum however large the residual there; about {@code ‖e‖} for a reachable
     * goal seen from a well-conditioned pose.
     */
    private double reducibleError(int level) {
        int rows = layout.rows;
        if (weighted.length < rows) {
            weighted = new double[rows];
        }
        for (int k = 0; k < layout.count; k++) {
            EffectorGoal goal = layout.target(k);
            double factor = goal.weight == 1 ? 1 : Math.sqrt(goal.weight);
            int end = layout.rowStart[k] + goal.rows();
            for (int i = layout.rowStart[k]; i < end; i++) {
                weighted[i] = errors.error[i] * factor;
            }
        }
        double[] columns = equations.columns;
        double gradient = 0;
        double norms = 0;
        int n = equations.n;
        for (int j = 0; j < n; j++) {
            int o = rows * j;
            double g = 0;
            double c2 = 0;
            for (int i = layout.rowFrom[j]; i < layout.rowTo[j]; i++) {
                if (level >= 0 && equations.rowLevel[i] != level) {
                    continue;
                }
                double c = columns[o + i];
                g += c * weighted[i];
                c2 += c * c;
            }
            gradient += g * g;
            norms += c2;
        }
        return norms > 0 ? Math.sqrt(gradient / (norms / n)) : 0;
    }

    /** The weighted, clamped error the step aims to remove, in the system's residual. */
    private void fillResidual(double scale) {
        if (layout.count == 1 && layout.target(0).weight == 1) {
            for (int i = 0; i < layout.rows; i++) {
                equations.residual[i] = errors.error[i] * scale;
            }
            return;
        }
        for (int k = 0; k < layout.count; k++) {
            EffectorGoal goal = layout.target(k);
            double factor = goal.weight == 1 ? scale : scale * Math.sqrt(goal.weight);
            int end = layout.rowStart[k] + goal.rows();
            for (int i = layout.rowStart[k]; i < end; i++) {
                equations.residual[i] = errors.error[i] * factor;
            }
        }
    }

    /**
     * Solves for the step; with {@code onlyBelow} at a level above 0, only with the joints that
     * move no effector of a goal above that level, and returns whether any of those moves one of
     * its goals (else there is nothing to solve).
     */
    private boolean solveWithinLimits(KinematicTree chain, int n, StepRule rule, double lambda, double scale,
                                      int onlyBelow) {
        fillResidual(scale);
        boolean[] free = equations.free;
        double[] delta = equations.delta;
        equations.freeAll();
        if (onlyBelow > 0 && !holdAbove(chain, onlyBelow)) {
            return false;
        }
        if (layout.count > 1) {
            holdAtLimits(chain, n);
        }
        double maxSlide = MAX_SLIDE_FRACTION * chain.reach();
        for (int pass = 0; pass < MAX_LIMIT_PASSES; pass++) {
            rule.direction(equations, lambda);
            limitJointStep(chain, n, maxSlide);
            boolean clamped = false;
            for (int j = 0; j < n; j++) {
                if (!free[j] || chain.type(j) == KinematicTree.CONTINUOUS) {
                    continue;
                }
                double value = chain.value(j);
                double wanted = value + delta[j];
                double limited = Math.max(chain.minimum(j), Math.min(chain.maximum(j), wanted));
                if (limited != wanted) {
                    // Fix this joint at its limit and let the free joints take up what it cannot do.
                    equations.fix(j, limited - value);
                    clamped = true;
                }
            }
            if (!clamped) {
                return true;
            }
        }
        return true;
    }

    /**
     * Fixes, before the first solve, each joint that sits at a limit with the gradient of the error
     * pushing it outward: a pass would most likely fix it anyway, and leaving it out from the start
     * lets the other joints take its share at once (on the tree protocol the two-armed robot needs
     * fewer steps and passes); a step that needs the joint after all frees it again, as the next
     * step re-judges from scratch. Chains keep the plain passes: on the robot protocol the gain was
     * within the noise.
     */
    private void holdAtLimits(KinematicTree chain, int n) {
        int rows = equations.rows;
        double[] columns = equations.columns;
        for (int j = 0; j < n; j++) {
            if (chain.type(j) == KinematicTree.CONTINUOUS) {
                continue;
            }
            double v = chain.value(j);
            boolean atMin = v <= chain.minimum(j);
            boolean atMax = v >= chain.maximum(j);
            if (!atMin && !atMax) {
                continue;
            }
            int o = rows * j;
            double g = 0;
            for (int i = equations.rowFrom[j]; i < equations.rowTo[j]; i++) {
                g += columns[o + i] * equations.residual[i];
            }
            if (atMin && g < 0 || atMax && g > 0) {
                equations.fix(j, 0);
            }
        }
    }

    /**
     * Fixes every joint that moves the effector of a goal above level {@code level}; returns whether a joint moving one
     * of that level's goals stays free.
     */
    private boolean holdAbove(KinematicTree chain, int level) {
        for (int k = 0; k < layout.count; k++) {
            if (layout.level[k] < level) {
                for (int j = GoalLayout.pathStart(chain, layout.target(k)); j >= 0; j = GoalLayout.up(chain,
                        layout.target(k), j)) {
                    if (equations.free[j]) {
                        equations.fix(j, 0);
                    }
                    int leader = chain.leaderOf(j);
                    if (leader >= 0 && equations.free[leader]) {
                        equations.fix(leader, 0);
                    }
                }
            }
        }
        for (int k = 0; k < layout.count; k++) {
            if (layout.level[k] == level) {
                for (int j = GoalLayout.pathStart(chain, layout.target(k)); j >= 0; j = GoalLayout.up(chain,
                        layout.target(k), j)) {
                    int leader = chain.leaderOf(j);
                    if (equations.free[j] || leader >= 0 && equations.free[leader]) {
                        return true;
                    }
                }
            }
        }
        return false;
    }

    /** Scales the free joints' change so that none exceeds its cap; zeroes it if it is not finite. */
    private void limitJointStep(KinematicTree chain, int n, double maxSlide) {
        boolean[] free = equations.free;
        double[] delta = equations.delta;
        double scale = 1;
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                double cap = chain.type(j) == KinematicTree.PRISMATIC ? maxSlide : MAX_JOINT_STEP;
                double size = Math.abs(delta[j]);
                if (!(size <= cap)) {
                    scale = Double.isFinite(size) ? Math.min(scale, cap / size) : 0;
                }
            }
        }
        if (scale == 1) {
            return;
        }
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                delta[j] = Double.isFinite(delta[j]) ? delta[j] * scale : 0;
            }
        }
    }

}
