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

With ``--optimum``, a third table: at the ticks nearest ``OPT_SIGMAS`` of
each blend, the time-optimal jerk-bounded stop along the path itself (the
blend's curve, then the outgoing line; ``scripts/path_stop_optimum.py``,
casadi and IPOPT) from the state at that tick, beside ``stop()``'s time to
rest and the bound ``ratio * T_path + period``.

    python scripts/stop_in_blend.py             # markdown tables on stdout
    python scripts/stop_in_blend.py --optimum   # and the optimum along the path
    python scripts/stop_in_blend.py --optimum --shapes sine --cache /tmp/opt.json
        # a subset while developing: only these shapes (comma-separated), and
        # the optimum's solutions kept in (and read back from) a JSON file

Needs the ``jerkplan`` package and ``ruckig`` (PyPI) in the interpreter;
``--optimum`` also ``casadi``.
"""

from __future__ import annotations

import copy
import sys

import numpy as np
from ruckig import ControlInterface, InputParameter, Result, Ruckig, Trajectory

import jerkplan as jp

DT = 0.001
THESIS = {"vmax": 259.0, "amax": 890.0, "jmax": 8900.0}
PATH_52 = [[10.0, 10.0], [2.0, 80.0], [100.0, 100.0], [150.0, 50.0], [100.0, 10.0]]
RATIO = {"sine": 1.1625, "smooth": 1.1447, "constant-jerk": 1.0}
SWEEP_STEP = 5
# Where in each blend (sigma) the optimum is computed (about 20 s per point).
OPT_SIGMAS = (0.1, 0.3, 0.5, 0.7, 0.9)
# The 7-joint arm of scripts/stop_table.py through a via point (a blend).
ARM_VIA = [1.5, -0.3, 0.4, -1.2, 0.6, 1.4, -0.5]
ARM_TIGHTNESS = 0.3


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


def corner_of(path, piece):
    """The blend of ``piece`` as ``path_stop_optimum.Corner``: its ``k`` from the
    curve's middle, ``x(1/2) = p1 + v_d·k/64`` (design §5)."""
    from path_stop_optimum import Corner

    i = piece.waypoint
    pts = np.asarray(path.waypoints)
    eps = float(path.effective_tightness[i])
    speed = float(path.waypoint_speeds[i])
    d1, d2 = pts[i] - pts[i - 1], pts[i + 1] - pts[i]
    u1, u2 = d1 / np.linalg.norm(d1), d2 / np.linalg.norm(d2)
    vd = 2 * eps * (u2 - u1)
    mid, _, _, _ = path.at(0.5 * (piece.start + piece.end))
    k = 64.0 * float(np.dot(np.asarray(mid) - pts[i], vd) / np.dot(vd, vd))
    # The outgoing line's straight part: to the next blend, or way point.
    straight = float(np.linalg.norm(d2)) - eps - float(path.effective_tightness[i + 1])
    return Corner(pts[i], u1, u2, eps, speed, k, straight)


def cached_optimum(cache: dict | None, key: str, *args, **kwargs):
    """``path_stop_optimum.optimum(*args, **kwargs)`` (duration, coarse
    duration, converged, worst limit ratio), or its result stored under ``key``."""
    from path_stop_optimum import optimum

    if cache is None:
        return optimum(*args, **kwargs)
    if key not in cache:
        t_opt, t_coarse, ok, worst = optimum(*args, **kwargs)
        cache[key] = [float(t_opt), float(t_coarse), bool(ok), float(worst)]
    t_opt, t_coarse, ok, worst = cache[key]
    return t_opt, t_coarse, bool(ok), worst


def optimum_rows(limits: dict, streamer, shapes, reference, label, cache=None) -> list[str]:
    """Rows of the third table: ``stop()`` at the ticks nearest ``OPT_SIGMAS`` of each blend
    against the optimum along the path. ``streamer(shape)``: the planned path and
    a maker of streams with every way point pushed; ``reference(sp, corner)``:
    Ruckig's stop time from that set-point (column ``label``)."""
    rows = [
        "| shape | corner | k | stop() at (s) | sigma | jerkplan: to rest (s) "
        f"| optimum along the path T, 80 / 40 intervals (s) | {label} (s) | ratio·T + dt (s) "
        "| over (s) | jerkplan / T |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    summary = {}
    for shape in shapes:
        path, s0 = streamer(shape)
        for piece in path.pieces:
            if piece.kind != "blend":
                continue
            c = corner_of(path, piece)
            s = s0()
            sp = s.next()
            while sp.t + DT < piece.start:
                sp = s.next()
            ticks = {round((piece.start + x * piece.duration) / DT) for x in OPT_SIGMAS}
            while sp.t + DT < piece.end:
                if round(sp.t / DT) in ticks:
                    sigma0 = (sp.t - piece.start) / piece.duration
                    now = copy.copy(s)
                    t_rest = rest_after_stop(now) - sp.t
                    guess = 1.2 * reference(sp, c)
                    key = f"{label}|{shape}|{piece.waypoint}|{round(sp.t / DT)}"
                    t_opt, t_coarse, ok, worst = cached_optimum(
                        cache, key, c, sigma0, limits, n=40, guess_t=guess
                    )
                    bound = RATIO[shape] * t_opt + DT
                    over = t_rest - bound
                    key = (shape, piece.waypoint)
                    met, tried, top = summary.get(key, (0, 0, -np.inf))
                    summary[key] = (met + int(over <= 0), tried + 1, max(top, over))
                    flag = "" if ok else " (not converged)"
                    rows.append(
                        f"| {shape} | {piece.waypoint} | {c.k:g} | {sp.t:.3f} | {sigma0:.3f} "
                        f"| {t_rest:.3f} | {t_opt:.4f} / {t_coarse:.4f}{flag} "
                        f"| {reference(sp, c):.4f} "
                        f"| {bound:.4f} | {max(0.0, over):.3f} | {t_rest / t_opt:.3f} |"
                    )
                    if worst > 1.0 + 1e-3:
                        rows[-1] += f" limits x{worst:.4f} between points"
                    print(rows[-1], file=sys.stderr, flush=True)
                sp = s.next()
    rows += ["", "| shape | corner | ticks | within ratio·T + dt | worst over (s) |"]
    rows.append("|---|---|---|---|---|")
    for (shape, corner), (met, tried, top) in summary.items():
        rows.append(f"| {shape} | {corner} | {tried} | {met} | {max(0.0, top):.3f} |")
    return rows


def seven_joints(shapes, cache=None) -> list[str]:
    """The optimum table on the 7-joint arm (per-axis limits, joint space) of
    ``scripts/stop_table.py``, through a way point so that there is a blend;
    the reference is Ruckig's 7-D velocity-interface stop from the tick's (v, a),
    each joint alone (a lower bound of any stop, on the path or not)."""
    from ruckig import Synchronization
    from stop_table import ARM_A, ARM_GOAL, ARM_J, ARM_START, ARM_V, ruckig_stop

    lim = jp.AxisLimits(ARM_V, ARM_A, ARM_J)
    pts = [ARM_START, ARM_VIA, ARM_GOAL]

    def streamer(shape):
        path = jp.plan_path(pts, lim, tightness=ARM_TIGHTNESS, shape=shape)

        def make():
            s = jp.Stream(lim, DT, start=pts[0], shape=shape, tightness=ARM_TIGHTNESS)
            for w in pts[1:]:
                s.push(w)
            return s

        return path, make

    def reference(sp, _c):
        t, _ = ruckig_stop(sp.p, sp.v, sp.a, ARM_V, ARM_A, ARM_J, Synchronization.No)
        return t

    limits = {"kind": "axis", "v": ARM_V, "a": ARM_A, "j": ARM_J}
    return [
        f"7 joints, {ARM_START} -> {ARM_VIA} -> {ARM_GOAL}, tightness {ARM_TIGHTNESS} rad",
        "",
        *optimum_rows(limits, streamer, shapes, reference, "Ruckig 7-D, each joint alone", cache),
    ]


def option(name: str) -> str | None:
    """The value after ``name`` on the command line, if given."""
    args = sys.argv[1:]
    return args[args.index(name) + 1] if name in args[:-1] else None


def main() -> None:
    lim = jp.Limits(**THESIS)
    shapes = (option("--shapes") or ",".join(RATIO)).split(",")
    unknown = [x for x in shapes if x not in RATIO]
    if unknown:
        raise SystemExit(f"unknown shape(s) {unknown}: choose from {list(RATIO)}")
    cache_path = option("--cache")
    cache = None
    if cache_path is not None:
        import json
        import pathlib

        file = pathlib.Path(cache_path)
        cache = json.loads(file.read_text()) if file.exists() else {}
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
    for shape in shapes:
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
    if "--optimum" in sys.argv[1:]:
        sys.path.insert(0, str(__import__("pathlib").Path(__file__).parent))
        limits = {"kind": "norm", "v": THESIS["vmax"], "a": THESIS["amax"], "j": THESIS["jmax"]}

        def streamer(shape):
            path = jp.plan_path(PATH_52, lim, tightness=10.0, shape=shape)
            return path, lambda: stream(shape)

        print()
        print(
            "\n".join(
                optimum_rows(
                    limits,
                    streamer,
                    shapes,
                    lambda sp, c: ruckig_stop_time(c.speed),
                    "Ruckig 1-D from (s, 0)",
                    cache,
                )
            )
        )
        print()
        print("\n".join(seven_joints(shapes, cache)))
        if cache is not None:
            file.write_text(json.dumps(cache, indent=1))


if __name__ == "__main__":
    main()
