"""Example 05 (Python): a KUKA LBR iiwa (the URDF ``pybullet`` ships,
``pybullet_data/kuka_iiwa/model.urdf``) re-targeted while it moves, all
seven joints arriving together, driven by pybullet's position control
(headless, ``p.DIRECT``), with the tracking error printed.

Joint limits are read from the URDF: ``velocity`` (rad/s) is each joint's
``vmax``, ``effort`` (N·m) the motor force pybullet may use; ``lower`` and
``upper`` are checked, not planned (jerkplan plans no position limits).
The URDF gives no acceleration or jerk limits; this example chooses
``amax = vmax / 1 s`` (full speed in a second) and ``jmax = 10·amax``
(full acceleration in 0.1 s) per joint, and says so in its output.

The arm starts at rest at ``home`` and moves towards ``first``; at
``--switch`` of that motion (default half way) the target changes to
``second``, and :func:`jerkplan.plan_motion` plans from the arm's state
there (positions, velocities and accelerations of the first motion) to the
new target, ``sync="time"``. The set-points of both motions go to
pybullet at its 240 Hz step. ``--scale`` shrinks the moves (the test runs
it small). Exits 1 if a set-point exceeds a joint's limits by more than
1e-9 relative, leaves the URDF's position range, or the plan does not end
exactly on ``second``::

    python3 examples/05_iiwa.py
    python3 examples/05_iiwa.py --scale 0.2 --switch 0.3
"""

from __future__ import annotations

import argparse
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pybullet as p
import pybullet_data

import jerkplan as jp

STEP = 1.0 / 240.0  # pybullet's default time step
HOME = np.zeros(7)
FIRST = np.array([0.8, 0.6, -0.4, -1.2, 0.5, 0.9, -0.6])
SECOND = np.array([-0.6, 0.3, 0.7, -0.5, -0.8, -0.4, 1.0])


def urdf_limits(path: str) -> list[dict[str, float | str]]:
    """The revolute joints of the URDF in file order: name, lower, upper,
    velocity, effort."""
    joints = []
    for joint in ET.parse(path).getroot().iter("joint"):
        limit = joint.find("limit")
        if joint.get("type") != "revolute" or limit is None:
            continue
        joints.append(
            {"name": joint.get("name", "")}
            | {k: float(limit.get(k, "nan")) for k in ("lower", "upper", "velocity", "effort")}
        )
    return joints


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scale", type=float, default=1.0, help="shrinks the moves (default 1)")
    ap.add_argument("--switch", type=float, default=0.5, help="fraction of the first motion")
    ap.add_argument("--shape", default="smooth", choices=jp.SHAPES)
    args = ap.parse_args(argv)

    urdf = os.path.join(pybullet_data.getDataPath(), "kuka_iiwa", "model.urdf")
    joints = urdf_limits(urdf)
    vmax = np.array([j["velocity"] for j in joints])
    effort = np.array([j["effort"] for j in joints])
    lower = np.array([j["lower"] for j in joints])
    upper = np.array([j["upper"] for j in joints])
    amax = vmax / 1.0
    jmax = 10.0 * amax
    limits = jp.AxisLimits(vmax=vmax, amax=amax, jmax=jmax)
    print(f"{len(joints)} joints from {os.path.relpath(urdf, pybullet_data.getDataPath())}:")
    print(f"  vmax (URDF velocity) {vmax.tolist()} rad/s, effort {effort.tolist()} N·m")
    print(f"  chosen: amax = vmax/1 s = {amax.tolist()}, jmax = 10·amax = {jmax.tolist()}")

    first, second = args.scale * FIRST, args.scale * SECOND
    m1 = jp.plan_motion(HOME, first, limits=limits, shape=args.shape, sync="phase")
    t_switch = args.switch * m1.duration
    p0, v0, a0, _ = m1.at(t_switch)
    m2 = jp.plan_motion(p0, second, v1=v0, a1=a0, limits=limits, shape=args.shape, sync="time")
    print(f"motion 1: home -> first, sync {m1.sync}, duration {m1.duration:.6f} s")
    print(f"re-targeted at t = {t_switch:.6f} s, moving: |v| up to {np.abs(v0).max():.6f} rad/s")
    print(
        f"motion 2: -> second, sync {m2.sync}, duration {m2.duration:.6f} s "
        f"(slowest joint alone {m2.axis_durations.max():.6f} s, "
        f"fastest {m2.axis_durations.min():.6f} s)"
    )

    s1, s2 = m1.sample(STEP), m2.sample(STEP)
    keep = s1.t < t_switch
    q = np.vstack([s1.p[keep], s2.p])
    dq = np.vstack([s1.v[keep], s2.v])
    acc = np.vstack([s1.a[keep], s2.a])
    jerk = np.vstack([s1.j[keep], s2.j])
    ratio = max(
        float((np.abs(dq) / vmax).max()),
        float((np.abs(acc) / amax).max()),
        float((np.abs(jerk) / jmax).max()),
    )
    inside = bool(((q >= lower) & (q <= upper)).all())
    exact = m2.at(m2.duration)[0].tolist() == second.tolist()

    p.connect(p.DIRECT)
    p.setAdditionalSearchPath(pybullet_data.getDataPath())
    robot = p.loadURDF("kuka_iiwa/model.urdf", useFixedBase=True)
    index = {p.getJointInfo(robot, i)[1].decode(): i for i in range(p.getNumJoints(robot))}
    ids = [index[str(j["name"])] for j in joints]
    for i, x in zip(ids, HOME):
        p.resetJointState(robot, i, x)
    error = np.zeros_like(q)
    for k in range(len(q)):
        p.setJointMotorControlArray(
            robot,
            ids,
            p.POSITION_CONTROL,
            targetPositions=q[k].tolist(),
            targetVelocities=dq[k].tolist(),
            forces=effort.tolist(),
        )
        p.stepSimulation()
        actual = np.array([s[0] for s in p.getJointStates(robot, ids)])
        # The set-point commanded at this step is the one reached after it.
        error[k] = actual - q[k]
    p.disconnect()

    worst = np.abs(error).max(axis=0)
    print(f"{len(q)} set-points at {1 / STEP:.0f} Hz, pybullet POSITION_CONTROL, forces = effort")
    print(f"tracking error: max {worst.max():.6f} rad (joint {int(worst.argmax()) + 1}), ", end="")
    print(f"rms {float(np.sqrt((error**2).mean())):.6f} rad")
    print(f"  per joint max: {np.round(worst, 6).tolist()}")
    print(f"final error: {np.abs(error[-1]).max():.6f} rad")
    print(f"worst set-point ratio to a limit: {ratio:.12f}")
    print(f"within the URDF position range: {inside}; ends exactly on second: {exact}")
    ok = ratio <= 1.0 + jp.LIMIT_RELATIVE and inside and exact
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
