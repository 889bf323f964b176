package io.github.iksolver.engine.solve;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.BiConsumer;
import java.util.function.UnaryOperator;

/**
 * Solves many goals over several threads (for {@code IkSolver.solveAll}): one solver copy per
 * thread, the goals handed out sixteen at a time from a shared counter (so a slow goal does not
 * hold up a whole share), every answer written to its own slot. A solve depends only on its start,
 * goal and the seed, so the answers are those of one thread, whichever thread solves which goal.
 * The calling thread works too; the others are started for the call and joined before it returns.
 */
public final class BatchSolver<S> {
    /** One goal's solve by one thread's solver: it writes that goal's slots alone. */
    public interface Work<S> {
        void solve(S solver, int goal);
    }

    /** The copies, kept between calls: a copy costs a chain's arrays, made once per thread count. */
    private final List<S> copies = new ArrayList<>();
    private final UnaryOperator<S> copy;
    private final BiConsumer<S, S> copySettings;

    /**
     * @param copy makes a solver's copy for another thread
     * @param copySettings brings a copy's settings up to the owner's, before every batch
     */
    public BatchSolver(UnaryOperator<S> copy, BiConsumer<S, S> copySettings) {
        this.copy = copy;
        this.copySettings = copySettings;
    }

    /** Solves goals {@code 0 .. count-1} by {@code work}, the owner and up to {@code threads - 1} copies at once. */
    public void solveAll(S owner, int count, int threads, Work<S> work) {
        int workers = Math.max(1, Math.min(threads, count));
        while (copies.size() < workers - 1) {
            copies.add(copy.apply(owner));
        }
        for (int w = 0; w < workers - 1; w++) {
            copySettings.accept(owner, copies.get(w));
        }
        AtomicInteger next = new AtomicInteger();
        Thread[] started = new Thread[workers - 1];
        // Shared across threads: the counter (atomic) and the arrays, each slot of which one thread alone writes.
        RuntimeException[] failure = new RuntimeException[1];
        for (int w = 0; w < workers - 1; w++) {
            S solver = copies.get(w);
            started[w] = new Thread(() -> work(solver, count, work, next), "iksolver-batch-" + w);
            started[w].setDaemon(true);
            started[w].setUncaughtExceptionHandler((thread, error) -> {
                synchronized (failure) {
                    failure[0] = error instanceof RuntimeException runtime ? runtime : new IllegalStateException(error);
                }
            });
            started[w].start();
        }
        work(owner, count, work, next);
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
    }

    /** Goals a thread claims at a time: few enough to balance the load, enough that the counter is rarely contended. */
    private static final int CHUNK = 16;

    private static <S> void work(S solver, int count, Work<S> work, AtomicInteger next) {
        for (int first = next.getAndAdd(CHUNK); first < count; first = next.getAndAdd(CHUNK)) {
            for (int i = first; i < Math.min(count, first + CHUNK); i++) {
                work.solve(solver, i);
            }
        }
    }
}
