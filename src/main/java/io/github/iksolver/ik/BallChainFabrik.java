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
        }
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
            double cone = chain.ballLimit(first, 0);
            if (cone < Math.PI) {
                double cos = Math.cos(cone);
                if (lx < cos) {
                    double across = Math.sqrt(ly * ly + lz * lz);
                    double sin = Math.sin(cone);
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
            double twistMin = chain.ballLimit(first, 2);
            double twistMax = chain.ballLimit(first, 3);
            if (twistMin > -Math.PI || twistMax < Math.PI) {
                double twist = Math.max(twistMin, Math.min(twistMax, 2 * Math.atan2(tx, tw)));
                tw = Math.cos(twist / 2);
                tx = Math.sin(twist / 2);
            }
            // q = swing · twist = (sw, 0, sy, sz) · (tw, tx, 0, 0)
            double w = sw * tw;
            double x = sw * tx;
            double y = sy * tw + sz * tx;
            double z = sz * tw - sy * tx;
            BallRotation.fromQuaternion(w, x, y, z, values, first);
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
            px += lengths[i] * f00;
            py += lengths[i] * f10;
            pz += lengths[i] * f20;
        }
        // Each cone held by the rescaling, each twist clamped: within the limits by construction.
        chain.setValuesWithinLimits(values);
    }
}
