package io.github.iksolver.ik;

/**
 * One bounded Jacobian step of a chain toward a position: the heart of
 * {@link JointSystem#moveToTarget()}.
 *
 * <p>The step aims at the target, or at a point at most {@code maxStep} toward it (target
 * clamping, Buss and Kim), solves for the joint change by the chosen method, keeps every joint
 * within its limits by fixing a joint that would cross at its limit and solving again for the
 * rest, and accepts the result only if it brings the end effector closer (halving it otherwise).
 * Because accepted steps strictly reduce the distance, a chain never oscillates: it converges,
 * or comes to rest where no step helps. Every operation is O(N) and allocation-free once the work
 * arrays fit the chain.
 */
final class PositionStepper {
    /** What a step did. */
    enum Outcome {
        /** The end effector was already within tolerance; nothing moved. */
        WITHIN_TOLERANCE,
        /** The joints moved and the end effector came closer. */
        MOVED,
        /** No step in the solved direction brings the end effector closer; nothing moved. */
        STALLED
    }

    /** Largest change of one joint in one step (radians): a linear model means little beyond it. */
    private static final double MAX_JOINT_STEP = Math.PI / 4;
    /** Each pass fixes at least one more joint at a limit; past this many the rest just clamp. */
    private static final int MAX_LIMIT_PASSES = 6;
    private static final int MAX_HALVINGS = 8;

    private double[] columns = new double[0];
    private double[] delta = new double[0];
    private double[] saved = new double[0];
    private boolean[] free = new boolean[0];
    private final Symmetric3 system = new Symmetric3();
    private double error;

    /** The distance from the end effector to the target after the last step. */
    double error() {
        return error;
    }

    Outcome step(KinematicChain chain, double targetX, double targetY, double targetZ, SolverMethod method,
                 double damping, double maxStep, double tolerance) {
        int n = chain.size();
        if (columns.length < 3 * n) {
            columns = new double[3 * n];
            delta = new double[n];
            saved = new double[n];
            free = new boolean[n];
        }
        chain.clampIntoLimits();
        chain.update();
        double ex = targetX - chain.effector(0);
        double ey = targetY - chain.effector(1);
        double ez = targetZ - chain.effector(2);
        double start = Math.sqrt(ex * ex + ey * ey + ez * ez);
        error = start;
        if (start <= tolerance) {
            return Outcome.WITHIN_TOLERANCE;
        }
        if (start > maxStep) {
            double scale = maxStep / start;
            ex *= scale;
            ey *= scale;
            ez *= scale;
        }
        chain.jacobianColumns(columns);
        solveWithinLimits(chain, n, method, damping, ex, ey, ez);
        Outcome outcome = lineSearch(chain, targetX, targetY, targetZ, start);
        if (outcome == Outcome.STALLED && method != SolverMethod.JACOBIAN_TRANSPOSE) {
            // The gradient is a descent direction wherever the error can fall at all; a
            // (pseudo)inverse step that overshoots its linear model may not be.
            solveWithinLimits(chain, n, SolverMethod.JACOBIAN_TRANSPOSE, damping, ex, ey, ez);
            outcome = lineSearch(chain, targetX, targetY, targetZ, start);
        }
        return outcome;
    }

    private void solveWithinLimits(KinematicChain chain, int n, SolverMethod method, double damping,
                                   double rx, double ry, double rz) {
        for (int j = 0; j < n; j++) {
            free[j] = true;
            delta[j] = 0;
        }
        for (int pass = 0; pass < MAX_LIMIT_PASSES; pass++) {
            direction(n, method, damping, rx, ry, rz);
            boolean clamped = false;
            for (int j = 0; j < n; j++) {
                if (!free[j]) {
                    continue;
                }
                double angle = chain.angle(j);
                double wanted = angle + delta[j];
                double limited = Math.max(chain.minimum(j), Math.min(chain.maximum(j), wanted));
                if (limited != wanted) {
                    // Fix this joint at its limit and let the free joints take up what it cannot do.
                    delta[j] = limited - angle;
                    free[j] = false;
                    rx -= columns[3 * j] * delta[j];
                    ry -= columns[3 * j + 1] * delta[j];
                    rz -= columns[3 * j + 2] * delta[j];
                    clamped = true;
                }
            }
            if (!clamped) {
                return;
            }
        }
    }

    /** Fills delta for the free joints, so that J_free · delta ≈ r. */
    private void direction(int n, SolverMethod method, double damping, double rx, double ry, double rz) {
        if (method == SolverMethod.JACOBIAN_TRANSPOSE) {
            transposeDirection(n, rx, ry, rz);
        } else {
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
            // J⁺ = Jᵀ (J Jᵀ)⁺ and J* = (JᵀJ + λ²I)⁻¹ Jᵀ = Jᵀ (J Jᵀ + λ²I)⁻¹: a 3×3 solve either way.
            double lambda = method == SolverMethod.DAMPED_LEAST_SQUARES ? damping : 0;
            system.solve(a00, a01, a02, a11, a12, a22, lambda, rx, ry, rz);
            double y0 = system.y(0);
            double y1 = system.y(1);
            double y2 = system.y(2);
            for (int j = 0; j < n; j++) {
                if (free[j]) {
                    delta[j] = columns[3 * j] * y0 + columns[3 * j + 1] * y1 + columns[3 * j + 2] * y2;
                }
            }
        }
        limitJointStep(n);
    }

    /** Jacobian transpose with Buss's step length α = ⟨r, J Jᵀ r⟩ / ⟨J Jᵀ r, J Jᵀ r⟩. */
    private void transposeDirection(int n, double rx, double ry, double rz) {
        double sx = 0;
        double sy = 0;
        double sz = 0;
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                double cx = columns[3 * j];
                double cy = columns[3 * j + 1];
                double cz = columns[3 * j + 2];
                double g = cx * rx + cy * ry + cz * rz;
                delta[j] = g;
                sx += cx * g;
                sy += cy * g;
                sz += cz * g;
            }
        }
        double ss = sx * sx + sy * sy + sz * sz;
        double alpha = ss > 0 ? (rx * sx + ry * sy + rz * sz) / ss : 0;
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                delta[j] *= alpha;
            }
        }
    }

    /** Scales the free joints' change so that none exceeds MAX_JOINT_STEP; zeroes it if it is not finite. */
    private void limitJointStep(int n) {
        double largest = 0;
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                largest = Math.max(largest, Math.abs(delta[j]));
            }
        }
        if (largest <= MAX_JOINT_STEP) {
            return;
        }
        double scale = Double.isFinite(largest) ? MAX_JOINT_STEP / largest : 0;
        for (int j = 0; j < n; j++) {
            if (free[j]) {
                delta[j] = Double.isFinite(delta[j]) ? delta[j] * scale : 0;
            }
        }
    }

    private Outcome lineSearch(KinematicChain chain, double targetX, double targetY, double targetZ,
                               double start) {
        chain.copyAnglesTo(saved);
        double fraction = 1;
        for (int attempt = 0; attempt <= MAX_HALVINGS; attempt++) {
            chain.setAngles(saved, delta, fraction);
            chain.update();
            double dx = targetX - chain.effector(0);
            double dy = targetY - chain.effector(1);
            double dz = targetZ - chain.effector(2);
            double reached = Math.sqrt(dx * dx + dy * dy + dz * dz);
            if (reached < start) {
                error = reached;
                return Outcome.MOVED;
            }
            fraction *= 0.5;
        }
        chain.setAngles(saved);
        chain.update();
        error = start;
        return Outcome.STALLED;
    }
}
