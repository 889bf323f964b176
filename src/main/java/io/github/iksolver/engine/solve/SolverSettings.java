package io.github.iksolver.engine.solve;

import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.kinematics.Validation;

import java.time.Duration;

/**
 * Everything that shapes a solve or a frame, and the one set of defaults: what
 * {@code JointSystem}, {@code IkSolver} and the main loop's plans each hold one of, and what the
 * engine reads. Values that scale with the tree (damping, tolerance, step, the length per radian
 * of orientation errors) are stored as set, NaN meaning "the default fraction of the reach", and
 * resolved against the tree when used, so that a tree whose bones change keeps its defaults.
 * Mutable and confined to its owner's thread.
 */
public final class SolverSettings {
    /** λ of damped least squares in a frame of {@code moveToTarget()}, as a fraction of the reach. */
    public static final double FRAME_DAMPING_FRACTION = 0.05;
    /** λ₀ of the Levenberg-Marquardt solve, as a fraction of the reach: the damping left at the goal. */
    static final double SOLVE_DAMPING_FRACTION = 0.001;
    /** The clamp on one frame's end-effector error, as a fraction of the reach. */
    public static final double MAX_STEP_FRACTION = 0.1;
    /** The distance within which a goal counts as reached, as a fraction of the reach. */
    public static final double TOLERANCE_FRACTION = 1e-5;
    /** How much a radian of orientation error weighs against position, as a fraction of the reach. */
    public static final double ROTATION_WEIGHT_FRACTION = 0.1;
    /** The work bound of the manual's {@code solve()}: generous, for chains of any length. */
    public static final int SYSTEM_MAX_ITERATIONS = 10_000;
    /**
     * The work bound of an {@code IkSolver} solve: almost nine times the most that any of 33,000
     * reachable targets on the shipped robots and the 100-joint snake needed (226).
     */
    public static final int ENGINE_MAX_ITERATIONS = 2_000;
    /** The seed every solve reseeds its restart generator with. */
    public static final long SEED = 42;

    public double damping = Double.NaN;
    public double tolerance = Double.NaN;
    public double maxStepFraction = MAX_STEP_FRACTION;
    public int maxIterations;
    /** Null for none, the default: then {@link #budgetNanos} is {@code Long.MAX_VALUE} and the clock is never read. */
    public Duration timeBudget;
    long budgetNanos = Long.MAX_VALUE;
    public long seed = SEED;
    /** Whether an arm with a closed form is solved by it (see {@code SolutionSearch}); on by default. */
    public boolean closedForm = true;
    /** The time a frame of the main loop stands for, in seconds, which bounds it by the joints' speeds; 0: none. */
    public double frameTime;

    private SolverSettings(int maxIterations) {
        this.maxIterations = maxIterations;
    }

    /** The defaults of the manual's {@code JointSystem}. */
    public static SolverSettings forJointSystem() {
        return new SolverSettings(SYSTEM_MAX_ITERATIONS);
    }

    /** The defaults of an {@code IkSolver}. */
    public static SolverSettings forEngine() {
        return new SolverSettings(ENGINE_MAX_ITERATIONS);
    }

    /** Copies every value of {@code other} into these settings. */
    public void copyFrom(SolverSettings other) {
        damping = other.damping;
        tolerance = other.tolerance;
        maxStepFraction = other.maxStepFraction;
        maxIterations = other.maxIterations;
        timeBudget = other.timeBudget;
        budgetNanos = other.budgetNanos;
        seed = other.seed;
        closedForm = other.closedForm;
        frameTime = other.frameTime;
    }

    public void setTimeBudget(Duration budget) {
        timeBudget = budget;
        budgetNanos = budget == null ? Long.MAX_VALUE : Validation.nanos(budget);
    }

    /**
     * The length every default scales with: the chain's reach, or one length unit for a chain
     * that reaches nowhere (every effector on its joints' axes: a pan-tilt head that only aims),
     * whose orientation goals must still weigh and whose frames must still step.
     */
    private static double scale(KinematicTree chain) {
        double reach = chain.reach();
        return reach > 0 ? reach : 1;
    }

    /** λ of a frame's damped least squares, length units. */
    public double frameDamping(KinematicTree chain) {
        return Double.isNaN(damping) ? FRAME_DAMPING_FRACTION * scale(chain) : damping;
    }

    /** λ₀ of the Levenberg-Marquardt solve; never zero, so that the damping stays positive. */
    double solveDamping(KinematicTree chain) {
        return SOLVE_DAMPING_FRACTION * scale(chain);
    }

    public double tolerance(KinematicTree chain) {
        return Double.isNaN(tolerance) ? TOLERANCE_FRACTION * scale(chain) : tolerance;
    }

    public double maxStep(KinematicTree chain) {
        return maxStepFraction * scale(chain);
    }

    /** The length per radian that weighs orientation errors against position errors. */
    public double rotationScale(KinematicTree chain) {
        return ROTATION_WEIGHT_FRACTION * scale(chain);
    }
}
