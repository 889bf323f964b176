"""PlaCo on WholeBodyBenchmark's protocol: the same targets and starts, which it exports.

    java ... WholeBodyBenchmark -Dexport=DIR "SPEC"     # writes DIR/<urdf name>.txt per robot
    pip install placo                                   # in a virtual environment
    ROS_PACKAGE_PATH=.../cmeel.prefix/share python placo-whole-body.py URDF DIR/<urdf name>.txt BASE_LINK [WARMUP]

The contacts are hard frame (or position) tasks, the other effectors soft ones (weight 1), the
centre of mass a hard polygon constraint (margin 0), joint limits on, a 1e-6 regularisation.
One QP step (solve(True)) at a time until every goal is met as WholeBodyBenchmark judges it
(1e-4 m, 1e-3 rad, the centre inside to 1e-6 m), at most 200 steps or 5 ms; the check after each
step is in the time, as a caller's would be.
"""
import sys, time
import os
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from whole_body_export import Protocol, angle_between, quat_matrix  # noqa: E402
import placo

def transform(v):
    T = np.eye(4)
    T[:3, :3] = quat_matrix(*v[3:7])
    T[:3, 3] = v[0:3]
    return T

urdf, exported, base = sys.argv[1], sys.argv[2], sys.argv[3]
warmup = int(sys.argv[4]) if len(sys.argv) > 4 else 3
protocol = Protocol(exported)
held, placed, points, polygon, joints, targets = (protocol.held, protocol.placed, protocol.points,
                                                  protocol.polygon, protocol.joints, protocol.targets)
# PlaCo takes its polygon clockwise (counter-clockwise makes its QP infeasible at once); the check
# below reads it counter-clockwise, as exported.
clockwise = polygon[::-1]

robot = placo.RobotWrapper(urdf, placo.Flags.ignore_collisions)
solver = placo.KinematicsSolver(robot)
solver.mask_fbase(False)
solver.enable_joint_limits(True)
tasks = {}
for frames, kind in ((held, "hard"), (placed, "soft")):
    for frame in frames:
        if points:
            t = solver.add_position_task(frame, np.zeros(3))
            t.configure(frame, kind, 1.0)
        else:
            t = solver.add_frame_task(frame, np.eye(4))
            t.configure(frame, kind, 1.0, 1.0)
        tasks[frame] = t
com = solver.add_com_polygon_constraint(clockwise, 0.0)
com.configure("com", "hard", 1.0)
solver.add_regularization_task(1e-6)

def met(goals):
    for frame, g in goals.items():
        T = robot.get_T_world_frame(frame)
        if np.linalg.norm(T[:3, 3] - np.array(g[0:3])) >= 1e-4:
            return False
        if not points:
            if angle_between(g[3:7], T[:3, :3]) >= 1e-3:
                return False
    c = robot.com_world()
    return protocol.inside(c[0], c[1]) >= -1e-6

def solve(goals, start):
    for frame, g in goals.items():
        if points:
            tasks[frame].target_world = np.array(g[0:3])
        else:
            tasks[frame].T_world_frame = transform(g)
    robot.set_T_world_frame(base, transform(start[0:7]))
    for name, v in zip(joints, start[7:]):
        robot.set_joint(name, v)
    robot.update_kinematics()
    begin = time.perf_counter()
    for _ in range(200):
        if met(goals):
            return time.perf_counter() - begin, True
        try:
            solver.solve(True)
        except RuntimeError:
            return time.perf_counter() - begin, False
        robot.update_kinematics()
        if time.perf_counter() - begin > 0.005:
            break
    return time.perf_counter() - begin, met(goals)

for kind in ["standing", "farther"]:
    for _ in range(warmup):
        for goals, starts in targets[:200]:
            solve(goals, starts[kind])
    times = []
    ok = 0
    for goals, starts in targets:
        t, success = solve(goals, starts[kind])
        times.append(t)
        ok += success and t <= 0.005
    times.sort()
    n = len(times)
    print(f"| {exported.split('/')[-1]} | PlaCo {placo.__version__ if hasattr(placo, '__version__') else ''} | {kind} | "
          f"{ok} of {n} ({100 * ok / n:.2f}%) | {times[n // 2] * 1e6:.1f} | {times[n * 95 // 100] * 1e6:.1f} | {times[n * 99 // 100] * 1e6:.1f} |")
