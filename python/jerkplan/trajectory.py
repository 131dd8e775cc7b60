"""What the command line, the file writers and the plots consume: a planned
trajectory in ``d`` dimensions, whatever planned it.

:class:`SegmentTrajectory` wraps a core :class:`~jerkplan.Segment` (1-D, two
way points). A path (n-D, many way points) will be another
:class:`Trajectory` with pieces of kind ``"straight"`` and ``"blend"``.
Arrays are shaped ``(samples, axes)``, also for one axis.
"""

from __future__ import annotations

import abc
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from jerkplan._jerkplan import Limits, Segment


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
    """``t`` shaped ``(n,)``; ``p, v, a, j`` shaped ``(n, d)``."""

    t: np.ndarray
    p: np.ndarray
    v: np.ndarray
    a: np.ndarray
    j: np.ndarray

    def __len__(self) -> int:
        return len(self.t)


class Trajectory(abc.ABC):
    """A planned trajectory, as the command line sees it."""

    source: str
    kind: str
    dimension: int
    shape: str
    limits: Limits
    case: str | None
    duration: float
    pieces: list[PieceSpan]
    control_points: ControlPoints

    @abc.abstractmethod
    def sample(self, dt: float) -> SampleTable:
        """Samples at ``t = k*dt`` and the final instant, built in the core."""

    @abc.abstractmethod
    def sample_count(self, dt: float) -> int:
        """How many rows :meth:`sample` returns."""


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

    def sample(self, dt: float) -> SampleTable:
        s = self.segment.sample(dt)
        return SampleTable(
            s.t, s.p.reshape(-1, 1), s.v.reshape(-1, 1), s.a.reshape(-1, 1), s.j.reshape(-1, 1)
        )

    def sample_count(self, dt: float) -> int:
        return self.segment.sample_count(dt)
