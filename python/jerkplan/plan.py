"""From a validated input file to a trajectory: the routing between the
core's planners."""

from __future__ import annotations

from jerkplan._jerkplan import plan_segment
from jerkplan.io import InputError, Request
from jerkplan.trajectory import SegmentTrajectory, Trajectory

#: How the core names an argument of ``plan_segment`` → the input file's field.
SEGMENT_FIELDS = {
    "p1": "waypoints[0].p",
    "p2": "waypoints[1].p",
    "v1": "waypoints[0].v",
    "v2": "waypoints[1].v",
    "vmax": "limits.vmax",
    "amax": "limits.amax",
    "jmax": "limits.jmax",
    "shape": "shape",
}


class NotAvailableError(Exception):
    """The request needs a planner the core does not have yet."""


def plan(request: Request) -> Trajectory:
    """Plans a request: a 1-D file with two way points is one segment,
    anything else is a path. Core errors become :class:`InputError` naming
    the file's field."""
    if request.dimension == 1 and len(request.waypoints) == 2:
        return plan_two_point_segment(request)
    return plan_path(request)


def plan_two_point_segment(request: Request) -> SegmentTrajectory:
    w1, w2 = request.waypoints
    try:
        seg = plan_segment(
            w1.p[0],
            w2.p[0],
            v1=w1.v or 0.0,
            v2=w2.v or 0.0,
            limits=request.limits,
            shape=request.shape,
        )
    except ValueError as e:
        field = SEGMENT_FIELDS.get(getattr(e, "field", None) or "")
        raise InputError(request.source, field, str(e)) from e
    return SegmentTrajectory(seg, source=request.source)


def plan_path(request: Request) -> Trajectory:
    """Paths through more than two way points, or in more than one dimension
    (SPEC §5). The one place to wire the core's path planner in."""
    raise NotAvailableError(
        f"{request.source}: paths through more than two way points are not available yet"
    )
