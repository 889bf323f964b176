package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The manual's main loop on random bone trees: goals on random effectors (reachable or not), set,
 * moved and cleared between frames. Every frame returns, keeps every angle within its limits, and
 * moves no end effector farther than the step clamp.
 */
class TreeMainLoopTest {
    @Test
    void framesOnRandomBoneTreesStayBoundedAndWithinLimits() {
        Random random = new Random(11);
        for (int trial = 0; trial < 60; trial++) {
            List<Bone> bones = new ArrayList<>();
            bones.add(new Bone(Point3Df.ORIGIN, 0.5 + random.nextDouble(), 0, axis(random)));
            int count = 2 + random.nextInt(10);
            for (int b = 1; b < count; b++) {
                Bone bone = new Bone(bones.get(random.nextInt(bones.size())), 0.2 + random.nextDouble(), 0,
                        axis(random));
                bone.setAngleConstraint(-90 - random.nextInt(90), 90 + random.nextInt(90));
                bones.add(bone);
            }
            JointSystem system = new JointSystem(bones.get(0));
            double clamp = system.getMaxStepFraction() * system.getMaxReach() * (1 + 1e-9);
            for (int phase = 0; phase < 4; phase++) {
                List<Bone> tips = system.getEndEffectors();
                for (Bone tip : tips) {
                    if (random.nextInt(3) > 0) {
                        float r = system.getMaxReach() * (random.nextInt(4) == 0 ? 2f : 0.6f);
                        system.setDesiredEndEffectorPos(tip, Point3Df.of(r * (float) random.nextGaussian(),
                                r * (float) random.nextGaussian(), r * (float) random.nextGaussian()));
                    } else {
                        system.clearDesiredEndEffector(tip);
                    }
                }
                if (system.getDesiredEndEffectorPos(tips.get(0)) == null) {
                    system.setDesiredEndEffectorPos(Point3Df.of(0.3f, 0.2f, 0.1f));
                }
                for (int frame = 0; frame < 150; frame++) {
                    Point3Df[] before = positions(tips);
                    system.moveToTarget();
                    Point3Df[] after = positions(tips);
                    for (int k = 0; k < tips.size(); k++) {
                        assertTrue(before[k].distance(after[k]) <= clamp + 1e-5,
                                "trial " + trial + ", frame " + frame + ": effector " + k + " jumped");
                    }
                    for (Bone bone : bones) {
                        float angle = bone.getJointAngle();
                        assertTrue(Float.isFinite(angle) && angle >= bone.getMinAngle() - 1e-3
                                && angle <= bone.getMaxAngle() + 1e-3, "trial " + trial + ": " + bone);
                    }
                }
            }
        }
    }

    private static Point3Df[] positions(List<Bone> tips) {
        Point3Df[] out = new Point3Df[tips.size()];
        for (int k = 0; k < out.length; k++) {
            out[k] = tips.get(k).getEndPos();
        }
        return out;
    }

    private static Vector3f axis(Random random) {
        return Vector3f.of((float) random.nextGaussian(), (float) random.nextGaussian(), (float) random.nextGaussian());
    }
}
