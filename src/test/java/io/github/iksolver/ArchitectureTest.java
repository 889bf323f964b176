package io.github.iksolver;

import org.junit.jupiter.api.Test;

import java.io.IOException;
import java.lang.module.ModuleDescriptor;
import java.lang.module.ModuleFinder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The shape of the house: the library packages stay free of the viewer, of AWT and Swing, and of
 * printing; dependencies between packages run one way, down {@link #LAYERS}; every package says
 * its job in a {@code package-info} and holds at most {@link #MOST_TYPES} types; the module
 * exports the API packages and nothing else.
 */
class ArchitectureTest {
    private static final Path SOURCES = Path.of("src/main/java/io/github/iksolver");
    private static final String ROOT = "io.github.iksolver.";
    /**
     * Every package, lowest first: a package may use the ones before it, never one after it. The
     * engine lies between {@code math} and the API package {@code ik} that faces it; the viewer's
     * helpers below its API package, its applications above.
     */
    static final List<String> LAYERS = List.of("math", "engine.numbers", "engine.linalg", "engine.kinematics",
            "engine.closedform", "engine.goals",
            "engine.step", "engine.coordinatedescent", "engine.fabrik", "engine.solve", "engine.xml", "engine.urdf",
            "ik", "viewer.arrays", "viewer.files", "viewer.text", "viewer.projection", "viewer.collada", "viewer",
            "viewer.app", "cli");
    /**
     * A class whose public name keeps it in a package below its layer: the viewer's entry point
     * stays {@code viewer.Main} for its users, and hands its arguments to the application above.
     */
    private static final Map<String, String> ENTRY_POINTS = Map.of("viewer.Main", "viewer.app");
    private static final Set<String> EXPORTED = Set.of("math", "ik", "viewer");
    private static final int MOST_TYPES = 25;

    private static final Pattern FORBIDDEN_IMPORT =
            Pattern.compile(
                    "^\\s*import\\s+(static\\s+)?(java\\.awt|javax\\.swing|io\\.github\\.iksolver\\.viewer)\\b.*",
                    Pattern.MULTILINE);
    private static final Pattern FORBIDDEN_USE =
            Pattern.compile("java\\.awt\\.|javax\\.swing\\.|iksolver\\.viewer\\.|System\\.(out|err)|printStackTrace");
    /** A use of one of our packages: an import or a qualified name, outside comments and strings. */
    private static final Pattern OUR_PACKAGE = Pattern.compile(
            "io\\.github\\.iksolver\\.((?:[a-z]+\\.)*[a-z]+)\\.[A-Z]");

    private static List<Path> sources(String... packages) throws IOException {
        List<Path> files = new ArrayList<>();
        for (String name : packages) {
            try (Stream<Path> walk = Files.walk(SOURCES.resolve(name.replace('.', '/')))) {
                walk.filter(p -> p.toString().endsWith(".java")).forEach(files::add);
            }
        }
        return files;
    }

    /** The package of a source file, as a layer name: {@code engine.step}. */
    private static String packageOf(Path file) {
        String relative = SOURCES.relativize(file.getParent()).toString().replace(file.getFileSystem().getSeparator(),
                ".");
        String own = relative + "." + file.getFileName().toString().replace(".java", "");
        return ENTRY_POINTS.getOrDefault(own, relative);
    }

    /** The text without comments, string literals and character literals. */
    static String code(String text) {
        return text.replaceAll("(?s)/\\*.*?\\*/", "").replaceAll("//[^\\n]*", "")
                .replaceAll("\"(\\\\.|[^\"\\\\\\n])*\"", "\"\"").replaceAll("'(\\\\.|[^'\\\\])'", "''");
    }

    /** Every one of our packages that {@code text} uses but may not, sitting in layer {@code own}. */
    static Set<String> upwardUses(String own, String text) {
        int rank = LAYERS.indexOf(own);
        Set<String> upward = new TreeSet<>();
        Matcher use = OUR_PACKAGE.matcher(code(text));
        while (use.find()) {
            String used = use.group(1);
            if (!used.equals(own) && LAYERS.indexOf(used) > rank) {
                upward.add(used);
            }
        }
        return upward;
    }

    @Test
    void libraryPackagesImportNeitherTheViewerNorAwtNorSwingAndNeverPrint() throws IOException {
        List<Path> files = sources("math", "engine", "ik");
        assertTrue(files.size() >= 60, "found the library sources: " + files.size());
        List<String> offences = new ArrayList<>();
        for (Path file : files) {
            String text = Files.readString(file);
            if (FORBIDDEN_IMPORT.matcher(text).find() || FORBIDDEN_USE.matcher(text).find()) {
                offences.add(file.toString());
            }
        }
        assertEquals(List.of(), offences);
    }

    @Test
    void dependenciesRunOneWayDownTheLayers() throws IOException {
        List<Path> files = sources("");
        Map<String, Set<String>> offences = new TreeMap<>();
        Set<String> seen = new TreeSet<>();
        for (Path file : files) {
            if (file.getFileName().toString().equals("module-info.java")) {
                continue;
            }
            String own = packageOf(file);
            seen.add(SOURCES.relativize(file.getParent()).toString().replace('/', '.'));
            assertTrue(LAYERS.contains(own), file + " is in a package the layers do not name: " + own);
            Set<String> upward = upwardUses(own, Files.readString(file));
            if (!upward.isEmpty()) {
                offences.put(file.toString(), upward);
            }
        }
        assertEquals(Map.of(), offences, "uses of packages above");
        assertEquals(new TreeSet<>(LAYERS), seen, "every layer is a package, and every package a layer");
    }

    @Test
    void theLayerCheckRecognisesAnUpwardUse() {
        assertEquals(Set.of("engine.solve"),
                upwardUses("engine.step", "import io.github.iksolver.engine.solve.SolverSettings;\n"));
        assertEquals(Set.of("ik"), upwardUses("engine.kinematics", "x = io.github.iksolver.ik.Goal.MAX_PRIORITY;"));
        assertEquals(Set.of(), upwardUses("ik", "import io.github.iksolver.engine.step.TaskStepper;"));
        assertEquals(Set.of(), upwardUses("engine.step",
                "/** See {@link io.github.iksolver.ik.Goal}. */ \"io.github.iksolver.ik.X\""));
    }

    @Test
    void everyPackageSaysItsJobAndStaysSmall() throws IOException {
        Map<String, Long> types = new TreeMap<>();
        for (String layer : LAYERS) {
            Path folder = SOURCES.resolve(layer.replace('.', '/'));
            assertTrue(Files.isRegularFile(folder.resolve("package-info.java")), layer + " has a package-info");
            try (Stream<Path> list = Files.list(folder)) {
                types.put(layer, list.filter(p -> p.toString().endsWith(".java")
                        && !p.getFileName().toString().equals("package-info.java")).count());
            }
        }
        Map<String, Long> large = types.entrySet().stream().filter(e -> e.getValue() > MOST_TYPES)
                .collect(Collectors.toMap(Map.Entry::getKey, Map.Entry::getValue));
        assertEquals(Map.of(), large, "packages of more than " + MOST_TYPES + " types");
    }

    @Test
    void theModuleExportsTheApiPackagesAlone() {
        ModuleDescriptor module = ModuleFinder.of(Path.of("target/classes")).find("io.github.iksolver")
                .orElseThrow(() -> new AssertionError("target/classes holds the module")).descriptor();
        Set<String> exported = module.exports().stream().map(ModuleDescriptor.Exports::source)
                .collect(Collectors.toCollection(TreeSet::new));
        assertEquals(EXPORTED.stream().map(p -> ROOT + p).collect(Collectors.toCollection(TreeSet::new)), exported);
        assertTrue(module.exports().stream().noneMatch(ModuleDescriptor.Exports::isQualified), "no qualified exports");
        assertTrue(module.packages().contains(ROOT + "engine.step"), "the engine is in the module, not exported");
        assertFalse(module.isOpen(), "the module is not open");
    }

    @Test
    void theCheckRecognisesAnOffence() {
        assertTrue(FORBIDDEN_IMPORT.matcher("package a;\nimport java.awt.Color;\n").find());
        assertTrue(FORBIDDEN_IMPORT.matcher("import io.github.iksolver.viewer.Mesh;").find());
        assertTrue(FORBIDDEN_USE.matcher("System.out.println(x);").find());
    }
}
