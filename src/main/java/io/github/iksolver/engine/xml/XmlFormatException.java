package io.github.iksolver.engine.xml;

/** Malformed XML, or XML this reader refuses (a DTD, an unknown entity): the message says where. */
public final class XmlFormatException extends Exception {
    private static final long serialVersionUID = 1L;

    /** The 1-based line at fault. */
    private final int line;

    XmlFormatException(int line, String message) {
        super(message);
        this.line = line;
    }

    /** @return the 1-based line at fault */
    public int line() {
        return line;
    }
}
