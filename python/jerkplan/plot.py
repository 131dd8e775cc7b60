"""Engineering plots of trajectories: p, v, a, j stacked against t, the limits
as dashed lines, the control points marked; for paths one line per axis,
the blends shaded, and against limits on the norms also |v|, |a|, |j|; for
2-D and 3-D paths the path itself, straight parts and blends in different
colours, the way points marked (thesis §5.2).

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

from jerkplan._jerkplan import AxisLimits
from jerkplan.io import atomic_write
from jerkplan.progress import Steps
from jerkplan.trajectory import SampleTable, Trajectory

#: Plot formats ``--plot`` accepts, by file suffix.
PLOT_FORMATS = {".png": "png", ".svg": "svg", ".pdf": "pdf"}

#: Samples per trajectory at least (the plot's own period is duration / this).
PLOT_SAMPLES = 4000

#: Samples per piece at least, so that the shortest blends and ramps are
#: resolved (their peaks are what the plot must show) ...
SAMPLES_PER_PIECE = 64

#: ... but no more numbers than this are sampled for one plot.
MAX_PLOT_NUMBERS = 20_000_000

#: Columns drawn per axis: each keeps the min and max of its samples (an
#: envelope), so peaks stay visible however many samples fall in a pixel.
PLOT_COLUMNS = 2000

#: Way points labelled (and their tightness drawn) in a 2-D path plot.
MAX_LABELLED_WAYPOINTS = 60

#: A plot of at least this many samples shows its progress on stderr from
#: the start (a terminal only; ``progress=False`` never): 200,000 samples
#: take about a second to sample, draw and render. Smaller plots show it
#: only if they still run longer than ``progress.STEPS_DELAY``.
PLOT_SAMPLES_WITH_PROGRESS = 200_000

SHAPE_COLOURS = {"sine": "#1f77b4", "smooth": "#2ca02c", "constant-jerk": "#d62728"}
#: matplotlib's tab10: axis k gets colour k % 10 and line style k // 10,
#: so 40 axes are told apart.
AXIS_COLOURS = (
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf",
)  # fmt: skip
AXIS_LINESTYLES = ("-", "--", "-.", ":")
PIECE_COLOURS = {
    "line": "#1f77b4",
    "blend": "#ff7f0e",
    "motion": "#2ca02c",
    "corner": "#d62728",
    "spline": "#9467bd",
}
LIMIT_STYLE = {"color": "#555555", "linestyle": (0, (5, 3)), "linewidth": 1.0, "zorder": 1}
NORM_COLOUR = "#222222"
COMPARE_STYLE = {"color": "#8c8c8c", "linestyle": (0, (4, 2)), "linewidth": 1.2}
AXIS_NAMES = ("x", "y", "z")


def _labels(units: str | None) -> list[str]:
    if not units:
        return ["p", "v", "a", "j"]
    return [f"p [{units}]", f"v [{units}/s]", f"a [{units}/s²]", f"j [{units}/s³]"]


def axis_style(colours: Sequence[str], k: int) -> tuple[str, str]:
    """Colour and line style of axis ``k``: the colours cycle, and each
    cycle gets the next line style."""
    n = len(colours)
    return colours[k % n], AXIS_LINESTYLES[(k // n) % len(AXIS_LINESTYLES)]


def plot_period(traj: Trajectory) -> float:
    """The sampling period of a plot: ``PLOT_SAMPLES``, or
    ``SAMPLES_PER_PIECE`` per piece, over the duration (at most
    ``MAX_PLOT_NUMBERS`` numbers)."""
    if traj.duration <= 0:
        return 1.0
    per_sample = 1 + 4 * traj.dimension
    n = max(PLOT_SAMPLES, SAMPLES_PER_PIECE * len(traj.pieces))
    n = max(2, min(n, MAX_PLOT_NUMBERS // per_sample))
    return traj.duration / n


def plot_sample_count(traj: Trajectory) -> int:
    """How many samples a plot of ``traj`` draws from (before the envelope)."""
    return traj.sample_count(plot_period(traj))


def plot_samples(traj: Trajectory) -> SampleTable:
    """Dense samples for drawing, at :func:`plot_period`."""
    return traj.sample(plot_period(traj))


def _no_step(what: str) -> None:
    """The step callback when nobody watches."""


def envelope(t: np.ndarray, y: np.ndarray, columns: int = PLOT_COLUMNS):
    """At most ``2 * columns`` points of ``(t, y)`` (``y`` shaped ``(n,)`` or
    ``(n, d)``) that draw like all of them: per column of equal sample
    count, its minimum and its maximum in time order. Short series are
    returned as they are."""
    n = len(t)
    if n <= 2 * columns:
        return t, y
    per = -(-n // columns)  # ceil
    pad = per * columns - n
    idx = np.concatenate([np.arange(n), np.full(pad, n - 1)]).reshape(columns, per)
    y2 = y.reshape(n, -1)
    out_t = np.empty((columns * 2, y2.shape[1]))
    out_y = np.empty((columns * 2, y2.shape[1]))
    for k in range(y2.shape[1]):
        block = y2[idx, k]
        lo, hi = np.argmin(block, axis=1), np.argmax(block, axis=1)
        first = np.minimum(lo, hi)
        second = np.maximum(lo, hi)
        rows = np.arange(columns)
        pick = np.stack([idx[rows, first], idx[rows, second]], axis=1).ravel()
        out_t[:, k] = t[pick]
        out_y[:, k] = y2[pick, k]
    if y.ndim == 1:
        return out_t[:, 0], out_y[:, 0]
    return out_t, out_y


def _plot_axes(ax: Axes, t: np.ndarray, data: np.ndarray, colours: Sequence[str], **kw) -> None:
    """One decimated line per column of ``data`` (``(n, d)``)."""
    for k in range(data.shape[1]):
        te, ye = envelope(t, data[:, k])
        colour, style = axis_style(colours, k)
        ax.plot(te, ye, color=colour, linestyle=style, **kw)


def _shade_blends(ax: Axes, traj: Trajectory) -> None:
    """The blends' time spans shaded, as one collection (fast for many)."""
    from matplotlib.collections import PolyCollection

    spans = [(p.start, p.end) for p in traj.pieces if p.kind == "blend"]
    if not spans:
        return
    verts = [[(a, 0.0), (a, 1.0), (b, 1.0), (b, 0.0)] for a, b in spans]
    ax.add_collection(
        PolyCollection(
            verts,
            facecolors=PIECE_COLOURS["blend"],
            alpha=0.09,
            linewidths=0,
            transform=ax.get_xaxis_transform(),
        )
    )


def _draw_stack(
    axes: Sequence[Axes],
    traj: Trajectory,
    colours: Sequence[str],
    names: Sequence[str] | None = None,
    compare: Trajectory | None = None,
    samples: SampleTable | None = None,
    step=_no_step,
) -> None:
    """Draws p, v, a, j (one line per axis) into four stacked axes, with the
    limits dashed: a segment's control points marked; a path's blends
    shaded, and its norms |v|, |a|, |j| drawn against norm limits.
    ``samples`` are ``plot_samples(traj)`` when already made; ``step`` is
    told of each row before it is drawn."""
    if traj.kind in ("path", "through", "tube"):
        _draw_path_stack(axes, traj, colours, names, compare, samples, step)
        return
    s = samples if samples is not None else plot_samples(traj)
    cp = traj.control_points
    lim = traj.limits
    series = (s.p, s.v, s.a, s.j)
    points = (cp.p, cp.v, cp.a, None)
    bounds = (None, lim.vmax, lim.amax, lim.jmax)
    bound_names = (None, "vmax", "amax", "jmax")
    for row, ax in enumerate(axes):
        step(f"drawing {'pvaj'[row]}")
        for k in range(traj.dimension):
            colour, style = axis_style(colours, k)
            label = names[k] if names else None
            te, ye = envelope(s.t, series[row][:, k])
            ax.plot(te, ye, color=colour, ls=style, linewidth=1.6, label=label, zorder=3)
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


def _draw_path_stack(
    axes: Sequence[Axes],
    traj: Trajectory,
    colours: Sequence[str],
    names: Sequence[str] | None,
    compare: Trajectory | None,
    samples: SampleTable | None = None,
    step=_no_step,
) -> None:
    s = samples if samples is not None else plot_samples(traj)
    lim = traj.limits
    series = (s.p, s.v, s.a, s.j)
    keys = (None, "vmax", "amax", "jmax")
    per_axis = isinstance(lim, AxisLimits)
    norms = not per_axis and traj.dimension > 1
    other = plot_samples(compare) if compare is not None else None
    for row, ax in enumerate(axes):
        step(f"drawing {'pvaj'[row]}")
        _shade_blends(ax, traj)
        data = series[row]
        _plot_axes(ax, s.t, data, colours, lw=1.4, zorder=3)
        key = keys[row]
        if key is None:
            continue
        if per_axis:
            _draw_axis_bounds(ax, data, getattr(lim, key), colours, key)
            continue
        drawn = data
        if norms:
            norm = np.linalg.norm(data, axis=1)
            ax.plot(*envelope(s.t, norm), color=NORM_COLOUR, lw=1.8, zorder=4)
            drawn = np.concatenate([data.ravel(), norm])
            if other is not None:
                cnorm = np.linalg.norm((other.p, other.v, other.a, other.j)[row], axis=1)
                ax.plot(*envelope(other.t, cnorm), zorder=2, **COMPARE_STYLE)
                drawn = np.concatenate([drawn, cnorm])
        _draw_bounds(ax, drawn, getattr(lim, key), key)
    # One legend for the stack, in the position row.
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    handles = [
        Line2D(
            [],
            [],
            color=axis_style(colours, k)[0],
            ls=axis_style(colours, k)[1],
            lw=1.4,
            label=names[k] if names else "p",
        )
        for k in range(traj.dimension)
    ]
    if norms:
        handles.append(Line2D([], [], color=NORM_COLOUR, lw=1.8, label="norm |v|, |a|, |j|"))
        if other is not None:
            handles.append(Line2D([], [], label="norm, tightness 0", **COMPARE_STYLE))
    if any(p.kind == "blend" for p in traj.pieces):
        handles.append(Patch(color=PIECE_COLOURS["blend"], alpha=0.2, label="blends"))
    axes[0].legend(
        handles=handles, fontsize=8, loc="upper left", frameon=False, ncol=min(len(handles), 6)
    )


def _draw_axis_bounds(
    ax: Axes, data: np.ndarray, bounds: np.ndarray, colours: Sequence[str], name: str
) -> None:
    """Per-axis limits: ``±bound`` of each axis dashed in the axis's colour."""
    for k, bound in enumerate(bounds):
        for sign in (1.0, -1.0):
            ax.axhline(
                sign * bound,
                color=axis_style(colours, k)[0],
                linestyle=(0, (5, 3)),
                linewidth=0.9,
                alpha=0.75,
                zorder=1,
            )
    ax.annotate(
        f"±{name} per axis",
        xy=(1.0, 1.0),
        xycoords="axes fraction",
        xytext=(-3, -3),
        textcoords="offset points",
        ha="right",
        va="top",
        fontsize=7.5,
        color="#555555",
    )
    top = max(float(np.max(np.abs(data), initial=0.0)), float(np.max(bounds)))
    ax.set_ylim(-1.15 * top, 1.15 * top)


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


def _axis_names(traj: Trajectory) -> list[str] | None:
    if traj.dimension == 1:
        return None
    if traj.dimension <= 3:
        return list(AXIS_NAMES[: traj.dimension])
    return [f"axis {k}" for k in range(traj.dimension)]


def _spatial(traj: Trajectory) -> bool:
    """Whether the plot draws the path itself beside p, v, a, j."""
    return traj.dimension in (2, 3) and traj.kind in ("path", "through", "tube")


def _figure_steps(traj: Trajectory) -> int:
    """Steps of :func:`trajectory_figure`: sampling, four rows, the path."""
    return 5 + int(_spatial(traj))


def _plot_steps(traj: Trajectory, what: str, extra: int, enable: bool) -> Steps:
    """The progress line of a plot of ``traj`` (``extra`` steps after the
    figure's own): from the start for ``PLOT_SAMPLES_WITH_PROGRESS``
    samples or more."""
    n = plot_sample_count(traj)
    return Steps(
        f"{what} ({n:,} samples)",
        _figure_steps(traj) + extra,
        enable=enable,
        large=n >= PLOT_SAMPLES_WITH_PROGRESS,
    )


def trajectory_figure(
    traj: Trajectory,
    title: str | None = None,
    units: str | None = None,
    compare: Trajectory | None = None,
    compare_label: str = "tightness 0",
    progress: bool = True,
):
    """p, v, a, j of one trajectory; for 2-D and 3-D, the path beside them.
    ``compare`` (a second path through the same way points, such as the
    tightness-0 polyline) is drawn thin and grey in the path and the norms.

    With ``progress`` (the default), a plot of
    ``PLOT_SAMPLES_WITH_PROGRESS`` samples or more, or one that runs longer
    than ``progress.STEPS_DELAY``, reports its steps on one line of stderr
    when stderr is a terminal (:class:`jerkplan.progress.Steps`); the line
    is erased when the figure is done. :func:`write_plot` reports the
    rendering too.

    >>> import jerkplan as jp
    >>> from jerkplan.trajectory import SegmentTrajectory
    >>> seg = jp.plan_segment(0.0, 1.0, limits=jp.Limits(1.0, 2.0, 10.0))
    >>> fig = trajectory_figure(SegmentTrajectory(seg), progress=False)
    >>> len(fig.axes)
    4
    """
    with _plot_steps(traj, "figure", 0, progress) as steps:
        return _trajectory_figure(traj, title, units, compare, compare_label, steps)


def write_plot(
    traj: Trajectory,
    path: str | os.PathLike[str],
    title: str | None = None,
    units: str | None = None,
    compare: Trajectory | None = None,
    compare_label: str = "tightness 0",
    dpi: int = 150,
    progress: bool = True,
) -> None:
    """:func:`trajectory_figure` saved to ``path`` (:func:`save_figure`),
    with one progress line for both (the command line's ``--plot``): the
    sampling, each row drawn, and matplotlib's rendering, whose clock keeps
    running while it renders. Shown as :func:`trajectory_figure` says.

    >>> import os, tempfile
    >>> import jerkplan as jp
    >>> from jerkplan.trajectory import SegmentTrajectory
    >>> seg = jp.plan_segment(0.0, 1.0, limits=jp.Limits(1.0, 2.0, 10.0))
    >>> out = os.path.join(tempfile.mkdtemp(), "seg.png")
    >>> write_plot(SegmentTrajectory(seg), out, progress=False)
    >>> os.path.getsize(out) > 0
    True
    """
    fmt = _plot_format(path)
    with _plot_steps(traj, f"plot {Path(path).name}", 1, progress) as steps:
        fig = _trajectory_figure(traj, title, units, compare, compare_label, steps)
        steps.step(f"rendering {fmt.upper()}")
        _save(fig, path, fmt, dpi)


def _trajectory_figure(
    traj: Trajectory,
    title: str | None,
    units: str | None,
    compare: Trajectory | None,
    compare_label: str,
    steps: Steps,
):
    spatial = _spatial(traj)
    fig = Figure(figsize=(14.0 if spatial else 8.0, 8.5), layout="constrained")
    if spatial:
        grid = fig.add_gridspec(4, 2, width_ratios=(1.0, 1.05))
        axes = [fig.add_subplot(grid[r, 0]) for r in range(4)]
        projection = "3d" if traj.dimension == 3 else None
        path_ax = fig.add_subplot(grid[:, 1], projection=projection)
    else:
        axes = list(fig.subplots(4, 1, sharex=True))
        path_ax = None
    for ax in axes[1:]:
        ax.sharex(axes[0])
    names = _axis_names(traj)
    colours = AXIS_COLOURS if names else [SHAPE_COLOURS.get(traj.shape, "C0")]
    steps.step("sampling")
    # Sampled once for the stack and the path (the largest cost of a plot).
    samples = plot_samples(traj)
    _draw_stack(axes, traj, colours, names, compare, samples, steps.step)
    for ax, label in zip(axes, _labels(units)):
        _style(ax)
        ax.set_ylabel(label)
    for ax in axes[:-1]:
        ax.tick_params(labelbottom=False)
    axes[-1].set_xlabel("t [s]")
    if names and traj.kind not in ("path", "through", "tube"):
        axes[0].legend(fontsize=8, loc="best", frameon=False, ncol=min(len(names), 4))
    if path_ax is not None:
        steps.step("drawing the path")
        draw_path(path_ax, traj, units, compare, compare_label, samples)
    case = f", {traj.case}" if traj.case else ""
    fig.suptitle(
        title
        or f"{Path(traj.source).name or 'trajectory'}: {traj.shape}{case}, "
        f"duration {traj.duration:.4g} s",
        fontsize=11,
    )
    return fig


def draw_path(
    ax: Axes,
    traj: Trajectory,
    units: str | None = None,
    compare: Trajectory | None = None,
    compare_label: str = "tightness 0",
    samples: SampleTable | None = None,
) -> None:
    """The path in space (2-D or 3-D), each piece coloured by its kind, the
    way points marked (in 2-D, up to ``MAX_LABELLED_WAYPOINTS``, labelled
    p0, p1, ... as the API numbers them, with a circle of radius
    ε, the effective tightness, where a blend leaves and joins the lines).
    ``samples`` are ``plot_samples(traj)`` when already made."""
    s = samples if samples is not None else plot_samples(traj)
    dim = traj.dimension
    waypoints = getattr(traj, "waypoints", None)
    if compare is not None:
        c = plot_samples(compare)
        label = f"{compare_label} ({compare.duration:.3f} s)"
        ax.plot(*[c.p[:, k] for k in range(dim)], label=label, zorder=2, **COMPARE_STYLE)
    elif waypoints is not None:
        w = np.asarray(waypoints, dtype=float)
        ax.plot(*[w[:, k] for k in range(dim)], "k--", linewidth=0.7, alpha=0.5)
    _draw_pieces_in_space(ax, s, traj, lw=2.2, label=True)
    if waypoints is not None:
        w = np.asarray(waypoints, dtype=float)
        ax.plot(
            *[w[:, k] for k in range(dim)],
            linestyle="none",
            marker="s",
            markersize=5.5,
            color="black",
            label="way points",
            zorder=5,
        )
        eps = getattr(traj, "effective_tightness", None)
        if dim == 2 and len(w) <= MAX_LABELLED_WAYPOINTS:
            from matplotlib.patches import Circle

            # Labelled from 0, as the API numbers way points (PathPiece.waypoint).
            for i, (x, y) in enumerate(w):
                ax.annotate(f"p{i}", (x, y), xytext=(6, 6), textcoords="offset points")
                if eps is not None and eps[i] > 0:
                    ring = Circle((x, y), eps[i], fill=False, lw=0.7, ec="#999999", ls=":")
                    ax.add_patch(ring)
    unit = f" [{units}]" if units else ""
    ax.set_xlabel(f"x{unit}")
    ax.set_ylabel(f"y{unit}")
    if dim == 3:
        ax.set_zlabel(f"z{unit}")
    else:
        ax.set_aspect("equal", adjustable="datalim")
        _style(ax)
    ax.set_title(f"path ({traj.duration:.3f} s)", fontsize=10)
    ax.legend(fontsize=8, frameon=False, loc="upper right")
    if dim == 2 and compare is not None and waypoints is not None and eps is not None:
        _zoom_on_blend(ax, s, traj, np.asarray(waypoints, dtype=float), np.asarray(eps))


def _draw_pieces_in_space(ax: Axes, s: SampleTable, traj: Trajectory, lw: float, label: bool):
    """The path's samples, one line per piece kind (straight, blend), each
    sample coloured by the kind of the piece it falls in, runs joined to
    their neighbours; other kinds' samples are gaps (NaN). Vectorised: two
    lines however many pieces."""
    if not traj.pieces:
        return
    ends = np.array([p.end for p in traj.pieces])
    kinds = [p.kind for p in traj.pieces]
    which = np.minimum(np.searchsorted(ends, s.t, side="left"), len(kinds) - 1)
    sample_kind = np.asarray(kinds, dtype=object)[which]
    step = max(1, len(s.t) // (20 * PLOT_COLUMNS))
    for kind in dict.fromkeys(kinds):
        mask = sample_kind == kind
        # Include the neighbouring samples so the colours join up.
        grown = mask.copy()
        grown[1:] |= mask[:-1]
        grown[:-1] |= mask[1:]
        coords = []
        for k in range(s.p.shape[1]):
            c = np.where(grown, s.p[:, k], np.nan)
            coords.append(c[::step] if step > 1 else c)
        ax.plot(
            *coords,
            color=PIECE_COLOURS.get(kind, "#7f7f7f"),
            lw=lw,
            label=kind if label else None,
            solid_capstyle="round",
            zorder=3,
        )


def _zoom_on_blend(ax: Axes, s: SampleTable, traj: Trajectory, w: np.ndarray, eps: np.ndarray):
    """An inset magnifying the blend with the largest tightness (the first
    of equals) against the polyline, low in a 2-D path plot (placed for the
    thesis §5.2 path, whose lower middle is empty)."""
    if not np.any(eps > 0):
        return
    i = int(np.argmax(eps))
    r = 1.6 * float(eps[i])
    inset = ax.inset_axes((0.24, 0.02, 0.28, 0.28))
    inset.plot(w[:, 0], w[:, 1], **COMPARE_STYLE)
    _draw_pieces_in_space(inset, s, traj, lw=2.0, label=False)
    inset.plot(*w[i], "ks", markersize=5)
    inset.set_xlim(w[i, 0] - r, w[i, 0] + r)
    inset.set_ylim(w[i, 1] - r, w[i, 1] + r)
    inset.set_aspect("equal")
    inset.tick_params(labelsize=6.5)
    inset.set_title(f"p{i}, ε = {eps[i]:g}", fontsize=7.5)
    ax.indicate_inset_zoom(inset, edgecolor="#777777")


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


def _plot_format(path: str | os.PathLike[str]) -> str:
    suffix = Path(path).suffix.lower()
    fmt = PLOT_FORMATS.get(suffix)
    if fmt is None:
        raise ValueError(f"unsupported plot format '{suffix}' (use {', '.join(PLOT_FORMATS)})")
    return fmt


def _save(fig: Figure, path: str | os.PathLike[str], fmt: str, dpi: int) -> None:
    with atomic_write(path, "wb") as f:
        fig.savefig(f, format=fmt, dpi=dpi)


def save_figure(
    fig: Figure, path: str | os.PathLike[str], dpi: int = 150, progress: bool = True
) -> None:
    """Saves by the suffix's format (.png, .svg, .pdf), atomically. With
    ``progress``, rendering that runs longer than ``progress.STEPS_DELAY``
    shows a line with its clock on stderr (a terminal only)."""
    fmt = _plot_format(path)
    with Steps(f"saving {Path(path).name}", 1, enable=progress) as steps:
        steps.step(f"rendering {fmt.upper()}")
        _save(fig, path, fmt, dpi)
