package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.JointSystem;
import io.github.iksolver.ik.UrdfRobot;
import io.github.iksolver.testing.Robots;
import io.github.iksolver.testing.StlFiles;
import io.github.iksolver.testing.UrdfText;
import io.github.iksolver.viewer.Mesh;
import io.github.iksolver.viewer.MeshAccess;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Finding a robot's mesh files without ROS, loading each once, and the fallbacks where a shape cannot be drawn. */
class RobotShapesTest {
    @TempDir
    Path folder;

    private static RobotShapes load(Path urdf, List<Path> packagePath, boolean collision) throws Exception {
        UrdfRobot robot = UrdfRobot.read(urdf);
        JointSystem system = robot.newJointSystem();
        return RobotShapes.load(robot, system.getLinkNames(), packagePath, collision, 0.05);
    }

    @Test
    void theMeshedArmDrawsEveryLinkWithOneWarningPerFallback() throws Exception {
        RobotShapes shapes = load(Robots.meshedArm(), List.of(), false);
        List<String> warnings = shapes.warnings();
        assertEquals(1, warnings.size(), warnings.toString());
        assertTrue(warnings.get(0).startsWith("link 'hand_link'") && warnings.get(0).contains("no such file")
                && warnings.get(0).endsWith("drawn as a box about its frame"), warnings.get(0));
        assertSame(Primitives.CUBE, shapes.of("hand_link").get(0).mesh());
        assertEquals(RobotShapes.FALLBACK_RGB, shapes.of("hand_link").get(0).rgb());
        assertEquals(0.05f, shapes.of("hand_link").get(0).placement().get(0, 0), 1e-7, "the frame-sized box");
        // wrist: its COLLADA visual, 24 quads and two 24-gons (24 * 2 + 2 * 22 triangles), in its material's colour.
        assertEquals(92, shapes.of("wrist_link").get(0).mesh().triangleCount());
        assertEquals(LinkShape.OWN_COLOURS, shapes.of("wrist_link").get(0).rgb(), "the COLLADA material's colour");
        assertEquals(0.08f, shapes.of("wrist_link").get(0).mesh().bounds().max().getZ(), 1e-7, "centimetres read");
        assertEquals(LinkShape.OWN_COLOURS, shapes.of("shoulder_link").get(0).rgb(), "the OBJ's material colour");
        assertEquals(0xF2801A, shapes.of("upper_arm_link").get(0).rgb(), "the URDF's rgba 0.95 0.5 0.1, rounded");
        assertEquals(0.001f, shapes.of("forearm_link").get(0).placement().get(2, 2), 1e-9, "scale applied");
        assertTrue(shapes.of("tool0").isEmpty(), "no visual, nothing drawn, no warning");
        assertEquals(4, shapes.meshFileCount(), "shoulder.obj, upper_arm.stl, forearm_mm.stl, wrist.dae");
    }

    @Test
    void aVisualThatCannotBeReadGivesWayToTheCollisionGeometryAndTheRestIsDrawn() throws Exception {
        Path source = Robots.meshedArm().getParent().getParent();
        Path copy = folder.resolve("meshed_arm");
        try (var files = Files.walk(source)) {
            for (Path file : (Iterable<Path>) files::iterator) {
                Path target = copy.resolve(source.relativize(file).toString());
                if (Files.isDirectory(file)) {
                    Files.createDirectories(target);
                } else {
                    Files.copy(file, target);
                }
            }
        }
        Path wrist = copy.resolve("meshes/visual/wrist.dae");
        String text = Files.readString(wrist);
        Files.writeString(wrist, text.replace("<p>0 0 1 1", "<p>0 0 999 1"));
        RobotShapes shapes = load(copy.resolve("urdf/meshed_arm.urdf"), List.of(), false);
        List<String> warnings = shapes.warnings();
        assertEquals(2, warnings.size(), warnings.toString());
        assertTrue(warnings.get(0).startsWith("link 'wrist_link'") && warnings.get(0).contains("wrist.dae")
                && warnings.get(0).contains("mesh/polylist") && warnings.get(0).contains("index 999")
                && warnings.get(0).endsWith("drawn with its collision geometry"), warnings.get(0));
        // wrist: its collision STL (cylinder of 24 segments: 96 triangles); the other links as before.
        assertEquals(96, shapes.of("wrist_link").get(0).mesh().triangleCount());
        assertEquals(LinkShape.OWN_COLOURS, shapes.of("shoulder_link").get(0).rgb());
        assertEquals(0xF2801A, shapes.of("upper_arm_link").get(0).rgb());
    }

    @Test
    void collisionGeometryForEveryLink() throws Exception {
        RobotShapes shapes = load(Robots.meshedArm(), List.of(), true);
        assertEquals(96, shapes.of("shoulder_link").get(0).mesh().triangleCount(), "the collision STL, not the OBJ");
        assertTrue(shapes.of("base_link").isEmpty(), "no collision geometry: nothing to show");
        assertEquals(List.of(), shapes.warnings(), "every collision mesh read");
    }

    private Path meshedCopy(String urdfBody) throws Exception {
        Path robot = folder.resolve("workspace/src/my_robot");
        Files.createDirectories(robot.resolve("urdf"));
        Files.createDirectories(robot.resolve("meshes"));
        Files.write(robot.resolve("meshes/part.stl"), StlFiles.binary("part", 2, new float[] {0, 0, 0, 1, 0, 0, 0, 1,
                0}));
        Files.writeString(folder.resolve("outside.stl"), "solid x\nendsolid x\n");
        return UrdfText.write(robot.resolve("urdf"), "my_robot.urdf", urdfBody);
    }

    private static String linksWithMeshes(String... filenames) {
        StringBuilder body = new StringBuilder();
        for (int i = 0; i < filenames.length; i++) {
            body.append("<link name=\"l").append(i).append("\"><visual><geometry><mesh filename=\"").append(
                    filenames[i])
                    .append("\"/></geometry></visual></link>\n");
            if (i > 0) {
                body.append(UrdfText.joint("j" + i, "revolute", "l" + (i - 1), "l" + i, UrdfText.limit(-1, 1)));
            }
        }
        return body.toString();
    }

    @Test
    void oneMeshFileIsLoadedOnceHoweverManyLinksUseIt() throws Exception {
        Path urdf = meshedCopy(linksWithMeshes("package://my_robot/meshes/part.stl", "../meshes/part.stl",
                "package://my_robot/meshes/./part.stl"));
        RobotShapes shapes = load(urdf, List.of(), false);
        assertTrue(shapes.warnings().isEmpty(), shapes.warnings().toString());
        assertEquals(1, shapes.meshFileCount());
        assertSame(shapes.of("l0").get(0).mesh(), shapes.of("l1").get(0).mesh());
        assertSame(shapes.of("l0").get(0).mesh(), shapes.of("l2").get(0).mesh());
    }

    @Test
    void packageUrisAreFoundUpwardOrOnThePackagePathAndNothingOutsideIsRead() throws Exception {
        Path urdf = meshedCopy(linksWithMeshes("package://other_robot/meshes/part.stl",
                "../../../outside.stl", "package://my_robot/../../../outside.stl", "file://"
                        + folder.resolve("outside.stl"),
                "/no/such/absolute.stl", "package://my_robot/meshes/part.dae"));
        RobotShapes shapes = load(urdf, List.of(), false);
        List<String> warnings = shapes.warnings();
        assertEquals(5, warnings.size(), warnings.toString());
        assertTrue(warnings.get(0).contains("no folder 'other_robot'") && warnings.get(0).contains("--package-path"),
                warnings.get(0));
        assertTrue(warnings.get(1).contains("leads outside the robot's folder"), warnings.get(1));
        assertTrue(warnings.get(2).contains("leads outside package folder"), warnings.get(2));
        assertEquals(0, shapes.of("l3").get(0).mesh().triangleCount(), "a file:// URI is read: an empty solid");
        assertTrue(warnings.get(3).contains("no such file"), warnings.get(3));
        assertTrue(warnings.get(4).contains("no such file"), "a COLLADA file is read where it is: " + warnings.get(4));

        // The other robot's package, found through the package path.
        Path other = folder.resolve("elsewhere/other_robot/meshes");
        Files.createDirectories(other);
        Files.write(other.resolve("part.stl"), StlFiles.binary("other", 5, new float[] {0, 0, 0, 1, 0, 0, 0, 1, 0}));
        RobotShapes found = load(urdf, List.of(folder.resolve("elsewhere")), false);
        assertEquals(5, found.of("l0").get(0).mesh().triangleCount());
        RobotShapes named = load(urdf, List.of(folder.resolve("elsewhere/other_robot")), false);
        assertEquals(5, named.of("l0").get(0).mesh().triangleCount(), "the package folder itself on the path");
    }

    @Test
    void aFullyTransparentShapeIsNotDrawn() throws Exception {
        String body = "<link name=\"a\"><visual><geometry><box size=\"1 1 1\"/></geometry>"
                + "<material name=\"hidden\"><color rgba=\"0 0 0 0\"/></material></visual>"
                + "<visual><geometry><sphere radius=\"1\"/></geometry><material name=\"glass\"><color rgba=\"0 0 1 "
                        + "0.3\"/>"
                + "</material></visual></link><link name=\"b\"/>" + UrdfText.joint("j", "revolute", "a", "b",
                UrdfText.limit(-1, 1));
        RobotShapes shapes = load(UrdfText.write(folder, "hidden.urdf", body), List.of(), false);
        assertEquals(1, shapes.of("a").size(), "the transparent box left out, the translucent sphere drawn opaque");
        assertSame(Primitives.SPHERE, shapes.of("a").get(0).mesh());
        assertEquals(0x0000FF, shapes.of("a").get(0).rgb());
        assertTrue(shapes.warnings().isEmpty());
    }

    @Test
    void aMeshOfAbsurdCoordinatesIsAWarningNotACrash() throws Exception {
        Path robot = folder.resolve("absurd");
        Files.createDirectories(robot);
        Files.write(robot.resolve("far.stl"), StlFiles.binary("far", 1, new float[] {0, 0, 0, 3e38f, 0, 0, 0, 1, 0}));
        Path urdf = UrdfText.write(robot, "far.urdf", linksWithMeshes("far.stl", "far.stl"));
        RobotShapes shapes = load(urdf, List.of(), false);
        assertEquals(2, shapes.warnings().size(), shapes.warnings().toString());
        assertTrue(shapes.warnings().get(0).contains("beyond the largest length"), shapes.warnings().get(0));
        RobotScene scene = RobotScene.load(urdf, null, List.of(), List.of(), false);
        scene.render();
    }

    @Test
    void primitivesFaceOutward() {
        for (Mesh mesh : new Mesh[] {Primitives.CUBE, Primitives.CYLINDER, Primitives.SPHERE}) {
            MeshAccess.assertTurnedOutwards(mesh, 0, 0, 0);
        }
        // The documented shapes: a unit cube, a cylinder of radius 1 and length 1 about z, a sphere of radius 1.
        assertBounds(Primitives.CUBE, 0.5, 0.5, 0.5);
        assertBounds(Primitives.CYLINDER, 1, 1, 0.5);
        assertBounds(Primitives.SPHERE, 1, 1, 1);
        assertEquals(1f, Primitives.CUBE.bounds().width(), 1e-6, "edge 1");
        assertEquals(1f, Primitives.SPHERE.bounds().max().getZ(), 1e-6, "radius 1");
        assertEquals(0.5f, Primitives.CYLINDER.bounds().max().getZ(), 1e-6, "length 1");
    }

    @Test
    void anUnreadableUrdfIsAnErrorNotAWarning() {
        assertThrows(java.nio.file.NoSuchFileException.class, () -> load(folder.resolve("none.urdf"), List.of(),
                false));
    }

    /** The mesh's box is {@code [-x, x] × [-y, y] × [-z, z]}, to float rounding. */
    private static void assertBounds(Mesh mesh, double x, double y, double z) {
        double[] half = {x, y, z};
        double[] min = {mesh.bounds().min().getX(), mesh.bounds().min().getY(), mesh.bounds().min().getZ()};
        double[] max = {mesh.bounds().max().getX(), mesh.bounds().max().getY(), mesh.bounds().max().getZ()};
        for (int axis = 0; axis < 3; axis++) {
            assertEquals(-half[axis], min[axis], 1e-6, mesh + " min along axis " + axis);
            assertEquals(half[axis], max[axis], 1e-6, mesh + " max along axis " + axis);
        }
    }
}
