package io.github.iksolver.engine.closedform;

import io.github.iksolver.engine.kinematics.KinematicTree;

import static io.github.iksolver.engine.closedform.Subproblems.dot;
import static io.github.iksolver.engine.closedform.Subproblems.rotate;
import static io.github.iksolver.engine.closedform.Subproblems.wrap;

/**
 * Six revolute joints in a row whose second, third and fourth axes are parallel and whose last two
 * meet: the Universal Robots family (UR3, UR5, UR10, UR16 and the e-series) and its kin. Every
 * solution of a full pose, up to eight: the first joint from the wrist's height along the
 * parallel axes (subproblem 4), the fifth from the tool axis's (subproblem 4), the sixth and the
 * sum of the parallel three from the orientation (subproblem 1), the third from the distance it
 * spans (subproblem 3), the second by subproblem 1, the fourth as what the sum leaves. A pose at
 * a singularity (the wrist straight, the elbow stretched) gives fewer; the numerical engine
 * covers those.
 *
 * <p>Found from the chain's geometry at zero, within {@link #PARALLEL} for "parallel" and
 * {@link #MEET} (times the reach) for "meet". One per solver: the scratch arrays are its own.
 */
public final class ThreeParallelArm {
    /** How far from parallel (the sine of the angle) two axes may be and count as parallel. */
    public static final double PARALLEL = 1e-9;
    /** How far apart, as a share of the reach, two axes may pass and count as meeting. */
    public static final double MEET = 1e-9;

    private final double[] h1;
    private final double[] h2;
    private final double[] h5;
    private final double[] h6;
    /** +1 or -1: the third and fourth axes' direction along the second's. */
    private final double s3;
    private final double s4;
    private final double[] o1;
    private final double[] p12;
    private final double[] p23;
    private final double[] p34;
    private final double[] p45;
    private final double[] p6t;
    /** The effector's rotation at zero, row-major. */
    private final double[] rest;
    /** h2 · (p12 + p23 + p34 + p45): the wrist's height along the parallel axes, which they keep. */
    private final double height;
    /** A unit vector across h2, to read the parallel joints' sum by. */
    private final double[] across;
    /** How far the chain is from the family's exact geometry: sines between "parallel" axes, the "meeting"'s gap. */
    private final double deviation;

    private final double[] turn = new double[9];
    private final double[] d = new double[3];
    private final double[] v = new double[3];
    private final double[] w = new double[3];
    private final double[] e = new double[3];
    private final double[] m = new double[9];
    /** R01ᵀ: the first joint's turn undone. */
    private final double[] firstTurnBack = new double[9];
    private final double[] first = new double[2];
    private final double[] fifth = new double[2];
    private final double[] third = new double[2];

    private ThreeParallelArm(double[][] axes, double[][] points, double[] wrist, double[] effector, double[] rest,
            double s3, double s4, double deviation) {
        this.deviation = deviation;
        h1 = axes[0];
        h2 = axes[1];
        h5 = axes[4];
        h6 = axes[5];
        this.s3 = s3;
        this.s4 = s4;
        o1 = points[0];
        p12 = minus(points[1], points[0]);
        p23 = minus(points[2], points[1]);
        p34 = minus(points[3], points[2]);
        p45 = minus(wrist, points[3]);
        p6t = minus(effector, wrist);
        this.rest = rest;
        height = dot(h2, p12) + dot(h2, p23) + dot(h2, p34) + dot(h2, p45);
        double[] seed = Math.abs(h2[0]) < 0.9 ? new double[] {1, 0, 0} : new double[] {0, 1, 0};
        double along = dot(seed, h2);
        across = new double[] {seed[0] - along * h2[0], seed[1] - along * h2[1], seed[2] - along * h2[2]};
        double length = Math.sqrt(dot(across, across));
        for (int i = 0; i < 3; i++) {
            across[i] /= length;
        }
    }

    /** @return the arm's closed form, or null where the chain is not of this family */
    public static ThreeParallelArm fit(KinematicTree chain) {
        if (chain.size() != 6 || !chain.isSerial() || chain.effectorCount() != 1 || chain.hasFollowers()) {
            return null;
        }
        for (int j = 0; j < 6; j++) {
            if (chain.type(j) != KinematicTree.REVOLUTE && chain.type(j) != KinematicTree.CONTINUOUS) {
                return null;
            }
        }
        KinematicTree zero = chain.copy();
        zero.setValues(new double[6]);
        zero.update();
        double[][] axes = new double[6][3];
        double[][] points = new double[6][3];
        for (int j = 0; j < 6; j++) {
            for (int c = 0; c < 3; c++) {
                axes[j][c] = zero.worldAxis(j, c);
                points[j][c] = zero.position(j, c);
            }
        }
        double[] effector = {zero.effector(0, 0), zero.effector(0, 1), zero.effector(0, 2)};
        double[] rest = new double[9];
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                rest[3 * r + c] = zero.effectorRotation(0, r, c);
            }
        }
        if (!parallel(axes[1], axes[2]) || !parallel(axes[1], axes[3]) || parallel(axes[0], axes[1])
                || parallel(axes[4], axes[5]) || parallel(axes[1], axes[4])) {
            return null;
        }
        double scale = Math.max(1, chain.reach());
        double[] wrist = meeting(points[4], axes[4], points[5], axes[5], MEET * scale);
        if (wrist == null) {
            return null;
        }
        double deviation = Math.max(Math.max(sine(axes[1], axes[2]), sine(axes[1], axes[3])),
                gap(points[4], axes[4], points[5], axes[5]) / scale);
        return new ThreeParallelArm(axes, points, wrist, effector, rest, Math.signum(dot(axes[2], axes[1])),
                Math.signum(dot(axes[3], axes[1])), deviation);
    }

    private static boolean parallel(double[] a, double[] b) {
        return sine(a, b) <= PARALLEL;
    }

    private static double sine(double[] a, double[] b) {
        double x = a[1] * b[2] - a[2] * b[1];
        double y = a[2] * b[0] - a[0] * b[2];
        double z = a[0] * b[1] - a[1] * b[0];
        return Math.sqrt(x * x + y * y + z * z);
    }

    /** How far apart two lines pass (a point and a unit direction each; not parallel). */
    private static double gap(double[] pa, double[] da, double[] pb, double[] db) {
        double[] normal = {da[1] * db[2] - da[2] * db[1], da[2] * db[0] - da[0] * db[2], da[0] * db[1] - da[1] * db[0]};
        double[] r = minus(pa, pb);
        return Math.abs(dot(r, normal)) / Math.sqrt(dot(normal, normal));
    }

    /**
     * @return whether the chain is of the family to rounding (its "parallel" axes and the meeting within 10⁻¹³): its
     *     solutions then meet a pose to rounding, and need no check or polish
     */
    public boolean isExact() {
        return deviation <= 1e-13;
    }

    /** The point where two lines (a point and a unit direction each) meet, or null where they pass farther apart. */
    private static double[] meeting(double[] pa, double[] da, double[] pb, double[] db, double tolerance) {
        double[] r = minus(pa, pb);
        double b = dot(da, db);
        double denominator = 1 - b * b;
        double ra = dot(da, r);
        double rb = dot(db, r);
        double t = (b * rb - ra) / denominator;
        double s = (rb - b * ra) / denominator;
        double[] onA = {pa[0] + t * da[0], pa[1] + t * da[1], pa[2] + t * da[2]};
        double[] onB = {pb[0] + s * db[0], pb[1] + s * db[1], pb[2] + s * db[2]};
        double[] gap = minus(onA, onB);
        return Math.sqrt(dot(gap, gap)) <= tolerance ? onA : null;
    }

    private static double[] minus(double[] a, double[] b) {
        return new double[] {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    }

    /**
     * Every solution of a full pose.
     *
     * @param rotation the effector's rotation, row-major
     * @param position the effector's position
     * @param out receives the solutions, six angles each in {@code (-π, π]}: at least eight rows of six
     * @return how many solutions were written, 0 to 8
     */
    public int solve(double[] rotation, double[] position, double[][] out) {
        // R06 = R · R0ᵀ: the turns alone.
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                turn[3 * r + c] = rotation[3 * r] * rest[3 * c] + rotation[3 * r + 1] * rest[3 * c + 1]
                        + rotation[3 * r + 2] * rest[3 * c + 2];
            }
        }
        // d = p − R06 p6t − o1 = R01 (p12 + R12 p23 + R13 p34 + R14 p45).
        for (int r = 0; r < 3; r++) {
            d[r] = position[r] - turn[3 * r] * p6t[0] - turn[3 * r + 1] * p6t[1] - turn[3 * r + 2] * p6t[2] - o1[r];
        }
        int count = 0;
        int firsts = Subproblems.projected(h2, h1, d, height, first);
        for (int a = 0; a < firsts; a++) {
            // h2 · rot(h1, −q1) d = height.
            double q1 = wrap(-first[a]);
            // M = R01ᵀ R06 = rot(h2, θ) rot(h5, q5) rot(h6, q6).
            rotationAbout(h1, -q1, firstTurnBack);
            multiply(firstTurnBack, turn, m);
            // h2 · M h6 = h2 · rot(h5, q5) h6.
            double delta = h2[0] * (m[0] * h6[0] + m[1] * h6[1] + m[2] * h6[2])
                    + h2[1] * (m[3] * h6[0] + m[4] * h6[1] + m[5] * h6[2])
                    + h2[2] * (m[6] * h6[0] + m[7] * h6[1] + m[8] * h6[2]);
            int fifths = Subproblems.projected(h2, h5, h6, delta, fifth);
            for (int b = 0; b < fifths; b++) {
                count = wrist(q1, fifth[b], out, count);
            }
        }
        return count;
    }

    /** The solutions for the first and fifth angles found: the sixth, the parallel three. */
    private int wrist(double q1, double q5, double[][] out, int count) {
        // rot(h6, q6) (Mᵀ h2) = rot(h5, −q5) h2.
        for (int r = 0; r < 3; r++) {
            v[r] = m[r] * h2[0] + m[3 + r] * h2[1] + m[6 + r] * h2[2];
        }
        double c5 = Math.cos(q5);
        double s5 = -Math.sin(q5);
        rotate(h5, c5, s5, h2, w);
        double q6 = Subproblems.turn(h6, v, w);
        if (Double.isNaN(q6)) {
            return count;
        }
        // rot(h2, θ) = M rot(h6, −q6) rot(h5, −q5): θ by what it does to a vector across h2.
        rotate(h5, c5, s5, across, v);
        rotate(h6, -q6, v, w);
        for (int r = 0; r < 3; r++) {
            v[r] = m[3 * r] * w[0] + m[3 * r + 1] * w[1] + m[3 * r + 2] * w[2];
        }
        double theta = Subproblems.turn(h2, across, v);
        // e = R01ᵀ d − p12 − rot(h2, θ) p45 = rot(h2, q2) (p23 + rot(h2, ψ) p34), ψ = s3 q3.
        for (int r = 0; r < 3; r++) {
            e[r] = firstTurnBack[3 * r] * d[0] + firstTurnBack[3 * r + 1] * d[1] + firstTurnBack[3 * r + 2] * d[2];
        }
        rotate(h2, theta, p45, w);
        for (int r = 0; r < 3; r++) {
            e[r] -= p12[r] + w[r];
        }
        int thirds = Subproblems.distance(h2, p23, p34, Math.sqrt(dot(e, e)), third);
        for (int c = 0; c < thirds; c++) {
            double psi = third[c];
            rotate(h2, psi, p34, w);
            for (int r = 0; r < 3; r++) {
                w[r] += p23[r];
            }
            double q2 = Subproblems.turn(h2, w, e);
            if (Double.isNaN(q2)) {
                continue;
            }
            double[] solution = out[count++];
            solution[0] = q1;
            solution[1] = q2;
            solution[2] = wrap(s3 * psi);
            solution[3] = wrap(s4 * (theta - q2 - psi));
            solution[4] = q5;
            solution[5] = q6;
        }
        return count;
    }

    /** {@code out = rot(k, θ)}, row-major. */
    private static void rotationAbout(double[] k, double theta, double[] out) {
        double c = Math.cos(theta);
        double s = Math.sin(theta);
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

    /** {@code out = a · b} (3 × 3, row-major); {@code out} may be {@code a}. */
    private void multiply(double[] a, double[] b, double[] out) {
        double[] product = scratch;
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                product[3 * r + c] = a[3 * r] * b[c] + a[3 * r + 1] * b[3 + c] + a[3 * r + 2] * b[6 + c];
            }
        }
        System.arraycopy(product, 0, out, 0, 9);
    }

    private final double[] scratch = new double[9];
}
