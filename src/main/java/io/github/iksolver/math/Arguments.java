package io.github.iksolver.math;

/** Argument checks shared by the value types, so that every refusal reads the same way. */
final class Arguments {
    private Arguments() {
    }

    static float finite(String name, float value) {
        if (!Float.isFinite(value)) {
            throw new IllegalArgumentException(name + " must be finite, was " + value);
        }
        return value;
    }

    static double finite(String name, double value) {
        if (!Double.isFinite(value)) {
            throw new IllegalArgumentException(name + " must be finite, was " + value);
        }
        return value;
    }

    static <T> T notNull(String name, T value) {
        if (value == null) {
            throw new IllegalArgumentException(name + " must not be null");
        }
        return value;
    }

    /** Narrows a computed double to float, refusing results that leave the float range. */
    static float toFloat(String what, double value) {
        float narrowed = (float) value;
        if (!Float.isFinite(narrowed)) {
            throw new ArithmeticException(what + " is not representable as a finite float: " + value);
        }
        return narrowed;
    }
}
