package io.github.iksolver.ik;

/**
 * One bounded Jacobian step of a chain toward a {@link Target} (a {@link Goal}): the heart of
 * {@link JointSystem#moveToTarget()}, {@link JointSystem#solve()} and {@link IkSolver}.
 *
 * <p>The error has three rows for a position or an orientation goal and six for a pose; the
 * orientation rows are weighted by a length per radian so that both kinds of error compare. The
 * step aims at most {@code maxStep} of that error toward the goal (target clamping, Buss and Kim),
 * solves for the joint change by the chosen method as an {@code m × m} system ({@code m <= 6}),
 * keeps every joint within its limits by fixing a joint that would cross at its limit and solving
 * again for the rest, and is taken only if it reduces the weighted error (halving it otherwise,
 * then trying the gradient direction). Accepted steps strictly reduce the error, so a chain never
 * oscillates: it converges, or comes to rest where no step helps. O(N) per step and allocation-free
 * once the work arrays fit the chain.
 */
final class TaskStepper {
    /** What a step did. */
    enum Outcome {
        /** The goal was already reached; nothing moved. */
        WITHIN_TOLERANCE,
        /** The joints moved and the error fell. */
        MOVED,
        /** No step in the solved directions reduces the error; nothing moved. */
        STALLED
    }

    /** Largest change of a rotating joint in one step (radians): a linear model means little beyond it. */
    static final double MAX_JOINT_STEP = Math.PI / 4;
    /** Largest change of a prismatic joint in one step, as a fraction of the reach. */
    static final double MAX_SLIDE_FRACTION = 0.25;
    /** Each pass fixes at least one more joint at a limit; past this many the rest just clamp. */
    private static final int MAX_LIMIT_PASSES = 6;
    private static final int MAX_HALVINGS = 8;
    /**
     * With adaptive damping, λ² = λ₀² + ERROR_DAMPING · ‖e‖². Sugihara's choice is one half;
     * swept from 0.005 to 0.4 on the robot protocol at the JIT's steady state, 0.12 to 0.15 gave
     * the lowest medians (0.2, the value before, was 5% slower on Panda), with no fewer solved.
     */
    static final double ERROR_DAMPING = 0.15;

    private double[] columns = new double[0];
    private double[] delta = new double[0];
    private double[] saved = new double[0];
    private boolean[] free = new boolean[0];
    private final SymmetricSystem system = new SymmetricSystem();
    private final double[] error = new double[6];
    private final double[] residual = new double[6];
    private final double[] sum = new double[6];
    private final double[] quaternion = new double[4];
    private int rows;
    /** What the last evaluation was of, so that the next step can reuse it. */
    private KinematicChain evaluatedChain;
    private long evaluatedChainRevision;
    private Target evaluatedTarget;
    private long evaluatedTargetRevision;
    private double evaluatedScale;
    private double weightedError;
    private double positionError;
    private double orientationError;
    /** Where the end effector was before the step under way, and how far the step may move it. */
    private double startX;
    private double startY;
    private double startZ;
    private double maxDisplacement;

    /** The weighted error (metres, with orientation rows scaled) after the last step or evaluation. */
    double weightedError() {
        return weightedError;
    }

    /** The distance from the end effector to the goal's position after the last step; 0 without one. */
    double positionError() {
        return positionError;
    }

    /** The angle between the end effector's and the goal's orientation after the last step; 0 without one. */
    double orientationError() {
        return orientationError;
    }

    /** Evaluates the error of the chain's current pose; returns the weighted error. */
    double evaluate(KinematicChain chain, Target goal, double rotationScale) {
        if (chain == evaluatedChain && chain.revision() == evaluatedChainRevision && goal == evaluatedTarget
                && goal.revision == evaluatedTargetRevision && rotationScale == evaluatedScale) {
            return weightedError;
        }
        evaluatedChain = chain;
        evaluatedChainRevision = chain.revision();
        evaluatedTarget = goal;
        evaluatedTargetRevision = goal.revision;
        evaluatedScale = rotationScale;
        chain.update();
        rows = goal.rows();
        int row = 0;
        positionError = 0;
        orientationError = 0;
        double squared = 0;
        if (goal.hasPosition) {
            error[0] = goal.x - chain.effector(0);
            error[1] = goal.y - chain.effector(1);
            error[2] = goal.z - chain.effector(2);
            double p = error[0] * error[0] + error[1] * error[1] + error[2] * error[2];
            positionError = Math.sqrt(p);
            squared += p;
            row = 3;
        }
        if (goal.hasOrientation) {
            orientationError = Orientations.error(goal.rotation, chain, error, row, rotationScale, quaternion);
            squared += error[row] * error[row] + error[row + 1] * error[row + 1] + error[row + 2] * error[row + 2];
        }
        weightedError = Math.sqrt(squared);
        return weightedError;
    }

    /** After {@link #evaluate}: whether the goal counts as reached. */
    boolean reached(Target goal, double rotationScale) {
        if (positionError > goal.distanceTolerance || orientationError > goal.angleTolerance) {
            return false;
        }
        int row = 0;
        if (goal.hasPosition) {
            for (int i = 0; i < 3; i++) {
                if (Math.abs(error[i]) > goal.axisTolerances[i]) {
                    return false;
                }
            }
            row = 3;
        }
        if (goal.hasOrientation) {
            for (int i = 0; i < 3; i++) {
                if (Math.abs(error[row + i]) > goal.axisTolerances[3 + i] * rotationScale) {
                    return false;
                }
            }
        }
        return true;
    }

    /**
     * Takes one step.
     *
     * @param damping λ of damped least squares (ignored by the other methods)
     * @param adaptive whether λ² grows with the squared weighted error (Levenberg-Marquardt
     *     damping after Sugihara: strong far from the goal, light near it)
     * @param maxStep the largest weighted error one step aims to remove
     * @param rotationScale the length per radian that weights orientation rows
     */
    Outcome step(KinematicChain chain, Target goal, SolverMethod method, double damping, boolean adaptive,
                 double maxStep, double rotationScale) {
        int n = chain.size();
        if (delta.length < n) {
            columns = new double[6 * n];
            delta = new double[n];
            saved = new double[n];
            free = new boolean[n];
        }
        chain.clampIntoLimits();
        double start = evaluate(chain, goal, rotationScale);
        if (reached(goal, rotationScale)) {
            return Outcome.WITHIN_TOLERANCE;
        }
        startX = chain.effector(0);
        startY = chain.effector(1);
        startZ = chain.effector(2);
        maxDisplacement = maxStep;
        double scale = start > maxStep ? maxStep / start : 1;
        for (int i = 0; i < rows; i++) {
            residual[i] = error[i] * scale;
        }
        int row = 0;
        if (goal.hasPosition) {
            chain.positionJacobian(columns, rows, 0);
            row = 3;
        }
        if (goal.hasOrientation) {
            chain.orientationJacobian(columns, rows, row, rotationScale);
        }
        double lambda = adaptive ? Math.sqrt(damping * damping + ERROR_DAMPING * start * start) : damping;
        solveWithinLimits(chain, n, method, lambda);
        Outcome outcome = lineSearch(chain, goal, rotationScale, start);
        if (outcome == Outcome.STALLED && method != SolverMethod.JACOBIAN_TRANSPOSE) {
            // The gradient is a descent direction wherever the error can fall at all; a
            // (pseudo)inverse step that overshoots its linear model may not be.
            for (int i = 0; i < rows; i++) {
                residual[i] = error[i] * scale;
            }
            solveWithinLimits(chain, n, SolverMethod.JACOBIAN_TRANSPOSE, lambda);
            outcome = lineSearch(chain, goal, rotationScale, start);
        }
        return outcome;
    }

    private void solveWithinLimits(KinematicChain chain, int n, SolverMethod method, double lambda) {
        for (int j = 0; j < n; j++) {
            free[j] = true;
            delta[j] = 0;
        }
        double maxSlide = MAX_SLIDE_FRACTION * chain.reach();
        for (int pass = 0; pass < MAX_LIMIT_PASSES; pass++) {
            direction(n, method, lambda);
            limitJointStep(chain, n, maxSlide);
            boolean clamped = false;
            for (int j = 0; j < n; j++) {
                if (!free[j] || chain.type(j) == KinematicChain.CONTINUOUS) {
                    continue;
                }
                double value = chain.value(j);
                double wanted = value + delta[j];
                double limited = Math.max(chain.minimum(j), Math.min(chain.maximum(j), wanted));
                if (limited != wanted) {
                    // Fix this joint at its limit and let the free joints take up what it cannot do.
                    delta[j] = limited - value;
                    free[j] = false;
                    int o = rows * j;
                    for (int i = 0; i < rows; i++) {
                        residual[i] -= columns[o + i] * delta[j];
                    }
                    clamped = true;
                }
            }
            if (!clamped) {
                return;
            }
        }
    }

    /** Fills delta for the free joints, so that J_free · delta ≈ residual. */
    private void direction(int n, SolverMethod method, double lambda) {
        if (method == SolverMethod.JACOBIAN_TRANSPOSE) {
            transposeDirection(n);
            return;
        }
        if (rows == 3) {
            threeRowDirection(n, method, lambda);
            return;
        }
        if (rows == 6) {
            sixRowDirection(n, method, lambda);
            return;
        }
        double[] gram = system.matrix(rows);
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
        system.solveUpper(method == SolverMethod.DAMPED_LEAST_SQUARES ? lambda : 0, residual);
        double[] y = system.solution();
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                int o = rows * j;
                double d = 0;
                for (int a = 0; a < rows; a++) {
                    d += columns[o + a] * y[a];
                }
                delta[j] = d;
            }
        }
    }

    /** The same for a position or an orientation goal, with the 3 × 3 sums kept in registers: the common case, and the hot one. */
    private void threeRowDirection(int n, SolverMethod method, double lambda) {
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
        system.reset(3);
        system.add(0, 0, a00);
        system.add(0, 1, a01);
        system.add(0, 2, a02);
        system.add(1, 1, a11);
        system.add(1, 2, a12);
        system.add(2, 2, a22);
        system.solve(method == SolverMethod.DAMPED_LEAST_SQUARES ? lambda : 0, residual);
        double y0 = system.y(0);
        double y1 = system.y(1);
        double y2 = system.y(2);
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                delta[j] = columns[3 * j] * y0 + columns[3 * j + 1] * y1 + columns[3 * j + 2] * y2;
            }
        }
    }

    /** The same for a pose, with the 21 sums of the 6 × 6 upper triangle kept in registers: the hot path of full-pose solves. */
    private void sixRowDirection(int n, SolverMethod method, double lambda) {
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
        double[] g = system.matrix(6);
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
        system.solveUpper(method == SolverMethod.DAMPED_LEAST_SQUARES ? lambda : 0, residual);
        double[] y = system.solution();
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

    /** Jacobian transpose with Buss's step length α = ⟨r, J Jᵀ r⟩ / ⟨J Jᵀ r, J Jᵀ r⟩. */
    private void transposeDirection(int n) {
        for (int a = 0; a < rows; a++) {
            sum[a] = 0;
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
                    sum[a] += columns[o + a] * g;
                }
            }
        }
        double along = 0;
        double squared = 0;
        for (int a = 0; a < rows; a++) {
            along += residual[a] * sum[a];
            squared += sum[a] * sum[a];
        }
        double alpha = squared > 0 ? along / squared : 0;
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                delta[j] *= alpha;
            }
        }
    }

    /** Scales the free joints' change so that none exceeds its cap; zeroes it if it is not finite. */
    private void limitJointStep(KinematicChain chain, int n, double maxSlide) {
        double scale = 1;
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                double cap = chain.type(j) == KinematicChain.PRISMATIC ? maxSlide : MAX_JOINT_STEP;
                double size = Math.abs(delta[j]);
                if (!(size <= cap)) {
                    scale = Double.isFinite(size) ? Math.min(scale, cap / size) : 0;
                }
            }
        }
        if (scale == 1) {
            return;
        }
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                delta[j] = Double.isFinite(delta[j]) ? delta[j] * scale : 0;
            }
        }
    }

    /**
     * Whether the end effector moved no farther than {@code maxStep} in this step: the error clamp
     * aims there, and this holds the nonlinear remainder to it too, so that a frame never jumps.
     */
    private boolean withinDisplacement(KinematicChain chain) {
        if (maxDisplacement == Double.POSITIVE_INFINITY) {
            return true;
        }
        double dx = chain.effector(0) - startX;
        double dy = chain.effector(1) - startY;
        double dz = chain.effector(2) - startZ;
        return dx * dx + dy * dy + dz * dz <= maxDisplacement * maxDisplacement;
    }

    private Outcome lineSearch(KinematicChain chain, Target goal, double rotationScale, double start) {
        chain.copyValuesTo(saved);
        double fraction = 1;
        for (int attempt = 0; attempt <= MAX_HALVINGS; attempt++) {
            chain.setValues(saved, delta, fraction);
            if (evaluate(chain, goal, rotationScale) < start && withinDisplacement(chain)) {
                return Outcome.MOVED;
            }
            fraction *= 0.5;
        }
        chain.setValues(saved);
        evaluate(chain, goal, rotationScale);
        return Outcome.STALLED;
    }
}
