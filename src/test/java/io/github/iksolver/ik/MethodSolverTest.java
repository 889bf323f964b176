package io.github.iksolver.ik;

import io.github.iksolver.engine.fabrik.FabrikTest;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.solve.MoveWorkspace;
import io.github.iksolver.engine.solve.SolverSettings;
import io.github.iksolver.engine.step.TaskStepper;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.RandomChains;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import java.util.Arrays;
import java.util.EnumMap;
import java.util.Map;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * {@code solve()} by SDLS, CCD and FABRIK: their own passes to tolerance, Levenberg-Marquardt only where they stall.
 */
class MethodSolverTest {
    private static final int TRIALS = 20;
    private static final SolverMethod[] OWN = {SolverMethod.FABRIK, SolverMethod.CYCLIC_COORDINATE_DESCENT,
        SolverMethod.SELECTIVELY_DAMPED_LEAST_SQUARES};

    @Test
    void jacobianMethodsSolveByOneEngineAndTheOthersEachByTheirOwnPasses() {
        Random random = new Random(31);
        Map<SolverMethod, Integer> ownAnswers = new EnumMap<>(SolverMethod.class);
        for (int trial = 0; trial < TRIALS; trial++) {
            JointSystem chain = RandomChains.chain(random, 4 + random.nextInt(5));
            Point3Df target = RandomChains.reachableTarget(random, chain);
            double[] start = chain.getJointValues();
            Map<SolverMethod, double[]> answers = new EnumMap<>(SolverMethod.class);
            for (SolverMethod method : SolverMethod.values()) {
                chain.setJointValues(start);
                chain.setMethod(method);
                chain.setDesiredEndEffectorPos(target);
                chain.solve();
                answers.put(method, chain.getJointValues());
            }
            double[] engine = answers.get(SolverMethod.DAMPED_LEAST_SQUARES);
            for (SolverMethod method : SolverMethod.values()) {
                boolean same = Arrays.equals(engine, answers.get(method));
                if (!method.solvesByItsOwnPasses()) {
                    // J+, JT and DLS iterate to Levenberg-Marquardt: one answer, to the bit.
                    assertTrue(same, method + ", trial " + trial);
                } else if (!same) {
                    ownAnswers.merge(method, 1, Integer::sum);
                }
            }
        }
        // SDLS, CCD and FABRIK each reach a pose of their own (where their passes stall at once,
        // Levenberg-Marquardt finishes from the start and the answers coincide: rarely).
        for (SolverMethod method : SolverMethod.values()) {
            if (method.solvesByItsOwnPasses()) {
                assertTrue(ownAnswers.getOrDefault(method, 0) >= TRIALS * 7 / 10, method + ": " + ownAnswers);
            }
        }
    }

    /**
     * The answer is the method's: the pose its passes, each aimed at the target itself, reach from
     * the same start, value for value; and not the pose Levenberg-Marquardt's solve finds.
     */
    @Test
    void solveIsTheMethodsOwnPassesToTolerance() {
        Random random = new Random(5101);
        for (SolverMethod method : OWN) {
            int byPassesAlone = 0;
            for (int trial = 0; trial < 10; trial++) {
                JointSystem chain = RandomChains.balls(6, BallJoint.cone(50));
                FabrikTest.randomPose(chain, random, 50);
                Point3Df target = chain.getEndEffectorPos();
                double[] start = new double[chain.getNumJoints()];
                chain.setJointValues(start);
                chain.setDesiredEndEffectorPos(target);
                chain.setMethod(method);
                SolveResult result = chain.solve();
                String context = method + ", trial " + trial;
                assertEquals(IkSolver.Status.SOLVED, result.status(), context);
                assertTrue(chain.getEndEffectorPos().distance(target) <= chain.getTolerance() * 1.0001, context);
                double[] solved = chain.getJointValues();

                // The same passes by hand, from the same start.
                KinematicTree engine = chain.getRoot().chain();
                engine.setValues(start);
                TaskStepper stepper = new TaskStepper();
                MoveWorkspace moves = new MoveWorkspace(stepper);
                GoalSet goals = FabrikTest.positionGoal(target.getX(), target.getY(), target.getZ(),
                        chain.getTolerance());
                SolverSettings settings = SolverSettings.forJointSystem();
                stepper.errors().evaluate(engine, goals, settings.rotationScale(engine));
                int passes = 0;
                TaskStepper.Outcome outcome = TaskStepper.Outcome.MOVED;
                while (outcome == TaskStepper.Outcome.MOVED && !stepper.errors().allReached() && passes < 10_000) {
                    outcome = method.move().move(moves, engine, goals, settings.frameDamping(engine),
                            Double.POSITIVE_INFINITY, settings.rotationScale(engine));
                    passes++;
                }
                if (!stepper.errors().allReached()) {
                    // They stall or crawl (a target behind a straight chain): Levenberg-Marquardt
                    // finished, and the solve is SOLVED all the same (above).
                    continue;
                }
                byPassesAlone++;
                assertEquals(passes, result.iterations(), context + ": one step a pass");
                double[] byHand = new double[engine.size()];
                engine.copyValuesTo(byHand);
                assertArrayEquals(byHand, solved, 0, context + ": the passes' pose");

                chain.setJointValues(start);
                chain.setMethod(SolverMethod.DAMPED_LEAST_SQUARES);
                chain.solve();
                assertFalse(java.util.Arrays.equals(solved, chain.getJointValues()),
                        context + ": not Levenberg-Marquardt's pose");
            }
            assertTrue(byPassesAlone >= 7, method + ": " + byPassesAlone + " of 10 by the passes alone");
        }
    }

    /**
     * Where the passes stall (CCD crawls on the snake), Levenberg-Marquardt finishes: every target reached, within the
     * work bound.
     */
    @Test
    void whereThePassesStallLevenbergMarquardtFinishes() {
        Random random = new Random(5102);
        JointSystem snake = Robots.snake();
        double[] values = new double[snake.getNumJoints()];
        for (SolverMethod method : OWN) {
            snake.setMethod(method);
            for (int trial = 0; trial < 5; trial++) {
                for (int j = 0; j < values.length; j++) {
                    values[j] = Math.toRadians(-90 + 180 * random.nextDouble());
                }
                snake.setJointValues(values);
                Point3Df target = snake.getEndEffectorPos();
                snake.setJointValues(new double[values.length]);
                snake.setDesiredEndEffectorPos(target);
                SolveResult result = snake.solve();
                assertEquals(IkSolver.Status.SOLVED, result.status(), method + ", trial " + trial);
                assertTrue(result.iterations() <= snake.getMaxIterations(), method + ": within the work bound");
            }
        }
    }

    /** Out of reach: BEST_EFFORT, stretched toward it no worse than Levenberg-Marquardt from the same start. */
    @Test
    void anUnreachableTargetEndsNoFartherThanLevenbergMarquardt() {
        for (SolverMethod method : OWN) {
            JointSystem chain = RandomChains.balls(5, BallJoint.cone(40));
            Point3Df target = new Point3Df(3, 9, -2);
            chain.setDesiredEndEffectorPos(target);
            chain.setMethod(SolverMethod.DAMPED_LEAST_SQUARES);
            chain.solve();
            double leastSquares = chain.getEndEffectorPos().distance(target);
            chain.setJointValues(new double[chain.getNumJoints()]);
            chain.setMethod(method);
            SolveResult result = chain.solve();
            assertEquals(IkSolver.Status.BEST_EFFORT, result.status(), method.name());
            assertTrue(chain.getEndEffectorPos().distance(target) <= leastSquares + 1e-6,
                    method + ": " + chain.getEndEffectorPos().distance(target) + " against " + leastSquares);
        }
    }
}
