package io.github.iksolver.testing;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;

/** Small URDF documents written by tests: links, joints and the file around them. */
public final class UrdfText {
    private UrdfText() {
    }

    /** Writes {@code <robot>} around {@code body} to {@code folder/name}. */
    public static Path write(Path folder, String name, String body) {
        Path file = folder.resolve(name);
        try {
            Files.writeString(file, "<?xml version=\"1.0\"?>\n<robot name=\"test\">\n" + body + "</robot>\n");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return file;
    }

    public static String links(String... names) {
        StringBuilder text = new StringBuilder();
        for (String name : names) {
            text.append("<link name=\"").append(name).append("\"/>\n");
        }
        return text.toString();
    }

    /** A joint; {@code inside} holds its origin, axis and limit elements. */
    public static String joint(String name, String type, String parent, String child, String inside) {
        return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\""
                + child + "\"/>" + inside + "</joint>\n";
    }

    public static String origin(double x, double y, double z) {
        return "<origin xyz=\"" + x + " " + y + " " + z + "\"/>";
    }

    public static String axis(double x, double y, double z) {
        return "<axis xyz=\"" + x + " " + y + " " + z + "\"/>";
    }

    public static String limit(double lower, double upper) {
        return "<limit lower=\"" + lower + "\" upper=\"" + upper + "\" effort=\"1\" velocity=\"1\"/>";
    }

    /**
     * A gripper: a wrist turning about z at the origin, a hand 0.1 above it, and two fingers sliding along ±y from
     * 0.05 above the hand (limits [0, 0.04] and [0, 0.03]), their tips 0.02 above; the right finger mimics the left
     * with {@code multiplier} and {@code offset}.
     */
    public static String mimicGripper(double multiplier, double offset) {
        return links("base", "hand", "left", "right", "left_tip", "right_tip")
                + joint("wrist", "revolute", "base", "hand", origin(0, 0, 0.1) + axis(0, 0, 1) + limit(-3, 3))
                + joint("left_slide", "prismatic", "hand", "left", origin(0, 0, 0.05) + axis(0, 1, 0)
                        + limit(0, 0.04))
                + joint("right_slide", "prismatic", "hand", "right", origin(0, 0, 0.05) + axis(0, -1, 0)
                        + limit(0, 0.03) + "<mimic joint=\"left_slide\" multiplier=\"" + multiplier + "\" offset=\""
                        + offset + "\"/>")
                + joint("left_fixed", "fixed", "left", "left_tip", origin(0, 0, 0.02))
                + joint("right_fixed", "fixed", "right", "right_tip", origin(0, 0, 0.02));
    }
}
