#!/usr/bin/env python3
"""The time-optimal motion inside a tube of radius delta around the polyline
(the reference of design §14 and ``crates/jerkplan/tests/tube.rs``), by
direct transcription: ``scripts/through_optimum.py``'s (same sections,
intervals, exact integration and limits) with its ``tube`` argument.

The motion is split into sections, one per segment; each section's end (the
pass near an interior way point) is within delta of it (``--pass point``,
the default) or only inside the tube (``--pass tube``: the node is in both
sections' capsules, which on the inner side of a sharp turn reach well past
delta from the way point, as jerkplan's corners may), velocity and
acceleration free there; rest at both ends. The tube: on every interval of
section ``s`` the four Bernstein control points of the cubic ``p(t)`` lie in
the capsule of radius delta around segment ``s`` (a convex set, so the
whole cubic does), each with its own foot-point parameter in [0, 1]. So
every solution is a feasible trajectory inside the tube and its duration an
upper bound on the minimum; refine ``N`` until it converges. The start is
the rest-to-rest quintic of every section (feasible), so IPOPT finds a
local optimum.

Needs ``casadi`` (IPOPT) and numpy, not jerkplan::

    python scripts/tube_optimum.py --case thesis --kind norm --delta 5
    python scripts/tube_optimum.py --case random --dims 3 6 --delta 0.05 0.2
    python scripts/tube_optimum.py --case square --kind norm --delta 0.05
    python scripts/tube_optimum.py --case zigzag --kind norm --delta 0.01
    python scripts/tube_optimum.py --case random --dims 3 --delta 0.2 --dump /tmp/opt
    python scripts/tube_optimum.py --case random --dims 2 4 5 --delta 0.2 --pass tube --N 20 40

``--dump PREFIX`` writes each solution's profile at its nodes to
``PREFIX-<case>-<kind>-<delta>.csv``: time, position, velocity,
acceleration (per axis), the jerk of the interval that starts there, and
speed, ``|a|``, tangential and normal acceleration, ``|j|`` and the
distance to the polyline (the same columns for every case), to set
against jerkplan's own (``TubePath.sample``).

``square`` is the closed unit square of ``crates/jerkplan/tests/dense.rs``,
``zigzag`` its raster of five passes of length 1, 0.1 apart (their dense
sides are straight, so their tubes are the tubes of their corners), under
the random paths' limits (vmax 1, amax 2, jmax 10).
"""

from __future__ import annotations

import argparse
import sys

import numpy as np
from through_optimum import RANDOM_LIMITS, THESIS, THESIS_LIMITS, optimum, random_paths


def polyline_distance(pts: np.ndarray, x: np.ndarray) -> float:
    """The distance of ``x`` to the polyline through ``pts``."""
    best = np.inf
    for a, b in zip(pts[:-1], pts[1:]):
        d = b - a
        lam = np.clip((x - a) @ d / (d @ d), 0.0, 1.0)
        best = min(best, float(np.linalg.norm(x - a - lam * d)))
    return best


def dump(path: str, pts: np.ndarray, sol: dict) -> None:
    """``sol``'s profile at its nodes, one row each (module docstring)."""
    n = sol["N"]
    h = np.repeat(sol["h"], n)
    t = np.concatenate([[0.0], np.cumsum(h)])
    p, v, a = sol["P"], sol["V"], sol["A"]
    u = np.concatenate([sol["U"], sol["U"][:, -1:]], axis=1)
    d = p.shape[0]
    head = ["t"] + [f"{q}{k}" for q in "pvaj" for k in range(d)]
    head += ["speed", "acc", "tangential", "normal", "jerk", "deviation"]
    with open(path, "w") as f:
        f.write(",".join(head) + "\n")
        for i in range(len(t)):
            sp = float(np.linalg.norm(v[:, i]))
            tang = float(a[:, i] @ v[:, i] / sp) if sp > 0 else 0.0
            acc = float(np.linalg.norm(a[:, i]))
            normal = float(np.sqrt(max(acc**2 - tang**2, 0.0)))
            row = [t[i], *p[:, i], *v[:, i], *a[:, i], *u[:, i]]
            row += [sp, acc, tang, normal, float(np.linalg.norm(u[:, i]))]
            row.append(polyline_distance(pts, p[:, i]))
            f.write(",".join(f"{x:.9g}" for x in row) + "\n")
    print(f"  profile written to {path}", flush=True)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--case", choices=["thesis", "random", "square", "zigzag"], default="thesis")
    ap.add_argument("--kind", choices=["axis", "norm"], default="axis")
    ap.add_argument("--delta", type=float, nargs="+", default=[5.0])
    ap.add_argument("--dims", type=int, nargs="*", default=[3, 6], help="random paths' dimensions")
    ap.add_argument("--N", type=int, nargs="*", default=[40, 80])
    ap.add_argument("--dump", metavar="PREFIX", help="write each profile to PREFIX-....csv")
    ap.add_argument(
        "--pass",
        dest="near",
        choices=["point", "tube"],
        default="point",
        help="point: each section ends within delta of its way point (the figures of "
        "design 14 before step 9); tube: only inside the tube, as jerkplan's corners",
    )
    args = ap.parse_args(argv)

    def run(name: str, pts: np.ndarray, limits, delta: float) -> None:
        keep: dict = {}
        t = optimum(
            pts, args.kind, limits, args.N, tube=delta, keep=keep, near_point=args.near == "point"
        )
        print(f"optimum {t:.4f} s", flush=True)
        if args.dump and keep:
            dump(f"{args.dump}-{name}-{args.kind}-{delta:g}.csv", pts, keep)

    for delta in args.delta:
        if args.case == "thesis":
            print(f"thesis 5.2, {args.kind} limits, tube {delta}")
            run("thesis", THESIS, THESIS_LIMITS, delta)
        elif args.case == "square":
            print(f"unit square, {args.kind} limits, tube {delta}")
            square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]])
            run("square", square, RANDOM_LIMITS, delta)
        elif args.case == "zigzag":
            print(f"raster of 5 passes, {args.kind} limits, tube {delta}")
            corners = []
            for k in range(5):
                xs = [0.0, 1.0] if k % 2 == 0 else [1.0, 0.0]
                corners += [[xs[0], 0.1 * k], [xs[1], 0.1 * k]]
            run("zigzag", np.array(corners), RANDOM_LIMITS, delta)
        else:
            for pts in random_paths():
                if pts.shape[1] not in args.dims:
                    continue
                print(f"random {pts.shape[1]}-D, {args.kind} limits, tube {delta}")
                run(f"random{pts.shape[1]}d", pts, RANDOM_LIMITS, delta)
    return 0


if __name__ == "__main__":
    sys.exit(main())
