package io.github.iksolver.benchmark;

import io.github.iksolver.ik.Goal;
import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.testing.Robots;

import java.time.Duration;
import java.util.Arrays;
import java.util.Locale;
import java.util.Random;

/**
 * The protocol: per robot, 1,000 random reachable targets (10,000 for position goals, so
 * that 99.99% can show; forward kinematics of random configurations within the limits, seed 42); every solve starts
 * from all zeros clamped into the
 * limits; success is a position error under 1e-4 m, an orientation error under 1e-3 rad (full pose),
 * joints within limits, and at most 5 ms. Each robot's targets are solved twenty times over to
 * warm up ({@link #WARM_UP_PASSES}), then timed one by one with {@link System#nanoTime()}. Errors are checked again by
 * forward
 * kinematics through the {@link JointSystem}, independently of what the solver reports.
 */
public final class RobotBenchmark {
    private static final int POSE_TARGETS = 1000;
    private static final int POSITION_TARGETS = 10_000;
    private static final long BUDGET_NANOS = 5_000_000;
    /** Seeds of the reference solves a target out of reach is measured against. */
    private static final int REFERENCE_SEEDS = 8;
    /**
     * Passes over a robot's targets before they are timed. One pass leaves the JIT short of its
     * steady state (medians about twice the steady ones on UR5); twenty reach it, as JMH's warm-up
     * iterations would. {@code -Dwarmup=1} shows the short warm-up.
     */
    private static final int WARM_UP_PASSES = Integer.getInteger("warmup", 20);

    private RobotBenchmark() {
    }

    public static void main(String[] args) {
        System.out.println("| robot, goal | success | median µs | p95 µs | p99 µs | max µs |");
        System.out.println("|---|---:|---:|---:|---:|---:|");
        String[] names = {"UR5", "Panda", "iiwa 14"};
        JointSystem[] robots = {Robots.ur5(), Robots.panda(), Robots.iiwa14()};
        for (int r = 0; r < robots.length; r++) {
            run(names[r] + ", full pose", robots[r], true);
        }
        for (int r = 0; r < robots.length; r++) {
            run(names[r] + ", position", robots[r], false);
        }
        run("100-joint snake, position", Robots.snake(), false);
        unreachable(names, robots);
    }

    private static void run(String label, JointSystem robot, boolean pose) {
        IkSolver solver = robot.newSolver();
        Random random = new Random(42);
        int targets = pose ? POSE_TARGETS : POSITION_TARGETS;
        Goal[] goals = new Goal[targets];
        for (int i = 0; i < targets; i++) {
            double[] values = Robots.randomValues(random, solver);
            Point3Df position = solver.getEndEffectorPos(values);
            goals[i] = pose ? Goal.pose(position, solver.getEndEffectorOrientation(values)) : Goal.position(position);
        }
        double[] start = Robots.zerosWithinLimits(solver);
        double[] out = new double[start.length];
        for (int pass = 0; pass < WARM_UP_PASSES; pass++) {
            for (Goal goal : goals) {
                solver.solve(start, goal, out);
            }
        }
        long[] times = new long[targets];
        int successes = 0;
        for (int i = 0; i < targets; i++) {
            long begin = System.nanoTime();
            solver.solve(start, goals[i], out);
            times[i] = System.nanoTime() - begin;
            if (times[i] <= BUDGET_NANOS && succeeded(robot, solver, goals[i], out)) {
                successes++;
            }
        }
        Arrays.sort(times);
        System.out.printf(Locale.ROOT, "| %s | %d of %d (%.2f%%) | %.1f | %.1f | %.1f | %.0f |%n", label, successes,
                targets, 100.0 * successes / targets, times[targets / 2] / 1e3, times[targets * 95 / 100] / 1e3,
                times[targets * 99 / 100] / 1e3, times[targets - 1] / 1e3);
    }

    static boolean succeeded(JointSystem robot, IkSolver solver, Goal goal, double[] out) {
        if (!Robots.withinLimits(solver, out)) {
            return false;
        }
        robot.setJointValues(out);
        if (robot.getEndEffectorPos().distance(goal.getPosition()) >= 1e-4) {
            return false;
        }
        Quaternion wanted = goal.getOrientation();
        return wanted == null || Robots.angleBetween(wanted, robot.getEndEffectorOrientation()) < 1e-3;
    }

    /** Targets at 1.5 × the reach: is the answer within 1e-3 of the best found with twenty times the budget? */
    private static void unreachable(String[] names, JointSystem[] robots) {
        System.out.println();
        System.out.println(
                "| robot, unreachable position (1.5 × reach) | within 1e-3 of the best of 8 seeds | median µs | max µs "
                        + "|");
        System.out.println("|---|---:|---:|---:|");
        int count = 200;
        for (int r = 0; r < robots.length; r++) {
            IkSolver solver = robots[r].newSolver();
            IkSolver reference = robots[r].newSolver();
            reference.setTimeBudget(Duration.ofMillis(100));
            reference.setMaxIterations(Integer.MAX_VALUE);
            Random random = new Random(42);
            double[] start = Robots.zerosWithinLimits(solver);
            double[] out = new double[start.length];
            double[] best = new double[start.length];
            Point3Df base = robots[r].getJointPos(0);
            double reach = robots[r].getMaxReach();
            long[] times = new long[count];
            int close = 0;
            for (int i = 0; i < count; i++) {
                double[] direction = {random.nextGaussian(), random.nextGaussian(), random.nextGaussian()};
                double length = Math.sqrt(direction[0] * direction[0] + direction[1] * direction[1] + direction[2]
                        * direction[2]);
                Point3Df target = Point3Df.of(base.getX() + 1.5 * reach * direction[0] / length,
                        base.getY() + 1.5 * reach * direction[1] / length, base.getZ() + 1.5 * reach
                                * direction[2] / length);
                Goal goal = Goal.position(target);
                long begin = System.nanoTime();
                solver.solve(start, goal, out);
                times[i] = System.nanoTime() - begin;
                double ours = solver.getPositionError();
                // The best of many seeds and long budgets: a search that ends once it finds the same
                // best twice must still land where a far longer one does.
                double theirs = ours;
                for (long seed = 1; seed <= REFERENCE_SEEDS; seed++) {
                    reference.setSeed(seed);
                    reference.solve(start, goal, best);
                    theirs = Math.min(theirs, reference.getPositionError());
                }
                if (ours <= theirs + 1e-3 && times[i] <= BUDGET_NANOS * 2) {
                    close++;
                }
            }
            Arrays.sort(times);
            System.out.printf(Locale.ROOT, "| %s | %d of %d | %.0f | %.0f |%n", names[r], close, count,
                    times[count / 2] / 1e3, times[count - 1] / 1e3);
        }
    }
}
