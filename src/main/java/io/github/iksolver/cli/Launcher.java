package io.github.iksolver.cli;

/**
 * The jar's entry point: {@code java -jar iksolver.jar solve ...} runs the command-line solver
 * ({@link SolveCommand}), {@code fk ...} forward kinematics ({@link ForwardCommand}); anything
 * else is the viewer's ({@code io.github.iksolver.viewer.Main}). The viewer's classes are loaded
 * only in the last case, so that a command starts fast.
 */
public final class Launcher {
    private Launcher() {
    }

    /**
     * Runs the command named by the first argument.
     *
     * @param args {@code solve} or {@code fk} and its options, or the viewer's options
     */
    public static void main(String[] args) {
        if (args.length > 0 && args[0].equals(ForwardCommand.NAME)) {
            int status = ForwardCommand.run(java.util.Arrays.copyOfRange(args, 1, args.length), System.out, System.err);
            if (status != 0) {
                System.exit(status);
            }
            return;
        }
        if (args.length > 0 && args[0].equals(SolveCommand.NAME)) {
            int status = SolveCommand.run(java.util.Arrays.copyOfRange(args, 1, args.length), System.in, System.out,
                    System.err);
            if (status != 0) {
                System.exit(status);
            }
            return;
        }
        io.github.iksolver.viewer.Main.main(args);
    }
}
