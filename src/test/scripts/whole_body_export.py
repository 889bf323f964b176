"""The whole-body protocol as WholeBodyBenchmark exports it (-Dexport=DIR), for the peers' scripts.

A file is plain lines: "held F ...", "placed F ...", "points true|false", "polygon x y ..."
(counter-clockwise), "joints NAME ...", then per target "target i", a "goal F x y z qw qx qy qz"
per goal, and the starts "standing ..." and "farther ..." (the base's x y z qw qx qy qz, then
each joint's value in the order of "joints").
"""
import numpy as np


class Protocol:
    def __init__(self, path):
        lines = open(path).read().split("\n")
        self.held = lines[0].split()[1:]
        self.placed = lines[1].split()[1:]
        self.points = lines[2].split()[1] == "true"
        corners = [float(v) for v in lines[3].split()[1:]]
        self.polygon = [np.array([corners[i], corners[i + 1]]) for i in range(0, len(corners), 2)]
        self.joints = lines[4].split()[1:]
        self.targets = []
        i = 5
        while i < len(lines) and lines[i].startswith("target"):
            goals = {}
            i += 1
            while lines[i].startswith("goal"):
                words = lines[i].split()
                goals[words[1]] = [float(v) for v in words[2:]]
                i += 1
            starts = {}
            for _ in range(2):
                words = lines[i].split()
                starts[words[0]] = [float(v) for v in words[1:]]
                i += 1
            self.targets.append((goals, starts))

    def inside(self, x, y):
        """How far (x, y) lies inside the polygon: its least distance to an edge, negative outside."""
        least = 1e9
        n = len(self.polygon)
        for k in range(n):
            a, b = self.polygon[k], self.polygon[(k + 1) % n]
            e = b - a
            least = min(least, (e[0] * (y - a[1]) - e[1] * (x - a[0])) / np.hypot(*e))
        return least


def quat_matrix(w, x, y, z):
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def angle_between(wanted, rotation):
    """The angle of the rotation from a goal's quaternion (w x y z) to a 3 x 3 rotation."""
    r = quat_matrix(*wanted).T @ rotation
    return np.arccos(np.clip((np.trace(r) - 1) / 2, -1, 1))


def measure(label, targets, solve, warmup, fails):
    """Times solve(goals, start) -> (seconds, goals met, centre of mass inside) over every target, from
    standing and from farther, after `warmup` passes over the first 100, and prints a table row each:
    goals met within 5 ms, and met with the centre of mass inside the polygon too; `fails` counts the
    solver's exceptions by kind, printed and cleared after each start."""
    for kind in ["standing", "farther"]:
        for _ in range(warmup):
            for goals, starts in targets[:100]:
                solve(goals, starts[kind])
        times, ok, balanced = [], 0, 0
        for goals, starts in targets:
            t, met, inside_polygon = solve(goals, starts[kind])
            times.append(t)
            ok += met and t <= 0.005
            balanced += met and t <= 0.005 and inside_polygon
        times.sort()
        n = len(times)
        print(kind, fails)
        fails.clear()
        print(f"| {label} | {kind} | goals met {ok} of {n} ({100 * ok / n:.1f}%), "
              f"also balanced {balanced} ({100 * balanced / n:.1f}%) | {times[n // 2] * 1e6:.0f} | "
              f"{times[n * 95 // 100] * 1e6:.0f} |")
