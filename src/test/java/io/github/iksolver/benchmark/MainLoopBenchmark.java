package io.github.iksolver.benchmark;

import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.StepStatus;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.FollowingScenarios;
import io.github.iksolver.testing.JmhDefaults;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Setup;

import java.util.List;
import java.util.Random;
import java.util.concurrent.TimeUnit;

/**
 * One frame of the manual's main loop as a user meets it: {@code moveToTarget()} on a sequence of
 * reachable targets, the next one set when the arm reaches the last (or after 600 frames), so the
 * mean includes the frames that make a plan. Allocation per frame is the point as much as time.
 */
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class MainLoopBenchmark extends JmhDefaults {
    @Param({"demo arm ±180°", "random 3D chains"})
    public String chains;

    private List<JointSystem> systems;
    private List<Point3Df> targets;
    private int next;
    private int frames;
    private JointSystem current;

    @Setup
    public void setUp() {
        FollowingScenarios.Scenario scenario = chains.startsWith("demo")
                ? FollowingScenarios.demoArm(new Random(20261214L), 400, false)
                : FollowingScenarios.randomChains(new Random(20261214L), 40, 10);
        systems = scenario.systems();
        targets = scenario.targets();
        nextTarget();
    }

    private void nextTarget() {
        int i = next++ % targets.size();
        current = systems.get(i % systems.size());
        current.setDesiredEndEffectorPos(targets.get(i));
        frames = 0;
    }

    @Benchmark
    public StepStatus mainLoopFrame() {
        StepStatus status = current.moveToTarget();
        if (status != StepStatus.MOVING || ++frames >= FollowingScenarios.MAX_FRAMES) {
            nextTarget();
        }
        return status;
    }
}
