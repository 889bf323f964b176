package io.github.iksolver.viewer;

import java.io.IOException;

/** A Wavefront OBJ file that cannot be read: it names the file, the line number and the line. */
public final class ObjFormatException extends IOException {
    private static final long serialVersionUID = 1L;

    /** The file's name, as given. */
    private final String fileName;
    /** The 1-based number of the line at fault. */
    private final int lineNumber;
    /** The line at fault, trimmed. */
    private final String line;

    ObjFormatException(String fileName, int lineNumber, String line, String problem) {
        super(fileName + ":" + lineNumber + ": " + problem + ": '" + line + "'");
        this.fileName = fileName;
        this.lineNumber = lineNumber;
        this.line = line;
    }

    /** @return the name of the file */
    public String getFileName() {
        return fileName;
    }

    /** @return the 1-based number of the line (the first physical line of a continued one) */
    public int getLineNumber() {
        return lineNumber;
    }

    /** @return the text of the offending line, continuations joined */
    public String getLine() {
        return line;
    }
}
