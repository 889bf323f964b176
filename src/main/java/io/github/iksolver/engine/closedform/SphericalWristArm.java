package io.github.iksolver.engine.closedform;

import static io.github.iksolver.engine.closedform.Subproblems.dot;
import static io.github.iksolver.engine.closedform.Subproblems.rotate;
import static io.github.iksolver.engine.closedform.Subproblems.wrap;

/**
 * Six revolute joints in a row whose last three axes meet in a point (a spherical wrist) and
 * whose second and third axes are parallel: most industrial arms (Puma, KUKA KR, ABB IRB, Fanuc,
 * Stäubli) and the six-joint Kinova arms of that build. Every solution of a full pose, up to
 * eight: the wrist centre is where the position puts it, whatever the wrist's angles; the first
 * joint from its height along the parallel axes (subproblem 4), the third from the distance it
 * spans (subproblem 3), the second by subproblem 1; then the wrist's three from the orientation
 * left (subproblems 4 and 1). A pose at a singularity (the wrist straight, the wrist centre on
 * the first axis) gives fewer; the numerical engine covers those. One per solver: the scratch
 * arrays are its own.
 */
public final class SphericalWristArm implements ClosedForm {
    private final double[] h1;
    private final double[] h2;
    private final double[] h4;
    private final double[] h5;
    private final double[] h6;
    /** +1 or -1: the third axis's direction along the second's. */
    private final double s3;
    private final double[] o1;
    private final double[] p12;
    private final double[] p23;
    /** From the third joint to the wrist centre, and from the wrist centre to the effector, at zero. */
    private final double[] p3w;
    private final double[] pwt;
    private final double[] rest;
    /** h2 · (p12 + p23 + p3w): the wrist centre's height along the parallel axes. */
    private final double height;
    /** A unit vector across h6, to read the last angle by. */
    private final double[] across;
    private final double deviation;

    private final double[] turn = new double[9];
    private final double[] d = new double[3];
    private final double[] e = new double[3];
    private final double[] v = new double[3];
    private final double[] w = new double[3];
    private final double[] a6 = new double[3];
    private final double[] firstTurnBack = new double[9];
    private final double[] upper = new double[9];
    private final double[] left = new double[9];
    private final double[] first = new double[2];
    private final double[] third = new double[2];
    private final double[] fourth = new double[2];
    /** The cosines and sines of the angles found, so that no rotation by them calls a trigonometric function. */
    private final double[] firstTrig = new double[4];
    private final double[] thirdTrig = new double[4];
    private final double[] fourthTrig = new double[4];
    private final double[] trig = new double[2];
    /** The cosine and sine of the parallel two's turn, q2 + ψ, for {@link #wrist}. */
    private double sumCos;
    private double sumSin;

    private SphericalWristArm(ArmGeometry arm, double[] centre, double deviation) {
        h1 = arm.axes[0];
        h2 = arm.axes[1];
        h4 = arm.axes[3];
        h5 = arm.axes[4];
        h6 = arm.axes[5];
        s3 = Math.signum(dot(arm.axes[2], h2));
        o1 = arm.points[0];
        p12 = ArmGeometry.minus(arm.points[1], arm.points[0]);
        p23 = ArmGeometry.minus(arm.points[2], arm.points[1]);
        p3w = ArmGeometry.minus(centre, arm.points[2]);
        pwt = ArmGeometry.minus(arm.effector, centre);
        rest = arm.rest;
        height = dot(h2, p12) + dot(h2, p23) + dot(h2, p3w);
        across = Subproblems.across(h6);
        this.deviation = deviation;
    }

    /** @return the arm's closed form, or null where the chain is not of this family */
    static SphericalWristArm fit(ArmGeometry arm) {
        if (!arm.parallel(1, 2) || arm.parallel(0, 1) || arm.parallel(3, 4) || arm.parallel(4, 5)
                || arm.gap(3, 4) > ArmGeometry.MEET) {
            return null;
        }
        double[] centre = arm.nearest(3, 4);
        if (arm.distanceFromAxis(5, centre) > ArmGeometry.MEET) {
            return null;
        }
        double deviation = Math.max(Math.max(arm.sine(1, 2), arm.gap(3, 4)), arm.distanceFromAxis(5, centre));
        return new SphericalWristArm(arm, centre, deviation);
    }

    @Override
    public boolean isExact() {
        return deviation <= EXACT;
    }

    @Override
    public int solve(double[] rotation, double[] position, double[][] out) {
        Subproblems.withoutRest(rotation, rest, turn);
        // The wrist centre less the first joint's place: d = R01 (p12 + R12 p23 + R13 p3w).
        Subproblems.pointBefore(position, turn, pwt, o1, d);
        int count = 0;
        int firsts = Subproblems.projected(h2, h1, d, height, first, firstTrig);
        for (int a = 0; a < firsts; a++) {
            double q1 = wrap(-first[a]);
            Subproblems.rotationAbout(h1, firstTrig[2 * a], firstTrig[2 * a + 1], firstTurnBack);
            // e = R01ᵀ d − p12 = rot(h2, q2) (p23 + rot(h2, ψ) p3w), ψ = s3 q3.
            for (int r = 0; r < 3; r++) {
                e[r] = firstTurnBack[3 * r] * d[0] + firstTurnBack[3 * r + 1] * d[1]
                        + firstTurnBack[3 * r + 2] * d[2] - p12[r];
            }
            int thirds = Subproblems.distance(h2, p23, p3w, Math.sqrt(dot(e, e)), third, thirdTrig);
            for (int c = 0; c < thirds; c++) {
                double psi = third[c];
                double cosPsi = thirdTrig[2 * c];
                double sinPsi = thirdTrig[2 * c + 1];
                rotate(h2, cosPsi, sinPsi, p3w, w);
                for (int r = 0; r < 3; r++) {
                    w[r] += p23[r];
                }
                double q2 = Subproblems.turn(h2, w, e, trig);
                if (!Double.isNaN(q2)) {
                    // The turn of the parallel two, q2 + ψ, by its cosine and sine.
                    sumCos = trig[0] * cosPsi - trig[1] * sinPsi;
                    sumSin = trig[1] * cosPsi + trig[0] * sinPsi;
                    count = wrist(q1, q2, psi, out, count);
                }
            }
        }
        return count;
    }

    /** The wrist's angles for the arm's three found: rot(h4, q4) rot(h5, q5) rot(h6, q6) = R03ᵀ R06. */
    private int wrist(double q1, double q2, double psi, double[][] out, int count) {
        // R03ᵀ = rot(h2, −(q2 + ψ)) R01ᵀ; left = R03ᵀ R06.
        Subproblems.rotationAbout(h2, sumCos, -sumSin, upper);
        Subproblems.multiply(upper, firstTurnBack, left);
        System.arraycopy(left, 0, upper, 0, 9);
        Subproblems.multiply(upper, turn, left);
        // h5 · rot(h4, −q4) (left h6) = h5 · h6: the fifth turn keeps h5, the sixth keeps h6.
        for (int r = 0; r < 3; r++) {
            v[r] = left[3 * r] * h6[0] + left[3 * r + 1] * h6[1] + left[3 * r + 2] * h6[2];
        }
        int fourths = Subproblems.projected(h5, h4, v, dot(h5, h6), fourth, fourthTrig);
        for (int f = 0; f < fourths; f++) {
            double q4 = wrap(-fourth[f]);
            double cos4 = fourthTrig[2 * f];
            double sin4 = fourthTrig[2 * f + 1];
            rotate(h4, cos4, sin4, v, w);
            double q5 = Subproblems.turn(h5, h6, w, trig);
            // rot(h6, q6) a = rot(h5, −q5) rot(h4, −q4) left a, for a across h6.
            for (int r = 0; r < 3; r++) {
                a6[r] = left[3 * r] * across[0] + left[3 * r + 1] * across[1] + left[3 * r + 2] * across[2];
            }
            rotate(h4, cos4, sin4, a6, w);
            rotate(h5, trig[0], -trig[1], w, a6);
            double q6 = Subproblems.turn(h6, across, a6);
            if (Double.isNaN(q5) || Double.isNaN(q6)) {
                continue;
            }
            double[] solution = out[count++];
            solution[0] = q1;
            solution[1] = q2;
            solution[2] = wrap(s3 * psi);
            solution[3] = q4;
            solution[4] = q5;
            solution[5] = q6;
        }
        return count;
    }
}
