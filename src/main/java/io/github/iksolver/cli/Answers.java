package io.github.iksolver.cli;

import io.github.iksolver.engine.numbers.ShortestDecimal;
import io.github.iksolver.ik.IkSolver;

/**
 * How an answer is written: a line of {@code name=value} words, or a JSON object; each number the
 * shortest decimal that reads back as the same double ({@link ShortestDecimal}).
 */
final class Answers {
    private Answers() {
    }

    /** A joint's name as an answer writes it: JSON-escaped and quoted, or with spaces as underscores. */
    static String name(String joint, boolean json) {
        if (json) {
            StringBuilder quoted = new StringBuilder();
            string(quoted, joint);
            return quoted.toString();
        }
        return joint.replace(' ', '_');
    }

    /**
     * Appends one answer.
     *
     * @param names the joints' names as {@link #name} writes them
     * @param positionError the distance of the effector from the goal's position at {@code values}
     *     (by forward kinematics, as the solver measured it), metres
     * @param orientationError the angle from the goal's orientation there, radians
     */
    static void write(StringBuilder out, boolean json, IkSolver.Status status, String[] names, double[] values,
                      double positionError, double orientationError) {
        if (json) {
            out.append("{\"status\":\"").append(status).append("\",\"joints\":{");
            for (int j = 0; j < names.length; j++) {
                ShortestDecimal.append(out.append(j == 0 ? "" : ",").append(names[j]).append(':'), values[j]);
            }
            out.append("},\"values\":");
            list(out, values);
            ShortestDecimal.append(out.append(",\"position_error\":"), positionError);
            ShortestDecimal.append(out.append(",\"orientation_error\":"), orientationError).append('}');
            return;
        }
        out.append(status);
        for (int j = 0; j < names.length; j++) {
            ShortestDecimal.append(out.append(' ').append(names[j]).append('='), values[j]);
        }
        ShortestDecimal.append(out.append(" position_error="), positionError);
        ShortestDecimal.append(out.append(" orientation_error="), orientationError);
    }

    /** Appends a JSON array of numbers. */
    static void list(StringBuilder out, double[] numbers) {
        out.append('[');
        for (int i = 0; i < numbers.length; i++) {
            ShortestDecimal.append(out.append(i == 0 ? "" : ","), numbers[i]);
        }
        out.append(']');
    }

    /**
     * Appends the answer of a batch line that could not be solved: {@code ERROR line=N message} or
     * {@code {"status":"ERROR","line":N,"error":"message"}}.
     */
    static void error(StringBuilder out, boolean json, int line, String message) {
        if (json) {
            out.append("{\"status\":\"ERROR\",\"line\":").append(line).append(",\"error\":");
            string(out, message);
            out.append('}');
            return;
        }
        out.append("ERROR line=").append(line).append(' ').append(message.replace('\n', ' '));
    }

    /** A JSON string, escaped. */
    private static void string(StringBuilder out, String text) {
        out.append('"');
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            if (c == '"' || c == '\\') {
                out.append('\\').append(c);
            } else if (c < 0x20) {
                out.append(String.format("\\u%04x", (int) c));
            } else {
                out.append(c);
            }
        }
        out.append('"');
    }
}
