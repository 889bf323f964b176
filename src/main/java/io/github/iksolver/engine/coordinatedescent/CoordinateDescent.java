package io.github.iksolver.engine.coordinatedescent;

import io.github.iksolver.engine.goals.EffectorGoal;
import io.github.iksolver.engine.goals.GoalErrors;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.BallRotation;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.step.PassKeeper;
import io.github.iksolver.engine.step.TaskStepper;

/**
 * Cyclic coordinate descent (Wang and Chen 1991; Welman 1993): one pass turns (or slides) each
 * joint in turn, from the tips toward the root, to the value that best serves the goals of the
 * effectors below it, every other joint held. For a revolute joint about world axis {@code a}
 * through {@code p}, that value is exact: it maximises
 * {@code C cos θ + S sin θ} with, over the goals below (weight {@code w}, effector at
 * {@code p + q} aimed at {@code p + g}, orientation {@code E} aimed at {@code T}, {@code M = E Tᵀ},
 * {@code ρ} the length a radian weighs),
 * <pre>
 *   C = Σ 2w (g·q − (a·g)(a·q)) + Σ ρ²w (tr M − aᵀMa)
 *   S = Σ 2w a·(q × g)          + Σ ρ²w (a_x(M₁₂ − M₂₁) + a_y(M₂₀ − M₀₂) + a_z(M₀₁ − M₁₀))
 * </pre>
 * so {@code θ = atan2(S, C)}; a prismatic joint slides by the weighted mean of the position
 * errors along its axis. Each change is held within the joint's limits (a hinge at a limit stays
 * on its side: the value is clamped, never wrapped) and to 45° or a quarter of the reach, and the
 * goals are aimed at no farther than {@code maxStep} from where the effectors are, so that the
 * arm visibly travels. Priority levels are not told apart: every goal counts by its weight.
 *
 * <p>One per {@link TaskStepper}; it allocates nothing once grown.
 */
public final class CoordinateDescent {
    private final PassKeeper kept = new PassKeeper();
    /** The aimed-at position of each goal this pass: its target, no farther than maxStep from its effector. */
    private double[] aim = new double[0];
    private final ExactTurn exact = new ExactTurn();
    /** Scratch for the matrices of a ball's turns. */
    private final double[] product = new double[9];
    private final double[] turn = new double[9];
    private final double[] step = new double[9];
    private final double[] ballLocal = new double[9];
    private final double[] ballVector = new double[3];
    private final double[] quaternion = new double[4];
    /**
     * Every effector's position (3) and orientation (9) as the pass has moved them: a turn of
     * joint j is applied to the effectors below it here, so that the pass needs one forward
     * kinematics at its start, not one a joint (a joint's own frame depends only on the joints
     * above it, which the pass reaches later).
     */
    private double[] effectorPosition = new double[0];
    private double[] effectorRotation = new double[0];

    /**
     * One pass, from the last joint to the first; keeps it if the weighted error fell, otherwise
     * puts the chain back and says {@link TaskStepper.Outcome#STALLED}. Leaves {@code errors}
     * evaluated at the chain as it ends.
     */
    public TaskStepper.Outcome pass(GoalErrors errors, KinematicTree chain, GoalSet goals, double maxStep,
                             double rotationScale) {
        int n = chain.size();
        if (aim.length < 3 * goals.count()) {
            aim = new double[3 * goals.count()];
        }
        if (!kept.begin(errors, chain, goals, rotationScale)) {
            return TaskStepper.Outcome.WITHIN_TOLERANCE;
        }
        aim(chain, goals, maxStep);
        copyEffectors(chain);
        double maxSlide = TaskStepper.MAX_SLIDE_FRACTION * chain.reach();
        for (int j = n - 1; j >= 0; j--) {
            if (chain.isBall(j)) {
                int first = chain.ballStart(j);
                turnBall(chain, goals, first, rotationScale);
                j = first;
                continue;
            }
            boolean prismatic = chain.type(j) == KinematicTree.PRISMATIC;
            double change = prismatic ? slide(chain, goals, j) : turn(chain, goals, j, rotationScale);
            double cap = prismatic ? maxSlide : TaskStepper.MAX_JOINT_STEP;
            change = Math.max(-cap, Math.min(cap, change));
            if (change == 0 || !Double.isFinite(change)) {
                continue;
            }
            double old = chain.value(j);
            double value;
            if (chain.type(j) == KinematicTree.CONTINUOUS) {
                value = KinematicTree.wrap(old + change);
            } else {
                value = Math.max(chain.minimum(j), Math.min(chain.maximum(j), old + change));
                change = value - old;
            }
            chain.setValue(j, value);
            if (prismatic) {
                slideEffectors(chain, j, change);
            } else {
                turnEffectors(chain, j, change);
            }
        }
        return kept.finish(errors, chain, goals, rotationScale);
    }

    private void copyEffectors(KinematicTree chain) {
        int count = chain.effectorCount();
        if (effectorPosition.length < 3 * count) {
            effectorPosition = new double[3 * count];
            effectorRotation = new double[9 * count];
        }
        for (int k = 0; k < count; k++) {
            for (int c = 0; c < 3; c++) {
                effectorPosition[3 * k + c] = chain.effector(k, c);
            }
            chain.copyEffectorRotation(k, effectorRotation, 9 * k);
        }
    }

    /** Turns the effectors below joint {@code j} by {@code angle} about its axis. */
    private void turnEffectors(KinematicTree chain, int j, double angle) {
        BallRotation.axisAngle(chain.worldAxis(j, 0), chain.worldAxis(j, 1), chain.worldAxis(j, 2), angle, turn);
        rotateEffectors(chain, j, turn);
    }

    /** Rotates the effectors below joint {@code j} by the world rotation {@code m} about the joint's position. */
    private void rotateEffectors(KinematicTree chain, int j, double[] m) {
        double r00 = m[0], r01 = m[1], r02 = m[2], r10 = m[3], r11 = m[4], r12 = m[5], r20 = m[6], r21 = m[7];
        double r22 = m[8];
        double px = chain.position(j, 0);
        double py = chain.position(j, 1);
        double pz = chain.position(j, 2);
        for (int k = 0; k < chain.effectorCount(); k++) {
            if (!below(chain, j, k)) {
                continue;
            }
            int o = 3 * k;
            double qx = effectorPosition[o] - px;
            double qy = effectorPosition[o + 1] - py;
            double qz = effectorPosition[o + 2] - pz;
            effectorPosition[o] = px + r00 * qx + r01 * qy + r02 * qz;
            effectorPosition[o + 1] = py + r10 * qx + r11 * qy + r12 * qz;
            effectorPosition[o + 2] = pz + r20 * qx + r21 * qy + r22 * qz;
            int e = 9 * k;
            for (int column = 0; column < 3; column++) {
                double x = effectorRotation[e + column];
                double y = effectorRotation[e + 3 + column];
                double z = effectorRotation[e + 6 + column];
                effectorRotation[e + column] = r00 * x + r01 * y + r02 * z;
                effectorRotation[e + 3 + column] = r10 * x + r11 * y + r12 * z;
                effectorRotation[e + 6 + column] = r20 * x + r21 * y + r22 * z;
            }
        }
    }

    /** Slides the effectors below joint {@code j} by {@code distance} along its axis. */
    private void slideEffectors(KinematicTree chain, int j, double distance) {
        for (int k = 0; k < chain.effectorCount(); k++) {
            if (below(chain, j, k)) {
                for (int c = 0; c < 3; c++) {
                    effectorPosition[3 * k + c] += distance * chain.worldAxis(j, c);
                }
            }
        }
    }

    /** Where each position goal is aimed this pass: its target, pulled to within maxStep of its effector. */
    private void aim(KinematicTree chain, GoalSet goals, double maxStep) {
        chain.update();
        for (int i = 0; i < goals.count(); i++) {
            EffectorGoal goal = goals.get(i);
            if (!goal.hasPosition) {
                continue;
            }
            int k = goal.effector;
            double dx = goal.x - chain.effector(k, 0);
            double dy = goal.y - chain.effector(k, 1);
            double dz = goal.z - chain.effector(k, 2);
            double distance = Math.sqrt(dx * dx + dy * dy + dz * dz);
            double scale = distance > maxStep ? maxStep / distance : 1;
            aim[3 * i] = chain.effector(k, 0) + scale * dx;
            aim[3 * i + 1] = chain.effector(k, 1) + scale * dy;
            aim[3 * i + 2] = chain.effector(k, 2) + scale * dz;
        }
    }

    /** Whether effector {@code k} moves with joint {@code j}: its joint lies in j's subtree. */
    private static boolean below(KinematicTree chain, int j, int k) {
        int e = chain.effectorJoint(k);
        return e >= j && e < chain.subtreeEnd(j);
    }

    /** The best turn of revolute joint {@code j} for the goals below it (radians). */
    private double turn(KinematicTree chain, GoalSet goals, int j, double rotationScale) {
        return turnAbout(chain, goals, j, chain.worldAxis(j, 0), chain.worldAxis(j, 1), chain.worldAxis(j, 2),
                rotationScale);
    }

    /**
     * A ball joint's part of the pass: three exact turns about the axes of its frame before the
     * rotation (fixed axes, so that each turn is exact and the effectors follow it exactly),
     * composed onto its rotation, which is then brought within its limits.
     */
    private void turnBall(KinematicTree chain, GoalSet goals, int first, double rotationScale) {
        double[] local = ballLocal;
        BallRotation.matrix(chain.value(first), chain.value(first + 1), chain.value(first + 2), local, 0);
        for (int k = 0; k < 3; k++) {
            double ax = chain.rotation(first, 0, k);
            double ay = chain.rotation(first, 1, k);
            double az = chain.rotation(first, 2, k);
            double angle = turnAbout(chain, goals, first, ax, ay, az, rotationScale);
            angle = Math.max(-TaskStepper.MAX_JOINT_STEP, Math.min(TaskStepper.MAX_JOINT_STEP, angle));
            if (angle == 0 || !Double.isFinite(angle)) {
                continue;
            }
            BallRotation.axisAngle(ax, ay, az, angle, turn);
            rotateEffectors(chain, first, turn);
            // In the ball's own frame the turn is about its axis k: local ← R_k(angle) · local.
            BallRotation.axisAngle(k == 0 ? 1 : 0, k == 1 ? 1 : 0, k == 2 ? 1 : 0, angle, step);
            BallRotation.multiply(step, local, product);
            System.arraycopy(product, 0, local, 0, 9);
        }
        double[] r = ballVector;
        BallRotation.fromMatrix(local, r, 0, quaternion);
        if (BallRotation.project(r, 0, chain.ballLimit(first, 0), chain.ballLimit(first, 1), chain.ballLimit(first, 2),
                chain.ballLimit(first, 3))) {
            // The limits took back part of the turn: the effectors follow A · R(projected) · localᵀ · Aᵀ.
            BallRotation.matrix(r[0], r[1], r[2], step, 0);
            double[] back = turn;
            for (int row = 0; row < 3; row++) {
                for (int column = 0; column < 3; column++) {
                    back[3 * row + column] = step[3 * row] * local[3 * column]
                            + step[3 * row + 1] * local[3 * column + 1]
                            + step[3 * row + 2] * local[3 * column + 2];
                }
            }
            toWorld(chain, first, back);
            rotateEffectors(chain, first, back);
        }
        for (int k = 0; k < 3; k++) {
            chain.setValue(first + k, r[k]);
        }
    }

    /** {@code m ← A m Aᵀ}, A the frame of joint {@code joint}: a rotation in its frame, in the world. */
    private void toWorld(KinematicTree chain, int joint, double[] m) {
        double[] am = product;
        for (int row = 0; row < 3; row++) {
            for (int column = 0; column < 3; column++) {
                am[3 * row + column] = chain.rotation(joint, row, 0) * m[column] + chain.rotation(joint, row, 1)
                        * m[3 + column] + chain.rotation(joint, row, 2) * m[6 + column];
            }
        }
        for (int row = 0; row < 3; row++) {
            for (int column = 0; column < 3; column++) {
                m[3 * row + column] = am[3 * row] * chain.rotation(joint, column, 0) + am[3 * row + 1]
                        * chain.rotation(joint, column, 1) + am[3 * row + 2] * chain.rotation(joint, column, 2);
            }
        }
    }

    /**
     * The best turn about world axis {@code a} through joint {@code j}'s position, for the goals below it (radians).
     */
    private double turnAbout(KinematicTree chain, GoalSet goals, int j, double ax, double ay, double az,
                             double rotationScale) {
        double px = chain.position(j, 0);
        double py = chain.position(j, 1);
        double pz = chain.position(j, 2);
        double rho2 = rotationScale * rotationScale;
        exact.begin(ax, ay, az);
        for (int i = 0; i < goals.count(); i++) {
            EffectorGoal goal = goals.get(i);
            int k = goal.effector;
            if (!below(chain, j, k)) {
                continue;
            }
            if (goal.hasPosition) {
                exact.point(effectorPosition[3 * k] - px, effectorPosition[3 * k + 1] - py,
                        effectorPosition[3 * k + 2] - pz, aim[3 * i] - px, aim[3 * i + 1] - py, aim[3 * i + 2] - pz,
                        goal.weight);
            }
            if (goal.hasOrientation) {
                exact.frame(effectorRotation, 9 * k, goal.rotation, rho2 * goal.weight);
            }
        }
        return exact.angle();
    }

    /** The best slide of prismatic joint {@code j}: the weighted mean of the aimed-at errors along its axis. */
    private double slide(KinematicTree chain, GoalSet goals, int j) {
        double ax = chain.worldAxis(j, 0);
        double ay = chain.worldAxis(j, 1);
        double az = chain.worldAxis(j, 2);
        double sum = 0;
        double weights = 0;
        for (int i = 0; i < goals.count(); i++) {
            EffectorGoal goal = goals.get(i);
            if (!goal.hasPosition || !below(chain, j, goal.effector)) {
                continue;
            }
            int k = goal.effector;
            sum += goal.weight * (ax * (aim[3 * i] - effectorPosition[3 * k]) + ay * (aim[3 * i + 1]
                    - effectorPosition[3 * k + 1]) + az * (aim[3 * i + 2] - effectorPosition[3 * k + 2]));
            weights += goal.weight;
        }
        return weights > 0 ? sum / weights : 0;
    }
}
