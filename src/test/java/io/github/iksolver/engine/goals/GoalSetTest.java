package io.github.iksolver.engine.goals;

import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.urdf.UrdfReader;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;

/**
 * A goal set refilled with the same goals keeps its membership, so the rows' arrangement stands
 * from one solve to the next; new values still count as a change for the evaluation.
 */
class GoalSetTest {
    @Test
    void refillingTheSameGoalsKeepsTheArrangementAndOthersRearrangeIt() throws Exception {
        KinematicTree chain = UrdfReader.read(Robots.urdf("humanoid"), "pelvis", "left_hand", "right_hand").chain();
        EffectorGoal left = new EffectorGoal();
        left.effector = 0;
        EffectorGoal right = new EffectorGoal();
        right.effector = 1;
        GoalSet set = new GoalSet();
        GoalErrors errors = new GoalErrors();
        left.setPosition(0.3, 0.2, 0.1, 1e-5);
        right.setPosition(0.3, -0.2, 0.1, 1e-5);
        set.set(0, left);
        set.set(1, right);
        set.keepFirst(2);
        errors.evaluate(chain, set, 1);
        long arranged = errors.layout.arrangements;
        long membership = set.membershipRevision();
        long revision = set.revision();

        // The next solve: the same goals at new targets.
        left.setPosition(0.35, 0.2, 0.1, 1e-5);
        set.set(0, left);
        set.set(1, right);
        set.keepFirst(2);
        assertEquals(membership, set.membershipRevision(), "the same members");
        assertNotEquals(revision, set.revision(), "a new target is a change for the evaluation");
        double moved = errors.evaluate(chain, set, 1);
        assertEquals(arranged, errors.layout.arrangements, "the rows stand");
        GoalSet fresh = new GoalSet();
        fresh.add(left);
        fresh.add(right);
        assertEquals(new GoalErrors().evaluate(chain, fresh, 1), moved, 0, "the new target is the one measured");

        // One goal fewer, then another goal in its place: new members, rows arranged again.
        set.keepFirst(1);
        errors.evaluate(chain, set, 1);
        assertNotEquals(arranged, errors.layout.arrangements);
        long again = errors.layout.arrangements;
        set.set(0, right);
        errors.evaluate(chain, set, 1);
        assertNotEquals(again, errors.layout.arrangements);
        assertEquals(Math.hypot(0.3 - chain.effector(1, 0), Math.hypot(-0.2 - chain.effector(1, 1),
                0.1 - chain.effector(1, 2))), errors.positionError(), 1e-12, "the right hand's goal alone");
    }
}
