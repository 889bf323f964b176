package io.github.iksolver.benchmark;

import io.github.iksolver.ik.CenterOfMassGoal;
import io.github.iksolver.ik.Goal;
import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.RobotBase;
import io.github.iksolver.ik.UrdfRobot;
import io.github.iksolver.testing.Robots;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Whole-body solves on a floating base, as legged robots and humanoids are driven: from the
 * robot's standing pose (its SRDF's group state), the contacts held where they stand (pose goals
 * at priority 0), the other effectors posed (priority 1), and balance (the centre of mass's ground
 * projection inside the support polygon: the held contacts' rectangles, or their points, at
 * priority 0). Targets are made by forward kinematics of configurations that hold the contacts
 * (made by solving for the contacts with the base moved up to ±5 cm and ±0.1 rad and the other
 * limbs drawn within ±1 rad of standing), kept only where the centre of mass lies at least 1 cm
 * inside the polygon. Success: every goal within 1e-4 m and 1e-3 rad by an independent
 * evaluation, the centre of mass inside the polygon, the joints within their limits, at most 5 ms.
 * Then the same from farther starts: joints ±1 rad and the base ±10 cm / ±0.2 rad from standing.
 *
 * <pre>mvn -q -P benchmark -DskipTests test -Dbenchmark.main=io.github.iksolver.benchmark.WholeBodyBenchmark \
 *     -Dbenchmark.include="FILE SRDF STATE HELD,HELD PLACED,PLACED LENGTH WIDTH; ..."</pre>
 *
 * {@code LENGTH WIDTH}: each held contact's rectangle on the ground in metres (0 0 for point feet).
 * {@code -Dgaze="LINK ax,ay,az"}: that link (a head) also gazes, beside the placed effectors and
 * at their priority, at the point 2 m along its axis {@code a} in the configuration that made the
 * target (so every gaze can be met); the link becomes a tip beside the robot's default ones, where
 * it is not one of them.
 */
public final class WholeBodyBenchmark {
    private static final int TARGETS = Integer.getInteger("targets", 1_000);
    private static final long BUDGET_NANOS = 5_000_000;
    private static final int WARM_UP_PASSES = Integer.getInteger("warmup", 10);
    private static final double MARGIN = 0.01;

    private WholeBodyBenchmark() {
    }

    public static void main(String[] args) throws IOException {
        System.out.println("| robot | values | held, placed | start | success | median µs | p95 µs | p99 µs "
                + "| max µs |");
        System.out.println("|---|---:|---|---|---:|---:|---:|---:|---:|");
        for (String spec : String.join(" ", args).split(";")) {
            String[] words = spec.trim().split("\\s+");
            if (words.length < 7) {
                continue;
            }
            run(Path.of(words[0]), Path.of(words[1]), words[2], words[3].split(","), words[4].split(","),
                    Double.parseDouble(words[5]), Double.parseDouble(words[6]));
        }
    }

    private static void run(Path file, Path srdf, String state, String[] held, String[] placed, double length,
            double width) throws IOException {
        String[] gaze = System.getProperty("gaze", "").isBlank() ? null : System.getProperty("gaze").trim().split(
                "\\s+");
        UrdfRobot description = UrdfRobot.read(file);
        JointSystem robot = description.newJointSystem(RobotBase.FLOATING);
        if (gaze != null) {
            List<String> tips = new ArrayList<>(robot.getEndEffectorNames());
            if (!tips.contains(gaze[0])) {
                tips.add(gaze[0]);
            }
            robot = description.newJointSystem(RobotBase.FLOATING, description.getRootLinks().get(0),
                    tips.toArray(new String[0]));
        }
        IkSolver solver = robot.newSolver();
        List<String> tips = solver.getEffectorNames();
        double[] standing = standing(solver, Files.readString(srdf), state);
        int[] heldTips = indices(tips, held);
        int[] placedTips = indices(tips, placed);
        Goal[] contacts = new Goal[tips.size()];
        boolean points = length == 0 && width == 0;
        for (int k : heldTips) {
            contacts[k] = goalOf(solver, standing, k, points);
        }
        double[] polygon = supportPolygon(solver, standing, heldTips, length, width);
        CenterOfMassGoal balance = CenterOfMassGoal.inside(polygon).withTolerance(1e-6)
                .withPriority(Integer.getInteger("balancePriority", 1));

        Random random = new Random(42);
        List<Goal[]> targets = new ArrayList<>();
        List<double[]> makers = new ArrayList<>();
        IkSolver maker = robot.newSolver();
        double[] made = new double[standing.length];
        int tries = 0;
        while (targets.size() < TARGETS && tries++ < 50 * TARGETS) {
            if (!holdingConfiguration(maker, standing, contacts, random, made)
                    || inset(maker, made, balance) < MARGIN) {
                continue;
            }
            Goal[] goals = contacts.clone();
            for (int k : placedTips) {
                goals[k] = goalOf(maker, made, k, points).withPriority(Integer.getInteger("placedPriority", 2));
            }
            if (gaze != null) {
                int k = tips.indexOf(gaze[0]);
                double[] axis = Arrays.stream(gaze[1].split(",")).mapToDouble(Double::parseDouble).toArray();
                goals[k] = gazeOf(maker, made, k, axis).withPriority(Integer.getInteger("placedPriority", 2));
            }
            targets.add(goals);
            makers.add(made.clone());
        }
        if (!Boolean.getBoolean("unbalanced")) {
            solver.setCenterOfMassGoal(balance);
        }
        String label = file.getFileName().toString();
        String kinds = held.length + " held, " + placed.length + " placed" + (gaze != null ? ", 1 gazing" : "");
        measure(label, kinds, "standing", solver, targets, i -> standing, balance);
        Random far = new Random(43);
        double[][] starts = new double[targets.size()][];
        for (int i = 0; i < starts.length; i++) {
            starts[i] = perturbed(solver, standing, far, 1, 0.1, 0.2);
        }
        measure(label, kinds, "farther", solver, targets, i -> starts[i], balance);
        String export = System.getProperty("export");
        if (export != null && gaze != null) {
            throw new IllegalArgumentException("the peers' protocol has no gaze: export without -Dgaze");
        }
        if (export != null) {
            export(Path.of(export).resolve(label + ".txt"), solver, tips, held, placed, points,
                    balance.getSupportPolygon(), standing, starts, makers);
        }
    }

    /**
     * Writes the protocol for a peer's harness, in plain lines: the tips held and placed, the
     * polygon, and per target the goals' poses (x y z qw qx qy qz) and both starts (the base's pose,
     * then each joint by name).
     */
    private static void export(Path file, IkSolver solver, List<String> tips, String[] held, String[] placed,
            boolean points, double[] polygon, double[] standing, double[][] farther, List<double[]> made)
            throws IOException {
        StringBuilder out = new StringBuilder();
        out.append("held ").append(String.join(" ", held)).append('\n');
        out.append("placed ").append(String.join(" ", placed)).append('\n');
        out.append("points ").append(points).append('\n');
        out.append("polygon");
        for (double v : polygon) {
            out.append(' ').append(v);
        }
        out.append('\n');
        List<String> names = solver.getJointNames();
        out.append("joints ").append(String.join(" ", names.subList(6, names.size()))).append('\n');
        for (int i = 0; i < made.size(); i++) {
            out.append("target ").append(i).append('\n');
            for (String tip : held) {
                pose(out, "goal " + tip, solver, standing, tips.indexOf(tip));
            }
            for (String tip : placed) {
                pose(out, "goal " + tip, solver, made.get(i), tips.indexOf(tip));
            }
            start(out, "standing", standing);
            start(out, "farther", farther[i]);
        }
        Files.writeString(file, out);
    }

    private static void pose(StringBuilder out, String label, IkSolver solver, double[] values, int k) {
        double[] p = new double[3];
        double[] q = new double[4];
        solver.getEndEffectorPosition(values, k, p);
        solver.getEndEffectorOrientation(values, k, q);
        out.append(label).append(' ').append(p[0]).append(' ').append(p[1]).append(' ').append(p[2]);
        for (double v : q) {
            out.append(' ').append(v);
        }
        out.append('\n');
    }

    /** A start: the base's position and unit quaternion (from its rotation vector), then the joints. */
    private static void start(StringBuilder out, String label, double[] values) {
        double angle = Math.sqrt(values[3] * values[3] + values[4] * values[4] + values[5] * values[5]);
        double scale = angle > 0 ? Math.sin(angle / 2) / angle : 0.5;
        out.append(label).append(' ').append(values[0]).append(' ').append(values[1]).append(' ').append(values[2])
                .append(' ').append(Math.cos(angle / 2)).append(' ').append(values[3] * scale).append(' ')
                .append(values[4] * scale).append(' ').append(values[5] * scale);
        for (int j = 6; j < values.length; j++) {
            out.append(' ').append(values[j]);
        }
        out.append('\n');
    }

    private interface Starts {
        double[] start(int i);
    }

    private static void measure(String label, String kinds, String startKind, IkSolver solver, List<Goal[]> targets,
            Starts starts, CenterOfMassGoal balance) {
        int count = targets.size();
        double[] out = new double[solver.getNumJoints()];
        for (int pass = 0; pass < WARM_UP_PASSES; pass++) {
            for (int i = 0; i < count; i++) {
                solver.solve(starts.start(i), targets.get(i), out);
            }
        }
        long[] times = new long[count];
        int successes = 0;
        int late = 0;
        int missed = 0;
        int unbalanced = 0;
        long steps = 0;
        long restarts = 0;
        for (int i = 0; i < count; i++) {
            double[] start = starts.start(i);
            long begin = System.nanoTime();
            solver.solve(start, targets.get(i), out);
            times[i] = System.nanoTime() - begin;
            steps += solver.getIterations();
            restarts += solver.getRestarts();
            boolean met = TreeBenchmark.succeeded(solver, targets.get(i), out);
            boolean balanced = inset(solver, out, balance) >= -1e-6;
            late += times[i] > BUDGET_NANOS ? 1 : 0;
            missed += met ? 0 : 1;
            unbalanced += balanced ? 0 : 1;
            if (times[i] <= BUDGET_NANOS && met && balanced) {
                successes++;
            }
        }
        if (Boolean.getBoolean("failures")) {
            System.out.println("late " + late + ", goals missed " + missed + ", centre outside " + unbalanced
                    + ", steps a solve " + (double) steps / count + ", restarts " + restarts);
        }
        Arrays.sort(times);
        System.out.printf(Locale.ROOT, "| %s | %d | %s | %s | %d of %d (%.2f%%) | %.1f | %.1f | %.1f | %.0f |%n", label,
                out.length, kinds, startKind, successes, count, 100.0 * successes / count, times[count / 2] / 1e3,
                times[count * 95 / 100] / 1e3, times[count * 99 / 100] / 1e3, times[count - 1] / 1e3);
    }

    /** A configuration that holds the contacts: the base and the placed limbs drawn, the held limbs solved. */
    private static boolean holdingConfiguration(IkSolver maker, double[] standing, Goal[] contacts, Random random,
            double[] out) {
        double[] start = perturbed(maker, standing, random, 1, 0.05, 0.1);
        return maker.solve(start, contacts, out) == IkSolver.Status.SOLVED;
    }

    /** Standing, each joint moved up to {@code joints} rad (within its limits), the base up to the given amounts. */
    private static double[] perturbed(IkSolver solver, double[] standing, Random random, double joints,
            double metres, double radians) {
        double[] values = standing.clone();
        for (int j = 0; j < values.length; j++) {
            double range = j < 3 ? metres : j < 6 ? radians : joints;
            double v = values[j] + range * (2 * random.nextDouble() - 1);
            values[j] = Math.max(solver.getMinValue(j), Math.min(solver.getMaxValue(j), v));
        }
        return values;
    }

    /** How far the centre of mass's projection lies inside the balance goal's polygon (negative outside). */
    private static double inset(IkSolver solver, double[] values, CenterOfMassGoal balance) {
        double[] centre = new double[3];
        solver.getCenterOfMass(values, centre);
        return balance.distanceInside(centre[0], centre[1]);
    }

    private static double[] supportPolygon(IkSolver solver, double[] values, int[] held, double length,
            double width) {
        double[] corners = new double[8 * held.length];
        double[] position = new double[3];
        int c = 0;
        for (int k : held) {
            solver.getEndEffectorPosition(values, k, position);
            for (int sx = -1; sx <= 1; sx += 2) {
                for (int sy = -1; sy <= 1; sy += 2) {
                    corners[c++] = position[0] + sx * length / 2;
                    corners[c++] = position[1] + sy * width / 2;
                }
            }
        }
        return corners;
    }

    /** Effector {@code k}'s gaze along its own {@code axis} at the point 2 m along it, at {@code values}. */
    private static Goal gazeOf(IkSolver solver, double[] values, int k, double[] axis) {
        double[] p = new double[3];
        solver.getEndEffectorPosition(values, k, p);
        double[] along = Robots.axisInWorld(solver, values, k, axis);
        double length = Math.sqrt(along[0] * along[0] + along[1] * along[1] + along[2] * along[2]);
        return Goal.gaze(p[0] + 2 * along[0] / length, p[1] + 2 * along[1] / length, p[2] + 2 * along[2] / length,
                axis[0], axis[1], axis[2]);
    }

    /** Effector {@code k}'s pose at {@code values}, or its position alone for a point foot. */
    private static Goal goalOf(IkSolver solver, double[] values, int k, boolean point) {
        if (!point) {
            return solver.poseGoal(values, k);
        }
        double[] p = new double[3];
        solver.getEndEffectorPosition(values, k, p);
        return Goal.position(p[0], p[1], p[2]);
    }

    private static int[] indices(List<String> tips, String[] names) {
        int[] indices = new int[names.length];
        for (int i = 0; i < names.length; i++) {
            indices[i] = tips.indexOf(names[i]);
            if (indices[i] < 0) {
                throw new IllegalArgumentException("no tip " + names[i] + " among " + tips);
            }
        }
        return indices;
    }

    /**
     * The SRDF group state's values: its {@code root_joint} ({@code x y z qx qy qz qw}) as the
     * floating base's position and rotation vector, each named joint's value; 0 for the rest.
     */
    private static double[] standing(IkSolver solver, String srdf, String state) {
        Matcher group = Pattern.compile("<group_state\\s+name=\"" + Pattern.quote(state)
                + "\"[^>]*>(.*?)</group_state>", Pattern.DOTALL).matcher(srdf);
        if (!group.find()) {
            throw new IllegalArgumentException("no group_state " + state);
        }
        double[] values = new double[solver.getNumJoints()];
        List<String> names = solver.getJointNames();
        Matcher joint = Pattern.compile("<joint\\s+name=\"([^\"]+)\"\\s+value=\"([^\"]+)\"").matcher(group.group(1));
        while (joint.find()) {
            String[] numbers = joint.group(2).trim().split("\\s+");
            if (numbers.length == 7) {
                double qx = Double.parseDouble(numbers[3]);
                double qy = Double.parseDouble(numbers[4]);
                double qz = Double.parseDouble(numbers[5]);
                double qw = Double.parseDouble(numbers[6]);
                double sine = Math.sqrt(qx * qx + qy * qy + qz * qz);
                double angle = 2 * Math.atan2(sine, qw);
                double scale = sine > 0 ? angle / sine : 0;
                values[0] = Double.parseDouble(numbers[0]);
                values[1] = Double.parseDouble(numbers[1]);
                values[2] = Double.parseDouble(numbers[2]);
                values[3] = qx * scale;
                values[4] = qy * scale;
                values[5] = qz * scale;
            } else if (names.contains(joint.group(1))) {
                values[names.indexOf(joint.group(1))] = Double.parseDouble(numbers[0]);
            }
        }
        for (int j = 6; j < values.length; j++) {
            values[j] = Math.max(solver.getMinValue(j), Math.min(solver.getMaxValue(j), values[j]));
        }
        return values;
    }
}
