package io.github.iksolver.ik;

/**
 * The geometry of a link's {@code <visual>} or {@code <collision>} in a URDF file, in the link's
 * shape frame (see {@link UrdfShape#origin()}), in the file's length unit (metres, for URDF).
 * A kind of geometry is one record; a viewer turns each into triangles.
 */
public interface UrdfGeometry {
    /** A box centred on the shape frame's origin, with edges of these lengths along its x, y and z axes. */
    record Box(double x, double y, double z) implements UrdfGeometry {
    }

    /** A cylinder about the shape frame's z axis, centred on its origin: {@code length} long in all. */
    record Cylinder(double radius, double length) implements UrdfGeometry {
    }

    /** A sphere centred on the shape frame's origin. */
    record Sphere(double radius) implements UrdfGeometry {
    }

    /**
     * A mesh file, as the URDF names it ({@code package://NAME/...}, {@code file://...} or a path
     * relative to the URDF file), scaled by {@code (scaleX, scaleY, scaleZ)} along the shape
     * frame's axes (the file's {@code scale}, default 1).
     */
    record MeshFile(String filename, double scaleX, double scaleY, double scaleZ) implements UrdfGeometry {
    }

    /**
     * A geometry iksolver does not read (a {@code <capsule>}, say) or could not read (a box whose
     * size is not three numbers): {@code description} says which, for a warning.
     */
    record Unsupported(String description) implements UrdfGeometry {
    }
}
