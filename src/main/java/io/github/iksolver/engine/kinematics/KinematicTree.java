package io.github.iksolver.engine.kinematics;

import java.util.Arrays;

/**
 * The engine behind {@code Bone}, {@code JointSystem} and {@code IkSolver}: a tree of joints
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
 * <p>A chain of {@code Bone}s is the case where every origin is a pure translation
 * {@code (L_parent, 0, 0)} (the root's: its world position) and every joint is revolute.
 *
 * <p>Forward kinematics is recomputed only for the subtrees of the joints that changed (joints
 * {@code [j, subtreeEnd(j))} hold joint {@code j}'s subtree, since descendants come later), in
 * O(N), and nothing here allocates once the arrays have grown to the tree's size. Not thread-safe.
 *
 * <p>Longer than most classes here because it is the one owner of a tree's state: its values,
 * their caches and the change tracking that keeps a step O(N) (which joints are stale, the reach,
 * the revisions, the FABRIK hand-over's pending copies), with one small accessor per fact the
 * solvers read. What can stand apart does: the structure in {@link TreeModel}, the kernels in
 * {@link ForwardKinematics}, {@link TreeJacobians} and {@link ChainFrameHandover}.
 */
public final class KinematicTree {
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

    static final double[] IDENTITY = {1, 0, 0, 0, 1, 0, 0, 0, 1};

    /** Scratch for a ball's frame: its rotation and its left Jacobian. */
    final double[] ballRotation = new double[9];
    final double[] ballJacobian = new double[9];
    final double[] ballFrameBefore = new double[9];
    /** Scratch for a body's world centre ({@link CenterOfMass}): the centre of mass allocates nothing. */
    final double[] bodyScratch = new double[3];
    /** Scratch of the centre of mass's Jacobian: each joint's subtree mass and first moment. */
    double[] massBelow = new double[0];
    double[] momentBelow = new double[0];
    double[] value = new double[4];
    /** See {@link #expanded()}. */
    private double[] expanded;

    /** Frame of each joint's child link, nine per joint, row-major. */
    double[] rotation = new double[36];
    /** World axis of each joint, three per joint. */
    double[] worldAxis = new double[12];
    /** Origin of each joint in the world, three per joint. */
    double[] position = new double[12];
    /** Each end effector's position (three) and orientation (nine, row-major) in the world. */
    double[] effectorPosition = new double[3];
    double[] effectorRotation = IDENTITY.clone();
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
    boolean ballAxesStale;
    /** Values and frames handed over by {@link #writeChainFrames} while they are the chain's, or null. */
    double[] writtenFrames;
    /**
     * Whether {@link #writtenFrames}' values, and their frames, are yet to be copied into the
     * caches: each when first read (the array stays the chain's values until those change).
     */
    boolean valuesPending;
    boolean framesPending;
    final SineCosine trigonometry = new SineCosine();
    /**
     * Each joint's sine and cosine, for the value whose bits {@link #trigonometryOf} holds: a line
     * search moves some components and not others, and a quarter of the frames it computes are of
     * joints whose values did not change (the same bits give the same sine and cosine).
     */
    double[] sine = new double[4];
    double[] cosine = new double[4];
    long[] trigonometryOf = unknownTrigonometry(4);

    TreeModel model = new TreeModel();
    /**
     * The model's joint count and arrays, mirrored here so that the hot paths read them with one
     * load, as fields of their own: rebound ({@link #bind}) whenever the model or an array of it is
     * replaced. Written through only after {@link #ownModel}, so never into a shared model.
     */
    int size;
    byte[] type;
    double[] ballLimits;
    double[] originRotation;
    double[] originTranslation;
    boolean[] translationOnly;
    byte[] axisKind;
    double[] axis;
    double[] minimum;
    double[] maximum;
    int[] parent;
    int[] subtreeEnd;
    int[] firstChild;
    int[] nextSibling;
    int[] effectorJoint;
    double[] tipRotation;
    double[] tipTranslation;
    boolean[] tipTranslationOnly;

    {
        bind();
    }

    /** Whether {@link #model} is also a copy's: then the next change to the structure copies it first. */
    private boolean modelShared;

    public int size() {
        return size;
    }

    /** An independent copy with the same joints, values and limits. */
    public KinematicTree copy() {
        if (valuesPending) {
            ChainFrameHandover.copyWrittenValues(this);
        }
        if (model.subtreesStale) {
            settleSubtrees();
        }
        KinematicTree copy = new KinematicTree();
        // The model is shared from here on, settled first: neither tree changes it again, each
        // copies it before its first change to the structure.
        copy.model = model;
        copy.modelShared = true;
        copy.bind();
        modelShared = true;
        copy.value = value.clone();
        copy.sine = new double[value.length];
        copy.cosine = new double[value.length];
        copy.trigonometryOf = unknownTrigonometry(value.length);
        copy.reach = reach;
        copy.rotation = new double[rotation.length];
        copy.worldAxis = new double[worldAxis.length];
        copy.position = new double[position.length];
        copy.effectorPosition = new double[effectorPosition.length];
        copy.effectorRotation = new double[effectorRotation.length];
        copy.staleTo = size;
        return copy;
    }

    /** The bits of a NaN no joint value has (values are checked finite): no sine and cosine known. */
    private static final long UNKNOWN = 0x7ff8dead00000000L;

    private static long[] unknownTrigonometry(int length) {
        long[] bits = new long[length];
        Arrays.fill(bits, UNKNOWN);
        return bits;
    }

    /** The model, this tree's own: copied first if a copy of the tree shares it. */
    private TreeModel ownModel() {
        if (modelShared) {
            model = model.copy();
            modelShared = false;
            bind();
        }
        return model;
    }

    /** Points the mirrored fields at the model's count and arrays. */
    private void bind() {
        size = model.size;
        type = model.type;
        ballLimits = model.ballLimits;
        originRotation = model.originRotation;
        originTranslation = model.originTranslation;
        translationOnly = model.translationOnly;
        axisKind = model.axisKind;
        axis = model.axis;
        minimum = model.minimum;
        maximum = model.maximum;
        parent = model.parent;
        subtreeEnd = model.subtreeEnd;
        firstChild = model.firstChild;
        nextSibling = model.nextSibling;
        effectorJoint = model.effectorJoint;
        tipRotation = model.tipRotation;
        tipTranslation = model.tipTranslation;
        tipTranslationOnly = model.tipTranslationOnly;
    }

    /**
     * An upper bound on the distance from the base's first joint to any end effector: the lengths
     * of the links between the joints and to the tip, plus each limited prismatic joint's longest
     * travel, the largest over the effectors. A floating base's unlimited slides count nothing:
     * this is then the robot's own size, from its base (one length unit for a body whose tips lie
     * at its origin).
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
        for (int k = 0; k < model.effectorCount; k++) {
            double sum = norm(tipTranslation, 3 * k);
            for (int j = effectorJoint(k); j >= 0; j = parent[j]) {
                if (beyond != null) {
                    beyond[j] = Math.max(beyond[j], sum);
                }
                if (parent[j] >= 0) {
                    sum += norm(originTranslation, 3 * j);
                }
                if (type[j] == PRISMATIC) {
                    sum += travel(j);
                }
            }
            largest = Math.max(largest, sum);
        }
        // A floating body whose tips lie at its origin has no size of its own, but its steps,
        // damping and tolerances need a scale: one length unit.
        return largest == 0 && model.floatingBase ? 1 : largest;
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

    /**
     * A prismatic joint's longest travel from 0; none for an unlimited one or a floating base's
     * (however limited), so that the reach, and every scale drawn from it, is the robot's own size.
     */
    private double travel(int j) {
        double longest = Math.max(Math.abs(minimum[j]), Math.abs(maximum[j]));
        return longest == Double.POSITIVE_INFINITY || isFloatingBase(j) ? 0 : longest;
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
        return add(size - 1, jointType, originRotationRowMajor, tx, ty, tz, axisX, axisY, axisZ, initial, lower,
                upper);
    }

    /** Appends a joint on the child link of joint {@code parentJoint} (-1: on the base); otherwise as {@link #add}. */
    public int add(int parentJoint, byte jointType, double[] originRotationRowMajor, double tx, double ty, double tz,
            double axisX, double axisY, double axisZ, double initial, double lower, double upper) {
        ownModel();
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
        int j = model.size++;
        size = model.size;
        FollowerJoints.settleIndependent(model);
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
        model.serial &= parentJoint == j - 1;
        subtreeEnd[j] = j + 1;
        // The ancestors' ends, once something asks for them: raising them here, up the whole path
        // on every append, made reading a 10,000-link chain quadratic.
        model.subtreesStale |= parentJoint >= 0;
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
        model.speed[j] = Double.POSITIVE_INFINITY;
        geometryChangedFrom(j);
        return j;
    }

    /**
     * Appends a ball joint on joint {@code parentJoint}'s child link at {@code (tx, ty, tz)} in its
     * frame, unlimited; returns its first joint (its rotated frame is that plus 2).
     */
    public int addBall(int parentJoint, double tx, double ty, double tz) {
        ownModel();
        int first = add(parentJoint, BALL, null, tx, ty, tz, 1, 0, 0, 0, Double.NEGATIVE_INFINITY,
                Double.POSITIVE_INFINITY);
        add(first, BALL_PART, null, 0, 0, 0, 0, 1, 0, 0, Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY);
        add(first + 1, BALL_PART, null, 0, 0, 0, 0, 0, 1, 0, Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY);
        setBallLimits(first, Math.PI, Math.PI, -Math.PI, Math.PI);
        model.balls++;
        return first;
    }

    /** The joints of a floating base: three slides along the world's axes, then a ball. */
    public static final int FLOATING_BASE_JOINTS = 6;

    /**
     * Makes joints 0 to 5 of an empty tree a floating base: slides along the world's x, y and z
     * (unlimited, their travel counted in no reach) and a ball on them (unlimited): values 0 to 2
     * are the base's position in the world, 3 to 5 its rotation vector in the world's axes. The
     * robot's own joints hang on joint 5 ({@link #floatingBaseFrame()}), as they would on the base.
     * Restarts and searches redraw the joints and put the base back where the solve began.
     */
    public int addFloatingBase() {
        if (size != 0) {
            throw new IllegalStateException("a floating base must be the tree's first joints; the tree has " + size);
        }
        double inf = Double.POSITIVE_INFINITY;
        add(-1, PRISMATIC, null, 0, 0, 0, 1, 0, 0, 0, -inf, inf);
        add(0, PRISMATIC, null, 0, 0, 0, 0, 1, 0, 0, -inf, inf);
        add(1, PRISMATIC, null, 0, 0, 0, 0, 0, 1, 0, -inf, inf);
        addBall(2, 0, 0, 0);
        model.floatingBase = true;
        structureRevision++;
        return floatingBaseFrame();
    }

    /** The joint whose child frame is a floating base's: {@value #FLOATING_BASE_JOINTS} − 1. */
    public static int floatingBaseFrame() {
        return FLOATING_BASE_JOINTS - 1;
    }

    /** Whether joints 0 to 5 are a floating base. */
    public boolean hasFloatingBase() {
        return model.floatingBase;
    }

    /** Whether joint {@code joint} is one of a floating base's six. */
    public boolean isFloatingBase(int joint) {
        return model.floatingBase && joint < FLOATING_BASE_JOINTS;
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
        ownModel();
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
                changed |= BallRotation.project(values, j, ballLimits[l], ballLimits[l + 1],
                        ballLimits[l + 2],
                        ballLimits[l + 3]);
            }
        }
        return changed;
    }

    /**
     * Makes room for {@code joints} joints at once (a reader that knows how many it will add):
     * growing by doubling from a few copies every array about twice over.
     */
    public void reserve(int joints) {
        if (joints > type.length) {
            grow(joints);
        }
    }

    private void grow(int capacity) {
        ownModel().grow(capacity);
        bind();
        value = Arrays.copyOf(value, capacity);
        sine = Arrays.copyOf(sine, capacity);
        cosine = Arrays.copyOf(cosine, capacity);
        int known = trigonometryOf.length;
        trigonometryOf = Arrays.copyOf(trigonometryOf, capacity);
        Arrays.fill(trigonometryOf, known, capacity, UNKNOWN);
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
        return model.serial;
    }

    /**
     * Adds an end effector on the child link of joint {@code joint} at the tip transform given
     * ({@code rotationRowMajor} may be null for none); returns its index. The first call replaces
     * the chain's single effector on the last joint.
     */
    public int addEffector(int joint, double[] rotationRowMajor, double tx, double ty, double tz) {
        ownModel();
        if (joint < 0 || joint >= size) {
            throw new IllegalArgumentException("joint must be a joint of the tree, was " + joint);
        }
        if (model.chainTip) {
            model.chainTip = false;
            model.effectorCount = 0;
        }
        int k = model.effectorCount++;
        if (effectorJoint.length < model.effectorCount) {
            int capacity = 2 * model.effectorCount;
            model.effectorJoint = Arrays.copyOf(effectorJoint, capacity);
            model.tipRotation = Arrays.copyOf(tipRotation, 9 * capacity);
            model.tipTranslation = Arrays.copyOf(tipTranslation, 3 * capacity);
            model.tipTranslationOnly = Arrays.copyOf(tipTranslationOnly, capacity);
            bind();
            effectorPosition = Arrays.copyOf(effectorPosition, 3 * capacity);
            effectorRotation = Arrays.copyOf(effectorRotation, 9 * capacity);
        }
        effectorJoint[k] = joint;
        setTip(k, rotationRowMajor, tx, ty, tz);
        return k;
    }

    public int effectorCount() {
        return model.effectorCount;
    }

    /**
     * Removes every end effector, for the caller to add them again ({@link #addEffector}) as the tree's structure
     * changed.
     */
    public void clearEffectors() {
        ownModel();
        model.chainTip = false;
        model.effectorCount = 0;
        geometryChangedFrom(size);
    }

    /** The joint whose child link effector {@code effector} is on. */
    public int effectorJoint(int effector) {
        return model.chainTip ? size - 1 : effectorJoint[effector];
    }

    /**
     * Whether effector {@code effector} moves with every joint (the chain's case), so that its Jacobian has no zero
     * column.
     */
    boolean dependsOnAll(int effector) {
        return model.serial && effectorJoint(effector) == size - 1;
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
        ownModel();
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
        ownModel();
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
        ownModel();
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
        ownModel();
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
        ownModel();
        axis[3 * joint] = x;
        axis[3 * joint + 1] = y;
        axis[3 * joint + 2] = z;
        axisKind[joint] = axisKind(x, y, z);
        changedFrom(joint);
        structureRevision++;
    }

    public double value(int joint) {
        if (valuesPending) {
            ChainFrameHandover.copyWrittenValues(this);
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
        if (model.followers.length > 0) {
            FollowerJoints.apply(model, value);
            for (int follower : model.followers) {
                changedFrom(follower);
            }
        }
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

    /**
     * Adds a body of mass {@code mass} whose centre sits at {@code (x, y, z)} in joint {@code joint}'s child frame
     * (-1: the base's, the world): a link's inertial mass, for the centre of mass.
     *
     * @throws IllegalArgumentException if the joint is out of range, the mass not more than 0, or a value not finite
     */
    public void addBody(int joint, double mass, double x, double y, double z) {
        if (joint < -1 || joint >= size) {
            throw new IllegalArgumentException("joint must be -1 or a joint of the tree, was " + joint);
        }
        if (!(mass > 0) || Double.isInfinite(mass) || !Double.isFinite(x) || !Double.isFinite(y)
                || !Double.isFinite(z)) {
            throw new IllegalArgumentException("mass must be more than 0 and the centre finite, were " + mass + " at ("
                    + x + ", " + y + ", " + z + ")");
        }
        TreeModel owned = ownModel();
        int b = owned.bodies++;
        if (b == owned.bodyJoint.length) {
            int grown = Math.max(4, 2 * b);
            owned.bodyJoint = Arrays.copyOf(owned.bodyJoint, grown);
            owned.bodyMass = Arrays.copyOf(owned.bodyMass, grown);
            owned.bodyCenter = Arrays.copyOf(owned.bodyCenter, 3 * grown);
        }
        owned.bodyJoint[b] = joint;
        owned.bodyMass[b] = mass;
        owned.bodyCenter[3 * b] = x;
        owned.bodyCenter[3 * b + 1] = y;
        owned.bodyCenter[3 * b + 2] = z;
    }

    /**
     * Gives the bone on joint {@code joint}'s child frame a mass (0: none) at its middle: halfway to where its first
     * child joint or its effector sits, wherever that is when the centre of mass is asked for.
     *
     * @throws IllegalArgumentException if the joint is out of range or the mass negative or not finite
     */
    public void setBoneMass(int joint, double mass) {
        Validation.index("joint", joint, size);
        Validation.notNegative("mass", mass);
        TreeModel owned = ownModel();
        if (owned.boneMass == null || owned.boneMass.length < type.length) {
            owned.boneMass = owned.boneMass == null ? new double[type.length]
                    : Arrays.copyOf(owned.boneMass, type.length);
        }
        owned.boneMass[joint] = mass;
    }

    /** @return the mass of the bone on joint {@code joint}'s child frame; 0 for none */
    public double boneMass(int joint) {
        return model.boneMass == null || joint >= model.boneMass.length ? 0 : model.boneMass[joint];
    }

    /** @return the mass of every body added ({@link #addBody}) and every bone's ({@link #setBoneMass}); 0 for none */
    public double mass() {
        return CenterOfMass.mass(this, -1, size);
    }

    /** Writes the centre of mass with the values as they are into {@code out}; the origin where there is no mass. */
    public void centerOfMass(double[] out) {
        update();
        CenterOfMass.center(this, out, -1, size);
    }

    /** The centre of mass of joint {@code joint}'s subtree: the bodies that it and the joints below it carry. */
    public void subtreeCenterOfMass(int joint, double[] out) {
        update();
        CenterOfMass.center(this, out, joint, subtreeEnd(joint));
    }

    /** The mass joint {@code joint}'s subtree carries. */
    public double subtreeMass(int joint) {
        return CenterOfMass.mass(this, joint, subtreeEnd(joint));
    }

    /** {@link #centerOfMassJacobian} of joint {@code joint}'s subtree's centre of mass. */
    public void subtreeCenterOfMassJacobian(int joint, double[] columns, int stride, int offset) {
        centerOfMassJacobian(columns, stride, offset, joint, subtreeEnd(joint));
    }

    /** The centre of mass's Jacobian: three rows a joint, at {@code stride · j + offset}; per radian (metre). */
    public void centerOfMassJacobian(double[] columns, int stride, int offset) {
        centerOfMassJacobian(columns, stride, offset, -1, size);
    }

    private void centerOfMassJacobian(double[] columns, int stride, int offset, int from, int to) {
        update();
        if (framesPending || ballAxesStale) {
            settle();
        }
        CenterOfMass.jacobian(this, columns, stride, offset, from, to);
    }

    /** @return the joint's speed limit, radians (metres) a second; +∞ where none is set */
    public double speedLimit(int joint) {
        return model.speed[joint];
    }

    /** @return whether some joint has a finite speed limit */
    public boolean hasSpeedLimits() {
        for (int j = 0; j < size; j++) {
            if (model.speed[j] < Double.POSITIVE_INFINITY) {
                return true;
            }
        }
        return false;
    }

    /**
     * Sets a joint's speed limit: what a frame of the main loop may move it, times the frame's time.
     *
     * @throws IllegalArgumentException if {@code speed} is not more than 0 (+∞ for none)
     */
    public void setSpeedLimit(int joint, double speed) {
        Validation.index("joint", joint, size);
        if (!(speed > 0)) {
            throw new IllegalArgumentException("speed must be more than 0 (infinity for none), was " + speed);
        }
        ownModel();
        model.speed[joint] = speed;
    }

    public void setLimits(int joint, double lower, double upper) {
        ownModel();
        minimum[joint] = lower;
        maximum[joint] = upper;
        withinLimits = false;
        reach = Double.NaN;
        structureRevision++;
    }

    public void copyValuesTo(double[] destination) {
        if (valuesPending) {
            ChainFrameHandover.copyWrittenValues(this);
        }
        System.arraycopy(value, 0, destination, 0, size);
    }

    public void setValues(double[] source) {
        System.arraycopy(source, 0, value, 0, size);
        FollowerJoints.apply(model, value);
        withinLimits = false;
        allChanged();
    }

    /**
     * Makes joint {@code follower} follow joint {@code leader} (a URDF mimic joint): its value is
     * {@code multiplier · value(leader) + offset} from now on, it is no variable of a solve, and the
     * leader's limits are narrowed so that the follower stays within its own (where some value of
     * the leader does). A leader of -1 (one outside the tree, at rest) holds the follower at
     * {@code offset}.
     *
     * @throws IllegalArgumentException if a joint is out of range or a ball's, the leader follows
     *     another or is the follower, or a number is not finite
     */
    public void follow(int follower, int leader, double multiplier, double offset) {
        Validation.index("follower", follower, size);
        if (leader < -1 || leader >= size || leader == follower) {
            throw new IllegalArgumentException("leader must be -1 or a joint other than " + follower + ", was "
                    + leader);
        }
        if (!Double.isFinite(multiplier) || !Double.isFinite(offset)) {
            throw new IllegalArgumentException("multiplier and offset must be finite, were " + multiplier + " and "
                    + offset);
        }
        if (type[follower] >= BALL || leader >= 0 && type[leader] >= BALL) {
            throw new IllegalArgumentException("a ball's joints cannot follow or lead, were " + follower + " and "
                    + leader);
        }
        if (leader >= 0 && FollowerJoints.find(model, leader) >= 0) {
            throw new IllegalArgumentException("leader " + leader + " follows another joint itself");
        }
        if (valuesPending || framesPending) {
            copyWritten();
        }
        ownModel();
        FollowerJoints.follow(this, model, follower, leader < 0 ? FollowerJoints.HELD : leader, multiplier, offset);
        withinLimits = false;
        reach = Double.NaN;
        structureRevision++;
        FollowerJoints.apply(model, value);
        allChanged();
    }

    /** @return the joint that {@code joint} follows; -1 where it follows none, or its leader lies outside the tree */
    public int leaderOf(int joint) {
        int at = FollowerJoints.find(model, joint);
        return at < 0 ? -1 : Math.max(-1, model.followedLeaders[at]);
    }

    /** @return whether {@code joint} follows another (or holds its offset): no variable of a solve */
    public boolean isFollower(int joint) {
        return FollowerJoints.find(model, joint) >= 0;
    }

    /** @return whether some joint follows another */
    public boolean hasFollowers() {
        return model.followers.length > 0;
    }

    /** @return the number of joints that follow no other: the length of users' value arrays */
    public int independentCount() {
        return size - model.followers.length;
    }

    /** @return the joint of users' value {@code i}: the {@code i}-th joint that follows no other */
    public int independentJoint(int i) {
        return model.followers.length == 0 ? i : FollowerJoints.independent(model)[i];
    }

    /** Sets the independent joints' values, one each in order ({@link #independentJoint}); the followers follow. */
    public void setIndependentValues(double[] independentValues) {
        if (model.followers.length == 0) {
            setValues(independentValues);
            return;
        }
        expandIndependent(independentValues, expanded());
        setValues(expanded);
    }

    /** Copies the independent joints' values into {@code destination}, one each in order. */
    public void copyIndependentValuesTo(double[] destination) {
        if (model.followers.length == 0) {
            copyValuesTo(destination);
            return;
        }
        copyValuesTo(expanded());
        int[] joints = FollowerJoints.independent(model);
        for (int i = 0; i < joints.length; i++) {
            destination[i] = expanded[joints[i]];
        }
    }

    /** Writes every joint's value into {@code all}: the independent ones given, then the followers'. */
    public void expandIndependent(double[] independentValues, double[] all) {
        if (model.followers.length == 0) {
            System.arraycopy(independentValues, 0, all, 0, size);
            return;
        }
        int[] joints = FollowerJoints.independent(model);
        for (int i = 0; i < joints.length; i++) {
            all[joints[i]] = independentValues[i];
        }
        FollowerJoints.apply(model, all);
    }

    /** Scratch of every joint's value, for the independent values' forms; made on first use. */
    private double[] expanded() {
        if (expanded == null || expanded.length < size) {
            expanded = new double[size];
        }
        return expanded;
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
        ballAxesStale = model.balls > 0;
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

    /** Copies whatever {@link #writeChainFrames} left waiting: values and frames. */
    private void copyWritten() {
        if (valuesPending) {
            ChainFrameHandover.copyWrittenValues(this);
        }
        if (framesPending) {
            ChainFrameHandover.copyWrittenFrames(this);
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
    void settle() {
        copyWritten();
        if (ballAxesStale) {
            ForwardKinematics.computeBallAxes(this);
        }
    }

    /**
     * {@link #setValues(double[])} for values known to lie within their limits (a pass that kept them), so that the
     * next clamp is skipped.
     */
    void setValuesWithinLimits(double[] source) {
        System.arraycopy(source, 0, value, 0, size);
        FollowerJoints.apply(model, value);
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
        if (model.balls > 0 || valuesPending || framesPending || model.followers.length > 0) {
            for (int j = 0; j < size; j++) {
                double v = base[j] + fraction * step[j];
                value[j] = type[j] == CONTINUOUS ? wrap(v) : Math.max(minimum[j], Math.min(maximum[j],
                        v));
            }
            if (model.balls > 0) {
                projectBalls(value);
            }
            FollowerJoints.apply(model, value);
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
                if (!model.serial) {
                    end = Math.max(end, subtreeEnd(j));
                }
            }
        }
        withinLimits = true;
        if (first == size) {
            return;
        }
        if (model.serial) {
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
            ChainFrameHandover.copyWrittenValues(this);
        }
        for (int j = 0; j < size; j++) {
            double v = type[j] == CONTINUOUS ? wrap(value[j]) : Math.max(minimum[j],
                    Math.min(maximum[j], value[j]));
            if (v != value[j]) {
                setValue(j, v);
            }
        }
        if (model.balls > 0 && projectBalls(value)) {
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
                ForwardKinematics.ballFrame(this, first);
                j = first + 3;
            } else {
                ForwardKinematics.frame(this, j);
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
        for (int k = 0; k < model.effectorCount; k++) {
            ForwardKinematics.computeEffector(this, k);
        }
        effectorValid = true;
    }

    /** After {@link #update()}: coordinate {@code component} of joint {@code joint}'s origin. */
    public double position(int joint, int component) {
        if (framesPending) {
            ChainFrameHandover.copyWrittenFrames(this);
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
        if (model.subtreesStale) {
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
        model.subtreesStale = false;
    }

    /** After {@link #update()}: element {@code (row, column)} of the frame of joint {@code joint}'s child link. */
    public double rotation(int joint, int row, int column) {
        if (framesPending) {
            ChainFrameHandover.copyWrittenFrames(this);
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

    /** After {@link #update()}: effector {@code effector}'s orientation, row-major, into {@code out} at {@code at}. */
    public void copyEffectorRotation(int effector, double[] out, int at) {
        System.arraycopy(effectorRotation, 9 * effector, out, at, 9);
    }

    /**
     * After {@link #update()}: writes the Jacobian of the (first) end-effector position (per radian,
     * or per length unit for a prismatic joint) into {@code columns}, {@code stride} values per joint
     * from {@code offset}: {@code worldAxis_j × (effector − p_j)}, or {@code worldAxis_j} for a
     * prismatic joint; zero for a joint that does not move the effector.
     */
    public void positionJacobian(double[] columns, int stride, int offset) {
        TreeJacobians.positionJacobian(this, 0, columns, stride, offset, false);
    }

    /** The same for effector {@code effector}. */
    public void positionJacobian(int effector, double[] columns, int stride, int offset) {
        TreeJacobians.positionJacobian(this, effector, columns, stride, offset, false);
    }

    /**
     * The same, where the columns of the joints that do not move the effector are zero already
     * ({@code offPathZero}: a step's rows refilled in place, whose zeros stand while the rows'
     * goals do) and are left as they are. Not for a tree with followers, whose columns fold.
     */
    public void positionJacobian(int effector, double[] columns, int stride, int offset, boolean offPathZero) {
        TreeJacobians.positionJacobian(this, effector, columns, stride, offset, offPathZero && !hasFollowers());
    }

    /**
     * After {@link #update()}: effector {@code effector}'s angular-velocity Jacobian, scaled:
     * {@code scale · worldAxis_j} for the joints that turn it, 0 for the rest and for prismatic joints.
     */
    public void orientationJacobian(int effector, double[] columns, int stride, int offset, double scale) {
        TreeJacobians.orientationJacobian(this, effector, columns, stride, offset, scale, false);
    }

    /** The same, leaving the columns of the joints that do not turn the effector as they are (zero already). */
    public void orientationJacobian(int effector, double[] columns, int stride, int offset, double scale,
            boolean offPathZero) {
        TreeJacobians.orientationJacobian(this, effector, columns, stride, offset, scale,
                offPathZero && !hasFollowers());
    }
}
