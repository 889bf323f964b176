package io.github.iksolver.engine.fabrik;

import io.github.iksolver.engine.kinematics.KinematicTree;

/**
 * FABRIK's fast pass for the manual's own case: a serial chain of revolute joints on
 * translation-only origins (the {@code Bone}s, the snake; any axes), one position goal at its
 * end. Backward ({@link BackwardSweep}), each joint at its link's length from where the next one
 * was put; forward, from the base, each joint's angle set outright to the one that best points
 * its link at where the backward sweep put the next joint, within its limits (outside them, the
 * limit the short way round from its angle meets first: it never flips to its other side). In the joint's frame, with
 * the link
 * {@code t} and the axis {@code u}, the link at angle θ points at {@code l} best at
 * {@code θ = atan2((u × t)·l, t⊥·l)}, {@code t⊥} the part of t across u: two dot products a joint,
 * both vectors made when the structure changes, and the angle kept as that cosine and sine
 * (limits are told by them too), its arctangent taken only when the value is read. The values, and the frames
 * the sweep made, go to the engine once at the end ({@link KinematicTree#writeChainFrames}).
 * {@link Fabrik} uses it where the chain qualifies ({@link #fits}); where no limit binds, the
 * general pass gives the same angles by {@link ExactTurn}, a joint at a time through the engine.
 * One per {@link Fabrik}; allocation-free once grown.
 */
public final class HingeChainFabrik extends ChainPass {
    /**
     * Per joint, made when the structure changes: its axis, {@code u × t} and {@code t⊥} for its
     * link t (to the next joint, or the tip), and the link itself (three each); its link's
     * length; whether it wraps (continuous), and its limits with their cosines and sines.
     */
    private double[] axes = new double[0];
    /** Per joint: 1, 2, 3 for an axis along +x, +y, +z, the negatives for −x, −y, −z, 0 for any other. */
    private int[] axisKinds = new int[0];
    private double[] across = new double[0];
    private double[] perpendicular = new double[0];
    private double[] links = new double[0];
    private double[] lengths = new double[0];
    private boolean[] wraps = new boolean[0];
    /**
     * Per joint, {@value #LIMIT_STRIDE} numbers: the cosine and sine of its lower limit, of its
     * upper, of their middle, and the cosine of half the range.
     */
    private double[] limits = new double[0];
    private static final int LIMIT_STRIDE = 7;
    /** Per joint: the cosine and sine of the angle this pass set last. */
    private double[] cosines = new double[0];
    private double[] sines = new double[0];
    private double[] points = new double[0];

    /** A serial chain of revolute joints on translation-only origins, a translation-only tip. */
    @Override
    boolean structureFits(KinematicTree chain) {
        for (int j = 0; j < chain.size(); j++) {
            byte type = chain.type(j);
            if (type != KinematicTree.REVOLUTE && type != KinematicTree.CONTINUOUS
                    || !chain.originIsTranslationOnly(j)) {
                return false;
            }
            // The angle is made from its cosine and sine, in (−π, π]: limits beyond a half turn
            // either way (a joint that may turn twice round) take the general pass.
            if (type == KinematicTree.REVOLUTE && (chain.minimum(j) < -Math.PI || chain.maximum(j) > Math.PI)) {
                return false;
            }
        }
        return true;
    }

    @Override
    int fit(KinematicTree chain) {
        int n = chain.size();
        axes = new double[3 * n];
        axisKinds = new int[n];
        across = new double[3 * n];
        perpendicular = new double[3 * n];
        links = new double[3 * n];
        lengths = new double[n];
        wraps = new boolean[n];
        limits = new double[LIMIT_STRIDE * n];
        cosines = new double[n];
        sines = new double[n];
        points = new double[3 * (n + 1)];
        for (int j = 0; j < n; j++) {
            double ux = chain.axis(j, 0);
            double uy = chain.axis(j, 1);
            double uz = chain.axis(j, 2);
            double tx = j + 1 < n ? chain.originTranslation(j + 1, 0) : chain.tipTranslation(0, 0);
            double ty = j + 1 < n ? chain.originTranslation(j + 1, 1) : chain.tipTranslation(0, 1);
            double tz = j + 1 < n ? chain.originTranslation(j + 1, 2) : chain.tipTranslation(0, 2);
            double along = ux * tx + uy * ty + uz * tz;
            int o = 3 * j;
            axisKinds[j] = axisKind(ux, uy, uz);
            axes[o] = ux;
            axes[o + 1] = uy;
            axes[o + 2] = uz;
            across[o] = uy * tz - uz * ty;
            across[o + 1] = uz * tx - ux * tz;
            across[o + 2] = ux * ty - uy * tx;
            perpendicular[o] = tx - along * ux;
            perpendicular[o + 1] = ty - along * uy;
            perpendicular[o + 2] = tz - along * uz;
            links[o] = tx;
            links[o + 1] = ty;
            links[o + 2] = tz;
            lengths[j] = Math.sqrt(tx * tx + ty * ty + tz * tz);
            wraps[j] = chain.type(j) == KinematicTree.CONTINUOUS;
            double low = chain.minimum(j);
            double high = chain.maximum(j);
            int l = LIMIT_STRIDE * j;
            limits[l] = Math.cos(low);
            limits[l + 1] = Math.sin(low);
            limits[l + 2] = Math.cos(high);
            limits[l + 3] = Math.sin(high);
            limits[l + 4] = Math.cos((low + high) / 2);
            limits[l + 5] = Math.sin((low + high) / 2);
            limits[l + 6] = Math.cos((high - low) / 2);
        }
        return n;
    }

    /** One pass toward {@code aim} (x, y, z): the chain's values and frames set once, at the end. */
    void pass(KinematicTree chain, double ax, double ay, double az) {
        int n = chain.size();
        double[] left = left(chain);
        // As this pass left the chain: its values, and the joints where the frames it handed over
        // put them; otherwise asked for.
        double[] from = left;
        int stride = KinematicTree.FRAME_STRIDE;
        int offset = 9;
        if (left == null) {
            from = points;
            stride = 3;
            offset = 0;
            chain.update();
            for (int j = 0; j < n; j++) {
                for (int c = 0; c < 3; c++) {
                    points[3 * j + c] = chain.position(j, c);
                }
                cosines[j] = Math.cos(chain.value(j));
                sines[j] = Math.sin(chain.value(j));
            }
        }
        double[] out = free(chain);
        double px = from[offset];
        double py = from[offset + 1];
        double pz = from[offset + 2];
        BackwardSweep.sweep(from, stride, offset, lengths, n, ax, ay, az, points);
        // Forward: the frame F of each joint (its parent's child frame, rows), its position p.
        double f00 = 1, f01 = 0, f02 = 0, f10 = 0, f11 = 1, f12 = 0, f20 = 0, f21 = 0, f22 = 1;
        for (int j = 0; j < n; j++) {
            int o = 3 * j;
            double wx = points[o + 3] - px;
            double wy = points[o + 4] - py;
            double wz = points[o + 5] - pz;
            // Where the next point is, in the joint's frame: l = Fᵀ w.
            double lx = f00 * wx + f10 * wy + f20 * wz;
            double ly = f01 * wx + f11 * wy + f21 * wz;
            double lz = f02 * wx + f12 * wy + f22 * wz;
            double sine = across[o] * lx + across[o + 1] * ly + across[o + 2] * lz;
            double cosine = perpendicular[o] * lx + perpendicular[o + 1] * ly + perpendicular[o + 2] * lz;
            double norm2 = sine * sine + cosine * cosine;
            // The angle is kept as its cosine and sine: the engine makes it when it is read.
            double c;
            double s;
            if (norm2 > BackwardSweep.TINY_SQUARE) {
                double inverse = Math.sqrt(norm2) * (1 / norm2);
                c = cosine * inverse;
                s = sine * inverse;
                int l = LIMIT_STRIDE * j;
                // Within [low, high] when cos(θ − middle) ≥ cos(half the range).
                if (!wraps[j] && c * limits[l + 4] + s * limits[l + 5] < limits[l + 6]) {
                    // Outside: the limit the short way round from where the joint is meets first, as
                    // the general pass's clamp of the shortest turn does, so that a hinge at a limit
                    // stays on its side however the target swings behind it: sin(θ − now) tells the
                    // way (a half turn counts as the positive way, as (−π, π] does).
                    double toward = s * cosines[j] - c * sines[j];
                    boolean low = toward < 0 || toward == 0 && c * cosines[j] + s * sines[j] > 0;
                    c = limits[low ? l : l + 2];
                    s = limits[low ? l + 1 : l + 3];
                }
            } else {
                // Nothing to point at (the next point on the axis, or on the joint): the angle stays.
                c = cosines[j];
                s = sines[j];
            }
            cosines[j] = c;
            sines[j] = s;
            // F ← F · R(u, angle): about a coordinate axis two columns turn (as the engine's frames
            // do); about any other, Rodrigues, R = c I + s [u]× + (1 − c) u uᵀ.
            int kind = axisKinds[j];
            double turned = kind < 0 ? -s : s;
            if (kind == 3 || kind == -3) {
                double a0 = f00, a1 = f10, a2 = f20;
                f00 = c * a0 + turned * f01; f10 = c * a1 + turned * f11; f20 = c * a2 + turned * f21;
                f01 = c * f01 - turned * a0; f11 = c * f11 - turned * a1; f21 = c * f21 - turned * a2;
            } else if (kind == 2 || kind == -2) {
                double a0 = f00, a1 = f10, a2 = f20;
                f00 = c * a0 - turned * f02; f10 = c * a1 - turned * f12; f20 = c * a2 - turned * f22;
                f02 = c * f02 + turned * a0; f12 = c * f12 + turned * a1; f22 = c * f22 + turned * a2;
            } else if (kind == 1 || kind == -1) {
                double a0 = f01, a1 = f11, a2 = f21;
                f01 = c * a0 + turned * f02; f11 = c * a1 + turned * f12; f21 = c * a2 + turned * f22;
                f02 = c * f02 - turned * a0; f12 = c * f12 - turned * a1; f22 = c * f22 - turned * a2;
            } else {
                double ux = axes[o];
                double uy = axes[o + 1];
                double uz = axes[o + 2];
                double k = 1 - c;
                double r00 = c + k * ux * ux, r01 = k * ux * uy - s * uz, r02 = k * ux * uz + s * uy;
                double r10 = k * ux * uy + s * uz, r11 = c + k * uy * uy, r12 = k * uy * uz - s * ux;
                double r20 = k * ux * uz - s * uy, r21 = k * uy * uz + s * ux, r22 = c + k * uz * uz;
                double g00 = f00 * r00 + f01 * r10 + f02 * r20, g01 = f00 * r01 + f01 * r11 + f02 * r21;
                double g02 = f00 * r02 + f01 * r12 + f02 * r22;
                double g10 = f10 * r00 + f11 * r10 + f12 * r20, g11 = f10 * r01 + f11 * r11 + f12 * r21;
                double g12 = f10 * r02 + f11 * r12 + f12 * r22;
                double g20 = f20 * r00 + f21 * r10 + f22 * r20, g21 = f20 * r01 + f21 * r11 + f22 * r21;
                double g22 = f20 * r02 + f21 * r12 + f22 * r22;
                f00 = g00; f01 = g01; f02 = g02; f10 = g10; f11 = g11; f12 = g12; f20 = g20; f21 = g21; f22 = g22;
            }
            int fo = KinematicTree.FRAME_STRIDE * j;
            out[fo] = f00; out[fo + 1] = f01; out[fo + 2] = f02;
            out[fo + 3] = f10; out[fo + 4] = f11; out[fo + 5] = f12;
            out[fo + 6] = f20; out[fo + 7] = f21; out[fo + 8] = f22;
            out[fo + 9] = px;
            out[fo + 10] = py;
            out[fo + 11] = pz;
            out[fo + 12] = c;
            out[fo + 13] = s;
            double tx = links[o];
            double ty = links[o + 1];
            double tz = links[o + 2];
            px += f00 * tx + f01 * ty + f02 * tz;
            py += f10 * tx + f11 * ty + f12 * tz;
            pz += f20 * tx + f21 * ty + f22 * tz;
        }
        // Each angle within its limits by construction (and the engine clamps the last ulp). And the sweep
        // has every frame: hand them over rather than have them computed again.
        handOver(chain, out, n, px, py, pz);
    }

    private static int axisKind(double x, double y, double z) {
        if (y == 0 && z == 0 && Math.abs(x) == 1) {
            return x > 0 ? 1 : -1;
        }
        if (x == 0 && z == 0 && Math.abs(y) == 1) {
            return y > 0 ? 2 : -2;
        }
        if (x == 0 && y == 0 && Math.abs(z) == 1) {
            return z > 0 ? 3 : -3;
        }
        return 0;
    }

}
