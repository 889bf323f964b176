package io.github.iksolver.ik;

import io.github.iksolver.math.Matrix;
import io.github.iksolver.math.Point3Df;

import java.time.Duration;
import java.util.List;

/**
 * A whole chain of bones and the inverse kinematics that moves its end effector to a desired
 * position: the manual's {@code JointSystem}.
 *
 * <pre>{@code
 * Bone rootBone = new Bone(new Point3Df(0, 0, 0), 2, 0, new Vector3f(0, 1, 0));
 * Bone b1 = new Bone(rootBone, 3, 0, new Vector3f(0, 1, 0));
 * Bone b2 = new Bone(b1, 2, 0, new Vector3f(0, 1, 0));
 * JointSystem robotArm = new JointSystem(rootBone);
 * robotArm.setDesiredEndEffectorPos(new Point3Df(3, 4, 5));
 * robotArm.moveToTarget();          // one bounded step, e.g. once per frame
 * SolveResult result = robotArm.solve();   // or: step until solved
 * }</pre>
 *
 * <p>Joint indices are 0-based, from the root. Angles are <b>degrees</b> at this API, except
 * {@link #getJointValues()}, {@link #setJointValues(double[])} and {@link #getJacobian()}, which
 * use radians. Lengths and positions are in whatever unit the bone lengths are given in.
 *
 * <p>Defaults: {@link SolverMethod#DAMPED_LEAST_SQUARES}; damping {@value #DEFAULT_DAMPING_FRACTION}
 * of the maximum reach; a step's error clamped to {@value #DEFAULT_MAX_STEP_FRACTION} of the
 * maximum reach; tolerance {@value #DEFAULT_TOLERANCE_FRACTION} of the maximum reach;
 * {@value #DEFAULT_MAX_ITERATIONS} iterations and a {@value #DEFAULT_TIME_BUDGET_MILLIS} ms time
 * budget for {@link #solve()}. Bad input throws {@link IllegalArgumentException} (or
 * {@link IndexOutOfBoundsException}) naming the parameter and value, and changes nothing.
 * Not thread-safe.
 */
public final class JointSystem {
    /** Default damping λ, as a fraction of the maximum reach. */
    public static final double DEFAULT_DAMPING_FRACTION = 0.05;
    /** Default clamp on a step's end-effector error, as a fraction of the maximum reach. */
    public static final double DEFAULT_MAX_STEP_FRACTION = 0.1;
    /** Default tolerance, as a fraction of the maximum reach. */
    public static final double DEFAULT_TOLERANCE_FRACTION = 1e-5;
    /** Default cap on the steps of one {@link #solve()}. */
    public static final int DEFAULT_MAX_ITERATIONS = 10_000;
    /** Default time budget of one {@link #solve()}, in milliseconds. */
    public static final long DEFAULT_TIME_BUDGET_MILLIS = 50;

    private final Bone root;
    private final KinematicChain chain;
    private final PositionStepper stepper = new PositionStepper();
    private final RestartingSolver solver = new RestartingSolver(stepper);
    private boolean hasTarget;
    private double targetX;
    private double targetY;
    private double targetZ;
    private SolverMethod method = SolverMethod.DAMPED_LEAST_SQUARES;
    /** NaN while the default (a fraction of the reach) applies. */
    private double damping = Double.NaN;
    private double tolerance = Double.NaN;
    private double maxStepFraction = DEFAULT_MAX_STEP_FRACTION;
    private int maxIterations = DEFAULT_MAX_ITERATIONS;
    private Duration timeBudget = Duration.ofMillis(DEFAULT_TIME_BUDGET_MILLIS);

    /**
     * Creates the joint system of the chain that starts at {@code rootBone}. Bones attached to the
     * chain later belong to it too.
     *
     * @throws IllegalArgumentException if {@code rootBone} is null or not a root bone
     */
    public JointSystem(Bone rootBone) {
        Validation.notNull("rootBone", rootBone);
        if (rootBone.getParent() != null) {
            throw new IllegalArgumentException("rootBone must be the root of its chain, was '" + rootBone.getName()
                    + "' at index " + rootBone.getIndex());
        }
        this.root = rootBone;
        this.chain = rootBone.chain();
    }

    /** @return the root bone */
    public Bone getRoot() {
        return root;
    }

    /** @return the number of joints, which is the number of bones */
    public int getNumJoints() {
        return chain.size();
    }

    /** @return the sum of the bone lengths: no farther point from the root's position can be reached */
    public float getMaxReach() {
        return (float) chain.reach();
    }

    /**
     * @param i the bone's index, from 0 (the root) to {@code getNumJoints() - 1}
     * @throws IndexOutOfBoundsException if {@code i} is out of that range
     */
    public Bone get(int i) {
        return bones().get(Validation.index("i", i, chain.size()));
    }

    private List<Bone> bones() {
        return root.bones();
    }

    /**
     * @return the world position of joint {@code i}, the start of bone {@code i}
     * @throws IndexOutOfBoundsException if {@code i} is not in {@code [0, getNumJoints())}
     */
    public Point3Df getJointPos(int i) {
        return get(i).getJointPos();
    }

    /**
     * @return the angle of joint {@code i} in <b>degrees</b>
     * @throws IndexOutOfBoundsException if {@code i} is not in {@code [0, getNumJoints())}
     */
    public float getJointAngle(int i) {
        return get(i).getJointAngle();
    }

    /** @return the end of the last bone, in world coordinates */
    public Point3Df getEndEffectorPos() {
        return root.getEndEffector();
    }

    /** @return every joint angle in <b>radians</b>, root first */
    public double[] getJointValues() {
        double[] values = new double[chain.size()];
        chain.copyAnglesTo(values);
        return values;
    }

    /**
     * Sets every joint angle, without clamping to the limits.
     *
     * @param values one angle per joint in <b>radians</b>, root first
     * @throws IllegalArgumentException if the array is null, of the wrong length, or holds a non-finite value
     */
    public void setJointValues(double[] values) {
        Validation.notNull("values", values);
        if (values.length != chain.size()) {
            throw new IllegalArgumentException("values must have one entry per joint (" + chain.size() + "), had "
                    + values.length);
        }
        for (int j = 0; j < values.length; j++) {
            if (!Double.isFinite(values[j])) {
                throw new IllegalArgumentException("values[" + j + "] must be finite, was " + values[j]);
            }
        }
        chain.setAngles(values);
    }

    /**
     * The position Jacobian at the current pose: 3 rows (x, y, z of the end effector) by one
     * column per joint, per <b>radian</b>. Column {@code j} is {@code a_j × (p_e − p_j)}, with
     * {@code a_j} joint {@code j}'s axis in world coordinates.
     */
    public Matrix getJacobian() {
        int n = chain.size();
        double[] columns = new double[3 * n];
        chain.update();
        chain.jacobianColumns(columns);
        double[] rows = new double[3 * n];
        for (int j = 0; j < n; j++) {
            for (int r = 0; r < 3; r++) {
                rows[r * n + j] = columns[3 * j + r];
            }
        }
        return Matrix.ofRowMajor(3, n, rows);
    }

    /**
     * Sets the position the end effector should reach.
     *
     * @throws IllegalArgumentException if {@code p} is null
     */
    public void setDesiredEndEffectorPos(Point3Df p) {
        Validation.point("p", p);
        targetX = p.getX();
        targetY = p.getY();
        targetZ = p.getZ();
        hasTarget = true;
    }

    /** @return the desired end-effector position, or null if none was set */
    public Point3Df getDesiredEndEffectorPos() {
        return hasTarget ? Point3Df.of(targetX, targetY, targetZ) : null;
    }

    /**
     * @return the distance from the end effector to the desired position
     * @throws IllegalStateException if no desired position was set
     */
    public double getError() {
        requireTarget();
        chain.update();
        double dx = targetX - chain.effector(0);
        double dy = targetY - chain.effector(1);
        double dz = targetZ - chain.effector(2);
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /**
     * Takes <b>one</b> bounded step toward the desired position, as the manual's main loop calls
     * it once per frame. The step aims at most {@link #getMaxStepFraction()} of the reach toward
     * the target, so the arm visibly travels; it is taken only if it brings the end effector
     * closer. Within tolerance the arm no longer moves; where no step helps (an unreachable
     * target, with the arm stretched toward it, or a local minimum) it stays at rest.
     * Afterwards every angle lies within its limits.
     *
     * @throws IllegalStateException if no desired position was set
     */
    public void moveToTarget() {
        requireTarget();
        stepper.step(chain, targetX, targetY, targetZ, method, getDamping(), maxStep(), getTolerance());
    }

    /**
     * Repeats steps until the end effector is within tolerance, or the iteration cap or time
     * budget runs out. When progress stalls (a local minimum, or a saddle such as a stretched
     * chain aimed along its own line) it restarts from other poses within the limits, chosen by a
     * fixed-seed generator, so the result is deterministic unless the time budget cuts it short.
     * It leaves the chain in the best pose found.
     *
     * @return whether it converged, the final error and the number of steps
     * @throws IllegalStateException if no desired position was set
     */
    public SolveResult solve() {
        requireTarget();
        long budgetNanos;
        try {
            budgetNanos = timeBudget.toNanos();
        } catch (ArithmeticException beyondThreeCenturies) {
            budgetNanos = Long.MAX_VALUE;
        }
        return solver.solve(chain, targetX, targetY, targetZ, method, getDamping(), maxStep(), getTolerance(),
                maxIterations, budgetNanos);
    }

    private double maxStep() {
        return maxStepFraction * chain.reach();
    }

    private void requireTarget() {
        if (!hasTarget) {
            throw new IllegalStateException("no desired end-effector position: call setDesiredEndEffectorPos first");
        }
    }

    /** @return the solver method; {@link SolverMethod#DAMPED_LEAST_SQUARES} by default */
    public SolverMethod getMethod() {
        return method;
    }

    /** @throws IllegalArgumentException if {@code method} is null */
    public void setMethod(SolverMethod method) {
        this.method = Validation.notNull("method", method);
    }

    /** @return the damping λ of {@link SolverMethod#DAMPED_LEAST_SQUARES}, in length units */
    public double getDamping() {
        return Double.isNaN(damping) ? DEFAULT_DAMPING_FRACTION * chain.reach() : damping;
    }

    /**
     * @param lambda the damping λ, in length units, finite and {@code >= 0}; 0 makes DLS equal J+
     * @throws IllegalArgumentException if it is negative or not finite
     */
    public void setDamping(double lambda) {
        this.damping = Validation.notNegative("lambda", lambda);
    }

    /** @return the distance within which the target counts as reached */
    public double getTolerance() {
        return Double.isNaN(tolerance) ? DEFAULT_TOLERANCE_FRACTION * chain.reach() : tolerance;
    }

    /**
     * @param tolerance the distance within which the target counts as reached, positive
     * @throws IllegalArgumentException if it is not positive and finite
     */
    public void setTolerance(double tolerance) {
        this.tolerance = Validation.positive("tolerance", tolerance);
    }

    /** @return the clamp on one step's end-effector error, as a fraction of the maximum reach */
    public double getMaxStepFraction() {
        return maxStepFraction;
    }

    /**
     * @param fraction the clamp on one step's end-effector error, as a fraction of the maximum
     *     reach; positive and finite (1 or more removes the clamp in effect)
     * @throws IllegalArgumentException if it is not positive and finite
     */
    public void setMaxStepFraction(double fraction) {
        this.maxStepFraction = Validation.positive("fraction", fraction);
    }

    /** @return the cap on the steps of one {@link #solve()} */
    public int getMaxIterations() {
        return maxIterations;
    }

    /** @throws IllegalArgumentException if {@code maxIterations} is not positive */
    public void setMaxIterations(int maxIterations) {
        if (maxIterations <= 0) {
            throw new IllegalArgumentException("maxIterations must be positive, was " + maxIterations);
        }
        this.maxIterations = maxIterations;
    }

    /** @return the time budget of one {@link #solve()} */
    public Duration getTimeBudget() {
        return timeBudget;
    }

    /** @throws IllegalArgumentException if {@code budget} is null, zero or negative */
    public void setTimeBudget(Duration budget) {
        Validation.notNull("budget", budget);
        if (budget.isZero() || budget.isNegative()) {
            throw new IllegalArgumentException("budget must be positive, was " + budget);
        }
        this.timeBudget = budget;
    }

    /**
     * Draws every bone, root first, through {@code view}, as the manual's
     * {@code RobotArm.draw(0.01, camera)}.
     *
     * @param deltaTime the time since the last call, in seconds; accepted and ignored, as in the manual
     * @param view what draws, such as the viewer's {@code Camera}
     * @throws IllegalArgumentException if {@code view} is null
     */
    public void draw(double deltaTime, ChainView view) {
        Validation.notNull("view", view);
        chain.update();
        for (Bone bone : bones()) {
            view.drawBone(bone);
        }
    }
}
