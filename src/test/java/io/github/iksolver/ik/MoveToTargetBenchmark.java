package io.github.iksolver.ik;

import io.github.iksolver.engine.goals.EffectorGoal;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.solve.SolverSettings;
import io.github.iksolver.engine.step.TaskStepper;
import io.github.iksolver.testing.FollowingScenarios.Result;
import io.github.iksolver.testing.FollowingScenarios.Scenario;
import io.github.iksolver.testing.FollowingScenarios;

import java.util.List;
import java.util.Locale;
import java.util.Random;
import java.util.function.Consumer;
import java.util.function.Supplier;

/**
 * The main loop's reliability, published on the benchmarks page: for each kind of chain, how many targets
 * one {@code moveToTarget()} a frame reaches within 600 frames, and in how many frames, against
 * the loop of plain Jacobian steps that {@code moveToTarget()} was before it learnt to find its way
 * (the same steps, without the plans), each target from the same start for both. Also the largest move of one frame,
 * and the time of a frame.
 *
 * <pre>mvn -q -P benchmark -DskipTests test -Dbenchmark.main=io.github.iksolver.ik.MoveToTargetBenchmark</pre>
 *
 * It lives in the engine's package because the old loop is the engine's {@link TaskStepper} alone.
 */
public final class MoveToTargetBenchmark {
    private MoveToTargetBenchmark() {
    }

    public static void main(String[] args) {
        long seed = 20261214L;
        List<Supplier<Scenario>> kinds = List.of(
                () -> FollowingScenarios.demoArm(new Random(seed), 400, false),
                () -> FollowingScenarios.demoArm(new Random(seed), 400, true),
                () -> FollowingScenarios.manualArm(new Random(seed + 1), 400),
                () -> FollowingScenarios.randomChains(new Random(seed + 2), 40, 30),
                () -> FollowingScenarios.straightChains(new Random(seed + 3), 40, 5));
        System.out.println(
                "| chains | targets | reached, steps alone, own sequence | reached, steps alone, same starts | "
                        + "reached, moveToTarget() | mean frames, steps alone | mean frames, moveToTarget() (same "
                                + "targets) | largest move of a frame / reach | largest joint turn | mean / max frame "
                                        + "time |");
        System.out.println("|---|---|---|---|---|---|---|---|---|---|");
        for (Supplier<Scenario> kind : kinds) {
            Scenario scenario = kind.get();
            long[] time = new long[2];
            Result now = FollowingScenarios.run(scenario, timed(time));
            Result old = FollowingScenarios.replay(kind.get(), now, MoveToTargetBenchmark::jacobianStepAlone);
            Result oldAlone = FollowingScenarios.run(kind.get(), MoveToTargetBenchmark::jacobianStepAlone);
            int frames = 0;
            for (int f : now.frames()) {
                frames += f < 0 ? FollowingScenarios.MAX_FRAMES : f;
            }
            int n = scenario.targets().size();
            System.out.printf(Locale.ROOT,
                    "| %s | %d | %d (%.1f%%) | %d (%.1f%%) | %d (%.2f%%) | %.1f | %.1f | %.3f | %.1f° | %.2f µs / %.2f "
                            + "ms |%n",
                    scenario.name(), n, oldAlone.reached(), 100.0 * oldAlone.reached() / n, old.reached(),
                    100.0 * old.reached() / n, now.reached(),
                    100.0 * now.reached() / n, old.meanFrames(null), now.meanFrames(old), now.maxDisplacement(),
                    Math.toDegrees(now.maxJointTurn()), time[0] / 1e3 / frames, time[1] / 1e6);
        }
        byMethod(kinds);
    }

    /**
     * The same scenarios by every method: targets reached, mean frames over the targets all methods reach, time a
     * frame.
     */
    private static void byMethod(List<Supplier<Scenario>> kinds) {
        System.out.println();
        System.out.println(
                "| chains | method | reached | mean frames (targets every method reaches) | mean frame time |");
        System.out.println("|---|---|---|---|---|");
        for (Supplier<Scenario> kind : kinds) {
            SolverMethod[] methods = SolverMethod.values();
            Result[] results = new Result[methods.length];
            long[][] times = new long[methods.length][2];
            for (int m = 0; m < methods.length; m++) {
                SolverMethod method = methods[m];
                Consumer<JointSystem> timed = timed(times[m]);
                Scenario scenario = kind.get();
                results[m] = FollowingScenarios.run(scenario, system -> {
                    system.setMethod(method);
                    timed.accept(system);
                });
            }
            for (int m = 0; m < methods.length; m++) {
                int n = results[m].frames().length;
                int frames = 0;
                for (int f : results[m].frames()) {
                    frames += f < 0 ? FollowingScenarios.MAX_FRAMES : f;
                }
                System.out.printf(Locale.ROOT, "| %s | %s | %d of %d | %.1f | %.2f µs |%n", kind.get().name(),
                        methods[m],
                        results[m].reached(), n, results[m].meanFrames(everyReached(results)),
                                times[m][0] / 1e3 / frames);
            }
        }
    }

    /** A result whose reached targets are those every result reached, for mean frames over the same targets. */
    private static Result everyReached(Result[] results) {
        int[] frames = results[0].frames().clone();
        for (Result result : results) {
            for (int i = 0; i < frames.length; i++) {
                if (result.frames()[i] < 0) {
                    frames[i] = -1;
                }
            }
        }
        return new Result(frames, results[0].starts(), 0, 0);
    }

    private static Consumer<JointSystem> timed(long[] time) {
        return system -> {
            long start = System.nanoTime();
            system.moveToTarget();
            long took = System.nanoTime() - start;
            time[0] += took;
            time[1] = Math.max(time[1], took);
        };
    }

    /** The old moveToTarget(): the Jacobian step alone, with the facade's settings. */
    private static final TaskStepper OLD = new TaskStepper();
    private static final EffectorGoal TARGET = new EffectorGoal();
    private static final GoalSet GOALS = new GoalSet();

    private static void jacobianStepAlone(JointSystem system) {
        KinematicTree chain = system.getRoot().chain();
        TARGET.setPosition(system.getDesiredEndEffectorPos().getX(), system.getDesiredEndEffectorPos().getY(),
                system.getDesiredEndEffectorPos().getZ(), system.getTolerance());
        GOALS.setOnly(TARGET);
        OLD.step(chain, GOALS, system.getMethod().rule(), system.getDamping(),
                system.getMaxStepFraction() * chain.reach(), SolverSettings.forJointSystem().rotationScale(chain));
    }
}
