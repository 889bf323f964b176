package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;

import java.time.Duration;
import java.util.Optional;

/**
 * Inverse kinematics for callers who solve many targets: {@code IkSolver solver =
 * robotArm.newSolver()}, then {@code solver.solve(start, goal, out)} as often as needed.
 *
 * <p>Joint values are {@code double[]} in SI units: radians, and metres for prismatic joints (in
 * general, the chain's length unit). A solve allocates nothing. The solver owns a copy of its
 * chain, so one instance per thread runs independently of every other.
 *
 * <p>The method is Levenberg-Marquardt: damped least squares whose damping grows with the error
 * (after Sugihara, λ² = λ₀² + 0.15 ‖e‖²), with joint limits kept inside the step (a joint that would
 * cross is fixed at its limit and the others solved again), a step taken only if it reduces the
 * error, and, when progress stalls in a local minimum or at a limit, a restart from a
 * pseudo-random configuration within the limits. Continuous joints wrap to (−π, π]; revolute and
 * prismatic joints never leave their limits. It stops at the goal, or when its work bound runs out
 * ({@link #getMaxIterations()}, {@value #DEFAULT_MAX_ITERATIONS} steps by default) with the best
 * configuration found. The restarts are drawn from a generator reseeded with {@link #getSeed()}
 * at every solve, so the same start, goal and seed give the same answer, to the bit, cold or warm,
 * on any machine. A time budget ({@link #setTimeBudget}) is an optional cap on top; an answer the
 * clock cut short depends on the machine.
 */
public final class IkSolver {
    /** What a solve achieved. */
    public enum Status {
        /** The goal was reached within its tolerances. */
        SOLVED,
        /** The goal was not reached before the budget ran out (or it is out of reach): the answer is the closest configuration found. */
        BEST_EFFORT
    }

    /**
     * The default work bound of one solve, in steps (restarts included): almost nine times the
     * most that any of 33,000 reachable targets on the shipped robots and the 100-joint snake
     * needed (226). An unreachable target spends all of it: about 0.8 to 0.9 ms warm on a 6- or
     * 7-joint arm, 7 ms on the snake.
     */
    public static final int DEFAULT_MAX_ITERATIONS = 2_000;
    /**
     * The default seed of the restart generator, of {@link IkSolver} and {@link JointSystem#solve()}
     * alike. Every solve reseeds its generator with the solver's seed, so a solve depends only on
     * the chain, the start, the goal and the seed (and on the time budget, where that cuts it short).
     */
    public static final long DEFAULT_SEED = 42;
    /** The smallest damping λ₀, as a fraction of the reach. */
    static final double DAMPING_FRACTION = 0.001;

    private final KinematicChain chain;
    private final TaskStepper stepper = new TaskStepper();
    private final RestartingSolver solver = new RestartingSolver(stepper);
    private final RestartingSolver.Settings settings;
    private final Target target = new Target();
    /** Null for none, the default. */
    private Duration timeBudget;
    /** Made on the first {@link #solveAll}. */
    private BatchSolver batch;

    IkSolver(KinematicChain chain, long seed) {
        this.chain = chain;
        settings = RestartingSolver.Settings.levenbergMarquardt(chain);
        settings.maxIterations = DEFAULT_MAX_ITERATIONS;
        settings.seed = seed;
    }

    /** @return the number of joints: the length of every values array */
    public int getNumJoints() {
        return chain.size();
    }

    /**
     * @param joint the joint's index
     * @return its lower limit in radians (metres for a prismatic joint); -∞ for a continuous joint
     */
    public double getMinValue(int joint) {
        Validation.index("joint", joint, chain.size());
        return chain.type(joint) == KinematicChain.CONTINUOUS ? Double.NEGATIVE_INFINITY : chain.minimum(joint);
    }

    /**
     * @param joint the joint's index
     * @return its upper limit in radians (metres for a prismatic joint); +∞ for a continuous joint
     */
    public double getMaxValue(int joint) {
        Validation.index("joint", joint, chain.size());
        return chain.type(joint) == KinematicChain.CONTINUOUS ? Double.POSITIVE_INFINITY : chain.maximum(joint);
    }

    /**
     * Solves for {@code goal} from {@code start}.
     *
     * @param start the starting joint values; values outside the limits start on them
     * @param goal what the end effector should reach
     * @param out receives the answer, within the limits; may be {@code start} itself
     * @return {@link Status#SOLVED}, or {@link Status#BEST_EFFORT} with the closest configuration found
     * @throws IllegalArgumentException if an array is null, of the wrong length or holds a
     *     non-finite value, or the goal is null
     */
    public Status solve(double[] start, Goal goal, double[] out) {
        check("start", start, "goal", goal, "out", out);
        return solveChecked(start, goal, out);
    }

    private void check(String startName, double[] start, String goalName, Goal goal, String outName, double[] out) {
        Validation.values(startName, start, chain.size());
        Validation.notNull(goalName, goal);
        Validation.notNull(outName, out);
        if (out.length != chain.size()) {
            throw new IllegalArgumentException(outName + " must have one entry per joint (" + chain.size() + "), had "
                    + out.length);
        }
    }

    /**
     * Solves every goal, over {@code threads} threads (the calling one among them), each with its
     * own copy of this solver and its settings; the answers are those {@link #solve} would give one
     * by one, in any order of work. Nothing is allocated per goal: the copies are made once (and
     * kept for later calls), the threads once per call. Use one solver per calling thread, as for
     * {@link #solve}.
     *
     * @param starts one starting configuration per goal
     * @param goals the goals
     * @param out receives one answer per goal; {@code out[i]} may be {@code starts[i]}
     * @param threads how many threads to solve on, at least 1; for every core,
     *     {@code Runtime.getRuntime().availableProcessors()}
     * @return the status of each goal, in order
     * @throws IllegalArgumentException if an array is null or of the wrong length, a start holds a
     *     non-finite value, a goal is null, or {@code threads < 1}; nothing is solved then
     */
    public Status[] solveAll(double[][] starts, Goal[] goals, double[][] out, int threads) {
        Validation.notNull("starts", starts);
        Validation.notNull("goals", goals);
        Validation.notNull("out", out);
        if (starts.length != goals.length || out.length != goals.length) {
            throw new IllegalArgumentException("starts, goals and out must be as long, were " + starts.length + ", "
                    + goals.length + " and " + out.length);
        }
        Validation.positiveCount("threads", threads);
        for (int i = 0; i < goals.length; i++) {
            check("starts[" + i + "]", starts[i], "goals[" + i + "]", goals[i], "out[" + i + "]", out[i]);
        }
        if (batch == null) {
            batch = new BatchSolver();
        }
        return batch.solveAll(this, starts, goals, out, threads);
    }

    /** A solver on its own copy of the chain, with this one's settings. */
    IkSolver copy() {
        IkSolver copy = new IkSolver(chain.copy(), settings.seed);
        copySettingsTo(copy);
        return copy;
    }

    void copySettingsTo(IkSolver other) {
        other.settings.seed = settings.seed;
        other.settings.maxIterations = settings.maxIterations;
        other.settings.budgetNanos = settings.budgetNanos;
        other.timeBudget = timeBudget;
    }

    /** {@link #solve} once its arguments are known to be good. */
    Status solveChecked(double[] start, Goal goal, double[] out) {
        chain.setValues(start);
        target.set(goal);
        solver.solve(chain, target, settings);
        chain.copyValuesTo(out);
        return solver.reached() ? Status.SOLVED : Status.BEST_EFFORT;
    }

    /** @return the distance from the end effector to the goal's position after the last solve; 0 without one */
    public double getPositionError() {
        return solver.positionError();
    }

    /** @return the angle in radians between the end effector's and the goal's orientation after the last solve; 0 without one */
    public double getOrientationError() {
        return solver.orientationError();
    }

    /**
     * Measures a configuration against a goal, in double precision (the float points of
     * {@link #getEndEffectorPos} would round small errors away).
     *
     * @return the distance from the end effector at {@code values} to the goal's position; 0 for a goal without one
     * @throws IllegalArgumentException if the array is null, of the wrong length, or holds a
     *     non-finite value, or the goal is null
     */
    public double getPositionError(double[] values, Goal goal) {
        measure(values, goal);
        return stepper.positionError();
    }

    /**
     * @return the angle in radians between the end effector's orientation at {@code values} and the goal's; 0 for a goal without one
     * @throws IllegalArgumentException if the array is null, of the wrong length, or holds a
     *     non-finite value, or the goal is null
     */
    public double getOrientationError(double[] values, Goal goal) {
        measure(values, goal);
        return stepper.orientationError();
    }

    private void measure(double[] values, Goal goal) {
        Validation.values("values", values, chain.size());
        Validation.notNull("goal", goal);
        chain.setValues(values);
        target.set(goal);
        stepper.evaluate(chain, target, settings.rotationScale);
    }

    /** @return the steps the last solve took */
    public int getIterations() {
        return solver.iterations();
    }

    /** @return the restarts the last solve made */
    public int getRestarts() {
        return solver.restarts();
    }

    /**
     * Forward kinematics.
     *
     * @param values joint values in SI units
     * @return where the end effector is at {@code values}
     * @throws IllegalArgumentException if the array is null, of the wrong length, or holds a non-finite value
     */
    public Point3Df getEndEffectorPos(double[] values) {
        pose(values);
        return Point3Df.of(chain.effector(0), chain.effector(1), chain.effector(2));
    }

    /**
     * Forward kinematics.
     *
     * @param values joint values in SI units
     * @return the end effector's orientation at {@code values}
     * @throws IllegalArgumentException if the array is null, of the wrong length, or holds a non-finite value
     */
    public Quaternion getEndEffectorOrientation(double[] values) {
        pose(values);
        return Orientations.effector(chain);
    }

    private void pose(double[] values) {
        Validation.values("values", values, chain.size());
        chain.setValues(values);
        chain.update();
    }

    /** @return the seed of the restart generator */
    public long getSeed() {
        return settings.seed;
    }

    /** @param seed the seed of the restart generator, used afresh by every solve */
    public void setSeed(long seed) {
        settings.seed = seed;
    }

    /** @return the optional cap on the time of one solve; empty (no cap) by default */
    public Optional<Duration> getTimeBudget() {
        return Optional.ofNullable(timeBudget);
    }

    /**
     * Caps the time of one solve, on top of its work bound ({@link #getMaxIterations()}). A solve
     * that the clock cuts short answers with the best configuration found so far, so its answer
     * then depends on the machine's speed (and on how warm the JIT is); without a cap it does not.
     *
     * @param budget the time budget of one solve, positive
     * @throws IllegalArgumentException if {@code budget} is null, zero or negative
     */
    public void setTimeBudget(Duration budget) {
        timeBudget = Validation.budget("budget", budget);
        settings.budgetNanos = Validation.nanos(budget);
    }

    /** Removes the time cap: solves are bounded by work alone, as by default. */
    public void clearTimeBudget() {
        timeBudget = null;
        settings.budgetNanos = Long.MAX_VALUE;
    }

    /** @return the work bound of one solve: the most steps it takes, restarts included; {@value #DEFAULT_MAX_ITERATIONS} by default */
    public int getMaxIterations() {
        return settings.maxIterations;
    }

    /**
     * @param maxIterations the work bound of one solve: the most steps it takes, restarts included; positive
     * @throws IllegalArgumentException if it is not positive
     */
    public void setMaxIterations(int maxIterations) {
        settings.maxIterations = Validation.positiveCount("maxIterations", maxIterations);
    }
}
