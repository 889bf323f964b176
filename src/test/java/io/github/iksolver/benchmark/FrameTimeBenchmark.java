package io.github.iksolver.benchmark;

import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.StepStatus;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.RandomChains;
import io.github.iksolver.testing.Robots;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Random;

/**
 * How long one frame of the main loop takes, as the manual uses it: {@code moveToTarget()} once a
 * frame, sequences of targets each set where the last one left the arm, reachable and out of
 * reach. Per chain: the targets reached, the mean, 99th-percentile and worst frame, warm (the
 * last of {@link #WARM_PASSES} passes after the first), the worst of each frame's least time over
 * the warm passes (its own cost: every pass does the same work), the worst frame of the first,
 * cold pass, whether every pass took the same frames (the loop is work-bounded, so they must),
 * and the bytes the frames allocated, a frame.
 *
 * <pre>mvn -q -P benchmark -DskipTests test -Dbenchmark.main=io.github.iksolver.benchmark.FrameTimeBenchmark</pre>
 *
 * An argument selects the scenarios whose name contains it; {@code -Dframes.large=false} leaves out
 * the 1,000- and 10,000-joint robots.
 */
public final class FrameTimeBenchmark {
    /** Frames a target gets before the next one is set. */
    static final int MAX_FRAMES = 600;
    /** Passes over a scenario after the cold one; the last is reported as warm ({@code -Dframes.warmup}). */
    static final int WARM_PASSES = Integer.getInteger("frames.warmup", 5);

    private FrameTimeBenchmark() {
    }

    /**
     * A chain and its targets.
     *
     * @param unreachable which targets lie out of reach (a reachable one counts as met within 1e-3 of the reach)
     */
    record Scenario(String name, JointSystem system, List<Point3Df> targets, boolean[] unreachable) {
    }

    public static void main(String[] args) throws IOException {
        String only = args.length > 0 && !args[0].startsWith("io.github") ? args[0] : "";
        boolean large = Boolean.parseBoolean(System.getProperty("frames.large", "true"));
        Path folder = Files.createTempDirectory("frame-time");
        List<Scenario> scenarios = new ArrayList<>();
        long seed = 20261218L;
        for (int bones : new int[] {3, 10, 30, 60, 100}) {
            scenarios.add(boneChain(bones + " bones, unreachable", bones, new Random(seed + bones), 40, 1.0));
        }
        for (int bones : new int[] {3, 10, 100, 1000}) {
            scenarios.add(boneChain(bones + " bones, reachable", bones, new Random(seed + 2 * bones), 40, 0.0));
            scenarios.add(boneChain(bones + " bones, mixed", bones, new Random(seed + 3 * bones), 40, 0.5));
        }
        if (large) {
            scenarios.add(urdfChain(folder, "1,000-joint planar URDF, out of its plane", 1000, true,
                    new Random(seed + 7), 4));
            scenarios.add(urdfChain(folder, "10,000-joint URDF chain, unreachable", 10_000, false,
                    new Random(seed + 8), 2));
        }
        System.out.println(
                "| chain | targets | reachable met | frames | mean frame | p99 frame | worst frame | worst frame, "
                        + "least over the warm passes | worst frame cold | same frames cold | bytes a frame |");
        System.out.println("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|");
        for (Scenario scenario : scenarios) {
            if (!scenario.name().contains(only)) {
                continue;
            }
            double[] start = scenario.system().getJointValues();
            Run cold = run(scenario);
            Run warm = cold;
            // Every pass does the same work frame by frame, so a frame's least time over the warm
            // passes is its own cost, with the machine's and the JIT's pauses left out.
            long[] least = null;
            boolean same = true;
            for (int pass = 0; pass < WARM_PASSES; pass++) {
                scenario.system().setJointValues(start);
                warm = run(scenario);
                same &= Arrays.equals(cold.perTarget, warm.perTarget);
                if (least == null) {
                    least = Arrays.copyOf(warm.times, warm.frames);
                } else {
                    for (int f = 0; f < Math.min(least.length, warm.frames); f++) {
                        least[f] = Math.min(least[f], warm.times[f]);
                    }
                }
            }
            long leastWorst = 0;
            for (long t : least == null ? new long[0] : least) {
                leastWorst = Math.max(leastWorst, t);
            }
            if (Boolean.getBoolean("frames.trace")) {
                System.out.println("worst frames at " + cold.worstFrame + " (cold), " + warm.worstFrame + " (warm)");
            }
            long[] times = Arrays.copyOf(warm.times, warm.frames);
            Arrays.sort(times);
            long sum = 0;
            for (long t : times) {
                sum += t;
            }
            int reachable = 0;
            for (boolean u : scenario.unreachable()) {
                reachable += u ? 0 : 1;
            }
            System.out.printf(Locale.ROOT,
                    "| %s | %d | %d of %d | %d | %.3f ms | %.3f ms | %.3f ms | %.3f ms | %.3f ms | %s | %.1f |%n",
                    scenario.name(), scenario.targets().size(), warm.met, reachable, warm.frames,
                    sum / 1e6 / times.length,
                            times[(int) Math.min(times.length - 1, Math.ceil(0.99 * times.length) - 1)] / 1e6,
                    times[times.length - 1] / 1e6, leastWorst / 1e6, cold.worst / 1e6, same,
                    (double) warm.allocated / warm.frames);
        }
    }

    /** One pass over a scenario's targets. */
    static final class Run {
        long[] times = new long[1024];
        int frames;
        int met;
        long worst;
        int worstFrame;
        /** Bytes allocated by the frames themselves. */
        long allocated;
        int[] perTarget;
    }

    static Run run(Scenario scenario) {
        JointSystem system = scenario.system();
        Run run = new Run();
        run.perTarget = new int[scenario.targets().size()];
        double reach = system.getMaxReach();
        com.sun.management.ThreadMXBean threads = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        for (int i = 0; i < scenario.targets().size(); i++) {
            system.setDesiredEndEffectorPos(scenario.targets().get(i));
            int f = 0;
            StepStatus status = StepStatus.MOVING;
            int restingFrames = 0;
            while (f < MAX_FRAMES && restingFrames < 3) {
                long allocatedBefore = threads.getCurrentThreadAllocatedBytes();
                long begin = System.nanoTime();
                status = system.moveToTarget();
                long took = System.nanoTime() - begin;
                run.allocated += threads.getCurrentThreadAllocatedBytes() - allocatedBefore;
                if (run.frames == run.times.length) {
                    run.times = Arrays.copyOf(run.times, 2 * run.frames);
                }
                run.times[run.frames++] = took;
                if (took > run.worst) {
                    run.worst = took;
                    run.worstFrame = run.frames - 1;
                }
                f++;
                if (status == StepStatus.REACHED || system.getError() <= 1e-3 * reach) {
                    if (!scenario.unreachable()[i]) {
                        run.met++;
                    }
                    break;
                }
                restingFrames = status == StepStatus.UNREACHABLE ? restingFrames + 1 : 0;
            }
            run.perTarget[i] = f;
        }
        return run;
    }

    /**
     * A chain of unit bones whose axes alternate +Y and +Z, each within ±90°, and {@code count}
     * targets: a share {@code unreachableShare} at 1.5 times the reach in a random direction, the
     * rest the tip at random angles within the limits.
     */
    static Scenario boneChain(String name, int bones, Random random, int count, double unreachableShare) {
        JointSystem system = Robots.alternatingHinges(bones, 1, Vector3f.UNIT_Y, Vector3f.UNIT_Z);
        List<Point3Df> targets = new ArrayList<>();
        boolean[] unreachable = new boolean[count];
        double[] angles = new double[bones];
        for (int t = 0; t < count; t++) {
            unreachable[t] = random.nextDouble() < unreachableShare;
            if (unreachable[t]) {
                targets.add(RandomChains.direction(random, 1.5 * system.getMaxReach()));
            } else {
                for (int j = 0; j < bones; j++) {
                    angles[j] = (random.nextDouble() * 2 - 1) * Math.PI / 2;
                }
                system.setJointValues(angles);
                targets.add(system.getEndEffectorPos());
            }
        }
        system.setJointValues(new double[bones]);
        return new Scenario(name, system, targets, unreachable);
    }

    /**
     * A URDF chain of {@code joints} revolute joints 0.01 apart along x: all about z (planar, its
     * targets then off the plane, reachable in it) or alternating y and z (its targets beyond reach).
     */
    static Scenario urdfChain(Path folder, String name, int joints, boolean planar, Random random, int count) {
        StringBuilder text = new StringBuilder(
                "<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n<link name=\"l0\"/>\n");
        for (int j = 1; j <= joints; j++) {
            String axis = planar || j % 2 == 0 ? "0 0 1" : "0 1 0";
            text.append("<link name=\"l").append(j).append("\"/>\n<joint name=\"j").append(j)
                    .append("\" type=\"revolute\"><parent link=\"l").append(j - 1).append("\"/><child link=\"l")
                    .append(j).append("\"/><origin xyz=\"0.01 0 0\"/><axis xyz=\"").append(axis)
                    .append("\"/><limit lower=\"-1.5708\" upper=\"1.5708\" effort=\"1\" velocity=\"1\"/></joint>\n");
        }
        text.append("<link name=\"tip\"/>\n<joint name=\"tip_joint\" type=\"fixed\"><parent link=\"l").append(joints)
                .append("\"/><child link=\"tip\"/><origin xyz=\"0.01 0 0\"/></joint>\n</robot>\n");
        Path file = folder.resolve("chain" + joints + ".urdf");
        try {
            Files.writeString(file, text);
            JointSystem system = JointSystem.fromUrdf(file, "l0", "tip");
            List<Point3Df> targets = new ArrayList<>();
            boolean[] unreachable = new boolean[count];
            double reach = system.getMaxReach();
            for (int t = 0; t < count; t++) {
                unreachable[t] = true;
                if (planar) {
                    Point3Df in = RandomChains.direction(random, 0.5 * reach);
                    targets.add(new Point3Df(in.getX(), in.getY(), (float) (0.2 * reach)));
                } else {
                    targets.add(RandomChains.direction(random, 1.5 * reach));
                }
            }
            return new Scenario(name, system, targets, unreachable);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
