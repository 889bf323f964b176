package io.github.iksolver.cli;

import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.ik.JointSystem;

import java.io.IOException;
import java.io.InputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * {@code java -jar iksolver.jar solve --urdf FILE --base LINK --tip LINK (--position x,y,z |
 * --pose x,y,z,qw,qx,qy,qz) [--start v1,...] [--tolerance METRES,RADIANS] [--json]}, or with
 * {@code --batch FILE|-} one goal a line (the same goal syntax) and one answer a line, in order,
 * solved on every core ({@code --threads N} to choose).
 *
 * <p>An answer is the status ({@code SOLVED}, or {@code BEST_EFFORT} with the closest
 * configuration found), every joint value named after its URDF joint, in the URDF's joint order,
 * in radians or metres, and the final position and orientation errors (by forward kinematics):
 * as one line of {@code name=value} words, or as one JSON object with {@code --json}. Every
 * solve is bounded by work, not time, so the same command gives the same answer, cold or warm,
 * on any number of threads. In a batch every line stands alone ({@link BatchRun}): a line that
 * cannot be read gets an {@code ERROR} line in its place and the exit status is 1. With
 * {@code --all}, one goal's every solution the search finds, one answer a line, nearest the start
 * first; with {@code --near v1,...}, the solution nearest those values
 * ({@code IkSolver.findSolutions} and {@code solveNearest}).
 */
public final class SolveCommand {
    /** The command's name, the first argument. */
    public static final String NAME = "solve";
    static final String HINT = "Run java -jar iksolver.jar solve --help for the usage.";
    static final String USAGE = String.join("\n",
            "usage: java -jar iksolver.jar solve --urdf FILE --base LINK --tip LINK GOAL [--json]",
            "       java -jar iksolver.jar solve --urdf FILE --base LINK --tip LINK GOAL --tip LINK GOAL ... [--json]",
            "       java -jar iksolver.jar solve --urdf FILE --base LINK --tip LINK ... --batch FILE|- [--threads N] "
                    + "[--json]",
            "  GOAL is --position x,y,z | --pose x,y,z,qw,qx,qy,qz (metres; a quaternion w first; read in double)",
            "          | --gaze x,y,z,ax,ay,az (the tip's own axis a pointed at the point; not on a --path),",
            "          with optional --tolerance METRES,RADIANS after it (default 1e-5,1e-4)",
            "          and --start v1,... (radians or metres, one per joint; default zeros within the limits)",
            "  --tip LINK      a tip; with several, each one's GOAL follows it, and a tip without one is free",
            "  --floating      " + RobotFile.FLOATING_MEANS,
            "  --batch FILE|-  one solve a line (# starts a comment), one answer a line, in order, on every core;",
            "                  with several tips a line names each goal's tip: --tip LINK GOAL --tip LINK GOAL",
            "  --threads N     how many threads a batch solves on (default: every core)",
            "  --json          one JSON object an answer instead of a line of name=value words",
            "  --all           one goal's every solution found, one answer a line, nearest the start first",
            "                  (a search: see IkSolver.findSolutions; none found: the closest configuration)",
            "  --near v1,...   the solution nearest these values (radians or metres, one per joint), searched for",
            "  --path FILE|-   a Cartesian path: one waypoint GOAL a line, poses interpolated between them, one answer",
            "                  a pose reached, each solved from the one before; where it must stop, a last line",
            "                  STOPPED pose=N reason=UNREACHABLE|JOINT_JUMP and exit status 1",
            "  --step M,R      the path's longest step, metres and radians, between two poses (default 0.01,0.05)",
            "  --joint-step R  the most a joint may move between two poses of a path (default 0.1)",
            "An answer: the status (SOLVED, or BEST_EFFORT: the closest configuration found), each joint's value",
            "in the URDF's joint order, and the final position and orientation errors (the largest over the goals).",
            "A batch line that cannot be read is answered ERROR line=N and why "
                    + "({\"status\":\"ERROR\",\"line\":N,\"error\":...} with --json).",
            "Exit status: 0 when every goal was answered, 1 when some batch line was refused, 2 for a usage error.");
    private static final List<String> COMMAND_OPTIONS = List.of("--batch", "--threads", "--near", "--path", "--step",
            "--joint-step");
    /** The most solutions {@code --all} answers. */
    static final int MOST_SOLUTIONS = 64;

    private SolveCommand() {
    }

    /** What the command line said. */
    private record Options(RobotFile robot, String batch, int threads, boolean json, boolean all, String near,
                           String path, String step, String jointStep, List<String> goalWords) {
    }

    /**
     * Runs the command.
     *
     * @return the exit status: 0, or 2 after a one-line error and a one-line hint on {@code err}
     */
    public static int run(String[] args, InputStream in, PrintStream out, PrintStream err) {
        if (Arrays.asList(args).contains("--help") || Arrays.asList(args).contains("-h")) {
            out.println(USAGE);
            return 0;
        }
        try {
            Options options = parse(args);
            JointSystem robot = options.robot.load();
            IkSolver solver = robot.newSolver();
            if (options.path != null) {
                return path(robot, solver, options, in, out) ? 0 : 1;
            }
            if (options.batch == null) {
                solveOne(robot, solver, GoalLine.parse(options.goalWords, options.robot.tips()), options, out);
                return 0;
            }
            return batch(robot, solver, options, in, out) == 0 ? 0 : 1;
        } catch (UsageException e) {
            err.println("iksolver solve: " + e.getMessage());
            err.println(HINT);
            return 2;
        }
    }

    private static Options parse(String[] args) throws UsageException {
        RobotFile robot = new RobotFile();
        String batch = null;
        int threads = Runtime.getRuntime().availableProcessors();
        boolean json = false;
        boolean all = false;
        String near = null;
        String path = null;
        String step = null;
        String jointStep = null;
        List<String> goalWords = new ArrayList<>();
        String firstGoalOption = null;
        boolean threadsGiven = false;
        for (int i = 0; i < args.length; i++) {
            String option = args[i];
            if (option.equals("--json")) {
                UsageException.once(json, option);
                json = true;
                continue;
            }
            if (option.equals(RobotFile.FLOATING)) {
                robot.floating();
                continue;
            }
            if (option.equals("--all")) {
                UsageException.once(all, option);
                all = true;
                continue;
            }
            boolean goalOption = GoalLine.OPTIONS.contains(option);
            boolean robotOption = RobotFile.OPTIONS.contains(option);
            if (!goalOption && !robotOption && !COMMAND_OPTIONS.contains(option)) {
                throw new UsageException("unknown option " + option);
            }
            if (i + 1 >= args.length) {
                throw new UsageException(option + " needs a value");
            }
            String value = args[++i];
            if (robotOption) {
                robot.take(option, value);
            }
            if (goalOption || option.equals(GoalLine.TIP)) {
                // On the command line itself, a tip's goal follows its --tip.
                goalWords.add(option);
                goalWords.add(value);
                firstGoalOption = goalOption && firstGoalOption == null ? option : firstGoalOption;
                continue;
            }
            if (option.equals("--batch")) {
                UsageException.once(batch != null, option);
                batch = value;
            } else if (option.equals("--threads")) {
                UsageException.once(threadsGiven, option);
                threadsGiven = true;
                threads = threads(value);
            } else if (option.equals("--near")) {
                UsageException.once(near != null, option);
                near = value;
            } else if (option.equals("--path")) {
                UsageException.once(path != null, option);
                path = value;
            } else if (option.equals("--step")) {
                UsageException.once(step != null, option);
                step = value;
            } else if (option.equals("--joint-step")) {
                UsageException.once(jointStep != null, option);
                jointStep = value;
            }
        }
        if (!robot.complete()) {
            throw new UsageException("--urdf FILE, --base LINK and --tip LINK are all needed");
        }
        if (batch != null && firstGoalOption != null) {
            throw new UsageException("--batch " + batch + ": the goals come from the batch, not from "
                    + firstGoalOption);
        }
        if (batch != null && (all || near != null)) {
            throw new UsageException("--batch " + batch + ": " + (all ? "--all" : "--near") + " answers one goal");
        }
        if (all && near != null) {
            throw new UsageException("--all and --near: the solutions come nearest the start first; give one");
        }
        boolean goalBesidesStart = false;
        for (int i = 0; i < goalWords.size(); i += 2) {
            goalBesidesStart |= GoalLine.OPTIONS.contains(goalWords.get(i)) && !goalWords.get(i).equals("--start");
        }
        if (path != null && (batch != null || all || near != null || goalBesidesStart)) {
            throw new UsageException("--path " + path + ": the waypoints come from the path, and only --start with "
                    + "them");
        }
        if (path == null && (step != null || jointStep != null)) {
            throw new UsageException((step != null ? "--step" : "--joint-step") + " goes with --path");
        }
        return new Options(robot, batch, threads, json, all, near, path, step, jointStep, goalWords);
    }

    private static int threads(String value) throws UsageException {
        try {
            int threads = Integer.parseInt(value);
            if (threads >= 1 && threads <= 1024) {
                return threads;
            }
        } catch (NumberFormatException e) {
            // Said below.
        }
        throw new UsageException("--threads takes a whole number from 1 to 1024, was " + value);
    }

    /** Answers a batch; returns how many lines got an error line. */
    private static int batch(JointSystem robot, IkSolver solver, Options options, InputStream in, PrintStream out)
            throws UsageException {
        String source = options.batch;
        try (InputStream lines = open(source, in)) {
            return BatchRun.run(robot, solver, new LineReader(lines), source, options.threads, options.json, out);
        } catch (IOException e) {
            throw new UsageException("--batch " + source + ": " + (e instanceof java.nio.file.NoSuchFileException
                    ? "no such file" : e.getMessage()));
        }
    }

    /** The file named, or standard input for {@code -}. */
    private static InputStream open(String source, InputStream in) throws IOException {
        return source.equals("-") ? in : Files.newInputStream(Path.of(source));
    }

    /** Follows a path; returns whether it was complete. */
    private static boolean path(JointSystem robot, IkSolver solver, Options options, InputStream in,
            PrintStream out) throws UsageException {
        if (options.robot.tips().size() != 1) {
            throw new UsageException("--path answers a robot of one tip");
        }
        int n = solver.getNumJoints();
        double[] start = startOf(solver, options.goalWords);
        double[] steps = options.step == null ? new double[] {0.01, 0.05}
                : GoalLine.numbers("--step", options.step, 2, GoalLine.MAX_COORDINATE);
        double jointStep = options.jointStep == null ? 0.1
                : GoalLine.numbers("--joint-step", options.jointStep, 1, GoalLine.MAX_COORDINATE)[0];
        String[] names = new String[n];
        for (int j = 0; j < n; j++) {
            names[j] = Answers.name(robot.get(j).getName(), options.json);
        }
        String source = options.path;
        try (InputStream lines = open(source, in)) {
            return PathRun.run(solver, names, new LineReader(lines), start, steps, jointStep, options.json, out);
        } catch (IOException e) {
            throw new UsageException("--path " + source + ": " + (e instanceof java.nio.file.NoSuchFileException
                    ? "no such file" : e.getMessage()));
        }
    }

    /** The --start values among the goal words, or zeros within the limits. */
    private static double[] startOf(IkSolver solver, List<String> words) throws UsageException {
        int n = solver.getNumJoints();
        for (int i = 0; i + 1 < words.size(); i += 2) {
            if (words.get(i).equals("--start")) {
                return GoalLine.numbers("--start", words.get(i + 1), n, GoalLine.MAX_COORDINATE);
            }
        }
        return GoalLine.zerosWithinLimits(solver);
    }

    private static void solveOne(JointSystem robot, IkSolver solver, GoalLine line, Options options, PrintStream out)
            throws UsageException {
        int n = solver.getNumJoints();
        double[] start = line.start();
        if (start != null && start.length != n) {
            throw new UsageException("--start takes " + n + " values (one per joint), had " + start.length);
        }
        if (start == null) {
            start = GoalLine.zerosWithinLimits(solver);
        }
        String[] names = new String[n];
        for (int j = 0; j < n; j++) {
            names[j] = Answers.name(robot.get(j).getName(), options.json);
        }
        double[] answer = new double[n];
        if ((options.all || options.near != null) && line.goals().length != 1) {
            throw new UsageException((options.all ? "--all" : "--near") + " answers a robot of one tip");
        }
        StringBuilder text = new StringBuilder();
        if (options.near != null) {
            if (line.start() != null) {
                throw new UsageException("--near and --start: the search starts at --near; give one");
            }
            double[] near = GoalLine.numbers("--near", options.near, n, GoalLine.MAX_COORDINATE);
            IkSolver.Status status = solver.solveNearest(near, line.goals()[0], answer);
            Answers.write(text, options.json, status, names, answer, solver.getPositionError(),
                    solver.getOrientationError());
        } else if (options.all) {
            double[][] solutions = solver.findSolutions(start, line.goals()[0], MOST_SOLUTIONS);
            for (double[] solution : solutions) {
                text.append(text.length() == 0 ? "" : System.lineSeparator());
                Answers.write(text, options.json, IkSolver.Status.SOLVED, names, solution,
                        solver.getPositionError(solution, line.goals()[0]),
                        solver.getOrientationError(solution, line.goals()[0]));
            }
            if (solutions.length == 0) {
                IkSolver.Status status = line.solve(solver, start, answer);
                Answers.write(text, options.json, status, names, answer, solver.getPositionError(),
                        solver.getOrientationError());
            }
        } else {
            IkSolver.Status status = line.solve(solver, start, answer);
            Answers.write(text, options.json, status, names, answer, solver.getPositionError(),
                    solver.getOrientationError());
        }
        out.println(text);
        out.flush();
    }
}
