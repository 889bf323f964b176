package io.github.iksolver.viewer;

import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;

/**
 * The original program's scene: the manual's arm (bones 2, 3 and 2 about +Y, named root, bicep
 * and forearm, drawn with Bone.obj) over a white 10 × 10 grid on the x-z plane with red, green
 * and blue x, y and z axes of length 5, the target as a red point and the cursor's point on the
 * x-z plane as a green one; 800 × 600 on black, seen from (0, 5, 5) looking at the origin with a
 * 70° vertical field of view, near 0.4 and far 100.
 */
final class DemoScene {
    static final int WIDTH = 800;
    static final int HEIGHT = 600;
    static final int BACKGROUND = 0x000000;
    static final int GRID = 0xFFFFFF;
    static final int TARGET = 0xFF0000;
    static final int CURSOR = 0x00FF00;
    static final int MARKER_SIZE = 7;
    static final Point3Df DEFAULT_TARGET = new Point3Df(3, 0, -4);
    private static final int[] AXES = {0xFF0000, 0x00FF00, 0x0000FF};
    private static final Point3Df[] AXIS_ENDS = {new Point3Df(5, 0, 0), new Point3Df(0, 5, 0), new Point3Df(0, 0, 5)};
    /** Pairs of ends: 11 lines along z, then 11 along x, from -5 to 5. */
    private static final Point3Df[] GRID_LINES = gridLines();

    private static Point3Df[] gridLines() {
        Point3Df[] ends = new Point3Df[44];
        for (int i = -5; i <= 5; i++) {
            int k = 2 * (i + 5);
            ends[k] = new Point3Df(i, 0, -5);
            ends[k + 1] = new Point3Df(i, 0, 5);
            ends[22 + k] = new Point3Df(-5, 0, i);
            ends[22 + k + 1] = new Point3Df(5, 0, i);
        }
        return ends;
    }

    private final Camera camera;
    private final JointSystem arm;
    private Point3Df cursor;

    DemoScene() {
        camera = new Camera((float) Math.toRadians(70), (float) WIDTH / HEIGHT, 0.4f, 100);
        camera.setViewport(WIDTH, HEIGHT);
        camera.lookAt(new Point3Df(0, 5, 5), Point3Df.ORIGIN);
        arm = manualArm();
        arm.setDesiredEndEffectorPos(DEFAULT_TARGET);
    }

    /** The manual's arm. Its joints are unlimited (free to turn, as the demo means them), so any point within reach on the plane can be picked. */
    static JointSystem manualArm() {
        Mesh boneMesh = new Mesh("Bone.obj");
        Bone root = new Bone(new Point3Df(0, 0, 0), 2, 0, new Vector3f(0, 1, 0));
        Bone bicep = new Bone(root, 3, 0, new Vector3f(0, 1, 0));
        Bone forearm = new Bone(bicep, 2, 0, new Vector3f(0, 1, 0));
        root.setName("root");
        bicep.setName("bicep");
        forearm.setName("forearm");
        for (Bone bone : new Bone[] {root, bicep, forearm}) {
            bone.setUnlimited();
            bone.setMesh(boneMesh);
        }
        return new JointSystem(root);
    }

    Camera camera() {
        return camera;
    }

    JointSystem arm() {
        return arm;
    }

    Point3Df target() {
        return arm.getDesiredEndEffectorPos();
    }

    void setTarget(Point3Df target) {
        arm.setDesiredEndEffectorPos(target);
    }

    /** @param cursor the cursor's point on the x-z plane, or null when it is off the plane */
    void setCursor(Point3Df cursor) {
        this.cursor = cursor;
    }

    /** One frame of the simulation: one bounded step toward the target, as the manual's main loop. */
    void step() {
        arm.moveToTarget();
    }

    /** Steps until the arm is within tolerance or at rest, at most {@code limit} steps; returns how many moved it. */
    int settle(int limit) {
        int steps = 0;
        while (steps < limit) {
            double before = arm.getError();
            arm.moveToTarget();
            if (arm.getError() == before) {
                break;
            }
            steps++;
        }
        return steps;
    }

    /** Draws the whole scene into the camera's render target. */
    FrameBuffer render() {
        camera.clear(BACKGROUND);
        for (int i = 0; i < GRID_LINES.length; i += 2) {
            camera.drawLine(GRID_LINES[i], GRID_LINES[i + 1], GRID);
        }
        for (int axis = 0; axis < 3; axis++) {
            camera.drawLine(Point3Df.ORIGIN, AXIS_ENDS[axis], AXES[axis]);
        }
        arm.draw(0.01, camera);
        if (cursor != null) {
            camera.drawPoint(cursor, CURSOR, MARKER_SIZE);
        }
        camera.drawPoint(target(), TARGET, MARKER_SIZE);
        return camera.getRenderTarget();
    }
}
