package io.github.iksolver.benchmark;

import io.github.iksolver.ik.Goal;
import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.testing.JmhDefaults;
import io.github.iksolver.testing.Robots;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Setup;

import java.util.Random;
import java.util.concurrent.TimeUnit;

/** The engine API's mean time and, above all, its allocation per solve: a full pose on each shipped robot. */
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class IkSolverBenchmark extends JmhDefaults {
    private static final int TARGETS = 256;

    @Param({"ur5", "panda", "iiwa14"})
    public String robot;

    private IkSolver solver;
    private final Goal[] goals = new Goal[TARGETS];
    private double[] start;
    private double[] out;
    private int next;

    @Setup
    public void setUp() {
        JointSystem system = switch (robot) {
            case "ur5" -> Robots.ur5();
            case "panda" -> Robots.panda();
            default -> Robots.iiwa14();
        };
        solver = system.newSolver();
        Random random = new Random(42);
        for (int i = 0; i < TARGETS; i++) {
            double[] values = Robots.randomValues(random, solver);
            goals[i] = Goal.pose(solver.getEndEffectorPos(values), solver.getEndEffectorOrientation(values));
        }
        start = Robots.zerosWithinLimits(solver);
        out = new double[start.length];
    }

    @Benchmark
    public IkSolver.Status solveFullPose() {
        return solver.solve(start, goals[next++ & (TARGETS - 1)], out);
    }
}
