package io.github.iksolver.ik;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * Solves many goals over several threads for {@link IkSolver#solveAll}: one solver copy per
 * thread, the goals handed out sixteen at a time from a shared counter (so a slow goal does not
 * hold up a whole share), every answer written to its own slot. A solve depends only on its start,
 * goal and the seed, so the answers are those of one thread, whichever thread solves which goal.
 * The calling thread works too; the others are started for the call and joined before it returns.
 */
final class BatchSolver {
    /** The copies, kept between calls: a copy costs a chain's arrays, made once per thread count. */
    private final List<IkSolver> copies = new ArrayList<>();

    IkSolver.Status[] solveAll(IkSolver owner, double[][] starts, Goal[] goals, double[][] out, int threads) {
        IkSolver.Status[] statuses = new IkSolver.Status[goals.length];
        int workers = Math.max(1, Math.min(threads, goals.length));
        while (copies.size() < workers - 1) {
            copies.add(owner.copy());
        }
        for (int w = 0; w < workers - 1; w++) {
            owner.copySettingsTo(copies.get(w));
        }
        AtomicInteger next = new AtomicInteger();
        Thread[] started = new Thread[workers - 1];
        // Shared across threads: the counter (atomic) and the arrays, each slot of which one thread alone writes.
        RuntimeException[] failure = new RuntimeException[1];
        for (int w = 0; w < workers - 1; w++) {
            IkSolver solver = copies.get(w);
            started[w] = new Thread(() -> work(solver, starts, goals, out, statuses, next), "iksolver-batch-" + w);
            started[w].setDaemon(true);
            started[w].setUncaughtExceptionHandler((thread, error) -> {
                synchronized (failure) {
                    failure[0] = error instanceof RuntimeException runtime ? runtime : new IllegalStateException(error);
                }
            });
            started[w].start();
        }
        work(owner, starts, goals, out, statuses, next);
        boolean interrupted = false;
        for (Thread thread : started) {
            while (true) {
                try {
                    thread.join();
                    break;
                } catch (InterruptedException e) {
                    // Every worker must finish before the arrays are handed back; keep the interrupt for later.
                    interrupted = true;
                }
            }
        }
        if (interrupted) {
            Thread.currentThread().interrupt();
        }
        synchronized (failure) {
            if (failure[0] != null) {
                throw failure[0];
            }
        }
        return statuses;
    }

    /** Goals a thread claims at a time: few enough to balance the load, enough that the counter is rarely contended. */
    private static final int CHUNK = 16;

    private static void work(IkSolver solver, double[][] starts, Goal[] goals, double[][] out,
                             IkSolver.Status[] statuses, AtomicInteger next) {
        for (int first = next.getAndAdd(CHUNK); first < goals.length; first = next.getAndAdd(CHUNK)) {
            for (int i = first; i < Math.min(goals.length, first + CHUNK); i++) {
                statuses[i] = solver.solveChecked(starts[i], goals[i], out[i]);
            }
        }
    }
}
