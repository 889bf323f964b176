package io.github.iksolver.testing;

import io.github.iksolver.math.Matrix;

import static org.junit.jupiter.api.Assertions.assertEquals;

/** Jacobians checked against central finite differences of the function they differentiate. */
public final class FiniteDifferences {
    /** A function of joint values into three values (a position, a centre of mass). */
    public interface Point {
        void at(double[] values, double[] xyz);
    }

    private FiniteDifferences() {
    }

    /**
     * Asserts that {@code jacobian} (three rows, a column a value) is {@code function}'s central
     * difference at {@code values}, step 1e-6, within {@code tolerance}.
     */
    public static void assertJacobian(Matrix jacobian, double[] values, Point function, double tolerance) {
        double h = 1e-6;
        double[] ahead = new double[3];
        double[] behind = new double[3];
        for (int j = 0; j < values.length; j++) {
            double[] plus = values.clone();
            double[] minus = values.clone();
            plus[j] += h;
            minus[j] -= h;
            function.at(plus, ahead);
            function.at(minus, behind);
            for (int r = 0; r < 3; r++) {
                assertEquals((ahead[r] - behind[r]) / (2 * h), jacobian.get(r, j), tolerance,
                        "row " + r + ", value " + j);
            }
        }
    }
}
