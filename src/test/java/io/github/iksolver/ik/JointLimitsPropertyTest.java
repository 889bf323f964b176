package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.testing.RandomChains;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.LongRange;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertTrue;

/** Joint limits hold after every step, whatever the chain, limits, method and targets. */
class JointLimitsPropertyTest {
    @Property(tries = 60, seed = "20191213")
    void limitsAreNeverViolated(@ForAll @LongRange(min = 0, max = 1_000_000) long seed,
                                @ForAll @IntRange(min = 1, max = 10) int bones) {
        Random random = new Random(seed);
        Bone root = new Bone(Point3Df.ORIGIN, random.nextDouble() * 2, 0, RandomChains.axis(random));
        Bone last = root;
        for (int i = 1; i < bones; i++) {
            last = new Bone(last, random.nextDouble() * 2, 0, RandomChains.axis(random));
        }
        JointSystem system = new JointSystem(root);
        double[] minimum = new double[bones];
        double[] maximum = new double[bones];
        for (int j = 0; j < bones; j++) {
            double a = random.nextDouble() * 360 - 180;
            double b = random.nextDouble() * 360 - 180;
            minimum[j] = Math.min(a, b);
            maximum[j] = random.nextInt(10) == 0 ? minimum[j] : Math.max(a, b);
            system.get(j).setAngleConstraint(minimum[j], maximum[j]);
            // Start outside the limits half the time: the first step must bring the joint back.
            system.get(j).setJointAngle(random.nextDouble() * 540 - 270);
        }
        SolverMethod[] methods = SolverMethod.values();
        for (int step = 0; step < 200; step++) {
            if (step % 40 == 0) {
                float reach = system.getMaxReach() * 1.3f + 0.1f;
                system.setDesiredEndEffectorPos(new Point3Df((float) (random.nextDouble() * 2 - 1) * reach,
                        (float) (random.nextDouble() * 2 - 1) * reach, (float) (random.nextDouble() * 2 - 1) * reach));
                system.setMethod(methods[random.nextInt(methods.length)]);
            }
            system.moveToTarget();
            double[] angles = system.getJointValues();
            for (int j = 0; j < bones; j++) {
                double degrees = Math.toDegrees(angles[j]);
                assertTrue(degrees >= minimum[j] - 1e-9 && degrees <= maximum[j] + 1e-9,
                        "joint " + j + " at " + degrees + "° outside [" + minimum[j] + ", " + maximum[j] + "]");
            }
        }
        system.setMethod(SolverMethod.DAMPED_LEAST_SQUARES);
        system.solve();
        double[] angles = system.getJointValues();
        for (int j = 0; j < bones; j++) {
            double degrees = Math.toDegrees(angles[j]);
            assertTrue(degrees >= minimum[j] - 1e-9 && degrees <= maximum[j] + 1e-9, "after solve, joint " + j);
        }
    }
}
