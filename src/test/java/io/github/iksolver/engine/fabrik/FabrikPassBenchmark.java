package io.github.iksolver.engine.fabrik;

import io.github.iksolver.engine.goals.EffectorGoal;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.ik.BallJoint;
import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.EngineAccess;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.JmhDefaults;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Setup;

import java.util.concurrent.TimeUnit;

/**
 * One FABRIK pass alone (backward, forward, the values and frames handed to the engine, which
 * makes a ball's rotation vector only when its value is read: here the end is read), chasing
 * a target that circles faster than the chain follows: on a chain of coned ball joints (the
 * issue's "one FABRIK pass of a 100-bone chain"), and on a chain of ±90° hinges whose axes
 * alternate between z and y (the snake's, at 10 or 100 joints of length 1).
 * {@code -Dbenchmark.include=FabrikPassBenchmark}
 */
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class FabrikPassBenchmark extends JmhDefaults {
    @Param({"10", "100"})
    public int bones;

    private KinematicTree chain;
    private KinematicTree hinges;
    private final BallChainFabrik pass = new BallChainFabrik();
    private final HingeChainFabrik hingePass = new HingeChainFabrik();
    private final double[][] orbit = new double[64][];
    private int next;

    @Setup
    public void setUp() {
        Bone root = new Bone(Point3Df.ORIGIN, 1, BallJoint.cone(45));
        Bone bone = root;
        for (int i = 1; i < bones; i++) {
            bone = new Bone(bone, 1, BallJoint.cone(45));
        }
        chain = EngineAccess.chainOf(root);
        hinges = EngineAccess.chainOf(io.github.iksolver.testing.Robots.alternatingHinges(bones, 1, Vector3f.UNIT_Z,
                Vector3f.UNIT_Y).getRoot());
        double radius = bones * 0.5;
        for (int i = 0; i < orbit.length; i++) {
            double phase = 2 * Math.PI * i / orbit.length;
            orbit[i] = new double[] {radius * Math.cos(phase), radius * 0.3, radius * Math.sin(phase)};
        }
        GoalSet goals = new GoalSet();
        EffectorGoal target = new EffectorGoal();
        target.setPosition(0, 0, 0, 1e-6);
        goals.setOnly(target);
        if (!pass.fits(chain, goals) || !hingePass.fits(hinges, goals)) {
            throw new IllegalStateException("the chains should take the fast passes");
        }
    }

    @Benchmark
    public double fabrikPass() {
        double[] aim = orbit[next++ & 63];
        pass.pass(chain, aim[0], aim[1], aim[2]);
        return chain.effector(0);
    }

    @Benchmark
    public double hingePass() {
        double[] aim = orbit[next++ & 63];
        hingePass.pass(hinges, aim[0], aim[1], aim[2]);
        return hinges.effector(0);
    }
}
