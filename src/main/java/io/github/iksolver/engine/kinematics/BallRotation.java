package io.github.iksolver.engine.kinematics;

/**
 * The rotation of a ball joint, kept as a rotation vector {@code r} (axis times angle, radians,
 * in the joint's frame; {@code |r| <= π}): its rotation matrix, the left Jacobian that turns a
 * change of {@code r} into an angular velocity (so that the engine's Jacobian of a ball joint is
 * exact for the additive steps every solver takes), the rotation vector of a matrix, and the
 * projection onto a joint's limits.
 *
 * <p>Limits are a swing-twist decomposition about the bone's own axis, +X of the joint's frame:
 * {@code R = swing · twist}, the twist a turn about +X by τ, the swing a turn about an axis
 * across +X whose rotation vector {@code (0, s_y, s_z)} must lie in the ellipse
 * {@code (s_z / swingY)² + (s_y / swingZ)² <= 1} (the bone tilting toward ±Y by at most
 * {@code swingY}, toward ±Z by at most {@code swingZ}), and τ within {@code [twistMin, twistMax]}.
 * A rotation outside is moved to the nearest allowed one: the twist clamped, the swing vector to
 * the ellipse's nearest point. Row-major 3 × 3 matrices throughout; stateless.
 */
public final class BallRotation {
    private BallRotation() {
    }

    /** Writes {@code exp([r]×)} (Rodrigues) into {@code out} at {@code o}. */
    public static void matrix(double rx, double ry, double rz, double[] out, int o) {
        double angle = Math.sqrt(rx * rx + ry * ry + rz * rz);
        double a;
        double b;
        if (angle < 1e-4) {
            double a2 = angle * angle;
            a = 1 - a2 / 6;
            b = 0.5 - a2 / 24;
        } else {
            a = Math.sin(angle) / angle;
            b = (1 - Math.cos(angle)) / (angle * angle);
        }
        out[o] = 1 - b * (ry * ry + rz * rz);
        out[o + 1] = -a * rz + b * rx * ry;
        out[o + 2] = a * ry + b * rx * rz;
        out[o + 3] = a * rz + b * rx * ry;
        out[o + 4] = 1 - b * (rx * rx + rz * rz);
        out[o + 5] = -a * rx + b * ry * rz;
        out[o + 6] = -a * ry + b * rx * rz;
        out[o + 7] = a * rx + b * ry * rz;
        out[o + 8] = 1 - b * (rx * rx + ry * ry);
    }

    /**
     * {@link #matrix}, and the left Jacobian {@code J = I + (1 − cos θ)/θ² [r]× + (θ − sin θ)/θ³ [r]×²}
     * (the angular velocity, in the joint's frame, of {@code exp([r]×)} as r changes is {@code J ṙ}),
     * with one sine and cosine for both: a ball's frame needs both.
     */
    static void matrixAndJacobian(double rx, double ry, double rz, double[] rotation, double[] jacobian) {
        double angle2 = rx * rx + ry * ry + rz * rz;
        double angle = Math.sqrt(angle2);
        double a;
        double b;
        double c;
        if (angle < 1e-4) {
            a = 1 - angle2 / 6;
            b = 0.5 - angle2 / 24;
            c = 1.0 / 6 - angle2 / 120;
        } else {
            double sine = Math.sin(angle);
            a = sine / angle;
            b = (1 - Math.cos(angle)) / angle2;
            c = (angle - sine) / (angle2 * angle);
        }
        rotation[0] = 1 - b * (ry * ry + rz * rz);
        rotation[1] = -a * rz + b * rx * ry;
        rotation[2] = a * ry + b * rx * rz;
        rotation[3] = a * rz + b * rx * ry;
        rotation[4] = 1 - b * (rx * rx + rz * rz);
        rotation[5] = -a * rx + b * ry * rz;
        rotation[6] = -a * ry + b * rx * rz;
        rotation[7] = a * rx + b * ry * rz;
        rotation[8] = 1 - b * (rx * rx + ry * ry);
        jacobian[0] = 1 + c * (rx * rx - angle2);
        jacobian[1] = -b * rz + c * rx * ry;
        jacobian[2] = b * ry + c * rx * rz;
        jacobian[3] = b * rz + c * rx * ry;
        jacobian[4] = 1 + c * (ry * ry - angle2);
        jacobian[5] = -b * rx + c * ry * rz;
        jacobian[6] = -b * ry + c * rx * rz;
        jacobian[7] = b * rx + c * ry * rz;
        jacobian[8] = 1 + c * (rz * rz - angle2);
    }

    /** Writes Rodrigues' rotation by {@code angle} about the unit axis {@code (ax, ay, az)} into {@code out}. */
    public static void axisAngle(double ax, double ay, double az, double angle, double[] out) {
        matrix(ax * angle, ay * angle, az * angle, out, 0);
    }

    /** {@code out = a · b}, 3 × 3; {@code out} must be neither. */
    public static void multiply(double[] a, double[] b, double[] out) {
        for (int row = 0; row < 3; row++) {
            for (int column = 0; column < 3; column++) {
                out[3 * row + column] = a[3 * row] * b[column] + a[3 * row + 1] * b[3 + column]
                        + a[3 * row + 2] * b[6 + column];
            }
        }
    }

    /**
     * The rotation vector of the rotation matrix {@code m} into {@code out} at {@code o}; {@code q} is scratch for four
     * values.
     */
    public static void fromMatrix(double[] m, double[] out, int o, double[] q) {
        Orientations.quaternion(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], q);
        fromQuaternion(q[0], q[1], q[2], q[3], out, o);
    }

    /**
     * The rotation vector of the rotation with quaternion {@code (w, x, y, z)} into {@code out},
     * times {@code scale}; returns its angle, in {@code [0, π]}. The quaternion need not be unit
     * (nor anything but nonzero): the angle and the axis do not depend on its length, so a caller
     * may skip normalising it.
     */
    public static double fromQuaternion(double w, double x, double y, double z, double[] out, int o, double scale) {
        if (w < 0) {
            w = -w;
            x = -x;
            y = -y;
            z = -z;
        }
        double s = Math.sqrt(x * x + y * y + z * z);
        // Near the identity, 2 atan(s / w) / s is 2 / w to within (s / w)² / 3.
        double factor = s == 0 ? 0 : s <= 1e-12 * w ? 2 / w : 2 * Arctangent.atan2(s, w) / s;
        out[o] = scale * factor * x;
        out[o + 1] = scale * factor * y;
        out[o + 2] = scale * factor * z;
        return factor * s;
    }

    /** {@link #fromQuaternion(double, double, double, double, double[], int, double)}, unscaled. */
    public static void fromQuaternion(double w, double x, double y, double z, double[] out, int o) {
        fromQuaternion(w, x, y, z, out, o, 1);
    }

    /**
     * Moves the rotation vector at {@code r[o..o+2]} onto the nearest rotation within the limits
     * (radians; {@code swingY = swingZ = π} and twist {@code [-π, π]} leave every rotation) and to
     * an angle of at most π; returns whether it changed.
     */
    public static boolean project(double[] r, int o, double swingY, double swingZ, double twistMin, double twistMax) {
        double rx = r[o];
        double ry = r[o + 1];
        double rz = r[o + 2];
        double angle = Math.sqrt(rx * rx + ry * ry + rz * rz);
        // The unit quaternion of r.
        double half = angle / 2;
        double sine = angle < 1e-12 ? 0.5 : Math.sin(half) / angle;
        double w = Math.cos(half);
        double x = rx * sine;
        double y = ry * sine;
        double z = rz * sine;
        // Twist about +X: (w, x, 0, 0) normalised; swing = q · twist⁻¹.
        double twistNorm = Math.sqrt(w * w + x * x);
        double tw;
        double tx;
        if (twistNorm < 1e-12) {
            tw = 1;
            tx = 0;
        } else {
            tw = w / twistNorm;
            tx = x / twistNorm;
        }
        double twist = 2 * Arctangent.atan2(tx, tw);
        if (twist > Math.PI) {
            twist -= 2 * Math.PI;
        } else if (twist <= -Math.PI) {
            twist += 2 * Math.PI;
        }
        // swing = q · conj(twist) = (w, x, y, z) · (tw, -tx, 0, 0)
        double sw = w * tw + x * tx;
        double sy = y * tw - z * tx;
        double sz = z * tw + y * tx;
        // (sx is 0 by construction.) The swing's rotation vector (0, vy, vz).
        if (sw < 0) {
            sw = -sw;
            sy = -sy;
            sz = -sz;
        }
        double sn = Math.sqrt(sy * sy + sz * sz);
        double swingAngle = 2 * Arctangent.atan2(sn, sw);
        double vy = sn < 1e-15 ? 0 : swingAngle * sy / sn;
        double vz = sn < 1e-15 ? 0 : swingAngle * sz / sn;
        boolean changed = false;
        double clampedTwist = Math.max(twistMin, Math.min(twistMax, twist));
        if (clampedTwist != twist) {
            changed = true;
            twist = clampedTwist;
        }
        // Ellipse: (vz / swingY)² + (vy / swingZ)² <= 1.
        double a = swingY;
        double b = swingZ;
        double e = (vz / a) * (vz / a) + (vy / b) * (vy / b);
        if (e > 1) {
            double[] nearest = nearestOnEllipse(a, b, vz, vy);
            vz = nearest[0];
            vy = nearest[1];
            changed = true;
        }
        if (!changed && angle <= Math.PI) {
            return false;
        }
        // Recompose q = swing · twist.
        double vn = Math.sqrt(vy * vy + vz * vz);
        double qsw = Math.cos(vn / 2);
        double qss = vn < 1e-15 ? 0.5 : Math.sin(vn / 2) / vn;
        double qsy = vy * qss;
        double qsz = vz * qss;
        double qtw = Math.cos(twist / 2);
        double qtx = Math.sin(twist / 2);
        // (qsw, 0, qsy, qsz) · (qtw, qtx, 0, 0)
        double nw = qsw * qtw;
        double nx = qsw * qtx;
        double ny = qsy * qtw + qsz * qtx;
        double nz = qsz * qtw - qsy * qtx;
        fromQuaternion(nw, nx, ny, nz, r, o);
        return true;
    }

    /** The nearest point of the ellipse {@code (u/a)² + (v/b)² = 1} to {@code (u, v)} outside it (Eberly's root). */
    static double[] nearestOnEllipse(double a, double b, double u, double v) {
        if (a == b) {
            double scale = a / Math.sqrt(u * u + v * v);
            return new double[] {u * scale, v * scale};
        }
        double au = Math.abs(u);
        double av = Math.abs(v);
        // F(t) = (a·au / (t + a²))² + (b·av / (t + b²))² − 1 falls from F(0) > 0 to below 0 by tMax.
        double low = 0;
        double high = Math.max(a * au, b * av) + Math.max(a * a, b * b);
        for (int i = 0; i < 100; i++) {
            double t = (low + high) / 2;
            double p = a * au / (t + a * a);
            double q = b * av / (t + b * b);
            if (p * p + q * q > 1) {
                low = t;
            } else {
                high = t;
            }
        }
        double t = (low + high) / 2;
        double x = a * a * au / (t + a * a);
        double y = b * b * av / (t + b * b);
        return new double[] {Math.copySign(x, u), Math.copySign(y, v)};
    }
}
