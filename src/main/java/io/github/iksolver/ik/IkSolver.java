package io.github.iksolver.ik;

import io.github.iksolver.engine.goals.EffectorGoal;
import io.github.iksolver.engine.goals.GoalErrors;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.kinematics.Orientations;
import io.github.iksolver.engine.kinematics.Validation;
import io.github.iksolver.engine.solve.BatchSolver;
import io.github.iksolver.engine.solve.PostureRefiner;
import io.github.iksolver.engine.solve.RestartingSolver;
import io.github.iksolver.engine.solve.SolverSettings;
import io.github.iksolver.engine.step.TaskStepper;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;

import java.time.Duration;
import java.util.List;
import java.util.Optional;

/**
 * Inverse kinematics for callers who solve many targets: {@code IkSolver solver =
 * robotArm.newSolver()}, then {@code solver.solve(start, goal, out)} as often as needed.
 *
 * <p>Joint values are {@code double[]} in SI units: radians, and metres for prismatic joints (in
 * general, the chain's length unit). A solve allocates nothing. The solver owns a copy of its
 * chain, so one instance per thread runs independently of every other.
 *
 * <p>An arm with a closed form (six revolute joints of the UR family or with a spherical wrist,
 * found from its geometry) is answered by it for a full pose: the solution nearest the start of
 * all of them ({@link #setClosedForm}). {@link #findSolutions} gives every solution,
 * {@link #solveNearest} the nearest, {@link #solvePath} a Cartesian path without flips.
 *
 * <p>Otherwise the method is Levenberg-Marquardt: damped least squares whose damping grows with the error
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
 *
 * <p><b>Trees.</b> A robot with several end effectors (a hand, two arms, a humanoid) is solved for
 * all of them at once with {@link #solve(double[], Goal[], double[])}: one goal per effector, in
 * the order of {@link #getEffectorNames()}, null for an effector left free. Goals of one priority
 * level that cannot all be met land at their weighted least-squares best; a lower level moves the
 * joints only in the null space of the levels above ({@link Goal#withPriority}); and
 * {@link #setPosture} prefers, among the configurations that meet every goal, the one nearest a
 * rest pose. The one-goal methods ({@link #solve(double[], Goal, double[])},
 * {@link #getEndEffectorPos(double[])}) mean effector 0, the first of {@link #getEffectorNames()}.
 *
 * <p>Longer than most classes here because it is the whole engine API in one face: the solve forms
 * (one goal, every effector, batches), forward kinematics in float and double, measuring, and the
 * settings, each a few lines of checks handed to the engine.
 */
public final class IkSolver {
    /** What a solve achieved. */
    public enum Status {
        /** The goal was reached within its tolerances. */
        SOLVED,
        /**
         * The goal was not reached before the budget ran out (or it is out of reach): the answer is the closest
         * configuration found.
         */
        BEST_EFFORT
    }

    /**
     * The default work bound of one solve, in steps (restarts included): almost nine times the
     * most that any of 33,000 reachable targets on the shipped robots and the 100-joint snake
     * needed (226). An unreachable target on a chain spends all of it (its cost is on the
     * benchmarks page).
     */
    public static final int DEFAULT_MAX_ITERATIONS = SolverSettings.ENGINE_MAX_ITERATIONS;
    /**
     * The default seed of the restart generator, of {@link IkSolver} and {@link JointSystem#solve()}
     * alike. Every solve reseeds its generator with the solver's seed, so a solve depends only on
     * the chain, the start, the goal and the seed (and on the time budget, where that cuts it short).
     */
    public static final long DEFAULT_SEED = SolverSettings.SEED;

    private final KinematicTree chain;
    private final TaskStepper stepper = new TaskStepper();
    private final RestartingSolver solver = new RestartingSolver(stepper);
    private final SolverSettings settings = SolverSettings.forEngine();
    private final EffectorGoal target = new EffectorGoal();
    /** What {@link #getPositionError(double[], Goal)} and its kin measure with, apart from the solver's. */
    private final GoalErrors measured = new GoalErrors();
    /** One measured target per effector: an effector is part of a goal's arrangement, never changed on it. */
    private final EffectorGoal[] measuredTargets;
    private final GoalSet measuredSet = new GoalSet();
    private final List<String> jointNames;
    private final List<String> effectorNames;
    /** One target per effector, and the set of those with a goal in the current solve. */
    private final EffectorGoal[] effectorTargets;
    private final GoalSet targets = new GoalSet();
    private final PostureRefiner posture = new PostureRefiner();
    /** The goal on the centre of mass every solve adds, or null; and its engine copy. */
    private CenterOfMassGoal bodyGoal;
    private final EffectorGoal bodyTarget = new EffectorGoal();
    /** The errors of the last solve's answer. */
    private double positionError;
    private double orientationError;
    /** Made on the first {@link #solveAll}. */
    private BatchSolver<IkSolver> batch;
    /** Made on the first solution search. */
    private SolutionFinder finder;

    IkSolver(KinematicTree chain, long seed, List<String> jointNames, List<String> effectorNames) {
        this.chain = chain;
        this.jointNames = List.copyOf(jointNames);
        this.effectorNames = List.copyOf(effectorNames);
        settings.seed = seed;
        effectorTargets = targetsByEffector(chain.effectorCount());
        measuredTargets = targetsByEffector(chain.effectorCount());
    }

    private static EffectorGoal[] targetsByEffector(int count) {
        EffectorGoal[] made = new EffectorGoal[count];
        for (int k = 0; k < count; k++) {
            made[k] = new EffectorGoal();
            made[k].effector = k;
        }
        return made;
    }

    /**
     * @return the name of each joint, in the order of every values array: the URDF's joint names
     *     (a mimic joint left out: its value is its multiplier times its leader's plus its offset),
     *     or the bones' names
     */
    public List<String> getJointNames() {
        return jointNames;
    }

    /**
     * @return the name of each end effector, in the order of {@link #solve(double[], Goal[],
     *     double[])}'s goals: the URDF's tip link names, or the names of the bones without children
     */
    public List<String> getEffectorNames() {
        return effectorNames;
    }

    /** @return how many end effectors the tree has: 1 for a chain */
    public int getNumEffectors() {
        return chain.effectorCount();
    }

    /** @return the number of joints: the length of every values array */
    public int getNumJoints() {
        return chain.independentCount();
    }

    /**
     * @param joint the joint's index
     * @return its lower limit in radians (metres for a prismatic joint); -∞ for a continuous joint
     */
    public double getMinValue(int joint) {
        Validation.index("joint", joint, chain.independentCount());
        return chain.lowerLimit(chain.independentJoint(joint));
    }

    /**
     * @param joint the joint's index
     * @return its upper limit in radians (metres for a prismatic joint); +∞ for a continuous joint
     */
    public double getMaxValue(int joint) {
        Validation.index("joint", joint, chain.independentCount());
        return chain.upperLimit(chain.independentJoint(joint));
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
        Validation.values(startName, start, chain.independentCount());
        Validation.notNull(goalName, goal);
        checkAnswer(outName, out);
    }

    /** Checks an array that receives an answer: one entry per joint. */
    private void checkAnswer(String name, double[] out) {
        Validation.notNull(name, out);
        if (out.length != chain.independentCount()) {
            throw new IllegalArgumentException(name + " must have one entry per joint (" + chain.independentCount()
                    + "), had " + out.length);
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
            batch = new BatchSolver<>(IkSolver::copy, IkSolver::copySettingsTo);
        }
        Status[] statuses = new Status[goals.length];
        batch.solveAll(this, goals.length, threads,
                (solver, i) -> statuses[i] = solver.solveChecked(starts[i], goals[i], out[i]));
        return statuses;
    }

    /** A solver on its own copy of the chain, with this one's settings. */
    IkSolver copy() {
        IkSolver copy = new IkSolver(chain.copy(), settings.seed, jointNames, effectorNames);
        copySettingsTo(copy);
        return copy;
    }

    void copySettingsTo(IkSolver other) {
        other.settings.copyFrom(settings);
        posture.copyTo(other.posture);
        other.bodyGoal = bodyGoal;
        if (bodyGoal != null) {
            bodyGoal.writeTo(other.bodyTarget);
        }
        if (finder != null) {
            finder.copyTo(other.finder());
        }
    }

    private SolutionFinder finder() {
        if (finder == null) {
            finder = new SolutionFinder(solver, stepper);
        }
        return finder;
    }

    /**
     * Finds distinct solutions of a goal within the joint limits, nearest {@code near} first: one
     * solve from {@code near}, then up to {@link #getSearchAttempts()} − 1 more from starts drawn
     * evenly over the joints' ranges (reproducibly: from {@link #getSeed()}), each bounded by the
     * work bound. Two solutions are one where every joint differs by at most 10⁻³ (radians, or
     * metres), modulo a turn on a joint whose range is more than a turn; such a joint reports the
     * value nearest {@code near}'s. The distance is Euclidean in joint space, weighted by
     * {@link #setDistanceWeights}. The set is what the starts find: a solution whose basin no start
     * fell in is missed, and more attempts find more. A search that finds none in its first four
     * solves stops there (a goal out of reach). Afterwards the last solve's report
     * ({@link #isReached}, the errors) is that of the nearest solution, or of the last solve where
     * none was found.
     *
     * @param near the configuration the solutions are measured from, one value per joint
     * @param goal what the end effector (effector 0) should reach
     * @param maxSolutions how many solutions to return at most, at least 1: the nearest found
     * @return the solutions, nearest first, each one value per joint; empty where none was found
     * @throws IllegalArgumentException if {@code near} is null, of the wrong length or not finite, the goal is null,
     *     or {@code maxSolutions < 1}
     */
    public double[][] findSolutions(double[] near, Goal goal, int maxSolutions) {
        Validation.values("near", near, chain.independentCount());
        Validation.notNull("goal", goal);
        Validation.positiveCount("maxSolutions", maxSolutions);
        aimAt(goal);
        return found(near, maxSolutions);
    }

    /**
     * {@link #findSolutions(double[], Goal, int)} for several end effectors at once: {@code goals[k]}
     * for effector {@code k}, null for one left free, as {@link #solve(double[], Goal[], double[])}
     * takes them; a solution meets every goal.
     *
     * @param near the configuration the solutions are measured from, one value per joint
     * @param goals one entry per end effector, at least one of them not null
     * @param maxSolutions how many solutions to return at most, at least 1
     * @return the solutions, nearest first; empty where none was found
     * @throws IllegalArgumentException on a null, a wrong length, a non-finite value, no goal at all, or
     *     {@code maxSolutions < 1}
     */
    public double[][] findSolutions(double[] near, Goal[] goals, int maxSolutions) {
        checkGoals("near", near, goals);
        Validation.positiveCount("maxSolutions", maxSolutions);
        aimAt(goals);
        return found(near, maxSolutions);
    }

    private double[][] found(double[] near, int most) {
        SolutionFinder search = finder();
        int count = search.find(chain, targets, settings, near, most);
        double[][] solutions = new double[count][chain.independentCount()];
        for (int i = 0; i < count; i++) {
            search.solution(chain, i, solutions[i]);
        }
        if (count > 0) {
            search.apply(chain, 0);
        }
        report();
        return solutions;
    }

    /**
     * Solves for the answer nearest {@code near} (TRAC-IK's "distance" mode) rather than the first
     * found: the nearest of {@link #findSolutions(double[], Goal, int) the solutions a search finds};
     * where it finds none, the closest configuration a solve from {@code near} reaches.
     *
     * @param near the configuration to stay near, one value per joint; the first solve starts there
     * @param goal what the end effector should reach
     * @param out receives the answer, within the limits; may be {@code near} itself
     * @return {@link Status#SOLVED}, or {@link Status#BEST_EFFORT} where no solution was found
     * @throws IllegalArgumentException if an array is null, of the wrong length or not finite, or the goal is null
     */
    public Status solveNearest(double[] near, Goal goal, double[] out) {
        check("near", near, "goal", goal, "out", out);
        aimAt(goal);
        SolutionFinder search = finder();
        if (search.find(chain, targets, settings, near, 1) == 0) {
            return solveTargets(near, out);
        }
        search.solution(chain, 0, out);
        search.apply(chain, 0);
        return report();
    }

    /**
     * Solves a Cartesian path: the waypoints in order, with poses interpolated between each two
     * (the position on the straight line, the orientation by spherical interpolation) at most
     * {@code positionStep} metres and {@code angleStep} radians apart, each pose solved from the
     * configuration of the one before (the first from {@code start}), so that the answers stay on
     * one branch: between two poses no joint moves more than {@code maxJointStep} (radians, or
     * metres). Where that cannot be kept (a singularity, a joint limit, a pose out of reach), the
     * path stops there and says which pose and why: never a silent flip. On an arm with a closed
     * form each pose takes the solution nearest the pose before; elsewhere a local solve, and a
     * search for a nearer solution where it jumped.
     *
     * @param start the configuration the path starts from, one value per joint
     * @param waypoints the poses to pass through, at least one, all of one kind (position, orientation or both) and
     *     for effector 0; the first is the path's first pose
     * @param positionStep the longest straight step between two poses, in metres, more than 0
     * @param angleStep the largest turn between two poses, in radians, more than 0
     * @param maxJointStep the most any joint may move between two poses, more than 0
     * @return the configurations reached, and where and why the path stopped, if it did
     * @throws IllegalArgumentException on a null, a wrong length, a non-finite value, no waypoint, waypoints of
     *     different kinds, or a step not more than 0
     */
    public CartesianPath solvePath(double[] start, Goal[] waypoints, double positionStep, double angleStep,
            double maxJointStep) {
        Validation.values("start", start, chain.independentCount());
        return PathSolver.solve(this, chain, start, waypoints, positionStep, angleStep, maxJointStep);
    }

    /** The errors of the last solve, for a path's record of each pose. */
    double[] lastErrors() {
        return new double[] {positionError, orientationError};
    }

    /**
     * Sets each joint's weight in the distance of {@link #findSolutions} and {@link #solveNearest}:
     * {@code sqrt(Σ weight_j · (q_j − near_j)²)}; 1 each by default.
     *
     * @param weights one weight per joint, each 0 or more (0: the joint's distance does not count); null for 1 each
     * @throws IllegalArgumentException on a wrong length, or a weight negative or not finite
     */
    public void setDistanceWeights(double[] weights) {
        finder().setWeights(chain, weights);
    }

    /** @return a copy of the distance weights, or null for the default of 1 each */
    public double[] getDistanceWeights() {
        return finder == null ? null : finder.weights();
    }

    /** @return how many solves a solution search makes at most; 128 by default */
    public int getSearchAttempts() {
        return finder == null ? SolutionFinder.DEFAULT_ATTEMPTS : finder.attempts();
    }

    /**
     * @param attempts how many solves a solution search makes at most, at least 1 (the first from the configuration
     *     it searches near)
     * @throws IllegalArgumentException if {@code attempts < 1}
     */
    public void setSearchAttempts(int attempts) {
        finder().setAttempts(attempts);
    }


    /** {@link #solve} once its arguments are known to be good. */
    Status solveChecked(double[] start, Goal goal, double[] out) {
        aimAt(goal);
        return solveTargets(start, out);
    }

    /**
     * Solves for several end effectors at once: {@code goals[k]} for effector {@code k} (see
     * {@link #getEffectorNames()}), null for an effector left free. Reached goals are met to their
     * tolerances; goals that cannot all be met get their weighted least-squares best at their
     * priority level, never at the cost of a higher level. Goals whose effectors share no joint
     * (a humanoid's legs and arms) are solved apart: each such group ends where a solve of its
     * goals alone would, whatever the others ask (to the bit, unless the work bound or a time
     * budget cuts a search short). Allocates nothing.
     *
     * @param start the joint values to start from (see {@link #solve(double[], Goal, double[])})
     * @param goals one entry per end effector, at least one of them not null
     * @param out receives the answer, one entry per joint
     * @return {@link Status#SOLVED} if every goal was reached; which were, {@link #isReached(int)} tells
     * @throws IllegalArgumentException on a null, a wrong length, a non-finite start, or no goal at all
     */
    public Status solve(double[] start, Goal[] goals, double[] out) {
        checkGoals("start", start, goals);
        checkAnswer("out", out);
        aimAt(goals);
        return solveTargets(start, out);
    }

    private void checkGoals(String startName, double[] start, Goal[] goals) {
        Validation.values(startName, start, chain.independentCount());
        Validation.notNull("goals", goals);
        if (goals.length != chain.effectorCount()) {
            throw new IllegalArgumentException("goals must have one entry per end effector (" + chain.effectorCount()
                    + ", " + effectorNames + "), had " + goals.length);
        }
        for (Goal goal : goals) {
            if (goal != null) {
                return;
            }
        }
        throw new IllegalArgumentException("goals must hold at least one goal, were all null");
    }

    private Status solveTargets(double[] start, double[] out) {
        if (settings.closedForm && targets.count() == 1 && finder().nearestClosedForm(chain, targets, settings, start)
                > 0) {
            finder.solution(chain, 0, out);
            finder.apply(chain, 0);
            return report();
        }
        chain.setIndependentValues(start);
        solver.solve(chain, targets, settings);
        boolean reached = solver.reached();
        if (reached && posture.isSet()) {
            posture.refine(chain, targets, stepper, settings);
        }
        chain.copyIndependentValuesTo(out);
        // Measured again: the posture may have moved the joints since the solver's last evaluation.
        return report();
    }

    /** Measures the chain's present values against the targets, for the report of the last solve. */
    private Status report() {
        stepper.errors().evaluate(chain, targets, settings.rotationScale(chain));
        positionError = stepper.errors().positionError();
        orientationError = stepper.errors().orientationError();
        return stepper.errors().allReached() ? Status.SOLVED : Status.BEST_EFFORT;
    }

    /**
     * After a solve: whether the goal of effector {@code effector} was reached (false for an
     * effector that had no goal).
     *
     * @param effector the end effector's index
     * @return whether its goal was met within its tolerances
     * @throws IndexOutOfBoundsException if {@code effector} is out of range
     */
    public boolean isReached(int effector) {
        int goal = lastGoalOf(effector);
        return goal >= 0 && stepper.errors().reached(goal);
    }

    /**
     * After a solve: the distance from end effector {@code effector} to its goal's position, in
     * the chain's length unit ({@link #getPositionError()} is the largest of these).
     *
     * @param effector the end effector's index
     * @return the distance; 0 for an effector that had no goal, or a goal without a position
     * @throws IndexOutOfBoundsException if {@code effector} is out of range
     */
    public double getPositionError(int effector) {
        int goal = lastGoalOf(effector);
        return goal < 0 ? 0 : stepper.errors().positionError(goal);
    }

    /**
     * After a solve: the angle in radians between end effector {@code effector}'s orientation and
     * its goal's (for a gaze, between its axis and the direction to the point;
     * {@link #getOrientationError()} is the largest of these).
     *
     * @param effector the end effector's index
     * @return the angle; 0 for an effector that had no goal, or a goal without an orientation
     * @throws IndexOutOfBoundsException if {@code effector} is out of range
     */
    public double getOrientationError(int effector) {
        int goal = lastGoalOf(effector);
        return goal < 0 ? 0 : stepper.errors().orientationError(goal);
    }

    /** The last solve's goal of an effector, in its evaluation's order; -1 for none. */
    private int lastGoalOf(int effector) {
        Validation.index("effector", effector, chain.effectorCount());
        for (int i = 0; i < stepper.errors().goalCount(); i++) {
            if (stepper.errors().goal(i).effector == effector) {
                return i;
            }
        }
        return -1;
    }

    /**
     * Sets a posture objective: among the configurations that meet every goal, prefer the one
     * nearest {@code values} (TRAC-IK's "Distance" solve, here the null space's last level). After
     * a solve reaches its goals, steps in the null space of all of them move the joints toward
     * the rest pose, each removing up to {@code weight} of the remaining distance, for as long as
     * every goal stays reached and the distance falls.
     *
     * @param values the rest pose, one value per joint (radians, metres)
     * @param weight how much of the distance one step aims to remove, in (0, 1]
     * @throws IllegalArgumentException on a null, a wrong length, a non-finite value or a weight out of range
     */
    public void setPosture(double[] values, double weight) {
        Validation.values("values", values, chain.independentCount());
        if (!(weight > 0 && weight <= 1)) {
            throw new IllegalArgumentException("weight must be in (0, 1], was " + weight);
        }
        double[] all = new double[chain.size()];
        chain.expandIndependent(values, all);
        posture.set(all, weight);
    }

    /**
     * Sets a goal on the centre of mass that every solve ({@link #solve}, {@link #solveAll},
     * {@link #findSolutions}, {@link #solveNearest}) pursues beside its end effectors' goals, at the
     * goal's own priority and weight: a point, its ground projection, or balance (its projection
     * kept inside a support polygon; see {@link CenterOfMassGoal}). A solve is {@link Status#SOLVED}
     * only where it is met too; {@link #isCenterOfMassReached()} says whether it was, and
     * {@link #getPositionError()} counts its distance. Not part of Cartesian paths
     * ({@link #solvePath}).
     *
     * @param goal the goal on the centre of mass
     * @throws IllegalArgumentException if {@code goal} is null
     * @throws IllegalStateException if the robot has no mass ({@link JointSystem#getMass()} is 0)
     */
    public void setCenterOfMassGoal(CenterOfMassGoal goal) {
        Validation.notNull("goal", goal);
        Validation.hasMass("the robot", chain.mass());
        goal.writeTo(bodyTarget);
        bodyGoal = goal;
    }

    /** Removes the goal on the centre of mass (the default: none). */
    public void clearCenterOfMassGoal() {
        bodyGoal = null;
    }

    /** @return the goal on the centre of mass every solve pursues, if one is set */
    public Optional<CenterOfMassGoal> getCenterOfMassGoal() {
        return Optional.ofNullable(bodyGoal);
    }

    /**
     * After a solve: whether its goal on the centre of mass was met (false where none is set).
     *
     * @return whether the centre of mass met its goal within its tolerance
     */
    public boolean isCenterOfMassReached() {
        for (int i = 0; i < stepper.errors().goalCount(); i++) {
            if (stepper.errors().goal(i).centerOfMass) {
                return stepper.errors().reached(i);
            }
        }
        return false;
    }

    /**
     * The pose goal that holds an end effector where it is in a configuration: a contact (a sole
     * on the ground, held where it stands at the start), at the default tolerances and priority 0.
     * Measured in double, without changing the last solve's report.
     *
     * @param values one value per joint (radians, metres)
     * @param effector the end effector's index
     * @return {@link Goal#pose(double, double, double, double, double, double, double)} of its pose there
     * @throws IllegalArgumentException if {@code values} is null, of the wrong length or not finite
     * @throws IndexOutOfBoundsException if {@code effector} is out of range
     */
    public Goal poseGoal(double[] values, int effector) {
        double[] p = new double[3];
        double[] q = new double[4];
        getEndEffectorPosition(values, effector, p);
        getEndEffectorOrientation(values, effector, q);
        return Goal.pose(p[0], p[1], p[2], q[0], q[1], q[2], q[3]);
    }

    /**
     * Measures the centre of mass of a configuration, without changing the last solve's report.
     *
     * @param values one value per joint (radians, metres)
     * @param xyz receives the centre of mass in the world frame, three values
     * @throws IllegalArgumentException if an array is null, of the wrong length, or {@code values} not finite
     */
    public void getCenterOfMass(double[] values, double[] xyz) {
        Validation.values("values", values, chain.independentCount());
        Validation.notNull("xyz", xyz);
        if (xyz.length != 3) {
            throw new IllegalArgumentException("xyz must have 3 entries, had " + xyz.length);
        }
        chain.setIndependentValues(values);
        chain.centerOfMass(xyz);
    }

    /** Makes {@code goal} (for effector 0) this solve's goal, with the goal on the centre of mass if one is set. */
    private void aimAt(Goal goal) {
        goal.writeTo(target);
        targets.set(0, target);
        keepWithBodyGoal(1);
    }

    /**
     * Makes {@code goals} (one per effector, null for none) this solve's goals, with the centre of
     * mass's; the set changes only where its members do, so that solves of the same kind of goals
     * in a row keep their rows' arrangement.
     */
    private void aimAt(Goal[] goals) {
        int count = 0;
        for (int k = 0; k < goals.length; k++) {
            if (goals[k] != null) {
                goals[k].writeTo(effectorTargets[k]);
                targets.set(count++, effectorTargets[k]);
            }
        }
        keepWithBodyGoal(count);
    }

    /** Ends this solve's goals after the first {@code count}, and the goal on the centre of mass if one is set. */
    private void keepWithBodyGoal(int count) {
        if (bodyGoal != null) {
            targets.set(count++, bodyTarget);
        }
        targets.keepFirst(count);
    }

    /** Removes the posture objective: a solve stops as soon as its goals are met (the default). */
    public void clearPosture() {
        posture.clear();
    }

    /**
     * @return the distance from the end effector to the goal's position after the last solve; 0
     *     without one; with several goals, the largest of their distances
     */
    public double getPositionError() {
        return positionError;
    }

    /**
     * @return the angle in radians between the end effector's and the goal's orientation after the last solve; 0
     *     without one
     */
    public double getOrientationError() {
        return orientationError;
    }

    /**
     * Measures a configuration against a goal for the first end effector, in double precision
     * (the float points of {@link #getEndEffectorPos} would round small errors away).
     *
     * @param values a configuration, one value per joint (radians, metres for a prismatic joint)
     * @param goal the goal to measure against
     * @return the distance from the end effector at {@code values} to the goal's position; 0 for a goal without one
     * @throws IllegalArgumentException if the array is null, of the wrong length, or holds a
     *     non-finite value, or the goal is null
     */
    public double getPositionError(double[] values, Goal goal) {
        return getPositionError(values, 0, goal);
    }

    /**
     * Measures a configuration against a goal for end effector {@code effector}, in double
     * precision; the last solve's report ({@link #isReached}, the errors) stays as it was.
     *
     * @param values a configuration, one value per joint (radians, metres for a prismatic joint)
     * @param effector the end effector's index
     * @param goal the goal to measure against
     * @return the distance from that end effector at {@code values} to the goal's position; 0 for a goal without one
     * @throws IllegalArgumentException if the array is null, of the wrong length, or holds a
     *     non-finite value, or the goal is null
     * @throws IndexOutOfBoundsException if {@code effector} is out of range
     */
    public double getPositionError(double[] values, int effector, Goal goal) {
        measure(values, effector, goal);
        return measured.positionError();
    }

    /**
     * Measures a configuration against a goal for the first end effector.
     *
     * @param values a configuration, one value per joint (radians, metres for a prismatic joint)
     * @param goal the goal to measure against
     * @return the angle in radians between the end effector's orientation at {@code values} and the goal's; 0 for a
     *     goal without one
     * @throws IllegalArgumentException if the array is null, of the wrong length, or holds a
     *     non-finite value, or the goal is null
     */
    public double getOrientationError(double[] values, Goal goal) {
        return getOrientationError(values, 0, goal);
    }

    /**
     * Measures a configuration against a goal for end effector {@code effector}; the last solve's
     * report stays as it was.
     *
     * @param values a configuration, one value per joint (radians, metres for a prismatic joint)
     * @param effector the end effector's index
     * @param goal the goal to measure against
     * @return the angle in radians between that end effector's orientation at {@code values} and the goal's (for a
     *     gaze, between its axis and the direction to the point); 0 for a goal without an orientation
     * @throws IllegalArgumentException if the array is null, of the wrong length, or holds a
     *     non-finite value, or the goal is null
     * @throws IndexOutOfBoundsException if {@code effector} is out of range
     */
    public double getOrientationError(double[] values, int effector, Goal goal) {
        measure(values, effector, goal);
        return measured.orientationError();
    }

    /**
     * Measures with an evaluation of its own, never the solver's: the last solve's report
     * ({@link #isReached}, the errors) stays as the solve left it.
     */
    private void measure(double[] values, int effector, Goal goal) {
        Validation.values("values", values, chain.independentCount());
        Validation.index("effector", effector, chain.effectorCount());
        Validation.notNull("goal", goal);
        chain.setIndependentValues(values);
        goal.writeTo(measuredTargets[effector]);
        measuredSet.setOnly(measuredTargets[effector]);
        measured.evaluate(chain, measuredSet, settings.rotationScale(chain));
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
        return getEndEffectorPos(values, 0);
    }

    /**
     * Forward kinematics of one end effector.
     *
     * @param values one value per joint
     * @param effector the effector's index in {@link #getEffectorNames()}
     * @return where that effector is, in world coordinates
     * @throws IllegalArgumentException on a null, a wrong length or a non-finite value
     * @throws IndexOutOfBoundsException if {@code effector} is out of range
     */
    public Point3Df getEndEffectorPos(double[] values, int effector) {
        Validation.index("effector", effector, chain.effectorCount());
        pose(values);
        return Point3Df.of(chain.effector(effector, 0), chain.effector(effector, 1), chain.effector(effector, 2));
    }

    /**
     * Forward kinematics of one end effector's position in double precision (the point form,
     * {@link #getEndEffectorPos(double[], int)}, rounds to float).
     *
     * @param values one value per joint (radians, metres for a prismatic joint)
     * @param effector the effector's index in {@link #getEffectorNames()}
     * @param position receives {@code x, y, z} in world coordinates, metres, from index 0
     * @throws IllegalArgumentException on a null, a wrong length or a non-finite value, or a
     *     {@code position} shorter than 3
     * @throws IndexOutOfBoundsException if {@code effector} is out of range
     */
    public void getEndEffectorPosition(double[] values, int effector, double[] position) {
        Validation.index("effector", effector, chain.effectorCount());
        output("position", position, 3);
        pose(values);
        for (int c = 0; c < 3; c++) {
            position[c] = chain.effector(effector, c);
        }
    }

    /**
     * Forward kinematics of one end effector's orientation in double precision (the
     * {@link Quaternion} form rounds to float).
     *
     * @param values one value per joint (radians, metres for a prismatic joint)
     * @param effector the effector's index in {@link #getEffectorNames()}
     * @param quaternion receives the unit quaternion {@code w, x, y, z} in world coordinates, from index 0
     * @throws IllegalArgumentException on a null, a wrong length or a non-finite value, or a
     *     {@code quaternion} shorter than 4
     * @throws IndexOutOfBoundsException if {@code effector} is out of range
     */
    public void getEndEffectorOrientation(double[] values, int effector, double[] quaternion) {
        Validation.index("effector", effector, chain.effectorCount());
        output("quaternion", quaternion, 4);
        pose(values);
        Orientations.effector(chain, effector, quaternion);
    }

    private static void output(String name, double[] out, int length) {
        Validation.notNull(name, out);
        if (out.length < length) {
            throw new IllegalArgumentException(name + " must hold at least " + length + " values, had " + out.length);
        }
    }

    /**
     * Forward kinematics of one end effector's orientation.
     *
     * @param values one value per joint
     * @param effector the effector's index in {@link #getEffectorNames()}
     * @return that effector's orientation in world coordinates, a unit quaternion
     * @throws IllegalArgumentException on a null, a wrong length or a non-finite value
     * @throws IndexOutOfBoundsException if {@code effector} is out of range
     */
    public Quaternion getEndEffectorOrientation(double[] values, int effector) {
        Validation.index("effector", effector, chain.effectorCount());
        pose(values);
        return Orientations.effector(chain, effector);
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
        Validation.values("values", values, chain.independentCount());
        chain.setIndependentValues(values);
        chain.update();
    }

    /**
     * @return whether an arm with a closed form is solved by it, given a full pose: a chain of six revolute joints
     *     whose second, third and fourth axes are parallel and whose last two meet (the Universal Robots family),
     *     or whose second and third are parallel and last three meet (a spherical wrist); true by default
     */
    public boolean isClosedForm() {
        return settings.closedForm;
    }

    /**
     * Turns the closed form on or off. On, {@link #solve(double[], Goal, double[])} answers a full pose on such an
     * arm with its solution nearest the start (every solution within the limits considered), and
     * {@link #findSolutions} returns every one; where none lies within the limits, or the arm is not of the family,
     * the numerical engine answers as it does when the closed form is off.
     *
     * @param closedForm whether to use the closed form where the arm has one
     */
    public void setClosedForm(boolean closedForm) {
        settings.closedForm = closedForm;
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
        return Optional.ofNullable(settings.timeBudget);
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
        settings.setTimeBudget(Validation.budget("budget", budget));
    }

    /** Removes the time cap: solves are bounded by work alone, as by default. */
    public void clearTimeBudget() {
        settings.setTimeBudget(null);
    }

    /**
     * @return the work bound of one solve: the most steps it takes, restarts included; {@value #DEFAULT_MAX_ITERATIONS}
     *     by default
     */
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
