package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Bones whose joint turns without limit, and limits that are set one at a time. */
class UnlimitedJointTest {
    @Test
    void anUnlimitedBoneTurnsAnyWayAndItsAngleStaysWithinOneTurn() {
        Bone root = new Bone(Point3Df.ORIGIN, 1, 0, Vector3f.UNIT_Z);
        assertFalse(root.isUnlimited(), "the manual's default is limited");
        assertEquals(0, root.getMinAngle());
        assertEquals(180, root.getMaxAngle());
        root.setUnlimited();
        assertTrue(root.isUnlimited());
        assertEquals(Float.NEGATIVE_INFINITY, root.getMinAngle());
        assertEquals(Float.POSITIVE_INFINITY, root.getMaxAngle());
        JointSystem system = new JointSystem(root);
        root.setJointAngle(3 * 360 + 100);
        // (cos 250°, sin 250°): below the x axis, out of [0, 180] but fine for an unlimited joint.
        system.setDesiredEndEffectorPos(Point3Df.of(Math.cos(Math.toRadians(250)), Math.sin(Math.toRadians(250)), 0));
        assertTrue(system.solve().converged());
        assertEquals(-110, root.getJointAngle(), 1e-3, "wrapped into (-180, 180]");

        root.setAngleConstraint(-30, 30);
        assertFalse(root.isUnlimited(), "a constraint limits it again");
        system.moveToTarget();
        assertEquals(-30, root.getJointAngle(), 1e-4, "and the next step respects it");
    }

    @Test
    void settingOneLimitNeverTouchesTheOther() {
        Bone bone = new Bone(Point3Df.ORIGIN, 1, 0, Vector3f.UNIT_Y);
        bone.setAngleConstraint(-90, 37.123456789);
        double upper = bone.chain().maximum(0);
        bone.setMinAngle(-45);
        assertEquals(upper, bone.chain().maximum(0), 0, "the maximum, to the bit");
        assertEquals(Math.toRadians(-45), bone.chain().minimum(0), 0);
        double lower = bone.chain().minimum(0);
        bone.setMaxAngle(10);
        assertEquals(lower, bone.chain().minimum(0), 0, "the minimum, to the bit");
        assertThrows(IllegalArgumentException.class, () -> bone.setMinAngle(11), "min above max");
        assertThrows(IllegalArgumentException.class, () -> bone.setMaxAngle(-46), "max below min");
        assertEquals(lower, bone.chain().minimum(0), 0, "a refused call changes nothing");
        bone.setUnlimited();
        assertThrows(IllegalStateException.class, () -> bone.setMinAngle(0), "no single limit to move");
    }
}
