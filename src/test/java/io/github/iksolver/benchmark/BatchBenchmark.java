package io.github.iksolver.benchmark;

import io.github.iksolver.ik.Goal;
import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.testing.Robots;

import java.util.Arrays;
import java.util.Locale;
import java.util.Random;

/**
 * Batches on every core: 10,000 reachable UR5 full poses (the protocol's targets, seed 42, from
 * zeros), solved one by one on one thread and with {@link IkSolver#solveAll} on k threads.
 *
 * <p>On a shared machine the second core comes and goes, so one timing against another taken
 * seconds apart says little. Each thread count is therefore timed in {@value #PAIRS} pairs, a
 * one-thread pass straight before each batch pass; the speed-up is each pair's ratio, reported as
 * the median and the range over the pairs.
 *
 * <pre>mvn -q -P benchmark -DskipTests test -Dbenchmark.main=io.github.iksolver.benchmark.BatchBenchmark</pre>
 */
public final class BatchBenchmark {
    private static final int GOALS = 10_000;
    private static final int PAIRS = 11;

    private BatchBenchmark() {
    }

    public static void main(String[] args) {
        IkSolver solver = Robots.ur5().newSolver();
        Random random = new Random(42);
        Goal[] goals = new Goal[GOALS];
        double[][] starts = new double[GOALS][];
        double[][] out = new double[GOALS][6];
        for (int i = 0; i < GOALS; i++) {
            double[] values = Robots.randomValues(random, solver);
            goals[i] = Goal.pose(solver.getEndEffectorPos(values), solver.getEndEffectorOrientation(values));
            starts[i] = Robots.zerosWithinLimits(solver);
        }
        int cores = Runtime.getRuntime().availableProcessors();
        Runnable single = () -> {
            for (int i = 0; i < GOALS; i++) {
                solver.solve(starts[i], goals[i], out[i]);
            }
        };
        System.out.printf(Locale.ROOT, "%d UR5 full poses, %d cores, %d pairs per thread count%n", GOALS, cores, PAIRS);
        for (int threads = 1; threads <= Math.max(2, cores); threads++) {
            int k = threads;
            Runnable batch = () -> solver.solveAll(starts, goals, out, k);
            single.run();
            batch.run();
            double[] ratios = new double[PAIRS];
            double[] batchTimes = new double[PAIRS];
            double[] singleTimes = new double[PAIRS];
            for (int p = 0; p < PAIRS; p++) {
                singleTimes[p] = time(single);
                batchTimes[p] = time(batch);
                ratios[p] = singleTimes[p] / batchTimes[p];
            }
            Arrays.sort(ratios);
            Arrays.sort(batchTimes);
            Arrays.sort(singleTimes);
            System.out.printf(Locale.ROOT,
                    "solveAll on %d threads: %.1f ms (one thread, one by one: %.1f ms), %.2f × one thread, %.2f to "
                            + "%.2f over the pairs (goal: at least %.1f)%n",
                    k, batchTimes[PAIRS / 2], singleTimes[PAIRS / 2], ratios[PAIRS / 2], ratios[0], ratios[PAIRS - 1],
                    0.8 * Math.min(k, cores));
        }
    }

    private static double time(Runnable run) {
        long start = System.nanoTime();
        run.run();
        return (System.nanoTime() - start) / 1e6;
    }
}
