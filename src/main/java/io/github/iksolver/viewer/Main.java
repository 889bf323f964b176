package io.github.iksolver.viewer;

import io.github.iksolver.viewer.app.ViewerCommand;

/**
 * Starts the viewer: a window where there is a display; otherwise, or when asked, it renders the
 * demo to an image file and prints where, whether the target was reached and the final error.
 *
 * <pre>
 * java -jar iksolver.jar                       a window (or, without a display, iksolver-demo.png)
 * java -jar iksolver.jar --png FILE            one frame
 * java -jar iksolver.jar --gif FILE            the arm moving, one step a frame, until a second after it rests
 * ... --target x,y,z                           the target first (a PNG then shows the arm come to rest)
 * ... --hud                                    the heads-up display drawn into the image
 * </pre>
 *
 * <p>An image's view fits the grid, the arm (in every pose it takes, for a GIF) and the target, so
 * a target off the grid or out of reach is still in the picture.
 */
public final class Main {
    private Main() {
    }

    /**
     * Runs the viewer. An error is one line naming the option and the value, then a one-line
     * hint, with exit status 2.
     *
     * @param args see the class description
     */
    public static void main(String[] args) {
        int status = ViewerCommand.run(args, System.out, System.err);
        if (status != 0) {
            System.exit(status);
        }
    }
}
