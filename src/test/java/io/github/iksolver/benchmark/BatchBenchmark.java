package io.github.iksolver.benchmark;

import io.github.iksolver.ik.Goal;
import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.testing.Robots;

import java.util.Arrays;
import java.util.Locale;
import java.util.Random;

/**
 * Batches on every core: 10,000 reachable UR5 full poses (the protocol's targets, seed 42, from
 * zeros), solved one by one on one thread and with {@link IkSolver#solveAll} on k threads, each
 * timed five times after a warm-up; the median is reported, with the speed-up over one thread.
 *
 * <pre>mvn -q -P benchmark -DskipTests test -Dbenchmark.main=io.github.iksolver.benchmark.BatchBenchmark</pre>
 */
public final class BatchBenchmark {
    private static final int GOALS = 10_000;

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
        double single = median(() -> {
            for (int i = 0; i < GOALS; i++) {
                solver.solve(starts[i], goals[i], out[i]);
            }
        });
        System.out.printf(Locale.ROOT, "%d UR5 full poses, %d cores%n", GOALS, cores);
        System.out.printf(Locale.ROOT, "one thread, solve() one by one: %.1f ms (%.0f solves/s)%n", single, GOALS / single * 1e3);
        for (int threads = 1; threads <= Math.max(2, cores); threads++) {
            int k = threads;
            double batch = median(() -> solver.solveAll(starts, goals, out, k));
            System.out.printf(Locale.ROOT, "solveAll on %d threads: %.1f ms, %.2f × one thread (goal: at least %.1f)%n",
                    k, batch, single / batch, 0.8 * Math.min(k, cores));
        }
    }

    private static double median(Runnable run) {
        run.run();
        double[] times = new double[5];
        for (int i = 0; i < times.length; i++) {
            long start = System.nanoTime();
            run.run();
            times[i] = (System.nanoTime() - start) / 1e6;
        }
        Arrays.sort(times);
        return times[times.length / 2];
    }
}
