"""``jp.plan_path(points, limits, through=True)`` (design §12): every way
point hit exactly, free between them, at rest at both ends, per-axis or norm
limits held, never slower than stopping, samples of the one ``Samples``
type; repeated way points merged as for paths."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import jerkplan as jp

THESIS = [[10, 10], [2, 80], [100, 100], [150, 50], [100, 10]]
AXES = jp.AxisLimits(vmax=[259.0, 259.0], amax=[890.0, 890.0], jmax=[8900.0, 8900.0])


def check(path: jp.ThroughPath, points: np.ndarray, vmax, amax, jmax) -> None:
    points = np.asarray(points, float)
    times = path.waypoint_times
    assert times[0] == 0.0 and times[-1] == path.duration
    for t, w in zip(times, points):
        p, _, a, _ = path.at(t)
        assert p.tolist() == w.tolist()
        # Way points may carry an acceleration (design §12), within the limits.
        assert (np.abs(a) <= np.asarray(amax) * (1 + jp.LIMIT_RELATIVE)).all()
    p, v, a, _ = path.at(path.duration)
    assert v.tolist() == [0.0] * len(v) and a.tolist() == [0.0] * len(a)
    s = path.sample(path.duration / 5000)
    assert isinstance(s, jp.Samples)
    assert len(s) == path.sample_count(path.duration / 5000)
    assert s.p.shape == (len(s), points.shape[1])
    assert s.p[0].tolist() == points[0].tolist() and s.p[-1].tolist() == points[-1].tolist()
    tol = 1 + jp.LIMIT_RELATIVE
    assert (np.abs(s.v) <= np.asarray(vmax) * tol).all()
    assert (np.abs(s.a) <= np.asarray(amax) * tol).all()
    assert (np.abs(s.j) <= np.asarray(jmax) * tol).all()
    assert path.duration <= path.stop_duration


@pytest.mark.parametrize("shape", jp.SHAPES)
def test_thesis_path_through_every_way_point(shape):
    path = jp.plan_path(THESIS, AXES, shape=shape, through=True)
    assert isinstance(path, jp.ThroughPath) and len(path) == 5 and path.dim == 2
    assert path.shape == shape
    check(path, THESIS, [259.0] * 2, [890.0] * 2, [8900.0] * 2)
    # Faster than stopping at p2..p4: it passes them moving.
    assert path.duration < 0.9 * path.stop_duration
    assert np.abs(path.waypoint_velocities[1:-1]).max() > 0


def norms_within(s: jp.Samples, lim: jp.Limits) -> None:
    """|v|, |a|, |j| of the vector at every sample within the norm limits."""
    tol = 1 + jp.LIMIT_RELATIVE
    for x, bound in ((s.v, lim.vmax), (s.a, lim.amax), (s.j, lim.jmax)):
        assert np.sqrt((x**2).sum(axis=1)).max() <= bound * tol


def exact_waypoints(path: jp.ThroughPath, points) -> None:
    """Every planned way point hit exactly at its time; the planned ones are
    the caller's at ``source_indices``."""
    points = np.asarray(points, float)
    assert path.waypoints.tolist() == points[path.source_indices].tolist()
    for t, w in zip(path.waypoint_times, path.waypoints):
        assert path.at(t)[0].tolist() == w.tolist()
    s = path.sample(path.duration / 2000 if path.duration > 0 else 0.01)
    assert s.p[0].tolist() == points[0].tolist() and s.p[-1].tolist() == points[-1].tolist()


@pytest.mark.parametrize("shape", jp.SHAPES)
def test_thesis_path_under_norm_limits(shape):
    lim = jp.Limits(vmax=259.0, amax=890.0, jmax=8900.0)
    path = jp.plan_path(THESIS, lim, shape=shape, through=True)
    exact_waypoints(path, THESIS)
    norms_within(path.sample(path.duration / 20000), lim)
    assert path.duration < 0.9 * path.stop_duration
    # The stop-everywhere baseline is the straight line at the full norm
    # limits, so it is the norm path's, not the per-axis box's.
    boxed = jp.plan_path(THESIS, AXES, shape=shape, through=True)
    assert path.stop_duration > boxed.stop_duration
    # The norm ball holds more than the inscribed box (limits / sqrt(2)).
    r = 1 / np.sqrt(2)
    inner = jp.AxisLimits(vmax=[259.0 * r] * 2, amax=[890.0 * r] * 2, jmax=[8900.0 * r] * 2)
    assert path.duration < jp.plan_path(THESIS, inner, shape=shape, through=True).duration


def test_norm_limits_on_random_paths_and_equal_rows_per_axis():
    rng = np.random.default_rng(7)
    lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
    for d in (1, 3, 5):
        pts = rng.uniform(-1, 1, size=(4, d))
        path = jp.plan_path(pts, lim, shape="constant-jerk", through=True)
        check(path, pts, [1.0] * d, [2.0] * d, [10.0] * d)
        norms_within(path.sample(path.duration / 5000), lim)
        # The old meaning of a Limits, spelled with equal rows: per axis.
        rows = jp.AxisLimits(vmax=[1.0] * d, amax=[2.0] * d, jmax=[10.0] * d)
        per_axis = jp.plan_path(pts, rows, shape="constant-jerk", through=True)
        check(per_axis, pts, [1.0] * d, [2.0] * d, [10.0] * d)
        if d == 1:
            # One axis: the norm is the axis, the same plan either way.
            assert per_axis.duration == path.duration
        else:
            s = per_axis.sample(per_axis.duration / 5000)
            assert np.sqrt((s.v**2).sum(axis=1)).max() > 1.0 + 1e-6


def test_repeated_waypoints_are_merged_with_one_warning():
    lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
    pts = [[0, 0], [0, 0], [1, 0], [1, 0], [1, 0], [1, 1]]
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        path = jp.plan_path(pts, lim, shape="constant-jerk", through=True)
    assert len(w) == 1 and issubclass(w[0].category, jp.JerkplanWarning)
    assert "points [1, 3, 4]" in str(w[0].message)
    assert "ThroughPath.merged_waypoints" in str(w[0].message)
    assert path.merged_waypoints == [1, 3, 4] and path.source_indices.tolist() == [0, 2, 5]
    assert len(path) == 3 and path.waypoint_times.shape == (3,)
    assert path.waypoint_velocities.shape == (3, 2)
    exact_waypoints(path, pts)
    merged = jp.plan_path([[0, 0], [1, 0], [1, 1]], lim, shape="constant-jerk", through=True)
    assert path.duration == merged.duration
    # All equal: at rest there, duration 0, the same one warning.
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        rest = jp.plan_path([[2, 3]] * 3, lim, through=True)
    assert len(w) == 1 and "all 3 way points are equal" in str(w[0].message)
    assert rest.duration == 0.0 and rest.merged_waypoints == [1, 2] and len(rest) == 1
    assert rest.at(0.0)[0].tolist() == [2.0, 3.0] and rest.waypoints.tolist() == [[2.0, 3.0]]
    # Nothing merged: no warning.
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        jp.plan_path([[0, 0], [1, 0], [1, 1]], AXES, through=True)


def test_errors_name_the_callers_way_point():
    lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
    with pytest.raises(ValueError, match=r"points\[3\]") as e, warnings.catch_warnings():
        warnings.simplefilter("ignore", jp.JerkplanWarning)
        jp.plan_path([[0, 0], [0, 0], [1, 0], [1, float("nan")]], lim, through=True)
    assert (e.value.field, e.value.index) == ("points", 3)
    with pytest.raises(ValueError, match="points"):
        jp.plan_path([[0, 0]], lim, through=True)


@settings(max_examples=12, deadline=None)
@given(
    st.integers(2, 3),
    st.lists(st.integers(0, 3), min_size=3, max_size=5),
    st.integers(0, 2**32 - 1),
    st.sampled_from(jp.SHAPES),
)
def test_hypothesis_norms_at_samples_and_exact_waypoints(d, runs, seed, shape):
    """Random 2-D and 3-D paths, some way points repeated (each run of
    ``r + 1`` copies), under norm limits: the norms at every sample, every
    way point exactly, never slower than stopping."""
    rng = np.random.default_rng(seed)
    pts = np.repeat(rng.uniform(-1, 1, size=(len(runs), d)), [r + 1 for r in runs], axis=0)
    lim = jp.Limits(vmax=1.0, amax=3.0, jmax=20.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", jp.JerkplanWarning)
        path = jp.plan_path(pts, lim, shape=shape, through=True)
    assert len(path) == len(runs) and len(path.merged_waypoints) == sum(runs)
    exact_waypoints(path, pts)
    norms_within(path.sample(path.duration / 3000), lim)
    assert path.duration <= path.stop_duration


def test_through_refuses_what_it_does_not_use():
    for kw in ({"tightness": 5.0}, {"speeds": [None] * 5}):
        with pytest.raises(ValueError, match="not used with through=True") as e:
            jp.plan_path(THESIS, AXES, through=True, **kw)
        assert e.value.field == next(iter(kw))
    with pytest.raises(ValueError):
        jp.plan_path([[0.0, 0.0]], AXES, through=True)
    with pytest.raises(TypeError):
        jp.plan_path(THESIS, "fast", through=True)
    with pytest.raises(ValueError):
        jp.plan_path(THESIS, jp.AxisLimits(vmax=[1.0], amax=[1.0], jmax=[1.0]), through=True)


def test_default_is_unchanged():
    assert isinstance(jp.plan_path(THESIS, jp.Limits(259, 890, 8900)), jp.Path)


# ------------------------------------ way-point times f64 cannot tell apart

# The core's TIME_RESOLUTION_ULPS (design §1, "Time resolution"): where f64
# cannot tell two way points' times apart, each is reached to within 4 ulps
# of the path's largest coordinate magnitude (summed over the pieces at that
# instant), else the plan is refused.
TIME_RESOLUTION_ULPS = 4 * np.finfo(float).eps


def within_resolution(path: jp.ThroughPath) -> None:
    """Each way point at its time: exactly where its time differs from every
    other's, else to within the rule's resolution of it."""
    times = path.waypoint_times
    scale = np.abs(path.waypoints).max()
    for i, (t, w) in enumerate(zip(times, path.waypoints)):
        p = path.at(t)[0]
        if list(times).count(t) == 1:
            assert p.tolist() == w.tolist(), (i, t)
        else:
            tol = TIME_RESOLUTION_ULPS * scale * len(times)
            assert (np.abs(p - w) <= tol).all(), (i, t, p, w)


TINY_CASES = [
    [[0, -1], [0, 0], [0, -7.48946662e-134]],
    # A tiny move on an axis whose other coordinates are 0: last, in 3-D,
    # and first (where f64 resolves its time).
    [[0, 0], [0, 1], [1e-300, 1]],
    [[0, 0, 0], [0, 1, 0], [1e-300, 1, 0]],
    [[0, 0], [1e-300, 0], [1e-300, 1]],
]


@pytest.mark.parametrize("pts", TINY_CASES)
@pytest.mark.parametrize("shape", jp.SHAPES)
@pytest.mark.parametrize("norm", [False, True])
def test_a_last_span_below_the_resolution_is_planned(pts, shape, norm):
    """Issue 10: the path hypothesis found (its last piece lasts ~1e-45 s at
    ~1.2 s, and moves y by 7.5e-134 where y's coordinates are of magnitude
    1) was refused through mode's ``ValueError: the request's numbers
    overflow f64``; it is planned, its last two way points sharing a time."""
    d = len(pts[0])
    if norm:
        lim = jp.Limits(vmax=1.0, amax=10.0, jmax=200.0)
    else:
        lim = jp.AxisLimits(vmax=[1] * d, amax=[10] * d, jmax=[200] * d)
    path = jp.plan_path(pts, lim, shape=shape, through=True)
    if pts[1][0] == 0:
        assert path.waypoint_times[1] == path.waypoint_times[2]
    within_resolution(path)
    p, v, a, _ = path.at(path.duration)
    assert p.tolist() == pts[-1] and not v.any() and not a.any()
    for kw in ({"tolerance": 0.01}, {}):
        other = jp.plan_path(pts, lim, shape=shape, **kw)
        assert other.at(other.duration)[0].tolist() == pts[-1]


def test_the_fuzz_case_is_planned_within_the_resolution():
    """The modes fuzzer's case (a 3.6 s segment moving x by 3.8 at 1.8e25 s,
    whose ulp is 4e9 s) loses 3.8 where the path's resolution is 4 ulps of
    3.7e25: planned in through, tube and blended modes (through mode refused
    it before), each way point at its time to within the resolution."""
    pts = [[-0.16679534912109376, -3.6604362774128266e25], [-0.17586669921875, -3.0], [-4.0, -1.0]]
    lim = jp.Limits(vmax=2.0, amax=0.001, jmax=0.1)
    for shape in jp.SHAPES:
        within_resolution(jp.plan_path(pts, lim, shape=shape, through=True))
    for kw in ({"tolerance": 0.01}, {}):
        path = jp.plan_path(pts, lim, **kw)
        assert path.at(path.duration)[0].tolist() == pts[-1]


@st.composite
def through_requests(draw):
    """Random through requests whose coordinates mix magnitudes: 0, below
    the resolution (1e-140 to 1e-20: from 0, a span whose piece may not
    advance its start time), normal (1e-3 to 100) and large (1e3 to 1e8,
    which make the times large); the first way point of magnitude 1 to 100
    on every axis, so no axis's resolution is below that of 1."""
    dim = draw(st.integers(1, 3))
    n = draw(st.integers(2, 4))
    sign = st.sampled_from([-1.0, 1.0])
    coord = st.one_of(
        st.just(0.0),
        st.sampled_from([7.48946662e-134, 1e-140, 1e-20]),
        st.floats(1e-3, 100.0),
        st.floats(1e3, 1e8),
    )
    points = [[draw(sign) * draw(st.floats(1.0, 100.0)) for _ in range(dim)]]
    for _ in range(n - 1):
        points.append([draw(sign) * draw(coord) for _ in range(dim)])
    if draw(st.booleans()):
        # The hypothesis case's ending: to the origin, then a span below
        # the resolution (its piece shorter than an ulp of its start time).
        tiny = st.sampled_from([7.48946662e-134, 1e-140, 1e-20])
        points += [[0.0] * dim, [draw(sign) * draw(tiny) for _ in range(dim)]]
    if draw(st.booleans()):
        lim = jp.Limits(
            vmax=draw(st.floats(1.0, 500.0)),
            amax=draw(st.floats(10.0, 5000.0)),
            jmax=draw(st.floats(100.0, 1e5)),
        )
    else:
        axis = st.lists(st.floats(1.0, 500.0), min_size=dim, max_size=dim)
        lim = jp.AxisLimits(
            vmax=draw(axis),
            amax=[10 * x for x in draw(axis)],
            jmax=[200 * x for x in draw(axis)],
        )
    return np.array(points), lim, draw(st.sampled_from(jp.SHAPES))


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(req=through_requests())
def test_random_through_paths_hit_every_way_point_keep_limits_and_rest(req):
    """Modelled on ``test_random_paths_keep_limits_rest_and_tightness``
    (tests/python/test_paths.py), in through mode: every way point hit at
    its time (to within the resolution where times coincide), the limits
    at the samples (per axis, or the norms), at rest exactly at both ends."""
    points, lim, shape = req

    def segment_refused(a, b) -> bool:
        try:
            jp.plan_motion(a, b, limits=lim, shape=shape)
        except ValueError:
            return True
        return False

    # A tiny span on a large coordinate rounds to a repeat: merged.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", jp.JerkplanWarning)
        try:
            path = jp.plan_path(points, lim, shape=shape, through=True)
        except ValueError:
            # The motion planner's known limit (README, "Many axes": the
            # axes of one motion within ~100 decades of each other; a
            # 7.5e-134 move over a 1e7 one's duration) refuses a segment
            # rest to rest already: not this rule's.
            assume(any(segment_refused(a, b) for a, b in zip(points, points[1:])) is False)
            raise
    if len(path.source_indices) == 1:
        assert path.duration == 0.0
        return
    within_resolution(path)
    s = path.sample(path.duration / 1500)
    assert s.p[0].tolist() == points[0].tolist() and s.p[-1].tolist() == points[-1].tolist()
    assert not s.v[0].any() and not s.v[-1].any() and not s.a[-1].any()
    if isinstance(lim, jp.Limits):
        norms_within(s, lim)
    else:
        tol = 1 + jp.LIMIT_RELATIVE
        for x, bound in ((s.v, lim.vmax), (s.a, lim.amax), (s.j, lim.jmax)):
            assert (np.abs(x) <= np.asarray(bound) * tol).all()
    assert path.duration <= path.stop_duration


@pytest.mark.parametrize("shape", jp.SHAPES)
def test_a_push_whose_motion_ends_beyond_the_clock_is_taken_and_stopped(shape):
    """The fuzz case pushed into a through or tube stream at 1 ms: the motion
    would end at 1.8e25 s, where the clock (a tick count times the period)
    cannot resolve the period, but the clock rule is on the push's first
    set-point, the next tick (design §1, "The streams' clock"; before, the
    push raised ``OutOfRange``): it is taken, played within the limits, and
    ``stop()`` brings it to rest. At a period of 1e22 s it ends exactly at
    its end. The tiny paths are taken by every stream and end exactly at
    their ends."""
    huge = [[-0.16679534912109376, -3.6604362774128266e25], [-0.17586669921875, -3.0], [-4.0, -1.0]]
    lim = jp.Limits(vmax=2.0, amax=0.001, jmax=0.1)
    tiny_lim = jp.Limits(vmax=1.0, amax=10.0, jmax=200.0)
    makers = (
        lambda lim, pts, period: jp.ThroughStream(lim, period, start=pts[0], shape=shape),
        lambda lim, pts, period: jp.TubeStream(
            lim, period, start=pts[0], tolerance=0.01, shape=shape
        ),
    )

    def run(s):
        while True:
            sp = s.next()
            if sp.status == "done":
                return sp.p.tolist()

    for make in makers:
        s = make(lim, huge, 1e-3)
        s.push(huge[1])
        assert s.time_to_end > 1e25
        out = s.take(20)
        assert (out.status != "done").all()
        tol = 1 + jp.LIMIT_RELATIVE
        for x, bound in [(out.v, 2.0), (out.a, 0.001), (out.j, 0.1)]:
            assert (np.abs(x) <= bound * tol).all()
        s.stop()
        rest = s.take(10_000, until_done=True)
        assert rest.status[-1] == "done" and len(rest.t) < 10_000
        assert (rest.v[-1] == 0.0).all() and (rest.a[-1] == 0.0).all()
        s = make(lim, huge, 1e22)
        s.push(huge[1])
        s.push(huge[2])
        assert run(s) == huge[2]
    for make in (
        *makers,
        lambda lim, pts, period: jp.Stream(lim, period, start=pts[0], shape=shape),
    ):
        for tiny in TINY_CASES:
            s = make(tiny_lim, tiny, 1e-3)
            s.push(tiny[1])
            s.push(tiny[2])
            assert run(s) == tiny[2]
