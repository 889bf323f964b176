package io.github.iksolver.viewer;

import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.ChainView;
import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.math.Vector3f;

/**
 * The vantage point from which a scene is drawn, and the off-screen image it is drawn into: the
 * manual's {@code Camera}, passed to {@code RobotArm.draw(0.01, camera)}.
 *
 * <p>The camera sits at an eye point looking at a target point, with +Y up; it projects with
 * OpenGL's conventions (it looks down its own −Z). Screen coordinates are pixels of the render
 * target from its top-left corner, x right and y down. The render target is 800 pixels wide by
 * default and as high as the projection's aspect asks. A perspective or frustum camera follows the
 * aspect of a new viewport; a camera given its own projection matrix keeps it.
 *
 * <p>Not thread-safe; draw from one thread.
 */
public final class Camera implements ChainView {
    /** The default width of the render target, in pixels. */
    public static final int DEFAULT_WIDTH = 800;
    private static final double MAX_ELEVATION = Math.toRadians(89);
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
    private Point3Df eye = Point3Df.ORIGIN;
    private Point3Df target = new Point3Df(0, 0, -1);
    private FrameBuffer buffer;
    private Renderer renderer;
    private double[] viewProjection;

    /**
     * A perspective camera whose near-plane rectangle is {@code [left, right] × [bottom, top]}, as
     * OpenGL's {@code glFrustum}.
     *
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
        return Matrix4f.lookAt(eye, target, Vector3f.UNIT_Y);
    }

    /** @return the vertical field of view in radians; NaN for a camera given its own projection */
    public float getFieldOfView() {
        return kind == Kind.GIVEN ? Float.NaN : fieldOfView;
    }

    /** @return where the camera is */
    public Point3Df getPosition() {
        return eye;
    }

    /** @return the point the camera looks at */
    public Point3Df getTarget() {
        return target;
    }

    /**
     * Places the camera at {@code eye} looking at {@code target}, with +Y up.
     *
     * @throws IllegalArgumentException if a point is null, they coincide, or the view is straight up or down
     */
    public void lookAt(Point3Df eye, Point3Df target) {
        Matrix4f.lookAt(eye, target, Vector3f.UNIT_Y);
        this.eye = eye;
        this.target = target;
        viewProjection = null;
    }

    /**
     * Turns the camera around its target: by {@code yaw} about the world's vertical axis through
     * the target, then by {@code pitch} up (positive) or down, keeping the distance. The elevation
     * stays within ±89°.
     *
     * @param yaw radians, counter-clockwise seen from above
     * @param pitch radians
     */
    public void orbit(double yaw, double pitch) {
        double dx = (double) eye.getX() - target.getX();
        double dy = (double) eye.getY() - target.getY();
        double dz = (double) eye.getZ() - target.getZ();
        double distance = Math.sqrt(dx * dx + dy * dy + dz * dz);
        double azimuth = Math.atan2(dx, dz) + yaw;
        double elevation = Math.max(-MAX_ELEVATION, Math.min(MAX_ELEVATION,
                Math.atan2(dy, Math.sqrt(dx * dx + dz * dz)) + pitch));
        double horizontal = distance * Math.cos(elevation);
        lookAt(Point3Df.of(target.getX() + horizontal * Math.sin(azimuth), target.getY() + distance * Math.sin(elevation),
                target.getZ() + horizontal * Math.cos(azimuth)), target);
    }

    /**
     * Moves the camera and its target together in the horizontal plane.
     *
     * @param forward how far along the view direction (projected on the x-z plane)
     * @param sideways how far to the right
     */
    public void move(double forward, double sideways) {
        double fx = (double) target.getX() - eye.getX();
        double fz = (double) target.getZ() - eye.getZ();
        double length = Math.sqrt(fx * fx + fz * fz);
        if (length == 0) {
            return;
        }
        fx /= length;
        fz /= length;
        // Right of the view direction, with +Y up: (-fz, 0, fx).
        double mx = forward * fx - sideways * fz;
        double mz = forward * fz + sideways * fx;
        lookAt(Point3Df.of(eye.getX() + mx, eye.getY(), eye.getZ() + mz),
                Point3Df.of(target.getX() + mx, target.getY(), target.getZ() + mz));
    }

    /**
     * Gives the camera a new render target of {@code width × height} pixels. A perspective or
     * frustum camera takes the new aspect, keeping its vertical extent.
     *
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
        renderer = new Renderer(buffer);
        viewProjection = null;
    }

    /** @return the image this camera draws into */
    public FrameBuffer getRenderTarget() {
        return buffer;
    }

    private double[] viewProjection() {
        if (viewProjection == null) {
            viewProjection = Matrices.multiply(Matrices.of(projection), Matrices.of(getView()));
        }
        return viewProjection;
    }

    /** @return where {@code point} lands on the render target, or null if it is behind the camera */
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

    /** @return the ray from the eye through screen position {@code (x, y)}, in pixels */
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
     * The point of the x-z plane (y = 0) seen at screen position {@code (x, y)}: mouse picking.
     *
     * @return the point, or null where the plane is not seen (above the horizon)
     */
    public Point3Df unproject(double x, double y) {
        return ray(x, y).intersectGround();
    }

    /** Fills the render target with {@code rgb} ({@code 0xRRGGBB}) and clears its depth. */
    public void clear(int rgb) {
        buffer.clear(rgb);
    }

    /**
     * Draws a mesh placed by {@code model}, lit by the scene's light.
     *
     * @throws IllegalArgumentException if an argument is null
     */
    public void drawMesh(Mesh mesh, Matrix4f model) {
        if (mesh == null || model == null) {
            throw new IllegalArgumentException("mesh and model must not be null");
        }
        renderer.drawMesh(mesh, Matrices.of(model), viewProjection(),
                new double[] {eye.getX(), eye.getY(), eye.getZ()});
    }

    /** Draws a depth-tested line of colour {@code rgb}; a later line over an earlier one wins. */
    public void drawLine(Point3Df a, Point3Df b, int rgb) {
        if (a == null || b == null) {
            throw new IllegalArgumentException("a and b must not be null");
        }
        renderer.drawLine(viewProjection(), a, b, rgb, Renderer.LINE_BIAS);
    }

    /**
     * Draws a square marker of {@code size × size} pixels, depth-tested but favoured over a surface
     * through it.
     */
    public void drawPoint(Point3Df point, int rgb, int size) {
        if (point == null) {
            throw new IllegalArgumentException("point must not be null");
        }
        renderer.drawPoint(viewProjection(), point, rgb, size, Renderer.MARKER_BIAS);
    }

    /**
     * Draws a bone: its mesh, fitted to the bone (scaled evenly, so a ball joint stays round, until
     * the mesh's largest x reaches the bone's end), or a line from its joint to its end if it has
     * no {@link Mesh}.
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

    /** The model matrix that fits a mesh to a bone: T(joint) · R(orientation) · S(scale). */
    static Matrix4f boneModel(Mesh mesh, Point3Df joint, Quaternion orientation, float length) {
        Bounds bounds = mesh.bounds();
        float reach = bounds.max().getX() > 0 ? bounds.max().getX() : bounds.width();
        float scale = reach > 0 ? length / reach : 1;
        Matrix4f model = Matrix4f.translation(Vector3f.of(joint.getX(), joint.getY(), joint.getZ()))
                .multiply(Matrix4f.rotation(orientation))
                .multiply(Matrix4f.scaling(scale, scale, scale));
        if (!(bounds.max().getX() > 0)) {
            // A model that does not start at the origin: its x extent is laid from the joint.
            model = model.multiply(Matrix4f.translation(new Vector3f(-bounds.min().getX(), 0, 0)));
        }
        return model;
    }
}
