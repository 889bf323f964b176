package io.github.iksolver.ik;

/**
 * FABRIK's fast pass for the animation case: a chain of the manual's bones, every joint a ball
 * joint in a circular cone, one position goal at its end. The pass works on the bones' points and
 * directions, as FABRIK was written: backward, each point at its bone's length from the one after
 * it; forward, each bone's direction taken in its parent's frame, brought into its cone by
 * rescaling (no angle is computed), its rotation the shortest turn from +X to that direction
 * (half-way quaternions, no trigonometry) times the twist it had, clamped; the values are set
 * once at the end. {@link Fabrik} uses it where the chain qualifies ({@link #fits}) and does the
 * general pass otherwise. One per {@link Fabrik}; allocation-free once grown.
 */
final class BallChainFabrik {
    private double[] points = new double[0];
    private double[] lengths = new double[0];
    private double[] values = new double[0];
    private long fitted = -1;
    /** Per bone: its cone's cosine and sine, made when the structure (or a limit) changes. */
    private double[] coneCosine = new double[0];
    private double[] coneSine = new double[0];
    /**
     * Per bone: the twist (w, x about +X) of the rotation this pass set last, and the chain's
     * revision just after, so that the next pass finds the twists without trigonometry while
     * nothing else changed the values.
     */
    private double[] twists = new double[0];
    private long twistsRevision = -1;
    /** Each bone's frame before and after its rotation, as the forward sweep leaves them, with its centre and its angle's sine and cosine. */
    private double[] frames = new double[0];
    private boolean fits;
    private KinematicChain fittedChain;

    /** Whether the chain is one this pass serves: a serial chain of ball joints on the manual's bones, circular cones, an untwisted tip. */
    boolean fits(KinematicChain chain, TargetSet goals) {
        if (goals.count() != 1 || goals.get(0).hasOrientation || !goals.get(0).hasPosition || goals.get(0).effector != 0) {
            return false;
        }
        if (chain != fittedChain || chain.structureRevision() != fitted) {
            fittedChain = chain;
            fitted = chain.structureRevision();
            fits = structureFits(chain);
            twistsRevision = -1;
            if (fits) {
                int bones = chain.size() / 3;
                coneCosine = new double[bones];
                coneSine = new double[bones];
                for (int i = 0; i < bones; i++) {
                    coneCosine[i] = Math.cos(chain.ballLimit(3 * i, 0));
                    coneSine[i] = Math.sin(chain.ballLimit(3 * i, 0));
                }
            }
        }
        return fits;
    }

    private static boolean structureFits(KinematicChain chain) {
        int n = chain.size();
        if (n == 0 || n % 3 != 0 || !chain.isSerial() || chain.effectorCount() != 1 || !chain.tipIsTranslationOnly(0)
                || chain.tipTranslation(0, 1) != 0 || chain.tipTranslation(0, 2) != 0) {
            return false;
        }
        for (int first = 0; first < n; first += 3) {
            if (chain.type(first) != KinematicChain.BALL || !chain.originIsTranslationOnly(first)
                    || chain.ballLimit(first, 0) != chain.ballLimit(first, 1)) {
                return false;
            }
            if (first > 0 && (chain.originTranslation(first, 1) != 0 || chain.originTranslation(first, 2) != 0)) {
                return false;
            }
        }
        return true;
    }

    /** One pass toward {@code aim} (x, y, z); sets the chain's values once. */
    void pass(KinematicChain chain, double ax, double ay, double az) {
        int n = chain.size();
        int bones = n / 3;
        if (points.length < 3 * (bones + 1)) {
            points = new double[3 * (bones + 1)];
            lengths = new double[bones];
        }
        if (values.length < n) {
            values = new double[n];
            frames = new double[(18 + 5) * bones];
            twists = new double[2 * bones];
            twistsRevision = -1;
        }
        boolean knownTwists = twistsRevision == chain.revision();
        chain.update();
        chain.copyValuesTo(values);
        for (int i = 0; i < bones; i++) {
            for (int c = 0; c < 3; c++) {
                points[3 * i + c] = chain.position(3 * i, c);
            }
            lengths[i] = i + 1 < bones ? chain.originTranslation(3 * (i + 1), 0) : chain.tipTranslation(0, 0);
        }
        double bx = points[0];
        double by = points[1];
        double bz = points[2];
        // Backward: the end at the aim, each point at its bone's length from the next one.
        double nx = ax;
        double ny = ay;
        double nz = az;
        points[3 * bones] = ax;
        points[3 * bones + 1] = ay;
        points[3 * bones + 2] = az;
        for (int i = bones - 1; i >= 0; i--) {
            int o = 3 * i;
            double dx = points[o] - nx;
            double dy = points[o + 1] - ny;
            double dz = points[o + 2] - nz;
            double d = Math.sqrt(dx * dx + dy * dy + dz * dz);
            double s = d > 0 ? lengths[i] / d : 0;
            nx += s * dx;
            ny += s * dy;
            nz += s * dz;
            points[o] = nx;
            points[o + 1] = ny;
            points[o + 2] = nz;
        }
        // Forward: from the base, each bone pointed at the next point, within its cone, in its parent's frame.
        double f00 = 1, f01 = 0, f02 = 0, f10 = 0, f11 = 1, f12 = 0, f20 = 0, f21 = 0, f22 = 1;
        double px = bx;
        double py = by;
        double pz = bz;
        for (int i = 0; i < bones; i++) {
            int first = 3 * i;
            int next = 3 * (i + 1);
            double wx = points[next] - px;
            double wy = points[next + 1] - py;
            double wz = points[next + 2] - pz;
            // The direction in the parent's frame: Fᵀ w.
            double lx = f00 * wx + f10 * wy + f20 * wz;
            double ly = f01 * wx + f11 * wy + f21 * wz;
            double lz = f02 * wx + f12 * wy + f22 * wz;
            double norm = Math.sqrt(lx * lx + ly * ly + lz * lz);
            if (norm > 0) {
                lx /= norm;
                ly /= norm;
                lz /= norm;
            } else {
                lx = 1;
                ly = 0;
                lz = 0;
            }
            if (chain.ballLimit(first, 0) < Math.PI) {
                double cos = coneCosine[i];
                if (lx < cos) {
                    double across = Math.sqrt(ly * ly + lz * lz);
                    double sin = coneSine[i];
                    if (across > 0) {
                        ly *= sin / across;
                        lz *= sin / across;
                    } else {
                        ly = sin;
                        lz = 0;
                    }
                    lx = cos;
                }
            }
            // The shortest turn from +X to l: the half-way quaternion (1 + lx, 0, −lz, ly), normalised.
            double sw = 1 + lx;
            double sy = -lz;
            double sz = ly;
            double sn = Math.sqrt(sw * sw + sy * sy + sz * sz);
            if (sn < 1e-12) {
                // Straight back: a half turn about Z.
                sw = 0;
                sy = 0;
                sz = 1;
            } else {
                sw /= sn;
                sy /= sn;
                sz /= sn;
            }
            // The twist it had, within its range.
            double tw;
            double tx;
            if (knownTwists) {
                tw = twists[2 * i];
                tx = twists[2 * i + 1];
            } else {
                double rx = values[first];
                double ry = values[first + 1];
                double rz = values[first + 2];
                double angle = Math.sqrt(rx * rx + ry * ry + rz * rz);
                double qw = Math.cos(angle / 2);
                double qx = angle > 0 ? Math.sin(angle / 2) * rx / angle : 0;
                double tn = Math.sqrt(qw * qw + qx * qx);
                if (tn < 1e-12) {
                    tw = 1;
                    tx = 0;
                } else {
                    tw = qw / tn;
                    tx = qx / tn;
                }
            }
            double twistMin = chain.ballLimit(first, 2);
            double twistMax = chain.ballLimit(first, 3);
            if (twistMin > -Math.PI || twistMax < Math.PI) {
                double twist = Math.max(twistMin, Math.min(twistMax, 2 * Math.atan2(tx, tw)));
                tw = Math.cos(twist / 2);
                tx = Math.sin(twist / 2);
            }
            twists[2 * i] = tw;
            twists[2 * i + 1] = tx;
            // q = swing · twist = (sw, 0, sy, sz) · (tw, tx, 0, 0)
            double w = sw * tw;
            double x = sw * tx;
            double y = sy * tw + sz * tx;
            double z = sz * tw - sy * tx;
            BallRotation.fromQuaternion(w, x, y, z, values, first);
            // For the engine's frames: before, the centre, and the angle's sine and cosine from the
            // half-angle quaternion (sin θ = 2 s c, cos θ = c² − s²), no trigonometry.
            int fo = 23 * i;
            frames[fo] = f00; frames[fo + 1] = f01; frames[fo + 2] = f02;
            frames[fo + 3] = f10; frames[fo + 4] = f11; frames[fo + 5] = f12;
            frames[fo + 6] = f20; frames[fo + 7] = f21; frames[fo + 8] = f22;
            double half = Math.abs(w);
            double halfSine = Math.sqrt(x * x + y * y + z * z);
            frames[fo + 18] = px;
            frames[fo + 19] = py;
            frames[fo + 20] = pz;
            frames[fo + 21] = 2 * halfSine * half;
            frames[fo + 22] = half * half - halfSine * halfSine;
            // F ← F · R(q)
            double r00 = 1 - 2 * (y * y + z * z), r01 = 2 * (x * y - w * z), r02 = 2 * (x * z + w * y);
            double r10 = 2 * (x * y + w * z), r11 = 1 - 2 * (x * x + z * z), r12 = 2 * (y * z - w * x);
            double r20 = 2 * (x * z - w * y), r21 = 2 * (y * z + w * x), r22 = 1 - 2 * (x * x + y * y);
            double g00 = f00 * r00 + f01 * r10 + f02 * r20, g01 = f00 * r01 + f01 * r11 + f02 * r21;
            double g02 = f00 * r02 + f01 * r12 + f02 * r22;
            double g10 = f10 * r00 + f11 * r10 + f12 * r20, g11 = f10 * r01 + f11 * r11 + f12 * r21;
            double g12 = f10 * r02 + f11 * r12 + f12 * r22;
            double g20 = f20 * r00 + f21 * r10 + f22 * r20, g21 = f20 * r01 + f21 * r11 + f22 * r21;
            double g22 = f20 * r02 + f21 * r12 + f22 * r22;
            f00 = g00; f01 = g01; f02 = g02; f10 = g10; f11 = g11; f12 = g12; f20 = g20; f21 = g21; f22 = g22;
            frames[fo + 9] = f00; frames[fo + 10] = f01; frames[fo + 11] = f02;
            frames[fo + 12] = f10; frames[fo + 13] = f11; frames[fo + 14] = f12;
            frames[fo + 15] = f20; frames[fo + 16] = f21; frames[fo + 17] = f22;
            px += lengths[i] * f00;
            py += lengths[i] * f10;
            pz += lengths[i] * f20;
        }
        // Each cone held by the rescaling, each twist clamped: within the limits by construction.
        chain.setValuesWithinLimits(values);
        // And the sweep has every frame: hand them over rather than have them computed again.
        for (int i = 0; i < bones; i++) {
            int fo = 23 * i;
            System.arraycopy(frames, fo, before, 0, 9);
            System.arraycopy(frames, fo + 9, after, 0, 9);
            chain.writeBallFrame(3 * i, before, after, frames[fo + 18], frames[fo + 19], frames[fo + 20], frames[fo + 21],
                    frames[fo + 22]);
        }
        chain.framesWritten();
        twistsRevision = chain.revision();
    }

    private final double[] before = new double[9];
    private final double[] after = new double[9];
}
