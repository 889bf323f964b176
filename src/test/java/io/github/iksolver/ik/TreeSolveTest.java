package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Trees whose goals come from forward kinematics of a random pose: all reachable together, so all must be met. */
class TreeSolveTest {
    @Test
    void theShippedTreesMeetEveryGoalMadeByForwardKinematics() {
        check(Robots.hand(), false, 40);
        check(Robots.twoArms(), true, 40);
        check(Robots.humanoid(), true, 40);
    }

    private static void check(JointSystem robot, boolean pose, int targets) {
        IkSolver solver = Robots.workBounded(robot.newSolver());
        int effectors = solver.getNumEffectors();
        Random random = new Random(42);
        double[] start = Robots.zerosWithinLimits(solver);
        double[] out = new double[start.length];
        for (int t = 0; t < targets; t++) {
            double[] values = Robots.randomValues(random, solver);
            Goal[] goals = new Goal[effectors];
            for (int k = 0; k < effectors; k++) {
                Point3Df position = solver.getEndEffectorPos(values, k);
                goals[k] = pose ? Goal.pose(position, solver.getEndEffectorOrientation(values, k))
                        : Goal.position(position);
            }
            assertEquals(IkSolver.Status.SOLVED, solver.solve(start, goals, out), robot.getEndEffectors() + " target "
                    + t);
            assertTrue(Robots.withinLimits(solver, out));
            for (int k = 0; k < effectors; k++) {
                assertTrue(solver.isReached(k));
                // Independently: forward kinematics of the answer, through the manual's API.
                robot.setJointValues(out);
                Bone tip = robot.getEndEffectors().get(k);
                assertEquals(tip, robot.getEndEffector(solver.getEffectorNames().get(k)));
                double distance = solver.getEndEffectorPos(out, k).distance(goals[k].getPosition());
                assertTrue(distance < 1e-4, "effector " + k + " is " + distance + " from its goal");
                if (pose) {
                    double angle = Robots.angleBetween(goals[k].getOrientation(), solver.getEndEffectorOrientation(out,
                            k));
                    assertTrue(angle < 1e-3, "effector " + k + " is " + angle + " rad off");
                }
            }
        }
    }

    @Test
    void aChainWithAFreeCopyBesideItGivesTheChainsAnswersToTheBit() {
        // A UR5 and, from the same base, a second UR5 whose effector has no goal: the first copy
        // must move exactly as the chain alone does (the second's joints come after it).
        JointSystem chain = Robots.ur5();
        JointSystem pair = twoUr5s();
        IkSolver single = Robots.workBounded(chain.newSolver());
        // The numerical engine on both: the chain alone would otherwise be answered by its closed form.
        single.setClosedForm(false);
        IkSolver tree = Robots.workBounded(pair.newSolver());
        assertEquals(12, tree.getNumJoints());
        Random random = new Random(42);
        double[] start = Robots.zerosWithinLimits(single);
        double[] treeStart = new double[12];
        System.arraycopy(start, 0, treeStart, 0, 6);
        System.arraycopy(start, 0, treeStart, 6, 6);
        double[] out = new double[6];
        double[] treeOut = new double[12];
        for (int t = 0; t < 200; t++) {
            double[] values = Robots.randomValues(random, single);
            Goal goal = Goal.pose(single.getEndEffectorPos(values), single.getEndEffectorOrientation(values));
            IkSolver.Status status = single.solve(start, goal, out);
            assertEquals(status, tree.solve(treeStart, new Goal[] {goal, null}, treeOut));
            double[] firstCopy = java.util.Arrays.copyOf(treeOut, 6);
            assertArrayEquals(out, firstCopy, "target " + t);
            // Both copies given the goal: each reaches it.
            assertEquals(IkSolver.Status.SOLVED, tree.solve(treeStart, new Goal[] {goal, goal}, treeOut));
        }
    }

    /** Two UR5 arms on one base: the shipped UR5's joints twice, written as one URDF. */
    static JointSystem twoUr5s() {
        try {
            String text = java.nio.file.Files.readString(Robots.urdf("ur5"));
            String body = text.substring(text.indexOf("<link"), text.lastIndexOf("</robot>"));
            String copy = body.replaceAll("name=\"(?!base_link\")([^\"]+)\"", "name=\"$1_copy\"")
                    .replaceAll("link=\"(?!base_link\")([^\"]+)\"", "link=\"$1_copy\"");
            java.nio.file.Path folder = java.nio.file.Files.createTempDirectory("two-ur5");
            java.nio.file.Path file = folder.resolve("two_ur5.urdf");
            java.nio.file.Files.writeString(file, "<?xml version=\"1.0\"?>\n<robot name=\"two\">\n" + body
                    + copy.replace("<link name=\"base_link\"/>", "") + "</robot>\n");
            return JointSystem.fromUrdf(file, "base_link", "ee_link", "ee_link_copy");
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    @Test
    void theManualsApiMovesSeveralEffectorsTogether() {
        JointSystem hand = Robots.hand();
        IkSolver solver = hand.newSolver();
        double[] values = Robots.randomValues(new Random(3), solver);
        for (Bone tip : hand.getEndEffectors()) {
            int k = hand.getEndEffectors().indexOf(tip);
            hand.setDesiredEndEffectorPos(tip, solver.getEndEffectorPos(values, k));
        }
        SolveResult result = hand.solve();
        assertTrue(result.converged(), result.toString());
        for (Bone tip : hand.getEndEffectors()) {
            assertTrue(hand.getError(tip) <= hand.getTolerance(), tip + " error " + hand.getError(tip));
        }
        // moveToTarget from the zero pose: bounded frames that reach every goal together.
        hand.setJointValues(Robots.zerosWithinLimits(solver));
        StepStatus status = StepStatus.MOVING;
        for (int frame = 0; frame < 2000 && status != StepStatus.REACHED; frame++) {
            status = hand.moveToTarget();
        }
        assertEquals(StepStatus.REACHED, status);
        for (Bone tip : hand.getEndEffectors()) {
            assertTrue(hand.getError(tip) <= hand.getTolerance(), tip + " after the main loop: " + hand.getError(tip));
        }
    }
}
