"""Stops that start inside a blend, against issue 8's bound.

The thesis §5.2 path (thesis limits: vmax 259 mm/s, amax 890 mm/s², jmax
8900 mm/s³; tightness 10 mm), all way points pushed first, streamed at 1 kHz.

First table: for every corner's blend and every shape, ``stop()`` is called
at the tick nearest the blend's middle. ``T`` is Ruckig's velocity-interface
stop in 1-D from the speed there (zero acceleration along the path): a lower
bound of any stop along the path, which the curve's own acceleration and
jerk make unreachable in a blend at its jerk cap; the table gives the
distance to ``ratio * T + period`` (family ratio: sine 1.1625, smooth
1.1447, constant-jerk 1).

Second table: ``stop()`` at every 5th tick of each blend. The stream
re-times the blend's curve (design §5, "Stopping inside a blend") where
that fits and is quicker than finishing the blend and braking on the next
line; the table counts the ticks where it did (its set-points carry no path
piece) and gives the range of times to rest.

    python scripts/stop_in_blend.py         # markdown tables on stdout

Needs the ``jerkplan`` package and ``ruckig`` (PyPI) in the interpreter.
"""

from __future__ import annotations

import copy

import numpy as np
from ruckig import ControlInterface, InputParameter, Result, Ruckig, Trajectory

import jerkplan as jp

DT = 0.001
THESIS = {"vmax": 259.0, "amax": 890.0, "jmax": 8900.0}
PATH_52 = [[10.0, 10.0], [2.0, 80.0], [100.0, 100.0], [150.0, 50.0], [100.0, 10.0]]
RATIO = {"sine": 1.1625, "smooth": 1.1447, "constant-jerk": 1.0}
SWEEP_STEP = 5


def ruckig_stop_time(v: float) -> float:
    """Ruckig's quickest 1-D stop from speed ``v`` at zero acceleration."""
    inp = InputParameter(1)
    inp.control_interface = ControlInterface.Velocity
    inp.current_position = [0.0]
    inp.current_velocity = [v]
    inp.current_acceleration = [0.0]
    inp.target_velocity = [0.0]
    inp.target_acceleration = [0.0]
    inp.max_velocity = [THESIS["vmax"]]
    inp.max_acceleration = [THESIS["amax"]]
    inp.max_jerk = [THESIS["jmax"]]
    traj = Trajectory(1)
    result = Ruckig(1).calculate(inp, traj)
    if result not in (Result.Working, Result.Finished):
        raise RuntimeError(f"ruckig: {result}")
    return traj.duration


def stream(shape: str) -> jp.Stream:
    s = jp.Stream(jp.Limits(**THESIS), DT, start=PATH_52[0], shape=shape, tightness=10.0)
    for w in PATH_52[1:]:
        s.push(w)
    return s


def rest_after_stop(s: jp.Stream) -> float:
    """Stops ``s`` now; the time of its rest set-point."""
    s.stop()
    last = s.next()
    while s.status != "done":
        last = s.next()
    return last.t


def main() -> None:
    lim = jp.Limits(**THESIS)
    mid = [
        "| shape | corner | stop() at (s) | speed (mm/s) | blend left (s) "
        "| jerkplan: to rest (s) | Ruckig 1-D from (v, 0) (s) | bound ratio·T + dt (s) "
        "| over the bound (s) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    sweep = [
        "| shape | corner | stop() ticks tried | re-timed in the blend | to rest (s) |",
        "|---|---|---|---|---|",
    ]
    for shape in RATIO:
        path = jp.plan_path(PATH_52, lim, tightness=10.0, shape=shape)
        for piece in path.pieces:
            if piece.kind != "blend":
                continue
            s = stream(shape)
            k_stop = round(0.5 * (piece.start + piece.end) / DT)
            sp = s.next()
            while round(sp.t / DT) < k_stop:
                sp = s.next()
            speed = float(np.linalg.norm(sp.v))
            t_rest = rest_after_stop(s) - sp.t
            t_opt = ruckig_stop_time(speed)
            bound = RATIO[shape] * t_opt + DT
            mid.append(
                f"| {shape} | {piece.waypoint} | {sp.t:.3f} | {speed:.1f} "
                f"| {piece.end - sp.t:.3f} | {t_rest:.3f} | {t_opt:.3f} | {bound:.3f} "
                f"| {max(0.0, t_rest - bound):.3f} |"
            )
            # The sweep: stop() after the tick k (the next tick in the blend).
            s = stream(shape)
            sp = s.next()
            while sp.t + DT < piece.start:
                sp = s.next()
            tried, retimed, rests = 0, 0, []
            while sp.t + DT < piece.end:
                now = copy.copy(s)
                now.stop()
                # The re-timed blend is not a piece of the path: the set-points
                # of such a stop have none (the stop after the blend has).
                first = now.next()
                braked = first.piece is None and now.status == "stopping"
                last = first
                while now.status != "done":
                    last = now.next()
                tried += 1
                rests.append(last.t - sp.t)
                retimed += int(braked)
                for _ in range(SWEEP_STEP):
                    sp = s.next()
            sweep.append(
                f"| {shape} | {piece.waypoint} | {tried} | {retimed} "
                f"| {min(rests):.3f}-{max(rests):.3f} |"
            )
    print("\n".join(mid))
    print()
    print("\n".join(sweep))


if __name__ == "__main__":
    main()
