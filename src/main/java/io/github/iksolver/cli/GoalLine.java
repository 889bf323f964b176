package io.github.iksolver.cli;

import io.github.iksolver.ik.Goal;

import java.util.List;

/**
 * One goal as the command line states it: {@code --position x,y,z} or
 * {@code --pose x,y,z,qw,qx,qy,qz}, with optional {@code --start v1,...} and
 * {@code --tolerance METRES,RADIANS}; on the command line itself, or as one line of a batch.
 *
 * @param goal the goal, with its tolerances
 * @param start the starting values, or null for all zeros clamped into the limits
 */
record GoalLine(Goal goal, double[] start) {
    /** The largest coordinate a goal may have, in metres: far beyond any robot, well within a float. */
    static final double MAX_COORDINATE = 1e6;

    /** Options that belong to a goal, each taking one value. */
    static final List<String> OPTIONS = List.of("--position", "--pose", "--start", "--tolerance");

    /**
     * @param words the goal's options and their values
     * @throws UsageException naming the option and value that are wrong
     */
    static GoalLine parse(List<String> words) throws UsageException {
        Goal goal = null;
        double[] start = null;
        double[] tolerance = null;
        for (int i = 0; i < words.size(); i++) {
            String option = words.get(i);
            if (!OPTIONS.contains(option)) {
                throw new UsageException("unknown option " + option);
            }
            if (i + 1 >= words.size()) {
                throw new UsageException(option + " needs a value");
            }
            String value = words.get(++i);
            switch (option) {
                case "--position" -> {
                    requireOneGoal(goal, option);
                    double[] p = numbers(option, value, 3, MAX_COORDINATE);
                    goal = Goal.position(p[0], p[1], p[2]);
                }
                case "--pose" -> {
                    requireOneGoal(goal, option);
                    double[] p = numbers(option, value, 7, MAX_COORDINATE);
                    if (p[3] == 0 && p[4] == 0 && p[5] == 0 && p[6] == 0) {
                        throw new UsageException("--pose needs a non-zero quaternion qw,qx,qy,qz, was " + value);
                    }
                    // In double, as given: a float would round a target by up to ~6e-8 m at 1 m.
                    goal = Goal.pose(p[0], p[1], p[2], p[3], p[4], p[5], p[6]);
                }
                case "--start" -> {
                    UsageException.once(start != null, option);
                    start = numbers(option, value, -1, Double.MAX_VALUE);
                }
                default -> {
                    UsageException.once(tolerance != null, option);
                    tolerance = numbers(option, value, 2, Double.MAX_VALUE);
                    if (!(tolerance[0] > 0 && tolerance[1] > 0)) {
                        throw new UsageException("--tolerance takes two positive numbers METRES,RADIANS, was " + value);
                    }
                }
            }
        }
        if (goal == null) {
            throw new UsageException("a goal needs --position x,y,z or --pose x,y,z,qw,qx,qy,qz");
        }
        if (tolerance != null) {
            goal = goal.withTolerances(tolerance[0], tolerance[1]);
        }
        return new GoalLine(goal, start);
    }

    /** The white-space separated words of a line, split by hand (no regular expression a line). */
    static String[] words(String text) {
        List<String> words = new java.util.ArrayList<>(8);
        int i = 0;
        int length = text.length();
        while (i < length) {
            while (i < length && Character.isWhitespace(text.charAt(i))) {
                i++;
            }
            int start = i;
            while (i < length && !Character.isWhitespace(text.charAt(i))) {
                i++;
            }
            if (i > start) {
                words.add(text.substring(start, i));
            }
        }
        return words.toArray(new String[0]);
    }

    private static void requireOneGoal(Goal goal, String option) throws UsageException {
        if (goal != null) {
            throw new UsageException(option + ": one goal only (--position or --pose, once)");
        }
    }

    /** Comma-separated finite numbers, {@code count} of them (any number for -1), each within ±{@code limit}. */
    static double[] numbers(String option, String value, int count, double limit) throws UsageException {
        String[] parts = value.split(",", -1);
        if (count >= 0 && parts.length != count) {
            throw new UsageException(option + " takes " + count + " comma-separated numbers, was " + value);
        }
        double[] numbers = new double[parts.length];
        for (int i = 0; i < parts.length; i++) {
            try {
                numbers[i] = Double.parseDouble(parts[i].trim());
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
