package io.github.iksolver.engine.closedform;

import io.github.iksolver.engine.kinematics.Arctangent;

/**
 * The geometric subproblems of closed-form inverse kinematics (after Paden and Kahan, as IK-Geo
 * states them), on unit axes {@code k}: each reduced to {@code A cos θ + B sin θ = C}, whose
 * solutions {@link #angles} writes. Allocation-free.
 */
final class Subproblems {
    /** Below this, a length or a trigonometric amplitude counts as zero: the subproblem is degenerate. */
    static final double DEGENERATE = 1e-12;

    private Subproblems() {
    }

    /**
     * Subproblem 1: the θ that turns {@code p} about {@code k} onto {@code q}'s direction in the
     * plane across {@code k}. NaN where {@code p} lies along {@code k} (any θ would do: a singular pose).
     */
    static double turn(double[] k, double[] p, double[] q) {
        return turn(k, p, q, null);
    }

    /** {@link #turn(double[], double[], double[])}, writing the angle's cosine and sine into {@code trig} (2). */
    static double turn(double[] k, double[] p, double[] q, double[] trig) {
        double kp = dot(k, p);
        double kq = dot(k, q);
        double px = p[0] - kp * k[0];
        double py = p[1] - kp * k[1];
        double pz = p[2] - kp * k[2];
        double qx = q[0] - kq * k[0];
        double qy = q[1] - kq * k[1];
        double qz = q[2] - kq * k[2];
        if (px * px + py * py + pz * pz < DEGENERATE * DEGENERATE) {
            return Double.NaN;
        }
        double cross = k[0] * (py * qz - pz * qy) + k[1] * (pz * qx - px * qz) + k[2] * (px * qy - py * qx);
        double along = px * qx + py * qy + pz * qz;
        if (trig != null) {
            double length = Math.sqrt(cross * cross + along * along);
            trig[0] = length > 0 ? along / length : 1;
            trig[1] = length > 0 ? cross / length : 0;
        }
        return Arctangent.atan2(cross, along);
    }

    /**
     * Subproblem 4: the θ with {@code h · rot(k, θ) p = delta}; writes up to two into
     * {@code out}, their cosines and sines into {@code trig} (as {@link #angles}), and returns how
     * many (0 where none exists).
     */
    static int projected(double[] h, double[] k, double[] p, double delta, double[] out, double[] trig) {
        double hk = dot(h, k);
        double kp = dot(k, p);
        double a = dot(h, p) - hk * kp;
        return angles(a, triple(h, k, p), delta - hk * kp, out, trig);
    }

    /**
     * Subproblem 3: the θ with {@code |a + rot(k, θ) b| = distance}; writes up to two into
     * {@code out}, their cosines and sines into {@code trig} (as {@link #angles}), and returns how
     * many.
     */
    static int distance(double[] k, double[] a, double[] b, double distance, double[] out, double[] trig) {
        double ka = dot(k, a);
        double kb = dot(k, b);
        double cosine = dot(a, b) - ka * kb;
        double sine = triple(a, k, b);
        double c = (distance * distance - dot(a, a) - dot(b, b)) / 2 - ka * kb;
        return angles(cosine, sine, c, out, trig);
    }

    /**
     * The θ in {@code (-π, π]} with {@code a cos θ + b sin θ = c}: two, one where they meet (within rounding), or
     * none; each angle's cosine and sine into {@code trig} ({@code cos θ0, sin θ0, cos θ1, sin θ1}), so that no
     * rotation by them calls a trigonometric function.
     */
    static int angles(double a, double b, double c, double[] out, double[] trig) {
        // Not Math.hypot: its care for overflow costs several times a square root, and these are lengths of a metre.
        double amplitude = Math.sqrt(a * a + b * b);
        if (amplitude < DEGENERATE) {
            return 0;
        }
        double ratio = c / amplitude;
        if (Math.abs(ratio) > 1 + 1e-12) {
            return 0;
        }
        double phase = Arctangent.atan2(b, a);
        double clamped = Math.max(-1, Math.min(1, ratio));
        // acos by the arctangent of its sine and cosine: a third of the cost, and (1 − c)(1 + c)
        // keeps the sine's digits near c = ±1.
        double sa = Math.sqrt((1 - clamped) * (1 + clamped));
        double spread = Arctangent.atan2(sa, clamped);
        out[0] = wrap(phase + spread);
        // cos(φ ± α) and sin(φ ± α) from cos φ = a / R, sin φ = b / R and cos α = c / R.
        double cp = a / amplitude;
        double sp = b / amplitude;
        trig[0] = cp * clamped - sp * sa;
        trig[1] = sp * clamped + cp * sa;
        trig[2] = cp * clamped + sp * sa;
        trig[3] = sp * clamped - cp * sa;
        if (spread < 1e-12) {
            return 1;
        }
        out[1] = wrap(phase - spread);
        return 2;
    }

    /** {@code a · (k × b)}. */
    static double triple(double[] a, double[] k, double[] b) {
        return a[0] * (k[1] * b[2] - k[2] * b[1]) + a[1] * (k[2] * b[0] - k[0] * b[2])
                + a[2] * (k[0] * b[1] - k[1] * b[0]);
    }

    static double dot(double[] a, double[] b) {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    /** {@code out = rot(k, θ) v} (Rodrigues); {@code out} may not be {@code v}. */
    static void rotate(double[] k, double theta, double[] v, double[] out) {
        rotate(k, Math.cos(theta), Math.sin(theta), v, out);
    }

    /** {@link #rotate(double[], double, double[], double[])} by an angle's cosine and sine, known already. */
    static void rotate(double[] k, double c, double s, double[] v, double[] out) {
        double kv = dot(k, v);
        out[0] = c * v[0] + s * (k[1] * v[2] - k[2] * v[1]) + (1 - c) * kv * k[0];
        out[1] = c * v[1] + s * (k[2] * v[0] - k[0] * v[2]) + (1 - c) * kv * k[1];
        out[2] = c * v[2] + s * (k[0] * v[1] - k[1] * v[0]) + (1 - c) * kv * k[2];
    }

    static double wrap(double angle) {
        if (angle > -Math.PI && angle <= Math.PI) {
            // Already in (−π, π], as most are: the remainder's exact division spared.
            return angle;
        }
        double wrapped = Math.IEEEremainder(angle, 2 * Math.PI);
        return wrapped <= -Math.PI ? wrapped + 2 * Math.PI : wrapped;
    }

    /** {@code out = rot(k, θ)}, row-major. */
    static void rotationAbout(double[] k, double theta, double[] out) {
        rotationAbout(k, Math.cos(theta), Math.sin(theta), out);
    }

    /** {@link #rotationAbout(double[], double, double[])} by an angle's cosine and sine, known already. */
    static void rotationAbout(double[] k, double c, double s, double[] out) {
        double t = 1 - c;
        out[0] = t * k[0] * k[0] + c;
        out[1] = t * k[0] * k[1] - s * k[2];
        out[2] = t * k[0] * k[2] + s * k[1];
        out[3] = t * k[0] * k[1] + s * k[2];
        out[4] = t * k[1] * k[1] + c;
        out[5] = t * k[1] * k[2] - s * k[0];
        out[6] = t * k[0] * k[2] - s * k[1];
        out[7] = t * k[1] * k[2] + s * k[0];
        out[8] = t * k[2] * k[2] + c;
    }

    /** {@code out = a · b} (3 × 3, row-major); {@code out} may not be {@code a} or {@code b}. */
    static void multiply(double[] a, double[] b, double[] out) {
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                out[3 * r + c] = a[3 * r] * b[c] + a[3 * r + 1] * b[3 + c] + a[3 * r + 2] * b[6 + c];
            }
        }
    }

    /** {@code out = R · R0ᵀ}: a pose's rotation with the effector's rotation at zero taken off (the turns alone). */
    static void withoutRest(double[] rotation, double[] rest, double[] out) {
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                out[3 * r + c] = rotation[3 * r] * rest[3 * c] + rotation[3 * r + 1] * rest[3 * c + 1]
                        + rotation[3 * r + 2] * rest[3 * c + 2];
            }
        }
    }

    /** @return a unit vector across the unit axis {@code k}: what an angle about {@code k} is read by */
    static double[] across(double[] k) {
        double[] seed = Math.abs(k[0]) < 0.9 ? new double[] {1, 0, 0} : new double[] {0, 1, 0};
        double along = dot(seed, k);
        double[] across = {seed[0] - along * k[0], seed[1] - along * k[1], seed[2] - along * k[2]};
        double length = Math.sqrt(dot(across, across));
        for (int i = 0; i < 3; i++) {
            across[i] /= length;
        }
        return across;
    }

    /**
     * {@code out = position − turn · offset − origin}: where a point fixed to the last link (the wrist's) must be,
     * measured from the first joint's place, for the effector to be at {@code position} turned by {@code turn}.
     */
    static void pointBefore(double[] position, double[] turn, double[] offset, double[] origin, double[] out) {
        for (int r = 0; r < 3; r++) {
            out[r] = position[r] - turn[3 * r] * offset[0] - turn[3 * r + 1] * offset[1] - turn[3 * r + 2] * offset[2]
                    - origin[r];
        }
    }
}
