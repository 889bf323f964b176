package io.github.iksolver.engine.solve;

/**
 * When a search with a goal clearly out of reach has seen enough: its descents' rests, each
 * judged by its errors (one, or one a priority level, compared level by level), end the search
 * once the best rest is found again ({@value #REPEATED_MINIMA} more time) or
 * {@value #FRUITLESS_RESTS} rests in a row do no better. Restarts that keep finding the same
 * least-squares best would otherwise spend the whole work bound to find it again. Allocation-free
 * once grown; confined to its solver's thread.
 */
final class RepeatedRests {
    /** How many more times the best rest must be found. */
    static final int REPEATED_MINIMA = 1;
    /**
     * The rests in a row at minima worse than the best that also end a search: where the limits
     * leave many, finding the best twice would take many more.
     */
    static final int FRUITLESS_RESTS = 2;
    /**
     * Two rests whose errors lie within this fraction of each other (or within the solve's
     * smallest distance tolerance) found the same minimum: rests are settled to within the
     * tolerance, and a large error is rounded.
     */
    static final double SAME_REST = 1e-6;

    /** The errors of the best rest so far. */
    private double[] best = new double[1];
    private int count;
    private boolean rested;
    private int repeats;
    private int fruitless;

    /** Starts counting the rests of a search judged by {@code count} errors. */
    void begin(int count) {
        if (best.length < count) {
            best = new double[count];
        }
        this.count = count;
        rested = false;
        repeats = 0;
        fruitless = 0;
    }

    /**
     * Counts a rest at {@code errors} (the first {@code count} of them, the highest level first):
     * the first sets the best, and so does a later one clearly better at the first error where
     * the two differ; returns whether the search should end.
     *
     * @param sameMinimum the solve's smallest distance tolerance
     */
    boolean endsSearch(double[] errors, double sameMinimum) {
        int differs = -1;
        for (int l = 0; l < count && differs < 0; l++) {
            double same = Math.max(sameMinimum, SAME_REST * Math.min(errors[l], best[l]));
            if (Math.abs(errors[l] - best[l]) > same) {
                differs = l;
            }
        }
        if (!rested || differs >= 0 && errors[differs] < best[differs]) {
            System.arraycopy(errors, 0, best, 0, count);
            rested = true;
            repeats = 0;
            fruitless = 0;
        } else if (differs < 0) {
            repeats++;
        } else {
            fruitless++;
        }
        return repeats >= REPEATED_MINIMA || fruitless >= FRUITLESS_RESTS;
    }
}
