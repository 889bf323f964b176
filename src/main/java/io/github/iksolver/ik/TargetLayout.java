package io.github.iksolver.ik;

/**
 * Where each goal of a {@link TargetSet} sits in a step's rows: goals ordered by their effector's
 * joint (so that in a depth-first tree the goals below any joint have neighbouring rows), each
 * goal's first row, its priority level counted densely from 0, and per goal what the last
 * evaluation found. Reused; allocation-free once grown.
 */
final class TargetLayout {
    int count;
    int rows;
    int levels;
    int[] rowStart = new int[1];
    int[] level = new int[1];
    double[] positionError = new double[1];
    double[] orientationError = new double[1];
    private int[] order = new int[1];
    private TargetSet goals;
    private TargetSet sortedGoals;
    private long sortedMembership = -1;
    private KinematicChain sortedChain;
    private long sortedStructure = -1;
    private final int[] denseLevel = new int[Goal.MAX_PRIORITY + 1];

    /** The goal in place {@code k}. */
    Target target(int k) {
        return goals.get(order[k]);
    }

    private long arrangedRevision;

    /**
     * Orders the goals, assigns rows and dense levels; nothing to do when neither the goals
     * ({@code revision}, {@link TargetSet#revision()}) nor the tree's structure changed, as between
     * the steps of one solve.
     */
    void arrange(KinematicChain chain, TargetSet set, long revision) {
        if (set == goals && revision == arrangedRevision && chain == sortedChain
                && chain.structureRevision() == sortedStructure) {
            return;
        }
        arrangedRevision = revision;
        goals = set;
        count = set.count();
        if (order.length < count) {
            int capacity = Math.max(2 * order.length, count);
            order = new int[capacity];
            rowStart = new int[capacity];
            level = new int[capacity];
            positionError = new double[capacity];
            orientationError = new double[capacity];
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
        java.util.Arrays.fill(denseLevel, -1);
        for (int k = 0; k < count; k++) {
            denseLevel[set.get(order[k]).priority] = 0;
        }
        levels = 0;
        for (int p = 0; p < denseLevel.length; p++) {
            if (denseLevel[p] == 0) {
                denseLevel[p] = levels++;
            }
        }
        rows = 0;
        for (int k = 0; k < count; k++) {
            Target goal = set.get(order[k]);
            rowStart[k] = rows;
            rows += goal.rows();
            level[k] = denseLevel[goal.priority];
        }
    }

    /** Insertion sort by effector joint: stable, allocation-free, and run only when the goals change. */
    private void sort(KinematicChain chain, TargetSet set) {
        for (int k = 0; k < count; k++) {
            int joint = chain.effectorJoint(set.get(k).effector);
            int at = k;
            while (at > 0 && chain.effectorJoint(set.get(order[at - 1]).effector) > joint) {
                order[at] = order[at - 1];
                at--;
            }
            order[at] = k;
        }
    }

    /** For each joint, the range of rows of the goals whose effectors it moves: outside it the joint's column is zero. */
    void rowRanges(KinematicChain chain, int[] from, int[] to) {
        int n = chain.size();
        for (int j = 0; j < n; j++) {
            from[j] = rows;
            to[j] = 0;
        }
        for (int k = 0; k < count; k++) {
            int first = rowStart[k];
            int end = first + target(k).rows();
            for (int j = chain.effectorJoint(target(k).effector); j >= 0; j = chain.parent(j)) {
                from[j] = Math.min(from[j], first);
                to[j] = Math.max(to[j], end);
            }
        }
        for (int j = 0; j < n; j++) {
            if (from[j] > to[j]) {
                from[j] = 0;
                to[j] = 0;
            }
        }
    }
}
