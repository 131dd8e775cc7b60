"""Type stubs of the native module ``jerkplan._jerkplan`` (Rust, PyO3)."""

from collections.abc import Sequence
from typing import Any, Literal, final, overload

import numpy as np
import numpy.typing as npt

ShapeName = Literal["sine", "smooth", "constant-jerk", "constant_jerk"]
CaseName = Literal[
    "empty",
    "linear",
    "reaches-amax-and-vmax",
    "reaches-vmax",
    "reaches-amax",
    "reaches-neither",
    "reverses",
]
PieceKind = Literal[
    "brake",
    "start-jerk-release",
    "acceleration-ramp-up",
    "acceleration-cruise",
    "acceleration-ramp-down",
    "velocity-cruise",
    "empty",
]
PathPieceKind = Literal["line", "blend"]
SyncName = Literal["time", "phase", "none"]
CornerName = Literal["blend", "pass", "stop"]
FloatArray = npt.NDArray[np.float64]
ArrayLike = npt.ArrayLike

# The core's names (each Literal above and below equals one of these:
# tests/python/test_names.py).
SHAPES: tuple[str, ...]
CASES: tuple[str, ...]
SEGMENT_PIECE_KINDS: tuple[str, ...]
PATH_PIECE_KINDS: tuple[str, ...]
STATUSES: tuple[str, ...]
PUSH_OUTCOMES: tuple[str, ...]
SYNCS: tuple[str, ...]
MAX_SAMPLE_VALUES: int

def max_samples(dim: int, oriented: bool = False) -> int:
    """The most samples one ``sample``/``take`` call returns for ``dim`` axes."""

MAX_CONTROL_POINTS: int
LIMIT_RELATIVE: float
__version__: str

class JerkplanWarning(UserWarning):
    """A value the caller gave was changed or ignored by the planner: repeated
    way points merged, an end speed ignored, a tightness clamped. The returned
    object's fields give the values used."""

class InfeasibleError(ValueError):
    """The request cannot be met within its distance (a ``ValueError``)."""

    reachable_end_speed: float
    needed_distance: float
    distance: float

@final
class Limits:
    """Velocity, acceleration and jerk limits, all finite and > 0."""

    def __new__(cls, vmax: float, amax: float, jmax: float) -> Limits: ...
    @property
    def vmax(self) -> float: ...
    @property
    def amax(self) -> float: ...
    @property
    def jmax(self) -> float: ...
    def __eq__(self, other: object) -> bool: ...
    def __getnewargs__(self) -> tuple[float, float, float]: ...

@final
class Piece:
    """One quintic piece of a segment."""

    @property
    def kind(self) -> PieceKind: ...
    @property
    def start(self) -> float: ...
    @property
    def end(self) -> float: ...
    @property
    def duration(self) -> float: ...
    @property
    def coefficients(self) -> list[float]: ...

@final
class Samples:
    """Fixed-period samples of a segment, a path or a stream: ``t`` ``(n,)``
    (``k*period`` then the final instant); ``p, v, a, j`` ``(n,)`` for a
    segment, ``(n, dim)`` otherwise; ``status`` of a stream's set-points;
    ``q`` ``(n, 4)`` and ``w, dw, ddw`` ``(n, 3)`` with orientations; what a
    trajectory does not have is ``None``."""

    @property
    def period(self) -> float: ...
    @property
    def dim(self) -> int: ...
    @property
    def t(self) -> FloatArray: ...
    @property
    def p(self) -> FloatArray: ...
    @property
    def v(self) -> FloatArray: ...
    @property
    def a(self) -> FloatArray: ...
    @property
    def j(self) -> FloatArray: ...
    @property
    def status(self) -> npt.NDArray[np.str_] | None: ...
    @property
    def q(self) -> FloatArray | None: ...
    @property
    def w(self) -> FloatArray | None: ...
    @property
    def dw(self) -> FloatArray | None: ...
    @property
    def ddw(self) -> FloatArray | None: ...
    def __len__(self) -> int: ...

@final
class Segment:
    """A planned one-dimensional segment: at most 7 quintics, 2 to 8 control points."""

    @property
    def duration(self) -> float: ...
    @property
    def requested_duration(self) -> float | None:
        """The ``duration`` asked of :func:`plan_segment` (``None``: time-optimal)."""
    @property
    def duration_moved(self) -> bool:
        """Whether it ends later than ``requested_duration`` (a blocked interval)."""
    @property
    def control_points(self) -> FloatArray:
        """Shape ``(n, 4)``, columns ``t, p, v, a``."""
    @property
    def pieces(self) -> list[Piece]: ...
    @property
    def case(self) -> CaseName: ...
    @property
    def peak_velocity(self) -> float: ...
    @property
    def shape(self) -> ShapeName: ...
    @property
    def limits(self) -> Limits: ...
    def at(self, t: float) -> tuple[float, float, float, float]:
        """``(p, v, a, j)`` at time ``t``, clamped to ``[0, duration]``."""
    def sample(self, period: float) -> Samples: ...
    def sample_count(self, period: float) -> int: ...
    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]:
        """Pickles the request; unpickling re-plans it (bit-identical)."""

def plan_segment(
    p1: float,
    p2: float,
    v1: float = 0.0,
    v2: float = 0.0,
    limits: Limits | None = None,
    shape: ShapeName | str = "sine",
    *,
    a1: float = 0.0,
    j1: float = 0.0,
    duration: float | None = None,
) -> Segment:
    """Plans the fastest jerk-bounded segment from any state ``(p1, v1, a1)``
    (``j1``: a start jerk, used by ``"smooth"``) to ``(p2, v2)`` at zero end
    acceleration: reversals and overshoots included, a start outside the
    limits braked into them first.

    With ``duration`` it ends exactly then (a lower cruise speed, never a
    time scaling), or at the next duration the shape can end at
    (``duration_moved``); below the minimum: ``ValueError``.

    ``limits`` is required (``None`` raises ``TypeError``).
    """

@final
class AxisLimits:
    """Per-axis velocity, acceleration and jerk limits, one value per axis, all finite and > 0."""

    def __new__(
        cls, vmax: Sequence[float], amax: Sequence[float], jmax: Sequence[float]
    ) -> AxisLimits: ...
    @property
    def vmax(self) -> FloatArray:
        """Shape ``(dim,)``."""
    @property
    def amax(self) -> FloatArray: ...
    @property
    def jmax(self) -> FloatArray: ...
    @property
    def dim(self) -> int: ...
    def __eq__(self, other: object) -> bool: ...
    def __getnewargs__(self) -> tuple[list[float], list[float], list[float]]: ...

@final
class PathPiece:
    """A line (leaving way point ``waypoint``) or a blend (around it)."""

    @property
    def kind(self) -> PathPieceKind: ...
    @property
    def waypoint(self) -> int: ...
    @property
    def start(self) -> float: ...
    @property
    def end(self) -> float: ...
    @property
    def duration(self) -> float: ...

@final
class Path:
    """A planned path: straight lines joined by blends, at rest at both ends."""

    @property
    def duration(self) -> float: ...
    @property
    def dim(self) -> int: ...
    @property
    def waypoints(self) -> FloatArray:
        """Shape ``(n, dim)``."""
    @property
    def effective_tightness(self) -> FloatArray:
        """Shape ``(n,)``: the tightness after clamping; 0 at stops and at the ends."""
    @property
    def waypoint_speeds(self) -> FloatArray:
        """Shape ``(n,)``, distance units per second; 0 at stops and at the ends."""
    @property
    def speeds(self) -> FloatArray:
        """Shape ``(n,)``: the requested speeds as used (``inf``: none; 0 at the ends)."""
    @property
    def tightness(self) -> FloatArray:
        """Shape ``(n,)``: the requested tightness, 0 at the ends."""
    @property
    def merged_waypoints(self) -> list[int]:
        """The caller's indices of way points merged into the one before them."""
    @property
    def source_indices(self) -> npt.NDArray[np.uint64]:
        """Shape ``(n,)``: the caller's index of every planned way point."""
    @property
    def corners(self) -> list[CornerName]:
        """Per way point: ``"blend"``, ``"pass"`` or ``"stop"`` (the ends stop)."""
    @property
    def pieces(self) -> list[PathPiece]: ...
    @property
    def shape(self) -> ShapeName: ...
    @property
    def limits(self) -> Limits | AxisLimits: ...
    @property
    def angular_limits(self) -> Limits | None: ...
    def at(self, t: float) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """``(p, v, a, j)``, each shape ``(dim,)``; at rest outside ``[0, duration]``."""
    def orientation_at(
        self, t: float
    ) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray] | None:
        """``(q, w, dw, ddw)``, shapes ``(4,)`` and ``(3,)``; ``None`` without orientations."""
    def sample(self, period: float) -> Samples: ...
    def sample_count(self, period: float) -> int: ...
    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]:
        """Pickles the request; unpickling re-plans it (bit-identical, no warning)."""

@final
class ThroughPath:
    """A path through every way point exactly (design §12), from
    ``plan_path(points, limits, through=True)``: one time-synchronised
    motion per pair of way points, at rest at both ends. Under a ``Limits``
    the norms ``|v|``, ``|a|``, ``|j|`` are bounded, under an ``AxisLimits``
    each axis. Consecutive repeated way points are merged (a
    ``JerkplanWarning``); the per-way-point arrays are per planned way point."""

    @property
    def duration(self) -> float: ...
    @property
    def stop_duration(self) -> float:
        """The duration stopping at every way point takes (never exceeded)."""
    @property
    def dim(self) -> int: ...
    @property
    def shape(self) -> ShapeName: ...
    @property
    def waypoints(self) -> FloatArray:
        """The planned way points (repeats merged), shape ``(n, dim)``."""
    @property
    def merged_waypoints(self) -> list[int]:
        """The caller's indices of way points merged into the one before them."""
    @property
    def source_indices(self) -> npt.NDArray[np.uint64]:
        """Shape ``(n,)``: the caller's index of every planned way point."""
    @property
    def waypoint_times(self) -> FloatArray:
        """When the path is at each planned way point, shape ``(n,)``."""
    @property
    def waypoint_velocities(self) -> FloatArray:
        """The velocity at each way point, shape ``(n, dim)``."""
    def at(self, t: float) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """``(p, v, a, j)``, each shape ``(dim,)``; clamped outside ``[0, duration]``."""
    def sample(self, period: float) -> Samples:
        """``t`` shape ``(n,)``; ``p, v, a, j`` shape ``(n, dim)``."""
    def sample_count(self, period: float) -> int: ...
    def __len__(self) -> int: ...

@final
class TubePath:
    """A path inside the tube of radius ``tolerance`` around the polyline
    (design §14), from ``plan_path(points, limits, tolerance=δ)``: lines
    along the segments, a time-synchronised corner motion at each interior
    way point, at rest at both ends. Consecutive repeated way points are
    merged into the first of their run (with a ``JerkplanWarning``); the
    per-corner arrays are indexed by planned corner: row ``k`` is around the
    caller's way point ``source_indices[k + 1]``. All equal: at rest, of
    duration 0, no corner."""

    @property
    def duration(self) -> float: ...
    @property
    def waypoints(self) -> FloatArray:
        """Shape ``(n, dim)``: the planned way points (repeats merged)."""
    @property
    def merged_waypoints(self) -> list[int]:
        """The caller's indices of way points merged into the one before them."""
    @property
    def source_indices(self) -> npt.NDArray[np.uint64]:
        """Shape ``(n,)``: the caller's index of every planned way point."""
    @property
    def stop_duration(self) -> float:
        """The duration stopping at every way point takes (never exceeded)."""
    @property
    def tolerance(self) -> float: ...
    @property
    def dim(self) -> int: ...
    @property
    def shape(self) -> ShapeName: ...
    @property
    def spline(self) -> bool:
        """Whether some run of way points is a spline (design §14, dense polylines)."""
    @property
    def spline_segments(self) -> npt.NDArray[np.bool_]:
        """For every segment, whether its piece is a spline span, shape ``(n - 1,)``."""
    @property
    def segment_deviations(self) -> FloatArray:
        """How far each segment's piece leaves the polyline, shape ``(n - 1,)``."""
    @property
    def corner_deviations(self) -> FloatArray:
        """Each corner's largest distance from its two segments, shape ``(n - 2,)``."""
    @property
    def corner_deviation_bounds(self) -> FloatArray:
        """Each corner's proven bound on it between samples (at most ``tolerance``)."""
    @property
    def corner_reaches(self) -> FloatArray:
        """How far before each interior way point its corner leaves the polyline."""
    @property
    def corner_exit_reaches(self) -> FloatArray:
        """How far after each interior way point its corner rejoins the polyline."""
    @property
    def corner_turn_accelerations(self) -> FloatArray:
        """A corner of turning acceleration's acceleration across its turn (else 0)."""
    @property
    def corner_speeds(self) -> FloatArray:
        """Each corner's entry and exit speed, shape ``(n - 2, 2)``."""
    @property
    def corner_offsets(self) -> FloatArray:
        """How far each corner's two lines are moved sideways, shape ``(n - 2, 2)``."""
    @property
    def corner_times(self) -> FloatArray:
        """When each corner starts and ends, shape ``(n - 2, 2)``."""
    def at(self, t: float) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """``(p, v, a, j)``, each shape ``(dim,)``; clamped outside ``[0, duration]``."""
    def sample(self, period: float) -> Samples:
        """``t`` shape ``(n,)``; ``p, v, a, j`` shape ``(n, dim)``."""
    def sample_count(self, period: float) -> int: ...
    def __len__(self) -> int:
        """The number of planned way points (repeats merged)."""

@overload
def plan_path(
    points: ArrayLike,
    limits: Limits | AxisLimits,
    tightness: float | Sequence[float] = 0.0,
    speeds: Sequence[float | None] | None = None,
    shape: ShapeName | str = "sine",
    orientations: ArrayLike | None = None,
    angular_limits: Limits | None = None,
    *,
    through: Literal[False] = False,
    tolerance: None = None,
) -> Path:
    """Plans a path through ``points`` (shape ``(n, d)``; a 1-D sequence is ``n`` points in 1-D).

    ``speeds`` are absolute (distance units per second); ``None``/NaN entries
    mean no request. ``orientations`` are ``(n, 4)`` quaternions ``(w, x, y, z)``
    and need ``angular_limits`` (radians). Bad input raises ``ValueError``
    naming the argument and, per way point, the index. Consecutive repeated
    way points are merged (with a ``JerkplanWarning``); all equal: a path at
    rest of duration 0.
    """

@overload
def plan_path(
    points: ArrayLike,
    limits: Limits | AxisLimits,
    tightness: None = None,
    speeds: None = None,
    shape: ShapeName | str = "sine",
    orientations: None = None,
    angular_limits: None = None,
    *,
    through: Literal[True],
    tolerance: None = None,
) -> ThroughPath:
    """Through every way point exactly, free between them: a
    :class:`ThroughPath`, never slower than stopping at each way point. A
    ``Limits`` bounds the norms ``|v|``, ``|a|``, ``|j|`` (as in every mode;
    before, it put every axis under it: give an ``AxisLimits`` with equal
    rows for that), an ``AxisLimits`` each axis. Repeats are merged."""

@overload
def plan_path(
    points: ArrayLike,
    limits: Limits | AxisLimits,
    tightness: None = None,
    speeds: None = None,
    shape: ShapeName | str = "sine",
    orientations: None = None,
    angular_limits: None = None,
    *,
    through: Literal[False] = False,
    tolerance: float,
) -> TubePath:
    """Never more than ``tolerance`` from the polyline (design §14): a
    :class:`TubePath` (``Limits``: on the norms; ``AxisLimits``: per axis),
    at rest at both ends, never slower than stopping at each way point.
    ``tightness``, ``speeds``, ``orientations`` or ``through=True`` with it
    raise ``ValueError`` naming the argument. Consecutive repeated way points
    are merged (with a ``JerkplanWarning``), as for a :class:`Path`; all
    equal: a path at rest of duration 0."""

MAX_STREAM_AXES: int
MAX_STREAM_CAPACITY: int
StatusName = Literal["done", "moving", "stopping"]
PushOutcome = Literal[
    "blended",
    "from-rest",
    "stops-at-previous-decelerating",
    "stops-at-previous-cannot-reach-blend",
    "stops-at-previous",
]

class WindowFullError(RuntimeError):
    """``capacity - 1`` way points are already ahead of the arm; push again later."""

    capacity: int

class StoppingError(RuntimeError):
    """A ``Stream.stop()`` is under way; push again once the stream is ``"done"``."""

@final
class SetPoint:
    """One set-point: ``t = k*period``, ``status``, ``p, v, a, j`` shaped ``(dim,)``;
    ``q`` ``(4,)`` and ``w, dw, ddw`` ``(3,)`` with orientations, else ``None``."""

    @property
    def t(self) -> float: ...
    @property
    def status(self) -> StatusName: ...
    @property
    def p(self) -> FloatArray: ...
    @property
    def v(self) -> FloatArray: ...
    @property
    def a(self) -> FloatArray: ...
    @property
    def j(self) -> FloatArray: ...
    @property
    def piece(self) -> PathPiece | None:
        """The active plan's piece (numbered and timed from the plan's start)."""
    @property
    def q(self) -> FloatArray | None: ...
    @property
    def w(self) -> FloatArray | None: ...
    @property
    def dw(self) -> FloatArray | None: ...
    @property
    def ddw(self) -> FloatArray | None: ...

class Stream:
    """A streaming planner: push way points while the arm moves, one set-point per period out."""

    def __new__(
        cls,
        limits: Limits | AxisLimits,
        period: float,
        *,
        start: Sequence[float] | FloatArray,
        shape: ShapeName | str = "sine",
        capacity: int = 16,
        tightness: float = 0.0,
        start_orientation: Sequence[float] | FloatArray | None = None,
        angular_limits: Limits | None = None,
        start_velocity: Sequence[float] | FloatArray | None = None,
        start_acceleration: Sequence[float] | FloatArray | None = None,
        start_angular_velocity: Sequence[float] | FloatArray | None = None,
        start_angular_acceleration: Sequence[float] | FloatArray | None = None,
    ) -> Stream:
        """With ``start_orientation`` ``(w, x, y, z)`` and ``angular_limits`` (radians)
        the stream also carries orientations.

        ``start_velocity`` / ``start_acceleration`` take over a moving arm: the
        first set-point is that state, and until a push the arm makes the quickest
        stop along the line of its velocity; with an acceleration across it (or a
        braking stop that would turn back) it first stops with the synchronised
        quickest stop, and pushes start from that rest point (design §11). With
        ``start_orientation`` too, the orientation is at rest at the start unless
        ``start_angular_velocity`` / ``start_angular_acceleration`` (3 numbers each,
        world frame) take over a rotating arm: rotation and translation are then
        first brought to rest together (the quickest jerk-bounded stop of the
        angular velocity under ``angular_limits``), and pushes start from that
        rest point (design §11)."""
    def push(
        self,
        point: Sequence[float] | FloatArray,
        speed: float | None = None,
        tightness: float | None = None,
        orientation: Sequence[float] | FloatArray | None = None,
    ) -> PushOutcome:
        """Raises ``WindowFullError``, ``StoppingError`` or ``ValueError`` (nothing changed).

        Re-plans from the next tick when the arm is then on a line; in a blend,
        from the blend's end. ``"blended"`` only when the arm will not stop at
        the previous way point (``"stops-at-previous"``: it stops there as
        planned, e.g. a reversal). ``orientation`` ``(w, x, y, z)`` is required
        on a stream with orientations, refused on others."""
    def next(self) -> SetPoint:
        """The next period's set-point; advances the clock by one period."""
    def take(self, n: int, until_done: bool = False) -> Samples:
        """``n`` set-points at once; ``until_done`` ends on the first ``"done"``."""
    def stop(self) -> int:
        """Quickest jerk-bounded stop along the path; returns the number of way points discarded.

        On a line, braking starts at the next tick (from the arm's speed and
        acceleration); in a blend, once the blend has ended."""
    @property
    def status(self) -> StatusName: ...
    @property
    def time(self) -> float: ...
    @property
    def time_to_end(self) -> float: ...
    @property
    def queued(self) -> int: ...
    @property
    def period(self) -> float: ...
    @property
    def dim(self) -> int: ...
    @property
    def capacity(self) -> int: ...
    @property
    def current_piece(self) -> PathPiece | None: ...
    @property
    def take_over_proof(self) -> tuple[float, float] | None: ...
    @property
    def take_over_angular_proof(self) -> tuple[float, float] | None: ...
    @property
    def shape(self) -> ShapeName: ...
    @property
    def tightness(self) -> float: ...
    @property
    def limits(self) -> Limits | AxisLimits: ...
    @property
    def angular_limits(self) -> Limits | None: ...
    def __copy__(self) -> Stream:
        """An independent copy that resumes exactly where this stream is."""
    def __deepcopy__(self, memo: object) -> Stream: ...
    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]:
        """Pickles the construction and the history of pushes, stops and ticks;
        unpickling replays it (bit-identical), in time linear in the ticks."""

@final
class ThroughStream:
    """A streaming planner exactly through every way point (design §13): ``Stream``'s
    sibling for joint space; pushed everything first, the bounded rule's offline plan."""

    def __new__(
        cls,
        limits: Limits | AxisLimits,
        period: float,
        *,
        start: Sequence[float] | FloatArray,
        shape: ShapeName | str = "sine",
        capacity: int = 16,
    ) -> ThroughStream:
        """A :class:`Limits` bounds the norms: every axis under ``vmax/√d``,
        ``amax/√d``, ``jmax/√d`` (the box inside the norm ball, design §13); an
        :class:`AxisLimits` gives one set per axis. ``capacity``: way points that may
        be ahead of the arm."""
    def push(self, point: Sequence[float] | FloatArray) -> PushOutcome:
        """Raises ``WindowFullError``, ``StoppingError`` or ``ValueError`` (nothing changed).

        ``"blended"``: the previous way point is now passed moving; at most 13
        motion plans per push."""
    def next(self) -> SetPoint:
        """The next period's set-point (``piece`` is ``None``)."""
    def take(self, n: int, until_done: bool = False) -> Samples:
        """``n`` set-points at once; ``until_done`` ends on the first ``"done"``."""
    def stop(self) -> None:
        """The synchronised quickest stop from the next tick; drops the way points ahead."""
    @property
    def status(self) -> StatusName: ...
    @property
    def time(self) -> float: ...
    @property
    def time_to_end(self) -> float: ...
    @property
    def queued(self) -> int: ...
    @property
    def period(self) -> float: ...
    @property
    def dim(self) -> int: ...
    @property
    def capacity(self) -> int: ...
    @property
    def shape(self) -> ShapeName: ...

@final
class TubeStream:
    """A streaming planner inside a tolerance tube (design §15): ``Stream``'s sibling
    for ``plan_path(..., tolerance=δ)``; pushed everything first, the bounded rule's
    offline plan."""

    def __new__(
        cls,
        limits: Limits | AxisLimits,
        period: float,
        *,
        start: Sequence[float] | FloatArray,
        tolerance: float,
        shape: ShapeName | str = "sine",
        capacity: int = 16,
    ) -> TubeStream:
        """A :class:`Limits` bounds the norms; an :class:`AxisLimits` gives one set per
        axis. ``capacity``: way points that may be ahead of the arm."""
    def push(self, point: Sequence[float] | FloatArray) -> PushOutcome:
        """Raises ``WindowFullError``, ``StoppingError`` or ``ValueError`` (nothing changed).

        ``"blended"``: the previous way point is now passed by a corner inside the tube."""
    def next(self) -> SetPoint:
        """The next period's set-point (``piece`` is ``None``)."""
    def take(self, n: int, until_done: bool = False) -> Samples:
        """``n`` set-points at once; ``until_done`` ends on the first ``"done"``."""
    def stop(self) -> None:
        """Stops along the path inside the tube (a corner is finished first)."""
    @property
    def status(self) -> StatusName: ...
    @property
    def time(self) -> float: ...
    @property
    def time_to_end(self) -> float: ...
    @property
    def queued(self) -> int: ...
    @property
    def period(self) -> float: ...
    @property
    def dim(self) -> int: ...
    @property
    def capacity(self) -> int: ...
    @property
    def tolerance(self) -> float: ...
    @property
    def deviation_bound(self) -> float:
        """The largest deviation bound of the pieces not yet finished."""
    @property
    def shape(self) -> ShapeName: ...

@final
class Motion:
    """A planned motion of ``axes`` axes (design §10), from :func:`plan_motion`."""

    @property
    def duration(self) -> float: ...
    @property
    def axis_durations(self) -> FloatArray:
        """Each axis's own minimum duration, shape ``(axes,)``."""
    @property
    def axis_ends(self) -> FloatArray:
        """When each axis reaches its target, shape ``(axes,)``."""
    @property
    def axes(self) -> int: ...
    @property
    def sync(self) -> SyncName:
        """The sync planned: ``"time"`` where ``"phase"`` was asked of a non-collinear request."""
    @property
    def velocity_control(self) -> bool: ...
    @property
    def shape(self) -> ShapeName: ...
    @property
    def solver_iterations(self) -> int: ...
    def at(self, t: float) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """``(p, v, a, j)`` at time ``t``, each shape ``(axes,)``."""
    def sample(self, period: float) -> Samples:
        """``t`` shape ``(n,)``; ``p, v, a, j`` shape ``(n, axes)``."""
    def sample_count(self, period: float) -> int: ...
    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]:
        """Pickles the request; unpickling re-plans it (bit-identical)."""

def plan_motion(
    p1: ArrayLike,
    p2: ArrayLike | None = None,
    v1: ArrayLike | None = None,
    v2: ArrayLike | None = None,
    a1: ArrayLike | None = None,
    limits: Limits | AxisLimits | None = None,
    shape: ShapeName | str = "sine",
    sync: SyncName | str = "time",
    duration: float | None = None,
    *,
    target_velocity: ArrayLike | None = None,
) -> Motion:
    """Plans ``n`` axes from any state ``(p1, v1, a1)`` to ``(p2, v2)`` per axis
    (position control) or to ``target_velocity`` (velocity control; give it
    instead of ``p2`` and ``v2``), synchronised by ``sync``; ``None``: zeros.

    ``limits`` is required: a :class:`Limits` (every axis) or an :class:`AxisLimits`.
    """

def _restore_motion(
    p1: Sequence[float],
    p2: Sequence[float] | None,
    v1: Sequence[float],
    v2: Sequence[float],
    a1: Sequence[float],
    limits: Limits | AxisLimits,
    shape: str,
    sync: str,
    duration: float | None,
) -> Motion: ...
