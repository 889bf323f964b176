package io.github.iksolver.engine.step;

import io.github.iksolver.engine.linalg.DenseCholesky;

/**
 * Task-priority damped least squares (Nakamura; Siciliano and Slotine): the rows of level 0 are
 * solved first; each lower level is solved with its Jacobian projected into the null space of all
 * the levels above, {@code P = J_l (I − J_Aᵀ (J_A J_Aᵀ + εI)⁻¹ J_A)}, for what the levels above
 * left of its error, {@code r_l − J_l Δ}. So a lower level moves the joints only in ways that
 * leave the higher levels' effectors where they were (to first order), and gets the
 * least-squares best of what remains. The projector's ε is a trace-relative 1e-10: it keeps a
 * singular higher level solvable, and any ε ≥ 0 gives a projector with eigenvalues in
 * {@code [0, 1]}, so it is stable without more.
 *
 * <p>Dense over the free joints: priorities are for a few goals at a time (feet and hands), not
 * for a hundred. Allocation-free once grown.
 */
public final class PriorityLevels {
    private double[] projected = new double[0];
    private double[] step = new double[0];
    private int[] levelRows = new int[0];
    private int[] aboveRows = new int[0];
    private double[] levelResidual = new double[0];
    private double[] t = new double[0];
    private double[] z = new double[0];
    private final DenseCholesky above = new DenseCholesky();
    private final DenseCholesky level = new DenseCholesky();

    private void resize(int n, int rows) {
        if (step.length < n) {
            step = new double[n];
        }
        if (levelRows.length < rows) {
            levelRows = new int[rows];
            aboveRows = new int[rows];
            levelResidual = new double[rows];
            t = new double[rows];
            z = new double[rows];
        }
        if (projected.length < rows * n) {
            projected = new double[rows * n];
        }
    }

    void solve(StepEquations s, double lambda) {
        int n = s.n;
        int rows = s.rows;
        resize(n, rows);
        double[] c = s.columns;
        for (int j = 0; j < n; j++) {
            step[j] = 0;
        }
        int aboveCount = 0;
        for (int l = 0; l < s.levels; l++) {
            int count = 0;
            for (int i = 0; i < rows; i++) {
                if (s.rowLevel[i] == l) {
                    levelRows[count++] = i;
                }
            }
            if (count == 0) {
                continue;
            }
            for (int k = 0; k < count; k++) {
                int i = levelRows[k];
                int p = k * n;
                double done = 0;
                for (int j = 0; j < n; j++) {
                    double v = s.free[j] ? c[rows * j + i] : 0;
                    projected[p + j] = v;
                    done += v * step[j];
                }
                levelResidual[k] = s.residual[i] - done;
                if (aboveCount > 0) {
                    project(s, p, aboveCount);
                }
            }
            // A rule that asks for no damping (J+) gets none; the others damp each level by its own error.
            solveLevel(n, count, lambda == 0 ? 0 : s.levelLambda[l]);
            for (int k = 0; k < count; k++) {
                aboveRows[aboveCount++] = levelRows[k];
            }
            if (l + 1 < s.levels) {
                factorAbove(s, aboveCount);
            }
        }
        for (int j = 0; j < n; j++) {
            if (s.free[j]) {
                s.delta[j] = Double.isFinite(step[j]) ? step[j] : 0;
            }
        }
    }

    /** {@code p ← p − J_Aᵀ (J_A J_Aᵀ + εI)⁻¹ J_A p} for the row of {@link #projected} at offset {@code p}. */
    private void project(StepEquations s, int p, int aboveCount) {
        int n = s.n;
        int rows = s.rows;
        double[] c = s.columns;
        for (int a = 0; a < aboveCount; a++) {
            int i = aboveRows[a];
            double dot = 0;
            for (int j = 0; j < n; j++) {
                if (s.free[j]) {
                    dot += c[rows * j + i] * projected[p + j];
                }
            }
            t[a] = dot;
        }
        above.solve(t, 0, z);
        for (int j = 0; j < n; j++) {
            if (s.free[j]) {
                double d = 0;
                for (int a = 0; a < aboveCount; a++) {
                    d += c[rows * j + aboveRows[a]] * z[a];
                }
                projected[p + j] -= d;
            }
        }
    }

    /** {@code step += Pᵀ (P Pᵀ + λ²I)⁻¹ r} for this level's projected rows. */
    private void solveLevel(int n, int count, double lambda) {
        double[] gram = level.matrix(count);
        double trace = 0;
        for (int a = 0; a < count; a++) {
            for (int b = a; b < count; b++) {
                double dot = 0;
                for (int j = 0; j < n; j++) {
                    dot += projected[a * n + j] * projected[b * n + j];
                }
                gram[a * count + b] = dot;
            }
            trace += gram[a * count + a];
        }
        // Without damping (J+) a little keeps the directions the null space took away solvable.
        if (!level.factor(Math.max(lambda * lambda, 1e-12 * trace / count + Double.MIN_NORMAL))) {
            return;
        }
        level.solve(levelResidual, 0, z);
        for (int a = 0; a < count; a++) {
            double y = z[a];
            for (int j = 0; j < n; j++) {
                step[j] += projected[a * n + j] * y;
            }
        }
    }

    private void factorAbove(StepEquations s, int aboveCount) {
        int n = s.n;
        int rows = s.rows;
        double[] c = s.columns;
        double[] gram = above.matrix(aboveCount);
        double trace = 0;
        for (int a = 0; a < aboveCount; a++) {
            for (int b = a; b < aboveCount; b++) {
                double dot = 0;
                for (int j = 0; j < n; j++) {
                    if (s.free[j]) {
                        dot += c[rows * j + aboveRows[a]] * c[rows * j + aboveRows[b]];
                    }
                }
                gram[a * aboveCount + b] = dot;
            }
            trace += gram[a * aboveCount + a];
        }
        above.factor(1e-10 * trace / aboveCount + Double.MIN_NORMAL);
    }
}
