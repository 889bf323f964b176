package io.github.iksolver.engine.solve;

import io.github.iksolver.engine.goals.GoalErrors;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.step.TaskStepper;

/**
 * {@code JointSystem.solve()} for a method that solves by its own passes
 * ({@code SolverMethod.solvesByItsOwnPasses()}: SDLS, CCD, FABRIK), whose answer is a pose of its
 * own kind, not Levenberg-Marquardt's: the method's frames, unclamped (each aims at the goals
 * themselves), from the current pose until the goals are within tolerance. Where the passes stop
 * making progress (a pass that helps nothing, or {@value GoalFollower#PROGRESS_WINDOW} passes
 * that remove less than {@value GoalFollower#MINIMUM_PROGRESS} of the error), the rest of the
 * work bound (and of the time budget, if one is set) goes to {@link RestartingSolver} from that
 * pose, so that such a solve never ends short of what Levenberg-Marquardt reaches from there.
 * Deterministic without a time budget (the clock is then never read); allocation-free per solve.
 */
public final class MethodSolver {
    private final MoveWorkspace workspace;
    private final TaskStepper stepper;
    private final RestartingSolver finisher;
    private final SolverSettings finishing = SolverSettings.forEngine();
    private int iterations;
    private boolean reached;

    public MethodSolver(MoveWorkspace workspace, RestartingSolver finisher) {
        this.workspace = workspace;
        this.stepper = workspace.stepper();
        this.finisher = finisher;
    }

    /** Solves from the chain's current values by {@code move}, a method's frame; leaves the chain where it ends. */
    public void solve(KinematicTree chain, GoalSet goals, MoveRule move, SolverSettings settings) {
        boolean timed = settings.budgetNanos != Long.MAX_VALUE;
        long started = timed ? System.nanoTime() : 0;
        double damping = settings.frameDamping(chain);
        double rotationScale = settings.rotationScale(chain);
        GoalErrors errors = stepper.errors();
        chain.clampIntoLimits();
        errors.evaluate(chain, goals, rotationScale);
        iterations = 0;
        reached = errors.allReached();
        double windowError = errors.weightedError();
        boolean stalled = false;
        while (!reached && !stalled && iterations < settings.maxIterations
                && !(timed && System.nanoTime() - started >= settings.budgetNanos)) {
            TaskStepper.Outcome outcome = move.move(workspace, chain, goals, damping, Double.POSITIVE_INFINITY,
                    rotationScale);
            iterations++;
            reached = outcome == TaskStepper.Outcome.WITHIN_TOLERANCE || errors.allReached();
            stalled = outcome == TaskStepper.Outcome.STALLED;
            if (iterations % GoalFollower.PROGRESS_WINDOW == 0) {
                stalled |= errors.weightedError() > (1 - GoalFollower.MINIMUM_PROGRESS) * windowError;
                windowError = errors.weightedError();
            }
        }
        int left = settings.maxIterations - iterations;
        long spent = timed ? System.nanoTime() - started : 0;
        if (!reached && left > 0 && spent < settings.budgetNanos) {
            finishing.copyFrom(settings);
            finishing.maxIterations = left;
            finishing.budgetNanos = timed ? settings.budgetNanos - spent : Long.MAX_VALUE;
            finisher.solve(chain, goals, finishing);
            iterations += finisher.iterations();
            reached = finisher.reached();
        }
        errors.evaluate(chain, goals, rotationScale);
    }

    public int iterations() {
        return iterations;
    }

    public boolean reached() {
        return reached;
    }

    public double positionError() {
        return stepper.errors().positionError();
    }

    public double orientationError() {
        return stepper.errors().orientationError();
    }
}
