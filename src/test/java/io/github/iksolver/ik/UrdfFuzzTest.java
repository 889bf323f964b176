package io.github.iksolver.ik;

import io.github.iksolver.testing.Robots;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.statistics.Statistics;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Mutated URDF text, as a fuzzer makes it: reading either refuses it with a {@link UrdfException}
 * (or an {@link IllegalArgumentException} for links that are not there) or gives a chain within
 * {@link JointSystem#MAX_REACH} whose solves answer with finite values; never another exception.
 */
class UrdfFuzzTest {
    private static final byte[] ALPHABET = " \n<>/=\"'&;!-?#.e0123456789xyzrpjointlinkaxisoriginlimit"
            .getBytes(StandardCharsets.US_ASCII);

    @Property(tries = 2000, seed = "20261214")
    void mutatedRobotsAreRefusedOrSolvable(@ForAll long mutation, @ForAll @IntRange(min = 1, max = 8) int edits)
            throws IOException {
        Path file = mutated("ur5", mutation, edits);
        try {
            JointSystem robot;
            try {
                robot = JointSystem.fromUrdf(file, "base_link", "ee_link");
            } catch (UrdfException | IllegalArgumentException refused) {
                assertTrue(refused.getMessage() != null && !refused.getMessage().isEmpty());
                countAccepted(false);
                return;
            }
            countAccepted(true);
            assertTrue(robot.getMaxReach() <= JointSystem.MAX_REACH);
            IkSolver solver = robot.newSolver();
            solver.setMaxIterations(200);
            double[] out = new double[solver.getNumJoints()];
            solver.solve(new double[out.length], Goal.position(robot.getEndEffectorPos()), out);
            assertFinite(solver, out);
        } finally {
            Files.delete(file);
        }
    }

    /**
     * The same for trees: the shipped humanoid mutated, read whole (every leaf an effector), solved for all effectors
     * at once.
     */
    @Property(tries = 1000, seed = "20261215")
    void mutatedTreesAreRefusedOrSolvable(@ForAll long mutation, @ForAll @IntRange(min = 1, max = 8) int edits)
            throws IOException {
        Path file = mutated("humanoid", mutation, edits);
        try {
            JointSystem robot;
            try {
                robot = JointSystem.fromUrdf(file);
            } catch (UrdfException | IllegalArgumentException refused) {
                assertTrue(refused.getMessage() != null && !refused.getMessage().isEmpty());
                countAccepted(false);
                return;
            }
            countAccepted(true);
            assertTrue(robot.getMaxReach() <= JointSystem.MAX_REACH);
            IkSolver solver = robot.newSolver();
            solver.setMaxIterations(200);
            double[] start = new double[solver.getNumJoints()];
            Goal[] goals = new Goal[solver.getNumEffectors()];
            for (int k = 0; k < goals.length; k++) {
                goals[k] = Goal.pose(solver.getEndEffectorPos(start, k), solver.getEndEffectorOrientation(start, k));
            }
            double[] out = new double[start.length];
            solver.solve(start, goals, out);
            assertFinite(solver, out);
        } finally {
            Files.delete(file);
        }
    }

    /**
     * The same on a floating base: a mutant reads floating exactly when it reads fixed (six more
     * values, the same tips), and a solve that moves every tip 5 cm answers with finite values.
     */
    @Property(tries = 500, seed = "20261218")
    void mutatedTreesOnAFloatingBaseReadAsTheFixedOnesAndSolve(@ForAll long mutation,
            @ForAll @IntRange(min = 1, max = 8) int edits) throws IOException {
        Path file = mutated("humanoid", mutation, edits);
        try {
            JointSystem fixed;
            try {
                fixed = JointSystem.fromUrdf(file);
            } catch (UrdfException | IllegalArgumentException refused) {
                assertThrows(refused.getClass(), () -> JointSystem.fromUrdf(file, RobotBase.FLOATING));
                countAccepted(false);
                return;
            }
            countAccepted(true);
            JointSystem robot = JointSystem.fromUrdf(file, RobotBase.FLOATING);
            assertEquals(fixed.getNumJoints() + 6, robot.getNumJoints());
            assertEquals(fixed.getEndEffectorNames(), robot.getEndEffectorNames());
            IkSolver solver = robot.newSolver();
            solver.setMaxIterations(200);
            double[] start = new double[solver.getNumJoints()];
            Goal[] goals = new Goal[solver.getNumEffectors()];
            double[] p = new double[3];
            for (int k = 0; k < goals.length; k++) {
                solver.getEndEffectorPosition(start, k, p);
                goals[k] = Goal.position(p[0] + 0.05, p[1], p[2] - 0.05);
            }
            double[] out = new double[start.length];
            solver.solve(start, goals, out);
            assertFinite(solver, out);
        } finally {
            Files.delete(file);
        }
    }

    /** Every value a solve answered, and its error, finite. */
    private static void assertFinite(IkSolver solver, double[] out) {
        for (double value : out) {
            assertTrue(Double.isFinite(value));
        }
        assertTrue(Double.isFinite(solver.getPositionError()));
    }

    /**
     * A shipped robot's file with {@code edits} bytes changed at random (seeded by {@code mutation}), in a temporary
     * file.
     */
    private static Path mutated(String robot, long mutation, int edits) throws IOException {
        byte[] bytes = Files.readAllBytes(Robots.urdf(robot));
        Random random = new Random(mutation);
        for (int e = 0; e < edits; e++) {
            int at = random.nextInt(bytes.length);
            bytes[at] = random.nextInt(5) == 0 ? (byte) random.nextInt(256) : ALPHABET[random.nextInt(ALPHABET.length)];
        }
        Path file = Files.createTempFile("fuzz", ".urdf");
        Files.write(file, bytes);
        return file;
    }

    /**
     * Counts a mutant as read or refused, and requires enough of them read: a property that passed
     * because every mutant was refused would test nothing of the solving.
     */
    private static void countAccepted(boolean accepted) {
        Statistics.collect(accepted ? "read" : "refused");
        Statistics.coverage(coverage -> coverage.check("read").percentage(p -> p >= LEAST_READ_PERCENT));
    }

    /** At least this share of the mutants must read: the seeds read 5 to 9% (jqwik prints the share). */
    private static final double LEAST_READ_PERCENT = 3;
}
