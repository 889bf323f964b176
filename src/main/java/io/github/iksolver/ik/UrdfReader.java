package io.github.iksolver.ik;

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
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * Reads the serial chain between two links of a URDF robot description with our own small XML
 * reader ({@link XmlElement}: no DTD, no entities, nothing fetched, and no start-up cost). Only the {@code link} and {@code joint} children of {@code robot} matter; of a joint,
 * its {@code type}, {@code parent}, {@code child}, {@code origin} ({@code xyz}, and {@code rpy}:
 * roll about x, then pitch about y, then yaw about z, in fixed axes), {@code axis} (default
 * {@code 1 0 0}) and the {@code lower} and {@code upper} of {@code limit}. Everything else is
 * accepted and ignored.
 */
final class UrdfReader {
    /** The largest URDF file read (64 MiB: the largest published descriptions are a few MB), so that a wrong file cannot exhaust the memory. */
    static final int MAX_FILE_BYTES = 64 << 20;

    private UrdfReader() {
    }

    /** One joint as the file gives it. */
    private record JointElement(String name, String type, String parent, String child, double[] rotation,
                                double[] translation, double[] axis, double lower, double upper) {
    }

    static JointSystem read(Path file, String baseLink, String tipLink) throws IOException {
        Validation.notNull("file", file);
        Validation.notNull("baseLink", baseLink);
        Validation.notNull("tipLink", tipLink);
        XmlElement robot = parse(file);
        Set<String> links = new HashSet<>();
        Map<String, JointElement> parentJointOf = new HashMap<>();
        Set<String> jointNames = new HashSet<>();
        List<JointElement> joints = new ArrayList<>();
        for (XmlElement element : robot.children()) {
            if (element.tag().equals("link")) {
                String name = required(element, "name", "a <link>");
                if (!links.add(name)) {
                    throw new UrdfException("link '" + name + "' is defined twice");
                }
            } else if (element.tag().equals("joint")) {
                JointElement joint = joint(element);
                if (!jointNames.add(joint.name())) {
                    throw new UrdfException("joint '" + joint.name() + "' is defined twice");
                }
                joints.add(joint);
            }
        }
        for (JointElement joint : joints) {
            for (String link : new String[] {joint.parent(), joint.child()}) {
                if (!links.contains(link)) {
                    throw new UrdfException("joint '" + joint.name() + "' names link '" + link + "', which is not defined");
                }
            }
            JointElement other = parentJointOf.put(joint.child(), joint);
            if (other != null) {
                throw new UrdfException("link '" + joint.child() + "' is the child of two joints, '" + other.name()
                        + "' and '" + joint.name() + "': a robot description is a tree");
            }
        }
        for (String link : new String[] {baseLink, tipLink}) {
            if (!links.contains(link)) {
                throw new IllegalArgumentException("link '" + link + "' is not in " + file);
            }
        }
        return build(path(parentJointOf, baseLink, tipLink), file, baseLink, tipLink);
    }

    private static XmlElement parse(Path file) throws IOException {
        byte[] bytes;
        // A FileInputStream, not Files.readAllBytes: its classes are in the JDK's shared archive,
        // where the NIO channels' are not (5 ms of a cold load).
        try (FileInputStream in = new FileInputStream(file.toFile())) {
            // Refused by its size before reading, and by what was read should it grow meanwhile.
            bytes = file.toFile().length() > MAX_FILE_BYTES ? null : in.readNBytes(MAX_FILE_BYTES + 1);
            if (bytes == null || bytes.length > MAX_FILE_BYTES) {
                throw new UrdfException(file + " is larger than " + MAX_FILE_BYTES + " bytes: not a robot description");
            }
        } catch (FileNotFoundException e) {
            throw Files.exists(file) ? e : new NoSuchFileException(file.toString());
        }
        XmlElement root;
        try {
            root = XmlElement.parse(bytes);
        } catch (XmlElement.XmlFormatException e) {
            throw new UrdfException(file + " is not well-formed XML: " + e.getMessage(), e);
        }
        if (!root.tag().equals("robot")) {
            throw new UrdfException(file + ": the root element is <" + root.tag() + ">, not <robot>");
        }
        return root;
    }

    private static JointElement joint(XmlElement element) throws UrdfException {
        String name = required(element, "name", "a <joint>");
        String type = required(element, "type", "joint '" + name + "'");
        String where = "joint '" + name + "'";
        if (!List.of("revolute", "continuous", "prismatic", "fixed").contains(type)) {
            throw new UrdfException(where + " has type '" + type
                    + "'; iksolver supports revolute, continuous, prismatic and fixed joints");
        }
        String parent = required(child(element, "parent", where), "link", where + " <parent>");
        String child = required(child(element, "child", where), "link", where + " <child>");
        XmlElement origin = element.child("origin");
        double[] xyz = origin == null ? new double[3] : triple(origin, "xyz", new double[3], where + " <origin>");
        for (double offset : xyz) {
            withinReach(offset, where + " <origin> xyz");
        }
        double[] rpy = origin == null ? new double[3] : triple(origin, "rpy", new double[3], where + " <origin>");
        XmlElement axisElement = element.child("axis");
        double[] axis = axisElement == null ? new double[] {1, 0, 0}
                : triple(axisElement, "xyz", new double[] {1, 0, 0}, where + " <axis>");
        double length = Math.sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
        if (!type.equals("fixed") && length == 0) {
            throw new UrdfException(where + " has a zero <axis>");
        }
        double lower = Double.NEGATIVE_INFINITY;
        double upper = Double.POSITIVE_INFINITY;
        if (type.equals("revolute") || type.equals("prismatic")) {
            XmlElement limit = element.child("limit");
            if (limit == null) {
                throw new UrdfException(where + " is " + type + " and needs a <limit>");
            }
            lower = number(limit, "lower", 0, where + " <limit>");
            upper = number(limit, "upper", 0, where + " <limit>");
            if (lower > upper) {
                throw new UrdfException(where + " <limit> has lower " + lower + " above upper " + upper);
            }
            if (type.equals("prismatic")) {
                withinReach(lower, where + " <limit> lower");
                withinReach(upper, where + " <limit> upper");
            }
        }
        double[] unit = length == 0 ? axis : new double[] {axis[0] / length, axis[1] / length, axis[2] / length};
        return new JointElement(name, type, parent, child, rollPitchYaw(rpy), xyz, unit, lower, upper);
    }

    /** The joints from the base to the tip, in order. */
    private static List<JointElement> path(Map<String, JointElement> parentJointOf, String base, String tip) {
        List<JointElement> path = new ArrayList<>();
        Set<String> seen = new HashSet<>();
        String link = tip;
        while (!link.equals(base)) {
            if (!seen.add(link)) {
                throw new IllegalArgumentException("the joints above link '" + tip + "' form a cycle through link '"
                        + link + "'");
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

    private static JointSystem build(List<JointElement> path, Path file, String base, String tip) throws UrdfException {
        KinematicChain chain = new KinematicChain();
        List<Bone> bones = new ArrayList<>();
        List<String> names = new ArrayList<>();
        // Fixed joints fold into the next joint's origin (or the tip): pending = R, t so far.
        double[] pendingRotation = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        double[] pendingTranslation = new double[3];
        for (JointElement joint : path) {
            double[] rotation = multiply(pendingRotation, joint.rotation());
            double[] translation = new double[3];
            for (int row = 0; row < 3; row++) {
                translation[row] = pendingTranslation[row] + pendingRotation[3 * row] * joint.translation()[0]
                        + pendingRotation[3 * row + 1] * joint.translation()[1]
                        + pendingRotation[3 * row + 2] * joint.translation()[2];
            }
            if (joint.type().equals("fixed")) {
                pendingRotation = rotation;
                pendingTranslation = translation;
                continue;
            }
            byte type = switch (joint.type()) {
                case "revolute" -> KinematicChain.REVOLUTE;
                case "continuous" -> KinematicChain.CONTINUOUS;
                default -> KinematicChain.PRISMATIC;
            };
            double initial = type == KinematicChain.CONTINUOUS ? 0 : Math.max(joint.lower(), Math.min(joint.upper(), 0));
            chain.add(type, rotation, translation[0], translation[1], translation[2], joint.axis()[0], joint.axis()[1],
                    joint.axis()[2], initial, joint.lower(), joint.upper());
            names.add(joint.name());
            pendingRotation = new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1};
            pendingTranslation = new double[3];
        }
        if (chain.size() == 0) {
            throw new UrdfException(file + ": no movable joint between link '" + base + "' and link '" + tip + "'");
        }
        chain.setTip(pendingRotation, pendingTranslation[0], pendingTranslation[1], pendingTranslation[2]);
        if (chain.reach() > JointSystem.MAX_REACH) {
            throw new UrdfException(file + ": the chain from link '" + base + "' to link '" + tip + "' reaches "
                    + chain.reach() + ", beyond the largest reach iksolver takes (" + JointSystem.MAX_REACH + ")");
        }
        for (int j = 0; j < names.size(); j++) {
            new Bone(chain, bones, j, names.get(j));
        }
        return new JointSystem(chain, bones);
    }

    /** R = Rz(yaw) · Ry(pitch) · Rx(roll), row-major. */
    static double[] rollPitchYaw(double[] rpy) {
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

    private static double[] multiply(double[] a, double[] b) {
        double[] product = new double[9];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                product[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
            }
        }
        return product;
    }

    private static XmlElement child(XmlElement parent, String tag, String where) throws UrdfException {
        XmlElement child = parent.child(tag);
        if (child == null) {
            throw new UrdfException(where + " has no <" + tag + ">");
        }
        return child;
    }

    private static String required(XmlElement element, String attribute, String where) throws UrdfException {
        String value = element.attribute(attribute).trim();
        if (value.isEmpty()) {
            throw new UrdfException(where + " has no '" + attribute + "' attribute");
        }
        return value;
    }

    private static double number(XmlElement element, String attribute, double fallback, String where) throws UrdfException {
        String text = element.attribute(attribute).trim();
        if (text.isEmpty()) {
            return fallback;
        }
        return parse(text, where + " " + attribute);
    }

    private static double[] triple(XmlElement element, String attribute, double[] fallback, String where) throws UrdfException {
        String text = element.attribute(attribute).trim();
        if (text.isEmpty()) {
            return fallback;
        }
        String[] parts = words(text);
        if (parts.length != 3) {
            throw new UrdfException(where + " " + attribute + " needs three numbers, was '" + text + "'");
        }
        double[] values = new double[3];
        for (int i = 0; i < 3; i++) {
            values[i] = parse(parts[i], where + " " + attribute + " '" + text + "'");
        }
        return values;
    }

    /**
     * The white-space separated words of a trimmed text. By hand, not {@code String.split}: a
     * regular expression would set up the JDK's method-handle machinery, milliseconds of a cold load.
     */
    private static String[] words(String text) {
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

    /** A length (an offset, a travel) within what the float API can represent: see {@link JointSystem#MAX_REACH}. */
    private static void withinReach(double value, String where) throws UrdfException {
        if (Math.abs(value) > JointSystem.MAX_REACH) {
            throw new UrdfException(where + " is " + value + ", beyond the largest length iksolver takes ("
                    + JointSystem.MAX_REACH + ")");
        }
    }

    private static double parse(String text, String where) throws UrdfException {
        try {
            double value = Double.parseDouble(text);
            if (!Double.isFinite(value)) {
                throw new UrdfException(where + " has a value that is not a finite number: '" + text + "'");
            }
            return value;
        } catch (NumberFormatException e) {
            throw new UrdfException(where + " has a value that is not a number: '" + text + "'", e);
        }
    }
}
