package io.github.iksolver.cli;

import io.github.iksolver.engine.numbers.ShortestDecimal;
import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.ik.JointSystem;

import java.io.PrintStream;
import java.util.Arrays;
import java.util.List;

/**
 * {@code fk}: forward kinematics from the command line. Joint values in (the URDF's joint order,
 * radians or metres), each tip's pose out: its position and its orientation as a unit quaternion
 * {@code w} first, in the base link's frame, in double precision, one line a tip in the order
 * named (text, or one JSON object a line with {@code --json}). Errors as {@code solve}'s: one
 * line and a hint, exit status 2.
 */
final class ForwardCommand {
    /** The command's name, the first argument. */
    static final String NAME = "fk";
    static final String HINT = "Run java -jar iksolver.jar fk --help for the usage.";
    static final String USAGE = String.join("\n",
            "usage: java -jar iksolver.jar fk --urdf FILE --base LINK --tip LINK [--tip LINK ...] --joints v1,... "
                    + "[--json]",
            "  --joints v1,...  one value per joint, in the URDF's joint order (radians, metres for prismatic ones)",
            "  --tip LINK       a link whose pose to print; give it once per link",
            "  --floating       " + RobotFile.FLOATING_MEANS,
            "  --json           one JSON object a tip: {\"tip\":...,\"position\":[x,y,z],\"orientation\":[w,x,y,z]}",
            "A line a tip: its name, then x= y= z= (metres) and qw= qx= qy= qz= (a unit quaternion), in the base's "
                    + "frame.",
            "Exit status: 0, or 2 for a usage error.");

    private ForwardCommand() {
    }

    /** What the command line said. */
    private record Options(RobotFile robot, double[] joints, boolean json) {
    }

    /**
     * Runs the command.
     *
     * @return the exit status: 0, or 2 after a one-line error and a one-line hint on {@code err}
     */
    static int run(String[] args, PrintStream out, PrintStream err) {
        if (Arrays.asList(args).contains("--help") || Arrays.asList(args).contains("-h")) {
            out.println(USAGE);
            return 0;
        }
        try {
            Options options = parse(args);
            JointSystem robot = options.robot.load();
            List<String> tips = options.robot.tips();
            IkSolver solver = robot.newSolver();
            if (options.joints.length != solver.getNumJoints()) {
                throw new UsageException("--joints takes " + solver.getNumJoints() + " values (one per joint), had "
                        + options.joints.length);
            }
            double[] position = new double[3];
            double[] quaternion = new double[4];
            StringBuilder text = new StringBuilder();
            for (int k = 0; k < tips.size(); k++) {
                solver.getEndEffectorPosition(options.joints, k, position);
                solver.getEndEffectorOrientation(options.joints, k, quaternion);
                write(text, options.json, tips.get(k), position, quaternion);
                text.append('\n');
            }
            out.print(text);
            out.flush();
            return 0;
        } catch (UsageException e) {
            err.println("iksolver fk: " + e.getMessage());
            err.println(HINT);
            return 2;
        }
    }

    private static void write(StringBuilder out, boolean json, String tip, double[] position, double[] quaternion) {
        if (json) {
            out.append("{\"tip\":").append(Answers.name(tip, true)).append(",\"position\":");
            Answers.list(out, position);
            out.append(",\"orientation\":");
            Answers.list(out, quaternion);
            out.append('}');
            return;
        }
        out.append(Answers.name(tip, false));
        String[] names = {" x=", " y=", " z=", " qw=", " qx=", " qy=", " qz="};
        for (int i = 0; i < names.length; i++) {
            ShortestDecimal.append(out.append(names[i]), i < 3 ? position[i] : quaternion[i - 3]);
        }
    }

    private static Options parse(String[] args) throws UsageException {
        RobotFile robot = new RobotFile();
        double[] joints = null;
        boolean json = false;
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
            boolean robotOption = RobotFile.OPTIONS.contains(option);
            if (!robotOption && !option.equals("--joints")) {
                throw new UsageException("unknown option " + option);
            }
            if (i + 1 >= args.length) {
                throw new UsageException(option + " needs a value");
            }
            String value = args[++i];
            if (robotOption) {
                robot.take(option, value);
            } else {
                UsageException.once(joints != null, option);
                joints = GoalLine.numbers(option, value, -1, Double.MAX_VALUE);
            }
        }
        if (!robot.complete() || joints == null) {
            throw new UsageException("--urdf FILE, --base LINK, --tip LINK and --joints v1,... are all needed");
        }
        return new Options(robot, joints, json);
    }
}
