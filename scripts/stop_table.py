"""The stop table of the README: ``Stream.stop()`` against Ruckig's quickest stop.

A 0 -> 300 mm move at the thesis §5.2 limits (vmax 259 mm/s, amax 890 mm/s²,
jmax 8900 mm/s³), streamed at 1 kHz; ``stop()`` is called at t = 0.05, 0.2,
0.35, 0.6 and 1.0 s. For each shape the table gives the time from ``stop()``
to rest and the distance travelled in that time, beside Ruckig's velocity
interface (target velocity 0, target acceleration 0) from the same state
(the set-point of the tick at which ``stop()`` was called). Then the same
for a 7-joint arm with per-axis limits, in joint space.

    python scripts/stop_table.py            # markdown tables on stdout

Needs the ``jerkplan`` package and ``ruckig`` (PyPI) in the interpreter.
"""

from __future__ import annotations

import sys

import numpy as np
from ruckig import ControlInterface, InputParameter, Result, Ruckig, Synchronization, Trajectory

import jerkplan as jp

DT = 0.001
THESIS = {"vmax": 259.0, "amax": 890.0, "jmax": 8900.0}
STOP_TIMES = (0.05, 0.2, 0.35, 0.6, 1.0)
# A 7-joint arm's limits (rad, s), about a KUKA LBR iiwa 7's: velocity from
# its data sheet, acceleration and jerk as a controller would set them.
ARM_V = [1.71, 1.71, 1.75, 2.27, 2.44, 3.14, 3.14]
ARM_A = [8.0, 8.0, 8.0, 8.0, 10.0, 10.0, 10.0]
ARM_J = [40.0, 40.0, 40.0, 40.0, 50.0, 50.0, 50.0]
ARM_START = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
ARM_GOAL = [2.5, -1.5, 2.0, -1.8, 2.2, 1.9, -2.6]
ARM_STOP_AT = 0.5


def ruckig_stop(p, v, a, vmax, amax, jmax, sync=Synchronization.No):
    """Duration and per-axis distance of Ruckig's quickest stop from (p, v, a)."""
    n = len(p)
    inp = InputParameter(n)
    inp.control_interface = ControlInterface.Velocity
    inp.synchronization = sync
    inp.current_position = list(map(float, p))
    inp.current_velocity = list(map(float, v))
    inp.current_acceleration = list(map(float, a))
    inp.target_velocity = [0.0] * n
    inp.target_acceleration = [0.0] * n
    inp.max_velocity = list(vmax)
    inp.max_acceleration = list(amax)
    inp.max_jerk = list(jmax)
    traj = Trajectory(n)
    result = Ruckig(n).calculate(inp, traj)
    if result not in (Result.Working, Result.Finished):
        raise RuntimeError(f"ruckig: {result}")
    end, _, _ = traj.at_time(traj.duration)
    return traj.duration, np.asarray(end) - np.asarray(p)


def stream_stop(limits, start, goal, shape, t_stop):
    """Runs a stream to ``t_stop``, stops, runs to rest; returns the state at the
    stop tick, the time from stop() to rest, the displacement meanwhile, and
    the state at the next tick (where the stop begins) with the time from it."""
    s = jp.Stream(limits, DT, start=start, shape=shape)
    s.push(goal)
    sp = s.next()
    while sp.t + 0.5 * DT < t_stop:
        sp = s.next()
    state = (np.array(sp.p), np.array(sp.v), np.array(sp.a))
    s.stop()
    nxt = last = s.next()
    while s.status != "done":
        last = s.next()
    after = (np.array(nxt.p), np.array(nxt.v), np.array(nxt.a))
    return state, last.t - sp.t, np.array(last.p) - state[0], after, last.t - nxt.t


def one_axis() -> str:
    lim = jp.Limits(**THESIS)
    rows = [
        "| shape | stop() at (s) | speed there (mm/s) "
        "| jerkplan: to rest (s) | jerkplan: distance (mm) "
        "| Ruckig: to rest (s) | Ruckig: distance (mm) | time ratio "
        "| from the next tick: jerkplan / Ruckig (s) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for shape in ("sine", "smooth", "constant-jerk"):
        for t_stop in STOP_TIMES:
            (p, v, a), t_rest, dist, after, t_after = stream_stop(
                lim, [0.0], [300.0], shape, t_stop
            )
            limits = ([THESIS["vmax"]], [THESIS["amax"]], [THESIS["jmax"]])
            rt, rd = ruckig_stop(p, v, a, *limits)
            # From the state the stop starts at (one tick later): jerkplan's
            # time is whole ticks, so it may round Ruckig's down or up.
            rt_after, _ = ruckig_stop(*after, *limits)
            ratio = t_rest / rt if rt > 0 else float("nan")
            rows.append(
                f"| {shape} | {t_stop:g} | {v[0]:.1f} | {t_rest:.3f} | {dist[0]:.2f} "
                f"| {rt:.3f} "
                f"| {rd[0]:.2f} | {ratio:.3f} | {t_after:.3f} / {rt_after:.4f} |"
            )
    return "\n".join(rows)


def seven_joints() -> str:
    lim = jp.AxisLimits(ARM_V, ARM_A, ARM_J)
    rows = [
        "| shape | jerkplan: to rest (s) | jerkplan: largest joint travel (rad) "
        "| Ruckig (phase-synchronised, on the line): to rest (s) | travel (rad) "
        "| Ruckig (each joint alone): to rest (s) | travel (rad) |",
        "|---|---|---|---|---|---|---|",
    ]
    for shape in ("sine", "smooth", "constant-jerk"):
        (p, v, a), t_rest, dist, _, _ = stream_stop(lim, ARM_START, ARM_GOAL, shape, ARM_STOP_AT)
        rt_p, rd_p = ruckig_stop(p, v, a, ARM_V, ARM_A, ARM_J, Synchronization.Phase)
        rt_n, rd_n = ruckig_stop(p, v, a, ARM_V, ARM_A, ARM_J, Synchronization.No)
        rows.append(
            f"| {shape} | {t_rest:.3f} | {np.abs(dist).max():.3f} | {rt_p:.3f} | "
            f"{np.abs(rd_p).max():.3f} | {rt_n:.3f} | {np.abs(rd_n).max():.3f} |"
        )
    return "\n".join(rows)


def main() -> int:
    print("0 -> 300 mm, thesis §5.2 limits, 1 kHz\n")
    print(one_axis())
    print(f"\n7 joints, stop() at t = {ARM_STOP_AT} s of a move from {ARM_START} to {ARM_GOAL}\n")
    print(seven_joints())
    return 0


if __name__ == "__main__":
    sys.exit(main())
