package io.github.iksolver.ik;

import io.github.iksolver.engine.kinematics.Validation;
import io.github.iksolver.engine.urdf.UrdfOrigin;
import io.github.iksolver.engine.urdf.XmlElement;
import io.github.iksolver.math.Matrix4f;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Reads the {@code <visual>} and {@code <collision>} elements of URDF links, leniently: a shape
 * element that is malformed becomes an {@link UrdfGeometry.Unsupported} saying why, never an
 * exception, because a file whose kinematics are sound must still load when a drawing detail is
 * not (the kinematics reader ignores these elements altogether).
 */
final class UrdfShapeReader {
    /** Named materials at the robot's top level: their colours. */
    private final Map<String, UrdfColour> materials = new HashMap<>();
    /** Whether the file's version allows quaternion origins (its version was checked when it was read). */
    private final boolean quaternions;

    UrdfShapeReader(XmlElement robot) {
        quaternions = UrdfOrigin.quaternions(robot);
        for (XmlElement element : robot.children()) {
            if (element.tag().equals("material")) {
                UrdfColour colour = colour(element);
                String name = element.attribute("name").trim();
                if (colour != null && !name.isEmpty()) {
                    materials.put(name, colour);
                }
            }
        }
    }

    /** The link's elements with tag {@code visual} or {@code collision}, in the file's order. */
    List<UrdfShape> shapes(XmlElement link, String tag) {
        String name = link.attribute("name").trim();
        List<UrdfShape> shapes = new ArrayList<>();
        for (XmlElement element : link.children()) {
            if (element.tag().equals(tag)) {
                shapes.add(shape(name, element));
            }
        }
        return List.copyOf(shapes);
    }

    private UrdfShape shape(String link, XmlElement element) {
        String material = "";
        UrdfColour colour = null;
        XmlElement materialElement = element.child("material");
        if (materialElement != null) {
            material = materialElement.attribute("name").trim();
            colour = colour(materialElement);
            if (colour == null) {
                colour = materials.get(material);
            }
        }
        Matrix4f origin;
        UrdfGeometry geometry;
        try {
            origin = origin(element.child("origin"));
            geometry = geometry(element.child("geometry"));
        } catch (IllegalArgumentException e) {
            origin = Matrix4f.identity();
            geometry = new UrdfGeometry.Unsupported(e.getMessage());
        }
        return new UrdfShape(link, origin, geometry, colour, material);
    }

    private Matrix4f origin(XmlElement origin) {
        if (origin == null) {
            return Matrix4f.identity();
        }
        double[] xyz = UrdfOrigin.numbers(origin, "xyz", 3, new double[3]);
        for (double offset : xyz) {
            if (Math.abs(offset) > Validation.MAX_REACH) {
                throw new IllegalArgumentException("an <origin> xyz '" + origin.attribute("xyz").trim()
                        + "' beyond the largest length iksolver takes (" + Validation.MAX_REACH + ")");
            }
        }
        double[] r = UrdfOrigin.rotation(origin, quaternions);
        return new Matrix4f(
                (float) r[0], (float) r[1], (float) r[2], (float) xyz[0],
                (float) r[3], (float) r[4], (float) r[5], (float) xyz[1],
                (float) r[6], (float) r[7], (float) r[8], (float) xyz[2],
                0, 0, 0, 1);
    }

    private static UrdfGeometry geometry(XmlElement geometry) {
        if (geometry == null || geometry.children().isEmpty()) {
            return new UrdfGeometry.Unsupported("no <geometry>");
        }
        XmlElement shape = geometry.children().get(0);
        switch (shape.tag()) {
            case "box": {
                double[] size = positive(UrdfOrigin.numbers(shape, "size", 3, null), "<box> size");
                return new UrdfGeometry.Box(size[0], size[1], size[2]);
            }
            case "cylinder": {
                double radius = positive(UrdfOrigin.numbers(shape, "radius", 1, null), "<cylinder> radius")[0];
                double length = positive(UrdfOrigin.numbers(shape, "length", 1, null), "<cylinder> length")[0];
                return new UrdfGeometry.Cylinder(radius, length);
            }
            case "sphere":
                return new UrdfGeometry.Sphere(positive(UrdfOrigin.numbers(shape, "radius", 1, null),
                        "<sphere> radius")[0]);
            case "mesh": {
                String filename = shape.attribute("filename").trim();
                if (filename.isEmpty()) {
                    return new UrdfGeometry.Unsupported("a <mesh> without a filename");
                }
                double[] scale = UrdfOrigin.numbers(shape, "scale", 3, new double[] {1, 1, 1});
                for (double s : scale) {
                    if (s == 0 || Math.abs(s) > Validation.MAX_REACH) {
                        return new UrdfGeometry.Unsupported("a <mesh> " + filename + " with scale '"
                                + shape.attribute("scale").trim() + "'");
                    }
                }
                return new UrdfGeometry.MeshFile(filename, scale[0], scale[1], scale[2]);
            }
            default:
                return new UrdfGeometry.Unsupported("a <" + shape.tag() + ">");
        }
    }

    private static double[] positive(double[] values, String what) {
        for (double value : values) {
            if (!(value > 0 && value <= Validation.MAX_REACH)) {
                throw new IllegalArgumentException("a " + what + " of " + value);
            }
        }
        return values;
    }

    /** {@code count} numbers from an attribute; {@code fallback} where it is absent (null: required). */
    /**
     * The colour of a {@code <material>}'s {@code <color rgba>}, clamped into [0, 1]; null if it has none or it is
     * malformed.
     */
    private static UrdfColour colour(XmlElement material) {
        XmlElement color = material.child("color");
        if (color == null) {
            return null;
        }
        double[] rgba;
        try {
            rgba = UrdfOrigin.numbers(color, "rgba", 4, null);
        } catch (IllegalArgumentException e) {
            return null;
        }
        return new UrdfColour(unit(rgba[0]), unit(rgba[1]), unit(rgba[2]), unit(rgba[3]));
    }

    private static float unit(double value) {
        return (float) Math.max(0, Math.min(1, value));
    }
}
