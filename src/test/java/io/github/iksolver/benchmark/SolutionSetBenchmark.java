package io.github.iksolver.benchmark;

import io.github.iksolver.ik.CartesianPath;
import io.github.iksolver.ik.Goal;
import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.testing.Robots;

import java.util.Arrays;
import java.util.Locale;
import java.util.Random;

/**
 * Which answer, and how fast: on the shipped UR5, 1,000 full poses made by forward kinematics of
 * configurations drawn in ±π (seed 1), each call timed one by one after {@code -Dpasses=N} passes
 * (30 by default), medians and p99 of the last: {@code solve} by the closed form and with it off,
 * {@code solveNearest}, {@code findSolutions} (every solution, and solutions a second), and 200
 * Cartesian paths of 10 cm at 5 mm steps (paths a second); then a Puma 560 written from its DH
 * table, for the spherical wrist's closed form.
 *
 * <pre>mvn -q -P benchmark -DskipTests test -Dbenchmark.main=io.github.iksolver.benchmark.SolutionSetBenchmark</pre>
 */
public final class SolutionSetBenchmark {
    private SolutionSetBenchmark() {
    }

    public static void main(String[] args) {
        IkSolver solver = Robots.ur5().newSolver();
        Random random = new Random(1);
        int count = 1000;
        Goal[] goals = new Goal[count];
        double[][] made = new double[count][];
        for (int t = 0; t < count; t++) {
            made[t] = new double[6];
            for (int j = 0; j < 6; j++) {
                made[t][j] = Math.PI * (2 * random.nextDouble() - 1);
            }
            goals[t] = Robots.poseAt(solver, made[t]);
        }
        int passes = Integer.getInteger("passes", 30);
        double[] near = new double[6];
        double[] out = new double[6];
        long[] closed = new long[count];
        long[] numerical = new long[count];
        long[] nearest = new long[count];
        long[] all = new long[count];
        long solutions = 0;
        for (int pass = 0; pass < passes; pass++) {
            solutions = 0;
            for (int t = 0; t < count; t++) {
                solver.setClosedForm(true);
                long t0 = System.nanoTime();
                solver.solve(near, goals[t], out);
                long t1 = System.nanoTime();
                solutions += solver.findSolutions(near, goals[t], 16).length;
                long t2 = System.nanoTime();
                solver.solveNearest(near, goals[t], out);
                long t3 = System.nanoTime();
                solver.setClosedForm(false);
                long t4 = System.nanoTime();
                solver.solve(near, goals[t], out);
                long t5 = System.nanoTime();
                closed[t] = t1 - t0;
                all[t] = t2 - t1;
                nearest[t] = t3 - t2;
                numerical[t] = t5 - t4;
            }
        }
        solver.setClosedForm(true);
        // The same solves one after another, as a program that solves a stream of poses calls it:
        // above, each comes after a numerical solve and a change of setting, which costs it its
        // caches' warmth.
        long[] inRow = new long[count];
        for (int pass = 0; pass < passes; pass++) {
            for (int t = 0; t < count; t++) {
                long t0 = System.nanoTime();
                solver.solve(near, goals[t], out);
                inRow[t] = System.nanoTime() - t0;
            }
        }
        long allTotal = Arrays.stream(all).sum();
        report("solve, closed form, in a row", inRow);
        report("solve, closed form", closed);
        report("solve, closed form off", numerical);
        report("solveNearest", nearest);
        report("findSolutions (every solution)", all);
        System.out.printf(Locale.ROOT, "%d solutions for %d poses: %.0f solutions a second%n", solutions, count,
                solutions / (allTotal / 1e9));
        paths(solver, random);
        sphericalWrist(passes);
    }

    /** The spherical wrist's closed form, the same way, on a Puma 560 written from its DH table. */
    private static void sphericalWrist(int passes) {
        IkSolver puma;
        try {
            java.nio.file.Path folder = java.nio.file.Files.createTempDirectory("puma");
            puma = io.github.iksolver.ik.JointSystem.fromUrdf(io.github.iksolver.testing.DhArms.write(folder,
                    "puma.urdf", io.github.iksolver.testing.DhArms.PUMA560, 2 * Math.PI), "base", "tool0").newSolver();
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
        Random random = new Random(3);
        int count = 1000;
        Goal[] goals = new Goal[count];
        for (int t = 0; t < count; t++) {
            double[] values = new double[6];
            for (int j = 0; j < 6; j++) {
                values[j] = Math.PI * (2 * random.nextDouble() - 1);
            }
            goals[t] = Robots.poseAt(puma, values);
        }
        double[] near = new double[6];
        double[] out = new double[6];
        long[] closed = new long[count];
        long[] all = new long[count];
        for (int pass = 0; pass < passes; pass++) {
            for (int t = 0; t < count; t++) {
                long t0 = System.nanoTime();
                puma.solve(near, goals[t], out);
                long t1 = System.nanoTime();
                puma.findSolutions(near, goals[t], 16);
                closed[t] = t1 - t0;
                all[t] = System.nanoTime() - t1;
            }
        }
        report("Puma 560: solve, closed form", closed);
        report("Puma 560: findSolutions", all);
    }

    private static void paths(IkSolver solver, Random random) {
        int count = 200;
        long total = 0;
        int complete = 0;
        int poses = 0;
        for (int pass = 0; pass < 5; pass++) {
            total = 0;
            complete = 0;
            poses = 0;
            Random draws = new Random(2);
            for (int p = 0; p < count; p++) {
                double[] from = {Math.PI * (2 * draws.nextDouble() - 1), -1.2, 1.3, -1.6, -1.4, 0.3};
                double[] a = new double[3];
                solver.getEndEffectorPosition(from, 0, a);
                double[] q = new double[4];
                solver.getEndEffectorOrientation(from, 0, q);
                Goal start = Goal.pose(a[0], a[1], a[2], q[0], q[1], q[2], q[3]);
                Goal end = Goal.pose(a[0], a[1], a[2] + 0.1, q[0], q[1], q[2], q[3]);
                long t0 = System.nanoTime();
                CartesianPath path = solver.solvePath(from, new Goal[] {start, end}, 0.005, 0.05, 0.1);
                total += System.nanoTime() - t0;
                complete += path.isComplete() ? 1 : 0;
                poses += path.getPoseCount();
            }
        }
        System.out.printf(Locale.ROOT, "paths: %d of %d complete, %d poses, %.0f paths a second (%.1f µs a pose)%n",
                complete, count, poses, count / (total / 1e9), total / 1e3 / poses);
    }


    private static void report(String what, long[] nanos) {
        long[] sorted = nanos.clone();
        Arrays.sort(sorted);
        System.out.printf(Locale.ROOT, "%-32s median %6.2f µs   p99 %6.2f µs%n", what, sorted[sorted.length / 2] / 1e3,
                sorted[sorted.length * 99 / 100] / 1e3);
    }
}
