package io.github.iksolver.engine.step;

import io.github.iksolver.engine.linalg.DenseCholesky;
import io.github.iksolver.engine.linalg.SymmetricEquations;

/**
 * The linear problem of one Jacobian step, and the kernels the {@link StepRule}s build on.
 *
 * <p>{@link #columns} holds the Jacobian joint by joint: {@code rows} values per joint, the rows of
 * every goal one after another (position rows, then orientation rows weighted by a length per
 * radian, each goal's rows scaled by the square root of its weight). A joint that does not move a
 * goal's effector has zeros there. {@link #residual} is the error the step aims to remove,
 * {@link #free} says which joints may move (the others are held at a limit), and a rule writes the
 * change into {@link #delta}.
 *
 * <p>Rows of the goals whose effectors lie in joint {@code j}'s subtree are
 * {@code [rowFrom[j], rowTo[j])}; outside them joint {@code j}'s column is zero, so the sums of a
 * tree's many goals skip them. Goals of several priority levels ({@link #rowLevel}) are solved
 * level by level, each in the null space of those above (Nakamura; Siciliano and Slotine).
 *
 * <p>Allocation-free once grown to the largest problem seen.
 */
public final class StepEquations {
    int n;
    int rows;
    double[] columns = new double[0];
    double[] residual = new double[6];
    double[] delta = new double[0];
    boolean[] free = new boolean[0];
    int[] rowFrom = new int[0];
    int[] rowTo = new int[0];
    /**
     * The first row of an active balance goal, -1 for none: one row of rank one (its two below are
     * zero), last of its component, nonzero for every joint that moves a mass. Solved beside the
     * other goals' structure by block elimination ({@link #solveWithBody}), over the ranges
     * {@link #rowFromApart}/{@link #rowToApart} that leave it out.
     */
    int bodyRow = -1;
    int[] rowFromApart = new int[0];
    int[] rowToApart = new int[0];
    /** Scratch of {@link #solveWithBody}: the cross column {@code J a} and {@code A⁻¹ J a}. */
    private double[] cross = new double[0];
    private double[] crossSolved = new double[0];
    /**
     * Independent blocks of rows, {@code [componentRow[c], componentRow[c + 1])}: see {@link GoalLayout#components}.
     */
    int components = 1;
    int[] componentRow = {0, 0};

    /** Goal {@code g} has the rows {@code [goalRow[g], goalRow[g + 1])}; {@code goalIndex[i]} is row i's goal. */
    int goals = 1;
    /**
     * Per goal: whether the Gram block of its own joints must be factored again ({@link BranchEquations}),
     * because a step began or one of those joints was fixed since.
     */
    boolean[] blockStale = new boolean[1];
    int[] goalRow = {0, 0};
    int[] goalIndex = new int[6];
    /** Each level's own damping (by its own error), for the rules that damp: see {@link PriorityLevels}. */
    double[] levelLambda = new double[1];
    /** The priority level of each row, 0 the highest, when {@link #levels} is above 1. */
    int[] rowLevel = new int[6];
    int levels = 1;

    private final SymmetricEquations small = new SymmetricEquations();
    private final DenseCholesky dense = new DenseCholesky();
    private final PriorityLevels priorities = new PriorityLevels();
    private final BranchEquations branches = new BranchEquations();
    /** Made on first use: only a solver set to SDLS needs it. */
    private SelectiveDamping selective;

    /** The workspace of {@link SelectivelyDampedRule}, this system's own. */
    SelectiveDamping selectiveDamping() {
        if (selective == null) {
            selective = new SelectiveDamping();
        }
        return selective;
    }

    /** The goal that row {@code row} belongs to. */
    int goalOf(int row) {
        return goalIndex[row];
    }
    /** The solution of the Gram system, for many rows, kept across the passes of one step. */
    private double[] y = new double[0];
    /** Per component: whether its block must be solved again (its rows or free joints changed since). */
    private boolean[] stale = new boolean[1];
    /** J Jᵀ r, for the transpose step. */
    private double[] sum = new double[6];

    /** Sizes the arrays for {@code joints} joints and {@code rowCount} rows (their contents are undefined). */
    void resize(int joints, int rowCount) {
        if (delta.length < joints) {
            delta = new double[joints];
            free = new boolean[joints];
        }
        if (columns.length < joints * rowCount) {
            columns = new double[joints * rowCount];
        }
        if (residual.length < rowCount) {
            residual = new double[rowCount];
            rowLevel = new int[rowCount];
            sum = new double[rowCount];
            goalIndex = new int[rowCount];
        }
        n = joints;
        rows = rowCount;
    }

    /**
     * Damped least squares over the free joints: {@code delta = Jᵀ (JJᵀ + λ²I)⁻¹ residual}, the
     * pseudo-inverse's where {@code lambda} is 0 (the singular directions then ignored); by
     * priority level where there are several.
     */
    void solveDamped(double lambda) {
        if (levels == 1 && (rows > SymmetricEquations.MAX || components > 1)) {
            manyRows(lambda);
            return;
        }
        if (levels > 1) {
            priorities.solve(this, lambda);
        } else if (rows == 3) {
            threeRows(lambda);
        } else if (rows == 6) {
            sixRows(lambda);
        } else {
            smallRows(lambda);
        }
    }

    /**
     * Starts a step: every joint free, no change yet, every block of rows to be solved. A rule's
     * first direction of the step follows.
     */
    void freeAll() {
        for (int j = 0; j < n; j++) {
            free[j] = true;
            delta[j] = 0;
        }
        if (rows <= SymmetricEquations.MAX && components == 1) {
            // One small block, solved whole every pass: nothing to mark.
            return;
        }
        if (stale.length < components) {
            stale = new boolean[components];
        }
        java.util.Arrays.fill(stale, 0, components, true);
        if (blockStale.length < goals) {
            blockStale = new boolean[goals];
        }
        java.util.Arrays.fill(blockStale, 0, goals, true);
    }

    /**
     * Fixes joint {@code j} at a change of {@code change} (a limit): the free joints are to take
     * up what it cannot do, so its column times the change leaves the residual, and only its
     * block of rows needs solving again.
     */
    void fix(int j, double change) {
        delta[j] = change;
        free[j] = false;
        int o = rows * j;
        boolean ranged = rows > SymmetricEquations.MAX || components > 1;
        int from = ranged ? rowFrom[j] : 0;
        int to = ranged ? rowTo[j] : rows;
        for (int i = from; i < to; i++) {
            residual[i] -= columns[o + i] * change;
        }
        // A joint's own goal block, by the ranges that leave an active balance row out (that row
        // spans every joint, and the blocks are of the other goals).
        int ownFrom = bodyRow >= 0 ? rowFromApart[j] : from;
        int ownTo = bodyRow >= 0 ? rowToApart[j] : to;
        if (ranged && ownFrom < ownTo && goalIndex[ownFrom] == goalIndex[ownTo - 1]) {
            blockStale[goalIndex[ownFrom]] = true;
        }
        if (ranged && from < to) {
            for (int c = 0; c < components; c++) {
                if (from >= componentRow[c] && from < componentRow[c + 1]) {
                    stale[c] = true;
                }
            }
        }
    }

    /** The 3 × 3 sums kept in registers: a position or an orientation goal, the common case and the hot one. */
    private void threeRows(double lambda) {
        double a00 = 0;
        double a01 = 0;
        double a02 = 0;
        double a11 = 0;
        double a12 = 0;
        double a22 = 0;
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                double cx = columns[3 * j];
                double cy = columns[3 * j + 1];
                double cz = columns[3 * j + 2];
                a00 += cx * cx;
                a01 += cx * cy;
                a02 += cx * cz;
                a11 += cy * cy;
                a12 += cy * cz;
                a22 += cz * cz;
            }
        }
        small.reset(3);
        small.add(0, 0, a00);
        small.add(0, 1, a01);
        small.add(0, 2, a02);
        small.add(1, 1, a11);
        small.add(1, 2, a12);
        small.add(2, 2, a22);
        small.solve(lambda, residual);
        double y0 = small.y(0);
        double y1 = small.y(1);
        double y2 = small.y(2);
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                delta[j] = columns[3 * j] * y0 + columns[3 * j + 1] * y1 + columns[3 * j + 2] * y2;
            }
        }
    }

    /** The 21 sums of the 6 × 6 upper triangle kept in registers: a pose, the hot path of full-pose solves. */
    private void sixRows(double lambda) {
        double s00 = 0, s01 = 0, s02 = 0, s03 = 0, s04 = 0, s05 = 0;
        double s11 = 0, s12 = 0, s13 = 0, s14 = 0, s15 = 0;
        double s22 = 0, s23 = 0, s24 = 0, s25 = 0;
        double s33 = 0, s34 = 0, s35 = 0;
        double s44 = 0, s45 = 0;
        double s55 = 0;
        for (int j = 0; j < n; j++) {
            if (!free[j]) {
                continue;
            }
            int o = 6 * j;
            double c0 = columns[o];
            double c1 = columns[o + 1];
            double c2 = columns[o + 2];
            double c3 = columns[o + 3];
            double c4 = columns[o + 4];
            double c5 = columns[o + 5];
            s00 += c0 * c0;
            s01 += c0 * c1;
            s02 += c0 * c2;
            s03 += c0 * c3;
            s04 += c0 * c4;
            s05 += c0 * c5;
            s11 += c1 * c1;
            s12 += c1 * c2;
            s13 += c1 * c3;
            s14 += c1 * c4;
            s15 += c1 * c5;
            s22 += c2 * c2;
            s23 += c2 * c3;
            s24 += c2 * c4;
            s25 += c2 * c5;
            s33 += c3 * c3;
            s34 += c3 * c4;
            s35 += c3 * c5;
            s44 += c4 * c4;
            s45 += c4 * c5;
            s55 += c5 * c5;
        }
        double[] g = small.matrix(6);
        g[0] = s00;
        g[1] = s01;
        g[2] = s02;
        g[3] = s03;
        g[4] = s04;
        g[5] = s05;
        g[7] = s11;
        g[8] = s12;
        g[9] = s13;
        g[10] = s14;
        g[11] = s15;
        g[14] = s22;
        g[15] = s23;
        g[16] = s24;
        g[17] = s25;
        g[21] = s33;
        g[22] = s34;
        g[23] = s35;
        g[28] = s44;
        g[29] = s45;
        g[35] = s55;
        small.solveUpper(lambda, residual);
        double[] y = small.solution();
        double y0 = y[0];
        double y1 = y[1];
        double y2 = y[2];
        double y3 = y[3];
        double y4 = y[4];
        double y5 = y[5];
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                int o = 6 * j;
                delta[j] = columns[o] * y0 + columns[o + 1] * y1 + columns[o + 2] * y2 + columns[o + 3] * y3
                        + columns[o + 4] * y4 + columns[o + 5] * y5;
            }
        }
    }

    /** Up to six rows in any other count (an orientation and a position split over two goals, say). */
    private void smallRows(double lambda) {
        double[] gram = small.matrix(rows);
        for (int j = 0; j < n; j++) {
            if (!free[j]) {
                continue;
            }
            int o = rows * j;
            for (int a = 0; a < rows; a++) {
                double ca = columns[o + a];
                int row = a * rows;
                for (int b = a; b < rows; b++) {
                    gram[row + b] += ca * columns[o + b];
                }
            }
        }
        // J⁺ = Jᵀ (J Jᵀ)⁺ and J* = (JᵀJ + λ²I)⁻¹ Jᵀ = Jᵀ (J Jᵀ + λ²I)⁻¹: an m × m solve either way.
        small.solveUpper(lambda, residual);
        transposeTimes(small.solution());
    }

    /**
     * Any number of rows: for each independent block of goals, the Gram matrix from each joint's
     * nonzero rows only, then a dense Cholesky solve of that block. Without damping (J+) a
     * trace-relative 1e-12 keeps it definite: beyond six rows the eigen-decomposition of
     * {@link SymmetricEquations} would cost more than the step.
     */
    private void manyRows(double lambda) {
        if (y.length < rows) {
            y = new double[rows];
        }
        for (int c = 0; c < components; c++) {
            if (!stale[c]) {
                continue;
            }
            stale[c] = false;
            int first = componentRow[c];
            int size = componentRow[c + 1] - first;
            if (bodyRow > first && bodyRow + 3 == first + size && solveWithBody(first, lambda)) {
                continue;
            }
            if (branches.solve(this, first, first + size, lambda, y)) {
                continue;
            }
            double[] gram = dense.matrix(size);
            for (int j = 0; j < n; j++) {
                int from = rowFrom[j];
                if (!free[j] || from < first || from >= first + size) {
                    continue;
                }
                int o = rows * j;
                int to = rowTo[j];
                for (int a = from; a < to; a++) {
                    double ca = columns[o + a];
                    if (ca == 0) {
                        continue;
                    }
                    int row = (a - first) * size - first;
                    for (int b = a; b < to; b++) {
                        gram[row + b] += ca * columns[o + b];
                    }
                }
            }
            double trace = 0;
            for (int a = 0; a < size; a++) {
                trace += gram[a * size + a];
            }
            double d = Math.max(lambda * lambda, 1e-12 * trace / size + Double.MIN_NORMAL);
            if (dense.factor(d)) {
                dense.solve(residual, first, y, first);
            } else {
                // Only rounding can make a damped Gram matrix indefinite: no step for this block rather than a wild
                // one.
                java.util.Arrays.fill(y, first, first + size, 0);
            }
        }
        transposeTimes(y);
    }

    /**
     * Solves a component whose last rows are an active balance goal ({@link #bodyRow}: one row
     * {@code a}, then two zeros) by block elimination over the other goals' solve:
     * with {@code A = J₁J₁ᵀ + λ²I} (the other rows, solved by {@link BranchEquations} with their own
     * structure), {@code g = J₁a} and {@code s = aᵀa + λ² − gᵀA⁻¹g}, the body row's
     * {@code y_b = (r_b − gᵀA⁻¹r₁) / s} and {@code y₁ = A⁻¹r₁ − A⁻¹g y_b}: two solves with one
     * factoring, instead of one dense factoring of every row. Returns false, touching nothing
     * the caller keeps, where the structured solve does not apply.
     */
    private boolean solveWithBody(int first, double lambda) {
        int body = bodyRow;
        int[] fullFrom = rowFrom;
        int[] fullTo = rowTo;
        rowFrom = rowFromApart;
        rowTo = rowToApart;
        try {
            if (!branches.solve(this, first, body, lambda, y)) {
                return false;
            }
            if (cross.length < rows) {
                cross = new double[rows];
                crossSolved = new double[rows];
            }
            java.util.Arrays.fill(cross, first, body, 0);
            double own = 0;
            for (int j = 0; j < n; j++) {
                if (!free[j]) {
                    continue;
                }
                int o = rows * j;
                double a = columns[o + body];
                if (a == 0) {
                    continue;
                }
                own += a * a;
                for (int i = rowFromApart[j]; i < rowToApart[j]; i++) {
                    cross[i] += columns[o + i] * a;
                }
            }
            branches.solveAgain(this, cross, crossSolved);
            double gu = 0;
            double gw = 0;
            for (int i = first; i < body; i++) {
                gu += cross[i] * y[i];
                gw += cross[i] * crossSolved[i];
            }
            double schur = own + lambda * lambda - gw;
            double yb = schur > 0 ? (residual[body] - gu) / schur : 0;
            for (int i = first; i < body; i++) {
                y[i] -= crossSolved[i] * yb;
            }
            y[body] = yb;
            y[body + 1] = 0;
            y[body + 2] = 0;
            return true;
        } finally {
            rowFrom = fullFrom;
            rowTo = fullTo;
        }
    }

    /** {@code delta = Jᵀ y} for the free joints, over each joint's nonzero rows. */
    private void transposeTimes(double[] y) {
        boolean ranged = rows > SymmetricEquations.MAX || components > 1;
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                int o = rows * j;
                double d = 0;
                int to = ranged ? rowTo[j] : rows;
                for (int a = ranged ? rowFrom[j] : 0; a < to; a++) {
                    d += columns[o + a] * y[a];
                }
                delta[j] = d;
            }
        }
    }

    /** Jacobian transpose with Buss's step length α = ⟨r, J Jᵀ r⟩ / ⟨J Jᵀ r, J Jᵀ r⟩. */
    void transposeStep() {
        double[] jjr = sum;
        for (int a = 0; a < rows; a++) {
            jjr[a] = 0;
        }
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                int o = rows * j;
                double g = 0;
                for (int a = 0; a < rows; a++) {
                    g += columns[o + a] * residual[a];
                }
                delta[j] = g;
                for (int a = 0; a < rows; a++) {
                    jjr[a] += columns[o + a] * g;
                }
            }
        }
        double along = 0;
        double squared = 0;
        for (int a = 0; a < rows; a++) {
            along += residual[a] * jjr[a];
            squared += jjr[a] * jjr[a];
        }
        double alpha = squared > 0 ? along / squared : 0;
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                delta[j] *= alpha;
            }
        }
    }
}
