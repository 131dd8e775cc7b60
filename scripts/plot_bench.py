"""Times the plot of a long path (issue 11, item 6): a random 2-D walk of
8,000 way points (``numpy.random.default_rng(1)``, steps uniform in
±100), planned with ``jp.Limits(259, 890, 8900)`` and tightness 10, then
``trajectory_figure`` and ``save_figure`` to a PNG. Prints the path's size
and the two times; the figures in docs/benchmarks.md come from this.
``--zigzag``: a 1-D path instead, way point i at ``10·(i mod 2) + (i mod
7)``, ``jp.Limits(100, 1000, 10000)``: 64,000 way points are 63,999 lines,
whose plot samples reach the cap (``MAX_PLOT_NUMBERS``, 4,000,001 samples
in 1-D). ``--json FILE`` also writes the request for ``jerkplan plan``.

    python scripts/plot_bench.py [N] [--zigzag] [--json FILE] [--out FILE] [--repeat K]

Needs the package installed (``pip install -e .`` or ``maturin develop``)
and matplotlib. Times are wall clock, best of ``--repeat`` runs.
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
import warnings

import numpy as np

import jerkplan as jp
from jerkplan.plot import plot_samples, save_figure, trajectory_figure
from jerkplan.trajectory import PathTrajectory


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("n", nargs="?", type=int, default=8000, help="way points (8000)")
    ap.add_argument("--out", help="the PNG to write (default: a temporary file)")
    ap.add_argument("--repeat", type=int, default=1, help="runs; the best is printed")
    ap.add_argument("--zigzag", action="store_true", help="a 1-D zigzag instead")
    ap.add_argument("--json", help="also write the request as JSON (for jerkplan plan)")
    args = ap.parse_args()

    if args.zigzag:
        i = np.arange(args.n)
        pts = (10.0 * (i % 2) + i % 7).reshape(-1, 1)
        limits, tightness = {"vmax": 100, "amax": 1000, "jmax": 10000}, 1.0
    else:
        rng = np.random.default_rng(1)
        pts = np.cumsum(rng.uniform(-100, 100, size=(args.n, 2)), axis=0)
        limits, tightness = {"vmax": 259, "amax": 890, "jmax": 8900}, 10.0
    if args.json:
        request = {
            "limits": limits,
            "shape": "sine",
            "tightness": tightness,
            "waypoints": [{"p": p.tolist()} for p in pts],
        }
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(request, f)
    with warnings.catch_warnings():
        # A random walk has lines shorter than 2·tightness: clamped, said once
        # (getattr: the script also times versions before the warning).
        warnings.simplefilter("ignore", getattr(jp, "JerkplanWarning", UserWarning))
        t0 = time.perf_counter()
        path = jp.plan_path(pts, jp.Limits(**limits), tightness=tightness)
        plan = time.perf_counter() - t0
    traj = PathTrajectory(path, "bench")
    print(
        f"{args.n} way points, {len(path.pieces)} pieces, duration {path.duration:.1f} s, "
        f"{path.sample_count(0.001):,} samples at 1 ms, {len(plot_samples(traj)):,} plot "
        f"samples; planned in {plan:.3f} s"
    )
    out = args.out or os.path.join(tempfile.mkdtemp(prefix="jerkplan-bench-"), "bench.png")
    best_fig = best_save = float("inf")
    for _ in range(max(1, args.repeat)):
        t0 = time.perf_counter()
        fig = trajectory_figure(traj)
        t1 = time.perf_counter()
        save_figure(fig, out)
        t2 = time.perf_counter()
        best_fig, best_save = min(best_fig, t1 - t0), min(best_save, t2 - t1)
    print(
        f"trajectory_figure {best_fig:.2f} s, save_figure {best_save:.2f} s, "
        f"total {best_fig + best_save:.2f} s -> {out}"
    )


if __name__ == "__main__":
    main()
