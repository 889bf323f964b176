package io.github.iksolver.testing;

import io.github.iksolver.ik.Goal;
import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.ik.JointSystem;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/**
 * One reachable full pose per shipped robot (for a tree, one per end effector, all at once), solved
 * from zeros: run as a main in a fresh JVM, it
 * prints the answers of the very first solves (cold, interpreted); called in a warm JVM, it gives
 * the same solves made warm, for the comparison.
 */
public final class FirstSolve {
    private FirstSolve() {
    }

    /** Each robot's answer: its status, then every value's bits in hexadecimal, one robot a line. */
    public static List<String> answers() {
        List<String> lines = new ArrayList<>();
        for (JointSystem robot : new JointSystem[] {Robots.ur5(), Robots.panda(), Robots.iiwa14(), Robots.hand(),
            Robots.twoArms(), Robots.humanoid()}) {
            IkSolver solver = robot.newSolver();
            double[] values = Robots.randomValues(new Random(2026), solver);
            Goal[] goals = new Goal[solver.getNumEffectors()];
            for (int k = 0; k < goals.length; k++) {
                goals[k] = Goal.pose(solver.getEndEffectorPos(values, k), solver.getEndEffectorOrientation(values, k));
            }
            double[] out = new double[values.length];
            StringBuilder line = new StringBuilder(solver.solve(Robots.zerosWithinLimits(solver), goals, out).name());
            for (double value : out) {
                line.append(' ').append(Long.toHexString(Double.doubleToRawLongBits(value)));
            }
            lines.add(line.toString());
        }
        return lines;
    }

    public static void main(String[] args) {
        answers().forEach(System.out::println);
    }
}
