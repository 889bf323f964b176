package io.github.iksolver.testing;

import io.github.iksolver.ik.Goal;
import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.ik.JointSystem;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/**
 * One reachable full pose per shipped robot, solved from zeros: run as a main in a fresh JVM, it
 * prints the answers of the very first solves (cold, interpreted); called in a warm JVM, it gives
 * the same solves made warm, for the comparison.
 */
public final class FirstSolve {
    private FirstSolve() {
    }

    /** Each robot's answer: its status, then every value's bits in hexadecimal, one robot a line. */
    public static List<String> answers() {
        List<String> lines = new ArrayList<>();
        for (JointSystem robot : new JointSystem[] {Robots.ur5(), Robots.panda(), Robots.iiwa14()}) {
            IkSolver solver = robot.newSolver();
            double[] values = Robots.randomValues(new Random(2026), solver);
            Goal goal = Goal.pose(solver.getEndEffectorPos(values), solver.getEndEffectorOrientation(values));
            double[] out = new double[values.length];
            StringBuilder line = new StringBuilder(solver.solve(Robots.zerosWithinLimits(solver), goal, out).name());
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
