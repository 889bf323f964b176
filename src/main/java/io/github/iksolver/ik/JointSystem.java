package io.github.iksolver.ik;

import io.github.iksolver.engine.goals.DesiredGoals;
import io.github.iksolver.engine.goals.EffectorGoal;
import io.github.iksolver.engine.goals.GoalErrors;
import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.kinematics.Orientations;
import io.github.iksolver.engine.kinematics.Validation;
import io.github.iksolver.engine.solve.GoalFollower;
import io.github.iksolver.engine.solve.MethodSolver;
import io.github.iksolver.engine.solve.MoveWorkspace;
import io.github.iksolver.engine.solve.RestartingSolver;
import io.github.iksolver.engine.solve.SolutionSearch;
import io.github.iksolver.engine.solve.SolverSettings;
import io.github.iksolver.engine.step.TaskStepper;
import io.github.iksolver.engine.urdf.LinkPlacements;
import io.github.iksolver.engine.urdf.UrdfReader;
import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.math.Matrix;
import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;

import java.io.IOException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Optional;

/**
 * A whole chain (or tree) of joints and the inverse kinematics that moves its end effector (or
 * effectors, together) to a desired position or pose: the manual's {@code JointSystem}.
 *
 * <pre>{@code
 * Bone rootBone = new Bone(new Point3Df(0, 0, 0), 2, 0, new Vector3f(0, 1, 0));
 * Bone b1 = new Bone(rootBone, 3, 0, new Vector3f(0, 1, 0));
 * Bone b2 = new Bone(b1, 2, 0, new Vector3f(0, 1, 0));
 * JointSystem robotArm = new JointSystem(rootBone);
 * robotArm.setDesiredEndEffectorPos(new Point3Df(3, 0, -4));   // every axis is +Y: targets lie in y = 0
 * robotArm.moveToTarget();                 // one bounded step, e.g. once per frame
 * SolveResult result = robotArm.solve();   // or: solve outright
 * }</pre>
 *
 * <p>A joint system is built from {@link Bone}s, as the manual does, or from a robot's URDF file
 * ({@link #fromUrdf}). Joint indices are 0-based, from the root. Angles are <b>degrees</b> at the
 * manual's methods; {@link #getJointValues()}, {@link #setJointValues(double[])},
 * {@link #getJacobian()} and {@link #newSolver()} use radians (and length units for prismatic
 * joints). Lengths and positions are in the unit the chain was given in (metres for URDF).
 *
 * <p>Defaults: {@link SolverMethod#DAMPED_LEAST_SQUARES}; damping {@value #DEFAULT_DAMPING_FRACTION}
 * of the maximum reach; a step's error clamped to {@value #DEFAULT_MAX_STEP_FRACTION} of the
 * maximum reach; tolerance {@value #DEFAULT_TOLERANCE_FRACTION} of the maximum reach (and
 * {@link Goal#DEFAULT_ANGLE_TOLERANCE} radians for an orientation); {@value #DEFAULT_MAX_ITERATIONS}
 * steps as the work bound of {@link #solve()}, and no time cap (so that a solve depends on nothing
 * but its input and seed; {@link #setTimeBudget} adds one).
 * Orientation errors are weighed against position errors at
 * {@value #ROTATION_WEIGHT_FRACTION} of the reach per radian. Bad input throws
 * {@link IllegalArgumentException} (or {@link IndexOutOfBoundsException}) naming the parameter and
 * value, and changes nothing.
 *
 * <p><b>Thread confinement.</b> A joint system, its bones and its chain are one mutable object
 * graph: confine each to one thread at a time (in the viewer, the Swing event thread). Even the
 * getters write caches (forward kinematics, the last evaluation), so a read from another thread
 * while one thread steps is a data race. For many threads, give each its own {@link #newSolver()}.
 *
 * <p>Long because it is the manual's face: every call of the manual's {@code JointSystem}, and the
 * URDF, pose, tree and settings calls beside them, each a few lines of checks handed to the engine.
 */
public final class JointSystem {
    /** Default damping λ, as a fraction of the maximum reach. */
    public static final double DEFAULT_DAMPING_FRACTION = SolverSettings.FRAME_DAMPING_FRACTION;
    /** Default clamp on a step's end-effector error, as a fraction of the maximum reach. */
    public static final double DEFAULT_MAX_STEP_FRACTION = SolverSettings.MAX_STEP_FRACTION;
    /** Default tolerance, as a fraction of the maximum reach. */
    public static final double DEFAULT_TOLERANCE_FRACTION = SolverSettings.TOLERANCE_FRACTION;
    /** Default cap on the steps of one {@link #solve()}. */
    public static final int DEFAULT_MAX_ITERATIONS = SolverSettings.SYSTEM_MAX_ITERATIONS;
    /**
     * The largest reach a chain may have, in its length unit, and so the largest bone length,
     * joint offset or prismatic travel: 10¹² (a billion kilometres in metres). Within it every
     * position a chain reaches is a float and every squared error a double; a bone or a URDF file
     * beyond it is refused when it is built or read.
     */
    public static final double MAX_REACH = Validation.MAX_REACH;
    /** How much a radian of orientation error weighs, as a fraction of the reach. */
    public static final double ROTATION_WEIGHT_FRACTION = SolverSettings.ROTATION_WEIGHT_FRACTION;

    private final KinematicTree chain;
    private final List<Bone> bones;
    /** The solving machinery, made on first use: a robot loaded only to be drawn or copied never loads it. */
    private Engine engine;
    /** The method, damping, tolerance, step, work and time bounds and seed: one object, one set of defaults. */
    private final SolverSettings settings = SolverSettings.forJointSystem();
    /** Null for the default, {@link SolverMethod#DAMPED_LEAST_SQUARES}: so that loading a robot loads no step rule. */
    private SolverMethod method;
    /** The tip link of each end effector, for a URDF tree; null for bones, whose names serve. */
    private final List<String> effectorNames;
    /** Made on the first goal: loading a robot loads none of the goal machinery. */
    private DesiredGoals<Bone> goals;
    /** The goal on the centre of mass, or null. */
    private CenterOfMassGoal desiredCenterOfMass;
    /** Where each link of a URDF robot sits on the joints' frames; none for bones. */
    private final LinkPlacements links;

    /**
     * Creates the joint system of the chain that starts at {@code rootBone}. Bones attached to the
     * chain later belong to it too.
     *
     * @param rootBone the first bone of the chain
     * @throws IllegalArgumentException if {@code rootBone} is null or not a root bone
     */
    public JointSystem(Bone rootBone) {
        Validation.notNull("rootBone", rootBone);
        if (rootBone.getParent() != null) {
            throw new IllegalArgumentException("rootBone must be the root of its chain, was '" + rootBone.getName()
                    + "' at index " + rootBone.getIndex());
        }
        this.chain = rootBone.chain();
        this.bones = rootBone.bones();
        this.effectorNames = null;
        this.links = LinkPlacements.NONE;
    }

    /** A robot as the URDF reader made it: one bone a joint, named after it. */
    JointSystem(UrdfReader.UrdfChain read) {
        this.chain = read.chain();
        List<Bone> made = new ArrayList<>();
        for (int j = 0; j < read.jointNames().size(); j++) {
            if (chain.isBall(j) && chain.ballStart(j) != j) {
                // A ball's three values are one bone's, as for bones made by hand.
                made.add(made.get(j - 1));
            } else {
                new Bone(chain, made, j, read.jointNames().get(j));
            }
        }
        this.bones = made;
        this.effectorNames = List.copyOf(read.effectorNames());
        this.links = read.placements();
    }

    /**
     * Builds the serial chain from {@code baseLink} to {@code tipLink} of a URDF robot description,
     * read with a small XML reader of our own (no DTD, no entities, nothing fetched): revolute (limited), continuous
     * and prismatic joints, with
     * fixed joints folded into their neighbours. The end effector is {@code tipLink}'s origin;
     * every value starts at 0 (clamped into its limits). Inertia, transmissions and Gazebo tags
     * are accepted and ignored; visuals and collisions too (read them with {@link UrdfRobot}).
     * Every link of the file's tree is placed ({@link #getLinkTransform(String)}).
     *
     * @param file the URDF file
     * @param baseLink the link the chain stands on (its frame is the world's)
     * @param tipLink the link whose origin is the end effector
     * @return the chain
     * @throws UrdfException if the file is not well-formed XML or not a usable URDF (naming the element)
     * @throws IllegalArgumentException if a link is unknown or no chain leads from the base to the tip
     * @throws IOException if the file cannot be read
     */
    public static JointSystem fromUrdf(Path file, String baseLink, String tipLink) throws IOException {
        return fromUrdf(file, RobotBase.FIXED, baseLink, tipLink);
    }

    /**
     * Builds the tree spanned by {@code baseLink} and every tip link of a URDF robot description:
     * the joints on the paths from the base to the tips, each once (a hand's palm joints serve all
     * its fingers), read as {@link #fromUrdf(Path, String, String)} reads a chain. Each tip is an
     * end effector at that link's origin, in the order given ({@link #getEndEffectors()},
     * {@link #getEndEffector(String)}); the joints are numbered depth first from the base.
     *
     * @param tipLinks one or more distinct links, each with a movable joint above it that no other tip shares
     * @param file the URDF file
     * @param baseLink the link the tree stands on (its frame is the world's)
     * @return the tree
     * @throws UrdfException if the file is not a usable URDF, or two tips are behind the same joint
     * @throws IllegalArgumentException if a link is unknown or not below the base, or the tips are empty or repeat
     * @throws IOException if the file cannot be read
     */
    public static JointSystem fromUrdf(Path file, String baseLink, String... tipLinks) throws IOException {
        return fromUrdf(file, RobotBase.FIXED, baseLink, tipLinks);
    }

    /**
     * {@link #fromUrdf(Path, String, String...)} on a fixed or a floating base: with
     * {@link RobotBase#FLOATING}, {@code baseLink} floats, and its position and rotation vector
     * in the world are the first six values, before the joints (see {@link RobotBase}). A tip may
     * then be {@code baseLink} itself (a goal on the body).
     *
     * @param file the URDF file
     * @param base fixed or floating
     * @param baseLink the link the tree stands on, or floats as
     * @param tipLinks one or more distinct links, each with a movable joint (or the floating base) above it that no
     *     other tip shares
     * @return the tree
     * @throws UrdfException if the file is not a usable URDF, or two tips are behind the same joint
     * @throws IllegalArgumentException if {@code base} is null, a link is unknown or not below the base, or the tips
     *     are empty or repeat
     * @throws IOException if the file cannot be read
     */
    public static JointSystem fromUrdf(Path file, RobotBase base, String baseLink, String... tipLinks)
            throws IOException {
        Validation.notNull("file", file);
        Validation.notNull("base", base);
        return UrdfRobot.read(file).newJointSystem(base, baseLink, tipLinks);
    }

    /**
     * Builds the whole robot of a URDF file, from its root link (the one link that is no joint's
     * child), with an end effector at the end of each limb, in the file's order. Of the leaf links
     * with a movable joint above them: a sensor, marker or bare frame (a name with camera, IMU,
     * laser, display, LED, logo, visual, frame, ... as a word, unless it also names a tool), a
     * wheel, and a side branch (a link fixed beside a joint the limb goes on through, such as a
     * quadruped's collision-only shoulder link, unless it names a tool) are left out; a gripper's
     * finger (below a joint that mimics or is mimicked, or a prismatic joint beside another on the
     * same link) gives way to its hand, so that a gripper
     * is solved at its hand or at the tool frame on it; of several tips behind one movable joint
     * (a flange, a hand, its tool frame) the first named as a tool (tcp, tool, flange, ee, end
     * effector, grasp, gripper) is kept, else the first. The fingertips of a hand whose fingers
     * turn are kept; a robot the rules would leave without tips keeps its leaves.
     * {@link #getEndEffectorNames()} says which were chosen.
     *
     * @param file the URDF file
     * @return the whole robot
     * @throws UrdfException if the file is not a usable URDF or has more than one root link
     * @throws IOException if the file cannot be read
     */
    public static JointSystem fromUrdf(Path file) throws IOException {
        return fromUrdf(file, RobotBase.FIXED);
    }

    /**
     * {@link #fromUrdf(Path)} on a fixed or a floating base: with {@link RobotBase#FLOATING}, the
     * root link (below a world link's floating or planar joint, as {@link #fromUrdf(Path)} stands
     * it) floats, its position and rotation vector in the world the first six values (see
     * {@link RobotBase}); the end effectors are the ones the fixed robot has.
     *
     * @param file the URDF file
     * @param base fixed or floating
     * @return the whole robot
     * @throws UrdfException if the file is not a usable URDF or has more than one root link
     * @throws IllegalArgumentException if {@code base} is null
     * @throws IOException if the file cannot be read
     */
    public static JointSystem fromUrdf(Path file, RobotBase base) throws IOException {
        Validation.notNull("file", file);
        Validation.notNull("base", base);
        return UrdfRobot.read(file).newJointSystem(base);
    }

    /** @return whether the first six values are a floating base's (see {@link RobotBase}) */
    public boolean hasFloatingBase() {
        return chain.hasFloatingBase();
    }

    /**
     * @param i the joint's index
     * @return its lower limit in radians (metres for a prismatic joint); -∞ for an unlimited joint
     * @throws IndexOutOfBoundsException if {@code i} is out of range
     */
    public double getMinValue(int i) {
        Validation.index("i", i, chain.independentCount());
        return chain.lowerLimit(chain.independentJoint(i));
    }

    /**
     * Sets a revolute or prismatic joint's limits: a floating base's position, say, kept within a
     * box (its slides are unlimited unless given). Values outside them are brought within at the
     * next step. Solvers made before ({@link #newSolver()}) keep the limits they were made with.
     * A base's limits count in no reach: the tolerances and steps drawn from it stay the robot's.
     *
     * @param i the joint's index
     * @param lower the lowest value, radians (metres for a slide), or -∞
     * @param upper the highest value, or +∞
     * @throws IndexOutOfBoundsException if {@code i} is out of range
     * @throws IllegalArgumentException if a limit is NaN or {@code lower > upper}, or the joint is one of a ball's
     *     three values (a {@link BallJoint} limits those) or a continuous one
     */
    public void setJointLimits(int i, double lower, double upper) {
        Validation.index("i", i, chain.independentCount());
        int j = chain.independentJoint(i);
        if (Double.isNaN(lower) || Double.isNaN(upper) || lower > upper) {
            throw new IllegalArgumentException("lower must be at most upper, neither NaN, were " + lower + " and "
                    + upper);
        }
        if (chain.isBall(j)) {
            throw new IllegalArgumentException("joint " + i + " is one of a ball joint's three values: a BallJoint "
                    + "limits those");
        }
        if (chain.type(j) == KinematicTree.CONTINUOUS) {
            throw new IllegalArgumentException("joint " + i + " is continuous: it has no limits to set");
        }
        chain.setLimits(j, lower, upper);
    }

    /**
     * @param i the joint's index
     * @return its upper limit in radians (metres for a prismatic joint); +∞ for an unlimited joint
     * @throws IndexOutOfBoundsException if {@code i} is out of range
     */
    public double getMaxValue(int i) {
        Validation.index("i", i, chain.independentCount());
        return chain.upperLimit(chain.independentJoint(i));
    }

    /**
     * The links of the URDF robot this system was read from: every link of the file's tree that
     * holds the base, in the file's order, the links outside the joints this system spans
     * included (see {@link #getLinkTransform(String)}). Empty for a system built from bones.
     *
     * @return an unmodifiable list
     */
    public List<String> getLinkNames() {
        return links.names();
    }

    /**
     * The world transform of a URDF link in the system's present pose: from the link's frame to
     * the world, which is the base link's frame. A link behind a fixed joint rides on the movable
     * joint above it; a link the system does not span (another branch, a link above the base) is
     * placed with the joints in between at their rest values (0, clamped into their limits), so
     * that the whole robot can be drawn.
     *
     * @param link one of {@link #getLinkNames()}
     * @return a new matrix, in the file's length unit
     * @throws IllegalArgumentException if the system has no such link (a system built from bones has none)
     */
    public Matrix4f getLinkTransform(String link) {
        chain.update();
        return links.transform(chain, link);
    }

    /**
     * The links that ride on the same joint's frame as {@code link}, itself among them: one rigid
     * body, as a foot with the sole frame fixed below it (links the system does not span ride,
     * at rest, on the nearest joint it spans above them).
     *
     * @param link one of {@link #getLinkNames()}
     * @return the body's links, in the file's order; a new list
     * @throws IllegalArgumentException if the system has no such link (a system built from bones has none)
     */
    public List<String> getBodyLinks(String link) {
        Validation.notNull("link", link);
        List<String> names = links.names();
        if (!names.contains(link)) {
            throw new IllegalArgumentException("link '" + link + "' is not one of the system's links"
                    + (names.isEmpty() ? " (a system built from bones has none)" : ""));
        }
        int joint = links.joint(link);
        List<String> body = new ArrayList<>();
        for (String other : names) {
            if (links.joint(other) == joint) {
                body.add(other);
            }
        }
        return body;
    }

    /** @return the root bone: the first joint */
    public Bone getRoot() {
        return bones.get(0);
    }

    /**
     * @return the end effectors' bones: the bones without children, depth first (for a URDF tree,
     *     the bones of the tip links, in the order given); one bone for a chain
     */
    public List<Bone> getEndEffectors() {
        List<Bone> effectors = new ArrayList<>(chain.effectorCount());
        for (int k = 0; k < chain.effectorCount(); k++) {
            effectors.add(bones.get(chain.effectorJoint(k)));
        }
        return Collections.unmodifiableList(effectors);
    }

    /**
     * @param link a tip link of a URDF tree, or the name of a bone without children
     * @return the bone of that end effector
     * @throws IllegalArgumentException if no end effector has that name
     */
    public Bone getEndEffector(String link) {
        Validation.notNull("link", link);
        List<String> names = effectorNames();
        int k = names.indexOf(link);
        if (k < 0) {
            throw new IllegalArgumentException("link must name an end effector, one of " + names + ", was '" + link
                    + "'");
        }
        return bones.get(chain.effectorJoint(k));
    }

    /** The tip links of a URDF tree, or the end effectors' bone names. */
    private List<String> effectorNames() {
        if (effectorNames != null) {
            return effectorNames;
        }
        List<String> names = new ArrayList<>(chain.effectorCount());
        for (int k = 0; k < chain.effectorCount(); k++) {
            names.add(bones.get(chain.effectorJoint(k)).getName());
        }
        return names;
    }

    private Bone firstEffector() {
        return bones.get(chain.effectorJoint(0));
    }

    /** The bone, checked to be one of this system's end effectors. */
    private Bone effector(String name, Bone tip) {
        Validation.notNull(name, tip);
        if (tip.chain() != chain || tip.effectorIndex() < 0) {
            throw new IllegalArgumentException(name + " must be an end effector of this joint system, one of "
                    + effectorNames() + ", was " + tip);
        }
        return tip;
    }

    /** @return the bones, root first, each once (a ball joint's bone too, though it has three values) */
    public List<Bone> getBones() {
        List<Bone> distinct = new ArrayList<>(bones.size());
        for (int j = 0; j < bones.size(); j++) {
            if (isFirstJointOfItsBone(j)) {
                distinct.add(bones.get(j));
            }
        }
        return Collections.unmodifiableList(distinct);
    }

    /**
     * Whether engine joint {@code j} is its bone's first (every joint but a ball's second and third; {@code bones}
     * lists a ball's bone once a value).
     */
    private boolean isFirstJointOfItsBone(int j) {
        return j == 0 || bones.get(j - 1) != bones.get(j);
    }

    /**
     * @return the number of joint values: the number of bones, where every joint is a revolute or
     *     prismatic one; a ball joint counts three (its rotation vector), and a URDF mimic joint
     *     none (it follows its leader), so that this is always the length of
     *     {@link #getJointValues()} and the number of the Jacobian's columns
     */
    public int getNumJoints() {
        return chain.independentCount();
    }

    /**
     * @return the sum of the link lengths (and prismatic travel): no farther point from the first joint can be
     *     reached; on a floating base, the robot's own size from its base (the base's travel, unlimited, is not
     *     counted; one length unit for a body whose tips lie at its origin)
     */
    public float getMaxReach() {
        return (float) chain.reach();
    }

    /**
     * @param i the joint's index, from 0 (the root) to {@code getNumJoints() - 1}
     * @return the bone of joint {@code i}: for each of a ball joint's three values, its bone
     * @throws IndexOutOfBoundsException if {@code i} is out of that range
     */
    public Bone get(int i) {
        return bones.get(chain.independentJoint(Validation.index("i", i, chain.independentCount())));
    }

    /**
     * @param i the joint's index
     * @return the world position of joint {@code i}, the start of bone {@code i}
     * @throws IndexOutOfBoundsException if {@code i} is not in {@code [0, getNumJoints())}
     */
    public Point3Df getJointPos(int i) {
        return get(i).getJointPos();
    }

    /**
     * @param i the joint's index
     * @return the angle of joint {@code i} in <b>degrees</b>
     * @throws IndexOutOfBoundsException if {@code i} is not in {@code [0, getNumJoints())}
     * @throws IllegalStateException if the joint is prismatic or a ball joint (see {@link Bone#getJointRotation()})
     */
    public float getJointAngle(int i) {
        return get(i).getJointAngle();
    }

    /** @return the end of the last bone (the tip link, for a URDF chain), in world coordinates */
    public Point3Df getEndEffectorPos() {
        chain.update();
        return Point3Df.of(chain.effector(0), chain.effector(1), chain.effector(2));
    }

    /** @return the end effector's orientation in world coordinates: for a bone chain, the last bone's frame */
    public Quaternion getEndEffectorOrientation() {
        chain.update();
        return Orientations.effector(chain);
    }

    /**
     * @param tip one of {@link #getEndEffectors()}
     * @return that end effector's position in world coordinates
     * @throws IllegalArgumentException if {@code tip} is null or not an end effector of this system
     */
    public Point3Df getEndEffectorPos(Bone tip) {
        int k = effector("tip", tip).effectorIndex();
        chain.update();
        return Point3Df.of(chain.effector(k, 0), chain.effector(k, 1), chain.effector(k, 2));
    }

    /**
     * @param tip one of {@link #getEndEffectors()}
     * @return that end effector's orientation in world coordinates
     * @throws IllegalArgumentException if {@code tip} is null or not an end effector of this system
     */
    public Quaternion getEndEffectorOrientation(Bone tip) {
        int k = effector("tip", tip).effectorIndex();
        chain.update();
        return Orientations.effector(chain, k);
    }

    /**
     * @return the end effectors' names, in the order of {@link #getEndEffectors()}: the tip links
     *     of a URDF tree, or the bones' names; unmodifiable
     */
    public List<String> getEndEffectorNames() {
        return List.copyOf(effectorNames());
    }

    /** @return every joint value in <b>radians</b> (length units for prismatic joints), root first */
    public double[] getJointValues() {
        double[] values = new double[chain.independentCount()];
        chain.copyIndependentValuesTo(values);
        return values;
    }

    /**
     * Sets every joint value, without clamping to the limits.
     *
     * @param values one value per joint in <b>radians</b> (length units for prismatic joints), root first
     * @throws IllegalArgumentException if the array is null, of the wrong length, or holds a non-finite value
     */
    public void setJointValues(double[] values) {
        Validation.values("values", values, chain.independentCount());
        chain.setIndependentValues(values);
    }

    /**
     * @return the robot's mass: the URDF links' {@code <inertial>} masses, every link of the file's tree that holds
     *     the base, or the bones' ({@link Bone#setMass}); 0 where none is given
     */
    public double getMass() {
        return chain.mass();
    }

    /**
     * @return the centre of mass in the present pose, world coordinates {@code {x, y, z}} (length units): the
     *     mass-weighted mean of the links' inertial centres (the links outside the joints this system spans at
     *     rest) and of the bones' middles; the origin for a system without mass
     */
    public double[] getCenterOfMass() {
        double[] center = new double[3];
        chain.centerOfMass(center);
        return center;
    }

    /**
     * The mass that one bone's joint carries: its subtree's (an arm's from its shoulder, a leg's
     * from its hip), the links or bones its joint and the joints below it move.
     *
     * @param from the bone whose joint the subtree hangs from (for a URDF robot, the bone of that joint)
     * @return the subtree's mass; 0 where none is given
     * @throws IllegalArgumentException if {@code from} is null or not a bone of this system
     */
    public double getMass(Bone from) {
        return chain.subtreeMass(subtreeJoint(from));
    }

    /**
     * @param from the bone whose joint the subtree hangs from
     * @return the subtree's centre of mass in world coordinates, at the present pose (see {@link #getMass(Bone)});
     *     the origin where it has no mass
     * @throws IllegalArgumentException if {@code from} is null or not a bone of this system
     */
    public double[] getCenterOfMass(Bone from) {
        double[] center = new double[3];
        chain.subtreeCenterOfMass(subtreeJoint(from), center);
        return center;
    }

    /**
     * @param from the bone whose joint the subtree hangs from
     * @return the subtree's centre of mass's Jacobian, as {@link #getCenterOfMassJacobian()}: the joints above the
     *     subtree move it too; the joints of other branches not at all
     * @throws IllegalArgumentException if {@code from} is null or not a bone of this system
     */
    public Matrix getCenterOfMassJacobian(Bone from) {
        double[] columns = new double[3 * chain.size()];
        chain.subtreeCenterOfMassJacobian(subtreeJoint(from), columns, 3, 0);
        return independentRows(columns);
    }

    /** The engine joint a bone's subtree starts at, checked to be this system's. */
    private int subtreeJoint(Bone from) {
        Validation.notNull("from", from);
        if (from.chain() != chain) {
            throw new IllegalArgumentException("from must be a bone of this joint system, was " + from);
        }
        return from.getIndex();
    }

    /**
     * The centre of mass's Jacobian at the present pose: 3 rows (x, y, z) by one column per joint, per radian (per
     * length unit for a prismatic joint): how the centre moves as each joint turns.
     *
     * @return the 3 × N Jacobian; all zeros for a system without mass
     */
    public Matrix getCenterOfMassJacobian() {
        double[] columns = new double[3 * chain.size()];
        chain.centerOfMassJacobian(columns, 3, 0);
        return independentRows(columns);
    }

    /**
     * The position Jacobian at the current pose: 3 rows (x, y, z of the (first) end effector) by one
     * column per joint, per <b>radian</b> (per length unit for a prismatic joint). Column {@code j}
     * is {@code a_j × (p_e − p_j)}, with {@code a_j} joint {@code j}'s axis in world coordinates
     * ({@code a_j} itself for a prismatic joint).
     *
     * @return the 3 × N Jacobian
     */
    public Matrix getJacobian() {
        double[] columns = new double[3 * chain.size()];
        chain.update();
        chain.positionJacobian(columns, 3, 0);
        return independentRows(columns);
    }

    /** The 3 × N matrix of the independent joints' columns of three rows each ({@code 3 j + r}). */
    private Matrix independentRows(double[] columns) {
        int n = chain.independentCount();
        double[] rows = new double[3 * n];
        for (int i = 0; i < n; i++) {
            int j = chain.independentJoint(i);
            for (int r = 0; r < 3; r++) {
                rows[r * n + i] = columns[3 * j + r];
            }
        }
        return Matrix.ofRowMajor(3, n, rows);
    }

    /**
     * Sets the position the end effector should reach, in any orientation. On a tree, this is the
     * goal of the <b>first</b> end effector ({@code getEndEffectors().get(0)}), whichever bone that
     * is when the system steps; the others keep their own goals
     * ({@link #setDesiredEndEffectorPos(Bone, Point3Df)}) or move freely.
     *
     * @param p the position
     * @throws IllegalArgumentException if {@code p} is null
     */
    public void setDesiredEndEffectorPos(Point3Df p) {
        goals().setFirst(Validation.notNull("p", p), null, firstEffector());
    }

    /**
     * Sets the pose the end effector should reach: a position and an orientation. On a tree, the
     * first end effector's; see {@link #setDesiredEndEffectorPos(Point3Df)}.
     *
     * @param position the position
     * @param orientation the orientation, normalised
     * @throws IllegalArgumentException if an argument is null, or the quaternion is zero
     */
    public void setDesiredEndEffectorPose(Point3Df position, Quaternion orientation) {
        Validation.notNull("position", position);
        goals().setFirst(position, Orientations.checked("orientation", orientation), firstEffector());
    }

    /**
     * Sets the position one end effector of a tree should reach, in any orientation: every
     * effector with a goal moves toward it together, in {@link #moveToTarget()} and {@link #solve()}.
     *
     * @param tip an end effector's bone ({@link #getEndEffectors()})
     * @param position the position
     * @throws IllegalArgumentException if an argument is null, or {@code tip} is not an end effector of this system
     */
    public void setDesiredEndEffectorPos(Bone tip, Point3Df position) {
        effector("tip", tip);
        goals().set(tip, Validation.notNull("position", position), null, firstEffector());
    }

    /**
     * Sets the pose one end effector of a tree should reach.
     *
     * @param tip an end effector's bone ({@link #getEndEffectors()})
     * @param position the position
     * @param orientation the orientation, normalised
     * @throws IllegalArgumentException if an argument is null, the quaternion zero, or {@code tip}
     *     not an end effector of this system
     */
    public void setDesiredEndEffectorPose(Bone tip, Point3Df position, Quaternion orientation) {
        effector("tip", tip);
        Validation.notNull("position", position);
        goals().set(tip, position, Orientations.checked("orientation", orientation), firstEffector());
    }

    /**
     * Makes an end effector a contact, held where it is now: its present pose as a goal at the
     * highest priority, above every other goal of this system (the desired positions and poses
     * are pursued in its null space), in {@link #moveToTarget()} and {@link #solve()}. A foot on
     * the ground, a hand on a rail: on a floating base ({@link RobotBase#FLOATING}) the body
     * then moves around the contacts. A new desired position or pose for the tip, or
     * {@link #clearDesiredEndEffector}, ends the contact.
     *
     * @param tip an end effector's bone ({@link #getEndEffectors()})
     * @throws IllegalArgumentException if {@code tip} is null or not an end effector of this system
     */
    public void holdEndEffector(Bone tip) {
        int k = effector("tip", tip).effectorIndex();
        chain.update();
        double[] rotation = new double[9];
        chain.copyEffectorRotation(k, rotation, 0);
        goals().hold(tip, chain.effector(k, 0), chain.effector(k, 1), chain.effector(k, 2), rotation,
                firstEffector());
    }

    /**
     * Sets a goal on the centre of mass for {@link #moveToTarget()} and {@link #solve()}, beside
     * the end effectors' (see {@link CenterOfMassGoal}; balance: its ground projection inside a
     * support polygon). Here the ranks are fixed, whatever the goal's own priority: the held
     * contacts ({@link #holdEndEffector}) first, then the centre of mass, then the desired
     * positions and poses, so that no frame slides a foot to keep balance, nor leans out of
     * balance for a hand. The Jacobian methods pursue it (J+, JT, DLS, SDLS); CCD and FABRIK refuse it.
     *
     * @param goal the goal on the centre of mass
     * @throws IllegalArgumentException if {@code goal} is null
     * @throws IllegalStateException if the system has no mass ({@link #getMass()} is 0)
     */
    public void setDesiredCenterOfMass(CenterOfMassGoal goal) {
        Validation.notNull("goal", goal);
        Validation.hasMass("the joint system", chain.mass());
        EffectorGoal target = new EffectorGoal();
        goal.withPriority(DesiredGoals.BODY_LEVEL).writeTo(target);
        goals().setBody(target);
        desiredCenterOfMass = goal;
    }

    /** Refuses a goal on the centre of mass to a method that moves toward effectors alone. */
    private void takesCenterOfMass() {
        SolverMethod method = getMethod();
        if (desiredCenterOfMass != null && !method.pursuesCenterOfMass()) {
            throw new IllegalStateException(method + " moves toward end effectors alone and cannot pursue the goal "
                    + "on the centre of mass: use a Jacobian method, or clearDesiredCenterOfMass()");
        }
    }

    /** Removes the goal on the centre of mass (the default: none). */
    public void clearDesiredCenterOfMass() {
        goals().setBody(null);
        desiredCenterOfMass = null;
    }

    /** @return the goal on the centre of mass {@link #moveToTarget()} and {@link #solve()} pursue, if one is set */
    public Optional<CenterOfMassGoal> getDesiredCenterOfMass() {
        return Optional.ofNullable(desiredCenterOfMass);
    }

    /**
     * Removes the goal of one end effector, which then moves freely with the others' goals.
     *
     * @param tip an end effector's bone
     * @throws IllegalArgumentException if {@code tip} is null or not an end effector of this system
     */
    public void clearDesiredEndEffector(Bone tip) {
        effector("tip", tip);
        goals().clear(tip, firstEffector());
    }

    /** @return the desired position of the (first) end effector, or null if none was set */
    public Point3Df getDesiredEndEffectorPos() {
        DesiredGoals.Desired goal = goals().firstGoal(firstEffector());
        return goal == null ? null : goal.position;
    }

    /** @return the desired orientation of the (first) end effector, or null if only a position (or nothing) was set */
    public Quaternion getDesiredEndEffectorOrientation() {
        DesiredGoals.Desired goal = goals().firstGoal(firstEffector());
        return goal == null ? null : goal.orientation;
    }

    /**
     * @param tip an end effector's bone
     * @return its desired position, or null if it has none
     * @throws IllegalArgumentException if {@code tip} is null or not an end effector of this system
     */
    public Point3Df getDesiredEndEffectorPos(Bone tip) {
        DesiredGoals.Desired goal = goals().goal(effector("tip", tip), firstEffector());
        return goal == null ? null : goal.position;
    }

    private DesiredGoals<Bone> goals() {
        if (goals == null) {
            goals = new DesiredGoals<>(Bone::effectorIndex, Bone::getName);
        }
        return goals;
    }

    private GoalSet targets() {
        return goals().targets(chain, getTolerance());
    }

    /**
     * @return the distance from the (first) end effector to its desired position
     * @throws IllegalStateException if it has no desired position
     */
    public double getError() {
        return error(goals().firstGoal(firstEffector()), true);
    }

    /**
     * @return the angle in radians between the (first) end effector's orientation and the desired one; 0 without one
     * @throws IllegalStateException if it has no desired position
     */
    public double getOrientationError() {
        return error(goals().firstGoal(firstEffector()), false);
    }

    /**
     * @param tip an end effector's bone
     * @return the distance from that end effector to its desired position
     * @throws IllegalArgumentException if {@code tip} is null or not an end effector of this system
     * @throws IllegalStateException if it has no desired position
     */
    public double getError(Bone tip) {
        return error(goals().goal(effector("tip", tip), firstEffector()), true);
    }

    /** One goal's error, from an evaluation of all of them (a cached one when nothing changed). */
    private double error(DesiredGoals.Desired goal, boolean position) {
        if (goal == null) {
            throw new IllegalStateException("no desired end-effector position: call setDesiredEndEffectorPos first");
        }
        TaskStepper stepper = engine().stepper;
        stepper.errors().evaluate(chain, targets(), rotationScale());
        for (int i = 0; i < stepper.errors().goalCount(); i++) {
            if (stepper.errors().goal(i) == goal.target) {
                return position ? stepper.errors().positionError(i) : stepper.errors().orientationError(i);
            }
        }
        throw new IllegalStateException("the goal is not among the engine's targets");
    }

    /**
     * Takes <b>one</b> bounded step toward the desired position (or pose), as the manual's main
     * loop calls it once per frame. No joint turns more than 45° and the end effector moves at
     * most {@link #getMaxStepFraction()} of the reach in one call, so the arm visibly travels and
     * never jumps.
     *
     * <p>The step is the Jacobian step of {@link #getMethod()}, taken only if it brings the end
     * effector closer. When such steps stop making progress (a joint pinned at a limit, a local
     * minimum, a stretched chain aimed along its own line), the full solver of {@link #solve()}
     * finds a configuration that reaches the target, the nearest of those it finds to the current
     * one, and later calls head for it along a straight line in joint space: so the loop never
     * rests short of a target the chain can reach. On the way round a limit the error may grow
     * for a while; the arm never oscillates. A target out of reach leaves the arm at rest in the
     * closest pose found (stretched toward it). Every call does a bounded amount of work: the
     * plan is sought a few solver steps a call ({@value GoalFollower#PLAN_STEPS_PER_FRAME} at
     * most, fewer on chains of hundreds of joints), over as many calls as it needs, while the arm
     * goes on by its own steps if they still help and otherwise holds still. Deterministic (work,
     * never the clock, bounds it), and allocation-free per call. Afterwards every angle lies
     * within its limits.
     *
     * @return {@link StepStatus#REACHED} within tolerance, {@link StepStatus#MOVING} on the way, or
     *     {@link StepStatus#UNREACHABLE} at rest in the closest pose found
     * @throws IllegalStateException if no desired position was set
     */
    public StepStatus moveToTarget() {
        GoalSet current = targets();
        takesCenterOfMass();
        engine().follower.setClosedForm(settings.closedForm);
        engine().follower.setFrameTime(settings.frameTime);
        GoalFollower.Status status = engine().follower.step(chain, current, getMethod().move(), getDamping(),
                settings.maxStep(chain), rotationScale(), settings.seed);
        return switch (status) {
            case REACHED -> StepStatus.REACHED;
            case MOVING -> StepStatus.MOVING;
            case UNREACHABLE -> StepStatus.UNREACHABLE;
        };
    }

    /**
     * Solves outright, from the current pose, until the end effector is within
     * {@link #getTolerance()} (and {@link Goal#DEFAULT_ANGLE_TOLERANCE} for an orientation), or
     * {@link #getMaxIterations()} steps (or the optional {@link #getTimeBudget()}) run out, leaving
     * the chain in the pose it ends in. How depends on {@link #getMethod()}: for J+, JT and DLS,
     * the engine of {@link IkSolver} (Levenberg-Marquardt with restarts, see there), which keeps
     * the best pose found; for SDLS, CCD and FABRIK ({@link SolverMethod#solvesByItsOwnPasses()}),
     * the method's own passes, each aimed at the target itself, so that the answer is a pose of
     * that method's kind (a FABRIK-posed rig, not a least-squares one), and where they stop making
     * progress, Levenberg-Marquardt from there with what is left of the work bound. For J+, JT and
     * DLS, a full pose on an arm with a closed form ({@link #isClosedForm()}) is answered with its
     * solution nearest the current pose, in no steps.
     * {@link #getDamping()} and {@link #getMaxStepFraction()} shape {@link #moveToTarget()}'s
     * frames only. Restarts are drawn from a generator reseeded with {@link #getSeed()} at every
     * call, so the answer depends only on the chain, its pose, the target, the method and the
     * seed, cold or warm, unless a time budget set with {@link #setTimeBudget} cuts the search short.
     *
     * @return the status, the final position and orientation errors and the number of steps
     *     (passes, for a method that solves by its own)
     * @throws IllegalStateException if no desired position was set
     */
    public SolveResult solve() {
        GoalSet current = targets();
        takesCenterOfMass();
        if (getMethod().solvesByItsOwnPasses()) {
            MethodSolver solver = engine().methodSolver;
            solver.solve(chain, current, getMethod().move(), settings);
            return new SolveResult(solver.reached() ? IkSolver.Status.SOLVED : IkSolver.Status.BEST_EFFORT,
                    solver.positionError(), solver.orientationError(), solver.iterations());
        }
        Engine engine = engine();
        if (engine.search.answersByClosedForm(chain, current, settings)) {
            double[] here = engine.here(chain.size());
            chain.copyValuesTo(here);
            if (engine.search.nearestClosedForm(chain, current, settings, here) > 0) {
                chain.setValues(engine.search.solution(0));
                GoalErrors errors = engine.stepper.errors();
                errors.evaluate(chain, current, rotationScale());
                return new SolveResult(errors.allReached() ? IkSolver.Status.SOLVED : IkSolver.Status.BEST_EFFORT,
                        errors.positionError(), errors.orientationError(), 0);
            }
        }
        RestartingSolver solver = engine.solver;
        solver.solve(chain, current, settings);
        return new SolveResult(solver.reached() ? IkSolver.Status.SOLVED : IkSolver.Status.BEST_EFFORT,
                solver.positionError(), solver.orientationError(), solver.iterations());
    }

    /**
     * A solver for callers who solve many targets: it works on its own copy of this chain (later
     * changes to the chain do not reach it), in SI units, with this system's seed, and allocates
     * nothing per call. Use one per thread.
     *
     * @return a new solver
     */
    public IkSolver newSolver() {
        // One name a value: a ball joint's three are its bone's name with .x, .y and .z.
        List<String> jointNames = new ArrayList<>(bones.size());
        for (int i = 0; i < chain.independentCount(); i++) {
            int j = chain.independentJoint(i);
            Bone bone = bones.get(j);
            jointNames.add(bone.isBallJoint() ? bone.getName() + "." + "xyz".charAt(j - bone.getIndex())
                    : bone.getName());
        }
        return new IkSolver(chain.copy(), settings.seed, jointNames, effectorNames());
    }

    /**
     * @return the seed that {@link #solve()} and the plans of {@link #moveToTarget()} reseed their generator with;
     *     {@link IkSolver#DEFAULT_SEED} by default
     */
    public long getSeed() {
        return settings.seed;
    }

    /**
     * @param seed the seed of the restart generator, used afresh by every {@link #solve()} and by {@link #newSolver()}
     */
    public void setSeed(long seed) {
        settings.seed = seed;
    }

    private Engine engine() {
        if (engine == null) {
            engine = new Engine();
        }
        return engine;
    }

    /** One step rule's state, one plan's state and one solver's, sharing the evaluation cache. */
    private static final class Engine {
        final TaskStepper stepper = new TaskStepper();
        final MoveWorkspace moves = new MoveWorkspace(stepper);
        final GoalFollower follower = new GoalFollower(moves);
        final RestartingSolver solver = new RestartingSolver(stepper);
        final MethodSolver methodSolver = new MethodSolver(moves, solver);
        final SolutionSearch search = new SolutionSearch(solver, stepper);
        /** The pose a closed-form solve is measured from, and its weights (1 each); grown with the chain. */
        private double[] here = new double[0];

        double[] here(int joints) {
            if (here.length < joints) {
                here = new double[joints];
            }
            return here;
        }
    }

    private double rotationScale() {
        return settings.rotationScale(chain);
    }

    /**
     * @return whether {@link #solve()} answers a full pose on an arm with a closed form by it (the solution nearest
     *     the present pose; see {@link IkSolver#isClosedForm()}), and {@link #moveToTarget()}, when its steps stall,
     *     heads for that solution; true by default
     */
    public boolean isClosedForm() {
        return settings.closedForm;
    }

    /** @param closedForm whether {@link #solve()} and the plans of {@link #moveToTarget()} use an arm's closed form */
    public void setClosedForm(boolean closedForm) {
        settings.closedForm = closedForm;
    }

    /** @return the time a frame of {@link #moveToTarget()} stands for, in seconds; 0 (the default) for none */
    public double getFrameTime() {
        return settings.frameTime;
    }

    /**
     * Sets the time a frame of {@link #moveToTarget()} stands for: the robot's control period, when it is driven by
     * the main loop. Then no frame moves a joint by more than its velocity limit times this time (a frame's motion
     * scaled down as a whole, so that its direction is kept); with 0, frames are bounded only as ever (45° and the
     * step fraction).
     *
     * @param seconds the frame time, 0 or more
     * @throws IllegalArgumentException if {@code seconds} is negative or not finite
     */
    public void setFrameTime(double seconds) {
        settings.frameTime = Validation.notNegative("seconds", seconds);
    }

    /**
     * @param i the joint's index
     * @return its velocity limit in radians (metres) a second: the URDF's {@code <limit velocity>} or what
     *     {@link #setJointVelocityLimit} set; +∞ where there is none
     * @throws IndexOutOfBoundsException if {@code i} is out of range
     */
    public double getJointVelocityLimit(int i) {
        Validation.index("i", i, chain.independentCount());
        return chain.speedLimit(chain.independentJoint(i));
    }

    /**
     * Sets a joint's velocity limit, which with {@link #setFrameTime} bounds each frame of {@link #moveToTarget()}.
     *
     * @param i the joint's index
     * @param velocity radians (metres) a second, more than 0; {@code Double.POSITIVE_INFINITY} for none
     * @throws IndexOutOfBoundsException if {@code i} is out of range
     * @throws IllegalArgumentException if {@code velocity} is not more than 0
     */
    public void setJointVelocityLimit(int i, double velocity) {
        Validation.index("i", i, chain.independentCount());
        chain.setSpeedLimit(chain.independentJoint(i), velocity);
    }

    /** @return the step rule of {@link #moveToTarget()}; {@link SolverMethod#DAMPED_LEAST_SQUARES} by default */
    public SolverMethod getMethod() {
        return method == null ? SolverMethod.DAMPED_LEAST_SQUARES : method;
    }

    /**
     * @param method the step rule of {@link #moveToTarget()}, and for SDLS, CCD and FABRIK also
     *     of {@link #solve()} (which otherwise runs the Levenberg-Marquardt engine of {@link IkSolver})
     * @throws IllegalArgumentException if {@code method} is null
     */
    public void setMethod(SolverMethod method) {
        this.method = Validation.notNull("method", method);
    }

    /** @return the damping λ of {@link SolverMethod#DAMPED_LEAST_SQUARES}, in length units */
    public double getDamping() {
        return settings.frameDamping(chain);
    }

    /**
     * @param lambda the damping λ, in length units, finite and {@code >= 0}; 0 makes DLS equal J+
     * @throws IllegalArgumentException if it is negative or not finite
     */
    public void setDamping(double lambda) {
        settings.damping = Validation.notNegative("lambda", lambda);
    }

    /** @return the distance within which the target counts as reached */
    public double getTolerance() {
        return settings.tolerance(chain);
    }

    /**
     * @param tolerance the distance within which the target counts as reached, positive
     * @throws IllegalArgumentException if it is not positive and finite
     */
    public void setTolerance(double tolerance) {
        settings.tolerance = Validation.positive("tolerance", tolerance);
    }

    /** @return the clamp on one step's end-effector error, as a fraction of the maximum reach */
    public double getMaxStepFraction() {
        return settings.maxStepFraction;
    }

    /**
     * @param fraction the clamp on one step's end-effector error, as a fraction of the maximum
     *     reach; positive and finite (1 or more removes the clamp in effect)
     * @throws IllegalArgumentException if it is not positive and finite
     */
    public void setMaxStepFraction(double fraction) {
        settings.maxStepFraction = Validation.positive("fraction", fraction);
    }

    /** @return the cap on the steps of one {@link #solve()} */
    public int getMaxIterations() {
        return settings.maxIterations;
    }

    /**
     * @param maxIterations the cap on the steps of one {@link #solve()}, positive
     * @throws IllegalArgumentException if {@code maxIterations} is not positive
     */
    public void setMaxIterations(int maxIterations) {
        settings.maxIterations = Validation.positiveCount("maxIterations", maxIterations);
    }

    /** @return the optional cap on the time of one {@link #solve()}; empty (no cap) by default */
    public Optional<Duration> getTimeBudget() {
        return Optional.ofNullable(settings.timeBudget);
    }

    /**
     * Caps the time of one {@link #solve()}, on top of its work bound ({@link #getMaxIterations()});
     * an answer the clock cuts short depends on the machine's speed.
     *
     * @param budget the time budget of one {@link #solve()}, positive
     * @throws IllegalArgumentException if {@code budget} is null, zero or negative
     */
    public void setTimeBudget(Duration budget) {
        settings.setTimeBudget(Validation.budget("budget", budget));
    }

    /** Removes the time cap: {@link #solve()} is bounded by work alone, as by default. */
    public void clearTimeBudget() {
        settings.setTimeBudget(null);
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
        for (int j = 0; j < bones.size(); j++) {
            if (isFirstJointOfItsBone(j)) {
                view.drawBone(bones.get(j));
            }
        }
    }
}
