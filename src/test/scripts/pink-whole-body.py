"""pink on WholeBodyBenchmark's protocol: the same targets and starts, which it exports.

    pip install pin-pink qpsolvers daqp                 # in a virtual environment
    python pink-whole-body.py URDF DIR/<urdf name>.txt [WARMUP] [soft]

The robot on pinocchio's free flyer; the other effectors frame tasks (cost 1); the contacts hard
(pink's equality constraints) or, with "soft", frame tasks of cost 10 as pink is mostly used;
configuration limits, no velocity limits (dt = 1), the daqp solver. pink has no centre-of-mass
polygon: an answer is counted twice, with its goals met (1e-4 m, 1e-3 rad, within 5 ms), and
with its centre of mass inside the polygon too. One QP step at a time, at most 200 or 5 ms.
"""
import sys, time
import os
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from whole_body_export import Protocol, angle_between, measure, quat_matrix  # noqa: E402
import pinocchio as pin
import pink
from pink import solve_ik, Configuration
from pink.tasks import FrameTask
from pink.limits import ConfigurationLimit

urdf, exported = sys.argv[1], sys.argv[2]
warmup = int(sys.argv[3]) if len(sys.argv) > 3 else 2
protocol = Protocol(exported)
held, placed, points, polygon, joints, targets = (protocol.held, protocol.placed, protocol.points,
                                                  protocol.polygon, protocol.joints, protocol.targets)

model = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer())
data = model.createData()
index = {name: model.joints[model.getJointId(name)].idx_q for name in joints if model.existJointName(name)}
limits = [ConfigurationLimit(model)]
soft = len(sys.argv) > 4 and sys.argv[4] == "soft"
held_tasks = {f: FrameTask(f, 10.0 if soft else 1.0, 0.0 if points else (10.0 if soft else 1.0)) for f in held}
placed_tasks = {f: FrameTask(f, 1.0, 0.0 if points else 1.0) for f in placed}

def goals_met(configuration, goals):
    for frame, g in goals.items():
        T = configuration.get_transform_frame_to_world(frame)
        if np.linalg.norm(T.translation - np.array(g[0:3])) >= 1e-4:
            return False
        if not points:
            if angle_between(g[3:7], T.rotation) >= 1e-3:
                return False
    return True

FAILS = {}
def solve(goals, start):
    q = pin.neutral(model)
    q[0:3] = start[0:3]
    q[3:7] = [start[4], start[5], start[6], start[3]]
    for name, v in zip(joints, start[7:]):
        if name in index:
            q[index[name]] = v
    for frame, g in goals.items():
        task = held_tasks.get(frame) or placed_tasks[frame]
        task.set_target(pin.SE3(quat_matrix(*g[3:7]), np.array(g[0:3])))
    begin = time.perf_counter()
    configuration = Configuration(model, data, q)
    for _ in range(200):
        if goals_met(configuration, goals):
            break
        try:
            if soft:
                v = solve_ik(configuration, list(placed_tasks.values()) + list(held_tasks.values()), 1.0,
                             solver="daqp", damping=1e-8, limits=limits, safety_break=False)
            else:
                v = solve_ik(configuration, list(placed_tasks.values()), 1.0, solver="daqp", damping=1e-8,
                             limits=limits, constraints=list(held_tasks.values()), safety_break=False)
        except Exception as e:
            FAILS[type(e).__name__] = FAILS.get(type(e).__name__, 0) + 1
            return time.perf_counter() - begin, False, False
        configuration.integrate_inplace(v, 1.0)
        if time.perf_counter() - begin > 0.005:
            break
    took = time.perf_counter() - begin
    com = pin.centerOfMass(model, data, configuration.q)
    return took, goals_met(configuration, goals), protocol.inside(com[0], com[1]) >= -1e-6

measure(f"{exported.split('/')[-1]} | pink {pink.__version__}", targets, solve, warmup, FAILS)
