package io.github.iksolver.viewer.app;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The viewer's command line for a URDF robot ({@code --urdf FILE ...}).
 *
 * @param urdf the robot description
 * @param base the base link, or null for the root link
 * @param tips the tip links, in order; empty for every leaf below the base
 * @param packagePath folders to look for {@code package://} packages in, besides upward from the URDF
 * @param collision whether to draw every link's collision geometry instead of its visual
 * @param png the image to render, or null
 * @param gif the animation to record, or null
 * @param frames the most frames of the animation
 * @param poses target poses of the first effectors, in order, each {x, y, z, qw, qx, qy, qz}
 * @param joints joint values to show (radians, metres), or null
 * @param hud whether to draw the heads-up display into an image
 * @param floating whether the base floats ({@code RobotBase.FLOATING}) and moves with the joints
 * @param hold the tips held as contacts where they stand
 * @param balance whether to keep the centre of mass over the held tips
 * @param foot each held tip's rectangle on the ground, length (x) and width (y) in metres; 0, 0 for a point
 */
public record RobotOptions(Path urdf, String base, List<String> tips, List<Path> packagePath, boolean collision,
        Path png, Path gif, int frames, List<double[]> poses, double[] joints, boolean hud, boolean floating,
        List<String> hold, boolean balance, double[] foot) {
    static final String USAGE = String.join("\n",
            "usage: java -jar iksolver.jar --urdf FILE [--base LINK] [--tip LINK]... [--package-path DIR]... "
                    + "[--collision]",
            "                              [--png FILE | --gif FILE [--frames N]] [--pose x,y,z,qw,qx,qy,qz]... "
                    + "[--joints v1,v2,...] [--hud]",
            "  --urdf FILE          a URDF robot: every link drawn with its OBJ and STL meshes, boxes, cylinders and "
                    + "spheres",
            "  --base LINK          the link the robot stands on (default: the root link)",
            "  --tip LINK           an end effector, with a handle to drag; repeat for several (default: every leaf)",
            "  --package-path DIR   a folder holding the packages package://NAME/... names (besides upward from FILE);",
            "                       repeat, or separate folders with '" + java.io.File.pathSeparator + "'",
            "  --collision          draw the collision geometry of every link instead of its visual",
            "  --png FILE           render one image; --gif FILE records the robot moving to its pose",
            "  --pose x,y,z,qw,qx,qy,qz   a target pose (metres, a unit quaternion w first) for the first tip, then "
                    + "the next",
            "  --joints v1,v2,...   the joint values to show, in radians (metres for prismatic joints), in the URDF's "
                    + "order",
            "  --hud                draw the heads-up display into the image",
            "  --floating           the base floats and moves with the joints (a humanoid, a legged robot)",
            "  --hold LINK          a tip held as a contact where it stands (a sole, a foot); repeat for several",
            "  --balance            keep the centre of mass over the held tips (drawn, with the support polygon)",
            "  --foot L,W           each held tip's rectangle on the ground for --balance, metres (default: where",
            "                       the shapes drawn for its body touch the ground; its point if they draw nothing)",
            "Without --png or --gif: the window (drag a red handle to move a target, Shift-drag to turn it); without a",
            "display, the robot is rendered to " + RobotMain.HEADLESS_FILE + ".");

    /** The options that may be given more than once, each adding one more; every other is given once. */
    private static final List<String> REPEATABLE = List.of("--tip", "--package-path", "--pose", "--hold");

    private static final List<String> VALUED = List.of("--urdf", "--base", "--tip", "--package-path", "--png", "--gif",
            "--frames", "--pose", "--joints", "--hold", "--foot");

    /** @return whether a command line is the robot viewer's: it names a URDF */
    static boolean isRobot(String[] args) {
        return List.of(args).contains("--urdf");
    }

    static RobotOptions parse(String[] args) {
        Path urdf = null;
        String base = null;
        List<String> tips = new ArrayList<>();
        List<Path> packagePath = new ArrayList<>();
        boolean collision = false;
        boolean hud = false;
        boolean floating = false;
        boolean balance = false;
        List<String> hold = new ArrayList<>();
        double[] foot = new double[2];
        Path png = null;
        Path gif = null;
        Integer frames = null;
        List<double[]> poses = new ArrayList<>();
        double[] joints = null;
        java.util.Set<String> given = new java.util.HashSet<>();
        for (int i = 0; i < args.length; i++) {
            String option = args[i];
            if (!REPEATABLE.contains(option)) {
                ViewerCommand.Options.once(given, option);
            }
            if (option.equals("--collision")) {
                collision = true;
                continue;
            }
            if (option.equals("--hud")) {
                hud = true;
                continue;
            }
            if (option.equals("--floating")) {
                floating = true;
                continue;
            }
            if (option.equals("--balance")) {
                balance = true;
                continue;
            }
            if (!VALUED.contains(option)) {
                throw new IllegalArgumentException("unknown option " + option);
            }
            if (i + 1 >= args.length) {
                throw new IllegalArgumentException(option + " needs a value");
            }
            String value = args[++i];
            switch (option) {
                case "--urdf" -> urdf = Path.of(value);
                case "--base" -> base = value;
                case "--tip" -> tips.add(value);
                case "--package-path" -> {
                    for (String folder : value.split(java.util.regex.Pattern.quote(java.io.File.pathSeparator))) {
                        if (!folder.isEmpty()) {
                            packagePath.add(Path.of(folder));
                        }
                    }
                }
                case "--png" -> png = Path.of(value);
                case "--gif" -> gif = Path.of(value);
                case "--frames" -> frames = ViewerCommand.Options.frames(value);
                case "--pose" -> poses.add(pose(value));
                case "--hold" -> hold.add(value);
                case "--foot" -> foot = footSize(value);
                default -> joints = numbers(option, value, -1, "v1,v2,...");
            }
        }
        if (urdf == null) {
            throw new IllegalArgumentException("--urdf needs a file");
        }
        if (png != null && gif != null) {
            throw new IllegalArgumentException("--png and --gif do not go together");
        }
        if (frames != null && gif == null) {
            throw new IllegalArgumentException("--frames goes with --gif");
        }
        if (balance && hold.isEmpty()) {
            throw new IllegalArgumentException("--balance needs the contacts to stand on: give --hold LINK");
        }
        return new RobotOptions(urdf, base, List.copyOf(tips), List.copyOf(packagePath), collision, png, gif,
                frames == null ? ViewerCommand.DEFAULT_FRAMES : frames, List.copyOf(poses), joints, hud, floating,
                List.copyOf(hold), balance, foot);
    }

    /** A foot's length and width, two numbers from 0 to a kilometre. */
    private static double[] footSize(String value) {
        double[] size = numbers("--foot", value, 2, "L,W");
        for (double side : size) {
            if (side < 0 || side > 1000) {
                throw new IllegalArgumentException("--foot takes a length and a width from 0 to 1000 m, was " + value);
            }
        }
        return size;
    }

    /**
     * A pose's seven numbers, its quaternion normalised; refused if it is not seven finite numbers or the quaternion is
     * zero.
     */
    private static double[] pose(String value) {
        double[] pose = numbers("--pose", value, 7, "x,y,z,qw,qx,qy,qz");
        double norm = Math.sqrt(pose[3] * pose[3] + pose[4] * pose[4] + pose[5] * pose[5] + pose[6] * pose[6]);
        if (!(norm > 1e-9)) {
            throw new IllegalArgumentException("--pose needs a non-zero quaternion qw,qx,qy,qz, was " + value);
        }
        for (int i = 3; i < 7; i++) {
            pose[i] /= norm;
        }
        for (int i = 0; i < 3; i++) {
            if (!(Math.abs(pose[i]) <= ViewerCommand.MAX_TARGET)) {
                throw new IllegalArgumentException("--pose takes a position within ±" + ViewerCommand.MAX_TARGET
                        + ", was " + value);
            }
        }
        return pose;
    }

    private static double[] numbers(String option, String value, int count, String form) {
        String[] parts = value.split(",", -1);
        if (count >= 0 && parts.length != count) {
            throw new IllegalArgumentException(option + " takes " + form + ", was " + value);
        }
        double[] numbers = new double[parts.length];
        for (int i = 0; i < parts.length; i++) {
            try {
                numbers[i] = Double.parseDouble(parts[i].trim());
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException(option + " takes numbers " + form + ", was " + value, e);
            }
            if (!Double.isFinite(numbers[i])) {
                throw new IllegalArgumentException(option + " takes finite numbers, was " + value);
            }
        }
        return numbers;
    }

    static Point3Df position(double[] pose) {
        return Point3Df.of(pose[0], pose[1], pose[2]);
    }

    static Quaternion orientation(double[] pose) {
        return new Quaternion((float) pose[3], (float) pose[4], (float) pose[5], (float) pose[6]);
    }
}
