package io.github.iksolver.viewer;

import java.nio.file.Path;
import java.util.List;
import java.util.Locale;

/** The mesh formats the viewer reads, found by a file's name ending. */
final class MeshFormats {
    /** Every format; a new one is a new class added here. */
    private static final List<MeshFormat> FORMATS = List.of(new ObjFormat(), new StlFormat(), new ColladaFormat());

    private MeshFormats() {
    }

    /** @return the format of a file by its name's ending (any case), or null where no format reads it */
    static MeshFormat forFile(Path file) {
        Path name = file.getFileName();
        String text = name == null ? "" : name.toString().toLowerCase(Locale.ROOT);
        int dot = text.lastIndexOf('.');
        String extension = dot < 0 ? "" : text.substring(dot + 1);
        for (MeshFormat format : FORMATS) {
            if (format.extensions().contains(extension)) {
                return format;
            }
        }
        return null;
    }

    /** @return every ending read, for a message: "obj, stl, dae" */
    static String endings() {
        StringBuilder all = new StringBuilder();
        for (MeshFormat format : FORMATS) {
            for (String extension : format.extensions()) {
                all.append(all.length() == 0 ? "" : ", ").append(extension);
            }
        }
        return all.toString();
    }
}
