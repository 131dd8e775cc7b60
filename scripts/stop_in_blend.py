"""Stops that start inside a blend, against issue 8's bound (measured, not fixed).

The thesis §5.2 path (thesis limits: vmax 259 mm/s, amax 890 mm/s², jmax
8900 mm/s³; tightness 10 mm), all way points pushed first, streamed at 1 kHz.
For every corner's blend and every shape, ``stop()`` is called at the tick
nearest the blend's middle. A blend runs at constant speed ``v`` (design §5),
so the quickest stop along the path from there can be no quicker than the 1-D
quickest stop from ``(v, a = 0)``: Ruckig's velocity interface at the path's
limits gives that time ``T``. The bound asked for is ``ratio * T + period``
with the shape's family ratio (sine 1.1625, smooth 1.1447, constant-jerk 1).

Today the stream keeps a blend's curve by letting the blend finish and braking
on the next line (``stop()`` re-plans from the blend's end), so the stop takes
the rest of the blend longer than that bound: the table says by how much.

    python scripts/stop_in_blend.py         # a markdown table on stdout

Needs the ``jerkplan`` package and ``ruckig`` (PyPI) in the interpreter.
"""

from __future__ import annotations

import numpy as np
from ruckig import ControlInterface, InputParameter, Result, Ruckig, Trajectory

import jerkplan as jp

DT = 0.001
THESIS = {"vmax": 259.0, "amax": 890.0, "jmax": 8900.0}
PATH_52 = [[10.0, 10.0], [2.0, 80.0], [100.0, 100.0], [150.0, 50.0], [100.0, 10.0]]
RATIO = {"sine": 1.1625, "smooth": 1.1447, "constant-jerk": 1.0}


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


def main() -> None:
    lim = jp.Limits(**THESIS)
    rows = [
        "| shape | corner | stop() at (s) | speed (mm/s) | blend left (s) "
        "| jerkplan: to rest (s) | Ruckig 1-D from (v, 0) (s) | bound ratio·T + dt (s) "
        "| over the bound (s) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for shape in RATIO:
        path = jp.plan_path(PATH_52, lim, tightness=10.0, shape=shape)
        for piece in path.pieces:
            if piece.kind != "blend":
                continue
            s = jp.Stream(lim, DT, start=PATH_52[0], shape=shape, tightness=10.0)
            for w in PATH_52[1:]:
                s.push(w)
            k_stop = round(0.5 * (piece.start + piece.end) / DT)
            sp = s.next()
            while round(sp.t / DT) < k_stop:
                sp = s.next()
            speed = float(np.linalg.norm(sp.v))
            s.stop()
            last = s.next()
            while s.status != "done":
                last = s.next()
            t_rest = last.t - sp.t
            t_opt = ruckig_stop_time(speed)
            bound = RATIO[shape] * t_opt + DT
            rows.append(
                f"| {shape} | {piece.waypoint} | {sp.t:.3f} | {speed:.1f} "
                f"| {piece.end - sp.t:.3f} | {t_rest:.3f} | {t_opt:.3f} | {bound:.3f} "
                f"| {max(0.0, t_rest - bound):.3f} |"
            )
    print("\n".join(rows))


if __name__ == "__main__":
    main()
