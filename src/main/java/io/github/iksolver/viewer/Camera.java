package io.github.iksolver.viewer;

import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.BoneShape;
import io.github.iksolver.ik.ChainView;
import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.viewer.projection.Framing;
import io.github.iksolver.viewer.projection.Matrices;

/**
 * The vantage point from which a scene is drawn, and the off-screen image it is drawn into: the
 * manual's {@code Camera}, passed to {@code RobotArm.draw(0.01, camera)}.
 *
 * <p>The camera sits at an eye point looking at a target point, with +Y up unless it is given
 * another up axis ({@link #setUpAxis}: +Z for a robot); "horizontal", "elevation" and "height"
 * below are measured against that axis. It projects with
 * OpenGL's conventions (it looks down its own −Z). Screen coordinates are pixels of the render
 * target from its top-left corner, x right and y down. The render target is 800 pixels wide by
 * default and as high as the projection's aspect asks. A perspective or frustum camera follows the
 * aspect of a new viewport; a camera given its own projection matrix keeps it.
 *
 * <p>Anti-aliasing is by supersampling ({@link #setSupersampling}): the scene is drawn at a
 * multiple of the render target's size, lines and markers as wide as they would be in the
 * target, and each pixel of the target is the mean of its samples.
 *
 * <p>Confined to one thread at a time (the viewer's: the Swing event thread).
 *
 * <p>Somewhat long because it is the manual's {@code Camera} and the drawing calls every scene
 * makes, each checked; the eye's movement is {@link OrbitController}'s, the rasterising the
 * {@code Renderer}'s.
 */
public final class Camera implements ChainView {
    /** The default width of the render target, in pixels. */
    public static final int DEFAULT_WIDTH = 800;
    /** The largest supersampling factor: 16 samples a pixel. */
    public static final int MAX_SUPERSAMPLING = 4;
    private static final int BONE_LINE_COLOUR = 0xDDD5C0;

    private enum Kind { PERSPECTIVE, FRUSTUM, GIVEN }

    private final Kind kind;
    private float fieldOfView;
    private float left;
    private float right;
    private float bottom;
    private float top;
    private float near;
    private float far;
    private Matrix4f projection;
    /**
     * The eye and target in the camera's own frame, in which the up axis is +Y: every method that
     * orbits, frames or moves works there, and the view matrix turns the world into it first.
     */
    /** Where the eye stands and looks, in the camera's own frame, and how it moves: orbit, zoom, move. */
    private final OrbitController controller = new OrbitController();
    /** The camera's own frame: the world turned so that the up axis is +Y. */
    private UpFrame upFrame = UpFrame.Y_UP;
    private FrameBuffer buffer;
    /** Where the scene is drawn: {@link #buffer} itself without supersampling. */
    private FrameBuffer samples;
    private Renderer renderer;
    private int supersampling = 1;
    /** Whether {@link #samples} holds drawing that {@link #buffer} does not show yet. */
    private boolean unresolved;
    private double[] viewProjection;

    /**
     * A perspective camera whose near-plane rectangle is {@code [left, right] × [bottom, top]}, as
     * OpenGL's {@code glFrustum}.
     *
     * @param left the near plane's left edge, eye frame
     * @param right the near plane's right edge, greater than {@code left}
     * @param bottom the near plane's bottom edge
     * @param top the near plane's top edge, greater than {@code bottom}
     * @param near the distance to the near plane, positive
     * @param far the distance to the far plane, greater than {@code near}
     * @throws IllegalArgumentException if an extent is empty, {@code near <= 0} or {@code far <= near}
     */
    public Camera(float left, float right, float bottom, float top, float near, float far) {
        this.kind = Kind.FRUSTUM;
        this.projection = Matrix4f.frustum(left, right, bottom, top, near, far);
        this.left = left;
        this.right = right;
        this.bottom = bottom;
        this.top = top;
        this.near = near;
        this.far = far;
        // The whole vertical angle, not half of it (the original stored half).
        this.fieldOfView = (float) (Math.atan2(top, near) - Math.atan2(bottom, near));
        resize(DEFAULT_WIDTH, heightFor(Math.abs((right - left) / (top - bottom))));
    }

    /**
     * A perspective camera, as {@code gluPerspective}.
     *
     * @param fov the vertical field of view in <b>radians</b>, in (0, π)
     * @param aspect width over height, positive
     * @param zNear the distance to the near plane, positive
     * @param zFar the distance to the far plane, beyond the near plane
     * @throws IllegalArgumentException if a parameter is out of its range
     */
    public Camera(float fov, float aspect, float zNear, float zFar) {
        this.kind = Kind.PERSPECTIVE;
        this.projection = Matrix4f.perspective(fov, aspect, zNear, zFar);
        this.fieldOfView = fov;
        this.near = zNear;
        this.far = zFar;
        // top = near · tan(fov / 2) and right = aspect · top (the original had sin and the height).
        this.top = (float) (zNear * Math.tan(fov / 2.0));
        this.bottom = -top;
        this.right = aspect * top;
        this.left = -right;
        resize(DEFAULT_WIDTH, heightFor(aspect));
    }

    /**
     * A camera with a projection matrix of its own, kept as given.
     *
     * @param projection the projection matrix, eye frame to clip space
     * @throws IllegalArgumentException if {@code projection} is null
     */
    public Camera(Matrix4f projection) {
        if (projection == null) {
            throw new IllegalArgumentException("projection must not be null");
        }
        this.kind = Kind.GIVEN;
        this.projection = projection;
        resize(DEFAULT_WIDTH, heightFor(4.0 / 3));
    }

    private static int heightFor(double aspect) {
        return (int) Math.max(1, Math.min(16 * DEFAULT_WIDTH, Math.round(DEFAULT_WIDTH / aspect)));
    }

    /** @return the projection matrix */
    public Matrix4f getProjection() {
        return projection;
    }

    /** @return the view matrix, world to eye coordinates */
    public Matrix4f getView() {
        return Matrix4f.lookAt(controller.eye(), controller.target(), Vector3f.UNIT_Y).multiply(upFrame.matrix());
    }

    /**
     * Makes {@code up} the camera's vertical: what it orbits about, keeps the eye above (see
     * {@link #setElevationLimits}), moves across and picks heights along. The eye and target stay
     * where they are in the world; a view straight along the new axis is tilted off it.
     *
     * @param up any non-zero direction, such as {@code Vector3f.UNIT_Z} for a robot (Z-up)
     * @throws IllegalArgumentException if {@code up} is null, zero or not finite
     */
    public void setUpAxis(Vector3f up) {
        if (up == null || !(up.length() > 0) || !Float.isFinite(up.length())) {
            throw new IllegalArgumentException("up must be a finite, non-zero direction, was " + up);
        }
        Point3Df worldEye = getPosition();
        Point3Df worldTarget = getTarget();
        upFrame = UpFrame.of(up);
        Point3Df ownEye = upFrame.toOwn(worldEye);
        Point3Df ownTarget = upFrame.toOwn(worldTarget);
        double dx = ownEye.getX() - ownTarget.getX();
        double dz = ownEye.getZ() - ownTarget.getZ();
        if (Math.sqrt(dx * dx + dz * dz) < 1e-3 * Math.max(1e-9, distance(ownEye, ownTarget))) {
            // Straight along the new axis: lookAt could not make a view; tilt the eye off it.
            ownEye = Point3Df.of(ownEye.getX(), ownEye.getY(), ownEye.getZ() + 0.01 * distance(ownEye, ownTarget)
                    + 1e-6);
        }
        lookAtOwn(ownEye, ownTarget);
    }

    /** @return the up axis (see {@link #setUpAxis}), a unit vector; +Y by default */
    public Vector3f getUpAxis() {
        return upFrame.up();
    }

    private static double distance(Point3Df a, Point3Df b) {
        double dx = (double) a.getX() - b.getX();
        double dy = (double) a.getY() - b.getY();
        double dz = (double) a.getZ() - b.getZ();
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /** @return the vertical field of view in radians; NaN for a camera given its own projection */
    public float getFieldOfView() {
        return kind == Kind.GIVEN ? Float.NaN : fieldOfView;
    }

    /** @return where the camera is */
    public Point3Df getPosition() {
        return upFrame.toWorld(controller.eye().getX(), controller.eye().getY(), controller.eye().getZ());
    }

    /** @return the point the camera looks at */
    public Point3Df getTarget() {
        return upFrame.toWorld(controller.target().getX(), controller.target().getY(), controller.target().getZ());
    }

    /**
     * Places the camera at {@code eye} looking at {@code target}, with the up axis up. The view matrix is
     * built once here only to refuse a view it cannot make, before anything changes; the camera
     * builds it again when it draws.
     *
     * @param eye where the camera stands, world frame
     * @param target the point it looks at, other than {@code eye}
     * @throws IllegalArgumentException if a point is null, they coincide, or the view is straight up or down
     */
    public void lookAt(Point3Df eye, Point3Df target) {
        if (eye == null || target == null) {
            throw new IllegalArgumentException("eye and target must not be null");
        }
        lookAtOwn(upFrame.toOwn(eye), upFrame.toOwn(target));
    }

    /** {@link #lookAt} with points of the camera's own frame. */
    private void lookAtOwn(Point3Df eye, Point3Df target) {
        controller.lookAt(eye, target);
        viewProjection = null;
    }

    /**
     * Turns the camera around its target: by {@code yaw} about the up axis through
     * the target, then by {@code pitch} up (positive) or down, keeping the distance. The elevation
     * (the angle of the eye above the target's horizontal plane) stays within the limits of
     * {@link #setElevationLimits}, ±89° by default.
     *
     * @param yaw radians, counter-clockwise seen from above
     * @param pitch radians
     */
    public void orbit(double yaw, double pitch) {
        controller.orbit(yaw, pitch);
        viewProjection = null;
    }

    /**
     * Bounds the elevation that {@link #orbit} keeps, in radians; for example a minimum of a few
     * degrees keeps a camera that looks at the floor from going under it.
     *
     * @param minimum the lowest elevation, radians
     * @param maximum the highest elevation, radians, at least {@code minimum}
     * @throws IllegalArgumentException if a bound is outside ±89° or {@code minimum > maximum}
     */
    public void setElevationLimits(double minimum, double maximum) {
        controller.setElevationLimits(minimum, maximum);
    }

    /**
     * Moves the eye toward its target (a factor below 1) or away from it, keeping the direction.
     *
     * @param factor the new distance over the old, positive and finite; the distance stays
     *     between twice the near plane and half the far plane
     * @throws IllegalArgumentException if the factor is not positive and finite
     */
    public void zoom(double factor) {
        if (!(factor > 0 && factor < Double.POSITIVE_INFINITY)) {
            throw new IllegalArgumentException("factor must be positive and finite, was " + factor);
        }
        controller.zoom(factor, kind == Kind.GIVEN ? 0 : 2 * near, kind == Kind.GIVEN ? Double.POSITIVE_INFINITY
                : far / 2);
        viewProjection = null;
    }

    /**
     * Frames {@code points}: looks at the centre of their bounding box from the current direction,
     * from just far enough that every point lies inside the view with {@code margin} of the view
     * to spare on each side (exact for this camera's projection, which must be symmetric).
     *
     * @param points the points to show, at least one
     * @param margin the fraction of the half-width and half-height kept free, in [0, 0.9]
     * @throws IllegalArgumentException if there are no points, a point is null, the margin is out of
     *     range, or the points span so far that the eye would stand beyond the float range
     */
    public void frame(Iterable<Point3Df> points, double margin) {
        if (points == null || !(margin >= 0 && margin <= 0.9)) {
            throw new IllegalArgumentException("points must not be null and margin must lie in [0, 0.9], was "
                    + margin);
        }
        java.util.List<Point3Df> own = new java.util.ArrayList<>();
        for (Point3Df world : points) {
            if (world == null) {
                throw new IllegalArgumentException("points must not hold a null");
            }
            own.add(upFrame.toOwn(world));
        }
        if (own.isEmpty()) {
            throw new IllegalArgumentException("points must hold at least one point");
        }
        double[] m = Matrices.of(projection);
        double[] view = Framing.view(own, controller.eye(), controller.target(), (1 - margin) / m[0],
                (1 - margin) / m[5],
                kind == Kind.GIVEN ? 0 : 2 * near, 2 * near);
        double ex = view[0];
        double ey = view[1];
        double ez = view[2];
        double cx = view[3];
        double cy = view[4];
        double cz = view[5];
        double most = Float.MAX_VALUE;
        if (!(Math.abs(ex) <= most && Math.abs(ey) <= most && Math.abs(ez) <= most && Math.abs(cx) <= most
                && Math.abs(cy) <= most && Math.abs(cz) <= most)) {
            throw new IllegalArgumentException("points span more than a camera can frame: the eye would stand at ("
                    + ex + ", " + ey + ", " + ez + ")");
        }
        lookAtOwn(Point3Df.of(ex, ey, ez), Point3Df.of(cx, cy, cz));
    }

    /**
     * Moves the camera and its target together in the horizontal plane (across the up axis).
     *
     * @param forward how far along the view direction (projected on the horizontal plane)
     * @param sideways how far to the right
     */
    public void move(double forward, double sideways) {
        controller.move(forward, sideways);
        viewProjection = null;
    }

    /**
     * Gives the camera a new render target of {@code width × height} pixels. A perspective or
     * frustum camera takes the new aspect, keeping its vertical extent.
     *
     * @param width the width in pixels, positive
     * @param height the height in pixels, positive
     * @throws IllegalArgumentException if a dimension is not positive
     */
    public void setViewport(int width, int height) {
        if (width <= 0 || height <= 0) {
            throw new IllegalArgumentException("width and height must be positive, were " + width + "×" + height);
        }
        double aspect = (double) width / height;
        if (kind == Kind.PERSPECTIVE) {
            right = (float) (aspect * top);
            left = -right;
            projection = Matrix4f.perspective(fieldOfView, (float) aspect, near, far);
        } else if (kind == Kind.FRUSTUM) {
            float centre = (left + right) / 2;
            float half = (float) (aspect * (top - bottom) / 2);
            left = centre - half;
            right = centre + half;
            projection = Matrix4f.frustum(left, right, bottom, top, near, far);
        }
        resize(width, height);
    }

    private void resize(int width, int height) {
        buffer = new FrameBuffer(width, height);
        samples = supersampling == 1 ? buffer : new FrameBuffer(width * supersampling, height * supersampling);
        renderer = new Renderer(samples);
        renderer.setLineWidth(supersampling);
        unresolved = false;
        viewProjection = null;
    }

    /**
     * Sets the anti-aliasing: {@code factor × factor} samples a pixel, 1 for none (the default).
     * The render target keeps its size (its depth is that of each pixel's first sample); what was
     * drawn is cleared.
     *
     * @param factor 1, 2 or {@value #MAX_SUPERSAMPLING}
     * @throws IllegalArgumentException for any other factor
     */
    public void setSupersampling(int factor) {
        if (factor != 1 && factor != 2 && factor != MAX_SUPERSAMPLING) {
            throw new IllegalArgumentException("factor must be 1, 2 or " + MAX_SUPERSAMPLING + ", was " + factor);
        }
        supersampling = factor;
        resize(buffer.getWidth(), buffer.getHeight());
    }

    /** @return the samples a pixel along each axis: 1 without anti-aliasing */
    public int getSupersampling() {
        return supersampling;
    }

    /** @return the image this camera draws into, with everything drawn so far (averaged, when supersampled) */
    public FrameBuffer getRenderTarget() {
        if (unresolved) {
            samples.downsampleInto(buffer, supersampling);
            unresolved = false;
        }
        return buffer;
    }

    private double[] viewProjection() {
        if (viewProjection == null) {
            viewProjection = Matrices.multiply(Matrices.of(projection), Matrices.of(getView()));
        }
        return viewProjection;
    }

    /**
     * @param point a point, world frame
     * @return where {@code point} lands on the render target, or null if it is behind the camera
     */
    public ScreenPoint project(Point3Df point) {
        if (point == null) {
            throw new IllegalArgumentException("point must not be null");
        }
        double[] clip = Matrices.transform(viewProjection(), point.getX(), point.getY(), point.getZ());
        if (!(clip[3] > 0)) {
            return null;
        }
        return new ScreenPoint((clip[0] / clip[3] + 1) / 2 * buffer.getWidth(),
                (1 - clip[1] / clip[3]) / 2 * buffer.getHeight(), clip[2] / clip[3]);
    }

    /**
     * @param x pixels from the left edge
     * @param y pixels from the top edge
     * @return the ray from the eye through screen position {@code (x, y)}, in pixels
     */
    public Ray ray(double x, double y) {
        double[] inverse = Matrices.inverse(viewProjection());
        double nx = 2 * x / buffer.getWidth() - 1;
        double ny = 1 - 2 * y / buffer.getHeight();
        double[] nearPoint = Matrices.transform(inverse, nx, ny, -1);
        double[] farPoint = Matrices.transform(inverse, nx, ny, 1);
        double ox = nearPoint[0] / nearPoint[3];
        double oy = nearPoint[1] / nearPoint[3];
        double oz = nearPoint[2] / nearPoint[3];
        double dx = farPoint[0] / farPoint[3] - ox;
        double dy = farPoint[1] / farPoint[3] - oy;
        double dz = farPoint[2] / farPoint[3] - oz;
        double length = Math.sqrt(dx * dx + dy * dy + dz * dz);
        return new Ray(ox, oy, oz, dx / length, dy / length, dz / length);
    }

    /**
     * The point of the ground plane seen at screen position {@code (x, y)}: mouse picking. The
     * ground is the plane through the origin across the up axis: the x-z plane (y = 0) by default.
     *
     * @param x pixels from the left edge
     * @param y pixels from the top edge
     * @return the point, or null where the plane is not seen (above the horizon)
     */
    public Point3Df unproject(double x, double y) {
        return unproject(x, y, 0);
    }

    /**
     * The point of the horizontal plane at {@code height} along the up axis ({@code y = height} by
     * default) seen at screen position {@code (x, y)}.
     *
     * @param x pixels from the left edge
     * @param y pixels from the top edge
     * @param height the plane's height along the up axis, world units
     * @return the point, or null where the plane is not seen there
     */
    public Point3Df unproject(double x, double y, double height) {
        Point3Df hit = upFrame.toOwn(ray(x, y)).intersectLevel(height);
        return hit == null ? null : upFrame.toWorld(hit.getX(), hit.getY(), hit.getZ());
    }

    /** The unit direction from the target toward the eye, in world coordinates. */
    private double[] toEye() {
        Point3Df e = getPosition();
        Point3Df t = getTarget();
        double x = (double) e.getX() - t.getX();
        double y = (double) e.getY() - t.getY();
        double z = (double) e.getZ() - t.getZ();
        double length = Math.sqrt(x * x + y * y + z * z);
        return length > 0 ? new double[] {x / length, y / length, z / length} : new double[] {0, 0, 1};
    }

    /**
     * Fills the render target with {@code rgb} ({@code 0xRRGGBB}) and clears its depth.
     *
     * @param rgb the colour, {@code 0xRRGGBB}
     */
    public void clear(int rgb) {
        samples.clear(rgb);
        unresolved = samples != buffer;
    }

    /**
     * Draws a mesh placed by {@code model}, lit by the scene's light.
     *
     * @param mesh the mesh
     * @param model the mesh's placement: its frame to the world's
     * @throws IllegalArgumentException if an argument is null
     */
    public void drawMesh(Mesh mesh, Matrix4f model) {
        if (mesh == null || model == null) {
            throw new IllegalArgumentException("mesh and model must not be null");
        }
        renderer.drawMesh(mesh, Matrices.of(model), viewProjection(),
                toEye(), null);
        unresolved = samples != buffer;
    }

    /**
     * Draws a mesh placed by {@code model} in one colour, lit by the scene's light.
     *
     * @param rgb the diffuse colour, {@code 0xRRGGBB}
     * @param mesh the mesh
     * @param model the mesh's placement: its frame to the world's
     * @throws IllegalArgumentException if an argument is null
     */
    public void drawMesh(Mesh mesh, Matrix4f model, int rgb) {
        if (mesh == null || model == null) {
            throw new IllegalArgumentException("mesh and model must not be null");
        }
        float[] colour = {(rgb >> 16 & 255) / 255f, (rgb >> 8 & 255) / 255f, (rgb & 255) / 255f};
        renderer.drawMesh(mesh, Matrices.of(model), viewProjection(),
                toEye(), colour);
        unresolved = samples != buffer;
    }

    /**
     * Draws a depth-tested line of colour {@code rgb}; a later line over an earlier one wins.
     *
     * @param a one end, world frame
     * @param b the other end, world frame
     * @param rgb the colour, {@code 0xRRGGBB}
     */
    public void drawLine(Point3Df a, Point3Df b, int rgb) {
        if (a == null || b == null) {
            throw new IllegalArgumentException("a and b must not be null");
        }
        renderer.drawLine(viewProjection(), a, b, rgb, Renderer.LINE_BIAS);
        unresolved = samples != buffer;
    }

    /**
     * Draws a square marker of {@code size × size} pixels of the render target, depth-tested but
     * favoured over a surface through it.
     *
     * @param point the marker's centre, world frame
     * @param rgb the colour, {@code 0xRRGGBB}
     * @param size the marker's side in pixels of the render target
     */
    public void drawPoint(Point3Df point, int rgb, int size) {
        if (point == null) {
            throw new IllegalArgumentException("point must not be null");
        }
        renderer.drawPoint(viewProjection(), point, rgb, size * supersampling, Renderer.MARKER_BIAS);
        unresolved = samples != buffer;
    }

    /**
     * {@link #drawPoint}, drawn over any marker at the same place: one marker inside another.
     *
     * @param point the marker's centre, world frame
     * @param rgb its colour, {@code 0xRRGGBB}
     * @param size its side in pixels of the render target
     * @throws IllegalArgumentException if {@code point} is null
     */
    public void drawPointOverMarkers(Point3Df point, int rgb, int size) {
        if (point == null) {
            throw new IllegalArgumentException("point must not be null");
        }
        renderer.drawPoint(viewProjection(), point, rgb, size * supersampling, 2 * Renderer.MARKER_BIAS);
        unresolved = samples != buffer;
    }

    /**
     * Draws a bone: its {@link Mesh} where the mesh's {@link BoneShape#getPlacement placement}
     * puts it on the bone (fitted to the bone's length), or a line from its joint to its end if
     * it has no mesh (or a shape of another kind, which this camera cannot draw).
     */
    @Override
    public void drawBone(Bone bone) {
        if (bone == null) {
            throw new IllegalArgumentException("bone must not be null");
        }
        Point3Df start = bone.getJointPos();
        if (!(bone.getMesh() instanceof Mesh mesh)) {
            drawLine(start, bone.getEndPos(), BONE_LINE_COLOUR);
            return;
        }
        drawMesh(mesh, boneModel(mesh, start, bone.getWorldOrientation(), bone.getLength()));
    }

    /** The model matrix of a shape on a bone: T(joint) · R(orientation) · the shape's placement. */
    static Matrix4f boneModel(BoneShape shape, Point3Df joint, Quaternion orientation, float length) {
        return Matrix4f.translation(Vector3f.of(joint.getX(), joint.getY(), joint.getZ()))
                .multiply(Matrix4f.rotation(orientation))
                .multiply(shape.getPlacement(length));
    }
}
