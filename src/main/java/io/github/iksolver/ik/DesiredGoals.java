package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;

import java.util.LinkedHashMap;
import java.util.Map;

/**
 * The desired positions and poses of a {@link JointSystem}'s end effectors, and the engine's
 * {@link TargetSet} made from them. The one-argument forms of the manual set the goal of the first
 * end effector (whichever bone that is when the system steps: bones added later move it); the
 * forms that name a bone set that bone's goal, and a goal named for the first effector's bone
 * replaces the one-argument goal (and the other way round). The set is rebuilt only when a goal
 * is added or removed or the tree changes, so that stepping toward unchanged goals allocates
 * nothing.
 */
final class DesiredGoals {
    /** One effector's goal, and its engine target, refilled when the goal or the tolerance changes. */
    static final class Desired {
        Point3Df position;
        Quaternion orientation;
        private double[] matrix;
        final Target target = new Target();
        private boolean stale = true;
        private double tolerance = Double.NaN;

        void set(Point3Df newPosition, Quaternion newOrientation) {
            position = newPosition;
            orientation = newOrientation;
            matrix = newOrientation == null ? null : newOrientation.toRotationMatrix();
            stale = true;
        }

        Target target(double currentTolerance) {
            if (stale || tolerance != currentTolerance) {
                target.setPosition(position.getX(), position.getY(), position.getZ(), currentTolerance);
                if (matrix != null) {
                    target.setOrientation(matrix, Goal.DEFAULT_ANGLE_TOLERANCE);
                }
                tolerance = currentTolerance;
                stale = false;
            }
            return target;
        }
    }

    /** The one-argument goal, for the first end effector; position null while unset. */
    private final Desired first = new Desired();
    private final Map<Bone, Desired> byBone = new LinkedHashMap<>();
    private final TargetSet set = new TargetSet();
    /** The goals in the set's order, so that refreshing them needs no iterator. */
    private Desired[] members = new Desired[1];
    private boolean membershipStale = true;
    private KinematicChain arrangedChain;
    private long arrangedStructure = -1;

    /** A new goal for an effector that had one only refills its target: the main loop's case, allocation-free. */
    void setFirst(Point3Df position, Quaternion orientation, Bone firstEffector) {
        boolean wasGoal = first.position != null;
        boolean replaced = byBone.remove(firstEffector) != null;
        first.set(position, orientation);
        membershipStale |= !wasGoal || replaced;
    }

    void set(Bone tip, Point3Df position, Quaternion orientation, Bone firstEffector) {
        if (tip == firstEffector && first.position != null) {
            first.position = null;
            membershipStale = true;
        }
        Desired desired = byBone.get(tip);
        if (desired == null) {
            desired = new Desired();
            byBone.put(tip, desired);
            membershipStale = true;
        }
        desired.set(position, orientation);
    }

    void clear(Bone tip, Bone firstEffector) {
        if (byBone.remove(tip) != null || tip == firstEffector && first.position != null) {
            if (tip == firstEffector) {
                first.position = null;
            }
            membershipStale = true;
        }
    }

    /** The goal of the first end effector: the one-argument goal, or the goal named for its bone; null for none. */
    Desired firstGoal(Bone firstEffector) {
        Desired named = byBone.get(firstEffector);
        return named != null ? named : first.position != null ? first : null;
    }

    /** The goal of {@code tip}; null for none. */
    Desired goal(Bone tip, Bone firstEffector) {
        Desired named = byBone.get(tip);
        return named != null ? named : tip == firstEffector && first.position != null ? first : null;
    }

    boolean isEmpty() {
        return first.position == null && byBone.isEmpty();
    }

    /**
     * The engine's goals at the current tolerance.
     *
     * @throws IllegalStateException if there is none, or a goal's bone no longer ends the tree
     */
    TargetSet targets(KinematicChain chain, double tolerance) {
        if (membershipStale || chain != arrangedChain || chain.structureRevision() != arrangedStructure) {
            arrange(chain);
        }
        for (int i = 0; i < set.count(); i++) {
            // Refills a target whose goal or tolerance changed; its revision tells the engine.
            members[i].target(tolerance);
        }
        return set;
    }

    /** Rebuilds the set: a goal was added or removed, or the tree changed (kept apart so that the per-frame path stays small). */
    private void arrange(KinematicChain chain) {
        if (isEmpty()) {
            throw new IllegalStateException("no desired end-effector position: call setDesiredEndEffectorPos first");
        }
        set.clear();
        if (members.length < byBone.size() + 1) {
            members = new Desired[byBone.size() + 1];
        }
        if (first.position != null) {
            first.target.effector = 0;
            members[set.count()] = first;
            set.add(first.target);
        }
        for (Map.Entry<Bone, Desired> entry : byBone.entrySet()) {
            int effector = entry.getKey().effectorIndex();
            if (effector < 0) {
                throw new IllegalStateException("bone '" + entry.getKey().getName()
                        + "' has a desired position but is no longer an end effector (a bone was attached to it)");
            }
            entry.getValue().target.effector = effector;
            members[set.count()] = entry.getValue();
            set.add(entry.getValue().target);
        }
        membershipStale = false;
        arrangedChain = chain;
        arrangedStructure = chain.structureRevision();
    }
}
