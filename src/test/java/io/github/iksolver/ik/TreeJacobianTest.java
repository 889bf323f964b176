package io.github.iksolver.ik;

import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.urdf.UrdfReader;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;

/**
 * Each end effector's Jacobian on random trees (random parents, rotated origins, any axes,
 * revolute and prismatic joints, several effectors with rotated tips) against central finite
 * differences of the engine's forward kinematics; a joint that does not move an effector must
 * have a zero column.
 */
class TreeJacobianTest {
    private static final double H = 1e-6;

    @Test
    void everyEffectorsJacobianMatchesFiniteDifferences() {
        Random random = new Random(42);
        for (int trial = 0; trial < 40; trial++) {
            KinematicTree tree = randomTree(random, 2 + random.nextInt(14), 1 + random.nextInt(4));
            int n = tree.size();
            double[] values = new double[n];
            for (int j = 0; j < n; j++) {
                values[j] = tree.type(j) == KinematicTree.PRISMATIC ? random.nextDouble() : (2 * random.nextDouble()
                        - 1) * 3;
            }
            for (int k = 0; k < tree.effectorCount(); k++) {
                tree.setValues(values);
                tree.update();
                double[] columns = new double[6 * n];
                tree.positionJacobian(k, columns, 6, 0);
                tree.orientationJacobian(k, columns, 6, 3, 1);
                for (int j = 0; j < n; j++) {
                    double[][] plus = effectorAt(tree, values, j, H, k);
                    double[][] minus = effectorAt(tree, values, j, -H, k);
                    for (int row = 0; row < 3; row++) {
                        double numeric = (plus[0][row] - minus[0][row]) / (2 * H);
                        assertEquals(numeric, columns[6 * j + row], 1e-6,
                                "trial " + trial + ", effector " + k + ", d(position " + row + ")/d(joint " + j + ")");
                    }
                    // Angular velocity from the rotation matrices: ω× ≈ (R₊ − R₋) R₀ᵀ / 2h.
                    double[] omega = angularVelocity(plus[1], minus[1], rotationAt(tree, values, k));
                    for (int row = 0; row < 3; row++) {
                        assertEquals(omega[row], columns[6 * j + 3 + row], 1e-6,
                                "trial " + trial + ", effector " + k + ", d(orientation " + row + ")/d(joint " + j
                                        + ")");
                    }
                }
            }
        }
    }

    @Test
    void changingOneJointUpdatesExactlyWhatAFullRecomputationGives() {
        Random random = new Random(7);
        for (int trial = 0; trial < 40; trial++) {
            KinematicTree tree = randomTree(random, 2 + random.nextInt(20), 1 + random.nextInt(5));
            for (int change = 0; change < 30; change++) {
                int j = random.nextInt(tree.size());
                tree.setValue(j, tree.value(j) + random.nextGaussian());
                tree.update();
                KinematicTree fresh = tree.copy();
                fresh.update();
                for (int k = 0; k < tree.effectorCount(); k++) {
                    for (int c = 0; c < 3; c++) {
                        assertEquals(fresh.effector(k, c), tree.effector(k, c), 0, "trial " + trial + ", change "
                                + change);
                    }
                }
                for (int joint = 0; joint < tree.size(); joint++) {
                    for (int c = 0; c < 3; c++) {
                        assertEquals(fresh.position(joint, c), tree.position(joint, c), 0, "joint " + joint);
                    }
                }
            }
        }
    }

    /**
     * Joints with random parents, origins (rotated or not), axes (coordinate or not) and types; effectors on random
     * joints.
     */
    static KinematicTree randomTree(Random random, int joints, int effectors) {
        KinematicTree tree = new KinematicTree();
        for (int j = 0; j < joints; j++) {
            int parent = j == 0 ? -1 : random.nextInt(j + 1) - 1;
            double[] axis = random.nextBoolean() ? coordinateAxis(random) : unit(random);
            byte type = random.nextInt(5) == 0 ? KinematicTree.PRISMATIC : KinematicTree.REVOLUTE;
            double[] rotation = random.nextBoolean() ? null : UrdfReader.rollPitchYaw(new double[] {
                random.nextDouble() * 3, random.nextDouble() * 3, random.nextDouble() * 3});
            tree.add(parent, type, rotation, random.nextDouble(), random.nextDouble() - 0.5, random.nextDouble() - 0.5,
                    axis[0], axis[1], axis[2], 0, -10, 10);
        }
        for (int k = 0; k < effectors; k++) {
            tree.addEffector(random.nextInt(joints), UrdfReader.rollPitchYaw(new double[] {random.nextDouble(), 0.3,
                    0}),
                    random.nextDouble(), 0.2, -0.1);
        }
        return tree;
    }

    private static double[] coordinateAxis(Random random) {
        double[] axis = new double[3];
        axis[random.nextInt(3)] = random.nextBoolean() ? 1 : -1;
        return axis;
    }

    private static double[] unit(Random random) {
        double x = random.nextGaussian();
        double y = random.nextGaussian();
        double z = random.nextGaussian();
        double length = Math.sqrt(x * x + y * y + z * z);
        return new double[] {x / length, y / length, z / length};
    }

    private static double[][] effectorAt(KinematicTree tree, double[] values, int joint, double offset, int k) {
        double[] moved = values.clone();
        moved[joint] += offset;
        tree.setValues(moved);
        tree.update();
        double[] rotation = new double[9];
        for (int r = 0; r < 9; r++) {
            rotation[r] = tree.effectorRotation(k, r / 3, r % 3);
        }
        return new double[][] {{tree.effector(k, 0), tree.effector(k, 1), tree.effector(k, 2)}, rotation};
    }

    private static double[] rotationAt(KinematicTree tree, double[] values, int k) {
        tree.setValues(values);
        tree.update();
        double[] rotation = new double[9];
        for (int r = 0; r < 9; r++) {
            rotation[r] = tree.effectorRotation(k, r / 3, r % 3);
        }
        return rotation;
    }

    private static double[] angularVelocity(double[] plus, double[] minus, double[] at) {
        double[] w = new double[9];
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                double sum = 0;
                for (int i = 0; i < 3; i++) {
                    sum += (plus[3 * r + i] - minus[3 * r + i]) / (2 * H) * at[3 * c + i];
                }
                w[3 * r + c] = sum;
            }
        }
        return new double[] {w[7], w[2], w[3]};
    }
}
