"""mink on WholeBodyBenchmark's protocol: the same targets and starts, which it exports.

    pip install mujoco mink daqp qpsolvers               # in a virtual environment
    python mink-whole-body.py URDF DIR/<urdf name>.txt [WARMUP]

mink solves MuJoCo models: the URDF is read by MuJoCo with its shapes left out (the kinematics
and the <inertial> masses are all IK needs), its fixed links kept as bodies (fusestatic off, so
that a sole frame is a frame), and a free joint put on its root: the floating base. The contacts
and the other effectors are frame tasks (contacts cost 10, as pink is run here, the others 1),
the centre of mass is left free as pink leaves it (mink has no support-polygon limit either), the
configuration limits kept, the daqp solver, one step at a time (dt = 1) until every goal is met as
iksolver's are (1e-4 m, 1e-3 rad) or 5 ms pass. An answer is counted with its goals met, and again
with its centre of mass inside the polygon too.
"""
import os
import re
import sys
import time

import mujoco
import mink
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from whole_body_export import Protocol, angle_between, measure  # noqa: E402

urdf, exported = sys.argv[1], sys.argv[2]
warmup = int(sys.argv[3]) if len(sys.argv) > 3 else 2
protocol = Protocol(exported)
held, placed, points, joints, targets = (protocol.held, protocol.placed, protocol.points, protocol.joints,
                                         protocol.targets)

text = open(urdf).read()
text = re.sub(r"<(visual|collision)\b.*?</\1>", "", text, flags=re.S)
text = re.sub(r"(<robot\b[^>]*>)", r'\1<mujoco><compiler discardvisual="true" fusestatic="false" '
              r'boundmass="1e-6" boundinertia="1e-10" balanceinertia="true"/></mujoco>', text, count=1)
model = mujoco.MjModel.from_xml_string(text)
path = "/tmp/mink-model.xml"
mujoco.mj_saveLastXML(path, model)
xml = open(path).read()
# The root's first child body is the robot's root link: put the free joint on it.
xml = re.sub(r"(<worldbody>\s*<body\b[^>]*>)", r"\1<freejoint name='root'/>", xml, count=1)
model = mujoco.MjModel.from_xml_string(xml)
data = mujoco.MjData(model)
address = {}
for name in joints:
    j = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
    if j >= 0:
        address[name] = model.jnt_qposadr[j]

held_tasks = {f: mink.FrameTask(f, "body", 10.0, 0.0 if points else 10.0) for f in held}
placed_tasks = {f: mink.FrameTask(f, "body", 1.0, 0.0 if points else 1.0) for f in placed}
tasks = list(placed_tasks.values()) + list(held_tasks.values())
limits = [mink.ConfigurationLimit(model)]
configuration = mink.Configuration(model)


def goals_met(goals):
    for frame, g in goals.items():
        T = configuration.get_transform_frame_to_world(frame, "body")
        if np.linalg.norm(T.translation() - np.array(g[0:3])) >= 1e-4:
            return False
        if not points and angle_between(g[3:7], T.rotation().as_matrix()) >= 1e-3:
            return False
    return True


FAILS = {}


def solve(goals, start):
    q = model.qpos0.copy()
    q[0:3] = start[0:3]
    q[3:7] = start[3:7]  # w x y z, as MuJoCo's free joint takes it
    for name, v in zip(joints, start[7:]):
        if name in address:
            q[address[name]] = v
    for frame, g in goals.items():
        task = held_tasks.get(frame) or placed_tasks[frame]
        task.set_target(mink.SE3.from_rotation_and_translation(mink.SO3(np.array(g[3:7])), np.array(g[0:3])))
    begin = time.perf_counter()
    configuration.update(q)
    for _ in range(200):
        if goals_met(goals):
            break
        try:
            v = mink.solve_ik(configuration, tasks, 1.0, solver="daqp", damping=1e-8, limits=limits)
        except Exception as e:  # noqa: BLE001 - counted, as the peers' other harnesses count theirs
            FAILS[type(e).__name__] = FAILS.get(type(e).__name__, 0) + 1
            return time.perf_counter() - begin, False, False
        configuration.integrate_inplace(v, 1.0)
        if time.perf_counter() - begin > 0.005:
            break
    took = time.perf_counter() - begin
    mujoco.mj_comPos(model, configuration.data)
    com = configuration.data.subtree_com[0]
    return took, goals_met(goals), protocol.inside(com[0], com[1]) >= -1e-6


measure(f"{exported.split('/')[-1]} | mink", targets, solve, warmup, FAILS)
