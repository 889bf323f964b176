package io.github.iksolver.ik;

import io.github.iksolver.engine.kinematics.BallRotation;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.kinematics.Orientations;
import io.github.iksolver.engine.kinematics.Validation;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.math.Vector3f;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * One segment of a chain or a tree: a length and the joint at its start.
 *
 * <p>A bone has its own frame. The root bone's frame starts at its world position; a child's
 * starts at its parent's end, {@code (L_parent, 0, 0)} in the parent's frame. A bone may have
 * several children, all starting at its end: a hand's palm with five fingers, a pelvis with two
 * legs. The bones without children are the end effectors, each at the end of its bone
 * ({@link JointSystem#getEndEffectors()}). The frame is turned
 * by the joint angle about the axis of rotation, which is given in the parent's frame (the
 * world's, for the root), by the right-hand rule; the bone extends along its own +X. So with
 * every angle 0 a chain lies along the world +X axis from the root's position.
 *
 * <p>The joint of a bone built with the manual's constructors is <b>revolute</b>: it turns within
 * limits, by default the manual's {@code [0, 180]} degrees ({@link #setAngleConstraint}). It can
 * instead be made <b>unlimited</b> ({@link #setUnlimited()}): a continuous joint, free to turn any
 * number of times, its angle kept in {@code (-180, 180]}. A bone of a chain read from a URDF file
 * has the joint the file gives: revolute, continuous or prismatic (which slides along its axis
 * and has no angle); it is named after the joint, and its length is the distance to the next
 * joint.
 *
 * <p><b>Angles are degrees</b> throughout this class. Limits bind the solvers: every step of
 * {@link JointSystem} ends with every angle within its limits (an angle set outside them is moved
 * onto the nearer limit by the next step); setting an angle or a limit by hand does not move the
 * bone.
 *
 * <p>A bone is a view of its tree's engine, which holds every number in flat arrays: changing a
 * bone changes the tree at once. Bad input throws {@link IllegalArgumentException} naming the
 * parameter and value, and changes nothing.
 * Confined to one thread at a time, with its {@link JointSystem}.
 *
 * <p>Long because it is the manual's face: every call of the manual's {@code Bone} (in degrees),
 * the ball-joint calls and the tree calls, each a few lines of checks handed to the engine's tree.
 */
public final class Bone {
    /** The manual's default limits, in degrees. */
    public static final double DEFAULT_MIN_ANGLE = 0;
    /** The manual's default limits, in degrees. */
    public static final double DEFAULT_MAX_ANGLE = 180;

    private final KinematicTree chain;
    /** The chain's bones in order, shared by all of them. */
    private final List<Bone> bones;
    /** The engine joint of this bone's value: for a ball joint, the first of its three. */
    private final int index;
    /** The engine joint whose frame this bone's end, children and end effector ride on: for a ball joint, its last. */
    private final int frame;
    private final Bone parent;
    private final List<Bone> children = new ArrayList<>(1);
    /** Whether this bone is a joint read from a URDF file. */
    private final boolean fromUrdf;
    private String name;
    private BoneShape shape;
    /** A ball joint's limits as given (the engine keeps them in radians); null for other joints. */
    private BallJoint ballJoint;

    /**
     * Creates the root bone of a new chain.
     *
     * @param position where the chain starts, in world coordinates
     * @param length the bone's length, from 0 to {@link JointSystem#MAX_REACH} (the whole chain's
     *     reach stays within that bound too)
     * @param angle the joint angle in <b>degrees</b>
     * @param axis the axis of rotation in world coordinates, of any non-zero length
     * @throws IllegalArgumentException on a null, a zero axis, a non-finite angle, or a length out of range
     */
    public Bone(Point3Df position, double length, double angle, Vector3f axis) {
        this(position, length, angle, axis, RobotBase.FIXED);
    }

    /**
     * Creates the root bone of a new chain, on a fixed or a floating base. On
     * {@link RobotBase#FLOATING} the whole tree moves and turns freely: six values come before the
     * root's joint, the root joint's position in the world ({@code x}, {@code y}, {@code z}, starting
     * at {@code position}) and the base's rotation vector about it in the world's axes (radians,
     * starting at 0), solved with the joints (see {@link RobotBase}); the root bone is the bone of
     * those six values, and its own joint's index is 6.
     *
     * @param position where the chain starts, in world coordinates
     * @param length the bone's length, from 0 to {@link JointSystem#MAX_REACH}
     * @param angle the joint angle in <b>degrees</b>
     * @param axis the axis of rotation in world coordinates, of any non-zero length
     * @param base fixed (as {@link #Bone(Point3Df, double, double, Vector3f)}) or floating
     * @throws IllegalArgumentException on a null, a zero axis, a non-finite angle, or a length out of range
     */
    public Bone(Point3Df position, double length, double angle, Vector3f axis, RobotBase base) {
        Validation.notNull("position", position);
        Validation.notNull("base", base);
        double[] unit = checked(length, angle, axis);
        this.chain = new KinematicTree();
        this.bones = new ArrayList<>();
        this.parent = null;
        this.fromUrdf = false;
        int on = -1;
        double[] origin = {position.getX(), position.getY(), position.getZ()};
        if (base == RobotBase.FLOATING) {
            on = chain.addFloatingBase();
            for (int j = 0; j < 3; j++) {
                chain.setValue(j, origin[j]);
            }
            origin = new double[3];
            for (int j = 0; j < KinematicTree.FLOATING_BASE_JOINTS; j++) {
                bones.add(this);
            }
        }
        this.index = chain.add(on, KinematicTree.REVOLUTE, null, origin[0], origin[1], origin[2],
                unit[0], unit[1], unit[2], Math.toRadians(angle), Math.toRadians(DEFAULT_MIN_ANGLE),
                Math.toRadians(DEFAULT_MAX_ANGLE));
        this.frame = index;
        chain.setTip(null, length, 0, 0);
        register();
    }

    /**
     * Creates the root bone of a new chain on a ball joint: it turns about any axis through
     * {@code position}, within {@code joint}'s limits, and starts along the world's +X.
     *
     * @param position where the chain starts, in world coordinates
     * @param length the bone's length, from 0 to {@link JointSystem#MAX_REACH}
     * @param joint the ball joint's limits
     * @throws IllegalArgumentException on a null or a length out of range
     */
    public Bone(Point3Df position, double length, BallJoint joint) {
        Validation.notNull("position", position);
        Validation.notNull("joint", joint);
        Validation.length("length", length);
        this.chain = new KinematicTree();
        this.bones = new ArrayList<>();
        this.parent = null;
        this.fromUrdf = false;
        this.index = chain.addBall(-1, position.getX(), position.getY(), position.getZ());
        this.frame = index + 2;
        chain.setTip(null, length, 0, 0);
        register();
        setBallJoint(joint);
    }

    /**
     * Creates a bone attached to the end of {@code parent}. A parent that has children already
     * gets one more: the bones form a tree, each childless bone an end effector.
     *
     * @param parent the bone this one follows
     * @param length the bone's length, from 0 to {@link JointSystem#MAX_REACH} (the whole tree's
     *     reach stays within that bound too)
     * @param angle the joint angle in <b>degrees</b>, relative to the parent's frame
     * @param axis the axis of rotation in the parent's frame, of any non-zero length
     * @throws IllegalArgumentException on a null, a zero axis, a non-finite angle, a length out of
     *     range, or a parent read from a URDF file (whose links have no bone length to continue from)
     */
    public Bone(Bone parent, double length, double angle, Vector3f axis) {
        this(parent, length, null, checked(length, angle, axis), angle);
    }

    /**
     * Creates a bone attached to the end of {@code parent} on a ball joint: it turns about any
     * axis through its parent's end, within {@code joint}'s limits, and starts along its parent's
     * direction. The joint has three values (its rotation vector, radians, in the parent's frame:
     * see {@link JointSystem#getJointValues()}).
     *
     * @param parent the bone this one follows
     * @param length the bone's length, from 0 to {@link JointSystem#MAX_REACH} (the whole tree's
     *     reach stays within that bound too)
     * @param joint the ball joint's limits
     * @throws IllegalArgumentException on a null, a length out of range, or a parent read from a URDF file
     */
    public Bone(Bone parent, double length, BallJoint joint) {
        this(parent, length, Validation.notNull("joint", joint), null, 0);
    }

    /** A child bone: on a ball joint if {@code ball} is not null, else a revolute one about {@code unit}. */
    private Bone(Bone parent, double length, BallJoint ball, double[] unit, double angle) {
        Validation.notNull("parent", parent);
        int parentEffector = parent.effectorIndex();
        if (parentEffector >= 0 && !parent.chain.tipIsTranslationOnly(parentEffector)) {
            throw new IllegalArgumentException("parent '" + parent.name
                    + "' cannot take a bone: its end is a rotated tip frame (read from URDF)");
        }
        if (parent.fromUrdf && parent.chain.effectorCount() > 1) {
            throw new IllegalArgumentException("parent '" + parent.name
                    + "' cannot take a bone: it belongs to a URDF tree, whose end effectors are its tip links");
        }
        Validation.length("length", length);
        Validation.reach("length", length, parent.chain.reach() + length);
        this.chain = parent.chain;
        this.bones = parent.bones;
        this.parent = parent;
        this.fromUrdf = false;
        // This joint's origin is the parent's end: (L_parent, 0, 0) in its frame. The lengths of the
        // bones without children live in their effectors' tips, which may move: read them first.
        double[] end = parent.nextOffset();
        double[] lengths = new double[chain.size() + 3];
        for (Bone bone : bones) {
            if (bone.children.isEmpty()) {
                lengths[bone.frame] = bone.getLength();
            }
        }
        if (ball != null) {
            this.index = chain.addBall(parent.frame, end[0], end[1], end[2]);
            this.frame = index + 2;
        } else {
            this.index = chain.add(parent.frame, KinematicTree.REVOLUTE, null, end[0], end[1], end[2], unit[0],
                    unit[1], unit[2], Math.toRadians(angle), Math.toRadians(DEFAULT_MIN_ANGLE),
                    Math.toRadians(DEFAULT_MAX_ANGLE));
            this.frame = index;
        }
        parent.children.add(this);
        register();
        lengths[frame] = length;
        placeEffectors(lengths);
        if (ball != null) {
            setBallJoint(ball);
        }
    }

    /**
     * After this bone joined the tree: a chain keeps its one effector on the last bone; a tree has
     * one per childless bone, in depth-first order, each at its bone's end.
     */
    private void placeEffectors(double[] lengths) {
        if (chain.isSerial()) {
            chain.setTip(null, lengths[frame], 0, 0);
            return;
        }
        chain.clearEffectors();
        for (Bone leaf : bones.get(0).endEffectors()) {
            chain.addEffector(leaf.frame, null, lengths[leaf.frame], 0, 0);
        }
    }

    /** The childless bones of this bone's subtree, depth first, children in the order they were attached. */
    List<Bone> endEffectors() {
        List<Bone> leaves = new ArrayList<>();
        collectLeaves(leaves);
        return leaves;
    }

    private void collectLeaves(List<Bone> leaves) {
        if (children.isEmpty()) {
            leaves.add(this);
        }
        for (Bone child : children) {
            child.collectLeaves(leaves);
        }
    }

    /** A view of joint {@code index} of a tree built elsewhere (from a URDF file). */
    Bone(KinematicTree chain, List<Bone> bones, int index, String name) {
        this.chain = chain;
        this.bones = bones;
        this.index = index;
        this.frame = index;
        this.name = name;
        this.fromUrdf = true;
        int up = chain.parent(index);
        this.parent = up < 0 ? null : bones.get(up);
        if (parent != null) {
            parent.children.add(this);
        }
        bones.add(this);
    }

    private static double[] checked(double length, double angle, Vector3f axis) {
        Validation.length("length", length);
        Validation.finite("angle", angle);
        return Validation.unitAxis("axis", axis);
    }

    /**
     * Joins the system's list of bones, once for each of its engine joints (three for a ball), so that a joint index
     * finds its bone.
     */
    private void register() {
        for (int j = index; j <= frame; j++) {
            bones.add(this);
        }
        name = "bone" + index;
    }

    KinematicTree chain() {
        return chain;
    }

    List<Bone> bones() {
        return bones;
    }

    /**
     * @return this bone's place in its tree, the index of its joint: 0 for the root (6 on a floating base, whose
     *     six values come first), a parent always before its children
     */
    public int getIndex() {
        return index;
    }

    /** @return the bone this one is attached to, or null for a root */
    public Bone getParent() {
        return parent;
    }

    /**
     * @return the bone attached to this one's end, or null for an end effector; on a tree, the
     *     first of {@link #getChildren()}
     */
    public Bone getChild() {
        return children.isEmpty() ? null : children.get(0);
    }

    /** @return the bones attached to this one's end, in the order they were attached, as an unmodifiable view */
    public List<Bone> getChildren() {
        return Collections.unmodifiableList(children);
    }

    /** @return the name; {@code "bone" + index} unless set */
    public String getName() {
        return name;
    }

    /** @param name a name for this bone, not null */
    public void setName(String name) {
        this.name = Validation.notNull("name", name);
    }

    /** @return the length of this bone: the distance from its joint to the next joint (or the end effector) */
    public float getLength() {
        double[] offset = nextOffset();
        return (float) Math.sqrt(offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2]);
    }

    /** The offset of this bone's end in its frame: where its children start, or its end effector. */
    private double[] nextOffset() {
        double[] offset = new double[3];
        int effector = children.isEmpty() ? effectorIndex() : -1;
        for (int c = 0; c < 3; c++) {
            offset[c] = !children.isEmpty() ? chain.originTranslation(children.get(0).index, c)
                    : effector >= 0 ? chain.tipTranslation(effector, c) : 0;
        }
        return offset;
    }

    /** The index of the engine's end effector on this bone, or -1. */
    int effectorIndex() {
        for (int k = 0; k < chain.effectorCount(); k++) {
            if (chain.effectorJoint(k) == frame) {
                return k;
            }
        }
        return -1;
    }

    /** @return the bone's mass, in the chain's mass unit (kilograms for SI); 0 by default */
    public double getMass() {
        return chain.boneMass(frame);
    }

    /**
     * Gives the bone a mass, at its middle (halfway from its joint to its end, wherever the end is), for
     * {@link JointSystem#getCenterOfMass()}.
     *
     * @param mass the mass, 0 or more (0 for none)
     * @throws IllegalArgumentException if {@code mass} is negative or not finite
     */
    public void setMass(double mass) {
        chain.setBoneMass(frame, mass);
    }

    /**
     * Sets the length, keeping the direction to the next joint (+X in this bone's frame for a bone
     * chain); the bones after this one move with its end.
     *
     * @param length the new length, from 0 to {@link JointSystem#MAX_REACH}, the chain's reach staying within it
     * @throws IllegalArgumentException if the length is out of that range
     */
    public void setLength(double length) {
        Validation.length("length", length);
        double[] offset = nextOffset();
        double old = Math.sqrt(offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2]);
        Validation.reach("length", length, chain.reach() - old + length);
        double x = old == 0 ? length : offset[0] * length / old;
        double y = old == 0 ? 0 : offset[1] * length / old;
        double z = old == 0 ? 0 : offset[2] * length / old;
        for (Bone child : children) {
            chain.setOriginTranslation(child.index, x, y, z);
        }
        int effector = effectorIndex();
        if (effector >= 0) {
            chain.setTipTranslation(effector, x, y, z);
        }
    }

    /**
     * @return the joint angle in <b>degrees</b>, relative to the parent's frame
     * @throws IllegalStateException for a prismatic joint, which has a displacement, not an angle
     */
    public float getJointAngle() {
        requireRotating();
        return (float) Math.toDegrees(chain.value(index));
    }

    private void requireRotating() {
        requireScalar();
        if (chain.type(index) == KinematicTree.PRISMATIC) {
            throw new IllegalStateException("joint '" + name + "' is prismatic: use JointSystem.getJointValues()");
        }
    }

    private void requireScalar() {
        if (chain.isBall(index)) {
            throw new IllegalStateException("joint '" + name + "' is a ball joint, which turns about three axes: use"
                    + " getJointRotation() and getBallJoint()");
        }
    }

    private void requireLimited() {
        requireRotating();
        if (chain.type(index) == KinematicTree.CONTINUOUS) {
            throw new IllegalStateException("joint '" + name
                    + "' is unlimited (continuous): set both limits with setAngleConstraint");
        }
    }

    /**
     * Sets the joint angle, without clamping it to the limits.
     *
     * @param angle the angle in <b>degrees</b>
     * @throws IllegalArgumentException if the angle is not finite
     * @throws IllegalStateException for a prismatic joint
     */
    public void setJointAngle(double angle) {
        Validation.finite("angle", angle);
        requireRotating();
        chain.setValue(index, Math.toRadians(angle));
    }

    /**
     * @return the unit axis of rotation (of travel, for a prismatic joint), in the joint's frame:
     *     for a bone chain, the parent bone's frame (the world's, for the root)
     */
    public Vector3f getAxisOfRotation() {
        requireScalar();
        return Vector3f.of(chain.axis(index, 0), chain.axis(index, 1), chain.axis(index, 2));
    }

    /**
     * @param axis the new axis of rotation in the parent's frame, of any non-zero length
     * @throws IllegalArgumentException if the axis is null or zero
     */
    public void setAxisOfRotation(Vector3f axis) {
        requireScalar();
        double[] unit = Validation.unitAxis("axis", axis);
        chain.setAxis(index, unit[0], unit[1], unit[2]);
    }

    /**
     * Limits the joint angle to {@code [min, max]}, in <b>degrees</b>. The manual's defaults are 0
     * and 180. An unlimited (continuous) joint becomes a limited one.
     *
     * @param min the lower limit, degrees
     * @param max the upper limit, degrees, at least {@code min}
     * @throws IllegalArgumentException if a bound is not finite or {@code min > max}
     * @throws IllegalStateException for a prismatic joint
     */
    public void setAngleConstraint(double min, double max) {
        Validation.limits(min, max);
        requireRotating();
        chain.setLimits(index, Math.toRadians(min), Math.toRadians(max));
        chain.setType(index, KinematicTree.REVOLUTE);
    }

    /**
     * Frees the joint to turn without limit: a continuous joint, whose angle the solvers keep in
     * {@code (-180, 180]} degrees. {@link #setAngleConstraint} limits it again.
     *
     * @throws IllegalStateException for a prismatic joint
     */
    public void setUnlimited() {
        requireRotating();
        chain.setType(index, KinematicTree.CONTINUOUS);
    }

    /** @return whether the joint slides along its axis (a URDF prismatic joint), its value a length, not an angle */
    public boolean isPrismatic() {
        return chain.type(index) == KinematicTree.PRISMATIC;
    }

    /** @return whether the joint turns without limit (a continuous joint) */
    public boolean isUnlimited() {
        return chain.type(index) == KinematicTree.CONTINUOUS;
    }

    /**
     * Sets the lower limit alone; the upper one stays exactly as it is.
     *
     * @param min the smallest allowed angle, in <b>degrees</b>
     * @throws IllegalArgumentException if it is not finite or exceeds the current maximum
     * @throws IllegalStateException for a prismatic or unlimited joint
     */
    public void setMinAngle(double min) {
        requireLimited();
        Validation.finite("min", min);
        double lower = Math.toRadians(min);
        if (lower > chain.maximum(index)) {
            throw new IllegalArgumentException("min must not exceed the maximum " + getMaxAngle() + ", was " + min);
        }
        chain.setLimits(index, lower, chain.maximum(index));
    }

    /**
     * Sets the upper limit alone; the lower one stays exactly as it is.
     *
     * @param max the largest allowed angle, in <b>degrees</b>
     * @throws IllegalArgumentException if it is not finite or is below the current minimum
     * @throws IllegalStateException for a prismatic or unlimited joint
     */
    public void setMaxAngle(double max) {
        requireLimited();
        Validation.finite("max", max);
        double upper = Math.toRadians(max);
        if (upper < chain.minimum(index)) {
            throw new IllegalArgumentException("max must not be below the minimum " + getMinAngle() + ", was " + max);
        }
        chain.setLimits(index, chain.minimum(index), upper);
    }

    /**
     * @return the smallest allowed angle, in <b>degrees</b>; -∞ for an unlimited (continuous) joint
     * @throws IllegalStateException for a prismatic joint
     */
    public float getMinAngle() {
        requireRotating();
        return isUnlimited() ? Float.NEGATIVE_INFINITY : (float) Math.toDegrees(chain.minimum(index));
    }

    /**
     * @return the largest allowed angle, in <b>degrees</b>; +∞ for an unlimited (continuous) joint
     * @throws IllegalStateException for a prismatic joint
     */
    public float getMaxAngle() {
        requireRotating();
        return isUnlimited() ? Float.POSITIVE_INFINITY : (float) Math.toDegrees(chain.maximum(index));
    }

    /** @return whether the joint is a ball joint, which turns about any axis (see {@link #getBallJoint()}) */
    public boolean isBallJoint() {
        return chain.isBall(index);
    }

    /**
     * @return the ball joint's limits
     * @throws IllegalStateException if the joint is not a ball joint
     */
    public BallJoint getBallJoint() {
        requireBall();
        return ballJoint;
    }

    /**
     * Sets the ball joint's limits. As with an angle's, the rotation is not moved by it; the next
     * step brings a rotation outside them onto the nearest allowed one.
     *
     * @param joint the new limits
     * @throws IllegalArgumentException if {@code joint} is null
     * @throws IllegalStateException if the joint is not a ball joint
     */
    public void setBallJoint(BallJoint joint) {
        Validation.notNull("joint", joint);
        requireBall();
        chain.setBallLimits(index, Math.toRadians(joint.getSwingY()), Math.toRadians(joint.getSwingZ()),
                Math.toRadians(joint.getTwistMin()), Math.toRadians(joint.getTwistMax()));
        ballJoint = joint;
    }

    /**
     * Sets the ball joint's limits to a circular cone and a twist range, degrees: the same as
     * {@code setBallJoint(BallJoint.cone(swingDegrees).withTwist(twistMinDegrees, twistMaxDegrees))}.
     *
     * @param swingDegrees the cone's half-angle about the parent's +X, in (0, 180]
     * @param twistMinDegrees the least twist about the bone's own axis, in [-180, 180]
     * @param twistMaxDegrees the most, in [twistMinDegrees, 180]
     * @throws IllegalArgumentException if an angle is out of range or not finite (nothing changes)
     * @throws IllegalStateException if the joint is not a ball joint
     */
    public void setBallJoint(double swingDegrees, double twistMinDegrees, double twistMaxDegrees) {
        setBallJoint(BallJoint.cone(swingDegrees).withTwist(twistMinDegrees, twistMaxDegrees));
    }

    /**
     * Sets the ball joint's limits to an elliptical cone and a twist range, degrees: the same as
     * {@code setBallJoint(BallJoint.ellipse(swingYDegrees, swingZDegrees).withTwist(twistMinDegrees,
     * twistMaxDegrees))}.
     *
     * @param swingYDegrees the most the bone tilts toward its parent's ±Y, in (0, 180]
     * @param swingZDegrees the most it tilts toward ±Z, in (0, 180]
     * @param twistMinDegrees the least twist about the bone's own axis, in [-180, 180]
     * @param twistMaxDegrees the most, in [twistMinDegrees, 180]
     * @throws IllegalArgumentException if an angle is out of range or not finite (nothing changes)
     * @throws IllegalStateException if the joint is not a ball joint
     */
    public void setBallJoint(double swingYDegrees, double swingZDegrees, double twistMinDegrees,
                             double twistMaxDegrees) {
        setBallJoint(BallJoint.ellipse(swingYDegrees, swingZDegrees).withTwist(twistMinDegrees, twistMaxDegrees));
    }

    /**
     * @return the ball joint's rotation, relative to its parent's frame (identity: along the parent)
     * @throws IllegalStateException if the joint is not a ball joint
     */
    public Quaternion getJointRotation() {
        requireBall();
        double x = chain.value(index);
        double y = chain.value(index + 1);
        double z = chain.value(index + 2);
        double angle = Math.sqrt(x * x + y * y + z * z);
        if (angle == 0) {
            return Quaternion.IDENTITY;
        }
        return new Quaternion(Vector3f.of(x / angle, y / angle, z / angle), (float) angle);
    }

    /**
     * Sets the ball joint's rotation relative to its parent's frame, without bringing it within
     * the limits (the next step does).
     *
     * @param rotation the rotation from the parent's frame to this bone's (normalised)
     * @throws IllegalArgumentException if {@code rotation} is null or has a zero or non-finite norm
     * @throws IllegalStateException if the joint is not a ball joint
     */
    public void setJointRotation(Quaternion rotation) {
        Quaternion unit = Orientations.checked("rotation", rotation);
        requireBall();
        double[] r = new double[3];
        BallRotation.fromQuaternion(unit.getW(), unit.getX(), unit.getY(), unit.getZ(), r, 0);
        for (int k = 0; k < 3; k++) {
            chain.setValue(index + k, r[k]);
        }
    }

    private void requireBall() {
        if (!chain.isBall(index)) {
            throw new IllegalStateException("joint '" + name + "' is not a ball joint");
        }
    }

    /** @return the start of this bone (its joint), in world coordinates; for a prismatic joint, after its travel */
    public Point3Df getJointPos() {
        return chainPoint(index);
    }

    /** @return the end of this bone, where its child starts, in world coordinates */
    public Point3Df getEndPos() {
        chain.update();
        double[] offset = nextOffset();
        double[] end = new double[3];
        for (int row = 0; row < 3; row++) {
            end[row] = chain.position(frame, row) + chain.rotation(frame, row, 0) * offset[0]
                    + chain.rotation(frame, row, 1) * offset[1] + chain.rotation(frame, row, 2) * offset[2];
        }
        return Point3Df.of(end[0], end[1], end[2]);
    }

    /**
     * The manual's forward kinematics: {@code rootBone.getEndEffector()}.
     *
     * @return the end of the <b>last</b> bone of this bone's chain, in world coordinates; on a
     *     tree, the first end effector ({@link JointSystem#getEndEffectors()})
     */
    public Point3Df getEndEffector() {
        chain.update();
        return Point3Df.of(chain.effector(0), chain.effector(1), chain.effector(2));
    }

    private Point3Df chainPoint(int joint) {
        chain.update();
        return Point3Df.of(chain.position(joint, 0), chain.position(joint, 1), chain.position(joint, 2));
    }

    /** @return this bone's frame orientation in world coordinates: its +X is the bone's direction */
    public Quaternion getWorldOrientation() {
        chain.update();
        return Orientations.link(chain, frame);
    }

    /** @return the shape drawn for this bone, or null */
    public BoneShape getMesh() {
        return shape;
    }

    /**
     * Gives this bone a shape to draw, such as the viewer's {@code Mesh}.
     *
     * @param mesh the shape, or null for none
     */
    public void setMesh(BoneShape mesh) {
        this.shape = mesh;
    }

    @Override
    public String toString() {
        return "Bone '" + name + "' (length " + getLength() + ", value " + (float) chain.value(index) + ")";
    }
}
