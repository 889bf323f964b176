package io.github.iksolver.cli;

import io.github.iksolver.engine.numbers.DecimalNumbers;
import io.github.iksolver.ik.Goal;
import io.github.iksolver.ik.IkSolver;

import java.nio.charset.StandardCharsets;
import java.util.List;

/**
 * The goals of one solve as the command line states them: for each tip, {@code --position x,y,z},
 * {@code --pose x,y,z,qw,qx,qy,qz} or {@code --gaze x,y,z,ax,ay,az} (the tip's own axis
 * {@code a} pointed at the point) with an optional {@code --tolerance METRES,RADIANS} after it,
 * and an optional {@code --start v1,...}; on the command line itself, or as one line of a batch.
 * A robot of one tip takes its goal as it comes; with several, {@code --tip NAME} says whose goal
 * follows, and a tip without one is left free.
 *
 * @param goals one per tip, in the tips' order, null for a free tip; at least one is not null
 * @param start the starting values, or null for all zeros clamped into the limits
 */
record GoalLine(Goal[] goals, double[] start) {
    /** The largest coordinate a goal may have, in metres: far beyond any robot, well within a float. */
    static final double MAX_COORDINATE = 1e6;

    /** Options that belong to a goal, each taking one value. */
    static final List<String> OPTIONS = List.of("--position", "--pose", "--gaze", "--start", "--tolerance");
    /** The option that says whose goal follows, on a robot of several tips. */
    static final String TIP = "--tip";

    /**
     * Solves these goals from {@code start} into {@code out}: a robot of one tip by the one-goal
     * solve (as the command has always answered it), several by the solve of all effectors.
     */
    IkSolver.Status solve(IkSolver solver, double[] start, double[] out) {
        return goals.length == 1 ? solver.solve(start, goals[0], out) : solver.solve(start, goals, out);
    }

    /**
     * @param words the goals' options and their values, with {@code --tip NAME} before each tip's goal
     * @param tips the robot's tips, in order
     * @throws UsageException naming the option and value that are wrong
     */
    static GoalLine parse(List<String> words, List<String> tips) throws UsageException {
        Goal[] goals = new Goal[tips.size()];
        double[][] tolerances = new double[tips.size()][];
        double[] start = null;
        int tip = tips.size() == 1 ? 0 : -1;
        for (int i = 0; i < words.size(); i++) {
            String option = words.get(i);
            if (!OPTIONS.contains(option) && !option.equals(TIP)) {
                throw new UsageException("unknown option " + option);
            }
            if (i + 1 >= words.size()) {
                throw new UsageException(option + " needs a value");
            }
            String value = words.get(++i);
            if (option.equals(TIP)) {
                tip = tips.indexOf(value);
                if (tip < 0) {
                    throw new UsageException("--tip " + value + " is not one of the robot's tips " + tips);
                }
                continue;
            }
            if (tip < 0 && !option.equals("--start")) {
                throw new UsageException(option + ": say whose goal it is first, --tip NAME (one of " + tips + ")");
            }
            switch (option) {
                case "--position" -> {
                    requireOneGoal(goals[tip], option, tips.get(tip));
                    double[] p = numbers(option, value, 3, MAX_COORDINATE);
                    goals[tip] = Goal.position(p[0], p[1], p[2]);
                }
                case "--pose" -> {
                    requireOneGoal(goals[tip], option, tips.get(tip));
                    double[] p = numbers(option, value, 7, MAX_COORDINATE);
                    if (p[3] == 0 && p[4] == 0 && p[5] == 0 && p[6] == 0) {
                        throw new UsageException("--pose needs a non-zero quaternion qw,qx,qy,qz, was " + value);
                    }
                    // In double, as given: a float would round a target by up to ~6e-8 m at 1 m.
                    goals[tip] = Goal.pose(p[0], p[1], p[2], p[3], p[4], p[5], p[6]);
                }
                case "--gaze" -> {
                    requireOneGoal(goals[tip], option, tips.get(tip));
                    double[] p = numbers(option, value, 6, MAX_COORDINATE);
                    if (p[3] == 0 && p[4] == 0 && p[5] == 0) {
                        throw new UsageException("--gaze needs a non-zero axis ax,ay,az, was " + value);
                    }
                    goals[tip] = Goal.gaze(p[0], p[1], p[2], p[3], p[4], p[5]);
                }
                case "--start" -> {
                    UsageException.once(start != null, option);
                    start = numbers(option, value, -1, Double.MAX_VALUE);
                }
                default -> {
                    UsageException.once(tolerances[tip] != null, option);
                    double[] tolerance = numbers(option, value, 2, Double.MAX_VALUE);
                    if (!(tolerance[0] > 0 && tolerance[1] > 0)) {
                        throw new UsageException("--tolerance takes two positive numbers METRES,RADIANS, was " + value);
                    }
                    tolerances[tip] = tolerance;
                }
            }
        }
        boolean any = false;
        for (int k = 0; k < goals.length; k++) {
            if (goals[k] == null && tolerances[k] != null) {
                throw new UsageException("--tolerance for tip " + tips.get(k) + ", which has no goal");
            }
            if (goals[k] != null) {
                any = true;
                if (tolerances[k] != null) {
                    goals[k] = goals[k].withTolerances(tolerances[k][0], tolerances[k][1]);
                }
            }
        }
        if (!any) {
            throw new UsageException(
                    "a goal needs --position x,y,z, --pose x,y,z,qw,qx,qy,qz or --gaze x,y,z,ax,ay,az");
        }
        return new GoalLine(goals, start);
    }

    /** The white-space separated words of a line, split by hand (no regular expression a line). */
    static String[] words(String text) {
        List<String> words = new java.util.ArrayList<>(8);
        int i = 0;
        int length = text.length();
        while (i < length) {
            while (i < length && space(text.charAt(i))) {
                i++;
            }
            int start = i;
            while (i < length && !space(text.charAt(i))) {
                i++;
            }
            if (i > start) {
                words.add(text.substring(start, i));
            }
        }
        return words.toArray(new String[0]);
    }

    /** {@link Character#isWhitespace}, with the printable ASCII letters a batch is made of told apart at once. */
    private static boolean space(char c) {
        return (c <= ' ' || c >= 0x80) && Character.isWhitespace(c);
    }

    private static void requireOneGoal(Goal goal, String option, String tip) throws UsageException {
        if (goal != null) {
            throw new UsageException(option + ": one goal a tip (--position, --pose or --gaze, once), and tip " + tip
                    + " has one");
        }
    }

    /** The start used when a line gives no --start: zero for each joint, moved into its limits. */
    static double[] zerosWithinLimits(IkSolver solver) {
        double[] start = new double[solver.getNumJoints()];
        for (int j = 0; j < start.length; j++) {
            start[j] = Math.max(solver.getMinValue(j), Math.min(solver.getMaxValue(j), 0));
        }
        return start;
    }

    /** Comma-separated finite numbers, {@code count} of them (any number for -1), each within ±{@code limit}. */
    static double[] numbers(String option, String value, int count, double limit) throws UsageException {
        // Read from bytes: a character beyond Latin-1 becomes '?', no comma and no number.
        byte[] bytes = value.getBytes(StandardCharsets.ISO_8859_1);
        int parts = 1;
        for (byte b : bytes) {
            parts += b == ',' ? 1 : 0;
        }
        if (count >= 0 && parts != count) {
            throw new UsageException(option + " takes " + count + " comma-separated numbers, was " + value);
        }
        double[] numbers = new double[parts];
        int from = 0;
        for (int i = 0; i < parts; i++) {
            int to = from;
            while (to < bytes.length && bytes[to] != ',') {
                to++;
            }
            int start = from;
            from = to + 1;
            // Trimmed as String.trim trims.
            while (start < to && (bytes[start] & 0xff) <= ' ') {
                start++;
            }
            while (to > start && (bytes[to - 1] & 0xff) <= ' ') {
                to--;
            }
            try {
                numbers[i] = DecimalNumbers.parse(bytes, start, to);
            } catch (NumberFormatException e) {
                throw new UsageException(option + " takes numbers, was " + value);
            }
            if (!(Math.abs(numbers[i]) <= limit)) {
                throw new UsageException(option + " takes finite numbers" + (limit < Double.MAX_VALUE ? " within ±"
                        + limit
                        : "") + ", was " + value);
            }
        }
        return numbers;
    }
}
