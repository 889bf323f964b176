package io.github.iksolver.engine.urdf;

import java.io.IOException;

/**
 * A URDF file the reader cannot use, as the reader reports it; the API turns it into the public
 * {@code UrdfException} with the same message, cause and stack, so that reading depends on no API type.
 */
public final class UrdfReadException extends IOException {
    private static final long serialVersionUID = 1L;

    UrdfReadException(String message) {
        super(message);
    }

    UrdfReadException(String message, Throwable cause) {
        super(message, cause);
    }
}
