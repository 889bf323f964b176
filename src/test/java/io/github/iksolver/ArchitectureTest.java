package io.github.iksolver;

import org.junit.jupiter.api.Test;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The library packages stay free of the viewer, of AWT and Swing, and of printing. */
class ArchitectureTest {
    private static final Path SOURCES = Path.of("src/main/java/io/github/iksolver");
    private static final Pattern FORBIDDEN_IMPORT =
            Pattern.compile("^\\s*import\\s+(static\\s+)?(java\\.awt|javax\\.swing|io\\.github\\.iksolver\\.viewer)\\b.*",
                    Pattern.MULTILINE);
    private static final Pattern FORBIDDEN_USE =
            Pattern.compile("java\\.awt\\.|javax\\.swing\\.|iksolver\\.viewer\\.|System\\.(out|err)|printStackTrace");

    private static List<Path> librarySources() throws IOException {
        List<Path> files = new ArrayList<>();
        for (String library : new String[] {"math", "ik"}) {
            try (Stream<Path> walk = Files.walk(SOURCES.resolve(library))) {
                walk.filter(p -> p.toString().endsWith(".java")).forEach(files::add);
            }
        }
        return files;
    }

    @Test
    void libraryPackagesImportNeitherTheViewerNorAwtNorSwingAndNeverPrint() throws IOException {
        List<Path> files = librarySources();
        assertTrue(files.size() >= 10, "found the library sources: " + files.size());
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
    void theCheckRecognisesAnOffence() {
        assertTrue(FORBIDDEN_IMPORT.matcher("package a;\nimport java.awt.Color;\n").find());
        assertTrue(FORBIDDEN_IMPORT.matcher("import io.github.iksolver.viewer.Mesh;").find());
        assertTrue(FORBIDDEN_USE.matcher("System.out.println(x);").find());
    }
}
