package io.github.iksolver.viewer.collada;

/** A COLLADA file that cannot be read: the element at fault (a path of names and ids), its line and the problem. */
public final class ColladaException extends Exception {
    private static final long serialVersionUID = 1L;

    /** The element at fault, as a path from the root; "" where the XML itself is malformed. */
    private final String element;
    /** The 1-based line at fault. */
    private final int line;

    ColladaException(String element, int line, String problem) {
        super((element.isEmpty() ? "" : element + ": ") + problem);
        this.element = element;
        this.line = line;
    }

    /** @return the element at fault, such as {@code library_geometries/geometry[arm]/mesh/triangles}; "" for XML */
    public String element() {
        return element;
    }

    /** @return the 1-based line at fault */
    public int line() {
        return line;
    }
}
