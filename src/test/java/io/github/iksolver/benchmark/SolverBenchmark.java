package io.github.iksolver.benchmark;

import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.SolveResult;
import io.github.iksolver.ik.SolverMethod;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.JmhDefaults;
import io.github.iksolver.testing.RandomChains;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Setup;

import java.util.Random;
import java.util.concurrent.TimeUnit;

/**
 * One DLS iteration ({@code moveToTarget()} chasing a moving target, so every call is a full step
 * that moves) and one full {@code solve()} from the zero pose to a reachable target, on random 3D
 * chains with mixed axes and ±180° limits (fixed seed).
 */
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class SolverBenchmark extends JmhDefaults {
    private static final int TARGETS = 64;

    @Param({"3", "7", "30", "100", "1000"})
    public int joints;

    private JointSystem system;
    /** The same chain (the same seed), stepping by SDLS. */
    private JointSystem selective;
    /** And by CCD. */
    private JointSystem descent;
    private final Point3Df[] orbit = new Point3Df[TARGETS];
    private final Point3Df[] reachable = new Point3Df[TARGETS];
    private double[] zeros;
    private int next;

    @Setup
    public void setUp() {
        Random random = new Random(42);
        system = RandomChains.chain(random, joints);
        zeros = new double[joints];
        for (int i = 0; i < TARGETS; i++) {
            reachable[i] = RandomChains.reachableTarget(random, system);
        }
        // A circle of half the reach around the base, traversed faster than one step can follow.
        float radius = system.getMaxReach() * 0.5f;
        for (int i = 0; i < TARGETS; i++) {
            double phase = 2 * Math.PI * i / TARGETS;
            orbit[i] = new Point3Df((float) (radius * Math.cos(phase)), radius * 0.3f, (float) (radius
                    * Math.sin(phase)));
        }
        system.setJointValues(zeros);
        selective = RandomChains.chain(new Random(42), joints);
        selective.setMethod(SolverMethod.SELECTIVELY_DAMPED_LEAST_SQUARES);
        descent = RandomChains.chain(new Random(42), joints);
        descent.setMethod(SolverMethod.CYCLIC_COORDINATE_DESCENT);
    }

    @Benchmark
    public void dampedLeastSquaresIteration() {
        system.setDesiredEndEffectorPos(orbit[next++ & (TARGETS - 1)]);
        system.moveToTarget();
    }

    /** The same frame as {@link #dampedLeastSquaresIteration}, by SDLS. */
    @Benchmark
    public void selectivelyDampedIteration() {
        selective.setDesiredEndEffectorPos(orbit[next++ & (TARGETS - 1)]);
        selective.moveToTarget();
    }

    /** The same frame as {@link #dampedLeastSquaresIteration}, one pass of CCD. */
    @Benchmark
    public void coordinateDescentIteration() {
        descent.setDesiredEndEffectorPos(orbit[next++ & (TARGETS - 1)]);
        descent.moveToTarget();
    }

    @Benchmark
    public SolveResult solveFromZeroPose() {
        system.setJointValues(zeros);
        system.setDesiredEndEffectorPos(reachable[next++ & (TARGETS - 1)]);
        return system.solve();
    }
}
