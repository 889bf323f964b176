package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.UrdfColour;
import io.github.iksolver.ik.UrdfGeometry;
import io.github.iksolver.ik.UrdfRobot;
import io.github.iksolver.ik.UrdfShape;
import io.github.iksolver.math.Matrix4f;
import io.github.iksolver.viewer.Bounds;
import io.github.iksolver.viewer.Mesh;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * What to draw for each link of a URDF robot: its visual shapes (or, with {@code collision},
 * its collision shapes), their meshes loaded once each however many links use them. A link
 * whose visual cannot be drawn (a format not read, such as COLLADA; a missing or malformed
 * file) is drawn with its collision shapes instead; with none drawable either, as a box about
 * its frame. Each such fallback is one warning, never an exception; a link that declares no
 * visual is drawn as nothing, and so is a shape whose material is fully transparent (alpha 0);
 * other alphas are drawn opaque.
 */
public final class RobotShapes {
    /** The colour of shapes without a material colour, for primitives: the bundled bone's. */
    static final int DEFAULT_RGB = 0xDBD1B8;
    /** The colour of a box drawn for a link whose shapes could not be: a warning orange. */
    static final int FALLBACK_RGB = 0xE08A2E;

    private final Map<String, List<LinkShape>> byLink = new LinkedHashMap<>();
    private final List<String> warnings = new ArrayList<>();
    private final Map<Path, Mesh> meshes = new HashMap<>();
    private final Map<Path, String> failures = new HashMap<>();
    private final MeshLocator locator;
    private final UrdfRobot robot;

    private RobotShapes(UrdfRobot robot, List<Path> packagePath) {
        this.robot = robot;
        this.locator = new MeshLocator(robot.getFile(), packagePath);
    }

    /**
     * @param links the links to draw
     * @param frameSize the edge of the box drawn for a link that has nothing else to draw
     */
    static RobotShapes load(UrdfRobot robot, List<String> links, List<Path> packagePath, boolean collision,
                            double frameSize) {
        RobotShapes shapes = new RobotShapes(robot, packagePath);
        for (String link : links) {
            shapes.byLink.put(link, shapes.forLink(link, collision, frameSize));
        }
        return shapes;
    }

    private List<LinkShape> forLink(String link, boolean collision, double frameSize) {
        List<UrdfShape> declared = collision ? robot.getCollisions(link) : robot.getVisuals(link);
        List<String> problems = new ArrayList<>();
        List<LinkShape> drawn = shapes(declared, problems);
        if (problems.isEmpty()) {
            return drawn;
        }
        String what = "link '" + link + "': " + String.join("; ", problems);
        if (!collision) {
            List<String> collisionProblems = new ArrayList<>();
            List<LinkShape> instead = shapes(robot.getCollisions(link), collisionProblems);
            if (!instead.isEmpty() && collisionProblems.isEmpty()) {
                warnings.add(what + ": drawn with its collision geometry");
                return instead;
            }
            if (!drawn.isEmpty()) {
                warnings.add(what + ": drawn without it");
                return drawn;
            }
            if (!instead.isEmpty()) {
                warnings.add(what + ": drawn with what of its collision geometry could be read ("
                        + String.join("; ", collisionProblems) + ")");
                return instead;
            }
        } else if (!drawn.isEmpty()) {
            warnings.add(what + ": drawn without it");
            return drawn;
        }
        warnings.add(what + ": drawn as a box about its frame");
        float edge = (float) frameSize;
        return List.of(new LinkShape(Primitives.CUBE, Matrix4f.scaling(edge, edge, edge), FALLBACK_RGB));
    }

    private List<LinkShape> shapes(List<UrdfShape> declared, List<String> problems) {
        List<LinkShape> shapes = new ArrayList<>();
        for (UrdfShape shape : declared) {
            if (shape.colour() != null && shape.colour().alpha() == 0) {
                continue; // fully transparent: meant not to be seen (some descriptions hide helper shapes so)
            }
            LinkShape drawn = shape(shape, problems);
            if (drawn != null) {
                shapes.add(drawn);
            }
        }
        return shapes;
    }

    private LinkShape shape(UrdfShape shape, List<String> problems) {
        int rgb = rgb(shape.colour());
        UrdfGeometry geometry = shape.geometry();
        Matrix4f origin = shape.origin();
        if (geometry instanceof UrdfGeometry.Box box) {
            return new LinkShape(Primitives.CUBE, origin.multiply(scaling(box.x(), box.y(), box.z())), rgb);
        }
        if (geometry instanceof UrdfGeometry.Cylinder cylinder) {
            return new LinkShape(Primitives.CYLINDER, origin.multiply(scaling(cylinder.radius(), cylinder.radius(),
                    cylinder.length())), rgb);
        }
        if (geometry instanceof UrdfGeometry.Sphere sphere) {
            return new LinkShape(Primitives.SPHERE, origin.multiply(scaling(sphere.radius(), sphere.radius(),
                    sphere.radius())), rgb);
        }
        if (geometry instanceof UrdfGeometry.MeshFile file) {
            Mesh mesh = mesh(file.filename(), problems);
            if (mesh == null) {
                return null;
            }
            Bounds bounds = mesh.bounds();
            double extent = Math.max(Math.max(Math.abs(bounds.min().getX()), Math.abs(bounds.max().getX())) * Math.abs(
                    file.scaleX()), Math.max(Math.max(Math.abs(bounds.min().getY()), Math.abs(bounds.max().getY()))
                    * Math.abs(file.scaleY()), Math.max(Math.abs(bounds.min().getZ()), Math.abs(bounds.max().getZ()))
                    * Math.abs(file.scaleZ())));
            if (!(extent <= JointSystem.MAX_REACH)) {
                problems.add(file.filename() + ": coordinates reach " + extent + ", beyond the largest length iksolver "
                        + "takes (" + JointSystem.MAX_REACH + ")");
                return null;
            }
            Matrix4f placement = origin.multiply(scaling(file.scaleX(), file.scaleY(), file.scaleZ()));
            return new LinkShape(mesh, placement, mesh.hasColours() ? LinkShape.OWN_COLOURS : rgb);
        }
        problems.add(geometry instanceof UrdfGeometry.Unsupported unsupported ? unsupported.description()
                : "a geometry the viewer does not draw (" + geometry + ")");
        return null;
    }

    private static Matrix4f scaling(double x, double y, double z) {
        return Matrix4f.scaling((float) x, (float) y, (float) z);
    }

    private static int rgb(UrdfColour colour) {
        if (colour == null) {
            return DEFAULT_RGB;
        }
        return Math.round(colour.red() * 255) << 16 | Math.round(colour.green() * 255) << 8
                | Math.round(colour.blue() * 255);
    }

    /** The mesh a filename names, loaded once; null, with the problem added, where it cannot be. */
    private Mesh mesh(String filename, List<String> problems) {
        MeshLocator.Located located;
        try {
            located = locator.locate(filename);
        } catch (MeshLocator.NotFound e) {
            problems.add(e.getMessage());
            return null;
        }
        Path file = located.file().toAbsolutePath().normalize();
        if (!Mesh.canRead(file)) {
            problems.add(filename + ": a format the viewer does not read (it reads " + Mesh.readableEndings() + ")");
            return null;
        }
        Mesh mesh = meshes.get(file);
        if (mesh != null) {
            return mesh;
        }
        String failure = failures.get(file);
        if (failure == null) {
            try {
                mesh = Mesh.read(file, located.folder());
                meshes.put(file, mesh);
                if (!mesh.warnings().isEmpty()) {
                    warnings.add(filename + ": read with " + mesh.warnings().size() + " warnings, the first: "
                            + mesh.warnings().get(0));
                }
                return mesh;
            } catch (IOException | RuntimeException e) {
                failure = filename + ": " + ViewerCommand.describe(e instanceof IOException io ? io
                        : new IOException(e));
                failures.put(file, failure);
            }
        }
        problems.add(failure);
        return null;
    }

    /** Whether {@code shape} stands in for a link's geometry that could not be read: a box about its frame. */
    static boolean isStandIn(LinkShape shape) {
        return shape.mesh() == Primitives.CUBE && shape.rgb() == FALLBACK_RGB;
    }

    /** @return the shapes of a link; empty for a link that draws nothing */
    List<LinkShape> of(String link) {
        return byLink.getOrDefault(link, List.of());
    }

    /** @return the links, in the order loaded */
    List<String> links() {
        return List.copyOf(byLink.keySet());
    }

    /** @return what could not be drawn as declared, one line each, in the order found */
    List<String> warnings() {
        return List.copyOf(warnings);
    }

    /** @return the number of distinct mesh files loaded */
    int meshFileCount() {
        return meshes.size();
    }

    /** @return the triangles drawn for the whole robot (a mesh counted once per use) */
    long triangleCount() {
        long count = 0;
        for (List<LinkShape> shapes : byLink.values()) {
            for (LinkShape shape : shapes) {
                count += shape.mesh().triangleCount();
            }
        }
        return count;
    }
}
