package io.github.iksolver;

import io.github.iksolver.testing.ChildJvm;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.File;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The library as a modular application meets it: a client module that {@code requires
 * io.github.iksolver} compiles against the API packages and runs from the module path, and one
 * that reaches into the engine does not compile, since the engine is not exported.
 */
class ModuleClientTest {
    @TempDir
    Path folder;

    private static final String MODULE = "module client { requires io.github.iksolver; }\n";
    private static final String SOLVES = """
            package client;

            import io.github.iksolver.ik.Bone;
            import io.github.iksolver.ik.JointSystem;
            import io.github.iksolver.math.Point3Df;
            import io.github.iksolver.math.Vector3f;

            public class Main {
                public static void main(String[] args) {
                    Bone root = new Bone(new Point3Df(0, 0, 0), 2, 0, new Vector3f(0, 1, 0));
                    new Bone(new Bone(root, 3, 0, new Vector3f(0, 1, 0)), 2, 0, new Vector3f(0, 1, 0));
                    JointSystem arm = new JointSystem(root);
                    arm.setDesiredEndEffectorPos(new Point3Df(3, 0, -4));
                    System.out.println(arm.solve().converged() + " " + arm.getError());
                }
            }
            """;
    private static final String REACHES_IN = """
            package client;

            public class Main {
                public static void main(String[] args) {
                    System.out.println(new io.github.iksolver.engine.kinematics.KinematicTree().size());
                }
            }
            """;

    /** Compiles the client module into folder {@code name} with this JDK's javac, in a process of its own. */
    private ChildJvm.Result compile(String name, String mainSource) throws IOException, InterruptedException {
        Path source = folder.resolve(name + "-src");
        Files.createDirectories(source.resolve("client"));
        Files.writeString(source.resolve("module-info.java"), MODULE);
        Files.writeString(source.resolve("client/Main.java"), mainSource);
        String javac = Path.of(System.getProperty("java.home"), "bin", "javac").toString();
        return ChildJvm.run(List.of(javac, "-d", folder.resolve(name).toString(), "-p",
                ChildJvm.libraryClasses().toString(), source.resolve("module-info.java").toString(),
                source.resolve("client/Main.java").toString()));
    }

    @Test
    void aClientModuleUsesTheApiFromTheModulePath() throws Exception {
        ChildJvm.Result compiled = compile("solves", SOLVES);
        assertEquals(0, compiled.status(), compiled.output());
        String modulePath = ChildJvm.libraryClasses() + File.pathSeparator + folder.resolve("solves");
        ChildJvm.Result run = ChildJvm.run(List.of(ChildJvm.java(), "-p", modulePath, "-m", "client/client.Main"));
        assertEquals(0, run.status(), run.output());
        assertTrue(run.output().startsWith("true "), "the manual's arm reaches (3, 0, -4): " + run.output());
    }

    @Test
    void theEngineIsNotExported() throws Exception {
        ChildJvm.Result compiled = compile("reaches-in", REACHES_IN);
        assertNotEquals(0, compiled.status());
        assertTrue(compiled.output().contains("package io.github.iksolver.engine.kinematics is not visible"),
                compiled.output());
    }
}
