package io.github.iksolver.ik;

import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.math.Matrix;
import io.github.iksolver.testing.RandomChains;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;

/** The analytic Jacobian against central finite differences of the engine's forward kinematics. */
class JacobianTest {
    @Test
    void matchesFiniteDifferencesOnRandomThreeDimensionalChains() {
        Random random = new Random(42);
        double h = 1e-6;
        for (int trial = 0; trial < 50; trial++) {
            JointSystem system = RandomChains.chain(random, 1 + random.nextInt(12));
            int n = system.getNumJoints();
            double[] angles = new double[n];
            for (int j = 0; j < n; j++) {
                angles[j] = (random.nextDouble() * 2 - 1) * Math.PI;
            }
            system.setJointValues(angles);
            Matrix jacobian = system.getJacobian();
            KinematicTree chain = system.getRoot().chain();
            for (int j = 0; j < n; j++) {
                double[] plus = effectorAt(chain, angles, j, h);
                double[] minus = effectorAt(chain, angles, j, -h);
                for (int row = 0; row < 3; row++) {
                    double numeric = (plus[row] - minus[row]) / (2 * h);
                    assertEquals(numeric, jacobian.get(row, j), 1e-6,
                            "trial " + trial + ", d(effector " + row + ")/d(angle " + j + ")");
                }
            }
            system.setJointValues(angles);
        }
    }

    private static double[] effectorAt(KinematicTree chain, double[] angles, int joint, double offset) {
        double[] moved = angles.clone();
        moved[joint] += offset;
        chain.setValues(moved);
        chain.update();
        return new double[] {chain.effector(0), chain.effector(1), chain.effector(2)};
    }
}
