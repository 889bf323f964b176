package io.github.iksolver.viewer;

import java.io.IOException;

/**
 * A COLLADA file that cannot be read: it names the file, the element at fault (a path of element
 * names, with ids) and its line.
 */
public final class ColladaFormatException extends IOException {
    private static final long serialVersionUID = 1L;

    /** The file's name, as given. */
    private final String fileName;
    /** The element at fault; "" where the XML itself is malformed. */
    private final String element;
    /** The 1-based line at fault; 0 where none applies. */
    private final int lineNumber;

    ColladaFormatException(String fileName, String element, int lineNumber, String problem) {
        super(fileName + (lineNumber > 0 ? ":" + lineNumber : "") + ": " + problem);
        this.fileName = fileName;
        this.element = element;
        this.lineNumber = lineNumber;
    }

    /** @return the name of the file */
    public String getFileName() {
        return fileName;
    }

    /**
     * @return the element at fault, such as {@code library_geometries/geometry[arm]/mesh/triangles}; "" where the
     *     XML itself is malformed or the file could not be read
     */
    public String getElement() {
        return element;
    }

    /** @return the 1-based line at fault; 0 where none applies */
    public int getLineNumber() {
        return lineNumber;
    }
}
