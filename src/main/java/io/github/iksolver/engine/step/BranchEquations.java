package io.github.iksolver.engine.step;

import io.github.iksolver.engine.linalg.DenseCholesky;

/**
 * Solves {@code (J Jᵀ + λ²I) y = r} for goals on separate branches of a tree joined by a few
 * shared joints (two arms on one torso, five fingers on one wrist), by the Woodbury identity: with
 * {@code D} the block-diagonal Gram matrix of each goal's own joints plus {@code λ²I}, and
 * {@code U} the columns of the shared joints, {@code (D + UUᵀ)⁻¹ r = D⁻¹r − D⁻¹U S⁻¹ UᵀD⁻¹r} with
 * {@code S = I + UᵀD⁻¹U}. Each block is at most 6 × 6 and {@code S} is {@code k × k} for
 * {@code k} shared joints, so a step costs about what the branches would cost alone; {@code S}'s
 * eigenvalues are at least 1 and {@code D ≥ λ²I}, so the solve is as well conditioned as the
 * dense one. Used for a damped step ({@code λ > 0}) when the shared joints are fewer than half
 * the rows; otherwise the caller solves the dense system. Allocation-free once grown.
 *
 * <p>Longer than most classes here for its unrolled kernels: the Gram sums, factorings and solves
 * of the 3 × 3 and 6 × 6 blocks written out in registers (by {@code src/test/scripts/unrolled-blocks.py}),
 * which the step's hot path needs and which belong with the one structure they serve.
 */
public final class BranchEquations {
    private double[] blocks = new double[0];
    private double[] inverse = new double[0];
    private double[] w = new double[0];
    private double[] t = new double[0];
    private double[] s = new double[0];
    private int[] shared = new int[0];
    /** Per component (by its first row): the one shared joint, plus one, whose W is current; 0 for none. */
    private int[] cachedJoint = new int[0];
    private final DenseCholesky capacitance = new DenseCholesky();

    /**
     * Solves the rows {@code [first, end)} (one independent component, goals split at
     * {@code system.goalRow}) into {@code y[first..end)}; returns false, touching nothing, if the
     * shortcut does not apply.
     */
    boolean solve(StepEquations equations, int first, int end, double lambda, double[] y) {
        if (!(lambda > 0)) {
            return false;
        }
        int n = equations.n;
        int rows = equations.rows;
        int size = end - first;
        if (shared.length < n) {
            shared = new int[n];
        }
        int k = 0;
        for (int j = 0; j < n; j++) {
            // A joint that moves no goal has an empty range (and no column to share).
            if (equations.free[j] && equations.rowFrom[j] < equations.rowTo[j] && equations.rowFrom[j] >= first
                    && equations.rowFrom[j] < end
                            && equations.goalOf(equations.rowFrom[j]) != equations.goalOf(equations.rowTo[j] - 1)) {
                shared[k++] = j;
            }
        }
        if (2 * k >= size) {
            return false;
        }
        if (blocks.length < 21 * equations.goals) {
            blocks = new double[21 * equations.goals];
            inverse = new double[6 * equations.goals];
        }
        if (w.length < rows * Math.max(1, k)) {
            w = new double[rows * Math.max(1, k)];
        }
        if (t.length < Math.max(1, k)) {
            t = new double[Math.max(1, k)];
            s = new double[Math.max(1, k)];
        }
        double d = lambda * lambda;
        double[] c = equations.columns;
        // D: per goal (three or six rows), the Gram matrix of its own free joints plus λ²I, factored.
        int firstGoal = equations.goalOf(first);
        int lastGoal = equations.goalOf(end - 1);
        boolean refactored = false;
        for (int g = firstGoal; g <= lastGoal; g++) {
            if (!equations.blockStale[g]) {
                // Its joints are as they were at the last factoring in this step.
                continue;
            }
            refactored = true;
            int a = equations.goalRow[g];
            boolean six = equations.goalRow[g + 1] - a == 6;
            if (six) {
                gram6(equations, a, 21 * g);
            } else {
                gram3(equations, a, 21 * g);
            }
            if (!(six ? factor6(21 * g, 6 * g, d) : factor3(21 * g, 6 * g, d))) {
                return false;
            }
            equations.blockStale[g] = false;
        }
        // z = D⁻¹ r into y; W = D⁻¹ U, column p at w[p * rows].
        for (int i = first; i < end; i++) {
            y[i] = equations.residual[i];
        }
        blockSolve(equations, firstGoal, lastGoal, y, 0);
        // With one shared joint, W = D⁻¹u stands between the passes of a step while neither D nor
        // the joint changed (a pass after a limit fixed some other joint).
        if (cachedJoint.length < rows) {
            cachedJoint = new int[rows];
        }
        boolean reuse = k == 1 && !refactored && cachedJoint[first] == shared[0] + 1;
        cachedJoint[first] = k == 1 ? shared[0] + 1 : 0;
        for (int p = 0; p < k && !reuse; p++) {
            int o = rows * shared[p];
            int base = p * rows;
            for (int i = first; i < end; i++) {
                w[base + i] = c[o + i];
            }
            blockSolve(equations, firstGoal, lastGoal, w, base);
        }
        lastFirst = first;
        lastEnd = end;
        lastShared = k;
        lastFirstGoal = firstGoal;
        lastLastGoal = lastGoal;
        if (k == 0) {
            return true;
        }
        // S = I + Uᵀ W, t = Uᵀ z; then y = z − W S⁻¹ t.
        if (k == 1) {
            // One shared joint (a torso): S is the number 1 + u·w.
            int o = rows * shared[0];
            double sum = 0;
            for (int i = first; i < end; i++) {
                sum += c[o + i] * w[i];
            }
            oneShared = 1 + sum;
        } else {
            double[] matrix = capacitance.matrix(k);
            for (int p = 0; p < k; p++) {
                int o = rows * shared[p];
                for (int q = p; q < k; q++) {
                    int base = q * rows;
                    double sum = 0;
                    for (int i = first; i < end; i++) {
                        sum += c[o + i] * w[base + i];
                    }
                    matrix[p * k + q] = (p == q ? 1 : 0) + sum;
                }
            }
            if (!capacitance.factor(0)) {
                return false;
            }
        }
        correct(equations, y);
        return true;
    }

    /** What the last successful {@link #solve} factored, for {@link #solveAgain}. */
    private int lastFirst;
    private int lastEnd;
    private int lastShared;
    private int lastFirstGoal;
    private int lastLastGoal;
    private double oneShared;

    /**
     * After a {@link #solve} that returned true, with nothing changed since: solves the same system
     * for another right-hand side {@code rhs[first..end)} into {@code out[first..end)}, with the
     * blocks, {@code W} and {@code S} already factored.
     */
    void solveAgain(StepEquations equations, double[] rhs, double[] out) {
        System.arraycopy(rhs, lastFirst, out, lastFirst, lastEnd - lastFirst);
        blockSolve(equations, lastFirstGoal, lastLastGoal, out, 0);
        if (lastShared > 0) {
            correct(equations, out);
        }
    }

    /**
     * {@code v ← v − W S⁻¹ Uᵀ v} over the last solve's rows, with its {@code W} and {@code S}
     * factored: the shared joints' part of the Woodbury identity, once {@code v} is {@code D⁻¹ r}.
     */
    private void correct(StepEquations equations, double[] v) {
        int first = lastFirst;
        int end = lastEnd;
        int k = lastShared;
        double[] c = equations.columns;
        int rows = equations.rows;
        if (k == 1) {
            int o = rows * shared[0];
            double dot = 0;
            for (int i = first; i < end; i++) {
                dot += c[o + i] * v[i];
            }
            double coefficient = dot / oneShared;
            for (int i = first; i < end; i++) {
                v[i] -= w[i] * coefficient;
            }
            return;
        }
        for (int p = 0; p < k; p++) {
            int o = rows * shared[p];
            double dot = 0;
            for (int i = first; i < end; i++) {
                dot += c[o + i] * v[i];
            }
            t[p] = dot;
        }
        capacitance.solve(t, 0, s);
        for (int p = 0; p < k; p++) {
            int base = p * rows;
            double coefficient = s[p];
            for (int i = first; i < end; i++) {
                v[i] -= w[base + i] * coefficient;
            }
        }
    }

    /** {@code v[base + i] ← D⁻¹ v} over the goals' blocks. */
    private void blockSolve(StepEquations equations, int firstGoal, int lastGoal, double[] v, int base) {
        for (int g = firstGoal; g <= lastGoal; g++) {
            int a = equations.goalRow[g];
            if (equations.goalRow[g + 1] - a == 6) {
                solve6(21 * g, 6 * g, v, base + a);
            } else {
                solve3(21 * g, 6 * g, v, base + a);
            }
        }
    }

    // Unrolled for the two block sizes a goal has (three rows, six rows): these run in registers,
    // several times faster than loops this short. Written out by src/test/scripts/unrolled-blocks.py.

    /** The packed lower triangle of the Gram matrix of the free joints whose rows are exactly {@code [a, a + 3)}. */
    private void gram3(StepEquations equations, int a, int p) {
        double g00 = 0;
        double g10 = 0;
        double g11 = 0;
        double g20 = 0;
        double g21 = 0;
        double g22 = 0;
        double[] c = equations.columns;
        int rows = equations.rows;
        for (int j = 0; j < equations.n; j++) {
            if (!equations.free[j] || equations.rowFrom[j] != a || equations.rowTo[j] != a + 3) {
                continue;
            }
            int o = rows * j + a;
            double c0 = c[o + 0];
            double c1 = c[o + 1];
            double c2 = c[o + 2];
            g00 += c0 * c0;
            g10 += c1 * c0;
            g11 += c1 * c1;
            g20 += c2 * c0;
            g21 += c2 * c1;
            g22 += c2 * c2;
        }
        blocks[p + 0] = g00;
        blocks[p + 1] = g10;
        blocks[p + 2] = g11;
        blocks[p + 3] = g20;
        blocks[p + 4] = g21;
        blocks[p + 5] = g22;
    }

    /** The packed lower triangle of the Gram matrix of the free joints whose rows are exactly {@code [a, a + 6)}. */
    private void gram6(StepEquations equations, int a, int p) {
        double g00 = 0;
        double g10 = 0;
        double g11 = 0;
        double g20 = 0;
        double g21 = 0;
        double g22 = 0;
        double g30 = 0;
        double g31 = 0;
        double g32 = 0;
        double g33 = 0;
        double g40 = 0;
        double g41 = 0;
        double g42 = 0;
        double g43 = 0;
        double g44 = 0;
        double g50 = 0;
        double g51 = 0;
        double g52 = 0;
        double g53 = 0;
        double g54 = 0;
        double g55 = 0;
        double[] c = equations.columns;
        int rows = equations.rows;
        for (int j = 0; j < equations.n; j++) {
            if (!equations.free[j] || equations.rowFrom[j] != a || equations.rowTo[j] != a + 6) {
                continue;
            }
            int o = rows * j + a;
            double c0 = c[o + 0];
            double c1 = c[o + 1];
            double c2 = c[o + 2];
            double c3 = c[o + 3];
            double c4 = c[o + 4];
            double c5 = c[o + 5];
            g00 += c0 * c0;
            g10 += c1 * c0;
            g11 += c1 * c1;
            g20 += c2 * c0;
            g21 += c2 * c1;
            g22 += c2 * c2;
            g30 += c3 * c0;
            g31 += c3 * c1;
            g32 += c3 * c2;
            g33 += c3 * c3;
            g40 += c4 * c0;
            g41 += c4 * c1;
            g42 += c4 * c2;
            g43 += c4 * c3;
            g44 += c4 * c4;
            g50 += c5 * c0;
            g51 += c5 * c1;
            g52 += c5 * c2;
            g53 += c5 * c3;
            g54 += c5 * c4;
            g55 += c5 * c5;
        }
        blocks[p + 0] = g00;
        blocks[p + 1] = g10;
        blocks[p + 2] = g11;
        blocks[p + 3] = g20;
        blocks[p + 4] = g21;
        blocks[p + 5] = g22;
        blocks[p + 6] = g30;
        blocks[p + 7] = g31;
        blocks[p + 8] = g32;
        blocks[p + 9] = g33;
        blocks[p + 10] = g40;
        blocks[p + 11] = g41;
        blocks[p + 12] = g42;
        blocks[p + 13] = g43;
        blocks[p + 14] = g44;
        blocks[p + 15] = g50;
        blocks[p + 16] = g51;
        blocks[p + 17] = g52;
        blocks[p + 18] = g53;
        blocks[p + 19] = g54;
        blocks[p + 20] = g55;
    }

    /**
     * Factors the packed lower triangle of a 3 × 3 block at {@code p} (plus {@code d} on the diagonal) in place;
     * reciprocal pivots at {@code inverse[q..q + 3)}.
     */
    private boolean factor3(int p, int q, double d) {
        double a00 = blocks[p + 0];
        double a10 = blocks[p + 1];
        double a11 = blocks[p + 2];
        double a20 = blocks[p + 3];
        double a21 = blocks[p + 4];
        double a22 = blocks[p + 5];
        double s0 = a00 + d;
        if (!(s0 > 0)) {
            return false;
        }
        double i0 = 1 / Math.sqrt(s0);
        double l10 = a10 * i0;
        double s1 = a11 + d - l10 * l10;
        if (!(s1 > 0)) {
            return false;
        }
        double i1 = 1 / Math.sqrt(s1);
        double l20 = a20 * i0;
        double l21 = (a21 - l20 * l10) * i1;
        double s2 = a22 + d - l20 * l20 - l21 * l21;
        if (!(s2 > 0)) {
            return false;
        }
        double i2 = 1 / Math.sqrt(s2);
        inverse[q + 0] = i0;
        blocks[p + 1] = l10;
        inverse[q + 1] = i1;
        blocks[p + 3] = l20;
        blocks[p + 4] = l21;
        inverse[q + 2] = i2;
        return true;
    }

    /** {@code v[at..at + 3)} ← the block's inverse times it, after {@link #factor3}. */
    private void solve3(int p, int q, double[] v, int at) {
        double l10 = blocks[p + 1];
        double l20 = blocks[p + 3];
        double l21 = blocks[p + 4];
        double i0 = inverse[q + 0];
        double i1 = inverse[q + 1];
        double i2 = inverse[q + 2];
        double z0 = (v[at + 0]) * i0;
        double z1 = (v[at + 1] - l10 * z0) * i1;
        double z2 = (v[at + 2] - l20 * z0 - l21 * z1) * i2;
        double y2 = (z2) * i2;
        double y1 = (z1 - l21 * y2) * i1;
        double y0 = (z0 - l10 * y1 - l20 * y2) * i0;
        v[at + 0] = y0;
        v[at + 1] = y1;
        v[at + 2] = y2;
    }

    /**
     * Factors the packed lower triangle of a 6 × 6 block at {@code p} (plus {@code d} on the diagonal) in place;
     * reciprocal pivots at {@code inverse[q..q + 6)}.
     */
    private boolean factor6(int p, int q, double d) {
        double a00 = blocks[p + 0];
        double a10 = blocks[p + 1];
        double a11 = blocks[p + 2];
        double a20 = blocks[p + 3];
        double a21 = blocks[p + 4];
        double a22 = blocks[p + 5];
        double a30 = blocks[p + 6];
        double a31 = blocks[p + 7];
        double a32 = blocks[p + 8];
        double a33 = blocks[p + 9];
        double a40 = blocks[p + 10];
        double a41 = blocks[p + 11];
        double a42 = blocks[p + 12];
        double a43 = blocks[p + 13];
        double a44 = blocks[p + 14];
        double a50 = blocks[p + 15];
        double a51 = blocks[p + 16];
        double a52 = blocks[p + 17];
        double a53 = blocks[p + 18];
        double a54 = blocks[p + 19];
        double a55 = blocks[p + 20];
        double s0 = a00 + d;
        if (!(s0 > 0)) {
            return false;
        }
        double i0 = 1 / Math.sqrt(s0);
        double l10 = a10 * i0;
        double s1 = a11 + d - l10 * l10;
        if (!(s1 > 0)) {
            return false;
        }
        double i1 = 1 / Math.sqrt(s1);
        double l20 = a20 * i0;
        double l21 = (a21 - l20 * l10) * i1;
        double s2 = a22 + d - l20 * l20 - l21 * l21;
        if (!(s2 > 0)) {
            return false;
        }
        double i2 = 1 / Math.sqrt(s2);
        double l30 = a30 * i0;
        double l31 = (a31 - l30 * l10) * i1;
        double l32 = (a32 - l30 * l20 - l31 * l21) * i2;
        double s3 = a33 + d - l30 * l30 - l31 * l31 - l32 * l32;
        if (!(s3 > 0)) {
            return false;
        }
        double i3 = 1 / Math.sqrt(s3);
        double l40 = a40 * i0;
        double l41 = (a41 - l40 * l10) * i1;
        double l42 = (a42 - l40 * l20 - l41 * l21) * i2;
        double l43 = (a43 - l40 * l30 - l41 * l31 - l42 * l32) * i3;
        double s4 = a44 + d - l40 * l40 - l41 * l41 - l42 * l42 - l43 * l43;
        if (!(s4 > 0)) {
            return false;
        }
        double i4 = 1 / Math.sqrt(s4);
        double l50 = a50 * i0;
        double l51 = (a51 - l50 * l10) * i1;
        double l52 = (a52 - l50 * l20 - l51 * l21) * i2;
        double l53 = (a53 - l50 * l30 - l51 * l31 - l52 * l32) * i3;
        double l54 = (a54 - l50 * l40 - l51 * l41 - l52 * l42 - l53 * l43) * i4;
        double s5 = a55 + d - l50 * l50 - l51 * l51 - l52 * l52 - l53 * l53 - l54 * l54;
        if (!(s5 > 0)) {
            return false;
        }
        double i5 = 1 / Math.sqrt(s5);
        inverse[q + 0] = i0;
        blocks[p + 1] = l10;
        inverse[q + 1] = i1;
        blocks[p + 3] = l20;
        blocks[p + 4] = l21;
        inverse[q + 2] = i2;
        blocks[p + 6] = l30;
        blocks[p + 7] = l31;
        blocks[p + 8] = l32;
        inverse[q + 3] = i3;
        blocks[p + 10] = l40;
        blocks[p + 11] = l41;
        blocks[p + 12] = l42;
        blocks[p + 13] = l43;
        inverse[q + 4] = i4;
        blocks[p + 15] = l50;
        blocks[p + 16] = l51;
        blocks[p + 17] = l52;
        blocks[p + 18] = l53;
        blocks[p + 19] = l54;
        inverse[q + 5] = i5;
        return true;
    }

    /** {@code v[at..at + 6)} ← the block's inverse times it, after {@link #factor6}. */
    private void solve6(int p, int q, double[] v, int at) {
        double l10 = blocks[p + 1];
        double l20 = blocks[p + 3];
        double l21 = blocks[p + 4];
        double l30 = blocks[p + 6];
        double l31 = blocks[p + 7];
        double l32 = blocks[p + 8];
        double l40 = blocks[p + 10];
        double l41 = blocks[p + 11];
        double l42 = blocks[p + 12];
        double l43 = blocks[p + 13];
        double l50 = blocks[p + 15];
        double l51 = blocks[p + 16];
        double l52 = blocks[p + 17];
        double l53 = blocks[p + 18];
        double l54 = blocks[p + 19];
        double i0 = inverse[q + 0];
        double i1 = inverse[q + 1];
        double i2 = inverse[q + 2];
        double i3 = inverse[q + 3];
        double i4 = inverse[q + 4];
        double i5 = inverse[q + 5];
        double z0 = (v[at + 0]) * i0;
        double z1 = (v[at + 1] - l10 * z0) * i1;
        double z2 = (v[at + 2] - l20 * z0 - l21 * z1) * i2;
        double z3 = (v[at + 3] - l30 * z0 - l31 * z1 - l32 * z2) * i3;
        double z4 = (v[at + 4] - l40 * z0 - l41 * z1 - l42 * z2 - l43 * z3) * i4;
        double z5 = (v[at + 5] - l50 * z0 - l51 * z1 - l52 * z2 - l53 * z3 - l54 * z4) * i5;
        double y5 = (z5) * i5;
        double y4 = (z4 - l54 * y5) * i4;
        double y3 = (z3 - l43 * y4 - l53 * y5) * i3;
        double y2 = (z2 - l32 * y3 - l42 * y4 - l52 * y5) * i2;
        double y1 = (z1 - l21 * y2 - l31 * y3 - l41 * y4 - l51 * y5) * i1;
        double y0 = (z0 - l10 * y1 - l20 * y2 - l30 * y3 - l40 * y4 - l50 * y5) * i0;
        v[at + 0] = y0;
        v[at + 1] = y1;
        v[at + 2] = y2;
        v[at + 3] = y3;
        v[at + 4] = y4;
        v[at + 5] = y5;
    }
}
