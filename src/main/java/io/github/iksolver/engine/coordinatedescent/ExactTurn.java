package io.github.iksolver.engine.coordinatedescent;

import io.github.iksolver.engine.kinematics.Arctangent;

/**
 * The best turn about one axis for a set of aims: a turn by θ about unit axis {@code a} changes
 * the weighted squared error of the aims it moves by {@code −(C cos θ + S sin θ)} plus a constant,
 * so its best is {@code θ = atan2(S, C)} exactly. A point {@code q} (from the pivot) aimed at
 * {@code g} adds {@code 2w (g·q − (a·g)(a·q))} to C and {@code 2w a·(q × g)} to S; a frame
 * {@code E} aimed at {@code T} with {@code M = E Tᵀ} adds {@code ρ²w (tr M − aᵀMa)} and
 * {@code ρ²w (a_x(M₁₂ − M₂₁) + a_y(M₂₀ − M₀₂) + a_z(M₀₁ − M₁₀))}. Used by {@link CoordinateDescent}
 * and {@link Fabrik}; reused, allocation-free.
 */
public final class ExactTurn {
    private double ax;
    private double ay;
    private double az;
    private double cosine;
    private double sine;
    private final double[] m = new double[9];

    /** Starts the sums for a turn about the unit axis {@code (x, y, z)}. */
    public void begin(double x, double y, double z) {
        ax = x;
        ay = y;
        az = z;
        cosine = 0;
        sine = 0;
    }

    /** Adds a point at {@code q} from the pivot, aimed at {@code g} from the pivot, of weight {@code w}. */
    public void point(double qx, double qy, double qz, double gx, double gy, double gz, double w) {
        double aq = ax * qx + ay * qy + az * qz;
        double ag = ax * gx + ay * gy + az * gz;
        cosine += 2 * w * (gx * qx + gy * qy + gz * qz - ag * aq);
        sine += 2 * w * (ax * (qy * gz - qz * gy) + ay * (qz * gx - qx * gz) + az * (qx * gy - qy * gx));
    }

    /**
     * Adds the frame {@code e[eo..eo+8]} aimed at {@code t[0..8]} (row-major rotations), of weight
     * {@code w} times the squared length a radian weighs.
     */
    public void frame(double[] e, int eo, double[] t, double w) {
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                m[3 * r + c] = e[eo + 3 * r] * t[3 * c] + e[eo + 3 * r + 1] * t[3 * c + 1]
                        + e[eo + 3 * r + 2] * t[3 * c + 2];
            }
        }
        double trace = m[0] + m[4] + m[8];
        double ama = ax * (m[0] * ax + m[1] * ay + m[2] * az) + ay * (m[3] * ax + m[4] * ay + m[5] * az)
                + az * (m[6] * ax + m[7] * ay + m[8] * az);
        cosine += w * (trace - ama);
        sine += w * (ax * (m[5] - m[7]) + ay * (m[6] - m[2]) + az * (m[1] - m[3]));
    }

    /** @return the best angle for what was added (radians, in (−π, π]); 0 where nothing pulls */
    public double angle() {
        return cosine == 0 && sine == 0 ? 0 : Arctangent.atan2(sine, cosine);
    }
}
