"""jerkplan: real-time, jerk-bounded trajectories (Macfarlane & Croft).

The planning is done by the Rust core (``jerkplan._jerkplan``); this package
gives it a Python face, file formats (:mod:`jerkplan.io`), plots
(:mod:`jerkplan.plot`) and the ``jerkplan`` command line (:mod:`jerkplan.cli`).

Example (thesis §5.1 limits, mm and s)::

    >>> import jerkplan as jp
    >>> lim = jp.Limits(vmax=444.5, amax=2540.0, jmax=79760.0)
    >>> seg = jp.plan_segment(0.0, 300.0, v1=0.0, v2=0.0, limits=lim, shape="sine")
    >>> seg.case
    'reaches-amax-and-vmax'
    >>> s = seg.sample(0.001)
    >>> bool(abs(s.a).max() <= lim.amax)
    True

Paths through many way points in any number of dimensions (thesis §5.2)::

    >>> path = jp.plan_path([[10, 10], [2, 80], [100, 100], [150, 50], [100, 10]],
    ...                     jp.Limits(vmax=259.0, amax=890.0, jmax=8900.0), tightness=10.0)
    >>> [p.kind for p in path.pieces][:3]
    ['line', 'blend', 'line']
    >>> s = path.sample(0.001)
    >>> s.p.shape[1], s.p[-1].tolist()
    (2, [100.0, 10.0])

Many axes from any state to any state, every axis arriving together
(a 7-joint arm from where it is, moving, to a target)::

    >>> m = jp.plan_motion([0.0, 0.5], [1.0, -0.5], v1=[0.2, 0.3],
    ...                    limits=jp.Limits(vmax=1.0, amax=2.0, jmax=10.0))
    >>> m.sample(0.01).p.shape[1], m.at(m.duration)[0].tolist()
    (2, [1.0, -0.5])

Way points streamed to a controller while the arm moves (thesis ch. 2)::

    >>> s = jp.Stream(jp.Limits(vmax=259.0, amax=890.0, jmax=8900.0), 0.001,
    ...               start=[10, 10], tightness=10.0)
    >>> s.push([2, 80]), s.push([100, 100])
    ('from-rest', 'blended')
    >>> sp = s.next()  # one set-point per period: sp.t, sp.p, sp.v, sp.a, sp.j
    >>> out = s.take(10_000, until_done=True)  # many at once, as numpy arrays
    >>> str(out.status[-1]), out.p[-1].tolist()
    ('done', [100.0, 100.0])

Every bad input raises ``ValueError`` whose message (the core's own, the same
in Rust and C) names the argument and the value (and, for one way point's
value, its index, also as the ``field`` and ``index`` attributes);
:class:`InfeasibleError`
(a ``ValueError``) carries the reachable bound of a request that cannot be met.
A stream refuses a push it cannot take now with :class:`WindowFullError` or
:class:`StoppingError` (``RuntimeError`` subclasses: the point is fine, the
stream's state is not; push it again later). A value the planner changed or
ignored (repeated way points merged, a speed at a path's end, a tightness
clamped to half a line) is said with a :class:`JerkplanWarning` (a
``UserWarning``), and the returned object's fields hold what was used.
:class:`Segment`, :class:`Path` and :class:`Stream` pickle and copy; a
restored stream resumes bit for bit where the original was.

Names are the core's, the same in every binding: piece kinds
(:data:`PATH_PIECE_KINDS`, :data:`SEGMENT_PIECE_KINDS`), stream statuses
(:data:`STATUSES`), push outcomes (:data:`PUSH_OUTCOMES`), shapes and cases.
"""

from jerkplan._jerkplan import (
    CASES,
    LIMIT_RELATIVE,
    MAX_CONTROL_POINTS,
    MAX_SAMPLE_VALUES,
    MAX_STREAM_AXES,
    MAX_STREAM_CAPACITY,
    PATH_PIECE_KINDS,
    PUSH_OUTCOMES,
    SEGMENT_PIECE_KINDS,
    SHAPES,
    STATUSES,
    SYNCS,
    AxisLimits,
    InfeasibleError,
    JerkplanWarning,
    Limits,
    Motion,
    Path,
    PathPiece,
    Piece,
    Samples,
    Segment,
    SetPoint,
    StoppingError,
    Stream,
    ThroughPath,
    ThroughStream,
    TubePath,
    TubeStream,
    WindowFullError,
    __version__,
    max_samples,
    plan_motion,
    plan_path,
    plan_segment,
)

__all__ = [
    "CASES",
    "LIMIT_RELATIVE",
    "MAX_CONTROL_POINTS",
    "MAX_SAMPLE_VALUES",
    "MAX_STREAM_AXES",
    "MAX_STREAM_CAPACITY",
    "PATH_PIECE_KINDS",
    "PUSH_OUTCOMES",
    "SEGMENT_PIECE_KINDS",
    "SHAPES",
    "STATUSES",
    "SYNCS",
    "AxisLimits",
    "InfeasibleError",
    "JerkplanWarning",
    "Limits",
    "Motion",
    "Path",
    "PathPiece",
    "Piece",
    "Samples",
    "Segment",
    "SetPoint",
    "StoppingError",
    "Stream",
    "ThroughPath",
    "ThroughStream",
    "TubePath",
    "TubeStream",
    "WindowFullError",
    "__version__",
    "max_samples",
    "plan_motion",
    "plan_path",
    "plan_segment",
]
