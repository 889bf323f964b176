package io.github.iksolver.testing;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.jar.Attributes;
import java.util.jar.JarEntry;
import java.util.jar.JarOutputStream;
import java.util.jar.Manifest;
import java.util.stream.Stream;

/**
 * A fresh JVM for the tests that must start one (the jar's entry points, a cold first solve),
 * with the classes of this run: on the class path, or the library alone on the module path.
 * Whether the tests themselves run on the class path or inside the module, the child sees the
 * same classes.
 */
public final class ChildJvm {
    /**
     * The most a child may take: far beyond what any needs, so that a hung child fails the test rather than hanging it.
     */
    private static final long DEADLINE_SECONDS = 120;

    private ChildJvm() {
    }

    /** What a child said (standard output and error, in order) and its exit status. */
    public record Result(int status, String output) {
    }

    /** @return this JVM's {@code java} executable */
    public static String java() {
        return Path.of(System.getProperty("java.home"), "bin", "java").toString();
    }

    /** @return every class and test class of this run, and their dependencies, as one class path */
    public static String classPath() {
        List<String> entries = new ArrayList<>();
        for (String property : new String[] {"jdk.module.path", "java.class.path"}) {
            String value = System.getProperty(property);
            if (value != null && !value.isEmpty()) {
                entries.add(value);
            }
        }
        return String.join(File.pathSeparator, entries);
    }

    /** @return the folder of the library's compiled classes, an exploded module: {@code target/classes} */
    public static Path libraryClasses() {
        return Path.of("target", "classes").toAbsolutePath();
    }

    /**
     * A jar of the library's compiled classes and resources, as {@code mvn package} makes it: the
     * module descriptor at its root and the command line as its main class.
     */
    public static Path libraryJar(Path folder) throws IOException {
        Path jar = folder.resolve("iksolver.jar");
        Manifest manifest = new Manifest();
        manifest.getMainAttributes().put(Attributes.Name.MANIFEST_VERSION, "1.0");
        manifest.getMainAttributes().put(Attributes.Name.MAIN_CLASS, "io.github.iksolver.cli.Launcher");
        Path classes = libraryClasses();
        try (JarOutputStream out = new JarOutputStream(Files.newOutputStream(jar), manifest);
             Stream<Path> files = Files.walk(classes)) {
            for (Path file : (Iterable<Path>) files.filter(Files::isRegularFile).sorted()::iterator) {
                out.putNextEntry(new JarEntry(classes.relativize(file).toString().replace(File.separatorChar, '/')));
                Files.copy(file, out);
                out.closeEntry();
            }
        }
        return jar;
    }

    /** A command that runs {@code mainClass} with {@code arguments} on this run's class path, after {@code options}. */
    public static List<String> onClassPath(List<String> options, String mainClass, String... arguments) {
        List<String> command = new ArrayList<>(List.of(java()));
        command.addAll(options);
        command.addAll(List.of("-cp", classPath(), mainClass));
        command.addAll(List.of(arguments));
        return command;
    }

    /** A command that runs {@code mainClass} of the library's module, from the module path alone. */
    public static List<String> onModulePath(String mainClass, String... arguments) {
        List<String> command = new ArrayList<>(List.of(java(), "-p", libraryClasses().toString(), "-m",
                "io.github.iksolver/" + mainClass));
        command.addAll(List.of(arguments));
        return command;
    }

    /** Runs {@code command} in {@code folder} and waits for it to end (at most the deadline). */
    public static Result run(Path folder, List<String> command) throws IOException, InterruptedException {
        Path output = Files.createTempFile("iksolver-child", ".txt");
        try {
            Process process = new ProcessBuilder(command).directory(folder.toFile()).redirectErrorStream(true)
                    .redirectOutput(output.toFile()).start();
            if (!process.waitFor(DEADLINE_SECONDS, TimeUnit.SECONDS)) {
                process.destroyForcibly();
                throw new AssertionError("the child JVM did not end within " + DEADLINE_SECONDS + " s: " + command);
            }
            return new Result(process.exitValue(), Files.readString(output, StandardCharsets.UTF_8));
        } finally {
            Files.deleteIfExists(output);
        }
    }

    /** {@link #run(Path, List)} in the working folder. */
    public static Result run(List<String> command) throws IOException, InterruptedException {
        return run(Path.of("").toAbsolutePath(), command);
    }
}
