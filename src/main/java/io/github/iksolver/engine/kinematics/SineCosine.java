package io.github.iksolver.engine.kinematics;

/**
 * Sine and cosine of one angle at once, to within an ulp or two of {@link Math#sin} and
 * {@link Math#cos}, several times faster: forward kinematics needs both for every joint of every
 * step, and there they were most of a step's cost.
 *
 * <p>The angle is reduced to {@code r} in {@code [-π/4, π/4]} by a multiple {@code k} of
 * {@code π/2} (Cody and Waite's two-part constant, exact for {@code |k| < 2²⁰}), and the Taylor
 * series of sine and cosine, whose first omitted terms there are below {@code 5·10⁻¹⁷}, are
 * evaluated by Horner's rule. Angles beyond {@value #REDUCTION_LIMIT} radians fall back to
 * {@code Math}.
 */
public final class SineCosine {
    static final double REDUCTION_LIMIT = 1 << 19;
    private static final double TWO_OVER_PI = 2 / Math.PI;
    /** The first 33 bits of π/2, so that {@code k · PI_OVER_TWO_HIGH} is exact. */
    private static final double PI_OVER_TWO_HIGH = Double.longBitsToDouble(0x3FF921FB54400000L);
    /** The rest of π/2. */
    private static final double PI_OVER_TWO_LOW = Double.longBitsToDouble(0x3DD0B4611A626331L);

    private double sine;
    private double cosine;

    double sine() {
        return sine;
    }

    double cosine() {
        return cosine;
    }

    /** Computes the sine and cosine of {@code angle}, read with {@link #sine()} and {@link #cosine()}. */
    void compute(double angle) {
        if (!(Math.abs(angle) < REDUCTION_LIMIT)) {
            sine = Math.sin(angle);
            cosine = Math.cos(angle);
            return;
        }
        double k = Math.rint(angle * TWO_OVER_PI);
        double r = (angle - k * PI_OVER_TWO_HIGH) - k * PI_OVER_TWO_LOW;
        double r2 = r * r;
        double s = r * (1 + r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880
                + r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0))))))));
        double c = 1 + r2 * (-0.5 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 + r2 * (-1.0 / 3628800
                + r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200.0 + r2 * (1.0 / 20922789888000.0))))))));
        switch ((int) k & 3) {
            case 0 -> {
                sine = s;
                cosine = c;
            }
            case 1 -> {
                sine = c;
                cosine = -s;
            }
            case 2 -> {
                sine = -s;
                cosine = -c;
            }
            default -> {
                sine = -c;
                cosine = s;
            }
        }
    }
}
