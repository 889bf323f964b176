package io.github.iksolver.engine.fabrik;

import io.github.iksolver.engine.coordinatedescent.ExactTurn;
import io.github.iksolver.engine.goals.EffectorGoal;
import io.github.iksolver.engine.goals.GoalErrors;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.BallRotation;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.step.PassKeeper;
import io.github.iksolver.engine.step.TaskStepper;

/**
 * FABRIK, forward and backward reaching inverse kinematics (Aristidou and Lasenby 2011), on the
 * engine's trees. A pass has two sweeps over the joints' positions:
 *
 * <ol>
 *   <li><b>Backward</b>, from the tips to the root: each effector is put at its (aimed-at) goal,
 *       and each joint at its link's length from where its child was put, along the line to where
 *       the joint is. A joint with several children takes the centroid of what they ask (a
 *       sub-base, where branches meet). An effector with an orientation goal puts its joint where
 *       that orientation would have it: the goal's position less its tip offset turned by the
 *       goal's orientation.
 *   <li><b>Forward</b>, from the root to the tips: each joint, from its own frame as its parents
 *       have just left it, is turned to best point its children (and its effectors) at the
 *       backward sweep's positions, by the exact turn of {@link ExactTurn}, its orientation goals
 *       included; a prismatic joint slides, a ball turns about its three axes in turn, and each is
 *       held within its limits in the sweep: the limits are kept by every pass, not repaired after.
 * </ol>
 *
 * A turn is not capped at 45° as a Jacobian step's is: the forward sweep re-aligns each joint to
 * the backward sweep's positions, a turn of any size, exact about its axis. Each frame is computed
 * once a pass ({@link KinematicTree#updateThrough}), so a pass is O(N). Two common chains take a
 * fast pass with the same sweeps on flat arrays: coned balls ({@link BallChainFabrik}) and
 * revolute joints ({@link HingeChainFabrik}), each with one position goal.
 *
 * <p>The goals are aimed beyond themselves by an adaptive factor ({@link Overshoot}), for a
 * constrained chain realises only part of each aim, but never farther than {@code maxStep} from
 * where the effectors are, so that the arm visibly travels. A pass that leaves the error larger
 * is undone ({@link PassKeeper}); one aimed beyond is then made again at half the overshoot.
 * Priority levels are not told apart. One per {@link TaskStepper}; allocation-free once grown.
 */
public final class Fabrik {
    private final ExactTurn exact = new ExactTurn();
    private final BallChainFabrik ballChain = new BallChainFabrik();
    private final HingeChainFabrik hingeChain = new HingeChainFabrik();
    private final PassKeeper kept = new PassKeeper();
    /** Per joint: where the backward sweep put it, and whether it put it (a goal lies below). */
    private double[] wanted = new double[0];
    private int[] pulls = new int[0];
    /** Per goal: where its effector is aimed this pass. */
    private double[] aim = new double[0];
    private final double[] local = new double[9];
    private final double[] turn = new double[9];
    private final double[] product = new double[9];
    private final double[] frame = new double[9];
    private final double[] ballVector = new double[3];
    private final double[] quaternion = new double[4];
    private final Overshoot overshoot = new Overshoot();
    /** The overshoot of this pass's aims ({@link Overshoot}). */
    private double aimFactor = 1;
    /** Whether the last aims were cut short by the step bound, so that the overshoot played no part. */
    private boolean aimClamped;

    public TaskStepper.Outcome pass(GoalErrors errors, KinematicTree chain, GoalSet goals, double maxStep,
                             double rotationScale) {
        int n = chain.size();
        if (pulls.length < n) {
            wanted = new double[3 * n];
            pulls = new int[n];
        }
        if (aim.length < 3 * goals.count()) {
            aim = new double[3 * goals.count()];
        }
        aimFactor = overshoot.factor(goals);
        if (!kept.begin(errors, chain, goals, rotationScale)) {
            return TaskStepper.Outcome.WITHIN_TOLERANCE;
        }
        double start = errors.weightedError();
        sweeps(chain, goals, maxStep, rotationScale);
        TaskStepper.Outcome outcome = kept.finish(errors, chain, goals, rotationScale);
        if (outcome == TaskStepper.Outcome.STALLED && aimFactor > 1) {
            // Aimed too far beyond: the pass again from the same pose (the chain was put back), at
            // half the overshoot.
            overshoot.failed();
            aimFactor = overshoot.factor(goals);
            kept.begin(errors, chain, goals, rotationScale);
            sweeps(chain, goals, maxStep, rotationScale);
            return kept.finish(errors, chain, goals, rotationScale);
        }
        if (outcome == TaskStepper.Outcome.MOVED && !aimClamped) {
            overshoot.kept(1 - errors.weightedError() / start);
        }
        return outcome;
    }

    /** A backward and a forward sweep toward the aims ({@link #aimAt}). */
    private void sweeps(KinematicTree chain, GoalSet goals, double maxStep, double rotationScale) {
        chain.update();
        boolean balls = ballChain.fits(chain, goals);
        if (balls || hingeChain.fits(chain, goals)) {
            EffectorGoal goal = goals.get(0);
            aimAt(0, chain.effector(0, 0), chain.effector(0, 1), chain.effector(0, 2), goal.x, goal.y, goal.z, maxStep);
            if (balls) {
                ballChain.pass(chain, aim[0], aim[1], aim[2]);
            } else {
                hingeChain.pass(chain, aim[0], aim[1], aim[2]);
            }
        } else {
            backward(chain, goals, maxStep);
            forward(chain, goals, rotationScale);
        }
    }

    /**
     * Aims goal {@code i}'s effector, at {@code (ex, ey, ez)}, at {@link #aimFactor} times its way
     * to {@code (gx, gy, gz)}, but never farther than {@code maxStep} from where it is, so that
     * the arm visibly travels; notes in {@link #aimClamped} whether that bound cut the aim short.
     */
    private void aimAt(int i, double ex, double ey, double ez, double gx, double gy, double gz, double maxStep) {
        if (i == 0) {
            aimClamped = false;
        }
        double dx = gx - ex;
        double dy = gy - ey;
        double dz = gz - ez;
        double distance = Math.sqrt(dx * dx + dy * dy + dz * dz);
        double scale = aimFactor;
        if (distance * aimFactor > maxStep) {
            scale = maxStep / distance;
            aimClamped = true;
        }
        aim[3 * i] = ex + scale * dx;
        aim[3 * i + 1] = ey + scale * dy;
        aim[3 * i + 2] = ez + scale * dz;
    }

    private void backward(KinematicTree chain, GoalSet goals, double maxStep) {
        int n = chain.size();
        java.util.Arrays.fill(pulls, 0, n, 0);
        java.util.Arrays.fill(wanted, 0, 3 * n, 0);
        for (int i = 0; i < goals.count(); i++) {
            EffectorGoal goal = goals.get(i);
            int k = goal.effector;
            double ex = chain.effector(k, 0);
            double ey = chain.effector(k, 1);
            double ez = chain.effector(k, 2);
            double gx = goal.hasPosition ? goal.x : ex;
            double gy = goal.hasPosition ? goal.y : ey;
            double gz = goal.hasPosition ? goal.z : ez;
            aimAt(i, ex, ey, ez, gx, gy, gz, maxStep);
            int j = chain.effectorJoint(k);
            double jx;
            double jy;
            double jz;
            if (goal.hasOrientation) {
                // Where the joint's frame must stand for the effector to be at the aim with the goal's
                // orientation: aim − T · tipRotationᵀ · tipTranslation.
                double[] t = goal.rotation;
                double ox = 0;
                double oy = 0;
                double oz = 0;
                for (int c = 0; c < 3; c++) {
                    // (tipRotationᵀ · tipTranslation)_c
                    double v = chain.tipRotation(k, 0, c) * chain.tipTranslation(k, 0)
                            + chain.tipRotation(k, 1, c) * chain.tipTranslation(k, 1)
                            + chain.tipRotation(k, 2, c) * chain.tipTranslation(k, 2);
                    ox += t[c] * v;
                    oy += t[3 + c] * v;
                    oz += t[6 + c] * v;
                }
                jx = aim[3 * i] - ox;
                jy = aim[3 * i + 1] - oy;
                jz = aim[3 * i + 2] - oz;
            } else {
                double[] p = along(aim[3 * i], aim[3 * i + 1], aim[3 * i + 2], chain.position(j, 0),
                        chain.position(j, 1), chain.position(j, 2), linkLength(chain, j, ex, ey, ez));
                jx = p[0];
                jy = p[1];
                jz = p[2];
            }
            add(j, jx, jy, jz);
        }
        // Children come after their parents: from the last joint back, every joint's pulls are in.
        for (int j = n - 1; j > 0; j--) {
            int up = chain.parent(j);
            if (pulls[j] == 0 || up < 0) {
                continue;
            }
            double cx = wanted[3 * j] / pulls[j];
            double cy = wanted[3 * j + 1] / pulls[j];
            double cz = wanted[3 * j + 2] / pulls[j];
            double[] p = along(cx, cy, cz, chain.position(up, 0), chain.position(up, 1), chain.position(up, 2),
                    linkLength(chain, up, chain.position(j, 0), chain.position(j, 1), chain.position(j, 2)));
            add(up, p[0], p[1], p[2]);
        }
    }

    private void add(int j, double x, double y, double z) {
        wanted[3 * j] += x;
        wanted[3 * j + 1] += y;
        wanted[3 * j + 2] += z;
        pulls[j]++;
    }

    private static double linkLength(KinematicTree chain, int j, double x, double y, double z) {
        double dx = x - chain.position(j, 0);
        double dy = y - chain.position(j, 1);
        double dz = z - chain.position(j, 2);
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /**
     * The point at {@code length} from {@code (fx, fy, fz)} toward {@code (tx, ty, tz)}; the first point where they
     * coincide.
     */
    private final double[] point = new double[3];

    private double[] along(double fx, double fy, double fz, double tx, double ty, double tz, double length) {
        double dx = tx - fx;
        double dy = ty - fy;
        double dz = tz - fz;
        double distance = Math.sqrt(dx * dx + dy * dy + dz * dz);
        double scale = distance > 0 ? length / distance : 0;
        point[0] = fx + scale * dx;
        point[1] = fy + scale * dy;
        point[2] = fz + scale * dz;
        return point;
    }

    private void forward(KinematicTree chain, GoalSet goals, double rotationScale) {
        int n = chain.size();
        double maxSlide = TaskStepper.MAX_SLIDE_FRACTION * chain.reach();
        double rho2 = rotationScale * rotationScale;
        for (int j = 0; j < n; j++) {
            if (chain.isBall(j)) {
                int first = chain.ballStart(j);
                if (hasPull(chain, first)) {
                    chain.updateThrough(first + 2);
                    fitBall(chain, goals, first, rho2);
                }
                j = first + 2;
                continue;
            }
            if (!hasPull(chain, j)) {
                continue;
            }
            chain.updateThrough(j);
            boolean prismatic = chain.type(j) == KinematicTree.PRISMATIC;
            double change;
            if (prismatic) {
                change = slide(chain, goals, j);
                change = Math.max(-maxSlide, Math.min(maxSlide, change));
            } else {
                exact.begin(chain.worldAxis(j, 0), chain.worldAxis(j, 1), chain.worldAxis(j, 2));
                addAims(chain, goals, j, j, rho2);
                change = exact.angle();
            }
            if (change == 0 || !Double.isFinite(change)) {
                continue;
            }
            double value = chain.value(j) + change;
            if (!prismatic && chain.type(j) != KinematicTree.CONTINUOUS
                    && (value < chain.minimum(j) || value > chain.maximum(j))) {
                // The short way round leaves the limits: the same angle the long way may lie
                // within them (a pass is not capped as a step is). If not, the clamp keeps the
                // joint on the side it turned toward, so that it never flips across.
                double other = value - Math.copySign(2 * Math.PI, change);
                if (other >= chain.minimum(j) && other <= chain.maximum(j)) {
                    value = other;
                }
            }
            value = chain.type(j) == KinematicTree.CONTINUOUS ? KinematicTree.wrap(value)
                    : Math.max(chain.minimum(j), Math.min(chain.maximum(j), value));
            chain.setValue(j, value);
        }
    }

    /** Whether the backward sweep put some child or effector of joint {@code j} (a ball's last joint, for a ball). */
    private boolean hasPull(KinematicTree chain, int j) {
        int last = chain.isBall(j) ? chain.ballStart(j) + 2 : j;
        return pulls[last] > 0 || hasPulledChild(chain, last);
    }

    private boolean hasPulledChild(KinematicTree chain, int j) {
        for (int c = chain.firstChild(j); c >= 0; c = chain.nextSibling(c)) {
            if (pulls[c] > 0) {
                return true;
            }
        }
        return false;
    }

    /**
     * Adds to {@link #exact} what joint {@code j}'s turn serves: each child joint's origin aimed at
     * where the backward sweep put it, each goal effector on it at its aim (its frame at its
     * orientation goal); {@code pivot} is the joint whose position the turn is about.
     */
    private void addAims(KinematicTree chain, GoalSet goals, int j, int pivot, double rho2) {
        double px = chain.position(pivot, 0);
        double py = chain.position(pivot, 1);
        double pz = chain.position(pivot, 2);
        for (int c = chain.firstChild(j); c >= 0; c = chain.nextSibling(c)) {
            if (pulls[c] == 0) {
                continue;
            }
            // The child's origin now: j's frame times its origin offset.
            double[] q = inFrame(chain, j, chain.originTranslation(c, 0), chain.originTranslation(c, 1),
                    chain.originTranslation(c, 2));
            exact.point(q[0] - px, q[1] - py, q[2] - pz, wanted[3 * c] / pulls[c] - px,
                    wanted[3 * c + 1] / pulls[c] - py, wanted[3 * c + 2] / pulls[c] - pz, 1);
        }
        for (int i = 0; i < goals.count(); i++) {
            EffectorGoal goal = goals.get(i);
            int k = goal.effector;
            if (chain.effectorJoint(k) != j) {
                continue;
            }
            if (goal.hasPosition) {
                double[] q = effectorNow(chain, j, k);
                exact.point(q[0] - px, q[1] - py, q[2] - pz, aim[3 * i] - px, aim[3 * i + 1] - py, aim[3 * i + 2] - pz,
                        goal.weight);
            }
            if (goal.hasOrientation) {
                for (int r = 0; r < 3; r++) {
                    for (int col = 0; col < 3; col++) {
                        frame[3 * r + col] = chain.rotation(j, r, 0) * chain.tipRotation(k, 0, col)
                                + chain.rotation(j, r, 1) * chain.tipRotation(k, 1, col)
                                + chain.rotation(j, r, 2) * chain.tipRotation(k, 2, col);
                    }
                }
                exact.frame(frame, 0, goal.rotation, rho2 * goal.weight);
            }
        }
    }

    private final double[] framed = new double[3];

    /** The point at {@code (x, y, z)} in joint {@code j}'s child frame, in the world, as the frame is now. */
    private double[] inFrame(KinematicTree chain, int j, double x, double y, double z) {
        for (int row = 0; row < 3; row++) {
            framed[row] = chain.position(j, row) + chain.rotation(j, row, 0) * x + chain.rotation(j, row, 1) * y
                    + chain.rotation(j, row, 2) * z;
        }
        return framed;
    }

    /** Where effector {@code k}, on joint {@code j}, is as j's frame is now. */
    private double[] effectorNow(KinematicTree chain, int j, int k) {
        return inFrame(chain, j, chain.tipTranslation(k, 0), chain.tipTranslation(k, 1), chain.tipTranslation(k, 2));
    }

    /** The slide of prismatic joint {@code j} that best puts its children and effectors where they are wanted. */
    private double slide(KinematicTree chain, GoalSet goals, int j) {
        double ax = chain.worldAxis(j, 0);
        double ay = chain.worldAxis(j, 1);
        double az = chain.worldAxis(j, 2);
        double sum = 0;
        int count = 0;
        for (int c = chain.firstChild(j); c >= 0; c = chain.nextSibling(c)) {
            if (pulls[c] > 0) {
                chain.updateThrough(c);
                sum += ax * (wanted[3 * c] / pulls[c] - chain.position(c, 0)) + ay * (wanted[3 * c + 1] / pulls[c]
                        - chain.position(c, 1)) + az * (wanted[3 * c + 2] / pulls[c] - chain.position(c, 2));
                count++;
            }
        }
        for (int i = 0; i < goals.count(); i++) {
            EffectorGoal goal = goals.get(i);
            int k = goal.effector;
            if (goal.hasPosition && chain.effectorJoint(k) == j) {
                double[] e = effectorNow(chain, j, k);
                double ex = e[0];
                double ey = e[1];
                double ez = e[2];
                sum += ax * (aim[3 * i] - ex) + ay * (aim[3 * i + 1] - ey) + az * (aim[3 * i + 2] - ez);
                count++;
            }
        }
        return count > 0 ? sum / count : 0;
    }

    /**
     * A ball in the forward sweep: three exact turns about the axes of its frame before the
     * rotation, each composed onto the rotation and applied to the frame the aims are measured
     * from, then the limits.
     */
    private void fitBall(KinematicTree chain, GoalSet goals, int first, double rho2) {
        int last = first + 2;
        BallRotation.matrix(chain.value(first), chain.value(first + 1), chain.value(last), local, 0);
        for (int k = 0; k < 3; k++) {
            double ax = chain.rotation(first, 0, k);
            double ay = chain.rotation(first, 1, k);
            double az = chain.rotation(first, 2, k);
            exact.begin(ax, ay, az);
            addAims(chain, goals, last, first, rho2);
            double angle = exact.angle();
            if (angle == 0 || !Double.isFinite(angle)) {
                continue;
            }
            // In the ball's own frame the turn is about its axis k: local ← R_k(angle) · local.
            BallRotation.axisAngle(k == 0 ? 1 : 0, k == 1 ? 1 : 0, k == 2 ? 1 : 0, angle, turn);
            BallRotation.multiply(turn, local, product);
            System.arraycopy(product, 0, local, 0, 9);
            setBall(chain, first, false);
            chain.updateThrough(last);
        }
        setBall(chain, first, true);
        chain.updateThrough(last);
    }

    /** Sets ball {@code first}'s values from {@link #local}, projected onto its limits if {@code limited}. */
    private void setBall(KinematicTree chain, int first, boolean limited) {
        BallRotation.fromMatrix(local, ballVector, 0, quaternion);
        if (limited) {
            BallRotation.project(ballVector, 0, chain.ballLimit(first, 0), chain.ballLimit(first, 1),
                    chain.ballLimit(first, 2), chain.ballLimit(first, 3));
        }
        for (int k = 0; k < 3; k++) {
            chain.setValue(first + k, ballVector[k]);
        }
    }
}
