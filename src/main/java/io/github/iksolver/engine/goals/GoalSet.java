package io.github.iksolver.engine.goals;

/**
 * The goals one solve or step aims at: one {@link EffectorGoal} per end effector that has a goal, in any
 * order. A solver owns one and refills it, so that changing goals allocates nothing.
 */
public final class GoalSet {
    private EffectorGoal[] targets = new EffectorGoal[1];
    private int count;
    /** Counts changes to membership, so that an evaluation can be reused only for the same goals. */
    private long revision;

    public int count() {
        return count;
    }

    public EffectorGoal get(int i) {
        return targets[i];
    }

    public void clear() {
        count = 0;
        revision++;
    }

    /** Makes {@code target} the only goal. */
    public void setOnly(EffectorGoal target) {
        if (count != 1 || targets[0] != target) {
            targets[0] = target;
            count = 1;
            revision++;
        }
    }

    public void add(EffectorGoal target) {
        if (count == targets.length) {
            targets = java.util.Arrays.copyOf(targets, 2 * count);
        }
        targets[count++] = target;
        revision++;
    }

    /**
     * Makes {@code target} goal {@code i}, {@code i} at most {@link #count()} (then it is added):
     * where it is that goal already, nothing changes, so a solver that refills the same goals for
     * every solve keeps its arrangement of their rows ({@link GoalLayout}) from one solve to the next.
     */
    public void set(int i, EffectorGoal target) {
        if (i < count && targets[i] == target) {
            return;
        }
        if (i == count) {
            add(target);
            return;
        }
        targets[i] = target;
        revision++;
    }

    /** Keeps the first {@code n} goals (at most {@link #count()}); nothing changes where there are that many. */
    public void keepFirst(int n) {
        if (n != count) {
            count = n;
            revision++;
        }
    }

    /** Counts additions and removals (not changes to the goals themselves). */
    long membershipRevision() {
        return revision;
    }

    /**
     * A number that changes whenever a goal is added, removed or changed. Kept small, so that the
     * evaluation's cache check inlines it: one goal is the hot case.
     */
    public long revision() {
        return count == 1 ? 31 * revision + targets[0].revision : combinedRevision();
    }

    /** A number that changes whenever a goal is added or removed or its rows or priority change. */
    long shape() {
        if (count == 1) {
            return 31 * revision + targets[0].shape;
        }
        long sum = revision;
        for (int i = 0; i < count; i++) {
            sum = 31 * sum + targets[i].shape;
        }
        return sum;
    }

    private long combinedRevision() {
        long sum = revision;
        for (int i = 0; i < count; i++) {
            sum = 31 * sum + targets[i].revision;
        }
        return sum;
    }
}
