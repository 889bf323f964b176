package io.github.iksolver.benchmark;

import io.github.iksolver.ik.Goal;
import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.testing.Robots;

import java.io.IOException;
import java.util.Locale;
import java.util.Random;

/**
 * What a user's program meets in a fresh JVM: loading a shipped robot's URDF, then its first
 * solve of a reachable full pose from zeros. Run it once per measurement, each in a new JVM (the
 * first robot named pays for loading the XML and solver classes):
 *
 * <pre>mvn -q -P benchmark -DskipTests test -Dbenchmark.main=io.github.iksolver.benchmark.ColdStartBenchmark
 * -Dbenchmark.include=panda</pre>
 */
public final class ColdStartBenchmark {
    private ColdStartBenchmark() {
    }

    public static void main(String[] args) throws IOException {
        String name = args.length > 0 ? args[0] : "panda";
        String[] links = switch (name) {
            case "ur5" -> new String[] {"base_link", "ee_link"};
            case "iiwa14" -> new String[] {"iiwa_link_0", "iiwa_link_ee"};
            default -> new String[] {"panda_link0", "panda_link8"};
        };
        java.nio.file.Path file = Robots.urdf(name);
        long start = System.nanoTime();
        JointSystem robot = JointSystem.fromUrdf(file, links[0], links[1]);
        long loaded = System.nanoTime();
        IkSolver solver = robot.newSolver();
        double[] values = Robots.randomValues(new Random(2026), solver);
        Goal goal = Goal.pose(solver.getEndEffectorPos(values), solver.getEndEffectorOrientation(values));
        double[] out = new double[values.length];
        long before = System.nanoTime();
        IkSolver.Status status = solver.solve(Robots.zerosWithinLimits(solver), goal, out);
        long solved = System.nanoTime();
        System.out.printf(Locale.ROOT, "%s: URDF loaded in %.1f ms; first solve %s in %.1f ms (%d steps)%n", name,
                (loaded - start) / 1e6, status, (solved - before) / 1e6, solver.getIterations());
    }
}
