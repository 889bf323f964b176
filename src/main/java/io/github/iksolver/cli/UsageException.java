package io.github.iksolver.cli;

/** A command line that cannot be run: its message is the one line the user sees, naming the option and the value. */
final class UsageException extends Exception {
    private static final long serialVersionUID = 1L;

    UsageException(String message) {
        super(message);
    }

    /** Refuses an option given a second time ({@code given}: it was already): none takes the last of several. */
    static void once(boolean given, String option) throws UsageException {
        if (given) {
            throw new UsageException(option + " is given twice; give it once");
        }
    }
}
