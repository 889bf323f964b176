package io.github.iksolver.engine.solve;

import io.github.iksolver.engine.goals.EffectorGoal;
import io.github.iksolver.engine.goals.GoalErrors;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.step.LeastSquaresNewton;
import io.github.iksolver.engine.step.LevenbergMarquardtRule;
import io.github.iksolver.engine.step.OutOfReachGoals;
import io.github.iksolver.engine.step.TaskStepper;

import java.util.Random;

/**
 * Repeats {@link TaskStepper} steps until the goal is reached, restarting from a pseudo-random
 * configuration within the limits whenever progress stalls (a local minimum, a joint pinned at a
 * limit, or a saddle such as a stretched chain aimed along its own line), and keeps the best
 * configuration seen. It stops at the goal, at the iteration cap, at the time budget, or when a
 * position is out of reach and the chain already points straight at it.
 *
 * <p>Goals in several independent components ({@link IndependentComponents}) are solved one
 * component after another, each on what the ones before it left of the work bound, each with its
 * own priority levels: a component shares no joint with another, so no priority of one can
 * conflict with a goal of another. With a goal clearly out of reach ({@link OutOfReachGoals})
 * and one level, its component's steps aim the far goal near, each rest is taken to the true
 * weighted optimum ({@link LeastSquaresNewton}), and the search ends when the best rest is found
 * again or rests in a row do no better ({@link RepeatedRests}); with priority levels,
 * {@link FarGoalLevels} judges the windows and which rests count.
 *
 * <p>A solve can be carried out a few steps at a time ({@link #begin}, {@link #advance}): the main
 * loop's plans, spread over frames. {@link #solve} is the same steps at once.
 *
 * <p>Every solve is Levenberg-Marquardt ({@link LevenbergMarquardtRule}, λ₀ from
 * {@link SolverSettings#solveDamping}) with no clamp on a step's error; the settings give the
 * work bound, the optional time cap and the seed.
 *
 * <p>Deterministic: the restarts come from a generator reseeded at every solve, so the same chain,
 * start and goal give the same answer, unless an optional time budget cuts the search short.
 *
 * <p>A little over the usual length because it is one state machine (stepping, the priorities'
 * polish, finishing, components solved apart), resumable a slice at a time; its phases share the
 * state that lets a slice stop anywhere, so they stay in one class.
 */
public final class RestartingSolver {
    /**
     * Steps between progress checks, and the fraction of the error a window must remove: a window
     * that removes less is a stall, and the solve restarts. Levenberg-Marquardt converges in a
     * handful of steps or not at all, so judging early (four steps, a fifth) cut the slow tail (p95)
     * of the robot protocol by a third, at no cost to success.
     */
    static final int WINDOW = 4;
    static final double MINIMUM_PROGRESS = 0.2;

    private final TaskStepper stepper;
    private final Random random = new Random();
    /** With several priority levels, the best configuration is the lexicographically least one. */
    private double[] bestLevels = new double[1];
    private double[] levels = new double[1];
    private boolean seeded;
    private double[] best = new double[0];
    private int iterations;
    private int restarts;
    private boolean reached;
    private double positionError;
    private double orientationError;

    public RestartingSolver(TaskStepper stepper) {
        this.stepper = stepper;
    }

    public int iterations() {
        return iterations;
    }

    public int restarts() {
        return restarts;
    }

    public boolean reached() {
        return reached;
    }

    public double positionError() {
        return positionError;
    }

    public double orientationError() {
        return orientationError;
    }

    /** Solves for every goal at once from the tree's current values; leaves it at the best configuration found. */
    public void solve(KinematicTree chain, GoalSet goals, SolverSettings settings) {
        begin(chain, goals, settings, false);
        advance(Integer.MAX_VALUE);
    }

    /** Whether the solve last begun is done: its answer on the tree and in the accessors. */
    boolean done() {
        return phase == Phase.DONE;
    }

    /**
     * Starts a solve that {@link #advance} carries out a few steps at a time: the main loop's plans,
     * spread over frames. Until it is done, the tree, the goals and the settings must not change
     * (else begin again). The steps taken, and so the answer, are those of {@link #solve}, but for
     * {@code inFrames}: then a rest with a goal out of reach is taken to its optimum by Newton's
     * method only on at most {@value LeastSquaresNewton#MOST_JOINTS_IN_A_FRAME} joints (a polish is
     * not cut into slices), more aimed steps settling it otherwise.
     */
    void begin(KinematicTree chain, GoalSet goals, SolverSettings settings, boolean inFrames) {
        newtonJoints = inFrames ? LeastSquaresNewton.MOST_JOINTS_IN_A_FRAME : LeastSquaresNewton.MOST_JOINTS;
        this.chain = chain;
        this.goals = goals;
        this.settings = settings;
        // Without a budget the clock is never read: the answer cannot depend on it.
        started = settings.budgetNanos != Long.MAX_VALUE ? System.nanoTime() : 0;
        GoalErrors errors = stepper.errors();
        errors.evaluate(chain, goals, settings.rotationScale(chain));
        if (chain.hasFloatingBase()) {
            // Where the base stood when the solve began: each restart puts it back there.
            if (baseStart.length < KinematicTree.FLOATING_BASE_JOINTS) {
                baseStart = new double[KinematicTree.FLOATING_BASE_JOINTS];
            }
            for (int j = 0; j < KinematicTree.FLOATING_BASE_JOINTS; j++) {
                baseStart[j] = chain.value(j);
            }
        }
        iterations = 0;
        restarts = 0;
        parts = errors.allReached() ? 0 : components.split(chain, errors);
        part = 0;
        partIterations = 0;
        partRestarts = 0;
        if (parts > 0) {
            beginComponent(components.part(0), partShare());
        } else {
            beginComponent(goals, settings.maxIterations);
        }
    }

    /**
     * Starts the solve of one component's goals (or of all the goals, solved as one), within
     * {@code bound} steps: at once where they have one priority level.
     */
    private void beginComponent(GoalSet ofComponent, int bound) {
        solving = ofComponent;
        componentBound = bound;
        merged = false;
        prioritised = false;
        GoalErrors errors = stepper.errors();
        errors.evaluate(chain, ofComponent, settings.rotationScale(chain));
        // Several priority levels. Goals that can all be met are met whatever their priorities, and
        // as one level they converge in a fraction of the steps (the hand's fingertips, prioritised,
        // took 94 steps on average against 17), so that comes first, on a quarter of the work bound;
        // only goals that conflict go on to the prioritised solve, from the same start. With a goal
        // clearly out of reach they cannot all be met: straight to the prioritised solve, whose
        // answer is the same (it starts afresh from the same start), a third to a half sooner.
        if (errors.levels() == 1 || OutOfReachGoals.anyClearly(chain, ofComponent)) {
            beginOnce(bound);
            return;
        }
        int n = chain.size();
        if (start.length < n) {
            start = new double[n];
        }
        chain.copyValuesTo(start);
        errors.mergeLevels(true);
        merged = true;
        beginOnce(Math.max(1, bound / MERGED_SHARE));
    }

    /**
     * Takes at most {@code steps} more steps of the solve {@link #begin} started (each step, of
     * the search or of the polish, counts one); returns how many of them it did not need, which is
     * none while the solve is not {@link #done()}.
     */
    int advance(int steps) {
        int left = steps;
        while (phase != Phase.DONE) {
            if (phase == Phase.STEPPING) {
                left = stepOnce(left);
            }
            if (phase == Phase.POLISHING) {
                left = polish(left);
            }
            if (phase == Phase.STEPPING || phase == Phase.POLISHING) {
                return 0;
            }
            finishOnce(solving);
            if (merged) {
                merged = false;
                stepper.errors().mergeLevels(false);
                if (!reached) {
                    mergedIterations = iterations;
                    mergedRestarts = restarts;
                    prioritised = true;
                    chain.setValues(start);
                    beginOnce(Math.max(1, componentBound - mergedIterations));
                    continue;
                }
            } else if (prioritised) {
                iterations += mergedIterations;
                restarts += mergedRestarts;
            }
            if (parts > 0) {
                partIterations += iterations;
                partRestarts += restarts;
                if (++part < parts) {
                    beginComponent(components.part(part), partShare());
                    continue;
                }
                iterations = partIterations;
                restarts = partRestarts;
                // The report is of every goal.
                finishOnce(goals);
            }
            phase = Phase.DONE;
        }
        return left;
    }

    /**
     * The work bound of the next component: what the earlier ones left, less a reserve for each
     * one after it of half an even share of the whole. A component takes only the steps it needs,
     * most far fewer than its even share, while one at its restarts may need more: so each may
     * take most of what is left, and none is left without steps by the ones before it.
     */
    private int partShare() {
        int left = settings.maxIterations - partIterations;
        int reserve = settings.maxIterations / (2 * parts);
        return Math.max(Math.max(1, left / (parts - part)), left - reserve * (parts - part - 1));
    }

    /** The share of the work bound, one part in this many, that the goals get as one level first. */
    static final int MERGED_SHARE = 4;
    private double[] start = new double[0];
    /** The floating base's six values at the solve's start, for the restarts. */
    private double[] baseStart = new double[0];

    /** Where a solve under way stands. */
    private enum Phase { STEPPING, POLISHING, FINISHING, DONE }

    private Phase phase = Phase.DONE;
    private KinematicTree chain;
    private GoalSet goals;
    private SolverSettings settings;
    private long started;
    /** Whether the goals are being solved as one level, before the prioritised solve. */
    private boolean merged;
    /** Whether this is the prioritised solve after a merged one, whose work it adds to its own. */
    private boolean prioritised;
    private int mergedIterations;
    private int mergedRestarts;
    /** The goals the present descent solves: all, or one independent component's ({@link IndependentComponents}). */
    private GoalSet solving;
    /** The work bound of the goals being solved (all of it where they are not solved apart). */
    private int componentBound;
    /** How many components are solved apart (0: none), which one is under way, and their work so far. */
    private int parts;
    private int part;
    private int partIterations;
    private int partRestarts;
    /** The state of one solve with the goals' levels as the layout has them. */
    private int onceMaxIterations;
    private double damping;
    private double rotationScale;
    private double floor;
    private double bestError;
    private boolean reachedAtStart;
    private int levelCount;
    /** Whether the chain is at the best configuration (and the stepper's evaluation is of it). */
    private boolean atBest;
    private double windowError;
    /**
     * Whether some goal is clearly out of reach: then the steps aim as {@link OutOfReachGoals}
     * says, and a search ends once descents come to rest at the same best again.
     */
    private boolean outOfReach;
    private final OutOfReachGoals outOfReachGoals = new OutOfReachGoals();
    private final IndependentComponents components = new IndependentComponents();
    /** Whether the goals have priority levels and one lies clearly out of reach: then {@link FarGoalLevels} judges. */
    private boolean farLevels;
    private final FarGoalLevels farGoalLevels = new FarGoalLevels();
    /** Newton's method on the first level's goals, where one of them lies far ({@link FarGoalLevels#firstToPolish}). */
    private final LeastSquaresNewton firstLevelNewton = new LeastSquaresNewton();
    /** Whether the rest under judgement had its first level taken to its optimum. */
    private boolean firstPolished;
    /** The most joints a rest's Newton polish solves for, in this solve. */
    private int newtonJoints = LeastSquaresNewton.MOST_JOINTS;
    /** The rests of a search with a goal clearly out of reach, which end it once they repeat. */
    private final RepeatedRests rests = new RepeatedRests();
    /** A one-level rest's error, as {@link #rests} takes errors. */
    private final double[] restError = new double[1];
    /** Whether a descent that came to rest goes on until a step gains less than the tolerance; the error it had. */
    private boolean settling;
    private double settledError;
    /** Two errors closer than this are the same least-squares minimum: the smallest distance tolerance. */
    private double sameMinimum;
    private int polishLevel;
    private int polishStep;

    /** Starts one solve with the goals' levels as the layout has them, within {@code maxIterations} steps. */
    private void beginOnce(int maxIterations) {
        onceMaxIterations = maxIterations;
        damping = settings.solveDamping(chain);
        rotationScale = settings.rotationScale(chain);
        int n = chain.size();
        if (best.length < n) {
            best = new double[n];
        }
        // Seeded at the first restart, not here: most solves never draw, and the draws are the same.
        seeded = false;
        iterations = 0;
        restarts = 0;
        chain.clampIntoLimits();
        floor = solving.count() == 1 && chain.isSerial() && solving.get(0).hasPosition
                ? unreachableFloor(chain, solving.get(0)) : 0;
        bestError = stepper.errors().evaluate(chain, solving, rotationScale);
        reachedAtStart = stepper.errors().allReached();
        levelCount = stepper.errors().levels();
        // With priority levels the order of the goals decides; aiming is for goals weighed together.
        outOfReach = levelCount == 1 && !reachedAtStart && outOfReachGoals.begin(chain, solving, rotationScale);
        if (bestLevels.length < levelCount) {
            bestLevels = new double[levelCount];
            levels = new double[levelCount];
        }
        stepper.errors().levelErrors(bestLevels);
        farLevels = levelCount > 1 && !reachedAtStart && farGoalLevels.begin(chain, stepper.errors());
        if (farLevels) {
            farGoalLevels.startWindow(bestLevels);
        }
        chain.copyValuesTo(best);
        atBest = true;
        windowError = bestError;
        rests.begin(levelCount);
        settling = false;
        sameMinimum = Double.POSITIVE_INFINITY;
        for (int i = 0; i < solving.count(); i++) {
            sameMinimum = Math.min(sameMinimum, solving.get(i).distanceTolerance);
        }
        phase = Phase.STEPPING;
    }

    /** Takes at most {@code steps} steps of the search; returns how many of them are left. */
    private int stepOnce(int steps) {
        boolean timed = settings.budgetNanos != Long.MAX_VALUE;
        int left = steps;
        while (!reachedAtStart && bestError > floor && iterations < onceMaxIterations) {
            if (left == 0) {
                return 0;
            }
            left--;
            TaskStepper.Outcome outcome = stepper.step(chain, outOfReach ? outOfReachGoals.aim(chain) : solving,
                    LevenbergMarquardtRule.INSTANCE, damping, Double.POSITIVE_INFINITY, rotationScale);
            if (outcome == TaskStepper.Outcome.WITHIN_TOLERANCE) {
                chain.copyValuesTo(best);
                atBest = true;
                break;
            }
            iterations++;
            double error = outOfReach ? outOfReachGoals.error(chain, rotationScale) : stepper.errors().weightedError();
            if (levelCount == 1) {
                atBest = error < bestError;
            } else {
                stepper.errors().levelErrors(levels);
                atBest = TaskStepper.lexicographicallyBelow(levels, bestLevels, levelCount);
                if (atBest) {
                    System.arraycopy(levels, 0, bestLevels, 0, levelCount);
                }
            }
            if (atBest) {
                bestError = error;
                chain.copyValuesTo(best);
            }
            boolean windowEnds = iterations % WINDOW == 0;
            boolean slow = windowEnds && (outOfReach ? !outOfReachGoals.progressed(MINIMUM_PROGRESS, rotationScale)
                    : farLevels ? farGoalLevels.slow(levels, MINIMUM_PROGRESS)
                    : error > (1 - MINIMUM_PROGRESS) * windowError);
            boolean resting = outcome == TaskStepper.Outcome.STALLED || slow;
            firstPolished = false;
            if (settling) {
                // A rest of a search with a goal out of reach goes on until a step gains less than the tolerance.
                resting = outcome == TaskStepper.Outcome.STALLED || settledError - error < sameMinimum;
                settledError = error;
                if (!resting) {
                    continue;
                }
                settling = false;
            } else if (resting && outOfReach) {
                // Goals that share joints with one out of reach rest at the aimed steps' compromise,
                // taken to the true error's optimum before they are judged; others descend on.
                int polished = outOfReachGoals.polish(chain, rotationScale, sameMinimum, newtonJoints);
                if (polished < 0) {
                    settling = true;
                    settledError = error;
                    continue;
                }
                iterations += polished;
                error = outOfReachGoals.error(chain, rotationScale);
                if (error < bestError) {
                    bestError = error;
                    chain.copyValuesTo(best);
                    atBest = true;
                }
            } else if (resting && farLevels && farGoalLevels.firstToPolish(levels)) {
                int polished = firstLevelNewton.polish(chain, farGoalLevels.topGoals(), rotationScale, sameMinimum,
                        newtonJoints);
                firstPolished = polished >= 0;
                if (polished > 0) {
                    iterations += polished;
                    error = stepper.errors().evaluate(chain, solving, rotationScale);
                    stepper.errors().levelErrors(levels);
                    atBest = TaskStepper.lexicographicallyBelow(levels, bestLevels, levelCount);
                    if (atBest) {
                        System.arraycopy(levels, 0, bestLevels, 0, levelCount);
                        bestError = error;
                        chain.copyValuesTo(best);
                    }
                }
            }
            if (resting) {
                if (outOfReach && restedAtTheBestAgain(error)
                        || farLevels && farGoalLevels.atFarLevel(levels, firstPolished)
                        && rests.endsSearch(levels, sameMinimum)) {
                    // Descents from other configurations come to rest at the best error again: the
                    // least-squares best, most likely, of goals that cannot all be met.
                    break;
                }
                restart(chain, solving.count() > 1, settings.seed);
                atBest = false;
                restarts++;
                windowError = stepper.errors().evaluate(chain, solving, rotationScale);
                if (outOfReach) {
                    outOfReachGoals.error(chain, rotationScale);
                    outOfReachGoals.startWindow();
                } else if (farLevels) {
                    stepper.errors().levelErrors(levels);
                    farGoalLevels.startWindow(levels);
                }
            } else if (windowEnds) {
                windowError = error;
            }
            if (timed && (iterations & 3) == 0 && System.nanoTime() - started > settings.budgetNanos) {
                break;
            }
        }
        // Judge the best configuration itself: the search may also have ended at the unreachable
        // floor, or at a cap, with the goal met. Usually the chain is there already, evaluated.
        if (!atBest) {
            chain.setValues(best);
        }
        if (outOfReach) {
            iterations += Math.max(0, outOfReachGoals.polish(chain, rotationScale, sameMinimum, newtonJoints));
        }
        polishLevel = 1;
        polishStep = 0;
        phase = levelCount > 1 ? Phase.POLISHING : Phase.FINISHING;
        return left;
    }

    /** Counts a one-level descent's rest at {@code error} ({@link RepeatedRests}); returns whether the search ends. */
    private boolean restedAtTheBestAgain(double error) {
        restError[0] = error;
        return rests.endsSearch(restError, sameMinimum);
    }

    private void finishOnce(GoalSet judged) {
        stepper.errors().evaluate(chain, judged, rotationScale);
        reached = stepper.errors().allReached();
        positionError = stepper.errors().positionError();
        orientationError = stepper.errors().orientationError();
    }

    /** Steps of the polish per level, at most. */
    static final int POLISH_STEPS = 64;

    /**
     * With priority levels: from the best configuration, moves each lower level's goals with the
     * joints that move no higher level's effector, which no restart keeps (a restart redraws them
     * all, and the best configuration is chosen by the higher levels first). Every accepted step
     * leaves the higher levels exactly as they were. Takes at most {@code steps} steps; returns how
     * many are left.
     */
    private int polish(int steps) {
        int left = steps;
        for (; polishLevel < stepper.errors().levels(); polishLevel++, polishStep = 0) {
            for (; polishStep < POLISH_STEPS; polishStep++) {
                if (left == 0) {
                    return 0;
                }
                left--;
                if (stepper.stepBelow(chain, solving, LevenbergMarquardtRule.INSTANCE, damping, rotationScale,
                        polishLevel) != TaskStepper.Outcome.MOVED) {
                    break;
                }
            }
        }
        phase = Phase.FINISHING;
        return left;
    }

    /** No configuration comes nearer a position than its distance from the first joint minus the reach. */
    private static double unreachableFloor(KinematicTree chain, EffectorGoal goal) {
        // Only a position clearly out of reach: one within tolerance of the reach can still be met.
        double beyond = OutOfReachGoals.floor(chain, goal);
        return beyond > 0 ? beyond + goal.distanceTolerance : 0;
    }

    /**
     * With several goals, a restart redraws only the joints that move no reached goal's effector
     * (a humanoid whose feet are planted redraws the arm that is stuck); every
     * {@value #FULL_RESTART_EVERY}th restart redraws all, for when a shared joint is the trouble.
     * Measured on the tree protocol, this halved the two-armed robot's and the humanoid's medians.
     */
    static final int FULL_RESTART_EVERY = 3;
    private boolean[] kept = new boolean[0];

    private void restart(KinematicTree chain, boolean severalGoals, long seed) {
        if (!seeded) {
            random.setSeed(seed);
            seeded = true;
        }
        boolean partial = severalGoals && restarts % FULL_RESTART_EVERY != FULL_RESTART_EVERY - 1 && markKept(chain);
        for (int j = 0; j < chain.size(); j++) {
            // A joint that moves no goal's effector (a branch left free) has no reason to move.
            // A floating base goes back to where the solve began, not to a random pose: a body
            // flung anywhere would make every contact's way back longer than the restart saves.
            if (chain.isFloatingBase(j)) {
                chain.setValue(j, baseStart[j]);
                continue;
            }
            if (partial && kept[j] || !stepper.errors().movesGoal(j)) {
                continue;
            }
            chain.setValue(j, randomValue(chain, j, random));
        }
    }

    /** A value of joint {@code j} drawn evenly from its range: the restarts' draw, and a solution search's starts. */
    static double randomValue(KinematicTree chain, int j, Random random) {
        double low;
        double span;
        if (chain.type(j) == KinematicTree.CONTINUOUS || chain.isBall(j)) {
            // A ball's rotation vector drawn in a cube of ±π is any rotation; the step after
            // it brings it within the ball's limits.
            low = -Math.PI;
            span = 2 * Math.PI;
        } else {
            // Limits wider than a turn repeat themselves; one turn of them is enough to sample.
            low = chain.minimum(j);
            double width = chain.maximum(j) - low;
            span = chain.type(j) == KinematicTree.PRISMATIC ? width : Math.min(width, 2 * Math.PI);
        }
        return low + span * random.nextDouble();
    }

    /** Marks the joints that move a reached goal's effector; returns whether some joint is left to redraw. */
    private boolean markKept(KinematicTree chain) {
        int n = chain.size();
        if (kept.length < n) {
            kept = new boolean[n];
        }
        java.util.Arrays.fill(kept, 0, n, false);
        boolean anyReached = false;
        for (int i = 0; i < stepper.errors().goalCount(); i++) {
            if (stepper.errors().reached(i) && !stepper.errors().goal(i).centerOfMass) {
                anyReached = true;
                for (int j = chain.effectorJoint(stepper.errors().goal(i).effector); j >= 0
                        && !kept[j]; j = chain.parent(j)) {
                    kept[j] = true;
                    int leader = chain.leaderOf(j);
                    if (leader >= 0) {
                        kept[leader] = true;
                    }
                }
            }
        }
        if (!anyReached) {
            return false;
        }
        for (int j = 0; j < n; j++) {
            if (!kept[j]) {
                return true;
            }
        }
        return false;
    }
}
