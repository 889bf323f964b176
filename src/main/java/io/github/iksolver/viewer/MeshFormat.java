package io.github.iksolver.viewer;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;

/**
 * A mesh file format: how to read a file of it into a {@link Mesh}. A new format is a new class
 * of this interface, listed in {@link #ALL}; a file's format is found by its name's ending.
 */
interface MeshFormat {
    /** Every format the viewer reads. */
    List<MeshFormat> ALL = List.of(new ObjFormat(), new StlFormat(), new ColladaFormat());

    /** @return the file name endings of the format, lower case, without the dot */
    List<String> extensions();

    /**
     * Reads a file. Files it names in turn (an OBJ's material libraries) are read only from
     * inside {@code folder}.
     *
     * @throws IOException if the file is malformed (naming where), not a regular file, too large or unreadable
     */
    Mesh read(Path file, Path folder) throws IOException;

    /** @return the format of a file by its name's ending (any case), or null where no format reads it */
    static MeshFormat forFile(Path file) {
        Path name = file.getFileName();
        String text = name == null ? "" : name.toString().toLowerCase(Locale.ROOT);
        int dot = text.lastIndexOf('.');
        String extension = dot < 0 ? "" : text.substring(dot + 1);
        for (MeshFormat format : ALL) {
            if (format.extensions().contains(extension)) {
                return format;
            }
        }
        return null;
    }

    /** @return every ending read, for a message: "obj, stl, dae" */
    static String endings() {
        StringBuilder all = new StringBuilder();
        for (MeshFormat format : ALL) {
            for (String extension : format.extensions()) {
                all.append(all.length() == 0 ? "" : ", ").append(extension);
            }
        }
        return all.toString();
    }
}
