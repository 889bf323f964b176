package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.SolverMethod;
import io.github.iksolver.ik.StepStatus;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.viewer.Camera;
import io.github.iksolver.viewer.FrameBuffer;
import io.github.iksolver.viewer.Mesh;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The original program's scene: the manual's arm (bones 2, 3 and 2 about +Y, named root, bicep
 * and forearm, drawn with Bone.obj, its joints unlimited) over a white 10 × 10 grid on the x-z
 * plane with red, green and blue x, y and z axes of length 5, the target as a red point and the
 * cursor's point on the picking plane as a green one; 800 × 600 on black, 2 × 2 supersampled, with
 * a 70° vertical field of view, near 0.4 and far 1000 (so that a far target still fits), seen from the original's
 * direction (from
 * (0, 5, 5) toward the origin) and just far enough that the grid and the arm at rest fit.
 *
 * <p>The picking plane is the horizontal plane where a click puts the target: the floor, or
 * above or below it ({@link #raisePickingPlane}); off the floor it is drawn faintly. Confined to
 * one thread (the window's event thread, or the thread that renders an image).
 */
public final class DemoScene implements SimulatedScene {
    static final int WIDTH = 800;
    static final int HEIGHT = 600;
    static final int BACKGROUND = 0x000000;
    static final int GRID = 0xFFFFFF;
    static final int TARGET = 0xFF0000;
    static final int CURSOR = 0x00FF00;
    /** The picking plane off the floor: a faint grey. */
    static final int PICKING_PLANE = 0x505050;
    static final int MARKER_SIZE = 7;
    static final int SUPERSAMPLING = 2;
    static final Point3Df DEFAULT_TARGET = new Point3Df(3, 0, -4);
    /** The original's view direction: from (0, 5, 5) toward the origin. */
    static final Point3Df VIEW_FROM = new Point3Df(0, 5, 5);
    /** The camera stays at least this far above the plane of what it looks at (radians): never under the floor. */
    static final double MINIMUM_ELEVATION = Math.toRadians(3);
    static final double PICKING_STEP = 0.25;
    static final double FRAME_MARGIN = 0.06;
    private static final int[] AXES = {0xFF0000, 0x00FF00, 0x0000FF};
    private static final Point3Df[] AXIS_ENDS = {new Point3Df(5, 0, 0), new Point3Df(0, 5, 0), new Point3Df(0, 0, 5)};
    /**
     * Pairs of ends: the lines along z, then along x, from -5 to 5. The two centre lines stop at
     * the origin, where the x and z axes take over: a line drawn twice over itself would flicker
     * between the two colours (z-fighting).
     */
    private static final Point3Df[] GRID_LINES = gridLines();
    private static final List<Point3Df> GRID_CORNERS = List.of(new Point3Df(-5, 0, -5), new Point3Df(5, 0, -5),
            new Point3Df(-5, 0, 5), new Point3Df(5, 0, 5));

    private static Point3Df[] gridLines() {
        Point3Df[] ends = new Point3Df[44];
        for (int i = -5; i <= 5; i++) {
            int k = 2 * (i + 5);
            ends[k] = new Point3Df(i, 0, -5);
            ends[k + 1] = new Point3Df(i, 0, i == 0 ? 0 : 5);
            ends[22 + k] = new Point3Df(-5, 0, i);
            ends[22 + k + 1] = new Point3Df(i == 0 ? 0 : 5, 0, i);
        }
        return ends;
    }

    private final Camera camera;
    private final JointSystem arm;
    private Point3Df cursor;
    private double pickingHeight;
    /** What the last step said; null before the first step toward the current target. */
    private StepStatus status;

    DemoScene() {
        camera = new Camera((float) Math.toRadians(70), (float) WIDTH / HEIGHT, 0.4f, 1000);
        camera.setViewport(WIDTH, HEIGHT);
        camera.setSupersampling(SUPERSAMPLING);
        camera.setElevationLimits(MINIMUM_ELEVATION, Math.toRadians(89));
        arm = manualArm();
        reset();
    }

    /**
     * The manual's arm. Its joints are unlimited (free to turn, as the demo means them), so any point within reach on
     * the plane can be picked.
     */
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

    /** Back to the start: the arm at rest, the default target, the picking plane on the floor, the default view. */
    void reset() {
        arm.setJointValues(new double[arm.getNumJoints()]);
        setTarget(DEFAULT_TARGET);
        pickingHeight = 0;
        camera.lookAt(VIEW_FROM, Point3Df.ORIGIN);
        frameView(List.of());
    }

    /** Frames the view on the grid, the arm as it is now, the target and {@code more} points. */
    @Override
    public void frameView(List<Point3Df> more) {
        List<Point3Df> shown = sceneAndArm();
        shown.add(target());
        shown.addAll(more);
        camera.frame(shown, FRAME_MARGIN);
    }

    /** The grid's corners, with the joints and the end of the arm as it is now. */
    List<Point3Df> sceneAndArm() {
        List<Point3Df> points = new ArrayList<>(GRID_CORNERS);
        addShown(points);
        return points;
    }

    /** Adds every joint and the end effector of the arm as it is now. */
    @Override
    public void addShown(List<Point3Df> points) {
        for (int i = 0; i < arm.getNumJoints(); i++) {
            points.add(arm.getJointPos(i));
        }
        points.add(arm.getEndEffectorPos());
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
        status = null;
    }

    /** @param cursor the cursor's point on the picking plane, or null when it is off the plane */
    void setCursor(Point3Df cursor) {
        this.cursor = cursor;
    }

    /** @return the height of the picking plane */
    double pickingHeight() {
        return pickingHeight;
    }

    /** Moves the picking plane up by {@code steps} of {@value #PICKING_STEP} (down for negative steps), within ±5. */
    void raisePickingPlane(int steps) {
        pickingHeight = Math.max(-5, Math.min(5, pickingHeight + steps * PICKING_STEP));
        cursor = null;
    }

    /** @return the point of the picking plane at a screen position, or null where the plane is not seen */
    Point3Df pick(double x, double y) {
        return camera.unproject(x, y, pickingHeight);
    }

    /** One frame of the simulation: one bounded step toward the target, as the manual's main loop. */
    @Override
    public StepStatus step() {
        status = arm.moveToTarget();
        return status;
    }

    @Override
    public double[] jointValues() {
        return arm.getJointValues();
    }

    /** Puts the arm in a recorded pose with the status it had there: a recorded motion played back. */
    @Override
    public void show(double[] values, StepStatus recorded) {
        arm.setJointValues(values);
        status = recorded;
    }

    /** @return what the last step said, or null before the first step toward the current target */
    @Override
    public StepStatus status() {
        return status;
    }

    /**
     * The heads-up display: the target, the end effector, the error, every joint's angle and the
     * status; with {@code framesPerSecond} (NaN for none) and whether the simulation runs.
     */
    List<String> hudLines(double framesPerSecond, boolean simulating) {
        return lines(framesPerSecond, simulating);
    }

    @Override
    public List<String> hudLines(boolean simulating) {
        return lines(Double.NaN, simulating);
    }

    private List<String> lines(double framesPerSecond, boolean simulating) {
        List<String> lines = new ArrayList<>();
        lines.add("target        " + format(target()));
        lines.add("end effector  " + format(arm.getEndEffectorPos()));
        lines.add(String.format(Locale.ROOT, "error         %.4f", arm.getError()));
        for (Bone bone : arm.getBones()) {
            lines.add(String.format(Locale.ROOT, "%-13s %7.1f°", bone.getName(), bone.getJointAngle()));
        }
        lines.add("method        " + arm.getMethod() + " (M)");
        lines.add("status        " + statusText(simulating));
        if (!Double.isNaN(framesPerSecond)) {
            lines.add(String.format(Locale.ROOT, "fps           %.0f", framesPerSecond));
            lines.add("simulation    " + (simulating ? "on" : "off") + " (space)");
        }
        return lines;
    }

    /** Switches the arm to the next solving method (see {@link SimulatedScene#nextMethod}). */
    SolverMethod nextMethod() {
        SolverMethod next = SimulatedScene.nextMethod(arm.getMethod());
        arm.setMethod(next);
        status = null;
        return next;
    }

    /** @return whether the end effector is within tolerance of the target */
    boolean reached() {
        return arm.getError() <= arm.getTolerance();
    }

    private String statusText(boolean simulating) {
        if (reached()) {
            return "reached";
        }
        if (status == StepStatus.UNREACHABLE) {
            return "unreachable: closest pose";
        }
        return simulating || status != null ? "moving" : "waiting (space starts)";
    }

    private static String format(Point3Df p) {
        return String.format(Locale.ROOT, "(%6.2f, %6.2f, %6.2f)", p.getX(), p.getY(), p.getZ());
    }

    /** Draws the whole scene into the camera's render target. */
    @Override
    public FrameBuffer render() {
        camera.clear(BACKGROUND);
        for (int i = 0; i < GRID_LINES.length; i += 2) {
            camera.drawLine(GRID_LINES[i], GRID_LINES[i + 1], GRID);
        }
        for (int axis = 0; axis < 3; axis++) {
            camera.drawLine(Point3Df.ORIGIN, AXIS_ENDS[axis], AXES[axis]);
        }
        if (pickingHeight != 0) {
            drawPickingPlane();
        }
        arm.draw(0.01, camera);
        if (cursor != null) {
            camera.drawPoint(cursor, CURSOR, MARKER_SIZE);
        }
        Point3Df target = target();
        if (target.getY() != 0) {
            // A plumb line to the floor shows how high a target off the floor is.
            camera.drawLine(target, new Point3Df(target.getX(), 0, target.getZ()), PICKING_PLANE);
        }
        camera.drawPoint(target, TARGET, MARKER_SIZE);
        return camera.getRenderTarget();
    }

    private void drawPickingPlane() {
        float h = (float) pickingHeight;
        for (int i = -5; i <= 5; i += 5) {
            camera.drawLine(new Point3Df(i, h, -5), new Point3Df(i, h, 5), PICKING_PLANE);
            camera.drawLine(new Point3Df(-5, h, i), new Point3Df(5, h, i), PICKING_PLANE);
        }
    }
}
