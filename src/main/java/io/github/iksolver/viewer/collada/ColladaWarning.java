package io.github.iksolver.viewer.collada;

/**
 * Something a COLLADA file said that the reader read leniently instead of refusing.
 *
 * @param kind what happened
 * @param line the 1-based line of the element concerned
 * @param detail what was read or skipped, for a person
 */
public record ColladaWarning(Kind kind, int line, String detail) {
    /** What the reader read leniently. */
    public enum Kind {
        /** A material coloured by a texture: drawn in a neutral colour. */
        TEXTURE,
        /** Something declared that is not drawn: lines, a skinned controller, another file's element, holes. */
        NOT_DRAWN,
        /** A polygon of fewer than three corners: left out. */
        DEGENERATE_FACE,
        /** A position that is not a finite float: its faces left out. */
        NON_FINITE_POSITION,
        /** A normal that is not finite (or of length zero): its corners get a computed normal. */
        NON_FINITE_NORMAL
    }

    /** Where a reader's warnings go. */
    public interface Sink {
        /** Takes one warning. */
        void warn(ColladaWarning warning);
    }
}
