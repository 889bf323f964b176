package io.github.iksolver.ik;

import io.github.iksolver.engine.urdf.UrdfReadException;

import java.io.IOException;

/**
 * A URDF file that is not well-formed XML, or not a robot description iksolver can use; the message names the element.
 */
public final class UrdfException extends IOException {
    private static final long serialVersionUID = 1L;

    UrdfException(String message) {
        super(message);
    }

    UrdfException(String message, Throwable cause) {
        super(message, cause);
    }

    /** The reader's report as the public exception: the same message, cause and stack. */
    static UrdfException of(UrdfReadException report) {
        UrdfException exception = new UrdfException(report.getMessage(), report.getCause());
        exception.setStackTrace(report.getStackTrace());
        return exception;
    }
}
