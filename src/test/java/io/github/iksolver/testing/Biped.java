package io.github.iksolver.testing;

import java.nio.file.Path;

import static io.github.iksolver.testing.UrdfText.axis;
import static io.github.iksolver.testing.UrdfText.joint;
import static io.github.iksolver.testing.UrdfText.limit;
import static io.github.iksolver.testing.UrdfText.origin;

/**
 * A small biped with masses, written as URDF: a pelvis of 10 kg; two legs of five joints (hip
 * pitch and roll at ±0.1 m in y, knee 0.4 m below, ankle pitch and roll 0.4 m below that; thigh
 * 3 kg, shin 2 kg at their middles), each foot 0.05 m below its ankle; a waist turning about z
 * 0.1 m up, a torso of 15 kg at 0.3 m, and a left arm of three joints (shoulder pitch and roll at
 * (0, 0.2, 0.5), elbow 0.3 m down; upper arm 2 kg, forearm 1.5 kg) with its hand 0.3 m below the
 * elbow. X forward, z up; 40 kg in all. Tips: left_foot, right_foot, hand.
 */
public final class Biped {
    public static final double MASS = 10 + 2 * (3 + 2) + 15 + 2 + 1.5;

    private Biped() {
    }

    private static String link(String name, double mass, double x, double y, double z) {
        if (mass == 0) {
            return "<link name=\"" + name + "\"/>\n";
        }
        return "<link name=\"" + name + "\"><inertial><origin xyz=\"" + x + " " + y + " " + z + "\"/><mass value=\""
                + mass + "\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>"
                + "</link>\n";
    }

    private static String leg(String side, double y) {
        return link(side + "_hip", 0, 0, 0, 0) + link(side + "_thigh", 3, 0, 0, -0.2)
                + link(side + "_shin", 2, 0, 0, -0.2) + link(side + "_ankle", 0, 0, 0, 0)
                + link(side + "_sole", 0, 0, 0, 0) + link(side + "_foot", 0, 0, 0, 0)
                + joint(side + "_hip_pitch", "revolute", "pelvis", side + "_hip", origin(0, y, 0) + axis(0, 1, 0)
                        + limit(-2, 2))
                + joint(side + "_hip_roll", "revolute", side + "_hip", side + "_thigh", axis(1, 0, 0) + limit(-1, 1))
                + joint(side + "_knee", "revolute", side + "_thigh", side + "_shin", origin(0, 0, -0.4)
                        + axis(0, 1, 0) + limit(0, 2.5))
                + joint(side + "_ankle_pitch", "revolute", side + "_shin", side + "_ankle", origin(0, 0, -0.4)
                        + axis(0, 1, 0) + limit(-1.2, 1.2))
                + joint(side + "_ankle_roll", "revolute", side + "_ankle", side + "_sole", axis(1, 0, 0)
                        + limit(-0.6, 0.6))
                + joint(side + "_sole_fixed", "fixed", side + "_sole", side + "_foot", origin(0, 0, -0.05));
    }

    /** Writes the biped to {@code folder/biped.urdf}. */
    public static Path write(Path folder) {
        String body = link("pelvis", 10, 0, 0, 0) + leg("left", 0.1) + leg("right", -0.1)
                + link("torso", 15, 0, 0, 0.3) + link("shoulder", 0, 0, 0, 0) + link("upper_arm", 2, 0, 0, -0.15)
                + link("forearm", 1.5, 0, 0, -0.15) + link("hand", 0, 0, 0, 0)
                + joint("waist", "revolute", "pelvis", "torso", origin(0, 0, 0.1) + axis(0, 0, 1) + limit(-1, 1))
                + joint("shoulder_pitch", "revolute", "torso", "shoulder", origin(0, 0.2, 0.5) + axis(0, 1, 0)
                        + limit(-3, 3))
                + joint("shoulder_roll", "revolute", "shoulder", "upper_arm", axis(1, 0, 0) + limit(-0.5, 2))
                + joint("elbow", "revolute", "upper_arm", "forearm", origin(0, 0, -0.3) + axis(0, 1, 0)
                        + limit(-2.5, 0))
                + joint("wrist", "fixed", "forearm", "hand", origin(0, 0, -0.3));
        return UrdfText.write(folder, "biped.urdf", body);
    }
}
