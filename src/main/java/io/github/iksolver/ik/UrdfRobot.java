package io.github.iksolver.ik;

import io.github.iksolver.engine.kinematics.Validation;
import io.github.iksolver.engine.urdf.UrdfReadException;
import io.github.iksolver.engine.urdf.UrdfReader;
import io.github.iksolver.engine.urdf.XmlElement;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

/**
 * A URDF robot description read once: its links with their visual and collision shapes, and
 * the joint systems it can make. {@link JointSystem#fromUrdf(Path, String, String...)} is the
 * same as {@code UrdfRobot.read(file).newJointSystem(base, tips)}; read the robot once to make
 * several systems or to draw it.
 *
 * <p>The kinematics are checked when the file is read (see {@link JointSystem#fromUrdf}); the
 * shapes are read leniently, when first asked for: a malformed shape is an
 * {@link UrdfGeometry.Unsupported} saying why, never an exception. Immutable once read, and
 * safe to share between threads.
 */
public final class UrdfRobot {
    private final Path file;
    private final UrdfReader.Model model;
    /** Read on first use; guarded by this. */
    private UrdfShapeReader shapes;

    private UrdfRobot(Path file, UrdfReader.Model model) {
        this.file = file;
        this.model = model;
    }

    /**
     * Reads a URDF file.
     *
     * @param file the URDF file
     * @return the robot as the file describes it
     * @throws UrdfException if the file is not well-formed XML or not a usable URDF (naming the element)
     * @throws IOException if the file cannot be read
     * @throws IllegalArgumentException if {@code file} is null
     */
    public static UrdfRobot read(Path file) throws IOException {
        Validation.notNull("file", file);
        try {
            return new UrdfRobot(file, UrdfReader.model(file));
        } catch (UrdfReadException e) {
            throw UrdfException.of(e);
        }
    }

    /** @return the file it was read from */
    public Path getFile() {
        return file;
    }

    /** @return every link, in the file's order; unmodifiable */
    public List<String> getLinkNames() {
        return List.copyOf(model.linkOrder());
    }

    /** @return the links that are no joint's child, in the file's order (one, for a robot of one tree) */
    public List<String> getRootLinks() {
        return model.linkOrder().stream().filter(link -> !model.parentJointOf().containsKey(link)).toList();
    }

    /**
     * @param link a link's name
     * @return the link's parent link (through the joint whose child it is), or null for a root link
     * @throws IllegalArgumentException if there is no such link
     */
    public String getParentLink(String link) {
        if (link == null || !model.links().contains(link)) {
            throw new IllegalArgumentException("link must be one of the links of " + file + ", was "
                    + (link == null ? "null" : "'" + link + "'"));
        }
        UrdfReader.JointElement joint = model.parentJointOf().get(link);
        return joint == null ? null : joint.parent();
    }

    /**
     * @param link a link's name
     * @return the {@code <visual>} shapes of a link, in the file's order; unmodifiable, empty for a link without any
     * @throws IllegalArgumentException if there is no such link
     */
    public List<UrdfShape> getVisuals(String link) {
        return shapes(link, "visual");
    }

    /**
     * @param link a link's name
     * @return the {@code <collision>} shapes of a link, in the file's order; unmodifiable, empty for a link without any
     * @throws IllegalArgumentException if there is no such link
     */
    public List<UrdfShape> getCollisions(String link) {
        return shapes(link, "collision");
    }

    private List<UrdfShape> shapes(String link, String tag) {
        XmlElement element = link == null ? null : model.linkElements().get(link);
        if (element == null) {
            throw new IllegalArgumentException("link must be one of the links of " + file + ", was "
                    + (link == null ? "null" : "'" + link + "'"));
        }
        synchronized (this) {
            if (shapes == null) {
                shapes = new UrdfShapeReader(model.robot());
            }
            return shapes.shapes(element, tag);
        }
    }

    /**
     * The tree spanned by {@code baseLink} and the tips, as {@link JointSystem#fromUrdf(Path, String, String...)} makes
     * it.
     *
     * @param baseLink the link the tree stands on
     * @param tipLinks one or more links, each an end effector
     * @return a new joint system, every value at 0 clamped into its limits
     * @throws UrdfException if two tips are behind the same joint, or no movable joint leads to a tip
     * @throws IllegalArgumentException if a link is unknown or not below the base, or the tips are empty or repeat
     */
    public JointSystem newJointSystem(String baseLink, String... tipLinks) throws UrdfException {
        return newJointSystem(RobotBase.FIXED, baseLink, tipLinks);
    }

    /**
     * The whole robot, as {@link JointSystem#fromUrdf(Path)} makes it.
     *
     * @return a new joint system, every value at 0 clamped into its limits
     * @throws UrdfException if the robot has more than one root link or no movable joint
     */
    public JointSystem newJointSystem() throws UrdfException {
        return newJointSystem(RobotBase.FIXED);
    }

    /**
     * The whole robot, as {@link JointSystem#fromUrdf(Path, RobotBase)} makes it.
     *
     * @param base fixed or floating
     * @return a new joint system, every value at 0 clamped into its limits
     * @throws UrdfException if the robot has more than one root link or no movable joint
     * @throws IllegalArgumentException if {@code base} is null
     */
    public JointSystem newJointSystem(RobotBase base) throws UrdfException {
        Validation.notNull("base", base);
        try {
            return new JointSystem(UrdfReader.readWhole(model, file, base == RobotBase.FLOATING));
        } catch (UrdfReadException e) {
            throw UrdfException.of(e);
        }
    }

    /**
     * The tree spanned by {@code baseLink} and the tips, as
     * {@link JointSystem#fromUrdf(Path, RobotBase, String, String...)} makes it.
     *
     * @param base fixed or floating
     * @param baseLink the link the tree stands on, or floats as
     * @param tipLinks one or more links, each an end effector
     * @return a new joint system, every value at 0 clamped into its limits
     * @throws UrdfException if two tips are behind the same joint, or no movable joint leads to a tip
     * @throws IllegalArgumentException if {@code base} is null, a link is unknown or not below the base, or the tips
     *     are empty or repeat
     */
    public JointSystem newJointSystem(RobotBase base, String baseLink, String... tipLinks) throws UrdfException {
        Validation.notNull("base", base);
        try {
            return new JointSystem(UrdfReader.read(model, file, base == RobotBase.FLOATING, baseLink, tipLinks));
        } catch (UrdfReadException e) {
            throw UrdfException.of(e);
        }
    }
}
