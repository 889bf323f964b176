package io.github.iksolver.ik;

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
final class CoordinateDescent {
    private double[] before = new double[0];
    /** The aimed-at position of each goal this pass: its target, no farther than maxStep from its effector. */
    private double[] aim = new double[0];
    /** E Tᵀ of the goal at hand. */
    private final double[] product = new double[9];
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
    TaskStepper.Outcome pass(GoalErrors errors, KinematicChain chain, TargetSet goals, double maxStep,
                             double rotationScale) {
        int n = chain.size();
        if (before.length < n) {
            before = new double[n];
        }
        if (aim.length < 3 * goals.count()) {
            aim = new double[3 * goals.count()];
        }
        chain.clampIntoLimits();
        double start = errors.evaluate(chain, goals, rotationScale);
        if (errors.allReached()) {
            return TaskStepper.Outcome.WITHIN_TOLERANCE;
        }
        chain.copyValuesTo(before);
        aim(chain, goals, maxStep);
        copyEffectors(chain);
        double maxSlide = TaskStepper.MAX_SLIDE_FRACTION * chain.reach();
        for (int j = n - 1; j >= 0; j--) {
            boolean prismatic = chain.type(j) == KinematicChain.PRISMATIC;
            double change = prismatic ? slide(chain, goals, j) : turn(chain, goals, j, rotationScale);
            double cap = prismatic ? maxSlide : TaskStepper.MAX_JOINT_STEP;
            change = Math.max(-cap, Math.min(cap, change));
            if (change == 0 || !Double.isFinite(change)) {
                continue;
            }
            double old = chain.value(j);
            double value;
            if (chain.type(j) == KinematicChain.CONTINUOUS) {
                value = KinematicChain.wrap(old + change);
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
        double end = errors.evaluate(chain, goals, rotationScale);
        if (end < start) {
            return errors.allReached() ? TaskStepper.Outcome.WITHIN_TOLERANCE : TaskStepper.Outcome.MOVED;
        }
        chain.setValues(before);
        errors.evaluate(chain, goals, rotationScale);
        return TaskStepper.Outcome.STALLED;
    }

    private void copyEffectors(KinematicChain chain) {
        int count = chain.effectorCount();
        if (effectorPosition.length < 3 * count) {
            effectorPosition = new double[3 * count];
            effectorRotation = new double[9 * count];
        }
        for (int k = 0; k < count; k++) {
            for (int c = 0; c < 3; c++) {
                effectorPosition[3 * k + c] = chain.effector(k, c);
                for (int r = 0; r < 3; r++) {
                    effectorRotation[9 * k + 3 * r + c] = chain.effectorRotation(k, r, c);
                }
            }
        }
    }

    /** Turns the effectors below joint {@code j} by {@code angle} about its axis (Rodrigues). */
    private void turnEffectors(KinematicChain chain, int j, double angle) {
        double ax = chain.worldAxis(j, 0);
        double ay = chain.worldAxis(j, 1);
        double az = chain.worldAxis(j, 2);
        double c = Math.cos(angle);
        double s = Math.sin(angle);
        double t = 1 - c;
        double r00 = t * ax * ax + c, r01 = t * ax * ay - s * az, r02 = t * ax * az + s * ay;
        double r10 = t * ax * ay + s * az, r11 = t * ay * ay + c, r12 = t * ay * az - s * ax;
        double r20 = t * ax * az - s * ay, r21 = t * ay * az + s * ax, r22 = t * az * az + c;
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
    private void slideEffectors(KinematicChain chain, int j, double distance) {
        for (int k = 0; k < chain.effectorCount(); k++) {
            if (below(chain, j, k)) {
                for (int c = 0; c < 3; c++) {
                    effectorPosition[3 * k + c] += distance * chain.worldAxis(j, c);
                }
            }
        }
    }

    /** Where each position goal is aimed this pass: its target, pulled to within maxStep of its effector. */
    private void aim(KinematicChain chain, TargetSet goals, double maxStep) {
        chain.update();
        for (int i = 0; i < goals.count(); i++) {
            Target goal = goals.get(i);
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
    private static boolean below(KinematicChain chain, int j, int k) {
        int e = chain.effectorJoint(k);
        return e >= j && e < chain.subtreeEnd(j);
    }

    /** The best turn of revolute joint {@code j} for the goals below it (radians). */
    private double turn(KinematicChain chain, TargetSet goals, int j, double rotationScale) {
        double ax = chain.worldAxis(j, 0);
        double ay = chain.worldAxis(j, 1);
        double az = chain.worldAxis(j, 2);
        double px = chain.position(j, 0);
        double py = chain.position(j, 1);
        double pz = chain.position(j, 2);
        double cosine = 0;
        double sine = 0;
        double rho2 = rotationScale * rotationScale;
        for (int i = 0; i < goals.count(); i++) {
            Target goal = goals.get(i);
            int k = goal.effector;
            if (!below(chain, j, k)) {
                continue;
            }
            double w = goal.weight;
            if (goal.hasPosition) {
                double qx = effectorPosition[3 * k] - px;
                double qy = effectorPosition[3 * k + 1] - py;
                double qz = effectorPosition[3 * k + 2] - pz;
                double gx = aim[3 * i] - px;
                double gy = aim[3 * i + 1] - py;
                double gz = aim[3 * i + 2] - pz;
                double aq = ax * qx + ay * qy + az * qz;
                double ag = ax * gx + ay * gy + az * gz;
                cosine += 2 * w * (gx * qx + gy * qy + gz * qz - ag * aq);
                sine += 2 * w * (ax * (qy * gz - qz * gy) + ay * (qz * gx - qx * gz) + az * (qx * gy - qy * gx));
            }
            if (goal.hasOrientation) {
                // M = E Tᵀ: M[r][c] = Σ_m E[r][m] T[c][m].
                double[] t = goal.rotation;
                double[] m = product;
                for (int r = 0; r < 3; r++) {
                    for (int c = 0; c < 3; c++) {
                        int e = 9 * k + 3 * r;
                        m[3 * r + c] = effectorRotation[e] * t[3 * c] + effectorRotation[e + 1] * t[3 * c + 1]
                                + effectorRotation[e + 2] * t[3 * c + 2];
                    }
                }
                double trace = m[0] + m[4] + m[8];
                double ama = ax * (m[0] * ax + m[1] * ay + m[2] * az) + ay * (m[3] * ax + m[4] * ay + m[5] * az)
                        + az * (m[6] * ax + m[7] * ay + m[8] * az);
                cosine += rho2 * w * (trace - ama);
                sine += rho2 * w * (ax * (m[5] - m[7]) + ay * (m[6] - m[2]) + az * (m[1] - m[3]));
            }
        }
        return cosine == 0 && sine == 0 ? 0 : Math.atan2(sine, cosine);
    }

    /** The best slide of prismatic joint {@code j}: the weighted mean of the aimed-at errors along its axis. */
    private double slide(KinematicChain chain, TargetSet goals, int j) {
        double ax = chain.worldAxis(j, 0);
        double ay = chain.worldAxis(j, 1);
        double az = chain.worldAxis(j, 2);
        double sum = 0;
        double weights = 0;
        for (int i = 0; i < goals.count(); i++) {
            Target goal = goals.get(i);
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
