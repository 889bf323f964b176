package io.github.iksolver.cli;

import io.github.iksolver.ik.Goal;
import io.github.iksolver.ik.IkSolver;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.testing.ChildJvm;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The command-line solver, checked by forward kinematics of what it prints. */
class SolveCommandTest {
    @TempDir
    Path folder;

    private static final String[] UR5 = {"--urdf", Robots.urdf("ur5").toString(), "--base", "base_link", "--tip",
            "ee_link"};

    /** Runs the command; returns {status, standard output, standard error}. */
    private static String[] run(String input, String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int status = SolveCommand.run(args, new ByteArrayInputStream(input.getBytes(StandardCharsets.UTF_8)),
                new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        return new String[] {Integer.toString(status), out.toString(StandardCharsets.UTF_8),
                err.toString(StandardCharsets.UTF_8)};
    }

    private static String[] with(String[] first, String... more) {
        String[] all = new String[first.length + more.length];
        System.arraycopy(first, 0, all, 0, first.length);
        System.arraycopy(more, 0, all, first.length, more.length);
        return all;
    }

    /** The values of a text answer, in order, checking the names are the URDF's joints. */
    private static double[] values(String line, JointSystem robot) {
        String[] words = line.trim().split(" ");
        double[] values = new double[robot.getNumJoints()];
        for (int j = 0; j < values.length; j++) {
            String[] pair = words[1 + j].split("=");
            assertEquals(robot.get(j).getName(), pair[0], "in the URDF's joint order");
            values[j] = Double.parseDouble(pair[1]);
        }
        return values;
    }

    private static String pose(double[] values, IkSolver solver) {
        Point3Df p = solver.getEndEffectorPos(values);
        Quaternion q = solver.getEndEffectorOrientation(values);
        return String.format(Locale.ROOT, "%s,%s,%s,%s,%s,%s,%s", p.getX(), p.getY(), p.getZ(), q.getW(), q.getX(),
                q.getY(), q.getZ());
    }

    @Test
    void severalTipsTakeAGoalEachOnTheCommandLineAndInABatch() {
        JointSystem robot = Robots.twoArms();
        IkSolver solver = robot.newSolver();
        double[] truth = Robots.randomValues(new Random(12), solver);
        double[] left = new double[3];
        double[] right = new double[3];
        double[] rightTurn = new double[4];
        solver.getEndEffectorPosition(truth, 0, left);
        solver.getEndEffectorPosition(truth, 1, right);
        solver.getEndEffectorOrientation(truth, 1, rightTurn);
        String leftGoal = String.format(Locale.ROOT, "%s,%s,%s", left[0], left[1], left[2]);
        String rightGoal = String.format(Locale.ROOT, "%s,%s,%s,%s,%s,%s,%s", right[0], right[1], right[2],
                rightTurn[0], rightTurn[1], rightTurn[2], rightTurn[3]);
        String[] arms = {"--urdf", Robots.urdf("two_arms").toString(), "--base", "base"};
        String[] both = with(arms, "--tip", "left_hand", "--position", leftGoal, "--tip", "right_hand", "--pose",
                rightGoal);
        String[] result = run("", both);
        assertEquals("0", result[0], result[2]);
        assertTrue(result[1].startsWith("SOLVED "), result[1]);
        double[] answer = values(result[1], robot);
        double[] reached = new double[3];
        solver.getEndEffectorPosition(answer, 0, reached);
        assertEquals(left[0], reached[0], 2e-5);
        solver.getEndEffectorPosition(answer, 1, reached);
        assertEquals(right[2], reached[2], 2e-5);
        // A batch: each line names its tips' goals; a tip without one is free.
        String batch = "--tip left_hand --position " + leftGoal + " --tip right_hand --pose " + rightGoal + "\n"
                + "--tip right_hand --pose " + rightGoal + "\n"
                + "--position " + leftGoal + "\n"
                + "--tip elbow --position " + leftGoal + "\n";
        String[] lines = run(batch, with(arms, "--tip", "left_hand", "--tip", "right_hand", "--batch", "-"))[1]
                .split("\n");
        assertEquals(4, lines.length, String.join("\n", lines));
        assertTrue(lines[0].startsWith("SOLVED ") && lines[1].startsWith("SOLVED "), lines[0] + "\n" + lines[1]);
        assertTrue(lines[2].startsWith("ERROR line=3") && lines[2].contains("--tip NAME"), lines[2]);
        assertTrue(lines[3].startsWith("ERROR line=4") && lines[3].contains("not one of the robot's tips"), lines[3]);
    }

    @Test
    void aPoseGivenInDoubleIsMetInDoubleNotRoundedToFloat() {
        JointSystem robot = Robots.ur5();
        IkSolver solver = robot.newSolver();
        double[] truth = Robots.randomValues(new Random(9), solver);
        double[] p = new double[3];
        double[] q = new double[4];
        solver.getEndEffectorPosition(truth, 0, p);
        solver.getEndEffectorOrientation(truth, 0, q);
        String pose = String.format(Locale.ROOT, "%s,%s,%s,%s,%s,%s,%s", p[0], p[1], p[2], q[0], q[1], q[2], q[3]);
        String[] result = run("", with(UR5, "--pose", pose, "--tolerance", "1e-11,1e-10"));
        assertEquals("0", result[0], result[2]);
        double[] reached = new double[3];
        solver.getEndEffectorPosition(values(result[1], robot), 0, reached);
        double off = Math.sqrt(Math.pow(reached[0] - p[0], 2) + Math.pow(reached[1] - p[1], 2)
                + Math.pow(reached[2] - p[2], 2));
        // A float target would lie ~1e-8 away from the pose given; the answer is within the tolerance asked.
        assertTrue(off <= 1e-11, "the answer lies " + off + " m from the pose given");
    }

    @Test
    void onAFloatingBaseAPoseBeyondTheArmsReachIsReachedByMovingTheBase() throws Exception {
        String[] far = {"--position", "3,-2,1.5"};
        String[] fixed = run("", with(UR5, far));
        assertTrue(fixed[1].startsWith("BEST_EFFORT "), fixed[1]);
        String[] floating = run("", with(with(UR5, "--floating"), far));
        assertEquals("0", floating[0], floating[2]);
        String line = floating[1].trim();
        assertTrue(line.startsWith("SOLVED floating_base_x="), line);
        JointSystem robot = JointSystem.fromUrdf(Robots.urdf("ur5"), io.github.iksolver.ik.RobotBase.FLOATING,
                "base_link", "ee_link");
        double[] answer = values(line, robot);
        robot.setJointValues(answer);
        assertTrue(robot.getEndEffectorPos().distance(new io.github.iksolver.math.Point3Df(3, -2, 1.5f)) < 1e-4, line);
    }

    @Test
    void aPoseIsSolvedAndTheAnswerReachesItByForwardKinematics() {
        JointSystem robot = Robots.ur5();
        IkSolver solver = robot.newSolver();
        double[] truth = Robots.randomValues(new Random(4), solver);
        String[] result = run("", with(UR5, "--pose", pose(truth, solver)));
        assertEquals("0", result[0], result[2]);
        String line = result[1].trim();
        assertTrue(line.startsWith("SOLVED "), line);
        double[] answer = values(line, robot);
        robot.setJointValues(answer);
        assertTrue(robot.getEndEffectorPos().distance(solver.getEndEffectorPos(truth)) < 1e-4, line);
        assertTrue(robot.getEndEffectorOrientation().angleTo(solver.getEndEffectorOrientation(truth)) < 1e-3, line);
        assertTrue(line.contains(" position_error=") && line.contains(" orientation_error="), line);

        String json = run("", with(UR5, "--pose", pose(truth, solver), "--json"))[1].trim();
        assertTrue(json.startsWith("{\"status\":\"SOLVED\",\"joints\":{\"shoulder_pan_joint\":"), json);
        assertTrue(json.contains("\"values\":[" + answer[0] + ","), "the same answer as the text: " + json);
        assertTrue(json.endsWith("}") && json.contains("\"orientation_error\":"), json);
    }

    @Test
    void aGazePointsTheTipsAxisAtThePointAndIsRefusedWithoutAnAxis() {
        JointSystem robot = Robots.ur5();
        IkSolver solver = robot.newSolver();
        double[] target = {0.9, -1.2, 0.4};
        double[] axis = {0, 0.6, 0.8};
        String[] result = run("", with(UR5, "--gaze", "0.9,-1.2,0.4,0,0.6,0.8"));
        assertEquals("0", result[0], result[2]);
        String line = result[1].trim();
        assertTrue(line.startsWith("SOLVED ") && line.contains(" position_error=0.0 "), line);
        assertTrue(Robots.gazeAngle(solver, values(line, robot), 0, axis, target) <= 1.000001e-4, line);
        String[] zero = run("", with(UR5, "--gaze", "0.9,-1.2,0.4,0,0,0"));
        assertEquals("2", zero[0]);
        assertTrue(zero[2].contains("--gaze needs a non-zero axis"), zero[2]);
    }

    @Test
    void aBatchAnswersEveryLineInOrderAsSingleSolvesWould() throws Exception {
        IkSolver solver = Robots.ur5().newSolver();
        Random random = new Random(8);
        List<String> goals = new ArrayList<>();
        for (int i = 0; i < 40; i++) {
            double[] values = Robots.randomValues(random, solver);
            String[] pose = pose(values, solver).split(",");
            goals.add(i % 4 == 0 ? "--position " + pose[0] + "," + pose[1] + "," + pose[2] : "--pose "
                    + String.join(",", pose));
        }
        goals.add("--position 5,0,0 --start 0.1,0.2,0.3,0.4,0.5,0.6 --tolerance 1e-6,1e-5");
        Path file = folder.resolve("goals.txt");
        Files.writeString(file, "# goals\n\n" + String.join("\n", goals) + "\n");
        String[] fromFile = run("", with(UR5, "--batch", file.toString(), "--threads", "2"));
        assertEquals("0", fromFile[0], fromFile[2]);
        String[] lines = fromFile[1].split("\n");
        assertEquals(goals.size(), lines.length);
        for (int i = 0; i < goals.size(); i++) {
            String single = run("", with(UR5, goals.get(i).split(" ")))[1].trim();
            assertEquals(single, lines[i], "line " + i + ": the same answer as alone");
        }
        assertTrue(lines[goals.size() - 1].startsWith("BEST_EFFORT "), "out of reach: " + lines[goals.size() - 1]);
        String[] fromInput = run(String.join("\n", goals), with(UR5, "--batch", "-", "--json"));
        assertEquals(goals.size(), fromInput[1].split("\n").length);
    }

    @Test
    void everyErrorIsOneLineAndAHintWithStatusTwo() throws Exception {
        Path bad = folder.resolve("bad.txt");
        Files.writeString(bad, "--position 1,2,3\n");
        String[][] cases = {
            {"--urdf " + folder.resolve("none.urdf"), "no such file"},
            {"--tip nolink", "nolink"},
            {"--position 1,2", "--position takes 3"},
            {"--pose 0,0,0,0,0,0,0", "non-zero quaternion"},
            {"--position 1e9,0,0", "within"},
            {"--position 0.3,0,0.3 --start 1,2", "--start takes 6 values"},
            {"--position 0.3,0,0.3 --colour red", "unknown option --colour"},
            {"--base base_link --position 0.3,0,0.3", "--base is given twice"},
            {"--position 0.3,0,0.3 --tip ee_link", "--tip ee_link is given twice"},
            {"--json --json --position 0.3,0,0.3", "--json is given twice"},
            {"--threads 1 --threads 2 --position 0.3,0,0.3", "--threads is given twice"},
            {"--batch " + bad + " --batch " + bad, "--batch is given twice"},
            {"--position 0.3,0,0.3 --start 0,0,0,0,0,0 --start 0,0,0,0,0,0", "--start is given twice"},
            {"--position 0.3,0,0.3 --tolerance 1,1 --tolerance 1,1", "--tolerance is given twice"},
            {"--position 0.3,0,0.3 --pose 0,0,0,1,0,0,0", "one goal a tip"},
            {"--batch " + bad + " --position 1,2,3", "the goals come from the batch"},
            {"--threads 0 --position 1,2,3", "--threads"},
            {"", "a goal needs"},
        };
        for (String[] c : cases) {
            List<String> args = new ArrayList<>(List.of(UR5));
            if (c[0].startsWith("--urdf") || c[0].startsWith("--tip")) {
                int at = args.indexOf(c[0].split(" ")[0]);
                args.set(at + 1, c[0].split(" ")[1]);
                args.addAll(List.of("--position", "0.3,0,0.3"));
            } else if (!c[0].isEmpty()) {
                args.addAll(List.of(c[0].split(" ")));
            }
            String[] result = run("", args.toArray(new String[0]));
            assertEquals("2", result[0], c[0] + ": " + result[1]);
            String[] lines = result[2].split("\\R");
            assertEquals(2, lines.length, result[2]);
            assertTrue(lines[0].startsWith("iksolver solve: ") && lines[0].contains(c[1]), c[0] + ": " + lines[0]);
            assertEquals(SolveCommand.HINT, lines[1]);
            assertEquals("", result[1], "nothing on standard output");
        }
        assertTrue(run("", "--help")[1].startsWith("usage:"));
    }

    @Test
    void aBatchLineThatCannotBeReadGetsAnErrorLineInItsPlaceAndTheOthersTheirAnswers() throws Exception {
        String good = "--position 0.3,0.1,0.4";
        String[] body = {
            "# line 1 is a comment, line 2 blank",
            "",
            good,
            "--position 1,x,3",
            good + " --start 1,2",
            "--position 0.3,0.1,0.4 --colour red",
            good + " --start 0,0,0,0,0,0 --start 0,0,0,0,0,0",
            "--pose 0.3,0.1,0.4,1,0,0,0",
        };
        Path file = folder.resolve("mixed.txt");
        Files.writeString(file, String.join("\n", body) + "\n");
        String[] result = run("", with(UR5, "--batch", file.toString()));
        assertEquals("1", result[0], "some line was refused: " + result[2]);
        assertEquals("", result[2], "nothing on standard error: each line says its own");
        String[] lines = result[1].split("\n");
        assertEquals(6, lines.length, result[1]);
        String single = run("", with(UR5, good.split(" ")))[1].trim();
        assertEquals(single, lines[0]);
        String[][] expected = {{"4", "--position takes numbers"}, {"5", "--start takes 6 values"},
            {"6", "unknown option --colour"}, {"7", "--start is given twice"}};
        for (int i = 0; i < expected.length; i++) {
            String line = lines[1 + i];
            assertTrue(line.startsWith("ERROR line=" + expected[i][0] + " --batch " + file + " line " + expected[i][0]
                    + ": ")
                    && line.contains(expected[i][1]), line);
        }
        assertTrue(lines[5].startsWith("SOLVED ") || lines[5].startsWith("BEST_EFFORT "), lines[5]);
        String[] json = run(String.join("\n", body), with(UR5, "--batch", "-", "--json"));
        assertEquals("1", json[0]);
        String[] jsonLines = json[1].split("\n");
        assertEquals(6, jsonLines.length);
        assertTrue(jsonLines[1].startsWith("{\"status\":\"ERROR\",\"line\":4,\"error\":\"--batch - line 4: ")
                && jsonLines[1].endsWith("\"}"), jsonLines[1]);
        assertTrue(jsonLines[0].startsWith("{\"status\":\"SOLVED\""), jsonLines[0]);
    }

    @Test
    void aByteThatIsNotUtf8SpoilsOnlyItsOwnLineAndEveryLineEndIsRead() throws Exception {
        String good = "--position 0.3,0.1,0.4";
        java.io.ByteArrayOutputStream bytes = new java.io.ByteArrayOutputStream();
        bytes.writeBytes((good + "\r\n" + good + ",0.5").getBytes(StandardCharsets.US_ASCII));
        bytes.write(0xff);
        bytes.writeBytes(("\r" + good + "\n\n" + good).getBytes(StandardCharsets.US_ASCII));
        Path file = folder.resolve("windows.txt");
        Files.write(file, bytes.toByteArray());
        String[] result = run("", with(UR5, "--batch", file.toString()));
        assertEquals("1", result[0], result[2]);
        String[] lines = result[1].split("\n");
        String single = run("", with(UR5, good.split(" ")))[1].trim();
        assertEquals(4, lines.length, result[1]);
        assertEquals(single, lines[0]);
        assertTrue(lines[1].startsWith("ERROR line=2 ") && lines[1].contains("--position takes"), lines[1]);
        assertEquals(single, lines[2], "line 3, after a lone carriage return");
        assertEquals(single, lines[3], "line 5, after a blank line 4, with no line end of its own");
    }

    @Test
    void aBatchWritesTheSameBytesOnOneThreadOrTwo() throws Exception {
        IkSolver solver = Robots.ur5().newSolver();
        Random random = new Random(12);
        StringBuilder text = new StringBuilder();
        // Three chunks and a part, with a bad line in the second.
        for (int i = 0; i < 3 * BatchRun.CHUNK + 17; i++) {
            text.append(i == BatchRun.CHUNK + 3 ? "--pose 1,2" : "--pose " + pose(Robots.randomValues(random, solver),
                    solver))
                    .append('\n');
        }
        for (boolean json : new boolean[] {false, true}) {
            String[] format = json ? new String[] {"--json"} : new String[0];
            String[] one = run(text.toString(), with(with(UR5, "--batch", "-", "--threads", "1"), format));
            String[] two = run(text.toString(), with(with(UR5, "--batch", "-", "--threads", "2"), format));
            assertEquals("1", one[0]);
            assertEquals(one[1], two[1], "the same bytes, json " + json);
            assertEquals(3 * BatchRun.CHUNK + 17, one[1].split("\n").length);
        }
    }

    @Test
    void theJarsEntryPointRunsTheSolverInAFreshJvm() throws Exception {
        String[] arguments = with(new String[] {"solve"}, with(UR5, "--position", "0.4,0.2,0.3"));
        ChildJvm.Result onClassPath = ChildJvm.run(ChildJvm.onClassPath(List.of(), Launcher.class.getName(),
                arguments));
        assertEquals(0, onClassPath.status(), onClassPath.output());
        assertTrue(onClassPath.output().startsWith("SOLVED shoulder_pan_joint="), onClassPath.output());
        ChildJvm.Result failing = ChildJvm.run(ChildJvm.onClassPath(List.of(), Launcher.class.getName(), "solve",
                "--urdf", "missing.urdf", "--base", "a", "--tip", "b", "--position", "1,2,3"));
        assertEquals(2, failing.status(), failing.output());
    }

    @Test
    void theLibraryRunsFromTheModulePathAsFromTheClassPath() throws Exception {
        String[] arguments = with(new String[] {"solve"}, with(UR5, "--pose", "0.3,-0.2,0.5,0,0.7071068,0.7071068,0"));
        ChildJvm.Result onClassPath = ChildJvm.run(ChildJvm.onClassPath(List.of(), Launcher.class.getName(),
                arguments));
        ChildJvm.Result onModulePath = ChildJvm.run(ChildJvm.onModulePath(Launcher.class.getName(), arguments));
        assertEquals(0, onModulePath.status(), onModulePath.output());
        assertTrue(onModulePath.output().startsWith("SOLVED "), onModulePath.output());
        assertEquals(onClassPath.output(), onModulePath.output(), "the same answer to the bit either way");
        // The jar itself, as mvn package makes it: on the module path, and by java -jar.
        Path jar = ChildJvm.libraryJar(folder);
        List<String> fromJar = new ArrayList<>(List.of(ChildJvm.java(), "-p", jar.toString(), "-m",
                "io.github.iksolver/" + Launcher.class.getName()));
        fromJar.addAll(List.of(arguments));
        assertEquals(onClassPath.output(), ChildJvm.run(fromJar).output(), "the jar on the module path");
        List<String> byJar = new ArrayList<>(List.of(ChildJvm.java(), "-jar", jar.toString()));
        byJar.addAll(List.of(arguments));
        assertEquals(onClassPath.output(), ChildJvm.run(byJar).output(), "java -jar");
    }

    @Test
    void allAnswersEverySolutionFoundNearestTheStartFirstAndNearAnswersTheNearest() {
        JointSystem robot = Robots.ur5();
        IkSolver solver = robot.newSolver();
        double[] truth = Robots.randomValues(new Random(21), solver);
        double[] p = new double[3];
        double[] q = new double[4];
        solver.getEndEffectorPosition(truth, 0, p);
        solver.getEndEffectorOrientation(truth, 0, q);
        String pose = String.format(Locale.ROOT, "%s,%s,%s,%s,%s,%s,%s", p[0], p[1], p[2], q[0], q[1], q[2], q[3]);
        String[] all = run("", with(UR5, "--pose", pose, "--all"));
        assertEquals("0", all[0], all[2]);
        String[] lines = all[1].trim().split("\\R");
        assertEquals(solver.findSolutions(new double[6], Goal.pose(p[0], p[1], p[2], q[0], q[1], q[2], q[3]),
                SolveCommand.MOST_SOLUTIONS).length, lines.length, "the library's set, one line each");
        double previous = -1;
        for (String line : lines) {
            assertTrue(line.startsWith("SOLVED "), line);
            double[] values = values(line, robot);
            double[] reached = new double[3];
            solver.getEndEffectorPosition(values, 0, reached);
            assertTrue(Math.abs(reached[0] - p[0]) + Math.abs(reached[1] - p[1]) + Math.abs(reached[2] - p[2]) < 3e-5);
            double distance = 0;
            for (double v : values) {
                distance += v * v;
            }
            assertTrue(distance >= previous, "nearest the start (zeros) first");
            previous = distance;
        }
        String near = String.format(Locale.ROOT, "%s,%s,%s,%s,%s,%s", truth[0], truth[1], truth[2], truth[3],
                truth[4], truth[5]);
        String[] nearest = run("", with(UR5, "--pose", pose, "--near", near));
        assertEquals("0", nearest[0], nearest[2]);
        assertArrayEquals(truth, values(nearest[1], robot), 1e-6, "near the configuration that made it: itself");
        String[] refused = run("", with(UR5, "--pose", pose, "--near", near, "--start", near));
        assertEquals("2", refused[0]);
        assertTrue(refused[2].contains("--near and --start"), refused[2]);
    }

    @Test
    void aPathIsAnsweredPoseByPoseAndAStopIsItsLastLineAndExitStatusOne() {
        JointSystem robot = Robots.ur5();
        IkSolver solver = robot.newSolver();
        String waypoints = "--pose 0.4,0.2,0.5,0,1,0,0\n# the second\n--pose 0.4,-0.1,0.45,0,1,0,0\n";
        String[] result = run(waypoints, with(UR5, "--path", "-", "--step", "0.005,0.05"));
        assertEquals("0", result[0], result[2]);
        String[] lines = result[1].trim().split("\\R");
        assertTrue(lines.length > 50, "interpolated every 5 mm: " + lines.length);
        double[] previous = null;
        for (String line : lines) {
            assertTrue(line.startsWith("SOLVED "), line);
            double[] values = values(line, robot);
            if (previous != null) {
                for (int j = 0; j < values.length; j++) {
                    assertTrue(Math.abs(values[j] - previous[j]) <= 0.1, "no joint moves more than the bound");
                }
            }
            previous = values;
        }
        double[] end = new double[3];
        solver.getEndEffectorPosition(previous, 0, end);
        assertEquals(-0.1, end[1], 1e-4, "the path ends at the last waypoint");
        String[] coarse = run(waypoints, with(UR5, "--path", "-", "--step", "0.05,0.1"));
        assertEquals("1", coarse[0], "a path that had to stop");
        assertTrue(coarse[1].trim().endsWith("STOPPED pose=1 reason=JOINT_JUMP"), coarse[1]);
        String[] refused = run(waypoints, with(UR5, "--path", "-", "--pose", "0.4,0.2,0.5,0,1,0,0"));
        assertEquals("2", refused[0]);
        assertTrue(refused[2].contains("the waypoints come from the path"), refused[2]);
    }
}
