package io.github.iksolver.viewer;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

/**
 * A mesh file format: how to read a file of it into a {@link Mesh}. A new format is a new class
 * of this interface, listed in {@link MeshFormats}.
 */
interface MeshFormat {
    /** @return the file name endings of the format, lower case, without the dot */
    List<String> extensions();

    /**
     * Reads a file. Files it names in turn (an OBJ's material libraries) are read only from
     * inside {@code folder}.
     *
     * @throws IOException if the file is malformed (naming where), not a regular file, too large or unreadable
     */
    Mesh read(Path file, Path folder) throws IOException;
}
