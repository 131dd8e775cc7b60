#!/usr/bin/env python3
"""Duration against actual corner deviation on the thesis §5.2 path.

Plans the thesis §5.2 path (way points (10,10), (2,80), (100,100), (150,50),
(100,10); vmax 259, amax 890, jmax 8900) with jerkplan's three shapes at
tightness 0..30 and in tolerance mode (``plan_path(..., tolerance=δ)``,
design §14) at δ = 0.5..10, in norm limits and in per-axis limits (259 / 890
/ 8900 on each axis), and with justblend (PyPI, S-curve generator, per-axis
limits only) at blend radius 0.5..30 and with stops. For every plan it
measures two deviations from the samples: the corner deviation, the distance
from each interior way point to the sampled path (a polyline through
set-points ``SAMPLE_PERIOD`` apart), the largest over the way points; and the
tube deviation, the largest distance from a sample to the polyline (what a
tolerance bounds, and what the optimum's tube bounds).

The time-optimal reference is recorded data (see ``OPTIMUM``); the ratio to
it at the same deviation interpolates its curve linearly in the deviation.

Writes ``docs/images/corner-study.png`` and ``docs/corners.md`` (the table)
and prints the table. Run from the repository root with jerkplan installed
(``maturin develop --release``) and ``pip install justblend matplotlib``:

    python scripts/corner_study.py
"""

from __future__ import annotations

import argparse
import pathlib
import sys
from dataclasses import dataclass

import numpy as np

import jerkplan as jp

POINTS = np.array([[10, 10], [2, 80], [100, 100], [150, 50], [100, 10]], dtype=float)
VMAX, AMAX, JMAX = 259.0, 890.0, 8900.0
TIGHTNESS = [0.0, 1.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 15.0, 20.0, 25.0, 30.0]
TOLERANCES = [0.5, 1.0, 2.0, 3.3, 5.0, 7.5, 10.0]
RADII = [0.5, 1.0, 2.0, 3.3, 5.0, 7.5, 10.0, 15.0, 20.0, 25.0, 30.0]
SAMPLE_PERIOD = 1e-4  # s: set-points 0.026 units apart at vmax

# The time-optimal motion under the same limits: direct transcription with
# piecewise-constant jerk, solved with IPOPT and converged in the number of
# intervals, as recorded in issue 10 ("Paths as fast as the limits allow").
# Deviation 0 is stopping at every way point (a corner passed at a non-zero
# speed needs a non-zero deviation); the others are tube optima: the motion
# stays within δ of the polyline. Durations in seconds.
OPTIMUM = {
    "norm": {0.0: 2.7678, 1.0: 2.1841, 3.3: 1.9485, 5.0: 1.8171, 10.0: 1.6799},
    "per-axis": {0.0: 2.6100, 1.0: 2.0652, 3.3: 1.8399, 5.0: 1.7376, 10.0: 1.6201},
}


@dataclass
class Row:
    planner: str
    limits: str  # "norm" or "per-axis"
    setting: str  # "tightness 10", "radius 5", "stops", "tolerance 5"
    duration: float
    deviation: float  # largest distance from an interior way point to the path
    tube: float  # largest distance from the path to the polyline

    def ratio(self, deviation: float | None = None) -> float | None:
        """Duration over the optimum at the same deviation (the corner
        deviation unless given), or None when the deviation is past the
        optimum's last recorded point."""
        deviation = self.deviation if deviation is None else deviation
        curve = OPTIMUM[self.limits]
        d = sorted(curve)
        if deviation > d[-1] * (1 + 1e-9):
            return None
        return self.duration / float(np.interp(deviation, d, [curve[k] for k in d]))


def polyline_distance(x: np.ndarray, p: np.ndarray) -> float:
    """Distance from the point ``x`` to the polyline through the rows of ``p``."""
    a, b = p[:-1], p[1:]
    ab = b - a
    den = np.einsum("kd,kd->k", ab, ab)
    s = np.einsum("kd,kd->k", x - a, ab)
    s = np.clip(np.divide(s, den, out=np.zeros_like(s), where=den > 0), 0.0, 1.0)
    return float(np.min(np.linalg.norm(a + s[:, None] * ab - x, axis=1)))


def tube_deviation(p: np.ndarray) -> float:
    """Largest distance from a row of ``p`` to the polyline ``POINTS``."""
    best = np.full(len(p), np.inf)
    for a, b in zip(POINTS[:-1], POINTS[1:]):
        ab = b - a
        t = np.clip((p - a) @ ab / (ab @ ab), 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(a + t[:, None] * ab - p, axis=1))
    return float(best.max())


def corner_deviation(p: np.ndarray) -> float:
    """Largest distance from an interior way point to the sampled path."""
    return max(polyline_distance(w, p) for w in POINTS[1:-1])


def check_limits(name: str, v: np.ndarray, a: np.ndarray, per_axis: bool) -> None:
    """The planners must keep the limits they were given (relative 1e-9
    for jerkplan; justblend is checked to 1e-6 on its set-points)."""
    tol = 1e-6
    if per_axis:
        vv, aa = np.abs(v).max(), np.abs(a).max()
    else:
        vv, aa = np.linalg.norm(v, axis=1).max(), np.linalg.norm(a, axis=1).max()
    if vv > VMAX * (1 + tol) or aa > AMAX * (1 + tol):
        sys.exit(f"{name}: limits broken (v {vv}, a {aa})")


def jerkplan_rows() -> list[Row]:
    rows = []
    limits = {
        "norm": jp.Limits(vmax=VMAX, amax=AMAX, jmax=JMAX),
        "per-axis": jp.AxisLimits(vmax=[VMAX] * 2, amax=[AMAX] * 2, jmax=[JMAX] * 2),
    }
    for kind, lim in limits.items():
        for shape in ("sine", "smooth", "constant-jerk"):
            for t in TIGHTNESS:
                path = jp.plan_path(POINTS, lim, tightness=t, shape=shape)
                s = path.sample(SAMPLE_PERIOD)
                check_limits(f"jerkplan {shape} {t}", s.v, s.a, kind == "per-axis")
                setting = f"tightness {t:g}"
                corners = path.corners[1:-1]
                if "stop" in corners:
                    setting += " (" + "/".join(c[0] for c in corners) + ")"
                rows.append(
                    Row(
                        f"jerkplan {shape}",
                        kind,
                        setting,
                        path.duration,
                        corner_deviation(s.p),
                        tube_deviation(s.p),
                    )
                )
            for tol in TOLERANCES:
                path = jp.plan_path(POINTS, lim, tolerance=tol, shape=shape)
                s = path.sample(SAMPLE_PERIOD)
                check_limits(f"jerkplan {shape} tolerance {tol}", s.v, s.a, kind == "per-axis")
                tube = tube_deviation(s.p)
                if tube > tol * (1 + 1e-9):
                    sys.exit(f"jerkplan {shape} tolerance {tol}: left the tube ({tube})")
                rows.append(
                    Row(
                        f"jerkplan {shape} tolerance",
                        kind,
                        f"tolerance {tol:g}",
                        path.duration,
                        corner_deviation(s.p),
                        tube,
                    )
                )
    return rows


def justblend_rows() -> list[Row]:
    import justblend as jb

    lim = jb.Limits(np.array([VMAX] * 2), np.array([AMAX] * 2), np.array([JMAX] * 2))
    rows = []
    for r in [None, *RADII]:
        g = jb.SCurveTrajectoryGenerator(2)
        g.set_limits(lim)
        if r is None:
            g.set_options(jb.GenerationOptions(corner_handling=jb.CornerHandling.STRICT_CORNERS))
        else:
            g.set_options(
                jb.GenerationOptions(blend_radius=r, corner_handling=jb.CornerHandling.USE_BLENDING)
            )
        tr = g.generate(POINTS)
        s = tr.samples(SAMPLE_PERIOD)
        check_limits(f"justblend {r}", s.qd, s.qdd, True)
        setting = "stops" if r is None else f"radius {r:g}"
        deviation = corner_deviation(s.q)
        rows.append(
            Row(
                "justblend s-curve",
                "per-axis",
                setting,
                tr.duration(),
                deviation,
                tube_deviation(s.q),
            )
        )
    return rows


def table(rows: list[Row]) -> str:
    out = [
        "| planner | limits | setting | duration (s) | max corner deviation | "
        "optimum at that deviation (s) | ratio | tube deviation | ratio at the tube |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        q, qt = r.ratio(), r.ratio(r.tube)
        opt = "—" if q is None else f"{r.duration / q:.4f}"
        ratio = "— (past δ = 10)" if q is None else f"{q:.3f}"
        tube = "— (past δ = 10)" if qt is None else f"{qt:.3f}"
        out.append(
            f"| {r.planner} | {r.limits} | {r.setting} | {r.duration:.4f} | "
            f"{r.deviation:.3f} | {opt} | {ratio} | {r.tube:.3f} | {tube} |"
        )
    return "\n".join(out)


def figure(rows: list[Row], path: pathlib.Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8), sharey=True)
    for ax, kind in zip(axes, ("norm", "per-axis")):
        curve = OPTIMUM[kind]
        d = sorted(curve)
        ax.plot(d, [curve[k] for k in d], "k-o", lw=2, label="time-optimal in a tube (recorded)")
        for planner in dict.fromkeys(r.planner for r in rows if r.limits == kind):
            sel = sorted((r for r in rows if r.planner == planner and r.limits == kind),
                         key=lambda r: r.tube)  # fmt: skip
            style = "--" if planner.endswith("tolerance") else "-"
            ax.plot([r.tube for r in sel], [r.duration for r in sel], style, marker=".",
                    label=planner)  # fmt: skip
        ax.set_title(f"thesis §5.2 path, {kind} limits")
        ax.set_xlabel("actual largest distance from the polyline (same units as the way points)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_ylabel("duration (s)")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)


DOC_HEAD = """# Corners: duration against corner deviation

Made by `python scripts/corner_study.py` (this file and
`images/corner-study.png` are its output; re-run it after a change to the
planner). The thesis §5.2 path, vmax 259, amax 890, jmax 8900, in norm limits
and per axis (those values on each axis); justblend 0.1.0 (PyPI, its S-curve
generator) has per-axis limits only.

- *max corner deviation*: measured on the samples (period 1e-4 s), the
  largest distance from an interior way point to the sampled path; 0 where
  the path stops at every corner.
- *tube deviation*: the largest distance from a sample to the polyline, what
  a `tolerance` bounds (design §14) and what the optimum's tube bounds; the
  figure plots against it, and *ratio at the tube* compares with the optimum
  at it. For a blend it is below the corner deviation (the blend's apex is
  nearer the lines than the way point).
- *jerkplan … tolerance*: `plan_path(points, limits, tolerance=δ)` (design
  §14), lines along the segments and a time-synchronised corner motion at
  each way point, planned to stay within δ.
- *optimum*: the time-optimal motion under the same limits (direct
  transcription, piecewise-constant jerk, IPOPT, converged in the number of
  intervals), recorded in issue 10: norm limits, stop at every way point
  2.7678 s, tube δ = 1 / 3.3 / 5 / 10 → 2.1841 / 1.9485 / 1.8171 / 1.6799 s;
  per axis, stops 2.6100 s, tube 2.0652 / 1.8399 / 1.7376 / 1.6201 s. Its
  curve is interpolated linearly in the deviation; the true curve is convex,
  so between its points the optimum is lower and the ratios there are lower
  bounds. Past δ = 10 there is no recorded optimum.
- *setting*: for jerkplan, the requested tightness; `(s/b/s)` lists the
  corners p2, p3, p4 where the planner stopped (s) or blended (b) because
  that is faster (issue 10, item 1).

![Duration against corner deviation](images/corner-study.png)

"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=".", help="repository root to write docs/ into")
    ap.add_argument("--no-justblend", action="store_true", help="jerkplan and the optimum only")
    args = ap.parse_args()
    rows = jerkplan_rows()
    if not args.no_justblend:
        rows += justblend_rows()
    text = table(rows)
    print(text)
    root = pathlib.Path(args.out)
    figure(rows, root / "docs" / "images" / "corner-study.png")
    (root / "docs" / "corners.md").write_text(DOC_HEAD + text + "\n")


if __name__ == "__main__":
    main()
