package io.github.iksolver.testing;

import java.nio.file.Path;
import java.util.Locale;

/**
 * Arms written as URDF from their published Denavit-Hartenberg tables (standard convention:
 * joint {@code i} turns about z by θᵢ, then the link moves dᵢ along z and aᵢ along x and twists
 * αᵢ about x), for the closed forms' tests: our own files of the published geometry.
 */
public final class DhArms {
    /** The UR5, UR10, UR3 and UR5e tables as Universal Robots publishes them: d, a and α (metres, radians). */
    public static final double[][] UR5 = {{0.089159, 0, 0, 0.10915, 0.09465, 0.0823},
        {0, -0.425, -0.39225, 0, 0, 0}, {Math.PI / 2, 0, 0, Math.PI / 2, -Math.PI / 2, 0}};
    public static final double[][] UR10 = {{0.1273, 0, 0, 0.163941, 0.1157, 0.0922},
        {0, -0.612, -0.5723, 0, 0, 0}, {Math.PI / 2, 0, 0, Math.PI / 2, -Math.PI / 2, 0}};
    public static final double[][] UR3 = {{0.1519, 0, 0, 0.11235, 0.08535, 0.0819},
        {0, -0.24365, -0.21325, 0, 0, 0}, {Math.PI / 2, 0, 0, Math.PI / 2, -Math.PI / 2, 0}};
    public static final double[][] UR5E = {{0.1625, 0, 0, 0.1333, 0.0997, 0.0996},
        {0, -0.425, -0.3922, 0, 0, 0}, {Math.PI / 2, 0, 0, Math.PI / 2, -Math.PI / 2, 0}};
    /** The Puma 560's table (in the standard convention, as Corke's toolbox gives it): a spherical wrist. */
    public static final double[][] PUMA560 = {{0, 0, 0.15005, 0.4318, 0, 0}, {0, 0.4318, 0.0203, 0, 0, 0},
        {Math.PI / 2, 0, -Math.PI / 2, Math.PI / 2, -Math.PI / 2, 0}};
    /** ABB's IRB 140 (its published table): a spherical wrist with a shoulder offset and a tool flange. */
    public static final double[][] IRB140 = {{0.352, 0, 0, 0.380, 0, 0.065}, {0.070, 0.360, 0, 0, 0, 0},
        {-Math.PI / 2, 0, -Math.PI / 2, Math.PI / 2, -Math.PI / 2, 0}};

    private DhArms() {
    }

    /** Writes the arm of a table ({@code {d, a, α}}) to {@code folder/name}: links base, link1..link6, tool0. */
    public static Path write(Path folder, String name, double[][] table, double limit) {
        StringBuilder body = new StringBuilder(UrdfText.links("base", "link1", "link2", "link3", "link4", "link5",
                "link6", "tool0"));
        String parent = "base";
        double[] previous = {0, 0, 0};
        for (int i = 0; i < 6; i++) {
            String child = "link" + (i + 1);
            body.append(UrdfText.joint("joint" + (i + 1), "revolute", parent, child, origin(previous)
                    + UrdfText.axis(0, 0, 1) + UrdfText.limit(-limit, limit)));
            previous = new double[] {table[0][i], table[1][i], table[2][i]};
            parent = child;
        }
        body.append(UrdfText.joint("tool", "fixed", parent, "tool0", origin(previous)));
        return UrdfText.write(folder, name, body.toString());
    }

    /** The fixed transform a DH link leaves: d along z, then a along x, then α about x. */
    private static String origin(double[] dhLink) {
        return String.format(Locale.ROOT, "<origin xyz=\"%s 0 %s\" rpy=\"%s 0 0\"/>", dhLink[1], dhLink[0],
                dhLink[2]);
    }
}
