package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.StepStatus;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.viewer.files.OutputFile;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/** A scene rendered headless: one PNG frame, or a GIF of it moving. */
public final class SceneImages {
    /** A GIF frame's time: 40 ms, 25 frames a second. */
    static final int FRAME_MILLIS = 40;
    /** Frames a GIF goes on after the scene comes to rest: about one second. */
    static final int REST_FRAMES = 1000 / FRAME_MILLIS;

    private SceneImages() {
    }

    /**
     * Frames the view, renders one frame (with the HUD drawn in, if asked) and writes it; returns the file's absolute
     * path.
     */
    static Path png(SimulatedScene scene, Path file, boolean hud) throws IOException {
        scene.frameView(List.of());
        BufferedImage image = scene.render().asImage();
        return OutputFile.png(hud ? Hud.onto(image, scene.hudLines(false)) : image, file);
    }

    /**
     * Records the scene moving, one step a frame, until {@value #REST_FRAMES} frames after it
     * comes to rest (reached, or out of reach) or {@code maxFrames} frames; returns how many
     * frames. The motion is simulated first, so that the view can fit every pose of it, then drawn.
     */
    static int gif(SimulatedScene scene, Path file, int maxFrames, boolean hud) throws IOException {
        List<double[]> poses = new ArrayList<>();
        List<StepStatus> statuses = new ArrayList<>();
        List<Point3Df> shown = new ArrayList<>();
        poses.add(scene.jointValues());
        statuses.add(scene.status());
        int restedAt = -1;
        while (poses.size() < maxFrames && (restedAt < 0 || poses.size() - restedAt < REST_FRAMES)) {
            if (restedAt < 0 && scene.step() != StepStatus.MOVING) {
                restedAt = poses.size();
            }
            poses.add(scene.jointValues());
            statuses.add(scene.status());
            scene.addShown(shown);
        }
        scene.frameView(shown);
        OutputFile.write(file, written -> {
            try (AnimatedGif gif = new AnimatedGif(written, FRAME_MILLIS)) {
                for (int i = 0; i < poses.size(); i++) {
                    scene.show(poses.get(i), statuses.get(i));
                    BufferedImage image = scene.render().toImage();
                    gif.add(hud ? Hud.onto(image, scene.hudLines(true)) : image);
                }
            }
        });
        return poses.size();
    }
}
