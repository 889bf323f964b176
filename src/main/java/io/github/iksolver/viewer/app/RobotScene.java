package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.RobotBase;
import io.github.iksolver.ik.SolverMethod;
import io.github.iksolver.ik.StepStatus;
import io.github.iksolver.ik.UrdfRobot;
import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.viewer.Camera;
import io.github.iksolver.viewer.FrameBuffer;
import io.github.iksolver.viewer.Ray;
import io.github.iksolver.viewer.ScreenPoint;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * A URDF robot on a floor grid, Z up, in metres: every link drawn with its shapes in the pose
 * the engine computes, a yellow marker at each end effector, and at each effector's target a
 * handle (a red marker, white when selected, with the target orientation's x, y and z axes in
 * red, green and blue where the orientation is a goal); where the effector is at its target, its
 * marker shows inside the handle's.
 * Each frame moves the robot one {@code moveToTarget()} step toward all its targets.
 *
 * <p>Confined to one thread (the window's event thread, or the thread that renders an image).
 *
 * <p>Longer than most classes here as the one owner of what the window shows and the keys change:
 * the robot, its targets and selection, the view and the heads-up lines; the shapes
 * ({@link RobotShapes}), the stance ({@code Stance}) and the options stand apart.
 */
public final class RobotScene implements SimulatedScene {
    static final int WIDTH = 800;
    static final int HEIGHT = 600;
    static final int BACKGROUND = 0x2B2F36;
    static final int GRID = 0x5A5F68;
    /** The skeleton: a line from each link's origin to its parent's, so that a robot without visuals still shows. */
    static final int SKELETON = 0xA8B4C8;
    static final int EFFECTOR = 0xFFD800;
    static final int TARGET = 0xFF3030;
    static final int SELECTED = 0xFFFFFF;
    /**
     * A handle's marker, drawn first; the effector's smaller one is drawn over it, so a reached target is a red frame
     * with a yellow centre.
     */
    static final int HANDLE_SIZE = 11;
    static final int EFFECTOR_SIZE = 5;
    static final int SUPERSAMPLING = 2;
    static final double FRAME_MARGIN = 0.08;
    /** The view's direction at start: from the robot's front right, above it. */
    static final Vector3f VIEW_DIRECTION = new Vector3f(1.0f, 0.75f, 0.6f);
    /** How near (pixels) a click must be to a handle to take it. */
    static final double HANDLE_RADIUS = 14;
    private static final int[] AXES = {0xFF3030, 0x30E030, 0x3070FF};

    private final RobotModel model;
    private final UrdfRobot robot;
    private final JointSystem system;
    private final RobotShapes shapes;
    private final Camera camera;
    private final List<Bone> tips;
    private final Point3Df[] targetPositions;
    private final Quaternion[] targetOrientations;
    /**
     * Per effector: whether its orientation is a goal too. At start only where six joints or more
     * move it (a tip that could not hold an orientation as well would rest short of a dragged
     * position); turning the handle or typing a pose makes it one.
     */
    private final boolean[] posed;
    /** The robot's size at rest (see {@link RobotModel#size()}). */
    private final double size;
    /** The most goal lines the HUD shows; more goals share one line that counts them. */
    static final int MOST_HUD_GOALS = 4;
    /** The floor's height: the base's z = 0, or the robot's lowest point at start if it hangs below its base. */
    private final double floor;
    private StepStatus status;
    private int selected = -1;
    /** The contacts held and the balance kept; none unless {@link #stand} is called. */
    private Stance stance = Stance.NONE;

    private RobotScene(RobotModel model) {
        this.model = model;
        this.robot = model.robot();
        this.system = model.system();
        this.shapes = model.shapes();
        this.size = model.size();
        this.floor = floorUnder(model);
        this.tips = system.getEndEffectors();
        this.targetPositions = new Point3Df[tips.size()];
        this.targetOrientations = new Quaternion[tips.size()];
        this.posed = new boolean[tips.size()];
        for (int k = 0; k < tips.size(); k++) {
            int joints = 0;
            for (Bone bone = tips.get(k); bone != null; bone = bone.getParent()) {
                joints++;
            }
            posed[k] = joints >= 6;
        }
        camera = new Camera((float) Math.toRadians(45), (float) WIDTH / HEIGHT, (float) (size * 0.005),
                (float) (size * 200));
        camera.setViewport(WIDTH, HEIGHT);
        camera.setSupersampling(SUPERSAMPLING);
        camera.setUpAxis(Vector3f.UNIT_Z);
        camera.setElevationLimits(Math.toRadians(-80), Math.toRadians(89));
        holdHere();
        resetView();
    }

    /**
     * Loads a robot and its shapes (see {@link RobotModel#load}) and puts it in a scene.
     *
     * @throws IOException if the URDF cannot be read (its meshes' problems are warnings, see {@link #warnings()})
     * @throws IllegalArgumentException if a link is unknown or no chain leads from the base to a tip
     */
    static RobotScene load(Path urdf, String base, List<String> tipLinks, List<Path> packagePath, boolean collision)
            throws IOException {
        return load(urdf, base, tipLinks, packagePath, collision, RobotBase.FIXED);
    }

    /** {@link #load(Path, String, List, List, boolean)} on a fixed or a floating base. */
    static RobotScene load(Path urdf, String base, List<String> tipLinks, List<Path> packagePath, boolean collision,
            RobotBase robotBase) throws IOException {
        return new RobotScene(RobotModel.load(urdf, base, tipLinks, packagePath, collision, robotBase));
    }

    /** Every target where its effector is now: the robot holds still, its contacts held where they stand. */
    void holdHere() {
        for (int k = 0; k < tips.size(); k++) {
            if (!stance.isHeld(k)) {
                setTarget(k, system.getEndEffectorPos(tips.get(k)), effectorOrientation(k));
            } else {
                targetPositions[k] = system.getEndEffectorPos(tips.get(k));
                targetOrientations[k] = effectorOrientation(k);
            }
        }
        stance.apply(system);
        status = null;
    }

    /**
     * Holds the tips {@code links} as contacts where they stand, with {@code balance} keeping the
     * centre of mass over them (each a rectangle of {@code footLength} × {@code footWidth} on the
     * ground; 0 × 0 for point feet): see {@link Stance}.
     *
     * @throws IllegalArgumentException if a link is not a tip, or balance cannot be kept
     */
    void stand(List<String> links, boolean balance, double footLength, double footWidth) {
        stance = Stance.of(system, links, balance, footLength, footWidth, shapes);
        holdHere();
    }

    Stance stance() {
        return stance;
    }

    /** The view at start: from {@link #VIEW_DIRECTION}, framing the robot and its targets. */
    void resetView() {
        Vector3f d = VIEW_DIRECTION.normalize();
        camera.lookAt(Point3Df.of(d.getX() * size, d.getY() * size, d.getZ() * size), Point3Df.ORIGIN);
        frameView(List.of());
    }

    /** Frames the robot as it is now, its targets and {@code more} points. */
    @Override
    public void frameView(List<Point3Df> more) {
        List<Point3Df> shown = new ArrayList<>();
        addShown(shown);
        shown.addAll(more);
        camera.frame(shown, FRAME_MARGIN);
    }

    /** Adds what a view must show of the robot as it is now: its shapes' corners, its effectors and its targets. */
    @Override
    public void addShown(List<Point3Df> points) {
        model.addShown(points);
        points.addAll(List.of(targetPositions));
    }

    Camera camera() {
        return camera;
    }

    JointSystem system() {
        return system;
    }

    RobotShapes shapes() {
        return shapes;
    }

    UrdfRobot robot() {
        return robot;
    }

    double size() {
        return size;
    }

    int effectorCount() {
        return tips.size();
    }

    String effectorName(int k) {
        return system.getEndEffectorNames().get(k);
    }

    /** @return the problems with the robot's shapes, one line each (see {@link RobotShapes#warnings()}) */
    List<String> warnings() {
        return shapes.warnings();
    }

    Point3Df targetPosition(int k) {
        return targetPositions[k];
    }

    Quaternion targetOrientation(int k) {
        return targetOrientations[k];
    }

    Point3Df effectorPosition(int k) {
        return system.getEndEffectorPos(tips.get(k));
    }

    /** The orientation of effector {@code k}: its tip link's frame in the world. */
    Quaternion effectorOrientation(int k) {
        return system.getEndEffectorOrientation(tips.get(k));
    }

    /** Sets effector {@code k}'s target pose. */
    void setTarget(int k, Point3Df position, Quaternion orientation) {
        if (posed[k]) {
            system.setDesiredEndEffectorPose(tips.get(k), position, orientation);
        } else {
            system.setDesiredEndEffectorPos(tips.get(k), position);
        }
        targetPositions[k] = position;
        targetOrientations[k] = orientation.normalize();
        status = null;
    }

    /** Sets effector {@code k}'s target pose and makes its orientation a goal from now on. */
    void setPose(int k, Point3Df position, Quaternion orientation) {
        posed[k] = true;
        setTarget(k, position, orientation);
    }

    /** @return whether effector {@code k}'s orientation is a goal, not only its position */
    boolean posed(int k) {
        return posed[k];
    }

    /** Sets the joint values (radians, metres) directly and holds the robot there. */
    void setJointValues(double[] values) {
        system.setJointValues(values);
        holdHere();
    }

    @Override
    public double[] jointValues() {
        return system.getJointValues();
    }

    /** Puts the robot in a recorded pose with the status it had there: a recorded motion played back. */
    @Override
    public void show(double[] values, StepStatus recorded) {
        system.setJointValues(values);
        status = recorded;
    }

    /** One frame: one bounded step toward every target. */
    @Override
    public StepStatus step() {
        status = system.moveToTarget();
        return status;
    }

    @Override
    public StepStatus status() {
        return status;
    }

    /** @return whether every effector is within tolerance of its target, position and orientation */
    boolean reached() {
        for (int k = 0; k < tips.size(); k++) {
            if (!reached(k)) {
                return false;
            }
        }
        return true;
    }

    boolean reached(int k) {
        return system.getError(tips.get(k)) <= system.getTolerance();
    }

    /** Switches to the next solving method (see {@link SimulatedScene#nextMethod}). */
    SolverMethod nextMethod() {
        SolverMethod next = SimulatedScene.nextMethod(system.getMethod());
        while (!stance.takes(next)) {
            next = SimulatedScene.nextMethod(next);
        }
        system.setMethod(next);
        status = null;
        return next;
    }

    int selected() {
        return selected;
    }

    /** @return the handle under a screen position (within {@link #HANDLE_RADIUS} pixels), -1 for none */
    int handleAt(double x, double y) {
        int best = -1;
        double bestDistance = HANDLE_RADIUS;
        for (int k = 0; k < tips.size(); k++) {
            ScreenPoint p = stance.isHeld(k) ? null : camera.project(targetPositions[k]);
            if (p != null) {
                double distance = Math.hypot(p.x() - x, p.y() - y);
                if (distance <= bestDistance) {
                    best = k;
                    bestDistance = distance;
                }
            }
        }
        return best;
    }

    void select(int k) {
        selected = k;
    }

    /**
     * Moves target {@code k} to the point under a screen position on the plane through the
     * target that faces the camera: it follows the cursor in the view plane.
     */
    void dragTarget(int k, double x, double y) {
        Ray ray = camera.ray(x, y);
        Point3Df p = targetPositions[k];
        Point3Df eye = camera.getPosition();
        Point3Df look = camera.getTarget();
        double nx = look.getX() - eye.getX();
        double ny = look.getY() - eye.getY();
        double nz = look.getZ() - eye.getZ();
        double along = ray.directionX() * nx + ray.directionY() * ny + ray.directionZ() * nz;
        if (!(Math.abs(along) > 1e-12)) {
            return;
        }
        double t = ((p.getX() - ray.originX()) * nx + (p.getY() - ray.originY()) * ny + (p.getZ() - ray.originZ()) * nz)
                / along;
        if (!(t > 0) || !Double.isFinite(t)) {
            return;
        }
        double reachLimit = 10 * size;
        Point3Df moved = Point3Df.of(ray.originX() + t * ray.directionX(), ray.originY() + t * ray.directionY(),
                ray.originZ() + t * ray.directionZ());
        if (Math.abs(moved.getX()) <= reachLimit && Math.abs(moved.getY()) <= reachLimit
                && Math.abs(moved.getZ()) <= reachLimit) {
            setTarget(k, moved, targetOrientations[k]);
        }
    }

    /**
     * Turns target {@code k}'s orientation by a mouse motion: {@code dx} pixels about the view's
     * vertical, {@code dy} about its horizontal, in the world frame (a trackball).
     */
    void rotateTarget(int k, double dx, double dy, double radiansPerPixel) {
        Matrix4f view = camera.getView();
        Vector3f right = Vector3f.of(view.get(0, 0), view.get(0, 1), view.get(0, 2));
        Vector3f up = Vector3f.of(view.get(1, 0), view.get(1, 1), view.get(1, 2));
        Quaternion turn = new Quaternion(up, (float) (dx * radiansPerPixel))
                .multiply(new Quaternion(right, (float) (dy * radiansPerPixel)));
        setPose(k, targetPositions[k], turn.multiply(targetOrientations[k]).normalize());
    }

    /** Draws the whole scene into the camera's render target. */
    @Override
    public FrameBuffer render() {
        camera.clear(BACKGROUND);
        drawGrid();
        for (String link : shapes.links()) {
            List<LinkShape> linkShapes = shapes.of(link);
            if (linkShapes.isEmpty()) {
                continue;
            }
            Matrix4f transform = system.getLinkTransform(link);
            for (LinkShape shape : linkShapes) {
                Matrix4f model = transform.multiply(shape.placement());
                if (shape.rgb() == LinkShape.OWN_COLOURS) {
                    camera.drawMesh(shape.mesh(), model);
                } else {
                    camera.drawMesh(shape.mesh(), model, shape.rgb());
                }
            }
        }
        drawSkeleton();
        stance.draw(camera, system, floor);
        float axis = (float) (0.08 * size);
        for (int k = 0; k < tips.size(); k++) {
            if (stance.isHeld(k)) {
                continue;
            }
            Point3Df p = targetPositions[k];
            Matrix4f rotation = Matrix4f.rotation(targetOrientations[k]);
            for (int a = 0; a < 3 && posed[k]; a++) {
                Vector3f direction = rotation.transformVector(new Vector3f(a == 0 ? axis : 0, a == 1 ? axis : 0,
                        a == 2 ? axis : 0));
                camera.drawLine(p, Point3Df.of(p.getX() + direction.getX(), p.getY() + direction.getY(),
                        p.getZ() + direction.getZ()), AXES[a]);
            }
            camera.drawPoint(p, k == selected ? SELECTED : TARGET, HANDLE_SIZE);
            camera.drawPointOverMarkers(system.getEndEffectorPos(tips.get(k)), EFFECTOR, EFFECTOR_SIZE);
        }
        return camera.getRenderTarget();
    }

    private void drawSkeleton() {
        for (String link : shapes.links()) {
            String parent = robot.getParentLink(link);
            if (parent != null && shapes.links().contains(parent)) {
                camera.drawLine(system.getLinkTransform(parent).transformPoint(Point3Df.ORIGIN),
                        system.getLinkTransform(link).transformPoint(Point3Df.ORIGIN), SKELETON);
            }
        }
    }

    /**
     * How far below its base a robot's lowest point at start may lie and the robot still stand on
     * its base, as a fraction of its size: an arm's base mesh may dip a little below the base frame.
     */
    private static final double STANDS_ON_BASE = 0.05;

    /**
     * Where the floor lies: at the base's z = 0 for a robot that stands on its base (an arm), at its
     * lowest point in the start pose for one that hangs below its base (a humanoid or a quadruped
     * whose base is the pelvis or the body), so that it stands on the floor rather than sinking in.
     */
    private static double floorUnder(RobotModel model) {
        List<Point3Df> shown = new ArrayList<>();
        model.addShown(shown);
        double lowest = 0;
        for (Point3Df point : shown) {
            lowest = Math.min(lowest, point.getZ());
        }
        return lowest < -STANDS_ON_BASE * model.size() ? lowest : 0;
    }

    /** @return the floor's height, metres (see {@link #floorUnder}) */
    double floor() {
        return floor;
    }

    /**
     * A floor grid at the floor's height about the base, ten cells a side, each a round length near a fifth of the
     * robot's size.
     */
    private void drawGrid() {
        double cell = Math.pow(10, Math.floor(Math.log10(size / 5)));
        if (size / 5 / cell > 5) {
            cell *= 5;
        } else if (size / 5 / cell > 2) {
            cell *= 2;
        }
        double half = 5 * cell;
        for (int i = -5; i <= 5; i++) {
            double c = i * cell;
            camera.drawLine(Point3Df.of(c, -half, floor), Point3Df.of(c, half, floor), GRID);
            camera.drawLine(Point3Df.of(-half, c, floor), Point3Df.of(half, c, floor), GRID);
        }
    }

    /**
     * The heads-up display: the method, each goal's status and error, and with
     * {@code framesPerSecond} (NaN for none) the frame rate.
     */
    @Override
    public List<String> hudLines(boolean simulating) {
        return hudLines(Double.NaN);
    }

    List<String> hudLines(double framesPerSecond) {
        List<String> lines = new ArrayList<>();
        lines.add("robot   " + robot.getFile().getFileName() + " (" + system.getNumJoints() + " joints, "
                + shapes.triangleCount() + " triangles)");
        lines.add("method  " + system.getMethod() + " (M)");
        // A line a goal up to a few: beyond, the HUD would hide the robot's base, its feet and low targets.
        int shown = tips.size() <= MOST_HUD_GOALS ? tips.size() : MOST_HUD_GOALS - 1;
        for (int k = 0; k < shown; k++) {
            lines.add(goalLine(k));
        }
        if (shown < tips.size()) {
            lines.add("... and " + (tips.size() - shown) + " more goals (each in the side panel, or printed)");
        }
        String balance = stance.hudLine(system);
        if (balance != null) {
            lines.add(balance);
        }
        if (!Double.isNaN(framesPerSecond)) {
            lines.add(String.format(Locale.ROOT, "fps     %.0f", framesPerSecond));
        }
        return lines;
    }

    /** One goal's line: its effector, its status, its position error (mm) and orientation error (degrees). */
    String goalLine(int k) {
        if (stance.isHeld(k)) {
            return String.format(Locale.ROOT, "%-14s %-26s", effectorName(k), "held: a contact");
        }
        Point3Df e = system.getEndEffectorPos(tips.get(k));
        Point3Df t = targetPositions[k];
        double distance = Math.sqrt(square(e.getX() - t.getX()) + square(e.getY() - t.getY())
                + square(e.getZ() - t.getZ()));
        String state = reached(k) ? "reached" : status == StepStatus.UNREACHABLE ? "unreachable: closest pose"
                : "moving";
        if (!posed[k]) {
            return String.format(Locale.ROOT, "%-14s %-26s %8.2f mm (position)", effectorName(k), state,
                    1000 * distance);
        }
        double angle = Math.toDegrees(effectorOrientation(k).angleTo(targetOrientations[k]));
        return String.format(Locale.ROOT, "%-14s %-26s %8.2f mm %6.2f°", effectorName(k), state, 1000 * distance,
                angle);
    }

    private static double square(double v) {
        return v * v;
    }
}
