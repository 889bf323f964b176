#!/usr/bin/env python3
"""Writes the kinematic tree robots of src/test/resources/robots: a five-finger hand, a two-armed
robot and a humanoid. Kinematics only (no meshes, no inertia), written for iksolver from published
dimensions (cited in each file's comment). Run from the repository root:

    python3 src/test/scripts/tree-robots.py
"""
import math

H = math.pi / 2


class Robot:
    def __init__(self, name, comment):
        self.name, self.comment, self.links, self.joints = name, comment, [], []

    def link(self, name):
        self.links.append(name)
        return name

    def joint(self, name, kind, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0), axis=(0, 0, 1), limits=None):
        self.joints.append((name, kind, parent, child, xyz, rpy, axis, limits))
        return child

    def write(self, path):
        def triple(v):
            return " ".join(repr(round(x, 10)).rstrip("0").rstrip(".") if x != 0 else "0" for x in v)
        out = ['<?xml version="1.0"?>', "<!-- " + self.comment + " -->", '<robot name="%s">' % self.name]
        out += ['  <link name="%s"/>' % l for l in self.links]
        for name, kind, parent, child, xyz, rpy, axis, limits in self.joints:
            out.append('  <joint name="%s" type="%s">' % (name, kind))
            out.append('    <parent link="%s"/>' % parent)
            out.append('    <child link="%s"/>' % child)
            out.append('    <origin xyz="%s" rpy="%s"/>' % (triple(xyz), triple(rpy)))
            if kind != "fixed":
                out.append('    <axis xyz="%s"/>' % triple(axis))
            if limits:
                out.append('    <limit lower="%s" upper="%s" effort="10" velocity="2"/>'
                           % (round(limits[0], 6), round(limits[1], 6)))
            out.append("  </joint>")
        out.append("</robot>")
        with open(path, "w") as f:
            f.write("\n".join(out) + "\n")


def rad(d):
    return math.radians(d)


def hand():
    r = Robot("five_finger_hand",
              "A five-finger hand, kinematics only. Written for iksolver from the Shadow Dexterous Hand's "
              "published dimensions (forearm to palm 0.034 m; palm 0.095 m; phalanges 0.045 / 0.025 / 0.026 m; "
              "thumb 0.038 / 0.032 / 0.0275 m) and joint ranges; the J1/J2 coupling is left out, each joint free. "
              "Z is along the fingers, X across the palm. Tips: ff_tip, mf_tip, rf_tip, lf_tip, th_tip.")
    r.link("forearm")
    r.link("wrist")
    r.joint("WRJ2", "revolute", "forearm", "wrist", (0, -0.01, 0.21301), axis=(0, 1, 0), limits=(rad(-30), rad(10)))
    r.link("palm")
    r.joint("WRJ1", "revolute", "wrist", "palm", (0, 0, 0.034), axis=(1, 0, 0), limits=(rad(-40), rad(28)))
    # Knuckles on the palm: first, middle, ring fingers; the little finger on its metacarpal.
    for prefix, x, z in (("ff", 0.033, 0.095), ("mf", 0.011, 0.099), ("rf", -0.011, 0.095), ("lf", -0.033, 0.08651)):
        knuckle = r.link(prefix + "knuckle")
        r.joint(prefix.upper() + "J4", "revolute", "palm", knuckle, (x, 0, z), axis=(0, -1, 0), limits=(rad(-20), rad(20)))
        proximal = r.link(prefix + "proximal")
        r.joint(prefix.upper() + "J3", "revolute", knuckle, proximal, axis=(1, 0, 0), limits=(rad(-15), rad(90)))
        middle = r.link(prefix + "middle")
        r.joint(prefix.upper() + "J2", "revolute", proximal, middle, (0, 0, 0.045), axis=(1, 0, 0), limits=(0, rad(90)))
        distal = r.link(prefix + "distal")
        r.joint(prefix.upper() + "J1", "revolute", middle, distal, (0, 0, 0.025), axis=(1, 0, 0), limits=(0, rad(90)))
        tip = r.link(prefix + "_tip")
        r.joint(prefix + "_tip_joint", "fixed", distal, tip, (0, 0, 0.026))
    base = r.link("thbase")
    r.joint("THJ5", "revolute", "palm", base, (0.034, -0.0085, 0.029), rpy=(0, math.pi / 4, 0), axis=(0, 0, -1),
            limits=(rad(-60), rad(60)))
    proximal = r.link("thproximal")
    r.joint("THJ4", "revolute", base, proximal, axis=(1, 0, 0), limits=(0, rad(70)))
    hub = r.link("thhub")
    r.joint("THJ3", "revolute", proximal, hub, (0, 0, 0.038), axis=(1, 0, 0), limits=(rad(-12), rad(12)))
    middle = r.link("thmiddle")
    r.joint("THJ2", "revolute", hub, middle, axis=(0, -1, 0), limits=(rad(-30), rad(30)))
    distal = r.link("thdistal")
    r.joint("THJ1", "revolute", middle, distal, (0, 0, 0.032), axis=(1, 0, 0), limits=(rad(-15), rad(90)))
    tip = r.link("th_tip")
    r.joint("th_tip_joint", "fixed", distal, tip, (0, 0, 0.0275))
    return r


PANDA = [  # (xyz, rpy, lower, upper) of Franka's joints 1-7, from its published DH parameters
    ((0, 0, 0.333), (0, 0, 0), -2.8973, 2.8973),
    ((0, 0, 0), (-H, 0, 0), -1.7628, 1.7628),
    ((0, -0.316, 0), (H, 0, 0), -2.8973, 2.8973),
    ((0.0825, 0, 0), (H, 0, 0), -3.0718, -0.0698),
    ((-0.0825, 0.384, 0), (-H, 0, 0), -2.8973, 2.8973),
    ((0, 0, 0), (H, 0, 0), -0.0175, 3.7525),
    ((0.088, 0, 0), (H, 0, 0), -2.8973, 2.8973),
]


def arm(r, side, parent, mount_xyz, mount_rpy):
    link = r.link(side + "_arm_mount")
    r.joint(side + "_arm_mount_joint", "fixed", parent, link, mount_xyz, mount_rpy)
    for i, (xyz, rpy, lower, upper) in enumerate(PANDA, 1):
        child = r.link("%s_link%d" % (side, i))
        r.joint("%s_joint%d" % (side, i), "revolute", link, child, xyz, rpy, limits=(lower, upper))
        link = child
    hand = r.link(side + "_hand")
    r.joint(side + "_hand_joint", "fixed", link, hand, (0, 0, 0.107), (0, 0, -math.pi / 4))


def two_arms():
    r = Robot("two_armed_robot",
              "A two-armed robot, kinematics only: a torso that turns about its vertical axis (+-170 deg) "
              "carrying two 7-joint arms with the Franka Emika Panda's published Denavit-Hartenberg parameters "
              "and limits, mounted 0.25 m either side of the torso's axis at 0.9 m, tilted 45 deg outward. "
              "Written for iksolver. Tips: left_hand, right_hand.")
    r.link("base")
    torso = r.link("torso")
    r.joint("torso_joint", "revolute", "base", torso, (0, 0, 0.9), axis=(0, 0, 1), limits=(rad(-170), rad(170)))
    arm(r, "left", torso, (0, 0.25, 0), (-math.pi / 4, 0, 0))
    arm(r, "right", torso, (0, -0.25, 0), (math.pi / 4, 0, 0))
    return r


def humanoid():
    r = Robot("humanoid",
              "A humanoid, kinematics only: a pelvis with two 6-joint legs and, above a torso joint, two 7-joint "
              "arms. Written for iksolver from the published dimensions of PAL Robotics' TALOS (hip width "
              "0.17 m, thigh 0.38 m, shin 0.325 m, ankle to sole 0.107 m; shoulders 0.46 m apart, 0.43 m above "
              "the torso joint; upper arm 0.30 m, forearm 0.28 m) and its joint ranges. X forward, Z up. "
              "Tips: left_hand, right_hand, left_sole, right_sole.")
    r.link("pelvis")
    for side, y, s in (("left", 0.085, 1), ("right", -0.085, -1)):
        link = "pelvis"
        leg = [  # name, xyz, axis, lower, upper (degrees)
            ("hip_yaw", (0, y, -0.0271), (0, 0, 1), -20 if s > 0 else -45, 45 if s > 0 else 20),
            ("hip_roll", (0, 0, 0), (1, 0, 0), -30 if s > 0 else -35, 35 if s > 0 else 30),
            ("hip_pitch", (0, 0, 0), (0, 1, 0), -120, 45),
            ("knee", (0, 0, -0.38), (0, 1, 0), 0, 150),
            ("ankle_pitch", (0, 0, -0.325), (0, 1, 0), -75, 45),
            ("ankle_roll", (0, 0, 0), (1, 0, 0), -30, 30),
        ]
        for name, xyz, axis, lower, upper in leg:
            child = r.link("%s_%s_link" % (side, name))
            r.joint("%s_%s" % (side, name), "revolute", link, child, xyz, axis=axis, limits=(rad(lower), rad(upper)))
            link = child
        sole = r.link(side + "_sole")
        r.joint(side + "_sole_joint", "fixed", link, sole, (0, 0, -0.107))
    torso = r.link("torso")
    r.joint("torso_yaw", "revolute", "pelvis", torso, (0, 0, 0.0722), axis=(0, 0, 1), limits=(rad(-75), rad(75)))
    for side, y, s in (("left", 0.23, 1), ("right", -0.23, -1)):
        link = torso
        arm = [
            ("shoulder_pitch", (0, y, 0.43), (0, 1, 0), -180, 45),
            ("shoulder_roll", (0, 0, 0), (1, 0, 0), -10 if s > 0 else -165, 165 if s > 0 else 10),
            ("shoulder_yaw", (0, 0, -0.15), (0, 0, 1), -140, 140),
            ("elbow", (0, 0, -0.15), (0, 1, 0), -130, 0),
            ("wrist_yaw", (0, 0, -0.14), (0, 0, 1), -140, 140),
            ("wrist_pitch", (0, 0, -0.14), (0, 1, 0), -80, 80),
            ("wrist_roll", (0, 0, 0), (1, 0, 0), -80, 80),
        ]
        for name, xyz, axis, lower, upper in arm:
            child = r.link("%s_%s_link" % (side, name))
            r.joint("%s_%s" % (side, name), "revolute", link, child, xyz, axis=axis, limits=(rad(lower), rad(upper)))
            link = child
        hand = r.link(side + "_hand")
        r.joint(side + "_hand_joint", "fixed", link, hand, (0, 0, -0.1))
    return r


if __name__ == "__main__":
    hand().write("src/test/resources/robots/hand.urdf")
    two_arms().write("src/test/resources/robots/two_arms.urdf")
    humanoid().write("src/test/resources/robots/humanoid.urdf")
