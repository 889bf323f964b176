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
}
