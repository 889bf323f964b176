package io.github.iksolver.engine.kinematics;

import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;

/**
 * A tree's copies share its model (what the tree is) and keep their own state (values, frames);
 * whichever changes its structure first copies the model for itself, so that a shared model
 * never changes under the other.
 */
class TreeModelTest {
    /** Three revolute joints about z, links of 1 along x, limits ±2 rad. */
    private static KinematicTree arm() {
        KinematicTree tree = new KinematicTree();
        for (int j = 0; j < 3; j++) {
            tree.add(KinematicTree.REVOLUTE, null, j == 0 ? 0 : 1, 0, 0, 0, 0, 1, 0, -2, 2);
        }
        tree.setTip(null, 1, 0, 0);
        return tree;
    }

    @Test
    void aCopySharesTheModelAndKeepsItsOwnValues() {
        KinematicTree tree = arm();
        KinematicTree copy = tree.copy();
        assertSame(tree.model, copy.model);
        copy.setValues(new double[] {0.5, 0.5, 0.5});
        tree.update();
        copy.update();
        assertEquals(3, tree.effector(0), 1e-12, "the original stays straight along x");
        assertEquals(0, tree.value(0));
        assertEquals(Math.cos(0.5) + Math.cos(1) + Math.cos(1.5), copy.effector(0), 1e-12);
    }

    @Test
    void aChangeToTheStructureCopiesTheModelFirst() {
        KinematicTree tree = arm();
        KinematicTree copy = tree.copy();
        TreeModel shared = tree.model;
        tree.setLimits(1, -0.5, 0.5);
        assertNotSame(shared, tree.model, "the tree changed its own copy of the model");
        assertSame(shared, copy.model, "the copy still reads the model it was given");
        assertEquals(-2, copy.minimum(1));
        assertEquals(-0.5, tree.minimum(1));
        copy.add(1, KinematicTree.REVOLUTE, null, 1, 0, 0, 0, 0, 1, 0, -1, 1);
        assertEquals(4, copy.size());
        assertEquals(3, tree.size(), "a joint added to the copy is the copy's alone");
        assertEquals(-2, shared.minimum[1], "the shared model never changed");
        assertEquals(3, shared.size);
    }

    @Test
    void aTreeWhoseCopyChangedKeepsTheSharedModelUnchanged() {
        KinematicTree tree = arm();
        KinematicTree copy = tree.copy();
        copy.setAxis(2, 0, 1, 0);
        tree.setValues(new double[] {0, 0, 1});
        tree.update();
        // The original still turns its last joint about z: the tip moves in the x-y plane.
        assertEquals(2 + Math.cos(1), tree.effector(0), 1e-12);
        assertEquals(Math.sin(1), tree.effector(1), 1e-12);
        assertEquals(0, tree.effector(2), 1e-12);
    }
}
