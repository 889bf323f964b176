package io.github.iksolver.testing;

import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.math.Vector3f;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Random;

/** The robots the tests and benchmarks use: the shipped URDFs and a 100-joint snake. */
public final class Robots {
    private Robots() {
    }

    /** A shipped URDF under {@code src/test/resources/robots}. */
    public static Path urdf(String name) {
        try {
            return Path.of(Robots.class.getResource("/robots/" + name + ".urdf").toURI());
        } catch (URISyntaxException | NullPointerException e) {
            throw new IllegalStateException("no shipped robot " + name, e);
        }
    }

    /** The meshed test robot (written by src/test/scripts/meshed-arm.py): its URDF, in its package folder. */
    public static Path meshedArm() {
        try {
            return Path.of(Robots.class.getResource("/robots/meshed_arm/urdf/meshed_arm.urdf").toURI());
        } catch (URISyntaxException | NullPointerException e) {
            throw new IllegalStateException("no shipped meshed_arm", e);
        }
    }

    public static JointSystem ur5() {
        return load("ur5", "base_link", "ee_link");
    }

    public static JointSystem panda() {
        return load("panda", "panda_link0", "panda_link8");
    }

    public static JointSystem iiwa14() {
        return load("iiwa14", "iiwa_link_0", "iiwa_link_ee");
    }

    /** The shipped five-finger hand: fingertips ff, mf, rf, lf and th, below the forearm. */
    public static JointSystem hand() {
        return load("hand", "forearm", "ff_tip", "mf_tip", "rf_tip", "lf_tip", "th_tip");
    }

    /** The shipped two-armed robot: a turning torso and two Panda arms. */
    public static JointSystem twoArms() {
        return load("two_arms", "base", "left_hand", "right_hand");
    }

    /** The shipped humanoid, pelvis fixed: hands and soles. */
    public static JointSystem humanoid() {
        return load("humanoid", "pelvis", "left_hand", "right_hand", "left_sole", "right_sole");
    }

    private static JointSystem load(String name, String base, String... tips) {
        try {
            return JointSystem.fromUrdf(urdf(name), base, tips);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * A random tree of {@code joints} bones of 0.1 m with {@code effectors} end effectors: each
     * effector's branch leaves a random joint that is not yet an end, and the bones are made in
     * depth-first order. Axes alternate z and y; every joint within ±90°.
     */
    public static JointSystem randomTree(Random random, int joints, int effectors) {
        int[] parent = new int[joints];
        boolean[] leaf = new boolean[joints];
        parent[0] = -1;
        int made = 1;
        for (int b = 0; b < effectors; b++) {
            int length = (joints - 1) / effectors + (b < (joints - 1) % effectors ? 1 : 0);
            int from;
            do {
                from = random.nextInt(made);
            } while (leaf[from]);
            for (int i = 0; i < length; i++) {
                parent[made] = from;
                from = made++;
            }
            leaf[from] = true;
        }
        java.util.List<java.util.List<Integer>> children = new java.util.ArrayList<>();
        for (int j = 0; j < joints; j++) {
            children.add(new java.util.ArrayList<>());
        }
        for (int j = 1; j < joints; j++) {
            children.get(parent[j]).add(j);
        }
        Bone[] bones = new Bone[joints];
        java.util.ArrayDeque<Integer> stack = new java.util.ArrayDeque<>();
        stack.push(0);
        while (!stack.isEmpty()) {
            int j = stack.pop();
            Vector3f axis = j % 2 == 0 ? Vector3f.UNIT_Z : Vector3f.UNIT_Y;
            bones[j] = j == 0 ? new Bone(Point3Df.ORIGIN, 0.1, 0, axis) : new Bone(bones[parent[j]], 0.1, 0, axis);
            bones[j].setAngleConstraint(-90, 90);
            java.util.List<Integer> below = children.get(j);
            for (int c = below.size() - 1; c >= 0; c--) {
                stack.push(below.get(c));
            }
        }
        return new JointSystem(bones[0]);
    }

    /**
     * A fixed base with {@code arms} arms of 3 to 5 revolute joints each (random axes and offsets
     * of 0.05 to 0.15 m, limits ±120°), each arm's last link an end effector: a tree whose
     * branches share no joint, written to {@code folder/forest.urdf}.
     */
    public static JointSystem forest(Path folder, Random random, int arms) throws IOException {
        StringBuilder text = new StringBuilder(
                "<?xml version=\"1.0\"?>\n<robot name=\"forest\">\n<link name=\"base\"/>\n");
        String[] tips = new String[arms];
        for (int a = 0; a < arms; a++) {
            String parent = "base";
            int joints = 3 + random.nextInt(3);
            for (int j = 0; j < joints; j++) {
                String link = "arm" + a + "_link" + j;
                double x = j == 0 ? 0.2 * Math.cos(2 * Math.PI * a / arms) : 0.05 + 0.1 * random.nextDouble();
                double y = j == 0 ? 0.2 * Math.sin(2 * Math.PI * a / arms) : 0.05 * random.nextGaussian();
                double z = j == 0 ? 0 : 0.05 * random.nextGaussian();
                double[] axis = {random.nextGaussian(), random.nextGaussian(), random.nextGaussian()};
                text.append(String.format(Locale.ROOT,
                        "<link name=\"%s\"/>\n<joint name=\"arm%d_joint%d\" type=\"revolute\">"
                                + "<parent link=\"%s\"/><child link=\"%s\"/><origin xyz=\"%f %f %f\"/><axis xyz=\"%f "
                                        + "%f %f\"/>"
                                + "<limit lower=\"-2.1\" upper=\"2.1\" effort=\"1\" velocity=\"1\"/></joint>\n",
                        link, a, j, parent, link, x, y, z, axis[0], axis[1], axis[2]));
                parent = link;
            }
            tips[a] = "arm" + a + "_tip";
            text.append(String.format(Locale.ROOT,
                    "<link name=\"%s\"/>\n<joint name=\"arm%d_tip_joint\" type=\"fixed\">"
                    + "<parent link=\"%s\"/><child link=\"%s\"/><origin xyz=\"0.1 0 0\"/></joint>\n", tips[a], a,
                            parent, tips[a]));
        }
        text.append("</robot>\n");
        Path file = folder.resolve("forest.urdf");
        Files.writeString(file, text);
        return JointSystem.fromUrdf(file, "base", tips);
    }

    /** A snake of 100 links of 0.1 m, axes alternating z and y, each within ±90°. */
    public static JointSystem snake() {
        return alternatingHinges(100, 0.1, Vector3f.UNIT_Z, Vector3f.UNIT_Y);
    }

    /**
     * A chain of {@code bones} bones of {@code length}, along +X at rest, their axes alternating
     * {@code first} (the root's) and {@code second}, each within ±90°.
     */
    public static JointSystem alternatingHinges(int bones, double length, Vector3f first, Vector3f second) {
        Bone root = new Bone(Point3Df.ORIGIN, length, 0, first);
        root.setAngleConstraint(-90, 90);
        Bone last = root;
        for (int i = 1; i < bones; i++) {
            last = new Bone(last, length, 0, i % 2 == 0 ? first : second);
            last.setAngleConstraint(-90, 90);
        }
        return new JointSystem(root);
    }

    /**
     * The tests' solver: bounded by work alone ({@code iterations} steps), its time budget far
     * beyond that, so that no assertion depends on how fast or how loaded the machine is.
     */
    public static IkSolver workBounded(IkSolver solver, int iterations) {
        solver.setTimeBudget(java.time.Duration.ofMinutes(10));
        solver.setMaxIterations(iterations);
        return solver;
    }

    /** {@link #workBounded(IkSolver, int)} with 20,000 steps: far more than any reachable goal here needs. */
    public static IkSolver workBounded(IkSolver solver) {
        return workBounded(solver, 20_000);
    }

    /** Uniformly random values within the solver's limits (continuous joints within ±π). */
    public static double[] randomValues(Random random, IkSolver solver) {
        double[] values = new double[solver.getNumJoints()];
        for (int j = 0; j < values.length; j++) {
            double low = Double.isInfinite(solver.getMinValue(j)) ? -Math.PI : solver.getMinValue(j);
            double high = Double.isInfinite(solver.getMaxValue(j)) ? Math.PI : solver.getMaxValue(j);
            values[j] = low + (high - low) * random.nextDouble();
        }
        return values;
    }

    /** All zeros, clamped into the solver's limits: the benchmark's start. */
    public static double[] zerosWithinLimits(IkSolver solver) {
        double[] values = new double[solver.getNumJoints()];
        for (int j = 0; j < values.length; j++) {
            values[j] = Math.max(solver.getMinValue(j), Math.min(solver.getMaxValue(j), 0));
        }
        return values;
    }

    /**
     * The angle between two orientations, computed as 2 atan2(|v|, |w|) of their relative quaternion: precise near
     * zero.
     */
    public static double angleBetween(Quaternion a, Quaternion b) {
        double aw = a.getW();
        double ax = a.getX();
        double ay = a.getY();
        double az = a.getZ();
        double bw = b.getW();
        double bx = b.getX();
        double by = b.getY();
        double bz = b.getZ();
        // conj(a) · b
        double w = aw * bw + ax * bx + ay * by + az * bz;
        double x = aw * bx - ax * bw - ay * bz + az * by;
        double y = aw * by + ax * bz - ay * bw - az * bx;
        double z = aw * bz - ax * by + ay * bx - az * bw;
        return 2 * Math.atan2(Math.sqrt(x * x + y * y + z * z), Math.abs(w));
    }

    /** The angle between effector {@code k}'s axis {@code axis} at {@code values} and the way to {@code target}. */
    public static double gazeAngle(IkSolver solver, double[] values, int k, double[] axis, double[] target) {
        double[] p = new double[3];
        solver.getEndEffectorPosition(values, k, p);
        double[] turned = axisInWorld(solver, values, k, axis);
        double[] toward = new double[3];
        for (int i = 0; i < 3; i++) {
            toward[i] = target[i] - p[i];
        }
        double[] c = cross(turned, toward);
        double sine = Math.sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        double cosine = turned[0] * toward[0] + turned[1] * toward[1] + turned[2] * toward[2];
        return Math.atan2(sine, cosine);
    }

    /** Effector {@code k}'s own axis {@code axis} turned into the world at {@code values}, by its quaternion. */
    public static double[] axisInWorld(IkSolver solver, double[] values, int k, double[] axis) {
        double[] q = new double[4];
        solver.getEndEffectorOrientation(values, k, q);
        // v' = v + 2w (q × v) + 2 q × (q × v), for the unit quaternion (w, q).
        double w = q[0];
        double[] u = {q[1], q[2], q[3]};
        double[] t = cross(u, axis);
        double[] tt = cross(u, t);
        double[] turned = new double[3];
        for (int i = 0; i < 3; i++) {
            turned[i] = axis[i] + 2 * w * t[i] + 2 * tt[i];
        }
        return turned;
    }

    private static double[] cross(double[] a, double[] b) {
        return new double[] {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }

    /** Whether every value lies within the solver's limits. */
    public static boolean withinLimits(IkSolver solver, double[] values) {
        for (int j = 0; j < values.length; j++) {
            if (values[j] < solver.getMinValue(j) || values[j] > solver.getMaxValue(j)) {
                return false;
            }
        }
        return true;
    }

    /** @return the full pose of effector 0 at {@code values}, by the solver's forward kinematics, in double */
    public static io.github.iksolver.ik.Goal poseAt(IkSolver solver, double[] values) {
        double[] p = new double[3];
        double[] q = new double[4];
        solver.getEndEffectorPosition(values, 0, p);
        solver.getEndEffectorOrientation(values, 0, q);
        return io.github.iksolver.ik.Goal.pose(p[0], p[1], p[2], q[0], q[1], q[2], q[3]);
    }
}
