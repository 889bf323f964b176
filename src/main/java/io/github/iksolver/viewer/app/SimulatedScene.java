package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.SolverMethod;
import io.github.iksolver.ik.StepStatus;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.viewer.FrameBuffer;

import java.util.List;

/**
 * A scene that moves one {@code moveToTarget()} step a frame, as the manual's main loop does:
 * the demo's arm, or a robot. What {@link SceneImages} needs to render it or record it moving.
 */
public interface SimulatedScene {
    /** One frame: one bounded step toward the targets; returns what the step said. */
    StepStatus step();

    /** @return what the last step said, or null before the first step toward the present targets */
    StepStatus status();

    /** @return the joint values now (radians, metres) */
    double[] jointValues();

    /** Puts the scene in a recorded pose with the status it had there: a recorded motion played back. */
    void show(double[] values, StepStatus recorded);

    /** Adds the points a view must show of the scene as it is now. */
    void addShown(List<Point3Df> points);

    /** Frames the view on what the scene shows now and {@code more} points. */
    void frameView(List<Point3Df> more);

    /** Draws the scene; returns the image. */
    FrameBuffer render();

    /** @return the heads-up display's lines for an image (no frame rate), the simulation running or not */
    List<String> hudLines(boolean simulating);

    /**
     * @return the method after {@code method}, in {@link SolverMethod}'s order, round again after the last: what the
     *     method key picks
     */
    static SolverMethod nextMethod(SolverMethod method) {
        SolverMethod[] methods = SolverMethod.values();
        return methods[(method.ordinal() + 1) % methods.length];
    }

    /**
     * Steps until the scene rests (reached, or out of reach), at most {@code limit} steps; returns how many moved it.
     */
    default int settle(int limit) {
        int steps = 0;
        while (steps < limit && step() == StepStatus.MOVING) {
            steps++;
        }
        return steps;
    }
}
