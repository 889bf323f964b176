package io.github.iksolver.benchmark;

import io.github.iksolver.ik.Goal;
import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.Robots;

import java.util.Arrays;
import java.util.Locale;
import java.util.Random;

/**
 * The tree protocol, per robot: 1,000 targets made by forward kinematics of random
 * configurations within the limits, every effector at once, from all zeros clamped into the
 * limits; success = every effector within 1e-4 m (and 1e-3 rad where posed), every joint within
 * its limits, in at most 5 ms. Then one damped step of random trees of 100 effectors and up to
 * 1,000 joints. Steady state: 20 warm-up passes over the targets first.
 *
 * <pre>mvn -q -P benchmark -DskipTests test -Dbenchmark.main=io.github.iksolver.benchmark.TreeBenchmark</pre>
 *
 * With arguments, published descriptions instead: {@code FILE BASE TIP... [pose]}, separated by {@code ;}.
 */
public final class TreeBenchmark {
    private static final int TARGETS = 1_000;
    private static final long BUDGET_NANOS = 5_000_000;
    private static final int WARM_UP_PASSES = Integer.getInteger("warmup", 20);

    private TreeBenchmark() {
    }

    public static void main(String[] args) throws java.io.IOException {
        System.out.println("| robot | effectors | joints | success | median µs | p95 µs | p99 µs | max µs |");
        System.out.println("|---|---|---:|---:|---:|---:|---:|---:|");
        String published = String.join(" ", args).trim();
        if (!published.isEmpty() && !published.startsWith("io.github")) {
            // Descriptions the project does not ship: "file base tip... [pose]" separated by ";".
            for (String spec : published.split(";")) {
                String[] words = spec.trim().split("\\s+");
                boolean pose = words[words.length - 1].equals("pose");
                int end = pose ? words.length - 1 : words.length;
                java.nio.file.Path file = java.nio.file.Path.of(words[0]);
                run(file.getFileName().toString(), pose ? "full poses" : "positions",
                        JointSystem.fromUrdf(file, words[1], Arrays.copyOfRange(words, 2, end)), pose);
            }
            return;
        }
        run("five-finger hand", "fingertip positions", Robots.hand(), false);
        run("two-armed robot", "two full poses", Robots.twoArms(), true);
        run("humanoid, pelvis fixed", "two hands and two soles, full poses", Robots.humanoid(), true);
        System.out.println();
        System.out.println("| random tree, 100 effectors | joints | one step (all effectors' positions), median µs |");
        System.out.println("|---|---:|---:|");
        for (int joints : new int[] {250, 500, 1000}) {
            step(joints);
        }
    }

    private static void run(String label, String effectors, JointSystem robot, boolean pose) {
        IkSolver solver = robot.newSolver();
        int count = solver.getNumEffectors();
        Random random = new Random(42);
        Goal[][] goals = new Goal[TARGETS][count];
        for (int i = 0; i < TARGETS; i++) {
            double[] values = Robots.randomValues(random, solver);
            for (int k = 0; k < count; k++) {
                Point3Df position = solver.getEndEffectorPos(values, k);
                goals[i][k] = pose ? Goal.pose(position, solver.getEndEffectorOrientation(values, k))
                        : Goal.position(position);
            }
        }
        double[] start = Robots.zerosWithinLimits(solver);
        double[] out = new double[start.length];
        for (int pass = 0; pass < WARM_UP_PASSES; pass++) {
            for (Goal[] goal : goals) {
                solver.solve(start, goal, out);
            }
        }
        long[] times = new long[TARGETS];
        int successes = 0;
        for (int i = 0; i < TARGETS; i++) {
            long begin = System.nanoTime();
            solver.solve(start, goals[i], out);
            times[i] = System.nanoTime() - begin;
            if (times[i] <= BUDGET_NANOS && succeeded(solver, goals[i], out)) {
                successes++;
            }
        }
        Arrays.sort(times);
        System.out.printf(Locale.ROOT, "| %s | %s | %d | %d of %d (%.2f%%) | %.1f | %.1f | %.1f | %.0f |%n", label,
                effectors, start.length, successes, TARGETS, 100.0 * successes / TARGETS, times[TARGETS / 2] / 1e3,
                times[TARGETS * 95 / 100] / 1e3, times[TARGETS * 99 / 100] / 1e3, times[TARGETS - 1] / 1e3);
    }

    /**
     * Every effector with a goal within 1e-4 m (1e-3 rad where posed) by an independent evaluation, every joint within
     * limits.
     */
    static boolean succeeded(IkSolver solver, Goal[] goals, double[] out) {
        if (!Robots.withinLimits(solver, out)) {
            return false;
        }
        for (int k = 0; k < goals.length; k++) {
            if (goals[k] == null) {
                continue;
            }
            if (goals[k].isGaze()) {
                Point3Df target = goals[k].getGazeTarget();
                Vector3f axis = goals[k].getGazeAxis();
                if (Robots.gazeAngle(solver, out, k, new double[] {axis.getX(), axis.getY(), axis.getZ()},
                        new double[] {target.getX(), target.getY(), target.getZ()}) >= 1e-3) {
                    return false;
                }
                continue;
            }
            if (solver.getEndEffectorPos(out, k).distance(goals[k].getPosition()) >= 1e-4) {
                return false;
            }
            Quaternion wanted = goals[k].getOrientation();
            if (wanted != null && Robots.angleBetween(wanted, solver.getEndEffectorOrientation(out, k)) >= 1e-3) {
                return false;
            }
        }
        return true;
    }

    /** One step (a solve bounded to one step) toward positions for all 100 effectors of a random tree. */
    private static void step(int joints) {
        JointSystem tree = Robots.randomTree(new Random(7), joints, 100);
        IkSolver solver = Robots.workBounded(tree.newSolver(), 1);
        Random random = new Random(42);
        Goal[] goals = new Goal[solver.getNumEffectors()];
        double[] values = Robots.randomValues(random, solver);
        for (int k = 0; k < goals.length; k++) {
            goals[k] = Goal.position(solver.getEndEffectorPos(values, k));
        }
        double[] start = Robots.zerosWithinLimits(solver);
        double[] out = new double[start.length];
        int runs = 200;
        for (int i = 0; i < runs; i++) {
            solver.solve(start, goals, out);
        }
        long[] times = new long[runs];
        for (int i = 0; i < runs; i++) {
            long begin = System.nanoTime();
            solver.solve(start, goals, out);
            times[i] = System.nanoTime() - begin;
        }
        Arrays.sort(times);
        System.out.printf(Locale.ROOT, "| random tree | %d | %.0f |%n", joints, times[runs / 2] / 1e3);
    }
}
