package io.github.iksolver.engine.fabrik;

import io.github.iksolver.engine.kinematics.Arctangent;
import io.github.iksolver.engine.kinematics.KinematicTree;

/**
 * FABRIK's fast pass for the animation case: a chain of the manual's bones, every joint a ball
 * joint in a circular cone, one position goal at its end. The pass works on the bones' points and
 * directions, as FABRIK was written: backward ({@link BackwardSweep}), each point at its bone's
 * length from the one after it; forward, each bone pointed at the next point, brought into its
 * cone about its parent's direction by rescaling (no angle is computed), its frame the shortest
 * turn from its parent's direction times the twist it had (clamped once, then carried). Its value
 * is that rotation's quaternion, of any length, from half-way vectors: no trigonometry. The
 * values and the frames go to the engine once, at the end ({@link KinematicTree#writeChainFrames}),
 * which turns a quaternion into the rotation vector it keeps only if the value is read.
 * {@link Fabrik} uses it where the chain qualifies ({@link #fits}) and does the general pass
 * otherwise. One per {@link Fabrik}; allocation-free once grown.
 */
public final class BallChainFabrik extends ChainPass {
    private double[] points = new double[0];
    /**
     * Per bone, made when the structure (or a limit) changes: its length (to the next ball or the
     * tip); and, four numbers a bone side by side, its cone's cosine (−1 for a ball free to turn
     * any way), squared cosine and sine, and {@code 1 / (1 + cos)} for the turn to the cone's rim.
     */
    private double[] lengths = new double[0];
    private double[] cones = new double[0];
    /**
     * Per bone: the twist about +X of the rotation this pass set last (the half angle's cosine and
     * sine, the angle's cosine and sine; see {@link #twistsFromValues}), carried to the next pass
     * while the chain is as this one left it.
     */
    private double[] twists = new double[0];

    /** A serial chain of ball joints on the manual's bones, circular cones, an untwisted tip. */
    @Override
    boolean structureFits(KinematicTree chain) {
        int n = chain.size();
        if (n % 3 != 0 || chain.tipTranslation(0, 1) != 0 || chain.tipTranslation(0, 2) != 0) {
            return false;
        }
        for (int first = 0; first < n; first += 3) {
            if (chain.type(first) != KinematicTree.BALL || !chain.originIsTranslationOnly(first)
                    || chain.ballLimit(first, 0) != chain.ballLimit(first, 1)) {
                return false;
            }
            if (first > 0 && (chain.originTranslation(first, 1) != 0 || chain.originTranslation(first, 2) != 0)) {
                return false;
            }
        }
        return true;
    }

    @Override
    int fit(KinematicTree chain) {
        int bones = chain.size() / 3;
        lengths = new double[bones];
        cones = new double[4 * bones];
        for (int i = 0; i < bones; i++) {
            double cone = chain.ballLimit(3 * i, 0);
            lengths[i] = i + 1 < bones ? chain.originTranslation(3 * (i + 1), 0) : chain.tipTranslation(0, 0);
            double cos = cone < Math.PI ? Math.cos(cone) : -1;
            cones[4 * i] = cos;
            cones[4 * i + 1] = cos * cos;
            cones[4 * i + 2] = Math.sin(cone);
            cones[4 * i + 3] = 1 / (1 + cos);
        }
        points = new double[3 * (bones + 1)];
        twists = new double[4 * bones];
        return bones;
    }

    /** One pass toward {@code aim} (x, y, z): the chain's values and frames set once, at the end. */
    void pass(KinematicTree chain, double ax, double ay, double az) {
        int bones = chain.size() / 3;
        double[] left = left(chain);
        boolean known = left != null;
        // Where the balls are: as this pass left the chain, the centres in the frames it handed
        // over; otherwise asked for.
        double[] from = left;
        int stride = KinematicTree.FRAME_STRIDE;
        int offset = 9;
        if (!known) {
            from = points;
            stride = 3;
            offset = 0;
            chain.update();
            for (int i = 0; i < bones; i++) {
                for (int c = 0; c < 3; c++) {
                    points[3 * i + c] = chain.position(3 * i, c);
                }
            }
        }
        double[] out = free(chain);
        if (!known) {
            twistsFromValues(chain, bones);
        }
        double px = from[offset];
        double py = from[offset + 1];
        double pz = from[offset + 2];
        BackwardSweep.sweep(from, stride, offset, lengths, bones, ax, ay, az, points);
        // Forward, from the base: each bone pointed at the next point, within its cone about its
        // parent's direction. In the world: the bone's direction b; its frame G = M · F · T, where F
        // is the parent's frame (columns a, fy, fz), T its twist about a, and M the shortest turn
        // from a to b, M v = v − ((b·v) / (1 + a·b)) (a + b) for v across a. The position of the
        // next ball needs b alone, one square root and one division from w, so the frame's other
        // columns follow beside it rather than in its way.
        double ax0 = 1, ax1 = 0, ax2 = 0;
        double fy0 = 0, fy1 = 1, fy2 = 0;
        double fz0 = 0, fz1 = 0, fz2 = 1;
        for (int i = 0; i < bones; i++) {
            int next = 3 * (i + 1);
            double wx = points[next] - px;
            double wy = points[next + 1] - py;
            double wz = points[next + 2] - pz;
            double w2 = wx * wx + wy * wy + wz * wz;
            // w in the parent's frame.
            double lx = ax0 * wx + ax1 * wy + ax2 * wz;
            double ly = fy0 * wx + fy1 * wy + fy2 * wz;
            double lz = fz0 * wx + fz1 * wy + fz2 * wz;
            // The twisted parent frame's other columns, F · T (F's own without a twist, the common case).
            double c = twists[4 * i + 2];
            double sn = twists[4 * i + 3];
            double ty0 = fy0, ty1 = fy1, ty2 = fy2;
            double tz0 = fz0, tz1 = fz1, tz2 = fz2;
            if (sn != 0) {
                ty0 = c * fy0 + sn * fz0; ty1 = c * fy1 + sn * fz1; ty2 = c * fy2 + sn * fz2;
                tz0 = c * fz0 - sn * fy0; tz1 = c * fz1 - sn * fy1; tz2 = c * fz2 - sn * fy2;
            }
            double bx;
            double by;
            double bz;
            // 1 / (1 + a·b), and the swing (sw, 0, sy, sz) in the parent's frame, of any length.
            double turn;
            double sw;
            double sy;
            double sz;
            double cos = cones[4 * i];
            // Outside the cone, lx < cos |w|, told without the square root.
            if (cos > -1 && (cos >= 0 ? lx < 0 || lx * lx < cones[4 * i + 1] * w2
                    : lx < 0 && lx * lx > cones[4 * i + 1] * w2)) {
                // To the rim, no angle computed: (cos, k ly, k lz) with k = sin / √(ly² + lz²).
                double across2 = ly * ly + lz * lz;
                double sin = cones[4 * i + 2];
                double k;
                if (across2 > 0) {
                    k = sin * Math.sqrt(across2) / across2;
                } else {
                    k = 0;
                    ly = sin;
                }
                ly *= across2 > 0 ? k : 1;
                lz *= k;
                bx = cos * ax0 + ly * fy0 + lz * fz0;
                by = cos * ax1 + ly * fy1 + lz * fz1;
                bz = cos * ax2 + ly * fy2 + lz * fz2;
                turn = cones[4 * i + 3];
                sw = 1 + cos;
            } else if (w2 > BackwardSweep.TINY_SQUARE) {
                // √(w²) and 1 / w² side by side, not one after the other.
                double length = Math.sqrt(w2);
                double inverse = length * (1 / w2);
                bx = wx * inverse;
                by = wy * inverse;
                bz = wz * inverse;
                sw = length + lx;
                double along = 1 + lx * inverse;
                // Below, M loses eps / (1 + a·b) to rounding: nearly straight back takes the quaternion.
                turn = along > 1e-4 ? 1 / along : Double.NaN;
            } else {
                // Nowhere to point (the next point on this one): as straight as it can be.
                bx = ax0;
                by = ax1;
                bz = ax2;
                sw = 1;
                ly = 0;
                lz = 0;
                turn = 0.5;
            }
            sy = -lz;
            sz = ly;
            double gy0, gy1, gy2, gz0, gz1, gz2;
            if (turn == turn) {
                double sx0 = ax0 + bx, sx1 = ax1 + by, sx2 = ax2 + bz;
                double ky = (bx * ty0 + by * ty1 + bz * ty2) * turn;
                double kz = (bx * tz0 + by * tz1 + bz * tz2) * turn;
                gy0 = ty0 - ky * sx0; gy1 = ty1 - ky * sx1; gy2 = ty2 - ky * sx2;
                gz0 = tz0 - kz * sx0; gz1 = tz1 - kz * sx1; gz2 = tz2 - kz * sx2;
            } else {
                // Within a degree of straight back: G = F · S · T from the swing's quaternion
                // (sw, 0, sy, sz), exact however close; straight back, a half turn about Z.
                double norm2 = sw * sw + sy * sy + sz * sz;
                if (!(norm2 > 1e-30 * w2)) {
                    sw = 0;
                    sy = 0;
                    sz = 1;
                    norm2 = 1;
                }
                double k2 = 2 / norm2;
                // S's columns in the parent's frame, then S · T's.
                double ex0 = 1 - k2 * (sy * sy + sz * sz), ex1 = k2 * sw * sz, ex2 = -k2 * sw * sy;
                double ey0 = -k2 * sw * sz, ey1 = 1 - k2 * sz * sz, ey2 = k2 * sy * sz;
                double ez0 = k2 * sw * sy, ez1 = k2 * sy * sz, ez2 = 1 - k2 * sy * sy;
                double uy0 = c * ey0 + sn * ez0, uy1 = c * ey1 + sn * ez1, uy2 = c * ey2 + sn * ez2;
                double uz0 = c * ez0 - sn * ey0, uz1 = c * ez1 - sn * ey1, uz2 = c * ez2 - sn * ey2;
                bx = ex0 * ax0 + ex1 * fy0 + ex2 * fz0;
                by = ex0 * ax1 + ex1 * fy1 + ex2 * fz1;
                bz = ex0 * ax2 + ex1 * fy2 + ex2 * fz2;
                gy0 = uy0 * ax0 + uy1 * fy0 + uy2 * fz0;
                gy1 = uy0 * ax1 + uy1 * fy1 + uy2 * fz1;
                gy2 = uy0 * ax2 + uy1 * fy2 + uy2 * fz2;
                gz0 = uz0 * ax0 + uz1 * fy0 + uz2 * fz0;
                gz1 = uz0 * ax1 + uz1 * fy1 + uz2 * fz1;
                gz2 = uz0 * ax2 + uz1 * fy2 + uz2 * fz2;
            }
            // The value, handed over as it is: q = swing · twist = (sw, 0, sy, sz) · (tw, tx, 0, 0), of
            // any length; its rotation vector is made only if it is read.
            double tw = twists[4 * i];
            double tx = twists[4 * i + 1];
            int fo = KinematicTree.FRAME_STRIDE * i;
            out[fo + 12] = sw * tw;
            out[fo + 13] = sw * tx;
            out[fo + 14] = sy * tw + sz * tx;
            out[fo + 15] = sz * tw - sy * tx;
            out[fo] = bx; out[fo + 1] = gy0; out[fo + 2] = gz0;
            out[fo + 3] = by; out[fo + 4] = gy1; out[fo + 5] = gz1;
            out[fo + 6] = bz; out[fo + 7] = gy2; out[fo + 8] = gz2;
            out[fo + 9] = px;
            out[fo + 10] = py;
            out[fo + 11] = pz;
            px += lengths[i] * bx;
            py += lengths[i] * by;
            pz += lengths[i] * bz;
            ax0 = bx; ax1 = by; ax2 = bz;
            fy0 = gy0; fy1 = gy1; fy2 = gy2;
            fz0 = gz0; fz1 = gz1; fz2 = gz2;
        }
        // Each cone held by the rescaling, each twist clamped: within the limits by construction. And
        // the sweep has every frame: hand them over rather than have them computed again.
        handOver(chain, out, bones, px, py, pz);
    }

    /**
     * Each bone's twist about +X (see {@link BallRotation}) from the chain's values, clamped into its
     * range: per bone the half angle's cosine and sine (for the value's quaternion) and the
     * angle's (for the frame).
     */
    private void twistsFromValues(KinematicTree chain, int bones) {
        for (int i = 0; i < bones; i++) {
            int first = 3 * i;
            double rx = chain.value(first);
            double ry = chain.value(first + 1);
            double rz = chain.value(first + 2);
            double angle = Math.sqrt(rx * rx + ry * ry + rz * rz);
            double qw = Math.cos(angle / 2);
            double qx = angle > 0 ? Math.sin(angle / 2) * rx / angle : 0;
            double twist = qw == 0 && qx == 0 ? 0 : 2 * Arctangent.atan2(qx, qw);
            twist = Math.max(chain.ballLimit(first, 2), Math.min(chain.ballLimit(first, 3), twist));
            twists[4 * i] = Math.cos(twist / 2);
            twists[4 * i + 1] = Math.sin(twist / 2);
            twists[4 * i + 2] = Math.cos(twist);
            twists[4 * i + 3] = Math.sin(twist);
        }
    }
}
