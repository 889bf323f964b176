package io.github.iksolver.engine.kinematics;

import io.github.iksolver.math.Vector3f;

/** The checks every public entry of this package makes before it changes anything. */
public final class Validation {
    /** The largest length or reach taken (the public {@code JointSystem.MAX_REACH}): so that positions stay floats. */
    public static final double MAX_REACH = 1e12;

    private Validation() {
    }

    public static <T> T notNull(String name, T value) {
        if (value == null) {
            throw new IllegalArgumentException(name + " must not be null");
        }
        return value;
    }

    public static double finite(String name, double value) {
        if (!Double.isFinite(value)) {
            throw new IllegalArgumentException(name + " must be finite, was " + value);
        }
        return value;
    }

    /** A bone length: finite, not negative, and at most {@link #MAX_REACH}, so that positions stay floats. */
    public static double length(String name, double value) {
        if (!(value >= 0) || value > MAX_REACH) {
            throw new IllegalArgumentException(name + " must be a length from 0 to " + MAX_REACH + ", was " + value);
        }
        return value;
    }

    /** A chain's reach after a change: at most {@link #MAX_REACH}. */
    public static void reach(String name, double value, double reach) {
        if (!(reach <= MAX_REACH)) {
            throw new IllegalArgumentException(name + " " + value + " would make the chain's reach " + reach
                    + ", beyond " + MAX_REACH);
        }
    }

    public static double positive(String name, double value) {
        if (!(value > 0) || !Double.isFinite(value)) {
            throw new IllegalArgumentException(name + " must be positive and finite, was " + value);
        }
        return value;
    }

    public static double notNegative(String name, double value) {
        if (!(value >= 0) || !Double.isFinite(value)) {
            throw new IllegalArgumentException(name + " must be finite and >= 0, was " + value);
        }
        return value;
    }

    /** @return the unit vector along {@code axis}, as three doubles */
    public static double[] unitAxis(String name, Vector3f axis) {
        notNull(name, axis);
        double length = Math.sqrt(axis.lengthSquared());
        if (length == 0) {
            throw new IllegalArgumentException(name + " must not be the zero vector, was " + axis);
        }
        return new double[] {axis.getX() / length, axis.getY() / length, axis.getZ() / length};
    }

    public static void limits(double minimum, double maximum) {
        finite("min", minimum);
        finite("max", maximum);
        if (minimum > maximum) {
            throw new IllegalArgumentException("min must not exceed max, was min = " + minimum + ", max = " + maximum);
        }
    }

    public static void values(String name, double[] values, int size) {
        notNull(name, values);
        if (values.length != size) {
            throw new IllegalArgumentException(name + " must have one entry per joint (" + size + "), had "
                    + values.length);
        }
        for (int j = 0; j < values.length; j++) {
            if (!Double.isFinite(values[j])) {
                throw new IllegalArgumentException(name + "[" + j + "] must be finite, was " + values[j]);
            }
        }
    }

    /** A goal on the centre of mass needs mass to aim at: {@code subject} ("the robot") has {@code mass}. */
    public static void hasMass(String subject, double mass) {
        if (!(mass > 0)) {
            throw new IllegalStateException(subject + " has no mass, so no centre of mass to aim: give its links "
                    + "<inertial> masses, or its bones Bone.setMass");
        }
    }

    public static int positiveCount(String name, int value) {
        if (value <= 0) {
            throw new IllegalArgumentException(name + " must be positive, was " + value);
        }
        return value;
    }

    public static java.time.Duration budget(String name, java.time.Duration budget) {
        notNull(name, budget);
        if (budget.isZero() || budget.isNegative()) {
            throw new IllegalArgumentException(name + " must be positive, was " + budget);
        }
        return budget;
    }

    /** The budget in nanoseconds, saturating instead of overflowing beyond three centuries. */
    public static long nanos(java.time.Duration budget) {
        try {
            return budget.toNanos();
        } catch (ArithmeticException beyondThreeCenturies) {
            return Long.MAX_VALUE;
        }
    }

    public static int index(String name, int index, int size) {
        if (index < 0 || index >= size) {
            throw new IndexOutOfBoundsException(name + " must be in [0, " + size + "), was " + index);
        }
        return index;
    }
}
