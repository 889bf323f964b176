package io.github.iksolver.engine.urdf;

import io.github.iksolver.engine.kinematics.BallRotation;
import io.github.iksolver.engine.kinematics.KinematicTree;
import io.github.iksolver.engine.kinematics.Validation;
import io.github.iksolver.engine.numbers.DecimalNumbers;

import java.io.FileInputStream;
import java.io.FileNotFoundException;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.HashSet;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * Reads the tree spanned by a base link and one or more tip links of a URDF robot description
 * (one tip: a serial chain) with our own small XML reader ({@link XmlElement}: no DTD, no
 * entities, nothing fetched, and no start-up cost). Only the {@code link} and {@code joint}
 * children of {@code robot} matter; of a joint, its {@code type}, {@code parent}, {@code child},
 * {@code origin} ({@code xyz}, and the rotation {@link UrdfOrigin} reads), {@code axis} (default
 * {@code 1 0 0}) and the {@code lower} and {@code upper} of {@code limit}. Floating and planar
 * joints are read, but solved through by no system: one between the base and a tip is refused by
 * name, and the whole-robot form leaves them and what hangs from them out. Everything else is
 * accepted and ignored here; {@link UrdfShapeReader} reads the links' shapes when asked. Every
 * link of the base's tree is placed on the joints' frames ({@link LinkPlacements}).
 *
 * <p>Long because a URDF's checks are many and each names its element: the forest, the spanned
 * tree, the folding of fixed joints, the limits, the whole-robot form; the XML, the numbers, the
 * origins and the placements of the rest stand apart ({@link XmlElement}, {@link DecimalNumbers},
 * {@link UrdfOrigin}, {@link RestPlacements}).
 */
public final class UrdfReader {
    /**
     * The largest URDF file read (64 MiB: the largest published descriptions are a few MB), so that a wrong file cannot
     * exhaust the memory.
     */
    public static final int MAX_FILE_BYTES = 64 << 20;

    private UrdfReader() {
    }

    /**
     * One joint as the file gives it; {@code mimic} names the joint it mimics ("" for none), whose value times
     * {@code multiplier} plus {@code offset} is its own; {@code velocity} is its {@code <limit velocity>} (+∞ where
     * none is given, or 0).
     */
    public record JointElement(String name, String type, String parent, String child, double[] rotation,
                                double[] translation, double[] axis, double lower, double upper, String mimic,
                                double multiplier, double offset, double velocity) {
    }

    /** The links and joints of a file, checked to form a forest. */
    public record Model(XmlElement robot, Set<String> links, List<String> linkOrder,
            Map<String, XmlElement> linkElements,
                 List<JointElement> joints, Map<String, JointElement> parentJointOf,
                 Map<String, List<JointElement>> childJointsOf) {
    }

    /**
     * What the reader makes of a robot: the engine's tree, its joints' names in index order, the
     * end effectors' link names in effector order, and where every link lies.
     */
    public record UrdfChain(KinematicTree chain, List<String> jointNames, List<String> effectorNames,
                     LinkPlacements placements) {
    }

    public static UrdfChain read(Path file, String baseLink, String tipLink) throws IOException {
        return read(file, baseLink, new String[] {tipLink});
    }

    /**
     * The tree spanned by {@code baseLink} and every tip: the joints on the paths from the base to the tips, each once.
     */
    public static UrdfChain read(Path file, String baseLink, String... tipLinks) throws IOException {
        Validation.notNull("file", file);
        return read(model(file), file, false, baseLink, tipLinks);
    }

    /**
     * {@link #read(Path, String, String...)} from a model already read, standing on a floating base
     * ({@link KinematicTree#addFloatingBase}) where {@code floating} is true.
     */
    public static UrdfChain read(Model model, Path file, boolean floating, String baseLink, String... tipLinks)
            throws UrdfReadException {
        Validation.notNull("baseLink", baseLink);
        Validation.notNull("tipLinks", tipLinks);
        if (tipLinks.length == 0) {
            throw new IllegalArgumentException("tipLinks must name at least one link, was empty");
        }
        Set<String> distinct = new HashSet<>();
        for (int i = 0; i < tipLinks.length; i++) {
            Validation.notNull("tipLinks[" + i + "]", tipLinks[i]);
            if (!distinct.add(tipLinks[i])) {
                throw new IllegalArgumentException("tipLinks names link '" + tipLinks[i] + "' twice");
            }
        }
        for (String link : concat(baseLink, tipLinks)) {
            if (!model.links().contains(link)) {
                throw new IllegalArgumentException("link '" + link + "' is not in " + file);
            }
        }
        Set<JointElement> spanned = jointSet(model);
        for (String tip : tipLinks) {
            for (JointElement joint : path(model.parentJointOf(), baseLink, tip)) {
                if (isFree(joint)) {
                    throw new UrdfReadException(file + ": joint '" + joint.name() + "' (" + joint.type()
                            + ") lies between link '" + baseLink + "' and link '" + tip + "'; iksolver solves through "
                            + "revolute, continuous and prismatic joints: take a base below it or a tip above it");
                }
                spanned.add(joint);
            }
        }
        return build(model, spanned, file, baseLink, tipLinks, false, floating);
    }

    /**
     * The whole robot: from its root link (the one link no joint has as child) to every leaf link, on a floating
     * base where {@code floating} is true.
     */
    public static UrdfChain readWhole(Model model, Path file, boolean floating) throws UrdfReadException {
        List<String> roots = new ArrayList<>();
        List<String> leaves = new ArrayList<>();
        for (String link : model.linkOrder()) {
            if (!model.parentJointOf().containsKey(link)) {
                roots.add(link);
            }
            if (!model.childJointsOf().containsKey(link)) {
                leaves.add(link);
            }
        }
        if (roots.size() != 1) {
            throw new UrdfReadException(file + " has " + roots.size() + " root links " + roots
                    + "; name the base: fromUrdf(file, baseLink, tipLinks...)");
        }
        // A robot hung from a world link by a floating or planar joint stands on the link below it.
        String base = roots.get(0);
        for (List<JointElement> below = model.childJointsOf().get(base);
                below != null && below.size() == 1 && isFree(below.get(0));
                below = model.childJointsOf().get(base)) {
            base = below.get(0).child();
        }
        // Another floating or planar joint and what hangs from it are left out (placed at rest,
        // like links a system does not span): the rest of the robot is still a robot. One walk
        // down, not one up from every link: a chain of thousands would make that quadratic.
        Set<JointElement> all = jointSet(model);
        Set<String> tips = new HashSet<>();
        java.util.ArrayDeque<String> stack = new java.util.ArrayDeque<>();
        stack.push(base);
        while (!stack.isEmpty()) {
            String link = stack.pop();
            List<JointElement> below = model.childJointsOf().get(link);
            if (below == null) {
                tips.add(link);
                continue;
            }
            for (JointElement joint : below) {
                if (!isFree(joint)) {
                    all.add(joint);
                    stack.push(joint.child());
                }
            }
        }
        List<String> reachable = new ArrayList<>();
        for (String leaf : leaves) {
            if (tips.contains(leaf)) {
                reachable.add(leaf);
            }
        }
        List<String> chosen = DefaultTips.choose(model, base, reachable);
        return build(model, all, file, base, chosen.toArray(new String[0]), true, floating);
    }

    /** Whether a joint is one iksolver does not solve through: floating (six variables) or planar (three). */
    private static boolean isFree(JointElement joint) {
        return joint.type().equals("floating") || joint.type().equals("planar");
    }

    /**
     * A set of joints by identity (a record's own hashCode is bootstrapped through invokedynamic
     * on first use, which costs a cold load tens of milliseconds), sized for every joint of the
     * model at once (growing one of ten thousand cost).
     */
    private static Set<JointElement> jointSet(Model model) {
        return Collections.newSetFromMap(new IdentityHashMap<>(model.joints().size()));
    }

    private static List<String> concat(String first, String[] rest) {
        List<String> all = new ArrayList<>();
        all.add(first);
        all.addAll(List.of(rest));
        return all;
    }

    public static Model model(Path file) throws IOException {
        XmlElement robot = parse(file);
        boolean quaternions;
        try {
            quaternions = UrdfOrigin.quaternions(robot);
        } catch (IllegalArgumentException e) {
            throw new UrdfReadException(file + ": " + e.getMessage());
        }
        // Sized for the file at once: growing maps of ten thousand links was a good part of reading them.
        int elements = robot.children().size();
        int capacity = Math.max(16, 2 * elements);
        Set<String> links = new HashSet<>(capacity);
        Map<String, XmlElement> linkElements = new HashMap<>(capacity);
        List<String> linkOrder = new ArrayList<>(elements);
        Map<String, JointElement> parentJointOf = new HashMap<>(capacity);
        Map<String, List<JointElement>> childJointsOf = new HashMap<>(capacity);
        Set<String> jointNames = new HashSet<>(capacity);
        List<JointElement> joints = new ArrayList<>(elements);
        for (XmlElement element : robot.children()) {
            if (element.tag().equals("link")) {
                String name = required(element, "name", "a <link>");
                if (!links.add(name)) {
                    throw new UrdfReadException("link '" + name + "' is defined twice");
                }
                linkOrder.add(name);
                linkElements.put(name, element);
            } else if (element.tag().equals("joint")) {
                JointElement joint = joint(element, quaternions);
                if (!jointNames.add(joint.name())) {
                    throw new UrdfReadException("joint '" + joint.name() + "' is defined twice");
                }
                joints.add(joint);
            }
        }
        for (JointElement joint : joints) {
            for (String link : new String[] {joint.parent(), joint.child()}) {
                if (!links.contains(link)) {
                    throw new UrdfReadException("joint '" + joint.name() + "' names link '" + link
                            + "', which is not defined");
                }
            }
            JointElement other = parentJointOf.put(joint.child(), joint);
            if (other != null) {
                throw new UrdfReadException("link '" + joint.child() + "' is the child of two joints, '" + other.name()
                        + "' and '" + joint.name() + "': a robot description is a tree");
            }
            // No lambda here: the first one in a JVM costs a cold load its bootstrap, milliseconds.
            List<JointElement> children = childJointsOf.get(joint.parent());
            if (children == null) {
                children = new ArrayList<>();
                childJointsOf.put(joint.parent(), children);
            }
            children.add(joint);
        }
        return new Model(robot, links, linkOrder, linkElements, joints, parentJointOf, childJointsOf);
    }

    private static XmlElement parse(Path file) throws IOException {
        byte[] bytes;
        // A FileInputStream, not Files.readAllBytes: its classes are in the JDK's shared archive,
        // where the NIO channels' are not (their loading shows in a cold load).
        try (FileInputStream in = new FileInputStream(file.toFile())) {
            // Refused by its size before reading, and by what was read should it grow meanwhile.
            bytes = file.toFile().length() > MAX_FILE_BYTES ? null : in.readNBytes(MAX_FILE_BYTES + 1);
            if (bytes == null || bytes.length > MAX_FILE_BYTES) {
                throw new UrdfReadException(file + " is larger than " + MAX_FILE_BYTES
                        + " bytes: not a robot description");
            }
        } catch (FileNotFoundException e) {
            throw Files.exists(file) ? e : new NoSuchFileException(file.toString());
        }
        XmlElement root;
        try {
            root = XmlElement.parse(bytes);
        } catch (io.github.iksolver.engine.xml.XmlFormatException e) {
            throw new UrdfReadException(file + " is not well-formed XML: " + e.getMessage(), e);
        }
        if (!root.tag().equals("robot")) {
            throw new UrdfReadException(file + ": the root element is <" + root.tag() + ">, not <robot>");
        }
        return root;
    }

    /** The joint types of the format. */
    private static final List<String> TYPES =
            List.of("revolute", "continuous", "prismatic", "fixed", "floating", "planar");

    /**
     * One joint. Every message names the joint and the element, and is put together only when it is
     * thrown: a large description's joints must not pay for words no one reads.
     */
    private static JointElement joint(XmlElement element, boolean quaternions) throws UrdfReadException {
        String name = required(element, "name", "a <joint>", "");
        String where = "joint '" + name + "'";
        String type = required(element, "type", where, "");
        if (!TYPES.contains(type)) {
            throw new UrdfReadException(where + " has type '" + type + "'; URDF joints are revolute, continuous, "
                    + "prismatic, fixed, floating and planar");
        }
        String parent = required(child(element, "parent", where), "link", where, " <parent>");
        String child = required(child(element, "child", where), "link", where, " <child>");
        XmlElement origin = element.child("origin");
        double[] xyz = origin == null ? null : triple(origin, "xyz", null, where, " <origin>");
        if (xyz == null) {
            xyz = new double[3];
        }
        for (double offset : xyz) {
            withinReach(offset, where, " <origin> xyz");
        }
        double[] rotation;
        try {
            rotation = origin == null ? identity() : UrdfOrigin.rotation(origin, quaternions);
        } catch (IllegalArgumentException e) {
            throw new UrdfReadException(where + " has " + e.getMessage());
        }
        XmlElement axisElement = element.child("axis");
        double[] axis = axisElement == null ? null : triple(axisElement, "xyz", null, where, " <axis>");
        if (axis == null) {
            axis = new double[] {1, 0, 0};
        }
        double length = Math.sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
        if (!type.equals("fixed") && !type.equals("floating") && length == 0) {
            throw new UrdfReadException(where + " has a zero <axis>");
        }
        double lower = Double.NEGATIVE_INFINITY;
        double upper = Double.POSITIVE_INFINITY;
        double velocity = Double.POSITIVE_INFINITY;
        XmlElement limits = element.child("limit");
        if (limits != null && !type.equals("fixed")) {
            // URDF's reference parser reads a missing or zero velocity as no limit; so does this.
            double given = number(limits, "velocity", 0, where, " <limit>");
            if (given < 0) {
                throw new UrdfReadException(where + " <limit> has velocity " + given + ", below 0");
            }
            velocity = given > 0 ? given : Double.POSITIVE_INFINITY;
        }
        if (type.equals("revolute") || type.equals("prismatic")) {
            XmlElement limit = element.child("limit");
            if (limit == null) {
                throw new UrdfReadException(where + " is " + type + " and needs a <limit>");
            }
            lower = number(limit, "lower", 0, where, " <limit>");
            upper = number(limit, "upper", 0, where, " <limit>");
            if (lower > upper) {
                throw new UrdfReadException(where + " <limit> has lower " + lower + " above upper " + upper);
            }
            if (type.equals("prismatic")) {
                withinReach(lower, where, " <limit> lower");
                withinReach(upper, where, " <limit> upper");
            }
        }
        double[] unit = length == 0 || length == 1 ? axis
                : new double[] {axis[0] / length, axis[1] / length, axis[2] / length};
        XmlElement mimic = element.child("mimic");
        String leader = "";
        double multiplier = 1;
        double offset = 0;
        if (mimic != null) {
            leader = required(mimic, "joint", where, " <mimic>");
            multiplier = number(mimic, "multiplier", 1, where, " <mimic>");
            offset = number(mimic, "offset", 0, where, " <mimic>");
            if (leader.equals(name)) {
                throw new UrdfReadException(where + " <mimic> names the joint itself");
            }
        }
        return new JointElement(name, type, parent, child, rotation, xyz, unit, lower, upper, leader, multiplier,
                offset, velocity);
    }

    /** The joints from the base to the tip, in order. */
    private static List<JointElement> path(Map<String, JointElement> parentJointOf, String base, String tip) {
        List<JointElement> path = new ArrayList<>();
        String link = tip;
        while (!link.equals(base)) {
            if (path.size() > parentJointOf.size()) {
                // More joints than the file has: some link came round again (each link has one parent joint).
                throw new IllegalArgumentException("the joints above link '" + tip + "' form a cycle through link '"
                        + cycleLink(parentJointOf, tip) + "'");
            }
            JointElement joint = parentJointOf.get(link);
            if (joint == null) {
                throw new IllegalArgumentException("no chain of joints leads from link '" + base + "' to link '"
                        + tip + "'");
            }
            path.add(joint);
            link = joint.parent();
        }
        Collections.reverse(path);
        return path;
    }

    /** The first link met twice going up from {@code tip}: where the cycle above it closes. */
    private static String cycleLink(Map<String, JointElement> parentJointOf, String tip) {
        Set<String> seen = new HashSet<>();
        String link = tip;
        while (seen.add(link)) {
            link = parentJointOf.get(link).parent();
        }
        return link;
    }

    /**
     * A step of the walk down from the base: the joint {@code via} that leads to a link (null for
     * the base), the index of the last movable joint above it (-1: the base), and the fixed
     * transform from that joint's child frame to {@code via}'s parent link.
     */
    private record Step(JointElement via, String link, int joint, double[] rotation, double[] translation) {
    }

    /**
     * Builds the engine from the base down, depth first (so that every subtree is a run of joint
     * indices), through the spanned joints only, folding fixed joints into the next joint's origin
     * or into a tip. One tip gives a chain; several give one end effector each, in the order given.
     * {@code skipStatic}: leave out tips with no movable joint above them, or behind the same joint
     * as an earlier tip (the whole-robot form, whose leaves include sensor frames). {@code floating}: the base stands
     * on a floating base, whose six joints come first; a tip with no joint of the robot's own above it rides on it.
     */
    private static UrdfChain build(Model model, Set<JointElement> spanned, Path file, String base, String[] tips,
                                     boolean skipStatic, boolean floating) throws UrdfReadException {
        Walk walk = new Walk(model, spanned, file, base, tips);
        int baseJoint = -1;
        if (floating) {
            baseJoint = walk.chain.addFloatingBase();
            walk.names.addAll(floatingBaseNames(model));
        }
        walk.stack.push(new Step(null, base, baseJoint, identity(), new double[3]));
        while (!walk.stack.isEmpty()) {
            walk.visit(walk.stack.pop());
        }
        KinematicTree chain = walk.chain;
        List<String> names = walk.names;
        Step[] tipSteps = walk.tipSteps;
        LinkPlacements placements = walk.placements;
        List<String> effectorNames = new ArrayList<>();
        List<Step> effectors = new ArrayList<>();
        Set<Integer> effectorJoints = new HashSet<>();
        for (int i = 0; i < tips.length; i++) {
            Step tip = tipSteps[i];
            boolean noJoint = tip.joint() < 0 || skipStatic && tip.joint() == baseJoint;
            boolean shared = !noJoint && !effectorJoints.add(tip.joint());
            if (skipStatic && (noJoint || shared)) {
                continue;
            }
            if (noJoint) {
                throw new UrdfReadException(file + ": no movable joint between link '" + base + "' and link '" + tips[i]
                        + "'");
            }
            if (shared) {
                throw new UrdfReadException(file + ": link '" + tips[i] + "' is behind the same joint ('"
                        + names.get(tip.joint()) + "') as another tip; name one of them");
            }
            effectorNames.add(tips[i]);
            effectors.add(tip);
        }
        if (chain.size() == 0 || effectors.isEmpty()) {
            throw new UrdfReadException(file + ": no movable joint between link '" + base + "' and the tips "
                    + List.of(tips));
        }
        if (effectors.size() == 1 && effectors.get(0).joint() == chain.size() - 1) {
            // A chain: its one effector at the end, the manual's form.
            Step tip = effectors.get(0);
            chain.setTip(tip.rotation(), tip.translation()[0], tip.translation()[1], tip.translation()[2]);
        } else {
            for (Step tip : effectors) {
                chain.addEffector(tip.joint(), tip.rotation(), tip.translation()[0], tip.translation()[1],
                        tip.translation()[2]);
            }
        }
        if (chain.reach() > Validation.MAX_REACH) {
            throw new UrdfReadException(file + ": the robot from link '" + base + "' reaches " + chain.reach()
                    + ", beyond the largest reach iksolver takes (" + Validation.MAX_REACH + ")");
        }
        followMimics(model, chain, names);
        RestPlacements.placeTheRest(model, base, placements);
        addBodies(model, chain, placements);
        return new UrdfChain(chain, names, effectorNames, placements);
    }

    /**
     * The walk down from the base: each link visited once, in a method of its own rather than the
     * loop's body, so that the JIT compiles it after a few hundred links; a long loop body runs
     * interpreted until the loop has turned tens of thousands of times (a big robot's whole load).
     */
    private static final class Walk {
        final KinematicTree chain = new KinematicTree();
        final List<String> names = new ArrayList<>();
        final Map<String, Integer> tipIndex = new HashMap<>();
        final Step[] tipSteps;
        final LinkPlacements placements;
        final java.util.ArrayDeque<Step> stack = new java.util.ArrayDeque<>();
        final Set<String> visited;
        public final Model model;
        final Set<JointElement> spanned;
        final Path file;
        final String base;

        Walk(Model model, Set<JointElement> spanned, Path file, String base, String[] tips) {
            this.model = model;
            this.spanned = spanned;
            this.file = file;
            this.base = base;
            // Sized for every link at once: growing sets of ten thousand was a good part of a big robot's read.
            int links = model.links().size();
            visited = new HashSet<>(2 * links);
            placements = new LinkPlacements(links);
            chain.reserve(spanned.size());
            tipSteps = new Step[tips.length];
            for (int i = 0; i < tips.length; i++) {
                tipIndex.put(tips[i], i);
            }
        }

        void visit(Step step) throws UrdfReadException {
            if (!visited.add(step.link())) {
                throw new UrdfReadException(file + ": the joints below link '" + base + "' reach link '" + step.link()
                        + "' twice");
            }
            int joint = step.joint();
            double[] rotation = step.rotation();
            double[] translation = step.translation();
            JointElement via = step.via();
            if (via != null) {
                double[] composedRotation = multiply(rotation, via.rotation());
                double[] composedTranslation = transform(rotation, translation, via.translation());
                if (via.type().equals("fixed")) {
                    rotation = composedRotation;
                    translation = composedTranslation;
                } else {
                    joint = addJoint(chain, joint, via, composedRotation, composedTranslation);
                    names.add(via.name());
                    rotation = identity();
                    translation = new double[3];
                }
            }
            placements.add(step.link(), joint, rotation, translation);
            Integer tip = tipIndex.get(step.link());
            if (tip != null) {
                tipSteps[tip] = new Step(null, step.link(), joint, rotation, translation);
            }
            List<JointElement> children = model.childJointsOf().getOrDefault(step.link(), List.of());
            for (int c = children.size() - 1; c >= 0; c--) {
                JointElement child = children.get(c);
                if (spanned.contains(child)) {
                    // Pushed last-first, so that the first child's subtree is walked first.
                    stack.push(new Step(child, child.child(), joint, rotation, translation));
                }
            }
        }
    }

    /**
     * Makes each mimic joint of the tree follow the joint it mimics, through any chain of mimics (composed); one whose
     * leader lies outside the tree holds its value at the leader's rest (0). A mimic that names no joint of the file,
     * or that leads round in a loop, is read as none, its joint free: published files have both (a hand's fingers
     * mimicking a joint named without its side's prefix), and the rest of such a robot is worth loading.
     */
    private static void followMimics(Model model, KinematicTree chain, List<String> names) {
        boolean any = false;
        for (JointElement joint : model.joints()) {
            any |= !joint.mimic().isEmpty();
        }
        if (!any) {
            return;
        }
        Map<String, JointElement> byName = new HashMap<>();
        for (JointElement joint : model.joints()) {
            byName.put(joint.name(), joint);
        }
        for (int j = 0; j < names.size(); j++) {
            JointElement joint = byName.get(names.get(j));
            if (joint == null || joint.mimic().isEmpty()) {
                continue;
            }
            double multiplier = 1;
            double offset = 0;
            Set<String> seen = new HashSet<>();
            JointElement at = joint;
            while (at != null && !at.mimic().isEmpty() && seen.add(at.name())) {
                // value(at) = m · value(leader) + o, so value(joint) = multiplier · (m · leader + o) + offset.
                offset += multiplier * at.offset();
                multiplier *= at.multiplier();
                at = byName.get(at.mimic());
            }
            if (at == null || !at.mimic().isEmpty()) {
                continue;
            }
            int leader = at.type().equals("fixed") ? -1 : names.indexOf(at.name());
            chain.follow(j, leader, multiplier, offset);
        }
    }

    /**
     * Each placed link's {@code <inertial>} mass, at its {@code <origin>} in the link's frame, as a body of the tree
     * (on the joint the link rides on): what the centre of mass is made of. A mass of 0 (a frame's dummy link) adds
     * nothing; a negative one is refused.
     */
    private static void addBodies(Model model, KinematicTree chain, LinkPlacements placements)
            throws UrdfReadException {
        for (String link : placements.names()) {
            XmlElement element = model.linkElements().get(link);
            XmlElement inertial = element == null ? null : element.child("inertial");
            XmlElement massElement = inertial == null ? null : inertial.child("mass");
            if (massElement == null) {
                continue;
            }
            String where = "link '" + link + "'";
            double mass = number(massElement, "value", 0, where, " <inertial> <mass>");
            if (mass < 0) {
                throw new UrdfReadException(where + " <inertial> <mass> is " + mass + ", below 0");
            }
            if (mass == 0) {
                continue;
            }
            XmlElement origin = inertial.child("origin");
            double[] c = origin == null ? null : triple(origin, "xyz", null, where, " <inertial> <origin>");
            if (c == null) {
                c = new double[3];
            }
            double[] offset = placements.offset(link);
            double[] local = transform(java.util.Arrays.copyOfRange(offset, 0, 9),
                    java.util.Arrays.copyOfRange(offset, 9, 12), c);
            chain.addBody(placements.joint(link), mass, local[0], local[1], local[2]);
        }
    }

    /**
     * The floating base's joint names, one per engine joint (the ball's three share one): {@code floating_base_x},
     * {@code _y}, {@code _z} and {@code floating_base}, with underscores in front while the file has a joint of one
     * of those names.
     */
    private static List<String> floatingBaseNames(Model model) {
        Set<String> taken = new HashSet<>();
        for (JointElement joint : model.joints()) {
            taken.add(joint.name());
        }
        String prefix = "floating_base";
        while (taken.contains(prefix) || taken.contains(prefix + "_x") || taken.contains(prefix + "_y")
                || taken.contains(prefix + "_z")) {
            prefix = "_" + prefix;
        }
        return List.of(prefix + "_x", prefix + "_y", prefix + "_z", prefix, prefix, prefix);
    }

    private static int addJoint(KinematicTree chain, int parent, JointElement joint, double[] rotation,
                                double[] translation) {
        byte type = switch (joint.type()) {
            case "revolute" -> KinematicTree.REVOLUTE;
            case "continuous" -> KinematicTree.CONTINUOUS;
            default -> KinematicTree.PRISMATIC;
        };
        double initial = type == KinematicTree.CONTINUOUS ? 0 : Math.max(joint.lower(), Math.min(joint.upper(), 0));
        int added = chain.add(parent, type, rotation, translation[0], translation[1], translation[2],
                joint.axis()[0], joint.axis()[1], joint.axis()[2], initial, joint.lower(), joint.upper());
        if (joint.velocity() < Double.POSITIVE_INFINITY) {
            chain.setSpeedLimit(added, joint.velocity());
        }
        return added;
    }

    static double[] identity() {
        return new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1};
    }

    /** {@code t + R · v}. */
    static double[] transform(double[] r, double[] t, double[] v) {
        double[] out = new double[3];
        for (int row = 0; row < 3; row++) {
            out[row] = t[row] + r[3 * row] * v[0] + r[3 * row + 1] * v[1] + r[3 * row + 2] * v[2];
        }
        return out;
    }

    /** R = Rz(yaw) · Ry(pitch) · Rx(roll), row-major. */
    public static double[] rollPitchYaw(double[] rpy) {
        double cr = Math.cos(rpy[0]);
        double sr = Math.sin(rpy[0]);
        double cp = Math.cos(rpy[1]);
        double sp = Math.sin(rpy[1]);
        double cy = Math.cos(rpy[2]);
        double sy = Math.sin(rpy[2]);
        return new double[] {
            cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
            sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
            -sp, cp * sr, cp * cr,
        };
    }

    static double[] multiply(double[] a, double[] b) {
        double[] product = new double[9];
        BallRotation.multiply(a, b, product);
        return product;
    }

    private static XmlElement child(XmlElement parent, String tag, String where) throws UrdfReadException {
        XmlElement child = parent.child(tag);
        if (child == null) {
            throw new UrdfReadException(where + " has no <" + tag + ">");
        }
        return child;
    }

    private static String required(XmlElement element, String attribute, String where) throws UrdfReadException {
        return required(element, attribute, where, "");
    }

    /** The attribute's value; {@code where} and {@code part} name the element, joined only if it is thrown. */
    private static String required(XmlElement element, String attribute, String where, String part)
            throws UrdfReadException {
        String value = element.attribute(attribute).trim();
        if (value.isEmpty()) {
            throw new UrdfReadException(where + part + " has no '" + attribute + "' attribute");
        }
        return value;
    }

    private static double number(XmlElement element, String attribute, double fallback, String where, String part)
            throws UrdfReadException {
        double[] value = new double[1];
        int read = element.numbers(attribute, value);
        if (read != -1) {
            return read == 1 ? value[0] : fallback;
        }
        // Not one finite number: the text says what it is instead.
        String text = element.attribute(attribute).trim();
        if (text.isEmpty()) {
            return fallback;
        }
        return parse(text, where, part, " " + attribute);
    }

    private static double[] triple(XmlElement element, String attribute, double[] fallback, String where, String part)
            throws UrdfReadException {
        double[] values = new double[3];
        int read = element.numbers(attribute, values);
        if (read != -1) {
            return read == 3 ? values : fallback;
        }
        // Not three finite numbers: the text says what it is instead.
        String text = element.attribute(attribute).trim();
        if (text.isEmpty()) {
            return fallback;
        }
        String[] parts = words(text);
        if (parts.length != 3) {
            throw new UrdfReadException(where + part + " " + attribute + " needs three numbers, was '" + text + "'");
        }
        for (int i = 0; i < 3; i++) {
            values[i] = parse(parts[i], where, part, text, attribute);
        }
        return values;
    }

    /**
     * The white-space separated words of a trimmed text. By hand, not {@code String.split}: a
     * regular expression would set up the JDK's method-handle machinery, milliseconds of a cold load.
     */
    static String[] words(String text) {
        List<String> words = new ArrayList<>(3);
        int i = 0;
        while (i < text.length()) {
            while (i < text.length() && Character.isWhitespace(text.charAt(i))) {
                i++;
            }
            int start = i;
            while (i < text.length() && !Character.isWhitespace(text.charAt(i))) {
                i++;
            }
            if (i > start) {
                words.add(text.substring(start, i));
            }
        }
        return words.toArray(new String[0]);
    }

    /** A length (an offset, a travel) within what the float API can represent: see {@code JointSystem.MAX_REACH}. */
    private static void withinReach(double value, String where, String part) throws UrdfReadException {
        if (Math.abs(value) > Validation.MAX_REACH) {
            throw new UrdfReadException(where + part + " is " + value + ", beyond the largest length iksolver takes ("
                    + Validation.MAX_REACH + ")");
        }
    }

    private static double parse(String text, String where, String part, String attribute) throws UrdfReadException {
        try {
            double value = DecimalNumbers.parse(text);
            if (!Double.isFinite(value)) {
                throw new UrdfReadException(where + part + attribute + " has a value that is not a finite number: '"
                        + text + "'");
            }
            return value;
        } catch (NumberFormatException e) {
            throw new UrdfReadException(where + part + attribute + " has a value that is not a number: '" + text + "'",
                    e);
        }
    }

    /** A number of a triple, named in the message with the whole triple's text. */
    private static double parse(String word, String where, String part, String text, String attribute)
            throws UrdfReadException {
        try {
            double value = DecimalNumbers.parse(word);
            if (!Double.isFinite(value)) {
                throw new UrdfReadException(where + part + " " + attribute + " '" + text
                        + "' has a value that is not a finite number: '" + word + "'");
            }
            return value;
        } catch (NumberFormatException e) {
            throw new UrdfReadException(where + part + " " + attribute + " '" + text
                    + "' has a value that is not a number: '" + word + "'", e);
        }
    }
}
