"""Every bad input to plan_path and AxisLimits raises ValueError naming the
argument and, for one way point's (or axis's) value, its index; no Rust
panic reaches Python."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import jerkplan as jp

NAN, INF = math.nan, math.inf
LIM = jp.Limits(1.0, 5.0, 50.0)
PTS = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]
Q = [[1, 0, 0, 0]] * 3

# name: (keyword arguments over the defaults, field, index, words in the message)
BAD = {
    # A repeat in the same orientation is merged (test_objects.py); in
    # another, the path would have to turn on the spot: refused.
    "repeated-point-turning": (
        {
            "points": [[0, 0], [1, 1], [1, 1]],
            "orientations": [[1, 0, 0, 0], [1, 0, 0, 0], [0, 0, 0, 1]],
            "angular_limits": LIM,
        },
        "points",
        2,
        "points[2] repeats points[1]",
    ),
    # All equal is planned at rest, after the checks any path gets.
    "all-equal-infinite": (
        {"points": [[INF, 0], [INF, 0]]},
        "points",
        0,
        "points[0] must be finite",
    ),
    "all-equal-bad-tightness": (
        {"points": [[1, 1], [1, 1], [1, 1]], "tightness": [0, -1, 0]},
        "tightness",
        1,
        "tightness[1] must not be negative",
    ),
    "nan-point": (
        {"points": [[0, 0], [NAN, 1], [2, 2]]},
        "points",
        1,
        "points[1] must be finite, got a coordinate nan",
    ),
    "inf-point": ({"points": [[0, 0], [1, 1], [2, -INF]]}, "points", 2, "points[2] must be finite"),
    "one-point": ({"points": [[0, 0]]}, "points", None, "at least two way points, got 1"),
    "no-points": ({"points": []}, "points", None, "at least two way points, got 0"),
    "no-coordinates": ({"points": np.zeros((3, 0))}, "points", None, "at least one coordinate"),
    "3-d-array": ({"points": np.zeros((2, 2, 2))}, "points", None, "got shape (2, 2, 2)"),
    "scalar-points": ({"points": 3.0}, "points", None, "got shape ()"),
    "ragged-points": ({"points": [[0, 0], [1]]}, "points", None, "points must be an (n, d) array"),
    "text-points": ({"points": [["0", "0"], ["1", "1"]]}, "points", None, "array of <U1"),
    "object-points": ({"points": [[0, 0], [None, 1]]}, "points", None, "array of object"),
    "negative-tightness": (
        {"tightness": -1.0},
        "tightness",
        None,
        "tightness must not be negative, got -1.0",
    ),
    "nan-tightness": ({"tightness": NAN}, "tightness", None, "tightness must be finite, got nan"),
    "inf-tightness": ({"tightness": INF}, "tightness", None, "tightness must be finite, got inf"),
    "tightness-length": (
        {"tightness": [0, 1]},
        "tightness",
        None,
        "tightness has length 2, expected one per way point (3)",
    ),
    "tightness-negative-at": (
        {"tightness": [0, -2, 0]},
        "tightness",
        1,
        "tightness[1] must not be negative, got -2.0",
    ),
    "tightness-nan-at": (
        {"tightness": [0, 0, NAN]},
        "tightness",
        2,
        "tightness[2] must be finite, got nan",
    ),
    "tightness-text": (
        {"tightness": "1"},
        "tightness",
        None,
        "tightness must be a sequence of numbers, got str",
    ),
    "tightness-text-at": (
        {"tightness": [0, "x", 0]},
        "tightness",
        1,
        "tightness[1] must be a number, got 'x'",
    ),
    "speeds-length": (
        {"speeds": [1.0]},
        "speeds",
        None,
        "speeds has length 1, expected one per way point (3)",
    ),
    "speeds-negative-at": (
        {"speeds": [None, -1.0, None]},
        "speeds",
        1,
        "speeds[1] must not be negative, got -1.0",
    ),
    "speeds-minus-inf": (
        {"speeds": [None, -INF, None]},
        "speeds",
        1,
        "speeds[1] must not be negative",
    ),
    "speeds-text": (
        {"speeds": "fast"},
        "speeds",
        None,
        "speeds must be a sequence of numbers (or None)",
    ),
    "speeds-not-a-sequence": ({"speeds": 3.0}, "speeds", None, "got float"),
    "speeds-text-at": (
        {"speeds": [None, "1", None]},
        "speeds",
        1,
        "speeds[1] must be a number or None",
    ),
    "unknown-shape": ({"shape": "cubic"}, "shape", None, "shape must be one of"),
    "axis-count": (
        {"limits": jp.AxisLimits([1] * 3, [1] * 3, [1] * 3)},
        "limits",
        None,
        "limits has 3 axes, but the way points have 2 coordinates",
    ),
    "orientation-shape": (
        {"orientations": [[1, 0, 0, 0]] * 2, "angular_limits": LIM},
        "orientations",
        None,
        "an (3, 4) array of quaternions",
    ),
    "orientation-columns": (
        {"orientations": [[1, 0, 0]] * 3, "angular_limits": LIM},
        "orientations",
        None,
        "got shape (3, 3)",
    ),
    "orientation-zero": (
        {"orientations": [[1, 0, 0, 0], [0, 0, 0, 0], [1, 0, 0, 0]], "angular_limits": LIM},
        "orientations",
        1,
        "orientations[1] must not be the zero quaternion",
    ),
    "orientation-nan": (
        {"orientations": [[1, 0, 0, 0], [1, 0, 0, 0], [NAN, 0, 0, 0]], "angular_limits": LIM},
        "orientations",
        2,
        "orientations[2] must be a quaternion (w, x, y, z) of finite numbers, got a component nan",
    ),
    "orientation-text": (
        {"orientations": "up", "angular_limits": LIM},
        "orientations",
        None,
        "orientations must be",
    ),
    "angular-limits-missing": (
        {"orientations": Q},
        "angular_limits",
        None,
        "angular_limits (a Limits, in radians) is required",
    ),
    "angular-limits-alone": (
        {"angular_limits": LIM},
        "angular_limits",
        None,
        "without orientations",
    ),
}


@pytest.mark.parametrize("name", BAD)
def test_bad_inputs_name_argument_and_index(name):
    kwargs, field, index, words = BAD[name]
    args = {"points": PTS, "limits": LIM, **kwargs}
    with pytest.raises(ValueError) as info:
        jp.plan_path(**args)
    e = info.value
    assert words in str(e), str(e)
    assert e.field == field
    assert getattr(e, "index", None) == index


@pytest.mark.parametrize("request_speed", [5e-324, 1e-300, 1e-13])
def test_sub_floor_speed_is_a_stop_not_an_error(request_speed):
    # A requested speed below SPEED_FLOOR_RELATIVE (1e-12) of the usable vmax
    # (a blend at it would take 2ε/s, beyond any f64) is a stop there.
    pts = [[0, 0], [0, 1], [0, 0], [0, 1], [1, 0]]
    free = jp.plan_path(pts, LIM, tightness=1.0)
    assert free.waypoint_speeds[3] > 0.0  # unrequested, the corner blends
    path = jp.plan_path(pts, LIM, tightness=1.0, speeds=[None, None, None, request_speed, None])
    assert path.waypoint_speeds[3] == 0.0 and path.effective_tightness[3] == 0.0
    assert all(p.waypoint != 3 for p in path.pieces if p.kind == "blend")
    t = next(p.start for p in path.pieces if p.kind == "line" and p.waypoint == 3)
    p, v, a, _ = path.at(t)
    assert p.tolist() == [0.0, 1.0] and not v.any() and not a.any()


@pytest.mark.parametrize(
    ("kwargs", "words"),
    [
        ({"limits": (1, 2, 3)}, "limits must be a Limits or an AxisLimits, got tuple"),
        ({"limits": None}, "got NoneType"),
        ({"orientations": Q, "angular_limits": (1, 2, 3)}, "angular_limits must be a Limits"),
    ],
)
def test_wrong_types(kwargs, words):
    with pytest.raises(TypeError, match=words.replace("(", r"\(").replace(")", r"\)")):
        jp.plan_path(PTS, **{"limits": LIM, **kwargs})


def test_limits_are_required():
    with pytest.raises(TypeError, match="limits"):
        jp.plan_path(PTS)  # type: ignore[call-arg]


@pytest.mark.parametrize(
    ("kwargs", "field", "index", "words"),
    [
        ({"vmax": [1, NAN]}, "vmax", 1, "vmax[1] must be finite, got nan"),
        ({"amax": [1, -1]}, "amax", 1, "amax[1] must be positive, got -1.0"),
        ({"jmax": [0, 1]}, "jmax", 0, "jmax[0] must be positive, got 0.0"),
        ({"jmax": [1, 1, 1]}, "jmax", None, "jmax has 3 axes, vmax has 2"),
        ({"vmax": []}, "vmax", None, "at least one axis"),
        ({"vmax": "12"}, "vmax", None, "vmax must be a sequence of numbers, got str"),
        ({"amax": 3.0}, "amax", None, "amax must be a sequence of numbers, got float"),
        ({"amax": [1, None]}, "amax", 1, "amax[1] must be a number, got None"),
    ],
)
def test_bad_axis_limits(kwargs, field, index, words):
    args = {"vmax": [1, 2], "amax": [1, 2], "jmax": [1, 2], **kwargs}
    with pytest.raises(ValueError) as info:
        jp.AxisLimits(**args)
    assert words in str(info.value)
    assert info.value.field == field and getattr(info.value, "index", None) == index


@pytest.mark.parametrize("period", [0.0, -0.001, -0.0, NAN, INF, -INF])
def test_bad_period(period):
    path = jp.plan_path(PTS, LIM, tightness=0.1)
    for call in (path.sample, path.sample_count):
        with pytest.raises(ValueError, match="period must be") as info:
            call(period)
        assert repr(period) in str(info.value) and info.value.field == "period"


def test_too_many_samples_says_the_count_and_the_cap():
    # One cap for every sampling: MAX_SAMPLE_VALUES numbers, 1 + 4*dim per
    # sample; the message says the count sample_count gives and that cap.
    path = jp.plan_path(PTS, LIM, tightness=0.1)
    count, cap = path.sample_count(1e-12), jp.MAX_SAMPLE_VALUES // (1 + 4 * path.dim)
    assert cap == jp.max_samples(path.dim)
    words = rf"^period = 1e-12 gives {count} samples, more than the {cap} one call may return"
    with pytest.raises(ValueError, match=words):
        path.sample(1e-12)
    # Just below the cap is accepted (the count, not a second rule, decides).
    period = path.duration / (cap - 2)
    assert path.sample_count(period) <= cap


@pytest.mark.parametrize("t", [NAN, INF, -INF])
def test_bad_time(t):
    path = jp.plan_path(PTS, LIM, orientations=Q, angular_limits=LIM)
    for call in (path.at, path.orientation_at):
        with pytest.raises(ValueError, match="t must be finite"):
            call(t)


extreme = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 5e-324, 1e-300, 1e300, 1.7976931348623157e308]),
)


@settings(max_examples=400, deadline=None)
@given(
    points=st.lists(st.lists(extreme, min_size=2, max_size=2), min_size=0, max_size=4),
    tightness=st.one_of(extreme, st.lists(extreme, min_size=0, max_size=4)),
    speeds=st.one_of(st.none(), st.lists(st.one_of(st.none(), extreme), min_size=0, max_size=4)),
    limits=st.tuples(extreme, extreme, extreme),
    per_axis=st.booleans(),
    shape=st.sampled_from([*jp.SHAPES, "bogus"]),
    dt=extreme,
)
def test_no_input_panics(points, tightness, speeds, limits, per_axis, shape, dt):
    """Anything at all: a path or a ValueError, never a PanicException."""
    try:
        lim = jp.AxisLimits(*[[x, x] for x in limits]) if per_axis else jp.Limits(*limits)
        path = jp.plan_path(points, lim, tightness=tightness, speeds=speeds, shape=shape)
        path.at(0.5)
        if path.sample_count(dt) <= 2_000:
            s = path.sample(dt)
            assert np.all(np.isfinite(s.p))
    except ValueError:
        pass
