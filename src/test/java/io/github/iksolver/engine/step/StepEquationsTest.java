package io.github.iksolver.engine.step;

import io.github.iksolver.math.Matrix;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;

/**
 * The step kernels against the formula written with {@link Matrix}: {@code Δ = Jᵀ (JJᵀ + λ²I)⁻¹ r}
 * whichever path solves it (the 6-row registers, the shared-joint Woodbury blocks, the dense
 * Cholesky), and priority levels whose lower level leaves the higher one's motion unchanged.
 */
class StepEquationsTest {
    /**
     * Goals of 3 or 6 rows on branches: joint j moves the goals {@code [firstGoal[j], lastGoal[j]]}
     * (one goal: its own joint; several: a shared joint nearer the root).
     */
    private static StepEquations system(Random random, int[] goalRows, int[][] jointGoals) {
        int rows = 0;
        int[] goalRow = new int[goalRows.length + 1];
        for (int g = 0; g < goalRows.length; g++) {
            goalRow[g] = rows;
            rows += goalRows[g];
        }
        goalRow[goalRows.length] = rows;
        int n = jointGoals.length;
        StepEquations s = new StepEquations();
        s.resize(n, rows);
        s.goals = goalRows.length;
        s.goalRow = goalRow;
        for (int g = 0; g < goalRows.length; g++) {
            for (int i = goalRow[g]; i < goalRow[g + 1]; i++) {
                s.goalIndex[i] = g;
                s.rowLevel[i] = 0;
            }
        }
        s.rowFrom = new int[n];
        s.rowTo = new int[n];
        for (int j = 0; j < n; j++) {
            s.rowFrom[j] = goalRow[jointGoals[j][0]];
            s.rowTo[j] = goalRow[jointGoals[j][1] + 1];
            for (int i = 0; i < rows; i++) {
                s.columns[rows * j + i] = i >= s.rowFrom[j] && i < s.rowTo[j] ? random.nextGaussian() : 0;
            }
        }
        for (int i = 0; i < rows; i++) {
            s.residual[i] = random.nextGaussian();
        }
        s.components = 1;
        s.componentRow = new int[] {0, rows};
        s.levels = 1;
        s.freeAll();
        return s;
    }

    private static Matrix jacobian(StepEquations s) {
        double[] values = new double[s.rows * s.n];
        for (int j = 0; j < s.n; j++) {
            for (int i = 0; i < s.rows; i++) {
                values[i * s.n + j] = s.columns[s.rows * j + i];
            }
        }
        return Matrix.ofRowMajor(s.rows, s.n, values);
    }

    private static double[] expected(StepEquations s, double lambda) {
        Matrix j = jacobian(s);
        Matrix gram = j.multiply(j.transpose()).add(Matrix.identity(s.rows).multiply(lambda * lambda));
        Matrix r = Matrix.ofRowMajor(s.rows, 1, java.util.Arrays.copyOf(s.residual, s.rows));
        Matrix delta = j.transpose().multiply(gram.inverse().multiply(r));
        double[] out = new double[s.n];
        for (int i = 0; i < s.n; i++) {
            out[i] = delta.get(i, 0);
        }
        return out;
    }

    private static void check(StepEquations s, double lambda, String what) {
        double[] wanted = expected(s, lambda);
        s.solveDamped(lambda);
        for (int j = 0; j < s.n; j++) {
            assertEquals(wanted[j], s.delta[j], 1e-9 * (1 + Math.abs(wanted[j])), what + ", joint " + j);
        }
    }

    @Test
    void everyPathSolvesTheDampedLeastSquaresStep() {
        Random random = new Random(42);
        for (int trial = 0; trial < 50; trial++) {
            double lambda = 0.05 + random.nextDouble();
            // Two poses on one torso joint: Woodbury over two 6 × 6 blocks.
            check(system(random, new int[] {6, 6}, new int[][] {{0, 1}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0},
                {0, 0}, {0, 0}, {1, 1}, {1, 1}, {1, 1}, {1, 1}, {1, 1}, {1, 1}, {1, 1}}), lambda, "two arms");
            // Five fingertips on two wrist joints, fingers of four joints.
            int[][] hand = new int[22][];
            hand[0] = new int[] {0, 4};
            hand[1] = new int[] {0, 4};
            for (int j = 2; j < 22; j++) {
                hand[j] = new int[] {(j - 2) / 4, (j - 2) / 4};
            }
            check(system(random, new int[] {3, 3, 3, 3, 3}, hand), lambda, "hand");
            // Mostly shared joints: the dense Cholesky.
            check(system(random, new int[] {3, 6, 3}, new int[][] {{0, 2}, {0, 2}, {0, 1}, {1, 2}, {0, 2}, {0, 1},
                {1, 2}, {1, 1}, {2, 2}}), lambda, "dense");
            // One pose: the six-row registers.
            check(system(random, new int[] {6}, new int[][] {{0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0},
                {0, 0}}), lambda, "one pose");
        }
    }

    /**
     * Two arms' poses on a torso joint and, last, an active balance goal's rows: one row every joint
     * moves, then two zeros. Its rows are left out of the ranges the structured solve sees.
     */
    private static StepEquations withBalance(Random random) {
        int[][] arms = {{0, 1}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {1, 1}, {1, 1}, {1, 1}, {1, 1},
            {1, 1}, {1, 1}, {1, 1}, {2, 2}};
        StepEquations s = system(random, new int[] {6, 6, 3}, arms);
        int body = 12;
        s.rowFromApart = s.rowFrom.clone();
        s.rowToApart = s.rowTo.clone();
        for (int j = 0; j < s.n; j++) {
            int o = s.rows * j;
            s.columns[o + body] = random.nextGaussian();
            s.columns[o + body + 1] = 0;
            s.columns[o + body + 2] = 0;
            if (s.rowFromApart[j] == body) {
                // A joint that moves only the body: no range among the other goals.
                s.rowFromApart[j] = 0;
                s.rowToApart[j] = 0;
            }
            s.rowTo[j] = s.rows;
        }
        s.residual[body + 1] = 0;
        s.residual[body + 2] = 0;
        s.bodyRow = body;
        return s;
    }

    @Test
    void anActiveBalanceRowIsSolvedBesideTheOtherGoalsAsTheFormulaSolvesIt() {
        Random random = new Random(7);
        for (int trial = 0; trial < 50; trial++) {
            double lambda = 0.05 + random.nextDouble();
            check(withBalance(random), lambda, "balance beside two arms");
            // A joint of each arm and the torso fixed at a limit: the blocks and the rows solved again.
            StepEquations s = withBalance(random);
            s.solveDamped(lambda);
            for (int j : new int[] {0, 3, 9}) {
                double change = 0.1 * random.nextGaussian();
                s.fix(j, change);
                for (int i = 0; i < s.rows; i++) {
                    s.columns[s.rows * j + i] = 0;
                }
            }
            double[] wanted = expected(s, lambda);
            s.solveDamped(lambda);
            for (int j = 0; j < s.n; j++) {
                if (s.free[j]) {
                    assertEquals(wanted[j], s.delta[j], 1e-9 * (1 + Math.abs(wanted[j])), "after fixing, joint " + j);
                }
            }
        }
    }

    @Test
    void aLowerLevelMovesOnlyInTheHigherLevelsNullSpace() {
        Random random = new Random(7);
        for (int trial = 0; trial < 50; trial++) {
            StepEquations s = system(random, new int[] {3, 3}, new int[][] {{0, 1}, {0, 1}, {0, 0}, {0, 0}, {1, 1},
                {1, 1}, {1, 1}, {0, 1}});
            double lambda = 0.01;
            s.levelLambda = new double[] {lambda, lambda};
            s.levels = 2;
            for (int i = 3; i < 6; i++) {
                s.rowLevel[i] = 1;
            }
            s.solveDamped(lambda);
            double[] both = s.delta.clone();
            // The level-0 motion J0·Δ must equal that of the step solved for level 0 alone.
            double[] levelZero = new double[s.n];
            StepEquations only = new StepEquations();
            only.resize(s.n, 3);
            for (int j = 0; j < s.n; j++) {
                System.arraycopy(s.columns, s.rows * j, only.columns, 3 * j, 3);
            }
            System.arraycopy(s.residual, 0, only.residual, 0, 3);
            only.rowFrom = new int[s.n];
            only.rowTo = new int[s.n];
            only.freeAll();
            only.solveDamped(lambda);
            System.arraycopy(only.delta, 0, levelZero, 0, s.n);
            for (int i = 0; i < 3; i++) {
                double motionBoth = 0;
                double motionAlone = 0;
                for (int j = 0; j < s.n; j++) {
                    motionBoth += s.columns[s.rows * j + i] * both[j];
                    motionAlone += s.columns[s.rows * j + i] * levelZero[j];
                }
                assertEquals(motionAlone, motionBoth, 1e-6, "trial " + trial + ", row " + i);
            }
        }
    }
}
