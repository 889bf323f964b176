package io.github.iksolver.cli;

import io.github.iksolver.ik.Goal;
import io.github.iksolver.ik.IkSolver;

/** How an answer is written: a line of {@code name=value} words, or a JSON object. */
final class Answers {
    private Answers() {
    }

    /** Appends one answer; its errors are measured by forward kinematics of the values. */
    static void write(StringBuilder out, boolean json, IkSolver.Status status, String[] names, double[] values, Goal goal,
                      IkSolver solver) {
        double positionError = solver.getPositionError(values, goal);
        double orientationError = solver.getOrientationError(values, goal);
        if (json) {
            out.append("{\"status\":\"").append(status).append("\",\"joints\":{");
            for (int j = 0; j < names.length; j++) {
                out.append(j == 0 ? "" : ",");
                string(out, names[j]);
                out.append(':').append(values[j]);
            }
            out.append("},\"values\":[");
            for (int j = 0; j < values.length; j++) {
                out.append(j == 0 ? "" : ",").append(values[j]);
            }
            out.append("],\"position_error\":").append(positionError).append(",\"orientation_error\":")
                    .append(orientationError).append('}');
            return;
        }
        out.append(status);
        for (int j = 0; j < names.length; j++) {
            out.append(' ').append(names[j].replace(' ', '_')).append('=').append(values[j]);
        }
        out.append(" position_error=").append(positionError).append(" orientation_error=").append(orientationError);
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
