package io.github.iksolver.testing;

import io.github.iksolver.ik.BallJoint;
import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;

import java.util.Random;

/** Random 3D test chains with mixed axes, built through the public API. */
public final class RandomChains {
    private RandomChains() {
    }

    /** A random axis: one of ±X, ±Y, ±Z half the time, otherwise a random direction. */
    public static Vector3f axis(Random random) {
        if (random.nextBoolean()) {
            int which = random.nextInt(3);
            float sign = random.nextBoolean() ? 1 : -1;
            return new Vector3f(which == 0 ? sign : 0, which == 1 ? sign : 0, which == 2 ? sign : 0);
        }
        return new Vector3f((float) random.nextGaussian(), (float) random.nextGaussian(),
                (float) random.nextGaussian() + 1e-3f);
    }

    /** A chain of {@code bones} bones with lengths in [0.5, 1.5], mixed axes, limits ±180°, all angles 0. */
    public static JointSystem chain(Random random, int bones) {
        Bone root = new Bone(new Point3Df(0.1f, -0.2f, 0.3f), 0.5 + random.nextDouble(), 0, axis(random));
        root.setAngleConstraint(-180, 180);
        Bone last = root;
        for (int i = 1; i < bones; i++) {
            last = new Bone(last, 0.5 + random.nextDouble(), 0, axis(random));
            last.setAngleConstraint(-180, 180);
        }
        return new JointSystem(root);
    }

    /** A reachable target: the end effector at random angles within ±180°. The chain is returned to all zeros. */
    public static Point3Df reachableTarget(Random random, JointSystem system) {
        double[] angles = new double[system.getNumJoints()];
        for (int j = 0; j < angles.length; j++) {
            angles[j] = (random.nextDouble() * 2 - 1) * Math.PI;
        }
        system.setJointValues(angles);
        Point3Df target = system.getEndEffectorPos();
        system.setJointValues(new double[angles.length]);
        return target;
    }

    /** A point at {@code length} from the origin in a direction uniform on the sphere. */
    public static Point3Df direction(Random random, double length) {
        double x = random.nextGaussian();
        double y = random.nextGaussian();
        double z = random.nextGaussian();
        double scale = length / Math.sqrt(x * x + y * y + z * z);
        return new Point3Df((float) (x * scale), (float) (y * scale), (float) (z * scale));
    }

    /** A straight chain of {@code bones} unit bones, every joint the same ball. */
    public static JointSystem balls(int bones, BallJoint cone) {
        Bone root = new Bone(Point3Df.ORIGIN, 1, cone);
        Bone bone = root;
        for (int i = 1; i < bones; i++) {
            bone = new Bone(bone, 1, cone);
        }
        return new JointSystem(root);
    }
}
