"""Engineering plots of trajectories: p, v, a, j stacked against t, the limits
as dashed lines, the control points marked; for 2-D and 3-D paths the path
itself, straight parts and blends in different colours (thesis §5.2).

Figures are built with :class:`matplotlib.figure.Figure` directly (no pyplot,
no global state, no display needed).
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from jerkplan.io import atomic_write
from jerkplan.trajectory import SampleTable, Trajectory

#: Plot formats ``--plot`` accepts, by file suffix.
PLOT_FORMATS = {".png": "png", ".svg": "svg", ".pdf": "pdf"}

#: Samples per trajectory drawn (the plot's own period is duration / this).
PLOT_SAMPLES = 4000

SHAPE_COLOURS = {"sine": "#1f77b4", "smooth": "#2ca02c", "constant-jerk": "#d62728"}
AXIS_COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2")
PIECE_COLOURS = {"straight": "#1f77b4", "blend": "#ff7f0e"}
LIMIT_STYLE = {"color": "#555555", "linestyle": (0, (5, 3)), "linewidth": 1.0, "zorder": 1}


def _labels(units: str | None) -> list[str]:
    if not units:
        return ["p", "v", "a", "j"]
    return [f"p [{units}]", f"v [{units}/s]", f"a [{units}/s²]", f"j [{units}/s³]"]


def plot_samples(traj: Trajectory) -> SampleTable:
    """Dense samples for drawing: ``PLOT_SAMPLES`` over the duration."""
    dt = traj.duration / PLOT_SAMPLES if traj.duration > 0 else 1.0
    return traj.sample(dt)


def _draw_stack(
    axes: Sequence[Axes],
    traj: Trajectory,
    colours: Sequence[str],
    names: Sequence[str] | None = None,
) -> None:
    """Draws p, v, a, j (one line per axis) and the control points into four
    stacked axes, with the limits dashed."""
    s = plot_samples(traj)
    cp = traj.control_points
    lim = traj.limits
    series = (s.p, s.v, s.a, s.j)
    points = (cp.p, cp.v, cp.a, None)
    bounds = (None, lim.vmax, lim.amax, lim.jmax)
    bound_names = (None, "vmax", "amax", "jmax")
    for row, ax in enumerate(axes):
        for k in range(traj.dimension):
            colour = colours[k % len(colours)]
            label = names[k] if names else None
            ax.plot(s.t, series[row][:, k], color=colour, linewidth=1.6, label=label, zorder=3)
            pts = points[row]
            if pts is not None:
                ax.plot(
                    cp.t,
                    pts[:, k],
                    linestyle="none",
                    marker="o",
                    markersize=4.5,
                    markerfacecolor="white",
                    markeredgecolor=colour,
                    markeredgewidth=1.3,
                    zorder=4,
                )
        if row == 3:
            # Jerk has no value at a control point: mark their times instead.
            for t in cp.t:
                ax.axvline(t, color="#bbbbbb", linewidth=0.7, linestyle=":", zorder=0)
        bound = bounds[row]
        if bound is not None:
            _draw_bounds(ax, series[row], bound, bound_names[row])


def _draw_bounds(ax: Axes, data: np.ndarray, bound: float, name: str) -> None:
    """Dashed limit lines: ``+bound`` when the data goes up, ``-bound`` when it
    goes down (more than a sliver); the y range covers both data and lines."""
    lo, hi = float(np.min(data, initial=0.0)), float(np.max(data, initial=0.0))
    slack = 0.05 * bound
    signs = [s for s, on in ((1.0, hi > slack), (-1.0, lo < -slack)) if on] or [1.0]
    for sign in signs:
        ax.axhline(sign * bound, **LIMIT_STYLE)
        ax.annotate(
            ("\u2212" if sign < 0 else "") + name,
            xy=(1.0, sign * bound),
            xycoords=("axes fraction", "data"),
            xytext=(-3, 2 if sign > 0 else -2),
            textcoords="offset points",
            ha="right",
            va="bottom" if sign > 0 else "top",
            fontsize=7.5,
            color="#555555",
        )
    top = max(hi, bound if 1.0 in signs else hi)
    bottom = min(lo, -bound if -1.0 in signs else lo)
    # Room for the labels above +bound and below -bound.
    ax.set_ylim(bottom - (0.17 if -1.0 in signs else 0.08) * bound, top + 0.12 * bound)


def _style(ax: Axes) -> None:
    ax.grid(True, color="#e6e6e6", linewidth=0.7)
    ax.set_axisbelow(True)
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)
    ax.tick_params(labelsize=8)
    ax.margins(x=0.01)


def trajectory_figure(traj: Trajectory, title: str | None = None, units: str | None = None):
    """p, v, a, j of one trajectory; for 2-D and 3-D, the path beside them."""
    spatial = traj.dimension in (2, 3)
    fig = Figure(figsize=(12.5 if spatial else 8.0, 8.5), layout="constrained")
    if spatial:
        grid = fig.add_gridspec(4, 2, width_ratios=(1.15, 1.0))
        axes = [fig.add_subplot(grid[r, 0]) for r in range(4)]
        projection = "3d" if traj.dimension == 3 else None
        path_ax = fig.add_subplot(grid[:, 1], projection=projection)
    else:
        axes = list(fig.subplots(4, 1, sharex=True))
        path_ax = None
    for ax in axes[1:]:
        ax.sharex(axes[0])
    names = [f"axis {k}" for k in range(traj.dimension)] if traj.dimension > 1 else None
    _draw_stack(axes, traj, AXIS_COLOURS if names else [SHAPE_COLOURS.get(traj.shape, "C0")], names)
    for ax, label in zip(axes, _labels(units)):
        _style(ax)
        ax.set_ylabel(label)
    for ax in axes[:-1]:
        ax.tick_params(labelbottom=False)
    axes[-1].set_xlabel("t [s]")
    if names:
        axes[0].legend(fontsize=8, loc="best", frameon=False)
    if path_ax is not None:
        draw_path(path_ax, traj, units)
    case = f", {traj.case}" if traj.case else ""
    fig.suptitle(
        title
        or f"{Path(traj.source).name or 'trajectory'}: {traj.shape}{case}, "
        f"duration {traj.duration:.4g} s",
        fontsize=11,
    )
    return fig


def draw_path(ax: Axes, traj: Trajectory, units: str | None = None) -> None:
    """The path in space (2-D or 3-D), each piece coloured by its kind."""
    s = plot_samples(traj)
    seen: set[str] = set()
    for piece in traj.pieces:
        inside = (s.t >= piece.start) & (s.t <= piece.end)
        # Include the neighbouring samples so the colours join up.
        idx = np.flatnonzero(inside)
        if idx.size == 0:
            continue
        idx = np.arange(max(idx[0] - 1, 0), min(idx[-1] + 2, len(s.t)))
        colour = PIECE_COLOURS.get(piece.kind, "#7f7f7f")
        label = None if piece.kind in seen else piece.kind
        seen.add(piece.kind)
        coords = [s.p[idx, k] for k in range(traj.dimension)]
        ax.plot(*coords, color=colour, linewidth=2.0, label=label, solid_capstyle="round")
    waypoints = getattr(traj, "waypoints", None)
    if waypoints is not None:
        w = np.asarray(waypoints, dtype=float)
        ax.plot(*[w[:, k] for k in range(traj.dimension)], "k--", linewidth=0.7, alpha=0.5)
        ax.plot(*[w[:, k] for k in range(traj.dimension)], "ks", markersize=5, label="way points")
        if traj.dimension == 2:
            for i, (x, y) in enumerate(w):
                ax.annotate(f"p{i + 1}", (x, y), xytext=(5, 5), textcoords="offset points")
    unit = f" [{units}]" if units else ""
    ax.set_xlabel(f"x{unit}")
    ax.set_ylabel(f"y{unit}")
    if traj.dimension == 3:
        ax.set_zlabel(f"z{unit}")
    else:
        ax.set_aspect("equal", adjustable="datalim")
        _style(ax)
    ax.set_title("path", fontsize=10)
    ax.legend(fontsize=8, frameon=False)


def shapes_figure(trajs: Sequence[Trajectory], title: str, units: str | None = None):
    """One column per shape, p, v, a, j stacked, rows sharing their y scale:
    the three shapes side by side on the same request."""
    n = len(trajs)
    fig = Figure(figsize=(4.3 * n, 8.5), layout="constrained")
    grid = fig.subplots(4, n, sharex=True, sharey="row", squeeze=False)
    for col, traj in enumerate(trajs):
        axes = list(grid[:, col])
        _draw_stack(axes, traj, [SHAPE_COLOURS.get(traj.shape, f"C{col}")])
        case = f"\n{traj.case}" if traj.case else ""
        axes[0].set_title(
            f"{traj.shape}: {traj.duration:.4f} s{case}", fontsize=10, color="#333333"
        )
        for ax in axes:
            _style(ax)
        axes[-1].set_xlabel("t [s]")
    for ax, label in zip(grid[:, 0], _labels(units)):
        ax.set_ylabel(label)
    fig.suptitle(title, fontsize=11.5)
    return fig


def save_figure(fig: Figure, path: str | os.PathLike[str], dpi: int = 150) -> None:
    """Saves by the suffix's format (.png, .svg, .pdf), atomically."""
    suffix = Path(path).suffix.lower()
    fmt = PLOT_FORMATS.get(suffix)
    if fmt is None:
        raise ValueError(f"unsupported plot format '{suffix}' (use {', '.join(PLOT_FORMATS)})")
    with atomic_write(path, "wb") as f:
        fig.savefig(f, format=fmt, dpi=dpi)
