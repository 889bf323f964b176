package io.github.iksolver.engine.closedform;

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
 * <p>Found from the chain's geometry at zero, within {@link ArmGeometry#PARALLEL} for "parallel"
 * and {@link ArmGeometry#MEET} (times the reach) for "meet". One per solver: the scratch arrays
 * are its own.
 */
public final class ThreeParallelArm implements ClosedForm {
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
    /** The cosines and sines of the angles found, so that no rotation by them calls a trigonometric function. */
    private final double[] firstTrig = new double[4];
    private final double[] fifthTrig = new double[4];
    private final double[] thirdTrig = new double[4];
    private final double[] trig = new double[2];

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
        p12 = ArmGeometry.minus(points[1], points[0]);
        p23 = ArmGeometry.minus(points[2], points[1]);
        p34 = ArmGeometry.minus(points[3], points[2]);
        p45 = ArmGeometry.minus(wrist, points[3]);
        p6t = ArmGeometry.minus(effector, wrist);
        this.rest = rest;
        height = dot(h2, p12) + dot(h2, p23) + dot(h2, p34) + dot(h2, p45);
        across = Subproblems.across(h2);
    }

    /** @return the arm's closed form, or null where the chain is not of this family */
    static ThreeParallelArm fit(ArmGeometry arm) {
        if (!arm.parallel(1, 2) || !arm.parallel(1, 3) || arm.parallel(0, 1) || arm.parallel(4, 5)
                || arm.parallel(1, 4) || arm.gap(4, 5) > ArmGeometry.MEET) {
            return null;
        }
        double[] wrist = arm.nearest(4, 5);
        double deviation = Math.max(Math.max(arm.sine(1, 2), arm.sine(1, 3)), arm.gap(4, 5));
        return new ThreeParallelArm(arm.axes, arm.points, wrist, arm.effector, arm.rest,
                Math.signum(dot(arm.axes[2], arm.axes[1])), Math.signum(dot(arm.axes[3], arm.axes[1])), deviation);
    }

    /** Of the family within {@link ClosedForm#EXACT}: its "parallel" axes and its meeting. */
    @Override
    public boolean isExact() {
        return deviation <= EXACT;
    }

    @Override
    public int solve(double[] rotation, double[] position, double[][] out) {
        // R06 = R · R0ᵀ: the turns alone.
        Subproblems.withoutRest(rotation, rest, turn);
        // d = p − R06 p6t − o1 = R01 (p12 + R12 p23 + R13 p34 + R14 p45).
        Subproblems.pointBefore(position, turn, p6t, o1, d);
        int count = 0;
        int firsts = Subproblems.projected(h2, h1, d, height, first, firstTrig);
        for (int a = 0; a < firsts; a++) {
            // h2 · rot(h1, −q1) d = height.
            double q1 = wrap(-first[a]);
            // M = R01ᵀ R06 = rot(h2, θ) rot(h5, q5) rot(h6, q6).
            Subproblems.rotationAbout(h1, firstTrig[2 * a], firstTrig[2 * a + 1], firstTurnBack);
            Subproblems.multiply(firstTurnBack, turn, m);
            // h2 · M h6 = h2 · rot(h5, q5) h6.
            double delta = h2[0] * (m[0] * h6[0] + m[1] * h6[1] + m[2] * h6[2])
                    + h2[1] * (m[3] * h6[0] + m[4] * h6[1] + m[5] * h6[2])
                    + h2[2] * (m[6] * h6[0] + m[7] * h6[1] + m[8] * h6[2]);
            int fifths = Subproblems.projected(h2, h5, h6, delta, fifth, fifthTrig);
            for (int b = 0; b < fifths; b++) {
                count = wrist(q1, fifth[b], fifthTrig[2 * b], fifthTrig[2 * b + 1], out, count);
            }
        }
        return count;
    }

    /** The solutions for the first and fifth angles found: the sixth, the parallel three. */
    private int wrist(double q1, double q5, double cos5, double sin5, double[][] out, int count) {
        // rot(h6, q6) (Mᵀ h2) = rot(h5, −q5) h2.
        for (int r = 0; r < 3; r++) {
            v[r] = m[r] * h2[0] + m[3 + r] * h2[1] + m[6 + r] * h2[2];
        }
        rotate(h5, cos5, -sin5, h2, w);
        double q6 = Subproblems.turn(h6, v, w, trig);
        if (Double.isNaN(q6)) {
            return count;
        }
        // rot(h2, θ) = M rot(h6, −q6) rot(h5, −q5): θ by what it does to a vector across h2.
        rotate(h5, cos5, -sin5, across, v);
        rotate(h6, trig[0], -trig[1], v, w);
        for (int r = 0; r < 3; r++) {
            v[r] = m[3 * r] * w[0] + m[3 * r + 1] * w[1] + m[3 * r + 2] * w[2];
        }
        double theta = Subproblems.turn(h2, across, v, trig);
        // e = R01ᵀ d − p12 − rot(h2, θ) p45 = rot(h2, q2) (p23 + rot(h2, ψ) p34), ψ = s3 q3.
        for (int r = 0; r < 3; r++) {
            e[r] = firstTurnBack[3 * r] * d[0] + firstTurnBack[3 * r + 1] * d[1] + firstTurnBack[3 * r + 2] * d[2];
        }
        rotate(h2, trig[0], trig[1], p45, w);
        for (int r = 0; r < 3; r++) {
            e[r] -= p12[r] + w[r];
        }
        int thirds = Subproblems.distance(h2, p23, p34, Math.sqrt(dot(e, e)), third, thirdTrig);
        for (int c = 0; c < thirds; c++) {
            double psi = third[c];
            rotate(h2, thirdTrig[2 * c], thirdTrig[2 * c + 1], p34, w);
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
}
