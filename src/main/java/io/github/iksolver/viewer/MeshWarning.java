package io.github.iksolver.viewer;

/**
 * Something a mesh file said that the loader read leniently instead of refusing: each leniency is
 * recorded on the {@link Mesh}, so that nothing is lost silently.
 *
 * @param kind what happened
 * @param file the file it happened in
 * @param line the 1-based line it happened on (0 where no line applies)
 * @param detail what was read or skipped, for a person
 */
public record MeshWarning(Kind kind, String file, int line, String detail) {
    /** What a loader read leniently. */
    public enum Kind {
        /**
         * A vertex with a coordinate that is not a finite float (NaN, an infinity, or beyond the float range): kept in
         * {@link Mesh#positionCount()}, left out of {@link Mesh#bounds()}.
         */
        NON_FINITE_VERTEX,
        /** A normal that is not finite: its corners get a computed normal instead. */
        NON_FINITE_NORMAL,
        /** A face that uses a non-finite vertex: left out. */
        FACE_WITH_NON_FINITE_VERTEX,
        /** A face of fewer than three corners (a line or a point, not a polygon): left out. */
        DEGENERATE_FACE,
        /** A material library named outside the model's folder (or the folder the caller named): not read. */
        LIBRARY_OUTSIDE_FOLDER,
        /** A material library that is not there, or not a regular file: not read. */
        LIBRARY_MISSING,
        /** A material library larger than {@link Mesh#MAX_LIBRARY_BYTES}: not read. */
        LIBRARY_TOO_LARGE,
        /** A material library that could not be read: not read. */
        LIBRARY_UNREADABLE,
        /** Bytes after the end of what a binary file declares (an STL file's triangles): not read. */
        TRAILING_DATA,
        /** A material coloured by a texture (a COLLADA effect's image): drawn in a neutral grey, said once a file. */
        TEXTURE_NOT_DRAWN,
        /**
         * Something a file declares that is not drawn: lines, a controller other than a skin, an element of another
         * file, a polygon's holes, a skew.
         */
        ELEMENT_NOT_DRAWN,
        /** More warnings than {@link Mesh#MAX_WARNINGS} were found; the rest are counted here. */
        MORE
    }

    @Override
    public String toString() {
        return file + ":" + line + ": " + kind + ": " + detail;
    }
}
