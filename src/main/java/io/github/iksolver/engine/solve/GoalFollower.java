package io.github.iksolver.engine.solve;

import io.github.iksolver.engine.goals.GoalErrors;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.step.LevenbergMarquardtRule;
import io.github.iksolver.engine.step.TaskStepper;

/**
 * The manual's main loop made reliable: {@code JointSystem.moveToTarget()} one bounded frame at a
 * time, which never rests short of a target the chain can reach.
 *
 * <p>Each frame is a Jacobian step ({@link TaskStepper}, by the facade's method) while that makes
 * progress. When it stops making progress (a step that helps no more, a joint pinned at a limit,
 * a local minimum, a stretched chain aimed along its own line, or a window of frames that removes
 * too little of the error), the full solver finds configurations that reach the target, from the
 * current one, and the nearest becomes a <i>plan</i>: the arm then heads for it along the straight
 * line in joint space (the short way round for continuous joints), in frames bounded like the
 * Jacobian's (no joint turns more than 45°, the end effector moves at most the facade's step).
 * That line is monotone in every joint, so the arm never oscillates on its way, though the error
 * may grow for a while as it goes round a limit. When no plan reaches the target, the arm heads
 * for the closest configuration found (if it is closer than where it is) and then rests there, or
 * else rests where it stands.
 *
 * <p>On an arm with a closed form and a full pose, the plan is its solution nearest the current
 * configuration, found at once. A frame's work is bounded: the plan is sought a slice of solver steps a frame
 * ({@link #planStepsPerFrame}), the arm going on by its own frames meanwhile where they still
 * helped and holding still where they had stalled outright. Deterministic (the plans use a work
 * bound and a fixed seed, never the clock) and allocation-free per frame once its arrays fit the
 * chain; a plan is sought at most once per stall.
 *
 * <p>Longer than most classes here because a frame's decision is one state machine: stepping,
 * seeking a plan in slices, heading along it, resting, with the speed limits and the held goals
 * applied to whichever frame it is; split, each part would need the whole state.
 */
public final class GoalFollower {
    /** What a frame did: the API's {@code StepStatus}, one for one. */
    public enum Status {
        /** Every goal is within its tolerance. */
        REACHED,
        /** The joints moved toward the goals. */
        MOVING,
        /** The goals are out of reach: the joints rest at the closest pose found. */
        UNREACHABLE
    }

    /** Frames over which progress is judged. */
    static final int PROGRESS_WINDOW = 12;
    /** A window of Jacobian frames that removes less than this fraction of the error is a stall. */
    static final double MINIMUM_PROGRESS = 0.05;
    /**
     * The most solves made for one plan, each with its own seed, to find a solution near the
     * current pose; one found by descent from the current pose, without a restart, ends the search.
     */
    static final int PLAN_ATTEMPTS = 4;
    /** The work bound of one of those solves, in steps: a plan never depends on the clock. */
    static final int PLAN_ITERATIONS = 4_000;
    /**
     * The steps of the plan search one frame takes, at most: the search goes on next frame, so
     * that a frame's work is bounded whatever the chain and the target. A step costs about as
     * much as the joints it moves, so that long chains take fewer a frame, down to
     * {@value #FEWEST_PLAN_STEPS_PER_FRAME}: {@code PLAN_WORK_PER_FRAME / joints} in all.
     */
    static final int PLAN_STEPS_PER_FRAME = 32;
    static final int FEWEST_PLAN_STEPS_PER_FRAME = 2;
    static final int PLAN_WORK_PER_FRAME = 16_384;
    private static final int MAX_HALVINGS = 30;

    private final MoveWorkspace workspace;
    private final TaskStepper stepper;
    private final TaskStepper planStepper = new TaskStepper();
    private final RestartingSolver planner = new RestartingSolver(planStepper);
    private KinematicTree planChain;
    private final SolverSettings planSettings = SolverSettings.forEngine();
    private long planGeometry = -1;
    private double[] plan = new double[0];
    private double[] start = new double[0];
    private double[] direction = new double[0];
    private double[] beyond = new double[0];
    private double[] resting = new double[0];
    /** Every end effector's position before a frame along the plan. */
    private double[] startEffectors = new double[0];
    private boolean following;
    private boolean atRest;
    /** Whether a plan was sought for this target and none was found: seeking again would find none again. */
    private boolean planFailed;
    /** Whether a plan is being sought, a slice of the search each frame. */
    private boolean searching;
    /** Whether the arm holds still while the plan is sought: its own frames had stalled outright. */
    private boolean holding;
    /** The search under way: which of the {@value #PLAN_ATTEMPTS} solves, and the best found so far. */
    private int attempt;
    private long planSeed;
    private double bestDistance;
    private boolean solved;
    private boolean found;
    /** The time a frame stands for (0: none), and the values before a frame and its motion, to limit its speed. */
    private double frameTime;
    private double[] before = new double[0];
    private double[] motion = new double[0];
    /** Whether plans come from an arm's closed form where it has one; the search for them, and its weights. */
    private boolean closedForm = true;
    private SolutionSearch closedForms;
    private GoalSet lastTargets;
    private long lastTargetsRevision;
    private int windowFrames;
    private double windowError;

    public GoalFollower(MoveWorkspace workspace) {
        this.workspace = workspace;
        this.stepper = workspace.stepper();
    }

    /** The steps the plan searches have taken so far: what bounds a frame's work. */
    public long planStepsTaken() {
        return planStepper.stepsTaken();
    }

    /** Forgets the plan and the progress so far: the target, or the chain's geometry, changed. */
    void reset() {
        following = false;
        atRest = false;
        planFailed = false;
        searching = false;
        lastTargets = null;
        restartWindow();
    }

    private void restartWindow() {
        windowFrames = 0;
        windowError = Double.POSITIVE_INFINITY;
    }

    /**
     * One frame of the main loop. With a frame time ({@link #setFrameTime}) and joints of limited speed, the frame's
     * motion is scaled down, as a whole, until no joint moves more than its speed times the frame time: the
     * direction of each frame is kept, and the frames that follow carry on from where it stopped.
     */
    public Status step(KinematicTree chain, GoalSet target, MoveRule move, double damping, double maxStep,
                    double rotationScale, long seed) {
        if (!(frameTime > 0) || !chain.hasSpeedLimits()) {
            return frame(chain, target, move, damping, maxStep, rotationScale, seed);
        }
        int n = chain.size();
        if (before.length < n) {
            before = new double[n];
            motion = new double[n];
        }
        chain.clampIntoLimits();
        chain.copyValuesTo(before);
        Status status = frame(chain, target, move, damping, maxStep, rotationScale, seed);
        double factor = 1;
        for (int j = 0; j < n; j++) {
            double d = chain.value(j) - before[j];
            if (chain.type(j) == KinematicTree.CONTINUOUS) {
                d = KinematicTree.wrap(d);
            }
            motion[j] = d;
            double allowed = chain.speedLimit(j) * frameTime;
            if (Math.abs(d) > allowed) {
                factor = Math.min(factor, allowed / Math.abs(d));
            }
        }
        if (factor >= 1) {
            return status;
        }
        chain.setValues(before, motion, factor);
        stepper.errors().evaluate(chain, target, rotationScale);
        return stepper.errors().allReached() ? Status.REACHED : Status.MOVING;
    }

    /** The goals of the highest of several priority levels (held contacts), refilled each plan frame. */
    private final GoalSet topLevel = new GoalSet();
    /** The goal set and its revision {@link #topLevel} was gathered from. */
    private GoalSet topLevelOf;
    private long topLevelRevision;
    /** Its own stepper, so that the main goals' evaluation and layout stay as they are. */
    private final TaskStepper holder = new TaskStepper();
    /** Steps a plan frame may take to put the highest level's goals back. */
    static final int HOLD_STEPS = 8;

    /**
     * Along a plan's straight line in joint space the goals of the highest level drift, though the
     * plan itself meets them (a held foot would slide under a leaning body): a few Jacobian steps
     * for those goals alone put them back each frame, and the next frame heads for the plan from
     * there. Nothing to do with one level.
     */
    private void holdTopLevel(KinematicTree chain, GoalSet target, double damping, double maxStep,
            double rotationScale) {
        GoalErrors errors = stepper.errors();
        // The frame began with an evaluation of these goals: their levels are known without another,
        // and the goals of the highest are gathered again only when the goals changed.
        if (errors.levels() < 2) {
            return;
        }
        if (topLevelOf != target || topLevelRevision != target.revision()) {
            topLevelOf = target;
            topLevelRevision = target.revision();
            topLevel.clear();
            for (int k = 0; k < errors.goalCount(); k++) {
                if (errors.layout.level[k] == 0) {
                    topLevel.add(errors.goal(k));
                }
            }
        }
        for (int i = 0; i < HOLD_STEPS; i++) {
            if (holder.step(chain, topLevel, LevenbergMarquardtRule.INSTANCE, damping, maxStep, rotationScale)
                    != TaskStepper.Outcome.MOVED) {
                return;
            }
        }
    }

    /**
     * @param seconds the time a frame stands for, which with the joints' speed limits bounds a frame's motion; 0
     *     (the default) for none
     */
    public void setFrameTime(double seconds) {
        frameTime = seconds;
    }

    private Status frame(KinematicTree chain, GoalSet target, MoveRule move, double damping, double maxStep,
                    double rotationScale, long seed) {
        int n = chain.size();
        if (plan.length < n) {
            plan = new double[n];
            start = new double[n];
            direction = new double[n];
            beyond = new double[n];
            resting = new double[n];
        }
        long revision = target.revision();
        if (target != lastTargets || revision != lastTargetsRevision
                || following && chain.structureRevision() != planGeometry) {
            reset();
            lastTargets = target;
            lastTargetsRevision = revision;
        }
        chain.clampIntoLimits();
        double error = stepper.errors().evaluate(chain, target, rotationScale);
        if (stepper.errors().allReached()) {
            following = false;
            searching = false;
            return Status.REACHED;
        }
        if (atRest) {
            if (sameValues(chain, resting)) {
                return Status.UNREACHABLE;
            }
            // Moved by hand: look again from here.
            atRest = false;
            restartWindow();
        }
        if (following) {
            boolean arrived = headForPlan(chain, maxStep);
            holdTopLevel(chain, target, damping, maxStep, rotationScale);
            stepper.errors().evaluate(chain, target, rotationScale);
            if (!arrived) {
                return stepper.errors().allReached() ? Status.REACHED : Status.MOVING;
            }
            following = false;
            restartWindow();
            if (stepper.errors().allReached()) {
                return Status.REACHED;
            }
            // The plan was the closest pose, not a solution: it is where the arm rests.
            return rest(chain);
        }
        if (searching) {
            if (!holding) {
                // The arm's own frames still helped, if slowly: they go on while the plan is sought.
                TaskStepper.Outcome outcome = move.move(workspace, chain, target, damping, maxStep,
                        rotationScale);
                if (outcome == TaskStepper.Outcome.WITHIN_TOLERANCE || stepper.errors().allReached()) {
                    searching = false;
                    return Status.REACHED;
                }
                holding = outcome == TaskStepper.Outcome.STALLED;
            }
            return searchPlan(chain, target, rotationScale);
        }
        TaskStepper.Outcome outcome = move.move(workspace, chain, target, damping, maxStep, rotationScale);
        if (outcome == TaskStepper.Outcome.WITHIN_TOLERANCE) {
            return Status.REACHED;
        }
        if (stepper.errors().allReached()) {
            return Status.REACHED;
        }
        boolean stalled = outcome == TaskStepper.Outcome.STALLED;
        if (windowError == Double.POSITIVE_INFINITY) {
            windowError = error;
        }
        if (++windowFrames >= PROGRESS_WINDOW) {
            stalled |= stepper.errors().weightedError() > (1 - MINIMUM_PROGRESS) * windowError;
            windowFrames = 0;
            windowError = stepper.errors().weightedError();
        }
        if (!stalled) {
            return Status.MOVING;
        }
        if (planFailed) {
            return outcome == TaskStepper.Outcome.STALLED ? rest(chain) : Status.MOVING;
        }
        beginPlan(chain, seed);
        holding = outcome == TaskStepper.Outcome.STALLED;
        return searchPlan(chain, target, rotationScale);
    }

    /**
     * One frame's slice of the plan search; when the search ends, the arm follows the plan found,
     * or, with none, rests where it stands.
     */
    private Status searchPlan(KinematicTree chain, GoalSet target, double rotationScale) {
        if (!advancePlan(chain, target, rotationScale)) {
            return Status.MOVING;
        }
        searching = false;
        if (found) {
            following = true;
            return Status.MOVING;
        }
        // Nothing found reaches the target or comes nearer it than the arm stands: it rests here.
        planFailed = true;
        return rest(chain);
    }

    private Status rest(KinematicTree chain) {
        atRest = true;
        chain.copyValuesTo(resting);
        return Status.UNREACHABLE;
    }

    private static boolean sameValues(KinematicTree chain, double[] values) {
        for (int j = 0; j < chain.size(); j++) {
            if (chain.value(j) != values[j]) {
                return false;
            }
        }
        return true;
    }

    /**
     * Starts the search for a plan: solves for the target from the current configuration, a few
     * times with different seeds, keeping the solution nearest the current configuration; failing
     * that, the closest configuration found, if it is clearly closer to the target than where the
     * arm stands when the search ends. {@link #advancePlan} carries it out a slice a frame.
     */
    private void beginPlan(KinematicTree chain, long seed) {
        if (planChain == null || planGeometry != chain.structureRevision()) {
            // Only when the bones themselves changed: a plan per stall allocates nothing.
            planChain = chain.copy();
            planGeometry = chain.structureRevision();
            planSettings.maxIterations = PLAN_ITERATIONS;
        }
        chain.copyValuesTo(start);
        searching = true;
        attempt = -1;
        planSeed = seed;
        bestDistance = Double.POSITIVE_INFINITY;
        solved = false;
        found = false;
    }

    /**
     * Takes at most {@link #planStepsPerFrame} steps of the plan search; returns whether it has
     * ended, with {@link #found} telling whether {@link #plan} holds a configuration to head for.
     */
    private boolean advancePlan(KinematicTree chain, GoalSet target, double rotationScale) {
        if (attempt < 0 && closedFormPlan(target)) {
            return true;
        }
        int steps = planStepsPerFrame(chain.size());
        while (true) {
            if (attempt >= 0) {
                steps = planner.advance(steps);
                if (!planner.done()) {
                    return false;
                }
                if (attemptEnded(chain, target, rotationScale)) {
                    return true;
                }
            }
            if (++attempt == PLAN_ATTEMPTS) {
                return true;
            }
            planChain.setValues(start);
            planSettings.seed = planSeed + attempt;
            planner.begin(planChain, target, planSettings, true);
        }
    }

    /**
     * On an arm with a closed form and a full pose: the plan is its solution nearest the current configuration, at
     * once (a few microseconds, whatever the pose); false where there is none, and the search goes on as ever.
     */
    private boolean closedFormPlan(GoalSet target) {
        if (!closedForm) {
            return false;
        }
        if (closedForms == null) {
            closedForms = new SolutionSearch(planner, planStepper);
        }
        if (closedForms.nearestClosedForm(planChain, target, planSettings, start) == 0) {
            return false;
        }
        System.arraycopy(closedForms.solution(0), 0, plan, 0, planChain.size());
        solved = true;
        found = true;
        return true;
    }

    /**
     * @param closedForm whether a plan for an arm with a closed form is its nearest solution (on by default); off,
     *     plans are sought by the numerical engine alone
     */
    public void setClosedForm(boolean closedForm) {
        this.closedForm = closedForm;
    }

    /** The plan steps a frame of a chain of {@code joints} joints takes at most. */
    public static int planStepsPerFrame(int joints) {
        return Math.max(FEWEST_PLAN_STEPS_PER_FRAME,
                Math.min(PLAN_STEPS_PER_FRAME, PLAN_WORK_PER_FRAME / Math.max(1, joints)));
    }

    /** Weighs the solve just ended against the best so far; returns whether the search is over. */
    private boolean attemptEnded(KinematicTree chain, GoalSet target, double rotationScale) {
        double distance = squaredDistance(planChain, start);
        if (planner.reached()) {
            if (!solved || distance < bestDistance) {
                bestDistance = distance;
                planChain.copyValuesTo(plan);
            }
            solved = true;
            found = true;
            // Found by descent from here: as near as a solution comes.
            return planner.restarts() == 0;
        }
        // Out of reach, most likely: other seeds would search as long to find the same.
        if (solved) {
            return true;
        }
        double error = planStepper.errors().evaluate(planChain, target, rotationScale);
        double current = stepper.errors().evaluate(chain, target, rotationScale);
        if (error < current - smallestTolerance(target)) {
            planChain.copyValuesTo(plan);
            found = true;
        }
        return true;
    }

    private static double smallestTolerance(GoalSet targets) {
        double smallest = Double.POSITIVE_INFINITY;
        for (int i = 0; i < targets.count(); i++) {
            smallest = Math.min(smallest, targets.get(i).distanceTolerance);
        }
        return smallest;
    }

    /**
     * The squared joint-space distance from {@code values} to the chain's configuration, the short way round for
     * continuous joints.
     */
    private static double squaredDistance(KinematicTree chain, double[] values) {
        double sum = 0;
        for (int j = 0; j < chain.size(); j++) {
            double d = chain.value(j) - values[j];
            if (chain.type(j) == KinematicTree.CONTINUOUS) {
                d = KinematicTree.wrap(d);
            }
            sum += d * d;
        }
        return sum;
    }

    /**
     * One bounded frame along the straight joint-space line to the plan; returns whether it arrived.
     * The first fraction tried is the most the joint caps allow; it is halved until the end
     * effector moves no farther than {@code maxStep}, never below the fraction that the
     * per-joint bound {@code Σ |Δ_j| · beyond_j} already guarantees.
     */
    private boolean headForPlan(KinematicTree chain, double maxStep) {
        int n = chain.size();
        chain.copyValuesTo(start);
        chain.reachesBeyond(beyond);
        double maxSlide = TaskStepper.MAX_SLIDE_FRACTION * chain.reach();
        double fraction = 1;
        double bound = 0;
        for (int j = 0; j < n; j++) {
            double d = plan[j] - start[j];
            if (chain.type(j) == KinematicTree.CONTINUOUS) {
                d = KinematicTree.wrap(d);
            }
            direction[j] = d;
            double size = Math.abs(d);
            boolean prismatic = chain.type(j) == KinematicTree.PRISMATIC;
            double cap = prismatic ? maxSlide : TaskStepper.MAX_JOINT_STEP;
            if (size > cap) {
                fraction = Math.min(fraction, cap / size);
            }
            bound += prismatic ? size : size * beyond[j];
        }
        double guaranteed = bound > maxStep ? maxStep / bound : 1;
        int effectors = chain.effectorCount();
        if (startEffectors.length < 3 * effectors) {
            startEffectors = new double[3 * effectors];
        }
        for (int k = 0; k < 3 * effectors; k++) {
            startEffectors[k] = chain.effector(k / 3, k % 3);
        }
        // Whether the chain already stands at start + fraction · direction (a trial that passed).
        boolean placed = false;
        for (int halving = 0; halving < MAX_HALVINGS && fraction > guaranteed; halving++) {
            chain.setValues(start, direction, fraction);
            chain.update();
            if (withinStep(chain, maxStep)) {
                placed = true;
                break;
            }
            fraction = Math.max(guaranteed, fraction * 0.5);
        }
        if (fraction >= 1) {
            // Exactly at the plan, not a rounding short of it.
            chain.setValues(plan);
            chain.clampIntoLimits();
            return true;
        }
        if (!placed) {
            chain.setValues(start, direction, fraction);
        }
        return false;
    }

    /** Whether no end effector moved farther than {@code maxStep} from where the frame began. */
    private boolean withinStep(KinematicTree chain, double maxStep) {
        for (int k = 0; k < chain.effectorCount(); k++) {
            if (chain.effectorDistanceSquared(k, startEffectors, 3 * k) > maxStep * maxStep) {
                return false;
            }
        }
        return true;
    }
}
