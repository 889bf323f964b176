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

/**
 * A tree solve's mean time and, above all, its allocation: every effector of a shipped tree at
 * once, with the features that have their own machinery switched on (priority levels, weights, a
 * posture), on FK-generated goals from zeros.
 */
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class TreeSolveBenchmark extends JmhDefaults {
    private static final int TARGETS = 256;

    @Param({"hand", "twoArms", "humanoid"})
    public String robot;

    private IkSolver solver;
    private final Goal[][] goals = new Goal[TARGETS][];
    private double[] start;
    private double[] out;
    private int next;

    @Setup
    public void setUp() {
        JointSystem system = switch (robot) {
            case "hand" -> Robots.hand();
            case "twoArms" -> Robots.twoArms();
            default -> Robots.humanoid();
        };
        solver = system.newSolver();
        Random random = new Random(42);
        int effectors = solver.getNumEffectors();
        for (int i = 0; i < TARGETS; i++) {
            double[] values = Robots.randomValues(random, solver);
            goals[i] = new Goal[effectors];
            for (int k = 0; k < effectors; k++) {
                goals[i][k] = k % 2 == 0
                        ? Goal.pose(solver.getEndEffectorPos(values, k), solver.getEndEffectorOrientation(values, k))
                                .withPriority(k % 3)
                        : Goal.position(solver.getEndEffectorPos(values, k)).withWeight(2);
            }
        }
        solver.setPosture(Robots.randomValues(random, solver), 0.5);
        start = Robots.zerosWithinLimits(solver);
        out = new double[start.length];
    }

    @Benchmark
    public IkSolver.Status solveAllEffectors() {
        return solver.solve(start, goals[next++ & (TARGETS - 1)], out);
    }
}
