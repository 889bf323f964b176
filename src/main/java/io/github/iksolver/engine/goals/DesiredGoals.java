package io.github.iksolver.engine.goals;

import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.function.Function;
import java.util.function.ToIntFunction;

/**
 * The desired positions and poses of a tree's end effectors, keyed by whatever names them (a {@code JointSystem}'s
 * bones), and the engine's
 * {@link GoalSet} made from them. The one-argument forms of the manual set the goal of the first
 * end effector (whichever bone that is when the system steps: bones added later move it); the
 * forms that name a bone set that bone's goal, and a goal named for the first effector's bone
 * replaces the one-argument goal (and the other way round). The set is rebuilt only when a goal
 * is added or removed or the tree changes, so that stepping toward unchanged goals allocates
 * nothing.
 */
public final class DesiredGoals<K> {
    /** Where a keyed effector's goal goes: its effector index, -1 once it no longer is one. */
    private final ToIntFunction<K> effectorIndex;
    /** The key's name, for the error about a key that is no longer an effector. */
    private final Function<K, String> name;

    /**
     * @param effectorIndex a key's effector index (-1: no longer an effector)
     * @param name a key's name, for messages
     */
    public DesiredGoals(ToIntFunction<K> effectorIndex, Function<K, String> name) {
        this.effectorIndex = effectorIndex;
        this.name = name;
    }

    /** The priority of a held contact: the highest, so that no frame trades a contact for anything. */
    public static final int CONTACT_LEVEL = 0;
    /** The priority of the goal on the centre of mass: below the contacts, above the desired positions. */
    public static final int BODY_LEVEL = 1;
    /** The priority of every desired position and pose. */
    public static final int EFFECTOR_LEVEL = 2;

    /**
     * One effector's goal, and its engine target, refilled when the goal or the tolerance changes.
     * A held contact ({@link #held}) is at {@link #CONTACT_LEVEL}; every other goal at
     * {@link #EFFECTOR_LEVEL} (levels count densely, so without contacts or a goal on the centre
     * of mass that is the one level it always was).
     */
    public static final class Desired {
        public Point3Df position;
        public Quaternion orientation;
        /** Whether this is a contact held where it was: a pose at the highest priority. */
        public boolean held;
        private double[] matrix;
        public final EffectorGoal target = new EffectorGoal();
        private boolean stale = true;
        private double tolerance = Double.NaN;

        public void set(Point3Df newPosition, Quaternion newOrientation) {
            position = newPosition;
            orientation = newOrientation;
            matrix = newOrientation == null ? null : newOrientation.toRotationMatrix();
            held = false;
            stale = true;
        }

        /** Holds the effector at a pose given in double, {@code rowMajor} its rotation. */
        public void hold(double x, double y, double z, double[] rowMajor) {
            position = Point3Df.of(x, y, z);
            orientation = null;
            matrix = rowMajor;
            heldX = x;
            heldY = y;
            heldZ = z;
            held = true;
            stale = true;
        }

        private double heldX;
        private double heldY;
        private double heldZ;

        public EffectorGoal target(double currentTolerance) {
            if (stale || tolerance != currentTolerance) {
                int level = held ? CONTACT_LEVEL : EFFECTOR_LEVEL;
                if (held) {
                    target.setPosition(heldX, heldY, heldZ, currentTolerance, level);
                } else {
                    target.setPosition(position.getX(), position.getY(), position.getZ(), currentTolerance, level);
                }
                if (matrix != null) {
                    target.setOrientation(matrix, EffectorGoal.DEFAULT_ANGLE_TOLERANCE);
                }
                tolerance = currentTolerance;
                stale = false;
            }
            return target;
        }
    }

    /** The goal on the centre of mass, or null: set as a whole by the caller, added after the effectors'. */
    private EffectorGoal body;

    /** Sets (or, with null, removes) the goal on the centre of mass. */
    public void setBody(EffectorGoal goal) {
        membershipStale |= goal != body;
        body = goal;
    }

    /** The one-argument goal, for the first end effector; position null while unset. */
    private final Desired first = new Desired();
    private final Map<K, Desired> byKey = new LinkedHashMap<>();
    private final GoalSet set = new GoalSet();
    /** The goals in the set's order, so that refreshing them needs no iterator. */
    private Desired[] members = new Desired[1];
    private boolean membershipStale = true;
    private KinematicTree arrangedChain;
    private long arrangedStructure = -1;

    /** A new goal for an effector that had one only refills its target: the main loop's case, allocation-free. */
    public void setFirst(Point3Df position, Quaternion orientation, K firstEffector) {
        boolean wasGoal = first.position != null;
        boolean replaced = byKey.remove(firstEffector) != null;
        first.set(position, orientation);
        membershipStale |= !wasGoal || replaced;
    }

    public void set(K tip, Point3Df position, Quaternion orientation, K firstEffector) {
        if (tip == firstEffector && first.position != null) {
            first.position = null;
            membershipStale = true;
        }
        Desired desired = byKey.get(tip);
        if (desired == null) {
            desired = new Desired();
            byKey.put(tip, desired);
            membershipStale = true;
        }
        desired.set(position, orientation);
    }

    /** Holds {@code tip} at a pose, as a contact: {@link Desired#hold}. */
    public void hold(K tip, double x, double y, double z, double[] rowMajor, K firstEffector) {
        set(tip, Point3Df.of(x, y, z), null, firstEffector);
        byKey.get(tip).hold(x, y, z, rowMajor);
    }

    public void clear(K tip, K firstEffector) {
        if (byKey.remove(tip) != null || tip == firstEffector && first.position != null) {
            if (tip == firstEffector) {
                first.position = null;
            }
            membershipStale = true;
        }
    }

    /** The goal of the first end effector: the one-argument goal, or the goal named for its bone; null for none. */
    public Desired firstGoal(K firstEffector) {
        Desired named = byKey.get(firstEffector);
        return named != null ? named : first.position != null ? first : null;
    }

    /** The goal of {@code tip}; null for none. */
    public Desired goal(K tip, K firstEffector) {
        Desired named = byKey.get(tip);
        return named != null ? named : tip == firstEffector && first.position != null ? first : null;
    }

    boolean isEmpty() {
        return first.position == null && byKey.isEmpty() && body == null;
    }

    /**
     * The engine's goals at the current tolerance.
     *
     * @throws IllegalStateException if there is none, or a goal's bone no longer ends the tree
     */
    public GoalSet targets(KinematicTree chain, double tolerance) {
        if (membershipStale || chain != arrangedChain || chain.structureRevision() != arrangedStructure) {
            arrange(chain);
        }
        int effectors = body != null ? set.count() - 1 : set.count();
        for (int i = 0; i < effectors; i++) {
            // Refills a target whose goal or tolerance changed; its revision tells the engine.
            members[i].target(tolerance);
        }
        return set;
    }

    /**
     * Rebuilds the set: a goal was added or removed, or the tree changed (kept apart so that the per-frame path stays
     * small).
     */
    private void arrange(KinematicTree chain) {
        if (isEmpty()) {
            throw new IllegalStateException("no desired end-effector position: call setDesiredEndEffectorPos first");
        }
        set.clear();
        if (members.length < byKey.size() + 1) {
            members = new Desired[byKey.size() + 1];
        }
        if (first.position != null) {
            first.target.effector = 0;
            members[set.count()] = first;
            set.add(first.target);
        }
        for (Map.Entry<K, Desired> entry : byKey.entrySet()) {
            int effector = effectorIndex.applyAsInt(entry.getKey());
            if (effector < 0) {
                throw new IllegalStateException("bone '" + name.apply(entry.getKey())
                        + "' has a desired position but is no longer an end effector (a bone was attached to it)");
            }
            entry.getValue().target.effector = effector;
            members[set.count()] = entry.getValue();
            set.add(entry.getValue().target);
        }
        if (body != null) {
            // Last, after the members: targets() refreshes those alone.
            set.add(body);
        }
        membershipStale = false;
        arrangedChain = chain;
        arrangedStructure = chain.structureRevision();
    }
}
