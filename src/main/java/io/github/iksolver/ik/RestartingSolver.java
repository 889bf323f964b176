package io.github.iksolver.ik;

import java.util.Random;

/**
 * Repeats {@link TaskStepper} steps until the goal is reached, restarting from a pseudo-random
 * configuration within the limits whenever progress stalls (a local minimum, a joint pinned at a
 * limit, or a saddle such as a stretched chain aimed along its own line), and keeps the best
 * configuration seen. It stops at the goal, at the iteration cap, at the time budget, or when a
 * position is out of reach and the chain already points straight at it.
 *
 * <p>Every solve is Levenberg-Marquardt ({@link LevenbergMarquardtRule}, λ₀ from
 * {@link SolverSettings#solveDamping}) with no clamp on a step's error; the settings give the
 * work bound, the optional time cap and the seed.
 *
 * <p>Deterministic: the restarts come from a generator reseeded at every solve, so the same chain,
 * start and goal give the same answer, unless an optional time budget cuts the search short.
 */
final class RestartingSolver {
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

    RestartingSolver(TaskStepper stepper) {
        this.stepper = stepper;
    }

    int iterations() {
        return iterations;
    }

    int restarts() {
        return restarts;
    }

    boolean reached() {
        return reached;
    }

    double positionError() {
        return positionError;
    }

    double orientationError() {
        return orientationError;
    }

    /** Solves for every goal at once from the tree's current values; leaves it at the best configuration found. */
    void solve(KinematicChain chain, TargetSet goals, SolverSettings settings) {
        // Without a budget the clock is never read: the answer cannot depend on it.
        long started = settings.budgetNanos != Long.MAX_VALUE ? System.nanoTime() : 0;
        GoalErrors errors = stepper.errors();
        errors.evaluate(chain, goals, settings.rotationScale(chain));
        iterations = 0;
        restarts = 0;
        if (errors.levels() == 1) {
            solveOnce(chain, goals, settings, settings.maxIterations, started);
            return;
        }
        // Several priority levels. Goals that can all be met are met whatever their priorities, and
        // as one level they converge in a fraction of the steps (the hand's fingertips, prioritised,
        // took 94 steps on average against 17), so that comes first, on a quarter of the work bound;
        // only goals that conflict go on to the prioritised solve, from the same start.
        int n = chain.size();
        if (start.length < n) {
            start = new double[n];
        }
        chain.copyValuesTo(start);
        errors.mergeLevels(true);
        solveOnce(chain, goals, settings, Math.max(1, settings.maxIterations / MERGED_SHARE), started);
        errors.mergeLevels(false);
        if (reached) {
            return;
        }
        int mergedIterations = iterations;
        int mergedRestarts = restarts;
        chain.setValues(start);
        solveOnce(chain, goals, settings, Math.max(1, settings.maxIterations - mergedIterations), started);
        iterations += mergedIterations;
        restarts += mergedRestarts;
    }

    /** The share of the work bound, one part in this many, that the goals get as one level first. */
    static final int MERGED_SHARE = 4;
    private double[] start = new double[0];

    /** One solve with the goals' levels as the layout has them, within {@code maxIterations} steps. */
    private void solveOnce(KinematicChain chain, TargetSet goals, SolverSettings settings, int maxIterations,
                           long started) {
        boolean timed = settings.budgetNanos != Long.MAX_VALUE;
        double damping = settings.solveDamping(chain);
        double rotationScale = settings.rotationScale(chain);
        int n = chain.size();
        if (best.length < n) {
            best = new double[n];
        }
        // Seeded at the first restart, not here: most solves never draw, and the draws are the same.
        seeded = false;
        iterations = 0;
        restarts = 0;
        chain.clampIntoLimits();
        double floor = goals.count() == 1 && chain.isSerial() && goals.get(0).hasPosition
                ? unreachableFloor(chain, goals.get(0)) : 0;
        double bestError = stepper.errors().evaluate(chain, goals, rotationScale);
        boolean reachedAtStart = stepper.errors().allReached();
        int levelCount = stepper.errors().levels();
        if (bestLevels.length < levelCount) {
            bestLevels = new double[levelCount];
            levels = new double[levelCount];
        }
        stepper.errors().levelErrors(bestLevels);
        chain.copyValuesTo(best);
        // Whether the chain is at the best configuration (and the stepper's evaluation is of it).
        boolean atBest = true;
        double windowError = bestError;
        while (!reachedAtStart && bestError > floor && iterations < maxIterations) {
            TaskStepper.Outcome outcome = stepper.step(chain, goals, LevenbergMarquardtRule.INSTANCE, damping,
                    Double.POSITIVE_INFINITY, rotationScale);
            if (outcome == TaskStepper.Outcome.WITHIN_TOLERANCE) {
                chain.copyValuesTo(best);
                atBest = true;
                break;
            }
            iterations++;
            double error = stepper.errors().weightedError();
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
            if (outcome == TaskStepper.Outcome.STALLED || (windowEnds && error > (1 - MINIMUM_PROGRESS) * windowError)) {
                restart(chain, goals.count() > 1, settings.seed);
                atBest = false;
                restarts++;
                windowError = stepper.errors().evaluate(chain, goals, rotationScale);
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
        if (levelCount > 1) {
            polish(chain, goals, damping, rotationScale);
        }
        stepper.errors().evaluate(chain, goals, rotationScale);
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
     * leaves the higher levels exactly as they were.
     */
    private void polish(KinematicChain chain, TargetSet goals, double damping, double rotationScale) {
        for (int level = 1; level < stepper.errors().levels(); level++) {
            for (int s = 0; s < POLISH_STEPS; s++) {
                if (stepper.stepBelow(chain, goals, LevenbergMarquardtRule.INSTANCE, damping, rotationScale, level)
                        != TaskStepper.Outcome.MOVED) {
                    break;
                }
            }
        }
    }

    /** No configuration comes nearer a position than its distance from the first joint minus the reach. */
    private static double unreachableFloor(KinematicChain chain, Target goal) {
        double dx = goal.x - chain.originTranslation(0, 0);
        double dy = goal.y - chain.originTranslation(0, 1);
        double dz = goal.z - chain.originTranslation(0, 2);
        double beyond = Math.sqrt(dx * dx + dy * dy + dz * dz) - chain.reach();
        // Only a position clearly out of reach: one within tolerance of the reach can still be met.
        return beyond > goal.distanceTolerance ? beyond + goal.distanceTolerance : 0;
    }

    /**
     * With several goals, a restart redraws only the joints that move no reached goal's effector
     * (a humanoid whose feet are planted redraws the arm that is stuck); every
     * {@value #FULL_RESTART_EVERY}th restart redraws all, for when a shared joint is the trouble.
     * Measured on the tree protocol, this halved the two-armed robot's and the humanoid's medians.
     */
    static final int FULL_RESTART_EVERY = 3;
    private boolean[] kept = new boolean[0];

    private void restart(KinematicChain chain, boolean severalGoals, long seed) {
        if (!seeded) {
            random.setSeed(seed);
            seeded = true;
        }
        boolean partial = severalGoals && restarts % FULL_RESTART_EVERY != FULL_RESTART_EVERY - 1 && markKept(chain);
        for (int j = 0; j < chain.size(); j++) {
            // A joint that moves no goal's effector (a branch left free) has no reason to move.
            if (partial && kept[j] || !stepper.errors().movesGoal(j)) {
                continue;
            }
            double low;
            double span;
            if (chain.type(j) == KinematicChain.CONTINUOUS || chain.isBall(j)) {
                // A ball's rotation vector drawn in a cube of ±π is any rotation; the step after
                // it brings it within the ball's limits.
                low = -Math.PI;
                span = 2 * Math.PI;
            } else {
                // Limits wider than a turn repeat themselves; one turn of them is enough to sample.
                low = chain.minimum(j);
                double width = chain.maximum(j) - low;
                span = chain.type(j) == KinematicChain.PRISMATIC ? width : Math.min(width, 2 * Math.PI);
            }
            chain.setValue(j, low + span * random.nextDouble());
        }
    }

    /** Marks the joints that move a reached goal's effector; returns whether some joint is left to redraw. */
    private boolean markKept(KinematicChain chain) {
        int n = chain.size();
        if (kept.length < n) {
            kept = new boolean[n];
        }
        java.util.Arrays.fill(kept, 0, n, false);
        boolean anyReached = false;
        for (int i = 0; i < stepper.errors().goalCount(); i++) {
            if (stepper.errors().reached(i)) {
                anyReached = true;
                for (int j = chain.effectorJoint(stepper.errors().goal(i).effector); j >= 0 && !kept[j]; j = chain.parent(j)) {
                    kept[j] = true;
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
