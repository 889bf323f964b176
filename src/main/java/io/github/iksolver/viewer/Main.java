package io.github.iksolver.viewer;

import io.github.iksolver.math.Point3Df;

import java.awt.GraphicsEnvironment;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.Locale;

/**
 * Starts the viewer: a window where there is a display; otherwise, or when asked, it renders the
 * demo to an image file and prints where.
 *
 * <pre>
 * java -jar iksolver.jar                       a window (or, without a display, iksolver-demo.png)
 * java -jar iksolver.jar --png FILE            one frame
 * java -jar iksolver.jar --gif FILE --frames N the arm moving, one step a frame
 * ... --target x,y,z                           the target first (a PNG then shows the arm come to rest)
 * </pre>
 */
public final class Main {
    static final String HEADLESS_FILE = "iksolver-demo.png";
    static final int DEFAULT_FRAMES = 60;
    private static final int FRAME_MILLIS = 40;
    private static final int SETTLE_STEPS = 2000;

    private Main() {
    }

    /**
     * Runs the viewer.
     *
     * @param args see the class description
     */
    public static void main(String[] args) {
        Options options;
        try {
            options = Options.parse(args);
        } catch (IllegalArgumentException e) {
            System.err.println("iksolver: " + e.getMessage());
            System.err.println(Options.USAGE);
            System.exit(2);
            return;
        }
        if (options.help()) {
            System.out.println(Options.USAGE);
            return;
        }
        try {
            run(options, System.out);
        } catch (IOException e) {
            System.err.println("iksolver: " + e.getMessage());
            System.exit(1);
        }
    }

    static void run(Options options, PrintStream out) throws IOException {
        DemoScene scene = new DemoScene();
        if (options.target() != null) {
            scene.setTarget(options.target());
        }
        if (options.gif() != null) {
            Path file = recordGif(scene, options.gif(), options.frames());
            out.println("Recorded " + options.frames() + " frames of the arm moving to " + file);
        } else if (options.png() != null) {
            Path file = renderPng(scene, options.png(), options.target() != null);
            out.println("Rendered the demo to " + file);
        } else if (GraphicsEnvironment.isHeadless()) {
            Path file = renderPng(scene, Path.of(HEADLESS_FILE), true);
            out.println("No display: rendered the demo, the arm at rest at its target, to " + file);
            out.printf(Locale.ROOT, "Target %s, end effector %s, error %.2e%n", options.target() == null
                    ? DemoScene.DEFAULT_TARGET : options.target(), scene.arm().getEndEffectorPos(), scene.arm().getError());
        } else {
            ViewerWindow.open(scene);
        }
    }

    static Path renderPng(DemoScene scene, Path file, boolean settleFirst) throws IOException {
        if (settleFirst) {
            scene.settle(SETTLE_STEPS);
        }
        scene.render().savePng(file);
        return file.toAbsolutePath();
    }

    static Path recordGif(DemoScene scene, Path file, int frames) throws IOException {
        try (AnimatedGif gif = new AnimatedGif(file, FRAME_MILLIS)) {
            for (int frame = 0; frame < frames; frame++) {
                gif.add(scene.render().toImage());
                scene.step();
            }
        }
        return file.toAbsolutePath();
    }

    /** The command line. */
    record Options(Path png, Path gif, int frames, Point3Df target, boolean help) {
        static final String USAGE = String.join("\n",
                "usage: java -jar iksolver.jar [--png FILE | --gif FILE [--frames N]] [--target x,y,z]",
                "  (no options)    open the viewer window; without a display, render " + HEADLESS_FILE,
                "  --png FILE      render one frame of the demo to a PNG",
                "  --gif FILE      record the arm moving as an animated GIF, one step a frame",
                "  --frames N      how many frames the GIF has (default " + DEFAULT_FRAMES + ")",
                "  --target x,y,z  set the target first; a PNG then shows the arm after it came to rest");

        static Options parse(String[] args) {
            Path png = null;
            Path gif = null;
            Integer frames = null;
            Point3Df target = null;
            for (int i = 0; i < args.length; i++) {
                String option = args[i];
                if (option.equals("--help") || option.equals("-h")) {
                    return new Options(null, null, DEFAULT_FRAMES, null, true);
                }
                if (i + 1 >= args.length) {
                    throw new IllegalArgumentException(option.startsWith("--") ? option + " needs a value"
                            : "unknown argument " + option);
                }
                String value = args[++i];
                switch (option) {
                    case "--png" -> png = Path.of(value);
                    case "--gif" -> gif = Path.of(value);
                    case "--frames" -> frames = frames(value);
                    case "--target" -> target = point(value);
                    default -> throw new IllegalArgumentException("unknown option " + option);
                }
            }
            if (png != null && gif != null) {
                throw new IllegalArgumentException("--png and --gif do not go together");
            }
            if (frames != null && gif == null) {
                throw new IllegalArgumentException("--frames goes with --gif");
            }
            return new Options(png, gif, frames == null ? DEFAULT_FRAMES : frames, target, false);
        }

        private static int frames(String value) {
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
            try {
                return Point3Df.of(Double.parseDouble(parts[0].trim()), Double.parseDouble(parts[1].trim()),
                        Double.parseDouble(parts[2].trim()));
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("--target takes three numbers, was " + value, e);
            }
        }
    }
}
