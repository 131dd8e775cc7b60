"""Times the plot of a long path (issue 11, item 6): a random 2-D walk of
8,000 way points (``numpy.random.default_rng(1)``, steps uniform in
±100), planned with ``jp.Limits(259, 890, 8900)`` and tightness 10, then
``trajectory_figure`` and ``save_figure`` to a PNG. Prints the path's size
and the two times; the figures in docs/benchmarks.md come from this.

    python scripts/plot_bench.py [N] [--out FILE] [--repeat K]

Needs the package installed (``pip install -e .`` or ``maturin develop``)
and matplotlib. Times are wall clock, best of ``--repeat`` runs.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
import warnings

import numpy as np

import jerkplan as jp
from jerkplan.plot import save_figure, trajectory_figure
from jerkplan.trajectory import PathTrajectory


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("n", nargs="?", type=int, default=8000, help="way points (8000)")
    ap.add_argument("--out", help="the PNG to write (default: a temporary file)")
    ap.add_argument("--repeat", type=int, default=1, help="runs; the best is printed")
    args = ap.parse_args()

    rng = np.random.default_rng(1)
    pts = np.cumsum(rng.uniform(-100, 100, size=(args.n, 2)), axis=0)
    with warnings.catch_warnings():
        # A random walk has lines shorter than 2·tightness: clamped, said once
        # (getattr: the script also times versions before the warning).
        warnings.simplefilter("ignore", getattr(jp, "JerkplanWarning", UserWarning))
        t0 = time.perf_counter()
        path = jp.plan_path(pts, jp.Limits(259, 890, 8900), tightness=10)
        plan = time.perf_counter() - t0
    traj = PathTrajectory(path, "bench")
    print(
        f"{args.n} way points, {len(path.pieces)} pieces, duration {path.duration:.1f} s, "
        f"{path.sample_count(0.001):,} samples at 1 ms; planned in {plan:.3f} s"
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
