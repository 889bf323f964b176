package io.github.iksolver.testing;

import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.SolverMethod;
import io.github.iksolver.ik.StepStatus;
import io.github.iksolver.math.Point3Df;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/** The main loop run as a user runs it, for the tests of each solving method. */
public final class MainLoopRuns {
    /** The most frames a run takes before it is judged. */
    public static final int MAX_FRAMES = 5000;

    private MainLoopRuns() {
    }

    /**
     * From all zeros, frames of {@code moveToTarget()} by {@code method} until the loop rests; whether it reached
     * {@code target}.
     */
    public static boolean follows(JointSystem system, SolverMethod method, Point3Df target) {
        system.setMethod(method);
        system.setJointValues(new double[system.getNumJoints()]);
        system.setDesiredEndEffectorPos(target);
        run(system);
        return system.getError() <= system.getTolerance();
    }

    /**
     * On 60 random chains (seeded), each with a reachable target: whether {@code method} reached
     * every target that DLS reached, the trial where it did not, or -1 where it did (DLS reaches all).
     */
    public static int firstMissedBesideDampedLeastSquares(SolverMethod method, long seed) {
        Random random = new Random(seed);
        for (int trial = 0; trial < 60; trial++) {
            JointSystem chain = RandomChains.chain(random, 3 + random.nextInt(6));
            Point3Df target = RandomChains.reachableTarget(random, chain);
            if (!follows(chain, SolverMethod.DAMPED_LEAST_SQUARES, target) || !follows(chain, method, target)) {
                return trial;
            }
        }
        return -1;
    }

    /**
     * Frames until the loop says something other than MOVING, at most {@link #MAX_FRAMES}; returns what it said last.
     */
    public static StepStatus run(JointSystem system) {
        StepStatus status = StepStatus.MOVING;
        for (int frame = 0; frame < MAX_FRAMES && status == StepStatus.MOVING; frame++) {
            status = system.moveToTarget();
        }
        return status;
    }

    /**
     * Sets every end effector's goal to where it is in a random configuration within the limits
     * (seeded), then puts the system back at all zeros: goals that can all be met at once.
     */
    public static void reachableGoalsForEveryEffector(JointSystem system, long seed) {
        Random random = new Random(seed);
        double[] pose = system.getJointValues();
        for (int j = 0; j < pose.length; j++) {
            Bone bone = system.get(j);
            pose[j] = Math.toRadians(bone.getMinAngle() + random.nextDouble() * (bone.getMaxAngle()
                    - bone.getMinAngle()));
        }
        system.setJointValues(pose);
        List<Point3Df> tips = new ArrayList<>();
        for (Bone tip : system.getEndEffectors()) {
            tips.add(system.getEndEffectorPos(tip));
        }
        system.setJointValues(new double[pose.length]);
        for (int k = 0; k < tips.size(); k++) {
            system.setDesiredEndEffectorPos(system.getEndEffectors().get(k), tips.get(k));
        }
    }
}
