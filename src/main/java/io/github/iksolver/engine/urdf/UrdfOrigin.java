package io.github.iksolver.engine.urdf;

import io.github.iksolver.engine.numbers.DecimalNumbers;

/**
 * The rotation of a URDF {@code <origin>}, as both readers take it: {@code rpy} (roll about x, then
 * pitch about y, then yaw about z, in fixed axes) or, from {@code <robot version="1.1">} on,
 * {@code quat_xyzw} (a quaternion, x, y, z then w, of any non-zero length), never both. The
 * versions read are {@value #VERSIONS}; a file without one is 1.0, and any other version is
 * refused by name, as the reference parser does.
 */
public final class UrdfOrigin {
    /** The versions of the format read. */
    static final String VERSIONS = "1.0, 1.1";

    private UrdfOrigin() {
    }

    /**
     * Whether the file's version allows {@code quat_xyzw} origins.
     *
     * @throws IllegalArgumentException naming a version that is not {@code major.minor}, or not one read
     */
    public static boolean quaternions(XmlElement robot) {
        String version = robot.attribute("version").trim();
        if (version.isEmpty() || version.equals("1.0")) {
            return false;
        }
        if (version.equals("1.1")) {
            return true;
        }
        boolean form = version.matches("[0-9]+\\.[0-9]+");
        throw new IllegalArgumentException("<robot version=\"" + version + "\"> is "
                + (form ? "a version" : "not a version") + " iksolver reads (it reads " + VERSIONS + ")");
    }

    /**
     * The origin's rotation, row-major.
     *
     * @param quaternions whether the file's version allows {@code quat_xyzw}
     * @throws IllegalArgumentException saying what is wrong with the rotation's attributes
     */
    public static double[] rotation(XmlElement origin, boolean quaternions) {
        double[] angles = new double[3];
        if (origin.numbers("rpy", angles) == 3 && origin.attribute("quat_xyzw").isBlank()) {
            return UrdfReader.rollPitchYaw(angles);
        }
        String rpy = origin.attribute("rpy").trim();
        String quaternion = origin.attribute("quat_xyzw").trim();
        if (quaternion.isEmpty()) {
            return rpy.isEmpty() ? UrdfReader.identity()
                    : UrdfReader.rollPitchYaw(numbers(origin, "rpy", 3, null));
        }
        if (!quaternions) {
            throw new IllegalArgumentException("an <origin> with quat_xyzw in a file of version 1.0: quaternion "
                    + "origins are version 1.1 (<robot version=\"1.1\">)");
        }
        if (!rpy.isEmpty()) {
            throw new IllegalArgumentException("an <origin> with both rpy and quat_xyzw: give one");
        }
        double[] q = numbers(origin, "quat_xyzw", 4, null);
        double length = Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        if (!(length > 0) || !Double.isFinite(length)) {
            throw new IllegalArgumentException("an <origin> quat_xyzw '" + quaternion + "' that is not a rotation");
        }
        double x = q[0] / length;
        double y = q[1] / length;
        double z = q[2] / length;
        double w = q[3] / length;
        return new double[] {
            1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
        };
    }

    /**
     * The attribute's {@code count} finite numbers, or {@code fallback} without it.
     *
     * @throws IllegalArgumentException naming the element and attribute: none and no fallback,
     *     another count, or a value that is not a finite number
     */
    public static double[] numbers(XmlElement element, String attribute, int count, double[] fallback) {
        double[] read = new double[count];
        int found = element.numbers(attribute, read);
        if (found == count || found == 0 && fallback != null) {
            return found == count ? read : fallback;
        }
        // Missing without a fallback, or not that many finite numbers: the text says which.
        String text = element.attribute(attribute).trim();
        if (text.isEmpty()) {
            if (fallback == null) {
                throw new IllegalArgumentException("a <" + element.tag() + "> without " + attribute);
            }
            return fallback;
        }
        String[] words = UrdfReader.words(text);
        if (words.length != count) {
            throw new IllegalArgumentException("a <" + element.tag() + "> " + attribute + " '" + text + "' that is not "
                    + count + " number" + (count == 1 ? "" : "s"));
        }
        double[] values = new double[count];
        for (int i = 0; i < count; i++) {
            try {
                values[i] = DecimalNumbers.parse(words[i]);
            } catch (NumberFormatException e) {
                values[i] = Double.NaN;
            }
            if (!Double.isFinite(values[i])) {
                throw new IllegalArgumentException("a <" + element.tag() + "> " + attribute + " '" + text
                        + "' that is not finite numbers");
            }
        }
        return values;
    }
}
