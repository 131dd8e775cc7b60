"""Paths through the Python API (design §5, §7): the thesis §5.2 path, and
hypothesis-generated 2-, 3-, 6- and 7-D paths under both kinds of limits and
every shape, checked on their samples."""

from __future__ import annotations

import math
import pickle
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import jerkplan as jp

SLACK = 1.0 + jp.LIMIT_RELATIVE  # design §7: relative 1e-9
PTS_5_2 = [[10, 10], [2, 80], [100, 100], [150, 50], [100, 10]]
LIM_5_2 = jp.Limits(vmax=259.0, amax=890.0, jmax=8900.0)


def polyline_distance(p: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Distance of every row of ``p`` (m, d) from the polyline through ``w``."""
    a, b = w[:-1], w[1:]
    ab = b - a
    rel = p[:, None, :] - a[None, :, :]
    den = np.einsum("kd,kd->k", ab, ab)
    num = np.einsum("mkd,kd->mk", rel, ab)
    # A line so short that |ab|² underflows: its start is near enough.
    s = np.clip(np.divide(num, den, out=np.zeros_like(num), where=den > 0), 0.0, 1.0)
    nearest = a[None] + s[..., None] * ab[None]
    return np.min(np.linalg.norm(p[:, None, :] - nearest, axis=2), axis=1)


def sine_dip(lim, dim: int) -> float:
    """The sine shape's documented retrograde dip (design §3: position dips by
    1.7e-7·A·T² at a ramp's end, T = πA/(2J)), bounded over every direction a
    straight piece may take: along a line A ≤ √d·max amax, J ≥ min jmax."""
    if isinstance(lim, jp.AxisLimits):
        a, j = math.sqrt(dim) * float(np.max(lim.amax)), float(np.min(lim.jmax))
    else:
        a, j = lim.amax, lim.jmax
    t = math.pi * a / (2.0 * j)
    return 2e-7 * a * t * t


def check_path(path: jp.Path, points, lim, dt: float) -> jp.Samples:
    """design §7 on the samples: finite, within the limits, from rest at the
    first way point to rest at the last, within the effective tightness of
    the polyline; the sampling rule of segments."""
    w = np.asarray(points, dtype=float).reshape(len(points), -1)
    s = path.sample(dt)
    n, d = len(s), path.dim
    assert d == w.shape[1] and s.p.shape == s.v.shape == s.a.shape == s.j.shape == (n, d)
    assert n == path.sample_count(dt) == len(s.t)
    for x in (s.t, s.p, s.v, s.a, s.j):
        assert np.all(np.isfinite(x))
    np.testing.assert_array_equal(s.t[:-1], np.arange(n - 1) * dt)
    assert s.t[-1] == path.duration
    # Hard limits, in the norm or per axis.
    if isinstance(lim, jp.AxisLimits):
        for x, key in ((s.v, "vmax"), (s.a, "amax"), (s.j, "jmax")):
            assert np.all(np.abs(x) <= getattr(lim, key) * SLACK), key
    else:
        for x, bound in ((s.v, lim.vmax), (s.a, lim.amax), (s.j, lim.jmax)):
            assert np.max(np.linalg.norm(x, axis=1)) <= bound * SLACK
    # Start and end at rest, exactly at the way points.
    np.testing.assert_array_equal(s.p[0], w[0])
    np.testing.assert_array_equal(s.p[-1], w[-1])
    for x in (s.v, s.a):
        assert not np.any(x[0]) and not np.any(x[-1])
    # Within the effective tightness of the polyline (a blend never leaves
    # the ball of radius ε around its corner); the sine shape may dip
    # backwards along a line by its documented amount.
    eps = path.effective_tightness
    assert eps.shape == (len(w),) and eps[0] == eps[-1] == 0.0 and np.all(eps >= 0)
    scale = max(1.0, float(np.max(np.abs(w))))
    tol = 1e-9 * scale + (sine_dip(lim, d) if path.shape == "sine" else 0.0)
    assert np.max(polyline_distance(s.p, w)) <= np.max(eps) + tol
    speeds = path.waypoint_speeds
    assert speeds[0] == speeds[-1] == 0.0 and np.all(speeds >= 0)
    return s


def test_thesis_5_2_path():
    path = jp.plan_path(PTS_5_2, LIM_5_2, tightness=10.0)
    assert (path.dim, path.shape, path.limits) == (2, "sine", LIM_5_2)
    assert path.angular_limits is None
    np.testing.assert_array_equal(path.effective_tightness, [0, 10, 10, 10, 0])
    assert path.corners == ["stop", "blend", "blend", "blend", "stop"]
    kinds = [(p.kind, p.waypoint) for p in path.pieces]
    assert kinds == [("line", 0), ("blend", 1), ("line", 1), ("blend", 2),
                     ("line", 2), ("blend", 3), ("line", 3)]  # fmt: skip
    pieces = path.pieces
    assert pieces[0].start == 0.0 and pieces[-1].end == path.duration
    for a, b in zip(pieces, pieces[1:]):
        assert a.end == b.start and a.duration > 0
    s = check_path(path, PTS_5_2, LIM_5_2, 0.001)
    assert s.q is None and s.w is None and s.dw is None and s.ddw is None
    # Blending saves time against stopping at every way point.
    polyline = jp.plan_path(PTS_5_2, LIM_5_2, tightness=0.0)
    assert [p.kind for p in polyline.pieces] == ["line"] * 4
    assert not np.any(polyline.waypoint_speeds)
    assert path.duration < polyline.duration
    check_path(polyline, PTS_5_2, LIM_5_2, 0.001)


def test_at_matches_samples_and_rests_outside():
    path = jp.plan_path(PTS_5_2, LIM_5_2, tightness=10.0, shape="smooth")
    s = path.sample(0.003)
    for k in range(0, len(s), 97):
        for got, want in zip(path.at(float(s.t[k])), (s.p[k], s.v[k], s.a[k], s.j[k])):
            np.testing.assert_array_equal(got, want)
    p, v, a, j = path.at(-1.0)
    assert p.tolist() == [10.0, 10.0] and not v.any() and not a.any() and not j.any()
    assert path.at(1e9)[0].tolist() == [100.0, 10.0]
    assert path.orientation_at(0.5) is None


def test_derivatives_agree():
    # Cross-check: finite differences of p and v against v and a.
    path = jp.plan_path(PTS_5_2, LIM_5_2, tightness=10.0, shape="smooth")
    s = path.sample(1e-5)
    dv = np.gradient(s.p, s.t, axis=0)[1:-2]
    da = np.gradient(s.v, s.t, axis=0)[1:-2]
    np.testing.assert_allclose(dv, s.v[1:-2], atol=1e-2)
    np.testing.assert_allclose(da, s.a[1:-2], atol=1.0)


def test_one_dimensional_list_and_numpy_inputs():
    lim = jp.Limits(1, 2, 10)
    a = jp.plan_path([0.0, 1.0, 3.0], lim, tightness=0.2)
    b = jp.plan_path(np.array([[0], [1], [3]], dtype=np.int64), lim, tightness=np.float64(0.2))
    assert a.dim == b.dim == 1 and a.duration == b.duration
    check_path(a, [0.0, 1.0, 3.0], lim, 0.01)
    assert a.waypoints.shape == (3, 1)


def test_per_waypoint_tightness_and_speeds():
    lim = LIM_5_2
    path = jp.plan_path(PTS_5_2, lim, tightness=[0, 5, 0, 20, 0])
    np.testing.assert_array_equal(path.effective_tightness, [0, 5, 0, 20, 0])
    assert path.corners == ["stop", "blend", "stop", "blend", "stop"]
    assert path.waypoint_speeds[2] == 0.0  # tightness 0: a stop
    free = jp.plan_path(PTS_5_2, lim, tightness=10.0)
    asked = jp.plan_path(PTS_5_2, lim, tightness=10.0, speeds=[None, 30.0, math.nan, 0.0, None])
    got = asked.waypoint_speeds
    assert got[1] <= 30.0 and got[2] == pytest.approx(free.waypoint_speeds[2], rel=0.5)
    assert got[3] == 0.0 and asked.effective_tightness[3] == 0.0
    assert asked.duration > free.duration
    check_path(asked, PTS_5_2, lim, 0.002)
    # Requests above what the limits allow change nothing.
    fast = jp.plan_path(PTS_5_2, lim, tightness=10.0, speeds=[1e9] * 5)
    np.testing.assert_array_equal(fast.waypoint_speeds, free.waypoint_speeds)


def test_large_tightness_is_clamped():
    path = jp.plan_path([[0, 0], [1, 0], [1, 4]], jp.Limits(1, 5, 50), tightness=100.0)
    # At most half the shorter line; the planner takes less where the
    # blend's planned speed needs less (issue 10: the rest goes to the
    # lines).
    eps = path.effective_tightness.tolist()
    assert eps[0] == eps[2] == 0.0 and 0.0 < eps[1] <= 0.5


def test_reversal_stops():
    path = jp.plan_path([[0, 0], [1, 0], [0.5, 0]], jp.Limits(1, 5, 50), tightness=0.2)
    assert path.effective_tightness[1] == 0.0 and path.waypoint_speeds[1] == 0.0


def test_axis_limits():
    lim = jp.AxisLimits(vmax=[1.0, 2.0, 3.0], amax=[10, 20, 30], jmax=[100, 200, 300])
    assert lim.dim == 3 and lim.vmax.tolist() == [1.0, 2.0, 3.0]
    assert lim == jp.AxisLimits([1, 2, 3], [10, 20, 30], [100, 200, 300])
    assert lim != jp.AxisLimits([1, 2, 3], [10, 20, 30], [100, 200, 301])
    assert repr(lim) == (
        "AxisLimits(vmax=[1.0, 2.0, 3.0], amax=[10.0, 20.0, 30.0], jmax=[100.0, 200.0, 300.0])"
    )
    assert pickle.loads(pickle.dumps(lim)) == lim
    pts = [[0, 0, 0], [1, 2, 0], [2, 2, 3]]
    path = jp.plan_path(pts, lim, tightness=0.3)
    assert path.limits == lim
    s = check_path(path, pts, lim, 0.001)
    # Some axis reaches its own limit (the path is not needlessly slow).
    assert np.max(np.abs(s.v) / lim.vmax) > 0.9


def test_orientations():
    h = math.sqrt(0.5)
    q = [[1, 0, 0, 0], [h, 0, 0, h], [0, 0, 0, 2.0]]  # need not be normalised
    pts = [[0, 0, 0], [1, 0, 0], [1, 1, 0]]
    ang = jp.Limits(1.0, 2.0, 10.0)
    path = jp.plan_path(pts, jp.Limits(1, 5, 50), tightness=0.1, orientations=q,
                        angular_limits=ang)  # fmt: skip
    assert path.angular_limits == ang
    s = check_path(path, pts, jp.Limits(1, 5, 50), 0.002)
    assert s.q.shape == (len(s), 4) and s.w.shape == s.dw.shape == s.ddw.shape == (len(s), 3)
    np.testing.assert_allclose(np.linalg.norm(s.q, axis=1), 1.0, rtol=1e-12)
    np.testing.assert_allclose(s.q[0], [1, 0, 0, 0], atol=1e-15)
    np.testing.assert_allclose(np.abs(s.q[-1]), [0, 0, 0, 1], atol=1e-12)
    assert np.max(np.linalg.norm(s.w, axis=1)) <= ang.vmax * SLACK
    assert np.max(np.linalg.norm(s.dw, axis=1)) <= ang.amax * SLACK
    assert np.max(np.linalg.norm(s.ddw, axis=1)) <= ang.jmax * SLACK
    assert not s.w[0].any() and not s.w[-1].any()
    qt, w, dw, ddw = path.orientation_at(path.duration / 2)
    assert qt.shape == (4,) and w.shape == dw.shape == ddw.shape == (3,)


def test_repr_and_pieces():
    path = jp.plan_path(PTS_5_2, LIM_5_2, tightness=10.0)
    assert repr(path).startswith("Path(dim=2, waypoints=5, shape='sine', limits='norm'")
    assert repr(path.pieces[1]).startswith("PathPiece(kind='blend', waypoint=1,")
    assert repr(path.sample(0.1)).startswith("Samples(n=")


# ------------------------------------------------------------ random paths


@st.composite
def path_requests(draw):
    dim = draw(st.sampled_from([2, 3, 6, 7]))
    n = draw(st.integers(2, 6))
    coord = st.one_of(st.just(0.0), st.floats(-100.0, 100.0, allow_subnormal=False))
    points = np.array(draw(st.lists(st.lists(coord, min_size=dim, max_size=dim),
                                    min_size=n, max_size=n)))  # fmt: skip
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
    tightness = draw(
        st.one_of(
            st.just(0.0),
            st.floats(0.0, 50.0),
            st.lists(st.floats(0.0, 50.0), min_size=n, max_size=n),
        )
    )
    # Requests below the speed floor (1e-12 of the usable vmax, subnormal
    # ones too) are stops.
    speed = st.one_of(
        st.none(),
        st.just(math.nan),
        st.just(0.0),
        st.sampled_from([5e-324, 1e-300]),
        st.floats(1e-3, 600.0),
    )
    speeds = draw(st.one_of(st.none(), st.lists(speed, min_size=n, max_size=n)))
    shape = draw(st.sampled_from(jp.SHAPES))
    return points, lim, tightness, speeds, shape


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(req=path_requests())
def test_random_paths_keep_limits_rest_and_tightness(req):
    points, lim, tightness, speeds, shape = req
    # Hypothesis repeats points on purpose: merged, with a warning.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", jp.JerkplanWarning)
        path = jp.plan_path(points, lim, tightness=tightness, speeds=speeds, shape=shape)
    kept = path.source_indices
    np.testing.assert_array_equal(path.waypoints, np.asarray(points, dtype=float)[kept])
    if len(kept) == 1:
        # All equal: at rest at the point, like a segment from p to p.
        assert path.duration == 0.0 and path.pieces == [] and len(path.sample(0.01)) == 1
        for t in (-1.0, 0.0, 1.0):
            p, v, a, j = path.at(t)
            assert p.tolist() == list(path.waypoints[0]) and not (v.any() or a.any() or j.any())
        return
    assume(path.sample_count(path.duration / 1500) < 5000)
    check_path(path, path.waypoints, lim, path.duration / 1500)
    if speeds is not None:
        for got, i in zip(path.waypoint_speeds, kept):
            want = speeds[i]  # a merged run plans the lowest of its speeds
            if want is not None and not math.isnan(want):
                assert got <= want


# ---------------------------------------------------- a fixed core bug


# Collinear way points pass through at speed; a line shorter than about
# 1e-107 between two of them once asked the core for a speed bump below an
# ulp of that speed, whose quintic overflowed (OutOfRange). Now a cruise.
@pytest.mark.parametrize("shape", jp.SHAPES)
def test_collinear_pass_through_a_tiny_line(shape):
    path = jp.plan_path([[1.0], [1e-151], [0.0], [-1.0]], jp.Limits(4.0, 10.0, 100.0), shape=shape)
    assert path.waypoints[:, 0].tolist() == [1.0, 1e-151, 0.0, -1.0]
    p, v, _, _ = path.at(path.duration)
    assert p.tolist() == [-1.0] and not v.any()


@pytest.mark.parametrize("shape", jp.SHAPES)
def test_never_slower_than_stopping_and_the_choice_is_reported(shape):
    """Issue 10, item 1: at small tightness the planner stops where a slow
    blend would lose time, and says so per way point."""
    stop = jp.plan_path(PTS_5_2, LIM_5_2, tightness=0.0, shape=shape)
    assert stop.corners == ["stop"] * 5
    for t in (0.1, 1.0, 10.0, 30.0):
        path = jp.plan_path(PTS_5_2, LIM_5_2, tightness=t, shape=shape)
        assert path.duration <= stop.duration * (1 + 1e-12)
        eps = path.effective_tightness
        assert path.corners[0] == path.corners[-1] == "stop"
        assert [c == "blend" for c in path.corners] == [e > 0 for e in eps]


def test_a_collinear_chain_is_one_segment():
    """Issue 10, item 3 (part): 1,001 collinear points within 1.001x of one
    segment, passed without stopping."""
    lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
    pts = np.linspace([0.0, 0.0], [3.0, 4.0], 1001)
    one = jp.plan_path(pts[[0, -1]], lim)
    chain = jp.plan_path(pts, lim)
    assert chain.duration <= one.duration * 1.001
    assert chain.corners[1:-1] == ["pass"] * 999
    np.testing.assert_array_equal(chain.at(chain.duration)[0], pts[-1])
