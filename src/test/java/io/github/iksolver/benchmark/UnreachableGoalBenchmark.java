package io.github.iksolver.benchmark;

import io.github.iksolver.ik.Goal;
import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.Robots;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Random;

/**
 * One goal out of reach on a tree: FK-made goals for every effector (all reachable), then each
 * effector's goal in turn moved 10 m away. Per robot: the median solve of the reachable goals, the
 * median with one goal pushed away and their ratio, and how many of the other goals were met
 * (every one, on branches that share no joint with the pushed one; on shared joints, those the
 * least-squares best leaves met). Warm: the targets are solved {@link #WARM_UP_PASSES} times first.
 * With {@code -Dpushed=lower} the pushed goal comes last, at priority 1 below the others' 0: then
 * every other goal is to be met, shared joints or not; with {@code -Dpushed=higher} it comes
 * first, at priority 0 above the others' 1.
 *
 * <pre>mvn -q -P benchmark -DskipTests test
 * -Dbenchmark.main=io.github.iksolver.benchmark.UnreachableGoalBenchmark</pre>
 *
 * Arguments: URDF files to measure as well, each {@code file base tip tip...} separated by {@code ;}.
 */
public final class UnreachableGoalBenchmark {
    private static final int TARGETS = 200;
    private static final int WARM_UP_PASSES = Integer.getInteger("warmup", 5);
    /** The pushed goal's priority against the others': {@code same}, {@code lower} or {@code higher}. */
    private static final String PUSHED = System.getProperty("pushed", "same");

    private UnreachableGoalBenchmark() {
    }

    public static void main(String[] args) throws Exception {
        System.out.println(
                "| robot | joints, effectors | reachable: success, median µs | one pushed away: median µs | ratio | "
                        + "other goals met |");
        System.out.println("|---|---:|---:|---:|---:|---:|");
        run("five-finger hand (wrist shared)", Robots.hand());
        run("two-armed robot (torso shared)", Robots.twoArms());
        run("humanoid, pelvis fixed", Robots.humanoid());
        String joined = String.join(" ", args).trim();
        if (!joined.isEmpty() && !joined.startsWith("io.github")) {
            for (String spec : joined.split(";")) {
                String[] words = spec.trim().split("\\s+");
                Path file = Path.of(words[0]);
                run(file.getFileName().toString(), JointSystem.fromUrdf(file, words[1], Arrays.copyOfRange(words, 2,
                        words.length)));
            }
        }
    }

    private static Goal pushedAway(Point3Df far) {
        return Goal.position(far).withPriority(PUSHED.equals("lower") ? 1 : 0);
    }

    static void run(String label, JointSystem robot) {
        IkSolver solver = robot.newSolver();
        int count = solver.getNumEffectors();
        Random random = new Random(42);
        List<Goal[]> targets = new ArrayList<>();
        for (int i = 0; i < TARGETS; i++) {
            double[] values = Robots.randomValues(random, solver);
            Goal[] goals = new Goal[count];
            for (int k = 0; k < count; k++) {
                goals[k] = Goal.position(solver.getEndEffectorPos(values, k))
                        .withPriority(PUSHED.equals("higher") ? 1 : 0);
            }
            targets.add(goals);
        }
        double[] start = Robots.zerosWithinLimits(solver);
        double[] out = new double[start.length];
        Point3Df far = new Point3Df(10, 10, 10);
        for (int pass = 0; pass < WARM_UP_PASSES; pass++) {
            for (Goal[] goals : targets) {
                solver.solve(start, goals, out);
                Goal[] pushed = goals.clone();
                pushed[pass % count] = pushedAway(far);
                solver.solve(start, pushed, out);
            }
        }
        long[] reachable = new long[TARGETS];
        int solved = 0;
        long[] unreachable = new long[TARGETS * count];
        int others = 0;
        int othersMet = 0;
        for (int i = 0; i < TARGETS; i++) {
            Goal[] goals = targets.get(i);
            long begin = System.nanoTime();
            IkSolver.Status status = solver.solve(start, goals, out);
            reachable[i] = System.nanoTime() - begin;
            solved += status == IkSolver.Status.SOLVED ? 1 : 0;
            for (int k = 0; k < count; k++) {
                Goal[] pushed = goals.clone();
                pushed[k] = pushedAway(far);
                begin = System.nanoTime();
                solver.solve(start, pushed, out);
                unreachable[i * count + k] = System.nanoTime() - begin;
                for (int o = 0; o < count; o++) {
                    if (o != k) {
                        others++;
                        othersMet += solver.isReached(o) ? 1 : 0;
                    }
                }
            }
        }
        Arrays.sort(reachable);
        Arrays.sort(unreachable);
        double reachableMedian = reachable[TARGETS / 2] / 1e3;
        double unreachableMedian = unreachable[unreachable.length / 2] / 1e3;
        System.out.printf(Locale.ROOT, "| %s | %d, %d | %.1f%%, %.0f | %.0f | %.1f× | %d of %d |%n", label,
                solver.getNumJoints(), count, 100.0 * solved / TARGETS, reachableMedian, unreachableMedian,
                unreachableMedian / reachableMedian, othersMet, others);
    }
}
