package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.StepStatus;
import io.github.iksolver.math.Point3Df;

import java.awt.GraphicsEnvironment;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.NoSuchFileException;
import java.nio.file.NotDirectoryException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;

/**
 * The viewer's command line, behind {@link io.github.iksolver.viewer.Main}: the demo (a window, or
 * an image file where there is no display) or, with {@code --urdf}, a robot; the options are
 * documented there.
 */
public final class ViewerCommand {
    static final String HEADLESS_FILE = "iksolver-demo.png";
    /** The most frames of a GIF by default: 24 seconds. */
    static final int DEFAULT_FRAMES = 600;
    private static final int SETTLE_STEPS = 2000;
    /**
     * The farthest target the command line takes in each coordinate: far beyond the arm, still in the view that fits
     * it.
     */
    static final double MAX_TARGET = 100;

    private ViewerCommand() {
    }

    /** The one-line hint after an error. */
    static final String HINT = "Run with --help for the usage.";

    /** Runs the command line; returns the exit status. */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        if (RobotOptions.isRobot(args)) {
            return runRobot(args, out, err);
        }
        Options options;
        try {
            options = Options.parse(args);
        } catch (IllegalArgumentException e) {
            return fail(err, e.getMessage());
        }
        if (options.help()) {
            out.println(Options.USAGE);
            return 0;
        }
        String option = options.gif() != null ? "--gif" : options.png() != null ? "--png" : "the demo image";
        Path file = options.gif() != null ? options.gif() : options.png() != null ? options.png()
                : Path.of(HEADLESS_FILE);
        try {
            run(options, out);
            return 0;
        } catch (IOException e) {
            return fail(err, option + " " + file + ": " + describe(e));
        }
    }

    private static int runRobot(String[] args, PrintStream out, PrintStream err) {
        if (List.of(args).contains("--help") || List.of(args).contains("-h")) {
            out.println(RobotOptions.USAGE);
            return 0;
        }
        try {
            RobotMain.run(RobotOptions.parse(args), out, err);
            return 0;
        } catch (IllegalArgumentException | IOException e) {
            return fail(err, e.getMessage());
        }
    }

    private static int fail(PrintStream err, String problem) {
        err.println("iksolver: " + problem);
        err.println(HINT);
        return 2;
    }

    /** What went wrong with a file, in a few words. */
    static String describe(IOException e) {
        if (e instanceof FileSystemException failure) {
            if (failure.getReason() != null) {
                return failure.getReason();
            }
            if (e instanceof AccessDeniedException) {
                return "permission denied";
            }
            if (e instanceof NoSuchFileException) {
                return "no such file or folder: " + failure.getFile();
            }
            if (e instanceof NotDirectoryException) {
                return "not a folder: " + failure.getFile();
            }
        }
        return e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
    }

    public static void run(Options options, PrintStream out) throws IOException {
        DemoScene scene = new DemoScene();
        if (options.target() != null) {
            scene.setTarget(options.target());
        }
        if (options.gif() != null) {
            int frames = SceneImages.gif(scene, options.gif(), options.frames(), options.hud());
            out.println("Recorded " + frames + " frames of the arm moving to " + options.gif().toAbsolutePath());
        } else if (options.png() != null) {
            Path file = renderPng(scene, options.png(), options.target() != null, options.hud());
            out.println("Rendered the demo to " + file);
        } else if (GraphicsEnvironment.isHeadless()) {
            Path file = renderPng(scene, Path.of(HEADLESS_FILE), true, options.hud());
            out.println("No display: rendered the demo, the arm at rest at its target, to " + file);
        } else {
            ViewerWindow.open(scene);
            return;
        }
        out.println(report(scene));
    }

    /** One line: the target, whether it was reached, and the final error. */
    static String report(DemoScene scene) {
        JointSystem arm = scene.arm();
        String outcome = scene.reached() ? "reached" : scene.status() == StepStatus.UNREACHABLE
                ? "not reached: out of reach, the arm rests at the closest pose" : "not reached yet";
        return String.format(Locale.ROOT, "Target %s %s; end effector %s, error %.2e", scene.target(), outcome,
                arm.getEndEffectorPos(), arm.getError());
    }

    static Path renderPng(DemoScene scene, Path file, boolean settleFirst, boolean hud) throws IOException {
        if (settleFirst) {
            scene.settle(SETTLE_STEPS);
        }
        return SceneImages.png(scene, file, hud);
    }

    /** The command line. */
    record Options(Path png, Path gif, int frames, Point3Df target, boolean hud, boolean help) {
        static final String USAGE = String.join("\n",
                "usage: java -jar iksolver.jar [--png FILE | --gif FILE [--frames N]] [--target x,y,z] [--hud]",
                "  (no options)    open the viewer window; without a display, render " + HEADLESS_FILE,
                "  --png FILE      render one frame of the demo to a PNG",
                "  --gif FILE      record the arm moving as an animated GIF, one step a frame, until a second after it "
                        + "rests",
                "  --frames N      the most frames the GIF has (default " + DEFAULT_FRAMES + ")",
                "  --target x,y,z  set the target first; a PNG then shows the arm after it came to rest",
                "  --hud           draw the heads-up display (target, error, joint angles, status) into the image;",
                "                  the window always shows it",
                "java -jar iksolver.jar --urdf FILE ...  a URDF robot in the viewer (--urdf FILE --help for its "
                        + "options)",
                "java -jar iksolver.jar solve --help   the command-line solver for URDF robots");

        static Options parse(String[] args) {
            Path png = null;
            Path gif = null;
            Integer frames = null;
            Point3Df target = null;
            boolean hud = false;
            java.util.Set<String> given = new java.util.HashSet<>();
            for (int i = 0; i < args.length; i++) {
                String option = args[i];
                if (option.equals("--help") || option.equals("-h")) {
                    return new Options(null, null, DEFAULT_FRAMES, null, false, true);
                }
                once(given, option);
                if (option.equals("--hud")) {
                    hud = true;
                    continue;
                }
                if (!List.of("--png", "--gif", "--frames", "--target").contains(option)) {
                    throw new IllegalArgumentException("unknown option " + option);
                }
                if (i + 1 >= args.length) {
                    throw new IllegalArgumentException(option + " needs a value");
                }
                String value = args[++i];
                switch (option) {
                    case "--png" -> png = Path.of(value);
                    case "--gif" -> gif = Path.of(value);
                    case "--frames" -> frames = frames(value);
                    default -> target = point(value);
                }
            }
            if (png != null && gif != null) {
                throw new IllegalArgumentException("--png and --gif do not go together");
            }
            if (frames != null && gif == null) {
                throw new IllegalArgumentException("--frames goes with --gif");
            }
            return new Options(png, gif, frames == null ? DEFAULT_FRAMES : frames, target, hud, false);
        }
        /**
         * Refuses an option given a second time, as the {@code solve} command does: none takes the last of several.
         *
         * @param given the options given so far, to which {@code option} is added
         */
        static void once(java.util.Set<String> given, String option) {
            if (!given.add(option)) {
                throw new IllegalArgumentException(option + " is given twice; give it once");
            }
        }

        static int frames(String value) {
            try {
                int frames = Integer.parseInt(value);
                if (frames < 1 || frames > 10_000) {
                    throw new IllegalArgumentException("--frames takes 1 to 10000, was " + value);
                }
                return frames;
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("--frames takes a whole number, was " + value, e);
            }
        }

        private static Point3Df point(String value) {
            String[] parts = value.split(",");
            if (parts.length != 3) {
                throw new IllegalArgumentException("--target takes x,y,z, was " + value);
            }
            double[] xyz = new double[3];
            for (int i = 0; i < 3; i++) {
                try {
                    xyz[i] = Double.parseDouble(parts[i].trim());
                } catch (NumberFormatException e) {
                    throw new IllegalArgumentException("--target takes three numbers x,y,z, was " + value, e);
                }
                if (!(Math.abs(xyz[i]) <= MAX_TARGET)) {
                    throw new IllegalArgumentException("--target takes finite numbers within ±" + MAX_TARGET + ", was "
                            + value);
                }
            }
            return Point3Df.of(xyz[0], xyz[1], xyz[2]);
        }
    }
}
