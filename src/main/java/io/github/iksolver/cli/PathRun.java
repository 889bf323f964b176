package io.github.iksolver.cli;

import io.github.iksolver.ik.CartesianPath;
import io.github.iksolver.ik.Goal;
import io.github.iksolver.ik.IkSolver;

import java.io.IOException;
import java.io.PrintStream;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * {@code solve --path FILE|-}: the waypoints of a Cartesian path, one goal a line (the goal syntax
 * of a batch line; {@code #} starts a comment), solved by {@link IkSolver#solvePath}: one answer a
 * pose reached, in order, and where the path stopped a last line
 * {@code STOPPED pose=N reason=WHY} ({@code {"status":"STOPPED","pose":N,"reason":"WHY"}} with
 * {@code --json}), the exit status then 1.
 */
final class PathRun {
    private PathRun() {
    }

    /**
     * @param steps the longest step in metres and the largest turn in radians between two poses
     * @param jointStep the most a joint may move between two poses
     * @return whether the path was complete
     * @throws UsageException for a line that is not a goal (naming its number), or no waypoint
     */
    static boolean run(IkSolver solver, String[] names, LineReader reader, double[] start, double[] steps,
            double jointStep, boolean json, PrintStream out) throws IOException, UsageException {
        List<Goal> waypoints = new ArrayList<>();
        String line;
        int number = 0;
        while ((line = reader.next()) != null) {
            number++;
            int hash = line.indexOf('#');
            String[] words = GoalLine.words(hash >= 0 ? line.substring(0, hash) : line);
            if (words.length == 0) {
                continue;
            }
            try {
                GoalLine goal = GoalLine.parse(Arrays.asList(words), List.of("tip"));
                waypoints.add(goal.goals()[0]);
            } catch (UsageException e) {
                throw new UsageException("--path line " + number + ": " + e.getMessage());
            }
        }
        if (waypoints.isEmpty()) {
            throw new UsageException("--path: no waypoint");
        }
        CartesianPath path;
        try {
            path = solver.solvePath(start, waypoints.toArray(new Goal[0]), steps[0], steps[1], jointStep);
        } catch (IllegalArgumentException e) {
            throw new UsageException("--path: " + e.getMessage());
        }
        StringBuilder text = new StringBuilder();
        List<double[]> configurations = path.getConfigurations();
        double[] positionErrors = path.getPositionErrors();
        double[] orientationErrors = path.getOrientationErrors();
        for (int i = 0; i < configurations.size(); i++) {
            text.setLength(0);
            Answers.write(text, json, IkSolver.Status.SOLVED, names, configurations.get(i), positionErrors[i],
                    orientationErrors[i]);
            out.println(text);
        }
        if (!path.isComplete()) {
            out.println(json ? "{\"status\":\"STOPPED\",\"pose\":" + path.getFailedPose() + ",\"reason\":\""
                    + path.getStop() + "\"}" : "STOPPED pose=" + path.getFailedPose() + " reason=" + path.getStop());
        }
        out.flush();
        return path.isComplete();
    }
}
