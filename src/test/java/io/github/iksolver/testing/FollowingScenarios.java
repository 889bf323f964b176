package io.github.iksolver.testing;

import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.function.Consumer;

/**
 * The manual's main loop as users meet it: sequences of reachable targets, each set where the
 * previous one left the arm, one {@code moveToTarget()} a frame, at most {@link #MAX_FRAMES}
 * frames each; reached means within {@link #REACHED_FRACTION} of the reach. Shared by the tests
 * and the benchmark main, so that both measure the same thing.
 */
public final class FollowingScenarios {
    /** The frames a target gets. */
    public static final int MAX_FRAMES = 600;
    /** Reached: within this fraction of the reach. */
    public static final double REACHED_FRACTION = 1e-3;

    private FollowingScenarios() {
    }

    /**
     * One kind of chain with its targets.
     *
     * @param name what it is, for the tables
     * @param systems the chains; target {@code i} goes to {@code systems.get(i % systems.size())}
     * @param targets the targets, in order
     * @param fromRest whether each target starts from the chain's rest pose (all zeros) instead of where the last one
     *     left it
     */
    public record Scenario(String name, List<JointSystem> systems, List<Point3Df> targets, boolean fromRest) {
    }

    /**
     * What a loop did on a scenario.
     *
     * @param frames frames to reach each target, -1 where it did not within {@link #MAX_FRAMES}
     * @param maxDisplacement the largest end-effector move of one frame, as a fraction of the reach
     * @param maxJointTurn the largest change of one joint in one frame, in radians (the short way round)
     */
    public record Result(int[] frames, double[][] starts, double maxDisplacement, double maxJointTurn) {
        public int reached() {
            int count = 0;
            for (int f : frames) {
                count += f >= 0 ? 1 : 0;
            }
            return count;
        }

        /**
         * The mean frames to reach, over the targets that {@code among} also reached (all of them, for {@code among ==
         * null}).
         */
        public double meanFrames(Result among) {
            long sum = 0;
            int count = 0;
            for (int i = 0; i < frames.length; i++) {
                if (frames[i] >= 0 && (among == null || among.frames[i] >= 0)) {
                    sum += frames[i];
                    count++;
                }
            }
            return count == 0 ? Double.NaN : (double) sum / count;
        }
    }

    /**
     * The viewer's demo arm (2, 3, 2 about +Y), its joints unlimited or within ±180°, targets anywhere in its reach.
     */
    public static Scenario demoArm(Random random, int targets, boolean unlimited) {
        JointSystem arm = planarArm(new double[] {2, 3, 2}, unlimited ? Double.NaN : 180);
        return new Scenario(unlimited ? "demo arm, unlimited joints" : "demo arm, joints within ±180°", List.of(arm),
                targets(random, arm, targets, -Math.PI, Math.PI), false);
    }

    /** The manual's arm with its default limits [0°, 180°], targets from poses within them. */
    public static Scenario manualArm(Random random, int targets) {
        Bone root = new Bone(Point3Df.ORIGIN, 2, 0, Vector3f.UNIT_Y);
        new Bone(new Bone(root, 3, 0, Vector3f.UNIT_Y), 2, 0, Vector3f.UNIT_Y);
        JointSystem arm = new JointSystem(root);
        return new Scenario("manual arm, limits 0..180°", List.of(arm), targets(random, arm, targets, 0, Math.PI),
                false);
    }

    /** Random 3D chains of 4 to 10 bones with mixed axes and ±180° limits, {@code each} targets per chain. */
    public static Scenario randomChains(Random random, int chains, int each) {
        List<JointSystem> systems = new ArrayList<>();
        List<Point3Df> targets = new ArrayList<>();
        for (int c = 0; c < chains; c++) {
            systems.add(RandomChains.chain(random, 4 + random.nextInt(7)));
        }
        for (int t = 0; t < each; t++) {
            for (JointSystem system : systems) {
                targets.add(RandomChains.reachableTarget(random, system));
            }
        }
        return new Scenario("random 3D chains, 4-10 bones, ±180°", systems, targets, false);
    }

    /**
     * Straight planar chains of 3 to 8 bones (about +Y, within ±180°), each target on the chain's
     * own line (ahead or behind the root) at a reachable distance, from the straight rest pose.
     */
    public static Scenario straightChains(Random random, int chains, int each) {
        List<JointSystem> systems = new ArrayList<>();
        List<Point3Df> targets = new ArrayList<>();
        for (int c = 0; c < chains; c++) {
            double[] lengths = new double[3 + random.nextInt(6)];
            for (int i = 0; i < lengths.length; i++) {
                lengths[i] = 0.5 + random.nextDouble();
            }
            systems.add(planarArm(lengths, 180));
        }
        for (int t = 0; t < each; t++) {
            for (JointSystem system : systems) {
                // A distance the chain can reach: that of a random pose. The chain is planar and its
                // root turns all the way round, so every point at that distance in its plane is reachable.
                Point3Df any = RandomChains.reachableTarget(random, system);
                float distance = (float) any.distance(system.getRoot().getJointPos());
                targets.add(new Point3Df(random.nextBoolean() ? distance : -distance, 0, 0));
            }
        }
        return new Scenario("straight chains aimed along their own line", systems, targets, true);
    }

    /** A chain along +X of bones about +Y with the given lengths, each within ±{@code limit}° (unlimited for NaN). */
    public static JointSystem planarArm(double[] lengths, double limit) {
        Bone root = new Bone(Point3Df.ORIGIN, lengths[0], 0, Vector3f.UNIT_Y);
        Bone last = root;
        for (int i = 1; i < lengths.length; i++) {
            last = new Bone(last, lengths[i], 0, Vector3f.UNIT_Y);
        }
        JointSystem system = new JointSystem(root);
        for (Bone bone : system.getBones()) {
            if (Double.isNaN(limit)) {
                bone.setUnlimited();
            } else {
                bone.setAngleConstraint(-limit, limit);
            }
        }
        return system;
    }

    private static List<Point3Df> targets(Random random, JointSystem arm, int count, double low, double high) {
        List<Point3Df> targets = new ArrayList<>();
        double[] angles = new double[arm.getNumJoints()];
        for (int t = 0; t < count; t++) {
            for (int j = 0; j < angles.length; j++) {
                angles[j] = low + (high - low) * random.nextDouble();
            }
            arm.setJointValues(angles);
            targets.add(arm.getEndEffectorPos());
        }
        arm.setJointValues(new double[angles.length]);
        return targets;
    }

    /**
     * Runs {@code frame} (one frame of a loop) on every target of the scenario, in order, from the chains' current
     * poses.
     */
    public static Result run(Scenario scenario, Consumer<JointSystem> frame) {
        return run(scenario, frame, null);
    }

    /**
     * Runs {@code frame} on every target of the scenario, each from the pose it started from in
     * {@code earlier}: two loops compared on the same starts and targets.
     */
    public static Result replay(Scenario scenario, Result earlier, Consumer<JointSystem> frame) {
        return run(scenario, frame, earlier.starts());
    }

    private static Result run(Scenario scenario, Consumer<JointSystem> frame, double[][] given) {
        int[] frames = new int[scenario.targets().size()];
        double[][] starts = new double[frames.length][];
        double maxDisplacement = 0;
        double maxTurn = 0;
        for (int i = 0; i < frames.length; i++) {
            JointSystem system = scenario.systems().get(i % scenario.systems().size());
            if (given != null) {
                system.setJointValues(given[i]);
            } else if (scenario.fromRest()) {
                system.setJointValues(new double[system.getNumJoints()]);
            }
            starts[i] = system.getJointValues();
            double reach = system.getMaxReach();
            system.setDesiredEndEffectorPos(scenario.targets().get(i));
            frames[i] = -1;
            for (int f = 1; f <= MAX_FRAMES; f++) {
                Point3Df before = system.getEndEffectorPos();
                double[] valuesBefore = system.getJointValues();
                frame.accept(system);
                maxDisplacement = Math.max(maxDisplacement, system.getEndEffectorPos().distance(before) / reach);
                double[] valuesAfter = system.getJointValues();
                for (int j = 0; j < valuesAfter.length; j++) {
                    maxTurn = Math.max(maxTurn,
                            Math.abs(Math.IEEEremainder(valuesAfter[j] - valuesBefore[j], 2 * Math.PI)));
                }
                if (system.getError() <= REACHED_FRACTION * reach) {
                    frames[i] = f;
                    break;
                }
            }
        }
        return new Result(frames, starts, maxDisplacement, maxTurn);
    }
}
