package io.github.iksolver.ik;

import java.util.Random;

/**
 * Repeats {@link PositionStepper} steps until the target is within tolerance, restarting from a
 * pseudo-random pose within the limits whenever progress stalls (a local minimum, or a saddle
 * such as a stretched chain aimed along its own line), and keeps the best pose seen.
 *
 * <p>Deterministic: the restart poses come from a generator reseeded at every solve, so the
 * same chain and target give the same answer, unless the time budget cuts the search short.
 */
final class RestartingSolver {
    static final long SEED = 0x1C5_01BE_2019L;
    /** Steps between progress checks. */
    private static final int WINDOW = 32;
    /** A window that removes less than this fraction of the error counts as a stall. */
    private static final double MIN_PROGRESS = 1e-3;

    private final PositionStepper stepper;
    private final Random random = new Random(SEED);
    private double[] best = new double[0];

    RestartingSolver(PositionStepper stepper) {
        this.stepper = stepper;
    }

    SolveResult solve(KinematicChain chain, double targetX, double targetY, double targetZ, SolverMethod method,
                      double damping, double maxStep, double tolerance, int maxIterations, long budgetNanos) {
        long started = System.nanoTime();
        int n = chain.size();
        if (best.length < n) {
            best = new double[n];
        }
        random.setSeed(SEED);
        chain.clampIntoLimits();
        chain.update();
        // No pose is nearer than the distance from the base minus the reach.
        double baseDistance = Math.sqrt(square(targetX - chain.position(0, 0))
                + square(targetY - chain.position(0, 1)) + square(targetZ - chain.position(0, 2)));
        double floor = Math.max(0, baseDistance - chain.reach()) + tolerance;
        double bestError = distance(chain, targetX, targetY, targetZ);
        chain.copyAnglesTo(best);
        double windowError = bestError;
        int iterations = 0;
        while (bestError > floor && iterations < maxIterations) {
            PositionStepper.Outcome outcome = stepper.step(chain, targetX, targetY, targetZ, method, damping,
                    maxStep, tolerance);
            if (outcome == PositionStepper.Outcome.WITHIN_TOLERANCE) {
                break;
            }
            iterations++;
            double error = stepper.error();
            if (error < bestError) {
                bestError = error;
                chain.copyAnglesTo(best);
            }
            boolean windowEnds = iterations % WINDOW == 0;
            if (outcome == PositionStepper.Outcome.STALLED
                    || (windowEnds && error > (1 - MIN_PROGRESS) * windowError)) {
                restart(chain);
                windowError = distance(chain, targetX, targetY, targetZ);
            } else if (windowEnds) {
                windowError = error;
            }
            if ((iterations & 7) == 0 && System.nanoTime() - started > budgetNanos) {
                break;
            }
        }
        chain.setAngles(best);
        chain.update();
        return new SolveResult(bestError <= tolerance, bestError, iterations);
    }

    private void restart(KinematicChain chain) {
        for (int j = 0; j < chain.size(); j++) {
            // Limits wider than a turn repeat themselves; one turn of them is enough to sample.
            double low = chain.minimum(j);
            double span = Math.min(chain.maximum(j) - low, 2 * Math.PI);
            chain.setAngle(j, low + span * random.nextDouble());
        }
        chain.update();
    }

    private static double distance(KinematicChain chain, double x, double y, double z) {
        return Math.sqrt(square(x - chain.effector(0)) + square(y - chain.effector(1)) + square(z - chain.effector(2)));
    }

    private static double square(double value) {
        return value * value;
    }
}
