package io.github.iksolver.engine.step;

import io.github.iksolver.engine.goals.EffectorGoal;
import io.github.iksolver.engine.goals.GoalErrors;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;

/**
 * The goals of a solve that lie clearly beyond their effectors' reach, and how a solve steps with
 * them: a position farther than the path from the effector's first joint reaches cannot be met,
 * and its error, many times the arm's length, would swamp both the damping and the Gauss-Newton
 * model of every step (Levenberg-Marquardt then crawls toward the least-squares best, and the
 * other goals' progress is lost in the size of that one error). So each step aims such a goal's
 * effector at a point at most {@value #AIM_FRACTION} of its path's reach away, toward the goal
 * (target clamping, per goal): the goal's own stationary points stay where they were, and the
 * steps converge in a handful. Progress is judged goal by goal, each by how much of its error
 * above its floor (the distance beyond reach) it removed, so that a goal that cannot come nearer
 * keeps no other from converging. Allocation-free once grown; confined to its solver's thread.
 */
public final class OutOfReachGoals {
    /** How far beyond the effector a step aims an out-of-reach goal, as a fraction of its path's reach. */
    static final double AIM_FRACTION = 1.0;

    /** The goals a step aims at: copies of the solve's, the out-of-reach ones moved before each step. */
    private final GoalSet aimed = new GoalSet();
    private EffectorGoal[] copies = new EffectorGoal[0];
    /** Per goal of the solve, in its order: how far it lies beyond reach (0 for none), and the aim's length. */
    private double[] beyond = new double[0];
    private double[] aimLength = new double[0];
    /** The true error of the goals as the solve states them, apart from the stepper's, which is of the aimed goals. */
    private final GoalErrors truth = new GoalErrors();
    /** Per goal, in the true evaluation's order: its error above its floor at the window's start. */
    private double[] windowMeasure = new double[0];
    private double[] floorInLayout = new double[0];
    private GoalSet goals;

    /**
     * How far goal's position lies beyond any configuration's reach (zero or less where it may be
     * reached): its distance from the origin of the first joint on its effector's path, which no
     * joint moves, less the path's reach.
     */
    static double beyondReach(KinematicTree chain, EffectorGoal goal) {
        if (!goal.hasPosition || goal.centerOfMass) {
            return 0;
        }
        int root = chain.pathRoot(goal.effector);
        if (root < 0) {
            return 0;
        }
        double dx = goal.x - chain.originTranslation(root, 0);
        double dy = goal.y - chain.originTranslation(root, 1);
        double dz = goal.z - chain.originTranslation(root, 2);
        return Math.sqrt(dx * dx + dy * dy + dz * dz) - chain.pathReach(goal.effector);
    }

    /** How far a goal lies beyond reach where that is more than its tolerance (it cannot be met); 0 otherwise. */
    public static double floor(KinematicTree chain, EffectorGoal goal) {
        double by = beyondReach(chain, goal);
        return by > goal.distanceTolerance ? by : 0;
    }

    /** Whether one of {@code goals} lies clearly out of reach ({@link #floor}): not all of them can be met. */
    public static boolean anyClearly(KinematicTree chain, GoalSet goals) {
        for (int i = 0; i < goals.count(); i++) {
            if (floor(chain, goals.get(i)) > 0) {
                return true;
            }
        }
        return false;
    }

    /** Looks at a solve's goals; returns whether some lies clearly (beyond its tolerance) out of reach. */
    public boolean begin(KinematicTree chain, GoalSet solveGoals, double rotationScale) {
        int count = solveGoals.count();
        boolean any = false;
        if (beyond.length < count) {
            beyond = new double[count];
            aimLength = new double[count];
        }
        for (int i = 0; i < count; i++) {
            EffectorGoal goal = solveGoals.get(i);
            beyond[i] = floor(chain, goal);
            any |= beyond[i] > 0;
            double reach = goal.centerOfMass ? chain.reach() : chain.pathReach(goal.effector);
            aimLength[i] = AIM_FRACTION * Math.max(reach, goal.distanceTolerance);
        }
        if (!any) {
            return false;
        }
        goals = solveGoals;
        if (copies.length < count) {
            EffectorGoal[] grown = new EffectorGoal[count];
            System.arraycopy(copies, 0, grown, 0, copies.length);
            for (int i = copies.length; i < count; i++) {
                grown[i] = new EffectorGoal();
            }
            copies = grown;
        }
        aimed.clear();
        for (int i = 0; i < count; i++) {
            copies[i].copyFrom(solveGoals.get(i));
            aimed.add(copies[i]);
        }
        truth.evaluate(chain, solveGoals, rotationScale);
        int laidOut = truth.goalCount();
        if (floorInLayout.length < laidOut) {
            floorInLayout = new double[laidOut];
            windowMeasure = new double[laidOut];
        }
        for (int k = 0; k < laidOut; k++) {
            floorInLayout[k] = floor(chain, truth.goal(k));
        }
        startWindow();
        return true;
    }

    /** The goals the next step aims at, from the tree's present pose. */
    public GoalSet aim(KinematicTree chain) {
        chain.update();
        for (int i = 0; i < goals.count(); i++) {
            if (beyond[i] > 0) {
                EffectorGoal goal = goals.get(i);
                int e = goal.effector;
                double ex = chain.effector(e, 0);
                double ey = chain.effector(e, 1);
                double ez = chain.effector(e, 2);
                double dx = goal.x - ex;
                double dy = goal.y - ey;
                double dz = goal.z - ez;
                double distance = Math.sqrt(dx * dx + dy * dy + dz * dz);
                double f = distance > aimLength[i] ? aimLength[i] / distance : 1;
                copies[i].moveTo(ex + f * dx, ey + f * dy, ez + f * dz);
            }
        }
        return aimed;
    }

    /** The weighted error of the solve's own goals at the tree's present pose. */
    public double error(KinematicTree chain, double rotationScale) {
        return truth.evaluate(chain, goals, rotationScale);
    }

    /** A goal's error above its floor, in length units (orientation by the evaluation's length per radian). */
    private double measure(int k, double rotationScale) {
        return truth.positionError(k) - floorInLayout[k] + rotationScale * truth.orientationError(k);
    }

    /**
     * After {@link #error}: whether some goal not yet reached removed at least {@code fraction} of
     * its error above its floor since the window began; starts the next window.
     */
    public boolean progressed(double fraction, double rotationScale) {
        boolean any = false;
        for (int k = 0; k < truth.goalCount(); k++) {
            double now = measure(k, rotationScale);
            any |= !truth.reached(k) && now < (1 - fraction) * windowMeasure[k];
            windowMeasure[k] = now;
        }
        return any;
    }

    /** After {@link #error}: starts a window of progress from the present pose. */
    public void startWindow() {
        for (int k = 0; k < truth.goalCount(); k++) {
            windowMeasure[k] = Double.POSITIVE_INFINITY;
        }
    }

    private final LeastSquaresNewton newton = new LeastSquaresNewton();

    /**
     * After the aimed steps come to rest: takes the configuration to the optimum of the true
     * weighted error ({@link LeastSquaresNewton}), where goals that share joints with one out of
     * reach compromise as their weights say (the aimed steps weigh it by its aim), and which even
     * one goal's aimed steps approach only slowly; returns the steps taken, -1 for a tree it does
     * not take or with more than {@code mostJoints} joints to solve for.
     */
    public int polish(KinematicTree chain, double rotationScale, double tolerance, int mostJoints) {
        return newton.polish(chain, goals, rotationScale, tolerance, mostJoints);
    }
}
