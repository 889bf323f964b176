package io.github.iksolver.ik;

import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Trees as users will try them: random shapes, random mixes of position, orientation and pose
 * goals (some unreachable, some free), random weights and priorities, postures, starts anywhere.
 * Every answer must be finite and within the limits, and every call must return.
 */
class TreeFuzzTest {
    @Test
    void randomTreesAndGoalMixesAlwaysAnswerWithFiniteValuesWithinTheLimits() {
        Random random = new Random(2026);
        for (int trial = 0; trial < 1500; trial++) {
            KinematicTree tree = TreeJacobianTest.randomTree(random, 1 + random.nextInt(16), 1 + random.nextInt(5));
            List<String> joints = new ArrayList<>();
            for (int j = 0; j < tree.size(); j++) {
                joints.add("j" + j);
            }
            List<String> effectors = new ArrayList<>();
            for (int k = 0; k < tree.effectorCount(); k++) {
                effectors.add("e" + k);
            }
            IkSolver solver = new IkSolver(tree, 42, joints, effectors);
            solver.setMaxIterations(300);
            double[] start = new double[tree.size()];
            for (int j = 0; j < start.length; j++) {
                start[j] = random.nextGaussian() * 5;
            }
            if (random.nextInt(4) == 0) {
                double[] rest = new double[start.length];
                for (int j = 0; j < rest.length; j++) {
                    rest[j] = random.nextGaussian();
                }
                solver.setPosture(rest, 0.1 + 0.9 * random.nextDouble());
            }
            Goal[] goals = new Goal[tree.effectorCount()];
            goals[random.nextInt(goals.length)] = goal(random);
            for (int k = 0; k < goals.length; k++) {
                if (goals[k] == null && random.nextBoolean()) {
                    goals[k] = goal(random);
                }
            }
            double[] out = new double[start.length];
            solver.solve(start, goals, out);
            for (int j = 0; j < out.length; j++) {
                assertTrue(Double.isFinite(out[j]), "trial " + trial + ", joint " + j);
                assertTrue(out[j] >= solver.getMinValue(j) && out[j] <= solver.getMaxValue(j), "trial " + trial);
            }
            assertTrue(Double.isFinite(solver.getPositionError()) && Double.isFinite(solver.getOrientationError()));
        }
    }

    private static Goal goal(Random random) {
        // Near, far (out of reach) or on the origin; any orientation.
        double scale = random.nextInt(3) == 0 ? 50 : 2;
        Point3Df position = Point3Df.of(scale * random.nextGaussian(), scale * random.nextGaussian(),
                scale * random.nextGaussian());
        Quaternion orientation = new Quaternion((float) random.nextGaussian(), (float) random.nextGaussian(),
                (float) random.nextGaussian(), (float) random.nextGaussian());
        Goal goal = switch (random.nextInt(3)) {
            case 0 -> Goal.position(position);
            case 1 -> Goal.orientation(orientation);
            default -> Goal.pose(position, orientation);
        };
        if (random.nextBoolean()) {
            goal = goal.withWeight(0.01 + 10 * random.nextDouble());
        }
        if (random.nextBoolean()) {
            goal = goal.withPriority(random.nextInt(4));
        }
        return goal;
    }
}
