package io.github.iksolver.ik;

import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.kinematics.Validation;
import io.github.iksolver.engine.solve.RestartingSolver;
import io.github.iksolver.engine.solve.SolutionSearch;
import io.github.iksolver.engine.solve.SolverSettings;
import io.github.iksolver.engine.step.TaskStepper;

import java.util.Arrays;

/**
 * {@link IkSolver}'s solution sets and nearest answers: the users' values (the independent
 * joints) turned into the engine's (every joint) and back, the distance weights, and the search.
 * One per solver, made on first use.
 */
final class SolutionFinder {
    /** The solves a search makes by default: on a UR5, enough to find all its solutions at 97% of poses. */
    static final int DEFAULT_ATTEMPTS = 128;

    private final SolutionSearch search;
    /** Each independent joint's weight in the distance; null for 1 each. */
    private double[] weights;
    private int attempts = DEFAULT_ATTEMPTS;
    private double[] near = new double[0];
    private double[] engineWeights = new double[0];

    SolutionFinder(RestartingSolver solver, TaskStepper stepper) {
        this.search = new SolutionSearch(solver, stepper);
    }

    void setWeights(KinematicTree chain, double[] values) {
        if (values == null) {
            weights = null;
            return;
        }
        Validation.values("weights", values, chain.independentCount());
        for (int i = 0; i < values.length; i++) {
            if (!(values[i] >= 0)) {
                throw new IllegalArgumentException("weights[" + i + "] must be 0 or more, was " + values[i]);
            }
        }
        weights = values.clone();
    }

    double[] weights() {
        return weights == null ? null : weights.clone();
    }

    void setAttempts(int value) {
        attempts = Validation.positiveCount("attempts", value);
    }

    int attempts() {
        return attempts;
    }

    void copyTo(SolutionFinder other) {
        other.weights = weights;
        other.attempts = attempts;
    }

    /** Searches near {@code nearValues} (users' values); returns how many solutions it found. */
    int find(KinematicTree chain, GoalSet targets, SolverSettings settings, double[] nearValues, int most) {
        prepare(chain, nearValues);
        return search.search(chain, targets, settings, near, engineWeights, most, attempts);
    }

    /** The closed form's solution nearest {@code nearValues}, where the arm has one: 1, or 0 (see SolutionSearch). */
    int nearestClosedForm(KinematicTree chain, GoalSet targets, SolverSettings settings, double[] nearValues) {
        if (!search.answersByClosedForm(chain, targets, settings)) {
            return 0;
        }
        prepare(chain, nearValues);
        return search.searchClosedForm(chain, targets, settings, near, engineWeights, 1);
    }

    private void prepare(KinematicTree chain, double[] nearValues) {
        int n = chain.size();
        if (near.length < n) {
            near = new double[n];
            engineWeights = new double[n];
        }
        chain.expandIndependent(nearValues, near);
        Arrays.fill(engineWeights, 0, n, 0);
        for (int i = 0; i < chain.independentCount(); i++) {
            engineWeights[chain.independentJoint(i)] = weights == null ? 1 : weights[i];
        }
    }

    /** Copies solution {@code i} of the last search into {@code out}, one value per independent joint. */
    void solution(KinematicTree chain, int i, double[] out) {
        double[] all = search.solution(i);
        for (int v = 0; v < chain.independentCount(); v++) {
            out[v] = all[chain.independentJoint(v)];
        }
    }

    /** Puts solution {@code i} of the last search on the chain. */
    void apply(KinematicTree chain, int i) {
        chain.setValues(search.solution(i));
    }
}
