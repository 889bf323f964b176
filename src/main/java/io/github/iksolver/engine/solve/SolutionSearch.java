package io.github.iksolver.engine.solve;

import io.github.iksolver.engine.closedform.ClosedForm;
import io.github.iksolver.engine.goals.EffectorGoal;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.kinematics.WholeTurns;
import io.github.iksolver.engine.step.TaskStepper;

import java.util.Arrays;
import java.util.Random;

/**
 * The distinct solutions of one set of goals that a search finds, nearest a given configuration
 * first. On an arm with a closed form ({@link ClosedForm}) and a full pose: every solution
 * within the limits, at once. Elsewhere, numerically: one solve from that configuration, then
 * solves from starts drawn evenly over the joints' ranges (a joint that moves no goal keeps the
 * given value) or from a found solution with one joint turned half a turn, each solve the
 * engine's own, with its work bound, each solution polished before it is compared. Two solutions
 * are one where every joint is within {@link #SAME} of the other's value, modulo a turn on a joint
 * whose range is more than a turn; of such a joint, a solution reports the value nearest the given
 * one within the limits. The distance is the weighted Euclidean one in joint space. A numerical
 * search that finds nothing in its first {@link #HOPELESS} solves stops there (a goal out of reach
 * would spend every solve's whole work bound); its set is what the starts find, and may miss a
 * solution whose basin no start fell in.
 */
public final class SolutionSearch {
    /** How close two solutions' joints must all be to count as one solution, in radians (metres for a slide). */
    public static final double SAME = 1e-3;
    /** How many solves in a row without a solution end a search that has found none. */
    static final int HOPELESS = 4;

    private final RestartingSolver solver;
    private final TaskStepper stepper;
    private final Random random = new Random();
    private double[][] solutions = new double[0][];
    private double[] distances = new double[0];
    private int count;
    private double[] start = new double[0];
    private double[] candidate = new double[0];
    private double[] reference = new double[0];
    /** Every joint weighted alike, for {@link #nearestClosedForm}. */
    private double[] unitWeights = new double[0];
    /** The closed form of the chain last searched (null where it has none), and what it was fitted to. */
    private ClosedForm arm;
    private KinematicTree fittedChain;
    private long fittedRevision = -1;
    private final double[][] closed = new double[ClosedForm.MOST][6];
    private final double[] position = new double[3];
    /** The goals tightened for a polish, and the polish's settings. */
    private EffectorGoal[] tight = new EffectorGoal[0];
    private final GoalSet tightGoals = new GoalSet();
    private final SolverSettings polishing = SolverSettings.forEngine();
    /** How much more closely a polish meets the goals, and in how many steps at most. */
    private static final double POLISH = 1e3;
    private static final int POLISH_ITERATIONS = 30;

    public SolutionSearch(RestartingSolver solver, TaskStepper stepper) {
        this.solver = solver;
        this.stepper = stepper;
    }

    /**
     * Searches.
     *
     * @param near the configuration the solutions are measured from (every joint's value)
     * @param weights each joint's weight in the distance (0 for a joint that is not counted, such as a follower)
     * @param most how many solutions to keep, at least 1: the nearest ones found
     * @param attempts how many solves, at least 1 (the first from {@code near})
     * @return how many solutions were found, at most {@code most}
     */
    public int search(KinematicTree chain, GoalSet goals, SolverSettings settings, double[] near, double[] weights,
            int most, int attempts) {
        int n = chain.size();
        if (searchClosedForm(chain, goals, settings, near, weights, most) > 0) {
            return count;
        }
        random.setSeed(settings.seed);
        for (int attempt = 0; attempt < attempts; attempt++) {
            if (attempt == 0) {
                chain.setValues(reference);
                chain.clampIntoLimits();
            } else {
                if (count > 0 && attempt % 2 == 0) {
                    turned(chain, attempt / 2);
                } else {
                    for (int j = 0; j < n; j++) {
                        start[j] = stepper.errors().movesGoal(j) && !chain.isFloatingBase(j)
                                ? RestartingSolver.randomValue(chain, j, random) : reference[j];
                    }
                }
                chain.setValues(start);
                chain.clampIntoLimits();
            }
            solver.solve(chain, goals, settings);
            if (solver.reached()) {
                polish(chain, goals, settings);
                chain.copyValuesTo(candidate);
                nearestTurns(chain, candidate);
                keep(chain, candidate, weights, most);
            } else if (count == 0 && attempt + 1 >= HOPELESS) {
                break;
            }
        }
        return count;
    }

    /**
     * @return whether the chain's closed form answers these goals: the setting on, the chain of a family (fitted once
     *     a geometry), one full pose. Cheap: what the callers ask before they prepare anything for it.
     */
    public boolean answersByClosedForm(KinematicTree chain, GoalSet goals, SolverSettings settings) {
        if (!settings.closedForm || goals.count() != 1 || !goals.get(0).hasPosition || !goals.get(0).hasOrientation) {
            return false;
        }
        if (chain.structureRevision() != fittedRevision || fittedChain != chain) {
            fittedChain = chain;
            fittedRevision = chain.structureRevision();
            arm = ClosedForm.fit(chain);
        }
        return arm != null;
    }

    /**
     * The closed form's part of {@link #search} alone: every solution within the limits of a full pose on an arm
     * with a closed form, nearest {@code near} first; 0 where the arm has none, the goals are not one full pose,
     * {@code settings.closedForm} is off, or no solution lies within the limits.
     */
    public int searchClosedForm(KinematicTree chain, GoalSet goals, SolverSettings settings, double[] near,
            double[] weights, int most) {
        int n = chain.size();
        if (start.length < n) {
            start = new double[n];
            candidate = new double[n];
            reference = new double[n];
        }
        System.arraycopy(near, 0, reference, 0, n);
        count = 0;
        return closedForm(chain, goals, settings, weights, most);
    }

    /**
     * The closed form's solution nearest {@code near}, every joint weighted alike, then {@link #solution}(0): 1, or 0
     * where the closed form does not answer these goals ({@link #answersByClosedForm}) or no solution lies within
     * the limits.
     */
    public int nearestClosedForm(KinematicTree chain, GoalSet goals, SolverSettings settings, double[] near) {
        if (!answersByClosedForm(chain, goals, settings)) {
            return 0;
        }
        int n = chain.size();
        if (unitWeights.length < n) {
            unitWeights = new double[n];
            Arrays.fill(unitWeights, 1);
        }
        return searchClosedForm(chain, goals, settings, near, unitWeights, 1);
    }

    /**
     * Every solution of a full pose on an arm with a closed form ({@link ClosedForm}), those within the limits
     * kept; none where the arm has none, the goals are not one full pose, or no solution lies within the limits (the
     * numerical search then tries).
     */
    private int closedForm(KinematicTree chain, GoalSet goals, SolverSettings settings, double[] weights, int most) {
        if (!answersByClosedForm(chain, goals, settings)) {
            return 0;
        }
        EffectorGoal goal = goals.get(0);
        position[0] = goal.x;
        position[1] = goal.y;
        position[2] = goal.z;
        int found = arm.solve(goal.rotation, position, closed);
        for (int i = 0; i < found; i++) {
            System.arraycopy(closed[i], 0, candidate, 0, chain.size());
            nearestTurns(chain, candidate);
            if (!intoLimits(chain, candidate)) {
                continue;
            }
            if (arm.isExact()) {
                keep(chain, candidate, weights, most);
                continue;
            }
            chain.setValues(candidate);
            stepper.errors().evaluate(chain, goals, settings.rotationScale(chain));
            if (!stepper.errors().allReached()) {
                // A chain only nearly of the family (axes parallel within the tolerance): polished numerically.
                polish(chain, goals, settings);
                stepper.errors().evaluate(chain, goals, settings.rotationScale(chain));
                if (!stepper.errors().allReached()) {
                    continue;
                }
                chain.copyValuesTo(candidate);
            }
            keep(chain, candidate, weights, most);
        }
        return count;
    }

    /**
     * Brings each angle within its joint's limits by whole turns where it lies outside them (a closed form's angles
     * lie in (-π, π], a joint's limits anywhere: a Kinova's second joint turns from 0.8 to 5.5 rad); returns whether
     * every joint then lies within its limits.
     */
    private static boolean intoLimits(KinematicTree chain, double[] values) {
        for (int j = 0; j < chain.size(); j++) {
            values[j] = WholeTurns.intoLimits(chain, j, values[j]);
            if (values[j] < chain.lowerLimit(j) || values[j] > chain.upperLimit(j)) {
                return false;
            }
        }
        return true;
    }

    /**
     * Into {@link #start}, variation {@code k} of the solutions found: one of them with one joint turned half a turn
     * (a solution's neighbour in another branch lies across such a turn: an elbow or a wrist flipped), the solutions
     * and joints taken in turn.
     */
    private void turned(KinematicTree chain, int k) {
        double[] solution = solutions[k % count];
        System.arraycopy(solution, 0, start, 0, chain.size());
        int joint = (k / count) % chain.size();
        if (chain.type(joint) != KinematicTree.PRISMATIC && !chain.isBall(joint)) {
            start[joint] = KinematicTree.wrap(solution[joint] + Math.PI);
        }
    }

    /**
     * Meets the goals a thousand times more closely, from the solution found: solutions are compared joint by joint,
     * and two met only to the tolerance can lie far apart in joints where the arm is near a singular pose. A polish
     * that fails to get closer leaves the solution as it was found.
     */
    private void polish(KinematicTree chain, GoalSet goals, SolverSettings settings) {
        if (tight.length < goals.count()) {
            tight = Arrays.copyOf(tight, goals.count());
        }
        tightGoals.clear();
        for (int i = 0; i < goals.count(); i++) {
            if (tight[i] == null) {
                tight[i] = new EffectorGoal();
            }
            tight[i].setTightened(goals.get(i), POLISH);
            tightGoals.add(tight[i]);
        }
        chain.copyValuesTo(start);
        polishing.copyFrom(settings);
        polishing.maxIterations = POLISH_ITERATIONS;
        solver.solve(chain, tightGoals, polishing);
        if (!solver.reached()) {
            chain.setValues(start);
        }
    }

    /** Moves each joint whose range is more than a turn by whole turns to the value nearest the reference. */
    private void nearestTurns(KinematicTree chain, double[] values) {
        for (int j = 0; j < chain.size(); j++) {
            values[j] = WholeTurns.nearest(chain, j, values[j], reference[j]);
        }
    }

    private void keep(KinematicTree chain, double[] values, double[] weights, int most) {
        double distance = 0;
        for (int j = 0; j < chain.size(); j++) {
            double d = values[j] - reference[j];
            distance += weights[j] * d * d;
        }
        distance = Math.sqrt(distance);
        // Farther than every kept one of a full list: out, before the comparisons with each.
        if (count == most && distance >= distances[count - 1]) {
            return;
        }
        for (int s = 0; s < count; s++) {
            if (same(chain, solutions[s], values)) {
                return;
            }
        }
        if (solutions.length < most) {
            solutions = Arrays.copyOf(solutions, most);
            distances = Arrays.copyOf(distances, most);
        }
        int at = count == most ? most - 1 : count++;
        if (solutions[at] == null || solutions[at].length < values.length) {
            solutions[at] = new double[values.length];
        }
        double[] kept = solutions[at];
        System.arraycopy(values, 0, kept, 0, chain.size());
        // Insertion into the sorted list: nearest first, the first found first among equals.
        while (at > 0 && distances[at - 1] > distance) {
            solutions[at] = solutions[at - 1];
            distances[at] = distances[at - 1];
            at--;
        }
        solutions[at] = kept;
        distances[at] = distance;
    }

    private static boolean same(KinematicTree chain, double[] a, double[] b) {
        for (int j = 0; j < chain.size(); j++) {
            if (Math.abs(WholeTurns.difference(chain, j, a[j], b[j])) > SAME) {
                return false;
            }
        }
        return true;
    }

    /** @return solution {@code i} of the last search, nearest first: every joint's value */
    public double[] solution(int i) {
        return solutions[i];
    }

    /** @return the weighted distance of solution {@code i} from the configuration searched near */
    public double distance(int i) {
        return distances[i];
    }
}
