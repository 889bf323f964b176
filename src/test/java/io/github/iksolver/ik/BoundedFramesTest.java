package io.github.iksolver.ik;

import io.github.iksolver.engine.goals.EffectorGoal;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.solve.GoalFollower;
import io.github.iksolver.engine.solve.MoveWorkspace;
import io.github.iksolver.engine.solve.SolverSettings;
import io.github.iksolver.engine.step.TaskStepper;
import io.github.iksolver.engine.urdf.UrdfReader;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.DhArms;
import io.github.iksolver.testing.RandomChains;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * A frame of the main loop does a bounded amount of work whatever the chain and the target: the
 * plan a stall calls for is sought a few steps a frame, never in one frame, counted in steps
 * (never by the clock), while reachable targets are still reached and unreachable ones rest.
 */
class BoundedFramesTest {
    private static final int MAX_FRAMES = 600;

    /** Unit bones whose axes alternate +Y and +Z, each within ±90°. */
    private static JointSystem alternatingChain(int bones) {
        return Robots.alternatingHinges(bones, 1, Vector3f.UNIT_Y, Vector3f.UNIT_Z);
    }

    /** The frames' plan work over one target: the most steps one frame took, and the frames that took any. */
    private record PlanWork(GoalFollower.Status status, long mostStepsInAFrame, int framesPlanning) {
    }

    /** Follows {@code goal} frame by frame, as {@link JointSystem#moveToTarget()} does, with the facade's defaults. */
    private static PlanWork follow(JointSystem system, GoalFollower follower, Point3Df goal) {
        KinematicTree chain = system.getRoot().chain();
        SolverSettings settings = SolverSettings.forJointSystem();
        EffectorGoal target = new EffectorGoal();
        target.setPosition(goal.getX(), goal.getY(), goal.getZ(), settings.tolerance(chain));
        GoalSet goals = new GoalSet();
        goals.setOnly(target);
        long most = 0;
        int planning = 0;
        GoalFollower.Status status = GoalFollower.Status.MOVING;
        for (int f = 0; f < MAX_FRAMES && status == GoalFollower.Status.MOVING; f++) {
            long before = follower.planStepsTaken();
            status = follower.step(chain, goals, SolverMethod.DAMPED_LEAST_SQUARES.move(), settings.frameDamping(chain),
                    settings.maxStep(chain), settings.rotationScale(chain), settings.seed);
            long took = follower.planStepsTaken() - before;
            most = Math.max(most, took);
            planning += took > 0 ? 1 : 0;
        }
        return new PlanWork(status, most, planning);
    }

    @Test
    void aPlanIsSoughtAFewStepsAFrameAndTheArmStillRestsOrArrives() {
        int spread = 0;
        for (int bones : new int[] {10, 100, 1000}) {
            JointSystem system = alternatingChain(bones);
            GoalFollower follower = new GoalFollower(new MoveWorkspace(new TaskStepper()));
            Random random = new Random(bones);
            for (int t = 0; t < 4; t++) {
                boolean reachable = t % 2 == 1;
                Point3Df goal;
                if (reachable) {
                    double[] angles = new double[bones];
                    double[] start = system.getJointValues();
                    for (int j = 0; j < bones; j++) {
                        angles[j] = (random.nextDouble() * 2 - 1) * Math.PI / 2;
                    }
                    system.setJointValues(angles);
                    goal = system.getEndEffectorPos();
                    system.setJointValues(start);
                } else {
                    goal = RandomChains.direction(random, 1.5 * system.getMaxReach());
                }
                PlanWork work = follow(system, follower, goal);
                assertTrue(work.mostStepsInAFrame() <= GoalFollower.planStepsPerFrame(bones),
                        bones + " bones: a frame took " + work.mostStepsInAFrame() + " plan steps");
                assertEquals(reachable ? GoalFollower.Status.REACHED : GoalFollower.Status.UNREACHABLE,
                        work.status(),
                        bones + " bones, target " + t);
                spread += work.framesPlanning() > 1 ? 1 : 0;
            }
        }
        assertTrue(spread > 0, "no plan was spread over frames, so the bound was never tested");
    }

    @Test
    void aPlanSpreadOverFramesGivesTheSameFramesEveryTime() {
        double[][] finals = new double[2][];
        for (int run = 0; run < 2; run++) {
            JointSystem system = alternatingChain(20);
            Random random = new Random(5);
            for (int t = 0; t < 6; t++) {
                system.setDesiredEndEffectorPos(RandomChains.direction(random, (t % 2 == 0 ? 1.5 : 0.6)
                        * system.getMaxReach()));
                for (int f = 0; f < MAX_FRAMES; f++) {
                    system.moveToTarget();
                }
            }
            finals[run] = system.getJointValues();
        }
        assertArrayEquals(finals[0], finals[1], 0);
    }

    @TempDir
    java.nio.file.Path folder;

    @Test
    void onATreeAGoalOutOfReachRestsTheArmWithTheOtherBranchesOnTheirGoals() throws java.io.IOException {
        Random random = new Random(31);
        for (int tree = 0; tree < 4; tree++) {
            JointSystem system = Robots.forest(folder, random, 3);
            java.util.List<Bone> tips = system.getEndEffectors();
            double[] values = new double[system.getNumJoints()];
            for (int j = 0; j < values.length; j++) {
                values[j] = (random.nextDouble() * 2 - 1) * 1.5;
            }
            system.setJointValues(values);
            Point3Df[] goals = new Point3Df[tips.size()];
            for (int k = 0; k < goals.length; k++) {
                goals[k] = system.getEndEffectorPos(tips.get(k));
            }
            system.setJointValues(new double[values.length]);
            int far = tree % tips.size();
            for (int k = 0; k < goals.length; k++) {
                system.setDesiredEndEffectorPos(tips.get(k), k == far ? new Point3Df(10, 10, 10) : goals[k]);
            }
            StepStatus status = StepStatus.MOVING;
            for (int f = 0; f < 3 * MAX_FRAMES && status == StepStatus.MOVING; f++) {
                status = system.moveToTarget();
            }
            assertEquals(StepStatus.UNREACHABLE, status, "tree " + tree);
            for (int k = 0; k < goals.length; k++) {
                if (k != far) {
                    assertTrue(system.getError(tips.get(k)) < 1e-4, "tree " + tree + ", effector " + k + " is "
                            + system.getError(tips.get(k)) + " from its goal");
                }
            }
        }
    }

    /**
     * The main loop on a UR5 over a sequence of full poses, each from where the last left the arm: how many targets
     * were reached within 600 frames, and the plan-search steps all the frames took.
     */
    private long[] follow(boolean closedForm) throws Exception {
        KinematicTree chain = UrdfReader.read(DhArms.write(folder, "ur5-loop.urdf", DhArms.UR5, 2 * Math.PI), "base",
                "tool0").chain();
        GoalFollower follower = new GoalFollower(new MoveWorkspace(new TaskStepper()));
        follower.setClosedForm(closedForm);
        SolverSettings settings = SolverSettings.forJointSystem();
        Random random = new Random(17);
        long reached = 0;
        double[] made = new double[6];
        for (int t = 0; t < 20; t++) {
            for (int j = 0; j < 6; j++) {
                made[j] = Math.PI * (2 * random.nextDouble() - 1);
            }
            KinematicTree probe = chain.copy();
            probe.setValues(made);
            probe.update();
            double[] rotation = new double[9];
            for (int r = 0; r < 3; r++) {
                for (int c = 0; c < 3; c++) {
                    rotation[3 * r + c] = probe.effectorRotation(0, r, c);
                }
            }
            EffectorGoal target = new EffectorGoal();
            target.set(true, true, probe.effector(0, 0), probe.effector(0, 1), probe.effector(0, 2), rotation,
                    settings.tolerance(chain), EffectorGoal.DEFAULT_ANGLE_TOLERANCE, new double[] {
                        Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY,
                        Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY}, 1, 0);
            GoalSet goals = new GoalSet();
            goals.setOnly(target);
            GoalFollower.Status status = GoalFollower.Status.MOVING;
            for (int f = 0; f < 600 && status == GoalFollower.Status.MOVING; f++) {
                status = follower.step(chain, goals, SolverMethod.DAMPED_LEAST_SQUARES.move(),
                        settings.frameDamping(chain), settings.maxStep(chain), settings.rotationScale(chain),
                        settings.seed);
            }
            reached += status == GoalFollower.Status.REACHED ? 1 : 0;
        }
        return new long[] {reached, follower.planStepsTaken()};
    }

    @Test
    void theMainLoopsPlansOnAClosedFormArmAreItsNearestSolutionsFoundAtOnce() throws Exception {
        long[] closed = follow(true);
        long[] numerical = follow(false);
        assertEquals(20, closed[0], "every full pose reached within 600 frames");
        assertEquals(0, closed[1], "no plan needed a step of the numerical search");
        assertEquals(20, numerical[0]);
        assertTrue(numerical[1] > 0, "without the closed form, the stalls were planned by search");
    }
}
