package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.RobotBase;

import java.awt.GraphicsEnvironment;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The viewer for a URDF robot (see {@link RobotOptions#USAGE}): a window, or an image of the
 * robot at a pose or joint configuration, or an animation of it moving to the pose. Every
 * problem with the robot's shapes is printed once as a warning line; the rest is drawn.
 */
public final class RobotMain {
    static final String HEADLESS_FILE = "iksolver-robot.png";
    private static final int SETTLE_STEPS = 3000;

    private RobotMain() {
    }

    /**
     * @throws IOException if the URDF cannot be read or the image written
     * @throws IllegalArgumentException if an option does not fit the robot (a link, the joint values)
     */
    static void run(RobotOptions options, PrintStream out, PrintStream err) throws IOException {
        RobotScene scene;
        try {
            scene = RobotScene.load(options.urdf(), options.base(), options.tips(), options.packagePath(),
                    options.collision(), options.floating() ? RobotBase.FLOATING : RobotBase.FIXED);
        } catch (IOException e) {
            throw new IOException("--urdf " + options.urdf() + ": " + ViewerCommand.describe(e), e);
        }
        for (String warning : scene.warnings()) {
            err.println("iksolver: warning: " + warning);
        }
        if (options.joints() != null) {
            scene.setJointValues(checkedJoints(scene.system(), options.joints()));
        }
        if (!options.hold().isEmpty()) {
            scene.stand(options.hold(), options.balance(), options.foot()[0], options.foot()[1]);
        }
        if (options.poses().size() > scene.effectorCount()) {
            throw new IllegalArgumentException("--pose is given " + options.poses().size()
                    + " times, but the robot has "
                    + scene.effectorCount() + " tips " + scene.system().getEndEffectorNames());
        }
        for (int k = 0; k < options.poses().size(); k++) {
            double[] pose = options.poses().get(k);
            scene.setPose(k, RobotOptions.position(pose), RobotOptions.orientation(pose));
        }
        boolean posed = !options.poses().isEmpty();
        if (options.gif() != null) {
            int frames;
            try {
                frames = SceneImages.gif(scene, options.gif(), options.frames(), options.hud());
            } catch (IOException e) {
                throw new IOException("--gif " + options.gif() + ": " + ViewerCommand.describe(e), e);
            }
            out.println("Recorded " + frames + " frames of the robot moving to its pose to "
                    + options.gif().toAbsolutePath());
        } else if (options.png() != null || GraphicsEnvironment.isHeadless()) {
            Path file = options.png() != null ? options.png() : Path.of(HEADLESS_FILE);
            if (posed) {
                scene.settle(SETTLE_STEPS);
            }
            Path written;
            try {
                written = SceneImages.png(scene, file, options.hud());
            } catch (IOException e) {
                throw new IOException((options.png() == null ? "the robot image " : "--png ") + file + ": "
                        + ViewerCommand.describe(e), e);
            }
            out.println((options.png() == null ? "No display: rendered the robot to " : "Rendered the robot to ")
                    + written);
        } else {
            RobotWindow.open(scene);
            return;
        }
        for (int k = 0; k < scene.effectorCount(); k++) {
            out.println(scene.goalLine(k).strip());
        }
    }

    /**
     * The values, refused with a message naming the joint if there are not one per joint or one lies outside its
     * limits.
     */
    static double[] checkedJoints(JointSystem system, double[] values) {
        if (values.length != system.getNumJoints()) {
            throw new IllegalArgumentException("--joints takes " + system.getNumJoints() + " values, one per joint "
                    + jointNames(system) + ", was " + values.length);
        }
        for (int i = 0; i < values.length; i++) {
            if (values[i] < system.getMinValue(i) || values[i] > system.getMaxValue(i)) {
                throw new IllegalArgumentException(String.format(Locale.ROOT,
                        "--joints value %d (%s) is %s, outside its limits [%s, %s]", i + 1,
                        system.get(i).getName(), values[i], system.getMinValue(i), system.getMaxValue(i)));
            }
        }
        return values;
    }

    private static List<String> jointNames(JointSystem system) {
        List<String> names = new ArrayList<>();
        for (Bone bone : system.getBones()) {
            names.add(bone.getName());
        }
        return names;
    }
}
