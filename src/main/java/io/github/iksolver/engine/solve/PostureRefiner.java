package io.github.iksolver.engine.solve;

import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.step.LevenbergMarquardtRule;
import io.github.iksolver.engine.step.TaskStepper;

/**
 * The posture objective of {@code IkSolver.setPosture}: once a solve has met its goals, steps in
 * the goals' null space move the joints toward a rest pose; the null space is flat only to first
 * order, so after each such step a few Levenberg-Marquardt steps bring the goals back within
 * tolerance (a projected gradient). A step is kept only if every goal is then reached and the
 * distance to the rest pose (joint space, the short way round for continuous joints) fell.
 * Deterministic and allocation-free once sized.
 */
public final class PostureRefiner {
    /** Steps at most; each removes up to the weight's share of the distance, so a few dozen suffice. */
    static final int MAX_STEPS = 64;
    private static final int MAX_HALVINGS = 6;
    /** Steps that bring the goals back after a move along the null space; Gauss-Newton needs two or three. */
    private static final int CORRECTIONS = 6;
    /** A step that removes less than this share of the distance ends the refinement. */
    private static final double MINIMUM_PROGRESS = 1e-3;

    private double[] rest;
    private double weight;
    private double[] wanted = new double[0];
    private double[] saved = new double[0];
    private double[] step = new double[0];

    public boolean isSet() {
        return rest != null;
    }

    public void set(double[] values, double newWeight) {
        rest = values.clone();
        weight = newWeight;
    }

    public void clear() {
        rest = null;
    }

    public void copyTo(PostureRefiner other) {
        other.rest = rest == null ? null : rest.clone();
        other.weight = weight;
    }

    /** From a configuration that meets every goal, moves toward the rest pose while they stay met. */
    public void refine(KinematicTree chain, GoalSet goals, TaskStepper stepper, SolverSettings settings) {
        // Every goal is met: the posture moves in the null space of all of them, as one level.
        stepper.errors().mergeLevels(true);
        refineMerged(chain, goals, stepper, settings);
        stepper.errors().mergeLevels(false);
    }

    private void refineMerged(KinematicTree chain, GoalSet goals, TaskStepper stepper, SolverSettings settings) {
        double damping = settings.solveDamping(chain);
        double rotationScale = settings.rotationScale(chain);
        int n = chain.size();
        if (wanted.length < n) {
            wanted = new double[n];
            saved = new double[n];
            step = new double[n];
        }
        double distance = distance(chain);
        for (int s = 0; s < MAX_STEPS && distance > 0; s++) {
            for (int j = 0; j < n; j++) {
                wanted[j] = weight * difference(chain, j);
            }
            double[] delta = stepper.nullSpaceStep(chain, goals, wanted, damping, rotationScale);
            System.arraycopy(delta, 0, step, 0, n);
            chain.copyValuesTo(saved);
            double fraction = 1;
            boolean moved = false;
            for (int attempt = 0; attempt <= MAX_HALVINGS && !moved; attempt++) {
                chain.setValues(saved, step, fraction);
                stepper.errors().evaluate(chain, goals, rotationScale);
                for (int c = 0; c < CORRECTIONS && !stepper.errors().allReached(); c++) {
                    if (stepper.step(chain, goals, LevenbergMarquardtRule.INSTANCE, damping,
                            Double.POSITIVE_INFINITY, rotationScale) == TaskStepper.Outcome.STALLED) {
                        break;
                    }
                }
                double now = distance(chain);
                if (stepper.errors().allReached() && now < distance) {
                    moved = true;
                    boolean enough = now < (1 - MINIMUM_PROGRESS) * distance;
                    distance = now;
                    if (!enough) {
                        return;
                    }
                }
                fraction *= 0.5;
            }
            if (!moved) {
                chain.setValues(saved);
                return;
            }
        }
    }

    private double difference(KinematicTree chain, int j) {
        double d = rest[j] - chain.value(j);
        return chain.type(j) == KinematicTree.CONTINUOUS ? KinematicTree.wrap(d) : d;
    }

    private double distance(KinematicTree chain) {
        double sum = 0;
        for (int j = 0; j < chain.size(); j++) {
            double d = difference(chain, j);
            sum += d * d;
        }
        return Math.sqrt(sum);
    }
}
