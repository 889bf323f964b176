package io.github.iksolver.benchmark;

import io.github.iksolver.ik.BallJoint;
import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.SolverMethod;
import io.github.iksolver.ik.StepStatus;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.Robots;

import java.lang.management.ManagementFactory;
import java.util.Arrays;
import java.util.Locale;
import java.util.Random;

/**
 * The ball-joint protocol: the problem Caliko (the Java FABRIK library) was measured
 * on: chains of 10 bones of length 10 (reach 100), every joint a ball within a 45° cone, 1,000
 * targets made by forward kinematics of random rotations within the cones (seed 42); each solve
 * from the straight chain; success within 0.01 (1e-4 of the reach). A solve is frames of
 * {@code moveToTarget()} until it says REACHED or rests (at most 2,000; with the default step
 * clamp, or none), or one {@code solve()} (for FABRIK, CCD and SDLS their own passes, for DLS
 * Levenberg-Marquardt), timed by {@code System.nanoTime}, after 5 warm-up passes over the
 * targets. Then one FABRIK frame of a 100-bone chain (time and bytes allocated), and the
 * 100-joint snake (positions, from straight, targets by forward kinematics of random values
 * within its ±90° limits) by frames and by {@code solve()}.
 *
 * <pre>mvn -q -P benchmark -DskipTests test -Dbenchmark.main=io.github.iksolver.benchmark.BallChainBenchmark
 * [-Dbenchmark.include=balls|snake]</pre>
 */
public final class BallChainBenchmark {
    private static final int TARGETS = 1_000;
    private static final int MAX_FRAMES = 2_000;
    private static final int WARM_UP_PASSES = 5;

    private BallChainBenchmark() {
    }

    /** {@code -Dbenchmark.include=balls} or {@code snake} runs that part alone; anything else, both. */
    public static void main(String[] args) {
        String part = args.length > 0 ? args[0] : "";
        if (!part.equals("snake")) {
            balls();
        }
        if (!part.equals("balls")) {
            System.out.println();
            System.out.println(
                    "| snake, 100 joints, positions | method | how | success | median µs | p95 µs | mean frames "
                            + "(steps) |");
            System.out.println("|---|---|---|---:|---:|---:|---:|");
            for (SolverMethod method : new SolverMethod[] {SolverMethod.FABRIK, SolverMethod.CYCLIC_COORDINATE_DESCENT,
                SolverMethod.DAMPED_LEAST_SQUARES}) {
                for (Mode mode : new Mode[] {Mode.FRAMES, Mode.SOLVE}) {
                    snake(method, mode);
                }
            }
        }
    }

    private static void balls() {
        System.out.println("| chains | method | how | success | median µs | p95 µs | mean frames (steps) |");
        System.out.println("|---|---|---|---:|---:|---:|---:|");
        for (SolverMethod method : new SolverMethod[] {SolverMethod.FABRIK, SolverMethod.CYCLIC_COORDINATE_DESCENT,
            SolverMethod.DAMPED_LEAST_SQUARES, SolverMethod.SELECTIVELY_DAMPED_LEAST_SQUARES}) {
            for (Mode mode : Mode.values()) {
                run("10 balls, 45° cones", coned(10, 10), method, mode, new Random(42), 45);
            }
        }
        pass(100);
    }

    static JointSystem coned(int bones, double length) {
        Bone root = new Bone(Point3Df.ORIGIN, length, BallJoint.cone(45));
        Bone bone = root;
        for (int i = 1; i < bones; i++) {
            bone = new Bone(bone, length, BallJoint.cone(45));
        }
        return new JointSystem(root);
    }

    private static Point3Df[] targets(JointSystem chain, Random random, double degrees) {
        Point3Df[] targets = new Point3Df[TARGETS];
        for (int i = 0; i < TARGETS; i++) {
            for (Bone bone : chain.getBones()) {
                double swing = Math.toRadians(degrees) * Math.sqrt(random.nextDouble());
                double azimuth = 2 * Math.PI * random.nextDouble();
                bone.setJointRotation(new Quaternion(Vector3f.of(0, Math.cos(azimuth), Math.sin(azimuth)),
                        (float) swing));
            }
            targets[i] = chain.getEndEffectorPos();
        }
        return targets;
    }

    /**
     * How a target is solved: frames of {@code moveToTarget()} with the default step clamp or none, or {@code solve()}.
     */
    private enum Mode {
        FRAMES("frames, 10% of the reach a frame (default)"),
        UNCLAMPED_FRAMES("frames, no step clamp"),
        SOLVE("solve()");

        final String label;

        Mode(String label) {
            this.label = label;
        }
    }

    private static void run(String label, JointSystem chain, SolverMethod method, Mode mode, Random random,
                            double degrees) {
        measure(label, chain, targets(chain, random, degrees), method, mode, 1e-4 * chain.getMaxReach());
    }

    /** The snake, from straight, toward the forward kinematics of random values within its ±90° limits. */
    private static void snake(SolverMethod method, Mode mode) {
        JointSystem snake = Robots.snake();
        Random random = new Random(42);
        Point3Df[] targets = new Point3Df[TARGETS];
        double[] values = new double[snake.getNumJoints()];
        for (int i = 0; i < TARGETS; i++) {
            for (int j = 0; j < values.length; j++) {
                values[j] = Math.toRadians(-90 + 180 * random.nextDouble());
            }
            snake.setJointValues(values);
            targets[i] = snake.getEndEffectorPos();
        }
        measure("snake", snake, targets, method, mode, 1e-4);
    }

    /**
     * Solves every target from the zero pose by {@code method} and {@code mode}, after the warm-up
     * passes, and prints a row: success (checked again from the end effector, not taken from the
     * loop), median and p95 time, mean frames.
     */
    private static void measure(String label, JointSystem chain, Point3Df[] targets, SolverMethod method, Mode mode,
                                double tolerance) {
        chain.setMethod(method);
        chain.setTolerance(tolerance);
        chain.setMaxStepFraction(mode == Mode.UNCLAMPED_FRAMES ? 10 : 0.1);
        double[] zeros = new double[chain.getNumJoints()];
        for (int pass = 0; pass < WARM_UP_PASSES; pass++) {
            for (Point3Df target : targets) {
                solve(chain, zeros, target, mode);
            }
        }
        long[] times = new long[targets.length];
        int success = 0;
        long frames = 0;
        for (int i = 0; i < targets.length; i++) {
            long start = System.nanoTime();
            frames += solve(chain, zeros, targets[i], mode);
            times[i] = System.nanoTime() - start;
            if (chain.getEndEffectorPos().distance(targets[i]) <= tolerance) {
                success++;
            }
        }
        Arrays.sort(times);
        System.out.printf(Locale.ROOT, "| %s | %s | %s | %.1f%% | %.1f | %.1f | %.1f |%n", label, method, mode.label,
                100.0 * success / targets.length, times[targets.length / 2] / 1e3,
                times[targets.length * 95 / 100] / 1e3, (double) frames / targets.length);
    }

    /** Frames from {@code start} until REACHED or at rest, or one {@code solve()}; the frames (or steps) taken. */
    private static int solve(JointSystem chain, double[] start, Point3Df target, Mode mode) {
        chain.setJointValues(start);
        chain.setDesiredEndEffectorPos(target);
        if (mode == Mode.SOLVE) {
            return chain.solve().iterations();
        }
        for (int frame = 1; frame <= MAX_FRAMES; frame++) {
            if (chain.moveToTarget() != StepStatus.MOVING) {
                return frame;
            }
        }
        return MAX_FRAMES;
    }

    /**
     * One FABRIK frame of a chain of {@code bones} coned balls chasing a target that circles faster than it follows.
     */
    private static void pass(int bones) {
        JointSystem chain = coned(bones, 1);
        chain.setMethod(SolverMethod.FABRIK);
        float radius = chain.getMaxReach() * 0.5f;
        Point3Df[] orbit = new Point3Df[64];
        for (int i = 0; i < orbit.length; i++) {
            double phase = 2 * Math.PI * i / orbit.length;
            orbit[i] = new Point3Df((float) (radius * Math.cos(phase)), radius * 0.3f, (float) (radius
                    * Math.sin(phase)));
        }
        com.sun.management.ThreadMXBean threads = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        long thread = Thread.currentThread().getId();
        int frames = 200_000;
        for (int i = 0; i < frames; i++) {
            chain.setDesiredEndEffectorPos(orbit[i & 63]);
            chain.moveToTarget();
        }
        long bytes = threads.getThreadAllocatedBytes(thread);
        long start = System.nanoTime();
        for (int i = 0; i < frames; i++) {
            chain.setDesiredEndEffectorPos(orbit[i & 63]);
            chain.moveToTarget();
        }
        long took = System.nanoTime() - start;
        bytes = threads.getThreadAllocatedBytes(thread) - bytes;
        System.out.printf(Locale.ROOT, "%nOne FABRIK frame of %d coned balls (300 values), chasing a circling target: "
                + "%.2f µs, %.1f bytes a frame%n", bones, took / 1e3 / frames, (double) bytes / frames);
    }

}
