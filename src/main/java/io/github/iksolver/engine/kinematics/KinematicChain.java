package io.github.iksolver.engine.kinematics;

import java.util.Arrays;

/**
 * The engine behind {@link Bone}, {@link JointSystem} and {@link IkSolver}: a tree of joints
 * held in flat {@code double} arrays, in radians and length units, with cached forward
 * kinematics. A serial chain is the tree in which each joint's parent is the joint before it.
 *
 * <p>Joints are numbered so that a parent comes before its children ({@code parent(j) < j}, or
 * -1 for a joint on the base). Joint {@code j} has an origin: a rigid transform {@code O_j}
 * (rotation and translation) from the frame of its parent's child link (the world, for a joint on
 * the base) to the joint's frame. The joint then moves its child link by its value {@code q_j}: a
 * rotation {@code Rot(axis_j, q_j)} for a revolute or continuous joint, a translation
 * {@code q_j · axis_j} for a prismatic one, with the axis given in the joint's frame. So
 * {@code F_j = F_parent(j) · O_j · Motion_j}.
 *
 * <p>End effectors are points on links: effector {@code k} sits on the child link of joint
 * {@code effectorJoint(k)} at a fixed tip transform {@code T_k}, so {@code E_k = F_joint · T_k}.
 * Until {@link #addEffector} is called the chain has one effector, on the last joint, whose tip
 * {@link #setTip} sets: the manual's chains never name one.
 *
 * <p>A chain of {@link Bone}s is the case where every origin is a pure translation
 * {@code (L_parent, 0, 0)} (the root's: its world position) and every joint is revolute.
 *
 * <p>Forward kinematics is recomputed only for the subtrees of the joints that changed (joints
 * {@code [j, subtreeEnd(j))} hold joint {@code j}'s subtree, since descendants come later), in
 * O(N), and nothing here allocates once the arrays have grown to the tree's size. Not thread-safe.
 */
public final class KinematicChain {
    public static final byte REVOLUTE = 0;
    public static final byte CONTINUOUS = 1;
    public static final byte PRISMATIC = 2;
    /**
     * The first of a ball joint's three values, its rotation vector ({@link BallRotation}); the
     * other two are {@link #BALL_PART}s. A ball is three joints in a row, each the parent of the
     * next: the first has the origin, all three the frame before the rotation (so each one's
     * position is the ball's centre), the last the rotated frame that children and effectors
     * ride on. Their world axes are the columns of {@code A · J(r)}, A the frame before the
     * rotation and J the left Jacobian: the Jacobian of the additive changes the solvers make.
     */
    public static final byte BALL = 3;
    static final byte BALL_PART = 4;

    private static final double[] IDENTITY = {1, 0, 0, 0, 1, 0, 0, 0, 1};

    private int size;
    private byte[] type = new byte[4];
    /** Per ball's first joint: swing toward Y, swing toward Z, twist minimum, twist maximum (radians). */
    private double[] ballLimits = new double[16];
    /** How many balls: the projections onto their limits are skipped for chains without any. */
    private int balls;
    /** Scratch for a ball's frame: its rotation and its left Jacobian. */
    private final double[] ballRotation = new double[9];
    private final double[] ballJacobian = new double[9];
    private final double[] ballFrameBefore = new double[9];
    /** Origin of each joint: rotation (nine, row-major) and translation (three). */
    private double[] originRotation = new double[36];
    private double[] originTranslation = new double[12];
    /** Whether an origin's rotation is the identity, which the bone chains always have. */
    private boolean[] translationOnly = new boolean[4];
    /**
     * Per joint: 1, 2 or 3 where the axis is +x, +y or +z, the negatives for -x, -y, -z, 0 for any
     * other. Robot descriptions almost always turn joints about a coordinate axis, and a rotation
     * about one touches two columns of the frame with four products each, not nine with three.
     */
    private byte[] axisKind = new byte[4];
    /** Unit axes, three per joint, in the joint's frame. */
    private double[] axis = new double[12];
    private double[] value = new double[4];
    private double[] minimum = new double[4];
    private double[] maximum = new double[4];
    /** The joint whose child link each joint is on; -1 for the base. */
    private int[] parent = new int[4];
    /** One past the last joint of each joint's subtree. */
    private int[] subtreeEnd = new int[4];
    /** Whether joints were appended below others since {@link #subtreeEnd} was last settled. */
    private boolean subtreesStale;
    /** Each joint's children as a list: its first child (-1: none), and each joint's next sibling (-1: the last). */
    private int[] firstChild = {-1, -1, -1, -1};
    private int[] nextSibling = {-1, -1, -1, -1};
    /** Whether every joint's parent is the joint before it: a chain, whose hot loops need no ancestry. */
    private boolean serial = true;

    /** Whether the single effector follows the last joint (no {@link #addEffector} call yet). */
    private boolean chainTip = true;
    private int effectorCount = 1;
    private int[] effectorJoint = {-1};
    /** Each effector's tip transform: rotation (nine, row-major), translation (three). */
    private double[] tipRotation = IDENTITY.clone();
    private double[] tipTranslation = new double[3];
    private boolean[] tipTranslationOnly = {true};

    /** Frame of each joint's child link, nine per joint, row-major. */
    private double[] rotation = new double[36];
    /** World axis of each joint, three per joint. */
    private double[] worldAxis = new double[12];
    /** Origin of each joint in the world, three per joint. */
    private double[] position = new double[12];
    /** Each end effector's position (three) and orientation (nine, row-major) in the world. */
    private double[] effectorPosition = new double[3];
    private double[] effectorRotation = IDENTITY.clone();
    /** The frames of joints in {@code [staleFrom, staleTo)} may be out of date; the rest are current. */
    private int staleFrom;
    private int staleTo;
    private boolean effectorValid;
    /** NaN while stale. */
    private double reach = Double.NaN;
    private long revision;
    /** Counts changes to the joints themselves (geometry, axes, types, limits), not to their values. */
    private long structureRevision;
    /** Whether every value is known to lie within its limits, so that clamping can be skipped. */
    private boolean withinLimits;
    /** Whether the balls' world axes wait to be computed ({@link #writeChainFrames}): a FABRIK pass needs none. */
    private boolean ballAxesStale;
    /** Values and frames handed over by {@link #writeChainFrames} while they are the chain's, or null. */
    private double[] writtenFrames;
    /**
     * Whether {@link #writtenFrames}' values, and their frames, are yet to be copied into the
     * caches: each when first read (the array stays the chain's values until those change).
     */
    private boolean valuesPending;
    private boolean framesPending;
    private final SineCosine trigonometry = new SineCosine();

    public int size() {
        return size;
    }

    /** An independent copy with the same joints, values and limits. */
    public KinematicChain copy() {
        if (valuesPending) {
            copyWrittenValues();
        }
        KinematicChain copy = new KinematicChain();
        copy.size = size;
        copy.type = type.clone();
        copy.ballLimits = ballLimits.clone();
        copy.balls = balls;
        copy.originRotation = originRotation.clone();
        copy.originTranslation = originTranslation.clone();
        copy.translationOnly = translationOnly.clone();
        copy.axisKind = axisKind.clone();
        copy.axis = axis.clone();
        copy.value = value.clone();
        copy.minimum = minimum.clone();
        copy.maximum = maximum.clone();
        copy.parent = parent.clone();
        if (subtreesStale) {
            settleSubtrees();
        }
        copy.subtreeEnd = subtreeEnd.clone();
        copy.firstChild = firstChild.clone();
        copy.nextSibling = nextSibling.clone();
        copy.serial = serial;
        copy.chainTip = chainTip;
        copy.effectorCount = effectorCount;
        copy.effectorJoint = effectorJoint.clone();
        copy.tipRotation = tipRotation.clone();
        copy.tipTranslation = tipTranslation.clone();
        copy.tipTranslationOnly = tipTranslationOnly.clone();
        copy.reach = reach;
        copy.rotation = new double[rotation.length];
        copy.worldAxis = new double[worldAxis.length];
        copy.position = new double[position.length];
        copy.effectorPosition = new double[effectorPosition.length];
        copy.effectorRotation = new double[effectorRotation.length];
        copy.staleTo = size;
        return copy;
    }

    /**
     * An upper bound on the distance from the base's first joint to any end effector: the lengths
     * of the links between the joints and to the tip, plus each prismatic joint's longest travel,
     * the largest over the effectors.
     */
    public double reach() {
        if (!(reach >= 0)) {
            reach = reaches(null);
        }
        return reach;
    }

    /**
     * Sums the reach from each tip back to the base; on the way, if {@code beyond} is not null,
     * writes into it the reach beyond each joint (see {@link #reachesBeyond}). Returns the largest.
     */
    private double reaches(double[] beyond) {
        if (beyond != null) {
            Arrays.fill(beyond, 0, size, 0);
        }
        double largest = 0;
        for (int k = 0; k < effectorCount; k++) {
            double sum = norm(tipTranslation, 3 * k);
            for (int j = effectorJoint(k); j >= 0; j = parent[j]) {
                if (beyond != null) {
                    beyond[j] = Math.max(beyond[j], sum);
                }
                if (parent[j] >= 0) {
                    sum += norm(originTranslation, 3 * j);
                }
                if (type[j] == PRISMATIC) {
                    sum += Math.max(Math.abs(minimum[j]), Math.abs(maximum[j]));
                }
            }
            largest = Math.max(largest, sum);
        }
        return largest;
    }

    /**
     * The first joint on the base's side of effector {@code k}'s path, whose origin no joint
     * moves; -1 for an effector that no joint moves.
     */
    public int pathRoot(int k) {
        int root = -1;
        for (int j = effectorJoint(k); j >= 0; j = parent[j]) {
            root = j;
        }
        return root;
    }

    /**
     * An upper bound on the distance from {@link #pathRoot}'s origin to effector {@code k} in any
     * configuration: the lengths of the links on its path and to its tip, plus each prismatic
     * joint's longest travel.
     */
    public double pathReach(int k) {
        double sum = norm(tipTranslation, 3 * k);
        for (int j = effectorJoint(k); j >= 0; j = parent[j]) {
            if (parent[j] >= 0) {
                sum += norm(originTranslation, 3 * j);
            }
            if (type[j] == PRISMATIC) {
                sum += Math.max(Math.abs(minimum[j]), Math.abs(maximum[j]));
            }
        }
        return sum;
    }

    private static double norm(double[] v, int o) {
        return Math.sqrt(v[o] * v[o] + v[o + 1] * v[o + 1] + v[o + 2] * v[o + 2]);
    }

    /**
     * Appends a joint whose origin is {@code rotation} (row-major, or null for none) and
     * {@code translation}; the axis must be a unit vector, values radians or length units.
     */
    public int add(byte jointType, double[] originRotationRowMajor, double tx, double ty, double tz,
            double axisX, double axisY, double axisZ, double initial, double lower, double upper) {
        return add(size - 1, jointType, originRotationRowMajor, tx, ty, tz, axisX, axisY, axisZ, initial, lower, upper);
    }

    /** Appends a joint on the child link of joint {@code parentJoint} (-1: on the base); otherwise as {@link #add}. */
    public int add(int parentJoint, byte jointType, double[] originRotationRowMajor, double tx, double ty, double tz,
            double axisX, double axisY, double axisZ, double initial, double lower, double upper) {
        if (parentJoint < -1 || parentJoint >= size) {
            throw new IllegalArgumentException("parentJoint must be -1 or a joint before this one, was " + parentJoint);
        }
        if (valuesPending || framesPending) {
            // They describe the chain as it was.
            copyWritten();
        }
        writtenFrames = null;
        if (size == type.length) {
            grow(size * 2);
        }
        int j = size++;
        parent[j] = parentJoint;
        firstChild[j] = -1;
        nextSibling[j] = -1;
        if (parentJoint >= 0) {
            // Appended last, so that children are listed in the order they were added.
            if (firstChild[parentJoint] < 0) {
                firstChild[parentJoint] = j;
            } else {
                int c = firstChild[parentJoint];
                while (nextSibling[c] >= 0) {
                    c = nextSibling[c];
                }
                nextSibling[c] = j;
            }
        }
        serial &= parentJoint == j - 1;
        subtreeEnd[j] = j + 1;
        // The ancestors' ends, once something asks for them: raising them here, up the whole path
        // on every append, made reading a 10,000-link chain quadratic.
        subtreesStale |= parentJoint >= 0;
        type[j] = jointType;
        double[] r = originRotationRowMajor == null ? IDENTITY : originRotationRowMajor;
        System.arraycopy(r, 0, originRotation, 9 * j, 9);
        translationOnly[j] = Arrays.equals(r, IDENTITY);
        originTranslation[3 * j] = tx;
        originTranslation[3 * j + 1] = ty;
        originTranslation[3 * j + 2] = tz;
        axis[3 * j] = axisX;
        axis[3 * j + 1] = axisY;
        axis[3 * j + 2] = axisZ;
        axisKind[j] = axisKind(axisX, axisY, axisZ);
        value[j] = initial;
        withinLimits = false;
        minimum[j] = lower;
        maximum[j] = upper;
        geometryChangedFrom(j);
        return j;
    }

    /**
     * Appends a ball joint on joint {@code parentJoint}'s child link at {@code (tx, ty, tz)} in its
     * frame, unlimited; returns its first joint (its rotated frame is that plus 2).
     */
    public int addBall(int parentJoint, double tx, double ty, double tz) {
        int first = add(parentJoint, BALL, null, tx, ty, tz, 1, 0, 0, 0, Double.NEGATIVE_INFINITY,
                Double.POSITIVE_INFINITY);
        add(first, BALL_PART, null, 0, 0, 0, 0, 1, 0, 0, Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY);
        add(first + 1, BALL_PART, null, 0, 0, 0, 0, 0, 1, 0, Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY);
        setBallLimits(first, Math.PI, Math.PI, -Math.PI, Math.PI);
        balls++;
        return first;
    }

    /** Whether joint {@code joint} is one of a ball's three. */
    public boolean isBall(int joint) {
        return type[joint] == BALL || type[joint] == BALL_PART;
    }

    /** The first joint of the ball that joint {@code joint} belongs to. */
    public int ballStart(int joint) {
        return type[joint] == BALL ? joint : type[joint - 1] == BALL ? joint - 1 : joint - 2;
    }

    /** Sets ball {@code first}'s limits, radians (see {@link BallRotation}). */
    public void setBallLimits(int first, double swingY, double swingZ, double twistMin, double twistMax) {
        ballLimits[4 * first] = swingY;
        ballLimits[4 * first + 1] = swingZ;
        ballLimits[4 * first + 2] = twistMin;
        ballLimits[4 * first + 3] = twistMax;
        withinLimits = false;
        structureRevision++;
    }

    /** Limit {@code which} (0 swing toward Y, 1 toward Z, 2 twist minimum, 3 twist maximum) of ball {@code first}. */
    public double ballLimit(int first, int which) {
        return ballLimits[4 * first + which];
    }

    /** Moves every ball's rotation onto its limits in {@code values}; returns whether any moved. */
    private boolean projectBalls(double[] values) {
        boolean changed = false;
        for (int j = 0; j < size; j++) {
            if (type[j] == BALL) {
                int l = 4 * j;
                changed |= BallRotation.project(values, j, ballLimits[l], ballLimits[l + 1], ballLimits[l + 2],
                        ballLimits[l + 3]);
            }
        }
        return changed;
    }

    /** The frames of ball {@code first}'s three joints (see {@link #BALL}). */
    private void ballFrame(int first) {
        int up = parent[first];
        int o = 3 * first;
        double[] a = ballFrameBefore;
        double tx = originTranslation[o];
        double ty = originTranslation[o + 1];
        double tz = originTranslation[o + 2];
        int q = 9 * first;
        if (up < 0) {
            System.arraycopy(originRotation, q, a, 0, 9);
            position[o] = tx;
            position[o + 1] = ty;
            position[o + 2] = tz;
        } else {
            int p = 9 * up;
            int u = 3 * up;
            for (int row = 0; row < 3; row++) {
                position[o + row] = position[u + row] + rotation[p + 3 * row] * tx + rotation[p + 3 * row + 1] * ty
                        + rotation[p + 3 * row + 2] * tz;
                for (int column = 0; column < 3; column++) {
                    a[3 * row + column] = rotation[p + 3 * row] * originRotation[q + column]
                            + rotation[p + 3 * row + 1] * originRotation[q + 3 + column]
                            + rotation[p + 3 * row + 2] * originRotation[q + 6 + column];
                }
            }
        }
        double rx = value[first];
        double ry = value[first + 1];
        double rz = value[first + 2];
        BallRotation.matrixAndJacobian(rx, ry, rz, ballRotation, ballJacobian);
        for (int k = 0; k < 3; k++) {
            int slot = first + k;
            System.arraycopy(position, o, position, 3 * slot, 3);
            System.arraycopy(a, 0, rotation, 9 * slot, 9);
            for (int row = 0; row < 3; row++) {
                worldAxis[3 * slot + row] = a[3 * row] * ballJacobian[k] + a[3 * row + 1] * ballJacobian[3 + k]
                        + a[3 * row + 2] * ballJacobian[6 + k];
            }
        }
        int last = 9 * (first + 2);
        for (int row = 0; row < 3; row++) {
            for (int column = 0; column < 3; column++) {
                rotation[last + 3 * row + column] = a[3 * row] * ballRotation[column]
                        + a[3 * row + 1] * ballRotation[3 + column] + a[3 * row + 2] * ballRotation[6 + column];
            }
        }
    }

    private void grow(int capacity) {
        type = Arrays.copyOf(type, capacity);
        ballLimits = Arrays.copyOf(ballLimits, 4 * capacity);
        originRotation = Arrays.copyOf(originRotation, 9 * capacity);
        originTranslation = Arrays.copyOf(originTranslation, 3 * capacity);
        translationOnly = Arrays.copyOf(translationOnly, capacity);
        axisKind = Arrays.copyOf(axisKind, capacity);
        axis = Arrays.copyOf(axis, 3 * capacity);
        value = Arrays.copyOf(value, capacity);
        minimum = Arrays.copyOf(minimum, capacity);
        maximum = Arrays.copyOf(maximum, capacity);
        parent = Arrays.copyOf(parent, capacity);
        subtreeEnd = Arrays.copyOf(subtreeEnd, capacity);
        firstChild = Arrays.copyOf(firstChild, capacity);
        nextSibling = Arrays.copyOf(nextSibling, capacity);
        rotation = Arrays.copyOf(rotation, 9 * capacity);
        worldAxis = Arrays.copyOf(worldAxis, 3 * capacity);
        position = Arrays.copyOf(position, 3 * capacity);
    }

    /** The joint whose child link joint {@code joint} is on, or -1 for the base. */
    public int parent(int joint) {
        return parent[joint];
    }

    /** Whether the joints form one chain, each on the one before it. */
    public boolean isSerial() {
        return serial;
    }

    /**
     * Adds an end effector on the child link of joint {@code joint} at the tip transform given
     * ({@code rotationRowMajor} may be null for none); returns its index. The first call replaces
     * the chain's single effector on the last joint.
     */
    public int addEffector(int joint, double[] rotationRowMajor, double tx, double ty, double tz) {
        if (joint < 0 || joint >= size) {
            throw new IllegalArgumentException("joint must be a joint of the tree, was " + joint);
        }
        if (chainTip) {
            chainTip = false;
            effectorCount = 0;
        }
        int k = effectorCount++;
        if (effectorJoint.length < effectorCount) {
            int capacity = 2 * effectorCount;
            effectorJoint = Arrays.copyOf(effectorJoint, capacity);
            tipRotation = Arrays.copyOf(tipRotation, 9 * capacity);
            tipTranslation = Arrays.copyOf(tipTranslation, 3 * capacity);
            tipTranslationOnly = Arrays.copyOf(tipTranslationOnly, capacity);
            effectorPosition = Arrays.copyOf(effectorPosition, 3 * capacity);
            effectorRotation = Arrays.copyOf(effectorRotation, 9 * capacity);
        }
        effectorJoint[k] = joint;
        setTip(k, rotationRowMajor, tx, ty, tz);
        return k;
    }

    public int effectorCount() {
        return effectorCount;
    }

    /**
     * Removes every end effector, for the caller to add them again ({@link #addEffector}) as the tree's structure
     * changed.
     */
    public void clearEffectors() {
        chainTip = false;
        effectorCount = 0;
        geometryChangedFrom(size);
    }

    /** The joint whose child link effector {@code effector} is on. */
    public int effectorJoint(int effector) {
        return chainTip ? size - 1 : effectorJoint[effector];
    }

    /**
     * Whether effector {@code effector} moves with every joint (the chain's case), so that its Jacobian has no zero
     * column.
     */
    private boolean dependsOnAll(int effector) {
        return serial && effectorJoint(effector) == size - 1;
    }

    /**
     * The frames of joint {@code joint}'s subtree (and the end effectors) are stale; {@code size}
     * means the tips alone, -1 every joint (a tree may have several joints on its base).
     */
    private void changedFrom(int joint) {
        if (joint < 0) {
            allChanged();
            return;
        }
        if (valuesPending || framesPending) {
            // The frames outside the stale range must be current.
            copyWritten();
        }
        // And the values are no longer the ones handed over.
        writtenFrames = null;
        if (joint < size) {
            // The joint appended last has no descendants: no need to settle the others' ends for it.
            markStale(joint, joint == size - 1 ? size : subtreeEnd(joint));
        }
        effectorValid = false;
        revision++;
    }

    /** Adds the joints {@code [from, to)} to the range whose frames are out of date. */
    private void markStale(int from, int to) {
        if (staleFrom >= staleTo) {
            staleFrom = from;
            staleTo = to;
        } else {
            staleFrom = Math.min(staleFrom, from);
            staleTo = Math.max(staleTo, to);
        }
    }

    /** A length or the tip changed from {@code joint} on: the frames and the reach are stale. */
    private void geometryChangedFrom(int joint) {
        changedFrom(joint);
        reach = Double.NaN;
        structureRevision++;
    }

    /** Counts changes to the joints other than their values, so that a copy can tell it is out of date. */
    public long structureRevision() {
        return structureRevision;
    }

    /** Counts changes that move the end effector, so that an evaluation of it can be reused. */
    public long revision() {
        return revision;
    }

    /** Sets the fixed transform from the last joint's child frame to the end effector (effector 0). */
    public void setTip(double[] rotationRowMajor, double tx, double ty, double tz) {
        setTip(0, rotationRowMajor, tx, ty, tz);
    }

    /** Sets the fixed transform from effector {@code effector}'s link frame to the effector. */
    public void setTip(int effector, double[] rotationRowMajor, double tx, double ty, double tz) {
        double[] r = rotationRowMajor == null ? IDENTITY : rotationRowMajor;
        System.arraycopy(r, 0, tipRotation, 9 * effector, 9);
        tipTranslationOnly[effector] = Arrays.equals(r, IDENTITY);
        tipTranslation[3 * effector] = tx;
        tipTranslation[3 * effector + 1] = ty;
        tipTranslation[3 * effector + 2] = tz;
        geometryChangedFrom(size);
    }

    /** Whether joint {@code joint}'s origin is a translation alone (its rotation the identity). */
    public boolean originIsTranslationOnly(int joint) {
        return translationOnly[joint];
    }

    public boolean tipIsTranslationOnly(int effector) {
        return tipTranslationOnly[effector];
    }

    public byte type(int joint) {
        return type[joint];
    }

    /**
     * Makes a rotating joint revolute (limited) or continuous (wrapping); its value stays as it is until the next
     * clamp.
     */
    public void setType(int joint, byte jointType) {
        type[joint] = jointType;
        withinLimits = false;
        geometryChangedFrom(joint);
    }

    /**
     * Writes, for each joint, an upper bound on the distance from that joint's origin to the end
     * effector in any configuration: the links after it, the tip and the travel of the prismatic
     * joints after it, the largest over the effectors it moves. A rotation of joint {@code j} by
     * {@code Δ} moves an end effector at most {@code Δ · beyond[j]}.
     */
    public void reachesBeyond(double[] beyond) {
        reaches(beyond);
    }

    /** Coordinate {@code component} of joint {@code joint}'s origin translation. */
    public double originTranslation(int joint, int component) {
        return originTranslation[3 * joint + component];
    }

    public void setOriginTranslation(int joint, double x, double y, double z) {
        originTranslation[3 * joint] = x;
        originTranslation[3 * joint + 1] = y;
        originTranslation[3 * joint + 2] = z;
        geometryChangedFrom(joint);
    }

    public double tipTranslation(int component) {
        return tipTranslation[component];
    }

    /** Coordinate {@code component} of effector {@code effector}'s tip translation. */
    public double tipTranslation(int effector, int component) {
        return tipTranslation[3 * effector + component];
    }

    public void setTipTranslation(int effector, double x, double y, double z) {
        int r = 9 * effector;
        tipTranslation[3 * effector] = x;
        tipTranslation[3 * effector + 1] = y;
        tipTranslation[3 * effector + 2] = z;
        tipTranslationOnly[effector] = Arrays.equals(tipRotation, r, r + 9, IDENTITY, 0, 9);
        geometryChangedFrom(size);
    }

    public double axis(int joint, int component) {
        return axis[3 * joint + component];
    }

    private static byte axisKind(double x, double y, double z) {
        if (y == 0 && z == 0 && Math.abs(x) == 1) {
            return (byte) (x > 0 ? 1 : -1);
        }
        if (x == 0 && z == 0 && Math.abs(y) == 1) {
            return (byte) (y > 0 ? 2 : -2);
        }
        if (x == 0 && y == 0 && Math.abs(z) == 1) {
            return (byte) (z > 0 ? 3 : -3);
        }
        return 0;
    }

    public void setAxis(int joint, double x, double y, double z) {
        axis[3 * joint] = x;
        axis[3 * joint + 1] = y;
        axis[3 * joint + 2] = z;
        axisKind[joint] = axisKind(x, y, z);
        changedFrom(joint);
        structureRevision++;
    }

    public double value(int joint) {
        if (valuesPending) {
            copyWrittenValues();
        }
        return value[joint];
    }

    public void setValue(int joint, double newValue) {
        if (valuesPending || framesPending) {
            copyWritten();
        }
        value[joint] = newValue;
        withinLimits = false;
        changedFrom(joint);
    }

    public double minimum(int joint) {
        return minimum[joint];
    }

    public double maximum(int joint) {
        return maximum[joint];
    }

    /** The joint's lower limit as users see it: -∞ for a continuous joint, whose stored limits do not bind. */
    public double lowerLimit(int joint) {
        return type[joint] == CONTINUOUS ? Double.NEGATIVE_INFINITY : minimum[joint];
    }

    /** The joint's upper limit as users see it: +∞ for a continuous joint. */
    public double upperLimit(int joint) {
        return type[joint] == CONTINUOUS ? Double.POSITIVE_INFINITY : maximum[joint];
    }

    public void setLimits(int joint, double lower, double upper) {
        minimum[joint] = lower;
        maximum[joint] = upper;
        withinLimits = false;
        reach = Double.NaN;
        structureRevision++;
    }

    public void copyValuesTo(double[] destination) {
        if (valuesPending) {
            copyWrittenValues();
        }
        System.arraycopy(value, 0, destination, 0, size);
    }

    public void setValues(double[] source) {
        System.arraycopy(source, 0, value, 0, size);
        withinLimits = false;
        allChanged();
    }

    /**
     * Takes the values and frames of a serial chain on translation-only origins, every link a ball
     * (see {@link #BALL}) or a revolute joint, as a sweep computed them: per link,
     * {@value #FRAME_STRIDE} numbers from {@code 16 i}: its rotated frame (row-major; for a ball,
     * the frame before its rotation is the previous link's rotated frame, the identity for the
     * first), its joint's position, and its value: a revolute joint's angle as its cosine and sine
     * (of any common length), or a ball's rotation as a quaternion {@code (w, x, y, z)} of any
     * length; the values lie within their limits. Then the effector's position. For a sweep that
     * has it all at hand ({@link BallChainFabrik}, {@link HingeChainFabrik}): nothing is computed
     * again, and nothing is copied until it is read ({@link #settle}): a FABRIK frame of the main
     * loop reads none, so an angle or a ball's rotation vector is made only when its value is
     * asked for, and a world axis when a Jacobian is. The chain keeps {@code frames} while they
     * hold its values: the caller must not change the array until the values change (or it hands
     * over another).
     */
    public void writeChainFrames(double[] frames, int links, double ex, double ey, double ez) {
        allChanged();
        writtenFrames = frames;
        valuesPending = true;
        framesPending = true;
        withinLimits = true;
        staleFrom = size;
        staleTo = size;
        ballAxesStale = balls > 0;
        effectorPosition[0] = ex;
        effectorPosition[1] = ey;
        effectorPosition[2] = ez;
        // The tip is a translation: the effector turns with the last frame.
        System.arraycopy(frames, FRAME_STRIDE * (links - 1), effectorRotation, 0, 9);
        effectorValid = true;
    }

    /** Numbers per link in {@link #writeChainFrames}'s array. */
    public static final int FRAME_STRIDE = 16;

    /**
     * The frames last handed over by {@link #writeChainFrames} while they still hold the values, or null: the pass
     * reads where it left the links.
     */
    public double[] writtenChainFrames() {
        return writtenFrames;
    }

    /**
     * Copies the frames {@link #writeChainFrames} was given into the frame caches, a revolute joint's world axis with
     * them.
     */
    private void copyWrittenFrames() {
        double[] frames = writtenFrames;
        framesPending = false;
        int fo = 0;
        for (int j = 0; j < size; fo += FRAME_STRIDE) {
            int links = type[j] == BALL ? 3 : 1;
            for (int k = 0; k < links; k++) {
                int slot = j + k;
                position[3 * slot] = frames[fo + 9];
                position[3 * slot + 1] = frames[fo + 10];
                position[3 * slot + 2] = frames[fo + 11];
                if (k == links - 1) {
                    System.arraycopy(frames, fo, rotation, 9 * slot, 9);
                } else if (fo == 0) {
                    System.arraycopy(IDENTITY, 0, rotation, 9 * slot, 9);
                } else {
                    System.arraycopy(frames, fo - FRAME_STRIDE, rotation, 9 * slot, 9);
                }
            }
            if (links == 1) {
                // The rotation about the axis leaves it: the world axis is the rotated frame's.
                for (int row = 0; row < 3; row++) {
                    worldAxis[3 * j + row] = frames[fo + 3 * row] * axis[3 * j] + frames[fo + 3 * row + 1] * axis[3 * j
                            + 1]
                            + frames[fo + 3 * row + 2] * axis[3 * j + 2];
                }
            }
            j += links;
        }
    }

    /**
     * Copies the values {@link #writeChainFrames} was given: a revolute joint's angle, a ball's rotation vector from
     * its quaternion.
     */
    private void copyWrittenValues() {
        double[] frames = writtenFrames;
        valuesPending = false;
        int fo = 0;
        for (int j = 0; j < size; fo += FRAME_STRIDE) {
            if (type[j] == BALL) {
                BallRotation.fromQuaternion(frames[fo + 12], frames[fo + 13], frames[fo + 14], frames[fo + 15], value,
                        j);
                j += 3;
            } else {
                // Clamped as well: the arctangent of a limit's cosine and sine is the limit to an ulp.
                double angle = Arctangent.atan2(frames[fo + 13], frames[fo + 12]);
                value[j] = type[j] == CONTINUOUS ? wrap(angle) : Math.max(minimum[j], Math.min(maximum[j], angle));
                j++;
            }
        }
    }

    /** Copies whatever {@link #writeChainFrames} left waiting: values and frames. */
    private void copyWritten() {
        if (valuesPending) {
            copyWrittenValues();
        }
        if (framesPending) {
            copyWrittenFrames();
        }
    }

    /**
     * A configuration saved to go back to ({@link PassKeeper}): the values, or, while the chain
     * holds frames handed over by {@link #writeChainFrames}, those frames themselves (nothing is
     * converted to save them; their owner writes its next sweep into another array).
     */
    public static final class Saved {
        private double[] values = new double[0];
        private double[] frames;
        private int links;
        private final double[] effector = new double[3];
    }

    /** Saves the present values into {@code saved}. */
    public void save(Saved saved) {
        if (writtenFrames != null) {
            saved.frames = writtenFrames;
            saved.links = linkCount();
            System.arraycopy(effectorPosition, 0, saved.effector, 0, 3);
            return;
        }
        saved.frames = null;
        if (saved.values.length < size) {
            saved.values = new double[size];
        }
        System.arraycopy(value, 0, saved.values, 0, size);
    }

    /** Puts back the values {@link #save} saved (the chain's joints unchanged since). */
    public void restore(Saved saved) {
        if (saved.frames != null) {
            writeChainFrames(saved.frames, saved.links, saved.effector[0], saved.effector[1], saved.effector[2]);
        } else {
            setValues(saved.values);
        }
    }

    /** Links of a chain of balls and single joints: a ball counts once. */
    private int linkCount() {
        int links = 0;
        for (int j = 0; j < size; j += type[j] == BALL ? 3 : 1) {
            links++;
        }
        return links;
    }

    /** Makes the values, frames and world axes current where {@link #writeChainFrames} left them waiting. */
    private void settle() {
        copyWritten();
        if (ballAxesStale) {
            computeBallAxes();
        }
    }

    /**
     * Every ball's world axes ({@code A · J_l(r)}, see {@link #BALL}) from its frame before its rotation and its
     * values.
     */
    private void computeBallAxes() {
        ballAxesStale = false;
        for (int first = 0; first < size; first++) {
            if (type[first] == BALL) {
                BallRotation.matrixAndJacobian(value[first], value[first + 1], value[first + 2], ballRotation,
                        ballJacobian);
                int b = 9 * first;
                for (int k = 0; k < 3; k++) {
                    int slot = first + k;
                    for (int row = 0; row < 3; row++) {
                        worldAxis[3 * slot + row] = rotation[b + 3 * row] * ballJacobian[k]
                                + rotation[b + 3 * row + 1] * ballJacobian[3 + k]
                                + rotation[b + 3 * row + 2] * ballJacobian[6 + k];
                    }
                }
            }
        }
    }

    /**
     * {@link #setValues(double[])} for values known to lie within their limits (a pass that kept them), so that the
     * next clamp is skipped.
     */
    void setValuesWithinLimits(double[] source) {
        System.arraycopy(source, 0, value, 0, size);
        withinLimits = true;
        allChanged();
    }

    /** Every frame is stale: the hot path of a line search, kept small enough to inline. */
    private void allChanged() {
        writtenFrames = null;
        valuesPending = false;
        framesPending = false;
        staleFrom = 0;
        staleTo = size;
        effectorValid = false;
        revision++;
    }

    /**
     * Sets every value to {@code base[j] + fraction * step[j]}, within the limits (the solvers'
     * steps aim inside them; this also absorbs the last ulp of rounding), wrapping continuous joints.
     */
    public void setValues(double[] base, double[] step, double fraction) {
        if (balls > 0 || valuesPending || framesPending) {
            for (int j = 0; j < size; j++) {
                double v = base[j] + fraction * step[j];
                value[j] = type[j] == CONTINUOUS ? wrap(v) : Math.max(minimum[j], Math.min(maximum[j], v));
            }
            if (balls > 0) {
                projectBalls(value);
            }
            withinLimits = true;
            allChanged();
            return;
        }
        // Only the joints whose values change make frames stale: a line search that halves one
        // component's share of a step and keeps another's recomputes the first alone.
        int first = size;
        int end = 0;
        for (int j = 0; j < size; j++) {
            double v = base[j] + fraction * step[j];
            v = type[j] == CONTINUOUS ? wrap(v) : Math.max(minimum[j], Math.min(maximum[j], v));
            if (Double.doubleToRawLongBits(v) != Double.doubleToRawLongBits(value[j])) {
                value[j] = v;
                if (first == size) {
                    first = j;
                }
                // A chain's subtree is the rest of it.
                if (!serial) {
                    end = Math.max(end, subtreeEnd(j));
                }
            }
        }
        withinLimits = true;
        if (first == size) {
            return;
        }
        if (serial) {
            end = size;
        }
        writtenFrames = null;
        markStale(first, end);
        effectorValid = false;
        revision++;
    }

    /** An angle in {@code (-π, π]}. */
    public static double wrap(double angle) {
        if (angle > -Math.PI && angle <= Math.PI) {
            return angle;
        }
        double wrapped = Math.IEEEremainder(angle, 2 * Math.PI);
        return wrapped <= -Math.PI ? wrapped + 2 * Math.PI : wrapped;
    }

    /** Moves every value outside its limits onto the nearer limit, and wraps continuous joints. */
    public void clampIntoLimits() {
        if (withinLimits) {
            return;
        }
        if (valuesPending) {
            copyWrittenValues();
        }
        for (int j = 0; j < size; j++) {
            double v = type[j] == CONTINUOUS ? wrap(value[j]) : Math.max(minimum[j], Math.min(maximum[j], value[j]));
            if (v != value[j]) {
                setValue(j, v);
            }
        }
        if (balls > 0 && projectBalls(value)) {
            allChanged();
        }
        withinLimits = true;
    }

    /**
     * Brings the frames of joints {@code 0..joint} up to date and leaves the rest as stale as they
     * were: a sweep from the root that changes each joint in turn and reads the next one's frame
     * recomputes each frame once, not once a joint above it changed. The effectors are not
     * computed.
     */
    public void updateThrough(int joint) {
        int end = Math.min(Math.min(staleTo, size), joint + 1);
        if (staleFrom >= end) {
            return;
        }
        int j = staleFrom;
        while (j < end) {
            if (type[j] >= BALL) {
                // A ball's three joints at once, from its first, whichever of them changed.
                int first = ballStart(j);
                ballFrame(first);
                j = first + 3;
            } else {
                frame(j);
                j++;
            }
        }
        staleFrom = j;
        if (staleFrom >= staleTo) {
            staleFrom = size;
            staleTo = size;
        }
    }

    /** Element {@code (row, column)} of effector {@code effector}'s tip rotation, in its joint's child frame. */
    public double tipRotation(int effector, int row, int column) {
        return tipRotation[9 * effector + 3 * row + column];
    }

    /**
     * Brings the cached frames up to date: those of the subtrees that changed. A joint in the range
     * whose parent lies before it was not changed, so that parent's frame is current already.
     */
    public void update() {
        updateThrough(size - 1);
        if (!effectorValid) {
            computeEffectors();
        }
    }

    private void computeEffectors() {
        for (int k = 0; k < effectorCount; k++) {
            computeEffector(k);
        }
        effectorValid = true;
    }

    private void frame(int j) {
        int r = 9 * j;
        int up = parent[j];
        int p = 9 * up;
        int o = 3 * j;
        // A = F_(j-1) · O_j: the joint's frame. Rows of the parent rotation times the origin.
        double a00, a01, a02, a10, a11, a12, a20, a21, a22;
        double tx = originTranslation[o];
        double ty = originTranslation[o + 1];
        double tz = originTranslation[o + 2];
        if (up < 0) {
            if (translationOnly[j]) {
                a00 = 1; a01 = 0; a02 = 0; a10 = 0; a11 = 1; a12 = 0; a20 = 0; a21 = 0; a22 = 1;
            } else {
                int q = 9 * j;
                a00 = originRotation[q]; a01 = originRotation[q + 1]; a02 = originRotation[q + 2];
                a10 = originRotation[q + 3]; a11 = originRotation[q + 4]; a12 = originRotation[q + 5];
                a20 = originRotation[q + 6]; a21 = originRotation[q + 7]; a22 = originRotation[q + 8];
            }
            position[o] = tx;
            position[o + 1] = ty;
            position[o + 2] = tz;
        } else {
            double f00 = rotation[p], f01 = rotation[p + 1], f02 = rotation[p + 2];
            double f10 = rotation[p + 3], f11 = rotation[p + 4], f12 = rotation[p + 5];
            double f20 = rotation[p + 6], f21 = rotation[p + 7], f22 = rotation[p + 8];
            int u = 3 * up;
            double px = position[u];
            double py = position[u + 1];
            double pz = position[u + 2];
            position[o] = px + f00 * tx + f01 * ty + f02 * tz;
            position[o + 1] = py + f10 * tx + f11 * ty + f12 * tz;
            position[o + 2] = pz + f20 * tx + f21 * ty + f22 * tz;
            if (translationOnly[j]) {
                a00 = f00; a01 = f01; a02 = f02; a10 = f10; a11 = f11; a12 = f12; a20 = f20; a21 = f21; a22 = f22;
            } else {
                int q = 9 * j;
                double o00 = originRotation[q], o01 = originRotation[q + 1], o02 = originRotation[q + 2];
                double o10 = originRotation[q + 3], o11 = originRotation[q + 4], o12 = originRotation[q + 5];
                double o20 = originRotation[q + 6], o21 = originRotation[q + 7], o22 = originRotation[q + 8];
                a00 = f00 * o00 + f01 * o10 + f02 * o20;
                a01 = f00 * o01 + f01 * o11 + f02 * o21;
                a02 = f00 * o02 + f01 * o12 + f02 * o22;
                a10 = f10 * o00 + f11 * o10 + f12 * o20;
                a11 = f10 * o01 + f11 * o11 + f12 * o21;
                a12 = f10 * o02 + f11 * o12 + f12 * o22;
                a20 = f20 * o00 + f21 * o10 + f22 * o20;
                a21 = f20 * o01 + f21 * o11 + f22 * o21;
                a22 = f20 * o02 + f21 * o12 + f22 * o22;
            }
        }
        double ax = axis[o];
        double ay = axis[o + 1];
        double az = axis[o + 2];
        // The axis in the world; a rotation about it leaves it where it is.
        double wx = a00 * ax + a01 * ay + a02 * az;
        double wy = a10 * ax + a11 * ay + a12 * az;
        double wz = a20 * ax + a21 * ay + a22 * az;
        worldAxis[o] = wx;
        worldAxis[o + 1] = wy;
        worldAxis[o + 2] = wz;
        if (type[j] == PRISMATIC) {
            double q = value[j];
            position[o] += wx * q;
            position[o + 1] += wy * q;
            position[o + 2] += wz * q;
            rotation[r] = a00; rotation[r + 1] = a01; rotation[r + 2] = a02;
            rotation[r + 3] = a10; rotation[r + 4] = a11; rotation[r + 5] = a12;
            rotation[r + 6] = a20; rotation[r + 7] = a21; rotation[r + 8] = a22;
            return;
        }
        trigonometry.compute(value[j]);
        double c = trigonometry.cosine();
        double s = trigonometry.sine();
        int kind = axisKind[j];
        if (kind != 0) {
            // R = A · Rot(axis, q) about a coordinate axis: the axis's column stays, the other two turn.
            if (kind < 0) {
                s = -s;
                kind = -kind;
            }
            if (kind == 3) {
                rotation[r] = c * a00 + s * a01;
                rotation[r + 1] = c * a01 - s * a00;
                rotation[r + 2] = a02;
                rotation[r + 3] = c * a10 + s * a11;
                rotation[r + 4] = c * a11 - s * a10;
                rotation[r + 5] = a12;
                rotation[r + 6] = c * a20 + s * a21;
                rotation[r + 7] = c * a21 - s * a20;
                rotation[r + 8] = a22;
            } else if (kind == 2) {
                rotation[r] = c * a00 - s * a02;
                rotation[r + 1] = a01;
                rotation[r + 2] = c * a02 + s * a00;
                rotation[r + 3] = c * a10 - s * a12;
                rotation[r + 4] = a11;
                rotation[r + 5] = c * a12 + s * a10;
                rotation[r + 6] = c * a20 - s * a22;
                rotation[r + 7] = a21;
                rotation[r + 8] = c * a22 + s * a20;
            } else {
                rotation[r] = a00;
                rotation[r + 1] = c * a01 + s * a02;
                rotation[r + 2] = c * a02 - s * a01;
                rotation[r + 3] = a10;
                rotation[r + 4] = c * a11 + s * a12;
                rotation[r + 5] = c * a12 - s * a11;
                rotation[r + 6] = a20;
                rotation[r + 7] = c * a21 + s * a22;
                rotation[r + 8] = c * a22 - s * a21;
            }
            return;
        }
        double t = 1 - c;
        // Rodrigues' rotation about the unit axis, row-major.
        double l00 = t * ax * ax + c;
        double l01 = t * ax * ay - s * az;
        double l02 = t * ax * az + s * ay;
        double l10 = t * ax * ay + s * az;
        double l11 = t * ay * ay + c;
        double l12 = t * ay * az - s * ax;
        double l20 = t * ax * az - s * ay;
        double l21 = t * ay * az + s * ax;
        double l22 = t * az * az + c;
        rotation[r] = a00 * l00 + a01 * l10 + a02 * l20;
        rotation[r + 1] = a00 * l01 + a01 * l11 + a02 * l21;
        rotation[r + 2] = a00 * l02 + a01 * l12 + a02 * l22;
        rotation[r + 3] = a10 * l00 + a11 * l10 + a12 * l20;
        rotation[r + 4] = a10 * l01 + a11 * l11 + a12 * l21;
        rotation[r + 5] = a10 * l02 + a11 * l12 + a12 * l22;
        rotation[r + 6] = a20 * l00 + a21 * l10 + a22 * l20;
        rotation[r + 7] = a20 * l01 + a21 * l11 + a22 * l21;
        rotation[r + 8] = a20 * l02 + a21 * l12 + a22 * l22;
    }

    /** E_k = F_joint · T_k. */
    private void computeEffector(int k) {
        int e = 3 * k;
        int j = effectorJoint(k);
        int r = 9 * j;
        int p = 3 * j;
        double[] f = rotation;
        double tx = tipTranslation[e];
        double ty = tipTranslation[e + 1];
        double tz = tipTranslation[e + 2];
        effectorPosition[e] = position[p] + f[r] * tx + f[r + 1] * ty + f[r + 2] * tz;
        effectorPosition[e + 1] = position[p + 1] + f[r + 3] * tx + f[r + 4] * ty + f[r + 5] * tz;
        effectorPosition[e + 2] = position[p + 2] + f[r + 6] * tx + f[r + 7] * ty + f[r + 8] * tz;
        int out = 9 * k;
        if (tipTranslationOnly[k]) {
            System.arraycopy(f, r, effectorRotation, out, 9);
            return;
        }
        for (int row = 0; row < 3; row++) {
            for (int column = 0; column < 3; column++) {
                effectorRotation[out + 3 * row + column] = f[r + 3 * row] * tipRotation[out + column]
                        + f[r + 3 * row + 1] * tipRotation[out + 3 + column]
                        + f[r + 3 * row + 2] * tipRotation[out + 6 + column];
            }
        }
    }

    /** After {@link #update()}: coordinate {@code component} of joint {@code joint}'s origin. */
    public double position(int joint, int component) {
        if (framesPending) {
            copyWrittenFrames();
        }
        return position[3 * joint + component];
    }

    /** After {@link #update()}: coordinate {@code component} of joint {@code joint}'s unit axis in the world. */
    public double worldAxis(int joint, int component) {
        if (framesPending || ballAxesStale) {
            settle();
        }
        return worldAxis[3 * joint + component];
    }

    /** The first child joint of joint {@code joint}, or -1 for none. */
    public int firstChild(int joint) {
        return firstChild[joint];
    }

    /** The next child of joint {@code joint}'s parent after it, or -1 after the last. */
    public int nextSibling(int joint) {
        return nextSibling[joint];
    }

    /** The end of joint {@code joint}'s subtree: its descendants are the joints {@code (joint, subtreeEnd(joint))}. */
    public int subtreeEnd(int joint) {
        if (subtreesStale) {
            settleSubtrees();
        }
        return subtreeEnd[joint];
    }

    /** Each joint's subtree ends where its last descendant's does: one pass from the last joint back. */
    private void settleSubtrees() {
        for (int j = 0; j < size; j++) {
            subtreeEnd[j] = j + 1;
        }
        for (int j = size - 1; j >= 0; j--) {
            int p = parent[j];
            if (p >= 0 && subtreeEnd[j] > subtreeEnd[p]) {
                subtreeEnd[p] = subtreeEnd[j];
            }
        }
        subtreesStale = false;
    }

    /** After {@link #update()}: element {@code (row, column)} of the frame of joint {@code joint}'s child link. */
    public double rotation(int joint, int row, int column) {
        if (framesPending) {
            copyWrittenFrames();
        }
        return rotation[9 * joint + 3 * row + column];
    }

    /** After {@link #update()}: coordinate {@code component} of the (first) end effector's position. */
    public double effector(int component) {
        return effectorPosition[component];
    }

    /** After {@link #update()}: coordinate {@code component} of effector {@code effector}'s position. */
    public double effector(int effector, int component) {
        return effectorPosition[3 * effector + component];
    }

    /**
     * After {@link #update()}: the squared distance of effector {@code effector} from the point at {@code
     * point[offset..offset + 2]}.
     */
    public double effectorDistanceSquared(int effector, double[] point, int offset) {
        double dx = effectorPosition[3 * effector] - point[offset];
        double dy = effectorPosition[3 * effector + 1] - point[offset + 1];
        double dz = effectorPosition[3 * effector + 2] - point[offset + 2];
        return dx * dx + dy * dy + dz * dz;
    }

    /** After {@link #update()}: element {@code (row, column)} of effector {@code effector}'s orientation. */
    public double effectorRotation(int effector, int row, int column) {
        return effectorRotation[9 * effector + 3 * row + column];
    }

    /**
     * After {@link #update()}: writes the Jacobian of the (first) end-effector position (per radian,
     * or per length unit for a prismatic joint) into {@code columns}, {@code stride} values per joint
     * from {@code offset}: {@code worldAxis_j × (effector − p_j)}, or {@code worldAxis_j} for a
     * prismatic joint; zero for a joint that does not move the effector.
     */
    public void positionJacobian(double[] columns, int stride, int offset) {
        positionJacobian(0, columns, stride, offset);
    }

    /** The same for effector {@code effector}. */
    public void positionJacobian(int effector, double[] columns, int stride, int offset) {
        if (framesPending || ballAxesStale) {
            settle();
        }
        double ex = effectorPosition[3 * effector];
        double ey = effectorPosition[3 * effector + 1];
        double ez = effectorPosition[3 * effector + 2];
        if (dependsOnAll(effector)) {
            for (int j = 0; j < size; j++) {
                positionColumn(j, ex, ey, ez, columns, stride * j + offset);
            }
            return;
        }
        clearColumns(columns, stride, offset);
        for (int j = effectorJoint(effector); j >= 0; j = parent[j]) {
            positionColumn(j, ex, ey, ez, columns, stride * j + offset);
        }
    }

    private void positionColumn(int j, double ex, double ey, double ez, double[] columns, int o) {
        double wx = worldAxis[3 * j];
        double wy = worldAxis[3 * j + 1];
        double wz = worldAxis[3 * j + 2];
        if (type[j] == PRISMATIC) {
            columns[o] = wx;
            columns[o + 1] = wy;
            columns[o + 2] = wz;
            return;
        }
        double dx = ex - position[3 * j];
        double dy = ey - position[3 * j + 1];
        double dz = ez - position[3 * j + 2];
        columns[o] = wy * dz - wz * dy;
        columns[o + 1] = wz * dx - wx * dz;
        columns[o + 2] = wx * dy - wy * dx;
    }

    private void clearColumns(double[] columns, int stride, int offset) {
        for (int j = 0; j < size; j++) {
            int o = stride * j + offset;
            columns[o] = 0;
            columns[o + 1] = 0;
            columns[o + 2] = 0;
        }
    }

    /**
     * After {@link #update()}: effector {@code effector}'s angular-velocity Jacobian, scaled:
     * {@code scale · worldAxis_j} for the joints that turn it, 0 for the rest and for prismatic joints.
     */
    public void orientationJacobian(int effector, double[] columns, int stride, int offset, double scale) {
        if (framesPending || ballAxesStale) {
            settle();
        }
        if (dependsOnAll(effector)) {
            for (int j = 0; j < size; j++) {
                orientationColumn(j, columns, stride * j + offset, scale);
            }
            return;
        }
        clearColumns(columns, stride, offset);
        for (int j = effectorJoint(effector); j >= 0; j = parent[j]) {
            orientationColumn(j, columns, stride * j + offset, scale);
        }
    }

    private void orientationColumn(int j, double[] columns, int o, double scale) {
        boolean prismatic = type[j] == PRISMATIC;
        columns[o] = prismatic ? 0 : scale * worldAxis[3 * j];
        columns[o + 1] = prismatic ? 0 : scale * worldAxis[3 * j + 1];
        columns[o + 2] = prismatic ? 0 : scale * worldAxis[3 * j + 2];
    }
}
