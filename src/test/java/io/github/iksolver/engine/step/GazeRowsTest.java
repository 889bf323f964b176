package io.github.iksolver.engine.step;

import io.github.iksolver.engine.goals.EffectorGoal;
import io.github.iksolver.engine.goals.GoalErrors;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.urdf.UrdfReader;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;

/** A gaze's Jacobian rows are the derivative of its error rows, by central finite differences. */
class GazeRowsTest {
    @Test
    void aGazesRowsAreTheDerivativeOfItsError() throws Exception {
        KinematicTree chain = UrdfReader.read(Robots.urdf("humanoid"), "pelvis", "left_hand").chain();
        int n = chain.size();
        TaskStepper stepper = new TaskStepper();
        GoalErrors errors = stepper.errors();
        EffectorGoal gaze = new EffectorGoal();
        gaze.effector = 0;
        double[] axis = {0.3, -0.5, 0.8};
        double length = Math.sqrt(0.98);
        gaze.setGaze(0.7, -0.4, 1.1, new double[] {axis[0] / length, axis[1] / length, axis[2] / length}, 1e-4, 1, 0);
        GoalSet goals = new GoalSet();
        goals.add(gaze);
        double scale = 0.7;
        Random random = new Random(8);
        for (int trial = 0; trial < 5; trial++) {
            double[] values = new double[n];
            for (int j = 0; j < n; j++) {
                values[j] = Math.max(chain.minimum(j), Math.min(chain.maximum(j), random.nextGaussian()));
            }
            chain.setValues(values);
            double[] columns = stepper.jacobian(chain, goals, scale).clone();
            int rows = errors.layout.rows;
            assertEquals(3, rows);
            double h = 1e-6;
            for (int j = 0; j < n; j++) {
                double[] ahead = values.clone();
                double[] behind = values.clone();
                ahead[j] += h;
                behind[j] -= h;
                chain.setValues(ahead);
                errors.evaluate(chain, goals, scale);
                double[] plus = errors.error.clone();
                chain.setValues(behind);
                errors.evaluate(chain, goals, scale);
                double[] minus = errors.error.clone();
                for (int r = 0; r < 3; r++) {
                    // A step solves J Δ = error: J is the derivative of what the error is taken from.
                    assertEquals(-(plus[r] - minus[r]) / (2 * h), columns[rows * j + r], 1e-6,
                            "trial " + trial + ", joint " + j + ", row " + r);
                }
            }
        }
    }
}
