"""What the command line, the file writers and the plots consume: a planned
trajectory in ``d`` dimensions, whatever planned it.

:class:`SegmentTrajectory` wraps a core :class:`~jerkplan.Segment` (1-D, two
way points); :class:`PathTrajectory` wraps a core :class:`~jerkplan.Path`
(n-D, many way points), whose pieces are of kind ``"line"`` and
``"blend"``; :class:`ThroughTrajectory` wraps a core
:class:`~jerkplan.ThroughPath` (exactly through every way point), whose
pieces are of kind ``"motion"``, one per pair of way points;
:class:`TubeTrajectory` wraps a core :class:`~jerkplan.TubePath` (within a
tolerance of the polyline), whose pieces are of kind ``"line"`` and
``"corner"``. Arrays are shaped ``(samples, axes)``, also for one axis.
"""

from __future__ import annotations

import abc
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from jerkplan._jerkplan import AxisLimits, Limits, Path, Segment, ThroughPath, TubePath


@dataclass(frozen=True)
class PieceSpan:
    """A piece of a trajectory: what it is and when (seconds from the start)."""

    kind: str
    start: float
    end: float
    extra: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class ControlPoints:
    """``t`` shaped ``(m,)``; ``p, v, a`` shaped ``(m, d)``."""

    t: np.ndarray
    p: np.ndarray
    v: np.ndarray
    a: np.ndarray

    def __len__(self) -> int:
        return len(self.t)


@dataclass(frozen=True)
class SampleTable:
    """``t`` shaped ``(n,)``; ``p, v, a, j`` shaped ``(n, d)``; with
    orientations ``q`` ``(n, 4)`` and ``w`` ``(n, 3)``, else ``None``."""

    t: np.ndarray
    p: np.ndarray
    v: np.ndarray
    a: np.ndarray
    j: np.ndarray
    q: np.ndarray | None = None
    w: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.t)


def states_at(path: Any, times: Any) -> ControlPoints:
    """The control points of a path at ``times``: its ``at(t)`` states
    (``p, v, a``), shaped ``(len(times), d)``."""
    states = [path.at(t) for t in times]
    return ControlPoints(
        np.asarray(times),
        *(np.array([s[k] for s in states]).reshape(len(times), -1) for k in range(3)),
    )


class Trajectory(abc.ABC):
    """A planned trajectory, as the command line sees it."""

    source: str
    kind: str
    dimension: int
    shape: str
    limits: Limits | AxisLimits
    case: str | None
    oriented: bool = False
    duration: float
    pieces: list[PieceSpan]
    control_points: ControlPoints

    @abc.abstractmethod
    def sample(self, period: float) -> SampleTable:
        """Samples at ``t = k*period`` and the final instant, built in the core."""

    @abc.abstractmethod
    def sample_count(self, period: float) -> int:
        """How many rows :meth:`sample` returns."""

    def summary(self) -> str:
        """One line for the command line."""
        case = f", {self.case}" if self.case else ""
        return (
            f"{self.kind}, {self.dimension}-D, shape {self.shape}{case}, "
            f"duration {self.duration!r} s, {len(self.pieces)} pieces, "
            f"{len(self.control_points)} control points"
        )


class SegmentTrajectory(Trajectory):
    """A one-dimensional segment between two way points."""

    kind = "segment"
    dimension = 1

    def __init__(self, segment: Segment, source: str = "") -> None:
        self.segment = segment
        self.source = source
        self.shape = segment.shape
        self.limits = segment.limits
        self.case = segment.case
        self.duration = segment.duration
        self.pieces = [
            PieceSpan(
                p.kind,
                p.start,
                p.end,
                {"coefficients": list(p.coefficients)},
            )
            for p in segment.pieces
        ]
        cp = segment.control_points
        self.control_points = ControlPoints(cp[:, 0], cp[:, 1:2], cp[:, 2:3], cp[:, 3:4])

    def sample(self, period: float) -> SampleTable:
        s = self.segment.sample(period)
        return SampleTable(
            s.t, s.p.reshape(-1, 1), s.v.reshape(-1, 1), s.a.reshape(-1, 1), s.j.reshape(-1, 1)
        )

    def sample_count(self, period: float) -> int:
        return self.segment.sample_count(period)


class PathTrajectory(Trajectory):
    """A path through way points in ``d`` dimensions (design §5).

    Its control points are the states at the pieces' boundaries (where a
    straight piece and a blend meet), its pieces carry their way point.
    """

    kind = "path"
    case = None

    def __init__(self, path: Path, source: str = "") -> None:
        self.path = path
        self.source = source
        self.dimension = path.dim
        self.shape = path.shape
        self.limits = path.limits
        self.angular_limits = path.angular_limits
        self.oriented = path.angular_limits is not None
        self.duration = path.duration
        self.waypoints = path.waypoints
        self.effective_tightness = path.effective_tightness
        self.waypoint_speeds = path.waypoint_speeds
        self.corners = path.corners
        pieces = path.pieces
        self.pieces = [PieceSpan(p.kind, p.start, p.end, {"waypoint": p.waypoint}) for p in pieces]
        times = [0.0, *(p.end for p in pieces)] if pieces else [0.0]
        self.control_points = states_at(path, times)

    def sample(self, period: float) -> SampleTable:
        s = self.path.sample(period)
        return SampleTable(s.t, s.p, s.v, s.a, s.j, s.q, s.w)

    def sample_count(self, period: float) -> int:
        return self.path.sample_count(period)

    def summary(self) -> str:
        kinds = [p.kind for p in self.pieces]
        limits = "per-axis" if isinstance(self.limits, AxisLimits) else "norm"
        oriented = ", with orientations" if self.oriented else ""
        return (
            f"path, {self.dimension}-D, {len(self.waypoints)} way points, shape {self.shape}, "
            f"{limits} limits{oriented}, duration {self.duration!r} s, "
            f"{kinds.count('line')} lines and {kinds.count('blend')} blends"
        )


class _WaypointTrajectory(Trajectory):
    """What the through and tube paths share: planned from rest to rest
    through merged way points (``source_indices``, ``merged_waypoints``), a
    stop-at-every-way-point baseline (``stop_duration``), sampled in the
    core."""

    case = None

    def __init__(
        self,
        path: ThroughPath | TubePath,
        limits: Limits | AxisLimits,
        source: str = "",
    ) -> None:
        self.path = path
        self.source = source
        self.dimension = path.dim
        self.shape = path.shape
        self.limits = limits
        self.duration = path.duration
        self.stop_duration = path.stop_duration
        self.waypoints = path.waypoints
        self.source_indices = path.source_indices
        self.merged_waypoints = path.merged_waypoints

    def sample(self, period: float) -> SampleTable:
        s = self.path.sample(period)
        return SampleTable(s.t, s.p, s.v, s.a, s.j)

    def sample_count(self, period: float) -> int:
        return self.path.sample_count(period)


class ThroughTrajectory(_WaypointTrajectory):
    """A path exactly through every way point, free between them (design
    §12): one synchronised motion per pair of way points.

    Its control points are the states at the way points (hit at
    ``waypoint_times``, at ``waypoint_velocities``); each piece is the
    motion out of its way point. Way points are the planned ones
    (consecutive repeats merged, as for paths): way point ``i`` is the
    file's ``source_indices[i]``; ``merged_waypoints`` lists the file's
    merged ones.
    """

    kind = "through"

    def __init__(
        self,
        path: ThroughPath,
        limits: Limits | AxisLimits,
        source: str = "",
    ) -> None:
        super().__init__(path, limits, source)
        self.waypoint_times = path.waypoint_times
        self.waypoint_velocities = path.waypoint_velocities
        times = self.waypoint_times
        self.pieces = [
            PieceSpan("motion", float(t0), float(t1), {"waypoint": i})
            for i, (t0, t1) in enumerate(zip(times[:-1], times[1:]))
        ]
        self.control_points = states_at(path, times)

    def summary(self) -> str:
        limits = "per-axis" if isinstance(self.limits, AxisLimits) else "norm"
        return (
            f"through path, {self.dimension}-D, {len(self.waypoints)} way points, "
            f"shape {self.shape}, {limits} limits, duration {self.duration!r} s "
            f"(stopping at every way point: {self.stop_duration!r} s)"
        )


class TubeTrajectory(_WaypointTrajectory):
    """A path that never leaves the tube of radius ``tolerance`` around the
    polyline (design §14): a line along every segment, a corner motion
    around every interior way point, at rest at both ends.

    Its pieces alternate ``"line"`` (carrying the way point it starts at)
    and ``"corner"`` (carrying its way point); a corner that stops at its
    way point takes no time. On runs of way points planned as one spline
    (``spline``, design §14's dense polylines) the lines are ``"spline"``
    spans and every corner inside a run takes no time. Its control points
    are the states where the pieces meet. Way points are the planned ones (consecutive repeats
    merged, as for paths): the pieces' and corners' way point ``i`` is the
    file's ``source_indices[i]``; ``merged_waypoints`` lists the file's
    merged ones.
    """

    kind = "tube"

    def __init__(
        self,
        path: TubePath,
        limits: Limits | AxisLimits,
        source: str = "",
    ) -> None:
        super().__init__(path, limits, source)
        self.tolerance = path.tolerance
        self.corner_deviations = path.corner_deviations
        self.corner_deviation_bounds = path.corner_deviation_bounds
        self.segment_deviations = path.segment_deviations
        self.corner_reaches = path.corner_reaches
        self.corner_exit_reaches = path.corner_exit_reaches
        self.corner_turn_accelerations = path.corner_turn_accelerations
        self.corner_speeds = path.corner_speeds
        # Line i runs from corner i's end (0 for the first) to corner i+1's
        # start (the duration for the last); on a spline run, span i.
        self.spline = path.spline
        spans = ["spline" if x else "line" for x in path.spline_segments]
        corners = [(float(a), float(b)) for a, b in path.corner_times]
        starts = [0.0, *(b for _, b in corners)]
        ends = [*(a for a, _ in corners), self.duration]
        self.pieces = []
        for i, (t0, t1) in enumerate(zip(starts, ends)):
            if i > 0:
                c0, c1 = corners[i - 1]
                self.pieces.append(PieceSpan("corner", c0, c1, {"waypoint": i}))
            self.pieces.append(PieceSpan(spans[i], t0, t1, {"waypoint": i}))
        times = [0.0, *(p.end for p in self.pieces)]
        self.control_points = states_at(path, times)

    def summary(self) -> str:
        limits = "per-axis" if isinstance(self.limits, AxisLimits) else "norm"
        worst = float(np.max(self.corner_deviations, initial=0.0))
        return (
            f"tube path, {self.dimension}-D, {len(self.waypoints)} way points, "
            f"shape {self.shape}, {limits} limits, tolerance {self.tolerance!r}, "
            f"largest corner deviation {worst!r}, duration {self.duration!r} s "
            f"(stopping at every way point: {self.stop_duration!r} s)"
            + (", splines through the way points" if self.spline else "")
        )
