package io.github.iksolver.engine.kinematics;

import java.util.Arrays;

/**
 * What a tree is, apart from where it stands: its joints' kinds, parents, origins, axes and limits,
 * its balls' limits, and its end effectors with their tips. A {@link KinematicTree} holds one and
 * keeps the values and frames beside it; its copies share the model (several solvers, on several
 * threads, read one model), and a change to the structure copies the model first, so that a
 * shared model never changes. Package-private fields: read in the hot loops of forward kinematics
 * and the Jacobians, written by the tree alone.
 */
final class TreeModel {
    private static final double[] IDENTITY = {1, 0, 0, 0, 1, 0, 0, 0, 1};

    int size;
    byte[] type = new byte[4];
    /** Per ball's first joint: swing toward Y, swing toward Z, twist minimum, twist maximum (radians). */
    double[] ballLimits = new double[16];
    /** How many balls: the projections onto their limits are skipped for chains without any. */
    int balls;
    /** Origin of each joint: rotation (nine, row-major) and translation (three). */
    double[] originRotation = new double[36];
    double[] originTranslation = new double[12];
    /** Whether an origin's rotation is the identity, which the bone chains always have. */
    boolean[] translationOnly = new boolean[4];
    /**
     * Per joint: 1, 2 or 3 where the axis is +x, +y or +z, the negatives for -x, -y, -z, 0 for any
     * other. Robot descriptions almost always turn joints about a coordinate axis, and a rotation
     * about one touches two columns of the frame with four products each, not nine with three.
     */
    byte[] axisKind = new byte[4];
    /** Unit axes, three per joint, in the joint's frame. */
    double[] axis = new double[12];
    double[] minimum = new double[4];
    double[] maximum = new double[4];
    /** Each joint's speed limit, radians (metres) a second; +∞ where none is given. */
    double[] speed = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY,
        Double.POSITIVE_INFINITY};
    /** The joint whose child link each joint is on; -1 for the base. */
    int[] parent = new int[4];
    /** One past the last joint of each joint's subtree. */
    int[] subtreeEnd = new int[4];
    /** Whether joints were appended below others since {@link #subtreeEnd} was last settled. */
    boolean subtreesStale;
    /** Each joint's children as a list: its first child (-1: none), and each joint's next sibling (-1: the last). */
    int[] firstChild = {-1, -1, -1, -1};
    int[] nextSibling = {-1, -1, -1, -1};
    /** Whether every joint's parent is the joint before it: a chain, whose hot loops need no ancestry. */
    boolean serial = true;
    /** Whether the single effector follows the last joint (no {@link #addEffector} call yet). */
    boolean chainTip = true;
    int effectorCount = 1;
    int[] effectorJoint = {-1};
    /** Each effector's tip transform: rotation (nine, row-major), translation (three). */
    double[] tipRotation = IDENTITY.clone();
    double[] tipTranslation = new double[3];
    boolean[] tipTranslationOnly = {true};

    /** The bodies with mass ({@link CenterOfMass}): how many, each one's joint (-1: the base), mass and centre. */
    int bodies;
    int[] bodyJoint = new int[0];
    double[] bodyMass = new double[0];
    /** Each body's centre in its joint's child frame (the base's: the world). */
    double[] bodyCenter = new double[0];
    /**
     * Per joint: the mass of the bone on its child frame (a chain of bones' masses), 0 for none; its centre is the
     * bone's middle, wherever the bone's end is when the centre is asked for. Null while no bone has a mass.
     */
    double[] boneMass;
    /**
     * Whether joints 0 to 5 are a floating base ({@link KinematicTree#addFloatingBase}): free translation along the
     * world's x, y and z, then a free ball.
     */
    boolean floatingBase;
    /** The joints that follow another ({@link FollowerJoints}), in joint order; empty for most trees. */
    int[] followers = new int[0];
    /** Per follower: its leader ({@link FollowerJoints#HELD} for one outside the tree), multiplier and offset. */
    int[] followedLeaders = new int[0];
    double[] followMultipliers = new double[0];
    double[] followOffsets = new double[0];
    /** The joints that follow no other, in order, listed at each change; null while no joint follows another. */
    int[] independent;

    /** An independent copy, to change while others keep reading this one. */
    TreeModel copy() {
        TreeModel copy = new TreeModel();
        copy.size = size;
        copy.type = type.clone();
        copy.ballLimits = ballLimits.clone();
        copy.balls = balls;
        copy.originRotation = originRotation.clone();
        copy.originTranslation = originTranslation.clone();
        copy.translationOnly = translationOnly.clone();
        copy.axisKind = axisKind.clone();
        copy.axis = axis.clone();
        copy.minimum = minimum.clone();
        copy.maximum = maximum.clone();
        copy.speed = speed.clone();
        copy.parent = parent.clone();
        copy.subtreeEnd = subtreeEnd.clone();
        copy.subtreesStale = subtreesStale;
        copy.firstChild = firstChild.clone();
        copy.nextSibling = nextSibling.clone();
        copy.serial = serial;
        copy.chainTip = chainTip;
        copy.effectorCount = effectorCount;
        copy.effectorJoint = effectorJoint.clone();
        copy.tipRotation = tipRotation.clone();
        copy.tipTranslation = tipTranslation.clone();
        copy.tipTranslationOnly = tipTranslationOnly.clone();
        copy.bodies = bodies;
        copy.bodyJoint = bodyJoint.clone();
        copy.bodyMass = bodyMass.clone();
        copy.bodyCenter = bodyCenter.clone();
        copy.boneMass = boneMass == null ? null : boneMass.clone();
        copy.floatingBase = floatingBase;
        copy.followers = followers.clone();
        copy.followedLeaders = followedLeaders.clone();
        copy.followMultipliers = followMultipliers.clone();
        copy.followOffsets = followOffsets.clone();
        copy.independent = independent == null ? null : independent.clone();
        return copy;
    }

    /** Room for {@code capacity} joints. */
    void grow(int capacity) {
        type = Arrays.copyOf(type, capacity);
        ballLimits = Arrays.copyOf(ballLimits, 4 * capacity);
        originRotation = Arrays.copyOf(originRotation, 9 * capacity);
        originTranslation = Arrays.copyOf(originTranslation, 3 * capacity);
        translationOnly = Arrays.copyOf(translationOnly, capacity);
        axisKind = Arrays.copyOf(axisKind, capacity);
        axis = Arrays.copyOf(axis, 3 * capacity);
        minimum = Arrays.copyOf(minimum, capacity);
        maximum = Arrays.copyOf(maximum, capacity);
        if (boneMass != null) {
            boneMass = Arrays.copyOf(boneMass, capacity);
        }
        int had = speed.length;
        speed = Arrays.copyOf(speed, capacity);
        Arrays.fill(speed, Math.min(had, capacity), capacity, Double.POSITIVE_INFINITY);
        parent = Arrays.copyOf(parent, capacity);
        subtreeEnd = Arrays.copyOf(subtreeEnd, capacity);
        firstChild = Arrays.copyOf(firstChild, capacity);
        nextSibling = Arrays.copyOf(nextSibling, capacity);
    }
}
