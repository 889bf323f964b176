package io.github.iksolver.engine.goals;

import io.github.iksolver.engine.kinematics.KinematicTree;

/**
 * Where each goal of a {@link GoalSet} sits in a step's rows: goals grouped by independent
 * component (goals whose effectors share no joint), then ordered by their effector's joint (so
 * that in a depth-first tree the goals below any joint have neighbouring rows); each goal's first
 * row, its priority level counted densely from 0, each joint's range of rows and component, each
 * effector's component, and per goal what the last evaluation found. Rearranged only when the
 * goals' kinds or the tree change; allocation-free once grown.
 */
public final class GoalLayout {
    public int count;
    public int rows;
    public int levels;
    public int[] rowStart = new int[1];
    public int[] level = new int[1];
    double[] positionError = new double[1];
    double[] orientationError = new double[1];
    private int[] order = new int[1];
    private GoalSet goals;
    private GoalSet sortedGoals;
    private long sortedMembership = -1;
    private KinematicTree sortedChain;
    private long sortedStructure = -1;
    private final int[] denseLevel = new int[EffectorGoal.MAX_PRIORITY + 1];
    /**
     * Goals whose effectors share no joint are independent: their block of the Gram matrix is
     * apart from the others', so each is solved alone (a humanoid's legs and arms). Goals come
     * ordered by component, so component {@code c} has the rows {@code [componentRow[c],
     * componentRow[c + 1])}.
     */
    public int components;
    public int[] componentRow = new int[2];
    /** The component of the goal in place {@code k}. */
    public int[] componentOf = new int[1];
    private int[] component = new int[1];
    private int[] owner = new int[0];

    /** The goals in their order, refilled at each arrangement: {@link #target} is one load. */
    private EffectorGoal[] ordered = new EffectorGoal[1];

    /** The goal in place {@code k}. */
    public EffectorGoal target(int k) {
        return ordered[k];
    }

    private long arrangedRevision;
    /** Whether every goal is taken as one level, whatever its priority (see {@link GoalErrors#mergeLevels}). */
    boolean merged;
    private boolean arrangedMerged;
    /** Counts the arrangements of rows: while it stands, so do the rows each goal holds and their joints' ranges. */
    public long arrangements;
    /** {@link GoalSet#shape()} at the last arrangement: while it stands, rows and levels do. */
    private long arrangedShape;

    /**
     * Orders the goals, assigns rows and dense levels; nothing to do when neither the goals
     * ({@code revision}, {@link GoalSet#revision()}) nor the tree's structure changed, as between
     * the steps of one solve.
     */
    void arrange(KinematicTree chain, GoalSet set, long revision) {
        if (set == goals && chain == sortedChain && chain.structureRevision() == sortedStructure
                && merged == arrangedMerged && (revision == arrangedRevision || set.shape() == arrangedShape)) {
            // Only where the goals are changed (a main loop's new target): rows and levels stand.
            arrangedRevision = revision;
            return;
        }
        rearrange(chain, set, revision);
    }

    /** The work of {@link #arrange}, apart so that the check above stays small enough to inline. */
    private void rearrange(KinematicTree chain, GoalSet set, long revision) {
        // Only the levels change where the goals' shapes and the tree stand (a solve taking its
        // levels merged, then apart): the rows, components and the joints' row ranges stay.
        long shape = set.shape();
        boolean rowsStand = set == goals && shape == arrangedShape && chain == rangedChain
                && chain.structureRevision() == rangedStructure;
        arrangedRevision = revision;
        arrangedShape = shape;
        arrangedMerged = merged;
        goals = set;
        count = set.count();
        if (order.length < count) {
            int capacity = Math.max(2 * order.length, count);
            order = new int[capacity];
            rowStart = new int[capacity];
            level = new int[capacity];
            positionError = new double[capacity];
            orientationError = new double[capacity];
            component = new int[capacity];
            componentRow = new int[capacity + 1];
            componentOf = new int[capacity];
            ordered = new EffectorGoal[capacity];
            sortedGoals = null;
        }
        if (set != sortedGoals || set.membershipRevision() != sortedMembership || chain != sortedChain
                || chain.structureRevision() != sortedStructure) {
            sort(chain, set);
            sortedGoals = set;
            sortedMembership = set.membershipRevision();
            sortedChain = chain;
            sortedStructure = chain.structureRevision();
        }
        for (int k = 0; k < count; k++) {
            ordered[k] = set.get(order[k]);
        }
        java.util.Arrays.fill(denseLevel, -1);
        for (int k = 0; k < count; k++) {
            denseLevel[merged ? 0 : set.get(order[k]).priority] = 0;
        }
        levels = 0;
        for (int p = 0; p < denseLevel.length; p++) {
            if (denseLevel[p] == 0) {
                denseLevel[p] = levels++;
            }
        }
        rows = 0;
        components = 0;
        for (int k = 0; k < count; k++) {
            EffectorGoal goal = set.get(order[k]);
            if (k == 0 || component[order[k]] != component[order[k - 1]]) {
                componentRow[components++] = rows;
            }
            componentOf[k] = components - 1;
            rowStart[k] = rows;
            rows += goal.rows();
            level[k] = denseLevel[merged ? 0 : goal.priority];
        }
        componentRow[components] = rows;
        if (!rowsStand) {
            rowRanges(chain);
            arrangements++;
            rangedChain = chain;
            rangedStructure = chain.structureRevision();
        }
    }

    /** The tree and its structure the joints' row ranges were last worked out for. */
    private KinematicTree rangedChain;
    private long rangedStructure;

    /**
     * Per joint: the rows of the goals whose effectors it moves (see {@link StepEquations#rowFrom}), and their
     * component,
     * -1 for none.
     */
    public int[] rowFrom = new int[0];
    public int[] rowTo = new int[0];
    /**
     * The same ranges without a balance goal's rows, for a step where it is inactive (the centre of
     * mass inside its polygon: its rows are zero), so that the step's equations keep the structure
     * of the other goals (a tree's branches solved apart) instead of one dense block.
     */
    public int[] rowFromApart = new int[0];
    public int[] rowToApart = new int[0];
    /** The place of the balance goal (a goal on the centre of mass with a support polygon), -1 for none. */
    public int balancePlace = -1;
    public int[] jointComponent = new int[0];
    /** Per end effector: the component whose joints can move it (goal or not), -1 if none can. */
    public int[] effectorComponent = new int[0];

    /**
     * Finds the independent components (goals joined when their effectors share a joint), then
     * insertion-sorts by component and effector joint: stable, and run only when the goals change.
     */
    private void sort(KinematicTree chain, GoalSet set) {
        int n = chain.size();
        if (owner.length < n) {
            owner = new int[n];
        }
        java.util.Arrays.fill(owner, 0, n, -1);
        for (int k = 0; k < count; k++) {
            component[k] = k;
        }
        for (int k = 0; k < count; k++) {
            if (set.get(k).centerOfMass) {
                // Every joint moves the centre of mass: it joins every goal into one component.
                for (int j = 0; j < n; j++) {
                    claim(k, j);
                }
                continue;
            }
            for (int j = chain.effectorJoint(set.get(k).effector); j >= 0; j = chain.parent(j)) {
                if (owner[j] >= 0) {
                    // Shared from here up: the rest of the path already joins owner[j]'s component.
                    union(k, owner[j]);
                    break;
                }
                owner[j] = k;
                // A follower's leader moves this effector too, wherever the leader sits.
                int leader = chain.leaderOf(j);
                if (leader >= 0) {
                    claim(k, leader);
                }
            }
        }
        for (int k = 0; k < count; k++) {
            component[k] = find(k);
        }
        for (int k = 0; k < count; k++) {
            int joint = sortJoint(chain, set.get(k));
            int at = k;
            while (at > 0 && after(chain, set, order[at - 1], component[k], joint)) {
                order[at] = order[at - 1];
                at--;
            }
            order[at] = k;
        }
    }

    private boolean after(KinematicTree chain, GoalSet set, int goal, int otherComponent, int otherJoint) {
        return component[goal] != otherComponent ? component[goal] > otherComponent
                : sortJoint(chain, set.get(goal)) > otherJoint;
    }

    /** The joint a goal is sorted by: its effector's, or past the last joint for the centre of mass (its rows last). */
    /** Goal {@code k} moves with joint {@code j}: the joint's first goal owns it, later ones join its component. */
    private void claim(int k, int j) {
        if (owner[j] >= 0) {
            union(k, owner[j]);
        } else {
            owner[j] = k;
        }
    }

    private static int sortJoint(KinematicTree chain, EffectorGoal goal) {
        return goal.centerOfMass ? chain.size() : chain.effectorJoint(goal.effector);
    }

    /**
     * The first of the joints that move a goal, walked with {@link #up}: its effector's joint, then
     * each parent to the base; for a goal on the centre of mass, every joint, the last first. -1 for none.
     */
    public static int pathStart(KinematicTree chain, EffectorGoal goal) {
        return goal.centerOfMass ? chain.size() - 1 : chain.effectorJoint(goal.effector);
    }

    /** The joint after {@code joint} on the walk of {@link #pathStart}; -1 past the base. */
    public static int up(KinematicTree chain, EffectorGoal goal, int joint) {
        return goal.centerOfMass ? joint - 1 : chain.parent(joint);
    }

    private int find(int k) {
        while (component[k] != k) {
            component[k] = component[component[k]];
            k = component[k];
        }
        return k;
    }

    private void union(int a, int b) {
        int ra = find(a);
        int rb = find(b);
        if (ra != rb) {
            component[Math.max(ra, rb)] = Math.min(ra, rb);
        }
    }

    /** Each joint's range of rows over the goals but the one in place {@code left} (-1: every goal); empty: 0, 0. */
    private void ranges(KinematicTree chain, int[] from, int[] to, int left) {
        int n = chain.size();
        for (int j = 0; j < n; j++) {
            from[j] = rows;
            to[j] = 0;
        }
        for (int k = 0; k < count; k++) {
            if (k == left) {
                continue;
            }
            int first = rowStart[k];
            int end = first + target(k).rows();
            for (int j = pathStart(chain, target(k)); j >= 0; j = up(chain, target(k), j)) {
                widen(from, to, j, first, end);
                int leader = chain.leaderOf(j);
                if (leader >= 0) {
                    widen(from, to, leader, first, end);
                }
            }
        }
        if (left >= 0) {
            for (int j = 0; j < n; j++) {
                if (from[j] > to[j]) {
                    from[j] = 0;
                    to[j] = 0;
                }
            }
        }
    }

    /** Joint {@code j}'s rows take in the rows {@code [first, end)}. */
    private static void widen(int[] from, int[] to, int j, int first, int end) {
        from[j] = Math.min(from[j], first);
        to[j] = Math.max(to[j], end);
    }

    /**
     * For each joint, the range of rows of the goals whose effectors it moves (outside it the joint's column is zero),
     * and its component.
     */
    private void rowRanges(KinematicTree chain) {
        int n = chain.size();
        if (rowFrom.length < n) {
            rowFrom = new int[n];
            rowTo = new int[n];
            rowFromApart = new int[n];
            rowToApart = new int[n];
            jointComponent = new int[n];
        }
        balancePlace = -1;
        for (int k = 0; k < count; k++) {
            if (target(k).support != null) {
                balancePlace = k;
            }
        }
        ranges(chain, rowFrom, rowTo, -1);
        if (balancePlace >= 0) {
            ranges(chain, rowFromApart, rowToApart, balancePlace);
        }
        int[] from = rowFrom;
        int[] to = rowTo;
        for (int j = 0; j < n; j++) {
            jointComponent[j] = -1;
            if (from[j] > to[j]) {
                from[j] = 0;
                to[j] = 0;
                continue;
            }
            for (int c = 0; c < components; c++) {
                if (from[j] < componentRow[c + 1]) {
                    jointComponent[j] = c;
                    break;
                }
            }
        }
        // Every joint on one path that moves a goal is in one component (an ancestor of a goal's
        // joint moves that goal too), so the first such joint above an effector names its component.
        int effectors = chain.effectorCount();
        if (effectorComponent.length < effectors) {
            effectorComponent = new int[effectors];
        }
        for (int e = 0; e < effectors; e++) {
            int component = -1;
            for (int j = chain.effectorJoint(e); j >= 0 && component < 0; j = chain.parent(j)) {
                component = jointComponent[j];
            }
            effectorComponent[e] = component;
        }
    }
}
