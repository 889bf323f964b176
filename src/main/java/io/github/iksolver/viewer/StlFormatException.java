package io.github.iksolver.viewer;

import java.io.IOException;

/**
 * An STL file that cannot be read: it names the file, the byte offset where reading failed and (for ASCII STL) the
 * line.
 */
public final class StlFormatException extends IOException {
    private static final long serialVersionUID = 1L;

    /** The file's name, as given. */
    private final String fileName;
    /** The byte offset at fault. */
    private final long offset;

    StlFormatException(String fileName, long offset, int line, String problem) {
        super(fileName + (line > 0 ? ":" + line : "") + " (byte " + offset + "): " + problem);
        this.fileName = fileName;
        this.offset = offset;
    }

    /** @return the name of the file */
    public String getFileName() {
        return fileName;
    }

    /** @return the 0-based byte offset at which reading failed */
    public long getOffset() {
        return offset;
    }
}
