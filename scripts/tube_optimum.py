#!/usr/bin/env python3
"""The time-optimal motion inside a tube of radius delta around the polyline
(the reference of design §14 and ``crates/jerkplan/tests/tube.rs``), by
direct transcription: ``scripts/through_optimum.py``'s (same sections,
intervals, exact integration and limits) with its ``tube`` argument.

The motion is split into sections, one per segment; each section's end (the
pass near an interior way point) is within delta of it, velocity and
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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--case", choices=["thesis", "random", "square", "zigzag"], default="thesis")
    ap.add_argument("--kind", choices=["axis", "norm"], default="axis")
    ap.add_argument("--delta", type=float, nargs="+", default=[5.0])
    ap.add_argument("--dims", type=int, nargs="*", default=[3, 6], help="random paths' dimensions")
    ap.add_argument("--N", type=int, nargs="*", default=[40, 80])
    args = ap.parse_args(argv)
    for delta in args.delta:
        if args.case == "thesis":
            print(f"thesis 5.2, {args.kind} limits, tube {delta}")
            t = optimum(THESIS, args.kind, THESIS_LIMITS, args.N, tube=delta)
            print(f"optimum {t:.4f} s", flush=True)
        elif args.case == "square":
            print(f"unit square, {args.kind} limits, tube {delta}")
            square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]])
            t = optimum(square, args.kind, RANDOM_LIMITS, args.N, tube=delta)
            print(f"optimum {t:.4f} s", flush=True)
        elif args.case == "zigzag":
            print(f"raster of 5 passes, {args.kind} limits, tube {delta}")
            corners = []
            for k in range(5):
                xs = [0.0, 1.0] if k % 2 == 0 else [1.0, 0.0]
                corners += [[xs[0], 0.1 * k], [xs[1], 0.1 * k]]
            t = optimum(np.array(corners), args.kind, RANDOM_LIMITS, args.N, tube=delta)
            print(f"optimum {t:.4f} s", flush=True)
        else:
            for pts in random_paths():
                if pts.shape[1] not in args.dims:
                    continue
                print(f"random {pts.shape[1]}-D, {args.kind} limits, tube {delta}")
                t = optimum(pts, args.kind, RANDOM_LIMITS, args.N, tube=delta)
                print(f"optimum {t:.4f} s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
