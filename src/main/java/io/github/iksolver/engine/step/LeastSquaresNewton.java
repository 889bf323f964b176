package io.github.iksolver.engine.step;

import io.github.iksolver.engine.goals.EffectorGoal;
import io.github.iksolver.engine.goals.GoalErrors;
import io.github.iksolver.engine.goals.GoalLayout;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.linalg.DenseCholesky;

import java.util.Arrays;

/**
 * Newton's method on the weighted least-squares error of goals some of which lie out of reach:
 * the end of every descent of such a solve, from where the aimed steps ({@link OutOfReachGoals})
 * came to rest. Those steps converge only slowly to the optimum, and where goals share joints
 * with the one out of reach they compromise by its aim rather than by its error. A far goal's
 * residual is many times the arm's length, so the Gauss-Newton model {@code JᵀWJ} misses most of
 * the curvature, {@code −Σ wᵢ eᵢ ∇²pᵢ}; this adds that term for every position goal (the goals
 * close to theirs matter too, on short fingers), from the joints' world axes and origins, and
 * converges in a few steps to the optimum of {@code ½ Σ w ‖e‖²} (the error rows as everywhere:
 * positions, orientations scaled by the length per radian, whose own curvature is left out).
 * Levenberg-Marquardt damping keeps each system definite; a joint at a limit that the gradient
 * pushes outward is held, as is one the step would carry beyond a limit; a step must lower the
 * error.
 *
 * <p>For trees of revolute, continuous and prismatic joints, up to {@value #MOST_JOINTS} of them
 * moving the goals (a dense system of that size a step); others keep the aimed answer.
 * Allocation-free once grown; confined to its solver's thread.
 */
public final class LeastSquaresNewton {
    /** The most joints a polish solves for: a step costs {@code n³/6}, a few milliseconds at 100 joints. */
    public static final int MOST_JOINTS = 128;
    /**
     * The most in a frame of the main loop, whose plans are sought a few steps a frame: a polish is
     * not cut into slices, and one of 60 joints takes milliseconds; one of 16 stays well within a
     * frame.
     */
    public static final int MOST_JOINTS_IN_A_FRAME = 16;
    /** The most steps of one polish: Newton's method, once near, gains digits a step. */
    static final int MOST_STEPS = 24;
    /** Tries of a step at ever stronger damping before the polish ends. */
    private static final int MOST_TRIES = 12;

    private final GoalErrors errors = new GoalErrors();
    private final DenseCholesky cholesky = new DenseCholesky();
    /** The joints solved for, and each chain joint's index among them (-1: not one). */
    private int[] joints = new int[0];
    private int[] local = new int[0];
    private double[] columns = new double[0];
    private double[] hessian = new double[0];
    private double[] gradient = new double[0];
    private double[] step = new double[0];
    private double[] start = new double[0];
    private double[] residual = new double[0];
    private boolean[] held = new boolean[0];
    private boolean[] fixed = new boolean[0];
    private double[] fixedStep = new double[0];
    /** Each pass holds at least one more joint at a limit; past this many the rest just clamp. */
    private static final int MOST_LIMIT_PASSES = 6;

    /**
     * Polishes the chain's configuration for {@code goals}; returns the steps taken (each a
     * lowered error), -1 where the tree or a goal is not of the kind it takes (a goal on the centre of
     * mass) or more than {@code mostJoints}
     * (at most {@link #MOST_JOINTS}) joints move the goals.
     */
    public int polish(KinematicTree chain, GoalSet goals, double rotationScale, double tolerance, int mostJoints) {
        int n = chain.size();
        double error = errors.evaluate(chain, goals, rotationScale);
        for (int k = 0; k < errors.goalCount(); k++) {
            if (errors.goal(k).centerOfMass || errors.goal(k).gaze) {
                // Their second derivatives are not the effectors' this method builds.
                return -1;
            }
        }
        int count = selectJoints(chain, n);
        if (count == 0 || count > mostJoints) {
            return -1;
        }
        int rows = errors.layout.rows;
        if (columns.length < rows * n) {
            columns = new double[rows * n];
        }
        if (start.length < n) {
            start = new double[n];
        }
        if (residual.length < rows) {
            residual = new double[rows];
        }
        double damping = 1e-9;
        int taken = 0;
        for (int s = 0; s < MOST_STEPS; s++) {
            fill(chain, goals, rotationScale, count);
            chain.copyValuesTo(start);
            boolean better = false;
            for (int t = 0; t < MOST_TRIES && !better; t++, damping *= 8) {
                if (!solve(chain, count, damping)) {
                    continue;
                }
                // The decrease of ½‖e‖² the model predicts, gᵀΔ at most: where that moves the error
                // by less than a thousandth of the tolerance, the optimum is reached.
                double predicted = 0;
                for (int a = 0; a < count; a++) {
                    predicted += gradient[a] * step[a];
                }
                if (predicted < 1e-3 * tolerance * error) {
                    return taken;
                }
                for (int a = 0; a < count; a++) {
                    int j = joints[a];
                    double value = start[j] + step[a];
                    if (chain.type(j) != KinematicTree.CONTINUOUS) {
                        value = Math.max(chain.minimum(j), Math.min(chain.maximum(j), value));
                    }
                    chain.setValue(j, value);
                }
                double trial = errors.evaluate(chain, goals, rotationScale);
                if (trial < error) {
                    better = true;
                    boolean converged = error - trial < 1e-3 * tolerance;
                    error = trial;
                    taken++;
                    damping = Math.max(1e-12, damping / 64);
                    if (converged) {
                        return taken;
                    }
                } else {
                    chain.setValues(start);
                    errors.evaluate(chain, goals, rotationScale);
                }
            }
            if (!better) {
                break;
            }
        }
        return taken;
    }

    /** The joints that move some goal, if none is a ball; returns how many (0 with a ball). */
    private int selectJoints(KinematicTree chain, int n) {
        if (local.length < n) {
            local = new int[n];
            joints = new int[n];
        }
        int count = 0;
        for (int j = 0; j < n; j++) {
            local[j] = -1;
            if (errors.movesGoal(j)) {
                if (chain.isBall(j)) {
                    return 0;
                }
                local[j] = count;
                joints[count++] = j;
            }
        }
        if (hessian.length < count * count) {
            hessian = new double[count * count];
            gradient = new double[count];
            step = new double[count];
            held = new boolean[count];
            fixed = new boolean[count];
            fixedStep = new double[count];
        }
        return count;
    }

    /** The Hessian (Gauss-Newton's and the positions' second-order term) and the descent direction, here. */
    private void fill(KinematicTree chain, GoalSet goals, double rotationScale, int count) {
        GoalLayout layout = errors.layout;
        int rows = layout.rows;
        Arrays.fill(hessian, 0, count * count, 0);
        Arrays.fill(gradient, 0, count, 0);
        for (int k = 0; k < layout.count; k++) {
            EffectorGoal goal = layout.target(k);
            int row = layout.rowStart[k];
            double root = Math.sqrt(goal.weight);
            if (goal.hasPosition) {
                chain.positionJacobian(goal.effector, columns, rows, row);
                row += 3;
            }
            if (goal.hasOrientation) {
                chain.orientationJacobian(goal.effector, columns, rows, row, rotationScale);
            }
            for (int i = layout.rowStart[k]; i < layout.rowStart[k] + goal.rows(); i++) {
                residual[i] = root * errors.error[i];
                for (int a = 0; a < count; a++) {
                    columns[rows * joints[a] + i] *= root;
                }
            }
        }
        for (int a = 0; a < count; a++) {
            int oa = rows * joints[a];
            double g = 0;
            for (int i = 0; i < rows; i++) {
                g += columns[oa + i] * residual[i];
            }
            gradient[a] = g;
            for (int b = a; b < count; b++) {
                int ob = rows * joints[b];
                double h = 0;
                for (int i = 0; i < rows; i++) {
                    h += columns[oa + i] * columns[ob + i];
                }
                hessian[a * count + b] = h;
            }
        }
        for (int i = 0; i < goals.count(); i++) {
            if (goals.get(i).hasPosition) {
                addCurvature(chain, goals.get(i), count);
            }
        }
        for (int a = 0; a < count; a++) {
            int j = joints[a];
            double v = chain.value(j);
            boolean continuous = chain.type(j) == KinematicTree.CONTINUOUS;
            held[a] = !continuous
                    && (v <= chain.minimum(j) && gradient[a] < 0 || v >= chain.maximum(j) && gradient[a] > 0);
        }
    }

    /**
     * Adds {@code −w Σᵢ eᵢ ∂²pᵢ/∂qₐ∂q_b} for the position of a goal out of reach: with {@code a}
     * above or at {@code b} on the effector's path, {@code ∂p/∂q_b = ω_b × (p − o_b)} (revolute)
     * or {@code ω_b} (prismatic), whose change with a revolute {@code a} above is
     * {@code (ωₐ × ω_b) × (p − o_b) + ω_b × (ωₐ × (p − o_b))}, respectively {@code ωₐ × ω_b}, and
     * nothing with a prismatic {@code a}.
     */
    private void addCurvature(KinematicTree chain, EffectorGoal goal, int count) {
        int e = goal.effector;
        double px = chain.effector(e, 0);
        double py = chain.effector(e, 1);
        double pz = chain.effector(e, 2);
        double ex = goal.weight * (goal.x - px);
        double ey = goal.weight * (goal.y - py);
        double ez = goal.weight * (goal.z - pz);
        for (int b = chain.effectorJoint(e); b >= 0; b = chain.parent(b)) {
            int lb = local[b];
            double bx = chain.worldAxis(b, 0);
            double by = chain.worldAxis(b, 1);
            double bz = chain.worldAxis(b, 2);
            boolean prismaticB = chain.type(b) == KinematicTree.PRISMATIC;
            double rx = px - chain.position(b, 0);
            double ry = py - chain.position(b, 1);
            double rz = pz - chain.position(b, 2);
            for (int a = b; a >= 0; a = chain.parent(a)) {
                if (chain.type(a) == KinematicTree.PRISMATIC) {
                    continue;
                }
                double ax = chain.worldAxis(a, 0);
                double ay = chain.worldAxis(a, 1);
                double az = chain.worldAxis(a, 2);
                // ωₐ × ω_b
                double cx = ay * bz - az * by;
                double cy = az * bx - ax * bz;
                double cz = ax * by - ay * bx;
                double vx;
                double vy;
                double vz;
                if (prismaticB) {
                    vx = cx;
                    vy = cy;
                    vz = cz;
                } else {
                    // (ωₐ × ω_b) × r + ω_b × (ωₐ × r)
                    double qx = ay * rz - az * ry;
                    double qy = az * rx - ax * rz;
                    double qz = ax * ry - ay * rx;
                    vx = cy * rz - cz * ry + by * qz - bz * qy;
                    vy = cz * rx - cx * rz + bz * qx - bx * qz;
                    vz = cx * ry - cy * rx + bx * qy - by * qx;
                }
                double term = -(ex * vx + ey * vy + ez * vz);
                int la = local[a];
                int low = Math.min(la, lb);
                int high = Math.max(la, lb);
                hessian[low * count + high] += term;
            }
        }
    }

    /**
     * Solves {@code (H + d·s I) Δ = g} ({@code s} the largest diagonal entry) for the joints not
     * held; a joint the step would carry beyond a limit is then held at that limit, its share
     * moved to the right-hand side, and the rest solved again. Returns false if a system is not
     * definite.
     */
    private boolean solve(KinematicTree chain, int count, double damping) {
        double scale = Double.MIN_NORMAL;
        for (int a = 0; a < count; a++) {
            scale = Math.max(scale, Math.abs(hessian[a * count + a]));
            fixed[a] = held[a];
            fixedStep[a] = 0;
        }
        for (int pass = 0; pass < MOST_LIMIT_PASSES; pass++) {
            double[] matrix = cholesky.matrix(count);
            for (int a = 0; a < count; a++) {
                double right = gradient[a];
                for (int b = 0; b < count; b++) {
                    double h = a <= b ? hessian[a * count + b] : hessian[b * count + a];
                    if (b >= a) {
                        matrix[a * count + b] = fixed[a] || fixed[b] ? (a == b ? 1 : 0) : h;
                    }
                    if (fixed[b]) {
                        right -= h * fixedStep[b];
                    }
                }
                step[a] = fixed[a] ? fixedStep[a] : right;
            }
            if (!cholesky.factor(damping * scale)) {
                return false;
            }
            // A fixed joint's row is the identity plus the damping: its step is its own over that.
            for (int a = 0; a < count; a++) {
                if (fixed[a]) {
                    step[a] *= 1 + damping * scale;
                }
            }
            cholesky.solve(step, 0, step);
            boolean clamped = false;
            for (int a = 0; a < count; a++) {
                if (!Double.isFinite(step[a])) {
                    return false;
                }
                int j = joints[a];
                if (fixed[a] || chain.type(j) == KinematicTree.CONTINUOUS) {
                    continue;
                }
                double wanted = chain.value(j) + step[a];
                double limited = Math.max(chain.minimum(j), Math.min(chain.maximum(j), wanted));
                if (limited != wanted) {
                    fixed[a] = true;
                    fixedStep[a] = limited - chain.value(j);
                    clamped = true;
                }
            }
            if (!clamped) {
                break;
            }
        }
        double largest = 0;
        for (int a = 0; a < count; a++) {
            if (chain.type(joints[a]) != KinematicTree.PRISMATIC) {
                largest = Math.max(largest, Math.abs(step[a]));
            }
        }
        if (largest > TaskStepper.MAX_JOINT_STEP) {
            double shrink = TaskStepper.MAX_JOINT_STEP / largest;
            for (int a = 0; a < count; a++) {
                step[a] *= shrink;
            }
        }
        return true;
    }
}
