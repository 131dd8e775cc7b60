"""From a validated input file to a trajectory: the routing between the
core's planners, and the core's errors mapped back to the file's fields
(by the exception's ``field`` and ``index``; the message is the core's)."""

from __future__ import annotations

from jerkplan._jerkplan import AxisLimits, Limits, plan_path, plan_segment
from jerkplan.io import InputError, Request
from jerkplan.trajectory import (
    PathTrajectory,
    SegmentTrajectory,
    ThroughTrajectory,
    Trajectory,
    TubeTrajectory,
)

#: How the core names an argument of ``plan_segment`` → the input file's field.
SEGMENT_FIELDS = {
    "p1": "waypoints[0].p",
    "p2": "waypoints[1].p",
    "v1": "waypoints[0].v",
    "v2": "waypoints[1].v",
    "a1": "waypoints[0].a",
    "vmax": "limits.vmax",
    "amax": "limits.amax",
    "jmax": "limits.jmax",
    "shape": "shape",
    "duration": "duration",
}

#: A per-way-point argument of ``plan_path`` → the way point's key in the file.
PATH_WAYPOINT_KEYS = {
    "points": "p",
    "tightness": "tightness",
    "speeds": "speed",
    "orientations": "q",
}

#: A whole argument of ``plan_path`` → the file's field.
PATH_FIELDS = {
    "points": "waypoints",
    "tightness": "tightness",
    "angular_limits": "angular_limits",
    "shape": "shape",
    "tolerance": "tolerance",
}


def plan(request: Request) -> Trajectory:
    """Plans a request: ``through: true`` is a through path (design §12),
    ``tolerance: δ`` a tube path (design §14); a 1-D file with two way
    points (and no orientations) is one segment, anything else is a path.
    Core errors become :class:`InputError` naming the file's field."""
    if request.through:
        return plan_through_request(request)
    if request.tolerance is not None:
        return plan_tube_request(request)
    if request.dimension == 1 and len(request.waypoints) == 2 and not request.oriented:
        return plan_two_point_segment(request)
    return plan_path_request(request)


def plan_two_point_segment(request: Request) -> SegmentTrajectory:
    w1, w2 = request.waypoints
    limits = request.limits
    fields = dict(SEGMENT_FIELDS)
    if isinstance(limits, AxisLimits):
        # One axis: its limits are the segment's.
        limits = Limits(float(limits.vmax[0]), float(limits.amax[0]), float(limits.jmax[0]))
        fields.update({k: f"axis_limits.{k}[0]" for k in ("vmax", "amax", "jmax")})
    try:
        seg = plan_segment(
            w1.p[0],
            w2.p[0],
            v1=w1.v or 0.0,
            v2=w2.v or 0.0,
            a1=w1.a or 0.0,
            limits=limits,
            shape=request.shape,
            duration=request.duration,
        )
    except ValueError as e:
        field = fields.get(getattr(e, "field", None) or "")
        raise InputError(request.source, field, str(e)) from e
    return SegmentTrajectory(seg, source=request.source)


def plan_path_request(request: Request) -> PathTrajectory:
    """Paths through more than two way points, or in more than one dimension
    (design §5)."""
    ws = request.waypoints
    default = request.tightness or 0.0
    tightness: float | list[float] = default
    if any(w.tightness is not None for w in ws):
        tightness = [default if w.tightness is None else w.tightness for w in ws]
    speeds = [w.speed for w in ws] if any(w.speed is not None for w in ws) else None
    orientations = [w.q for w in ws] if request.oriented else None
    try:
        path = plan_path(
            [w.p for w in ws],
            request.limits,
            tightness=tightness,
            speeds=speeds,
            shape=request.shape,
            orientations=orientations,
            angular_limits=request.angular_limits,
        )
    except ValueError as e:
        raise InputError(request.source, path_field(e, request), str(e)) from e
    return PathTrajectory(path, source=request.source)


def path_field(e: ValueError, request: Request) -> str | None:
    """The input file's field a ``plan_path`` error is about."""
    field = getattr(e, "field", None)
    index = getattr(e, "index", None)
    if index is not None and field in PATH_WAYPOINT_KEYS:
        return f"waypoints[{index}].{PATH_WAYPOINT_KEYS[field]}"
    if index is not None and field in ("vmax", "amax", "jmax"):
        return f"axis_limits.{field}[{index}]"
    if field == "limits":
        return request.limits_field
    return PATH_FIELDS.get(field or "")


def plan_through_request(request: Request) -> ThroughTrajectory:
    """Exactly through every way point, free between them (design §12),
    under ``limits`` (on the norms) or ``axis_limits``;
    :func:`~jerkplan.io.parse_request` has refused what this mode does not
    use. Repeated way points are merged as for paths (the
    ``JerkplanWarning`` goes to stderr); an error names the file's way
    point."""
    points = [w.p for w in request.waypoints]
    try:
        path = plan_path(points, request.limits, shape=request.shape, through=True)
    except ValueError as e:
        raise InputError(request.source, path_field(e, request), str(e)) from e
    return ThroughTrajectory(path, request.limits, source=request.source)


def plan_tube_request(request: Request) -> TubeTrajectory:
    """Never farther than ``tolerance`` from the polyline (design §14);
    :func:`~jerkplan.io.parse_request` has refused what this mode does not
    use. Repeated way points are merged as for paths (the
    ``JerkplanWarning`` goes to stderr); an error names the file's way
    point."""
    points = [w.p for w in request.waypoints]
    try:
        path = plan_path(points, request.limits, shape=request.shape, tolerance=request.tolerance)
    except ValueError as e:
        raise InputError(request.source, path_field(e, request), str(e)) from e
    return TubeTrajectory(path, request.limits, source=request.source)
