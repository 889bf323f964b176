package io.github.iksolver.engine.closedform;

import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.urdf.UrdfReader;
import io.github.iksolver.ik.Goal;
import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.testing.DhArms;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The closed forms, on arms written from their published DH tables (Universal Robots' UR3, UR5,
 * UR10 and UR5e; the Puma 560 and ABB's IRB 140 for the spherical wrist) and on the shipped UR5
 * (whose URDF places its frames otherwise): every solution reaches the pose by the tree's own
 * forward kinematics to rounding, the configuration that made the pose is among them, and arms
 * of no family are not taken for one.
 */
class ClosedFormTest {
    @TempDir
    Path folder;

    private KinematicTree arm(String name, double[][] table) throws Exception {
        return UrdfReader.read(DhArms.write(folder, name + ".urdf", table, 2 * Math.PI), "base", "tool0").chain();
    }

    /**
     * The pose's error at {@code values}, by the tree's forward kinematics: metres plus the rotations' difference
     * (its Frobenius norm, which an angle's arccosine would blur near zero).
     */
    private static double error(KinematicTree chain, double[] values, double[] rotation, double[] position) {
        chain.setValues(values);
        chain.update();
        double distance = 0;
        for (int c = 0; c < 3; c++) {
            double d = chain.effector(0, c) - position[c];
            distance += d * d;
        }
        double turn = 0;
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                double d = chain.effectorRotation(0, r, c) - rotation[3 * r + c];
                turn += d * d;
            }
        }
        return Math.sqrt(distance) + Math.sqrt(turn);
    }

    private static void assertSolvesItsOwnPoses(KinematicTree chain, long seed, Class<?> family) {
        ClosedForm arm = ClosedForm.fit(chain);
        assertTrue(family.isInstance(arm), "of the family");
        assertTrue(arm.isExact());
        Random random = new Random(seed);
        double[][] out = new double[8][6];
        double[] rotation = new double[9];
        double[] position = new double[3];
        for (int trial = 0; trial < 200; trial++) {
            double[] made = new double[6];
            for (int j = 0; j < 6; j++) {
                made[j] = Math.PI * (2 * random.nextDouble() - 1);
            }
            chain.setValues(made);
            chain.update();
            for (int r = 0; r < 3; r++) {
                position[r] = chain.effector(0, r);
                for (int c = 0; c < 3; c++) {
                    rotation[3 * r + c] = chain.effectorRotation(0, r, c);
                }
            }
            int count = arm.solve(rotation, position, out);
            assertTrue(count >= 1 && count <= 8, "trial " + trial + ": " + count);
            boolean madeFound = false;
            for (int s = 0; s < count; s++) {
                assertTrue(error(chain, out[s], rotation, position) < 1e-9, "trial " + trial + ", solution " + s);
                boolean same = true;
                for (int j = 0; j < 6; j++) {
                    same &= Math.abs(Math.IEEEremainder(out[s][j] - made[j], 2 * Math.PI)) < 1e-7;
                }
                madeFound |= same;
            }
            assertTrue(madeFound, "trial " + trial + ": the configuration that made the pose");
        }
    }

    @Test
    void thePublishedUrTablesSolveTheirOwnPoses() throws Exception {
        assertSolvesItsOwnPoses(arm("ur5", DhArms.UR5), 1, ThreeParallelArm.class);
        assertSolvesItsOwnPoses(arm("ur10", DhArms.UR10), 2, ThreeParallelArm.class);
        assertSolvesItsOwnPoses(arm("ur3", DhArms.UR3), 3, ThreeParallelArm.class);
        assertSolvesItsOwnPoses(arm("ur5e", DhArms.UR5E), 4, ThreeParallelArm.class);
    }

    @Test
    void sphericalWristArmsSolveTheirOwnPoses() throws Exception {
        assertSolvesItsOwnPoses(arm("puma", DhArms.PUMA560), 6, SphericalWristArm.class);
        assertSolvesItsOwnPoses(arm("irb140", DhArms.IRB140), 7, SphericalWristArm.class);
    }

    @Test
    void theShippedUr5WithItsOwnFramesIsOfTheFamilyToo() throws Exception {
        assertSolvesItsOwnPoses(UrdfReader.read(Robots.urdf("ur5"), "base_link", "ee_link").chain(), 5,
                ThreeParallelArm.class);
    }

    @Test
    void armsOfOtherFamiliesAreNotTakenForIt() throws Exception {
        double[][] tilted = {DhArms.UR5[0].clone(), DhArms.UR5[1].clone(), DhArms.UR5[2].clone()};
        tilted[2][1] = 1e-6;
        assertNull(ClosedForm.fit(arm("tilted", tilted)), "the elbow's axis a micro-radian off parallel");
        assertNull(ClosedForm.fit(UrdfReader.read(Robots.urdf("panda"), "panda_link0", "panda_link8")
                .chain()), "seven joints");
    }

    @Test
    void aSingularPoseIsStillReached() throws Exception {
        IkSolver solver = JointSystem.fromUrdf(DhArms.write(folder, "ur5.urdf", DhArms.UR5, 2 * Math.PI), "base",
                "tool0").newSolver();
        // The wrist straight (q5 = 0): the fourth and sixth axes line up, their angles a continuum; the closed form
        // gives a member of it, or the numerical engine answers where it gives none.
        double[] singular = {0.3, -1.1, 1.4, -0.6, 0, 0.8};
        double[] p = new double[3];
        double[] q = new double[4];
        solver.getEndEffectorPosition(singular, 0, p);
        solver.getEndEffectorOrientation(singular, 0, q);
        double[] out = new double[6];
        assertEquals(IkSolver.Status.SOLVED, solver.solve(new double[6], Goal.pose(p[0], p[1], p[2], q[0], q[1],
                q[2], q[3]), out));
    }

    @Test
    void solveAnswersWithTheSolutionNearestTheStart() throws Exception {
        IkSolver solver = JointSystem.fromUrdf(DhArms.write(folder, "ur10.urdf", DhArms.UR10, 2 * Math.PI), "base",
                "tool0").newSolver();
        Random random = new Random(8);
        for (int trial = 0; trial < 50; trial++) {
            double[] made = Robots.randomValues(random, solver);
            double[] p = new double[3];
            double[] q = new double[4];
            solver.getEndEffectorPosition(made, 0, p);
            solver.getEndEffectorOrientation(made, 0, q);
            Goal goal = Goal.pose(p[0], p[1], p[2], q[0], q[1], q[2], q[3]);
            double[] start = Robots.randomValues(random, solver);
            double[] out = new double[6];
            assertEquals(IkSolver.Status.SOLVED, solver.solve(start, goal, out));
            double nearest = Double.POSITIVE_INFINITY;
            for (double[] solution : solver.findSolutions(start, goal, 16)) {
                double d = 0;
                for (int j = 0; j < 6; j++) {
                    d += (solution[j] - start[j]) * (solution[j] - start[j]);
                }
                nearest = Math.min(nearest, Math.sqrt(d));
            }
            double d = 0;
            for (int j = 0; j < 6; j++) {
                d += (out[j] - start[j]) * (out[j] - start[j]);
            }
            assertEquals(nearest, Math.sqrt(d), 1e-9, "trial " + trial + ": the nearest, by brute force over the set");
        }
    }

    @Test
    void aJointWhoseLimitsAreNotCentredOnZeroGetsItsAnglesByWholeTurns() throws Exception {
        // As a Kinova's second joint turns from 0.8 to 5.5 rad: the closed form's angles lie in (-π, π].
        Path free = DhArms.write(folder, "puma-free.urdf", DhArms.PUMA560, 2 * Math.PI);
        Path shifted = folder.resolve("puma-shifted.urdf");
        java.nio.file.Files.writeString(shifted, java.nio.file.Files.readString(free).replaceFirst(
                "(<joint name=\"joint2\"[^>]*>(?:(?!</joint>).)*?)lower=\"[^\"]+\" upper=\"[^\"]+\"",
                "$1lower=\"0.8\" upper=\"5.5\""));
        IkSolver wide = JointSystem.fromUrdf(free, "base", "tool0").newSolver();
        IkSolver narrow = JointSystem.fromUrdf(shifted, "base", "tool0").newSolver();
        assertEquals(0.8, narrow.getMinValue(1), 0);
        Random random = new Random(19);
        for (int trial = 0; trial < 50; trial++) {
            double[] made = new double[6];
            for (int j = 0; j < 6; j++) {
                made[j] = Math.PI * (2 * random.nextDouble() - 1);
            }
            made[1] = 0.8 + 4.7 * random.nextDouble();
            Goal goal = Robots.poseAt(wide, made);
            int expected = 0;
            for (double[] solution : wide.findSolutions(new double[6], goal, 16)) {
                double turned = solution[1] - 2 * Math.PI * Math.floor((solution[1] - 0.8) / (2 * Math.PI));
                expected += turned <= 5.5 ? 1 : 0;
            }
            double[] near = made.clone();
            double[][] solutions = narrow.findSolutions(near, goal, 16);
            assertEquals(expected, solutions.length, "trial " + trial + ": the wide arm's solutions within the limit");
            for (double[] solution : solutions) {
                assertTrue(solution[1] >= 0.8 && solution[1] <= 5.5, "trial " + trial);
                assertTrue(narrow.getPositionError(solution, goal) < 1e-9);
            }
        }
    }
}
