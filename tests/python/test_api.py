"""The Python API on the thesis §5.1 cases and on hypothesis-generated
requests: limits and end conditions checked on the samples."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import jerkplan as jp

SLACK = 1.0 + jp.LIMIT_RELATIVE  # design §7: relative 1e-9

# (distance in mm, the case each shape must report) for the §5.1 limits.
CASES_5_1 = [
    (300.0, "reaches-amax-and-vmax"),
    (50.0, "reaches-amax"),
    (3.0, "reaches-neither"),
]


def check_samples(seg: jp.Segment, lim: jp.Limits, p1, p2, v1, v2, dt) -> jp.Samples:
    s = seg.sample(dt)
    assert len(s) == seg.sample_count(dt) == len(s.t) == len(s.p) == len(s.j)
    assert np.all(np.isfinite(np.stack([s.t, s.p, s.v, s.a, s.j])))
    assert np.max(np.abs(s.v)) <= lim.vmax * SLACK
    assert np.max(np.abs(s.a)) <= lim.amax * SLACK
    assert np.max(np.abs(s.j)) <= lim.jmax * SLACK
    # t = k*dt, then the final instant exactly.
    k = np.arange(len(s) - 1)
    np.testing.assert_array_equal(s.t[:-1], k * dt)
    assert s.t[-1] == seg.duration
    assert len(s) == 1 or s.t[-2] < seg.duration
    # End conditions exactly (design §7).
    assert (s.p[0], s.v[0], s.a[0]) == (p1, v1, 0.0)
    assert (s.p[-1], s.v[-1], s.a[-1]) == (p2, v2, 0.0)
    return s


@pytest.mark.parametrize("shape", jp.SHAPES)
@pytest.mark.parametrize(("distance", "case"), CASES_5_1)
def test_thesis_5_1_cases(lim51, shape, distance, case):
    seg = jp.plan_segment(0.0, distance, v1=0.0, v2=0.0, limits=lim51, shape=shape)
    assert seg.case == case
    assert seg.shape == shape
    assert seg.limits == lim51
    cp = seg.control_points
    assert isinstance(cp, np.ndarray) and cp.dtype == np.float64
    assert cp.ndim == 2 and cp.shape[1] == 4 and 2 <= cp.shape[0] <= 8
    np.testing.assert_array_equal(cp[0], [0.0, 0.0, 0.0, 0.0])
    np.testing.assert_array_equal(cp[-1], [seg.duration, distance, 0.0, 0.0])
    assert np.all(np.diff(cp[:, 0]) > 0)
    pieces = seg.pieces
    assert len(pieces) == cp.shape[0] - 1
    assert [p.start for p in pieces] == pytest.approx(cp[:-1, 0].tolist(), abs=1e-15)
    assert pieces[-1].end == pytest.approx(seg.duration, rel=1e-15)
    s = check_samples(seg, lim51, 0.0, distance, 0.0, 0.0, 0.001)
    if case == "reaches-amax-and-vmax":
        assert np.max(s.v) > 0.999 * lim51.vmax
    if case != "reaches-neither":
        assert np.max(s.a) > 0.999 * lim51.amax
    else:
        assert np.max(s.a) < 0.95 * lim51.amax
    # Long moves cannot beat cruising at vmax all the way.
    assert seg.duration > distance / lim51.vmax


def test_thesis_case_1_duration_by_hand(lim51):
    # Constant jerk: T = amax/jmax = 0.031846 s; reaching vmax from rest takes
    # vmax/amax + T = 0.206846 s and 45.97 mm per ramp; the 208.06 mm cruise
    # at vmax takes 0.468077 s; total 2·0.206846 + 0.468077 = 0.881770 s.
    seg = jp.plan_segment(0, 300, limits=lim51, shape="constant-jerk")
    assert seg.duration == pytest.approx(0.8817612, abs=1e-6)
    assert seg.peak_velocity == 444.5


def test_shapes_order_by_duration(lim51):
    d = {s: jp.plan_segment(0, 300, limits=lim51, shape=s).duration for s in jp.SHAPES}
    assert d["constant-jerk"] < d["smooth"] < d["sine"]


def test_at_matches_samples_and_clamps(lim51):
    seg = jp.plan_segment(10.0, -40.0, limits=lim51, shape="smooth")
    s = seg.sample(0.002)
    for k in range(0, len(s), 17):
        assert seg.at(float(s.t[k])) == (s.p[k], s.v[k], s.a[k], s.j[k])
    assert seg.at(-1.0) == (10.0, 0.0, 0.0, 0.0)
    assert seg.at(1e6) == (-40.0, 0.0, 0.0, 0.0)
    p, v, a, j = seg.at(seg.duration / 2)
    assert v < 0 and all(isinstance(x, float) for x in (p, v, a, j))


def test_derivatives_agree(lim51):
    # Cross-check: finite differences of the samples against v and a.
    seg = jp.plan_segment(0, 50, limits=lim51, shape="smooth")
    dt = 1e-5
    s = seg.sample(dt)
    np.testing.assert_allclose(np.gradient(s.p, s.t)[1:-2], s.v[1:-2], atol=1e-3)
    np.testing.assert_allclose(np.gradient(s.v, s.t)[1:-2], s.a[1:-2], atol=0.5)


def test_moving_end_speeds(lim51):
    seg = jp.plan_segment(0, 100, v1=100.0, v2=200.0, limits=lim51, shape="sine")
    check_samples(seg, lim51, 0.0, 100.0, 100.0, 200.0, 0.001)


def test_empty_and_linear(lim51):
    empty = jp.plan_segment(5.0, 5.0, limits=lim51)
    assert empty.case == "empty" and empty.duration == 0.0
    s = empty.sample(0.001)
    assert len(s) == 1 and s.p[0] == 5.0
    # Already at vmax at both ends: one constant-velocity piece (thesis case 3).
    lin = jp.plan_segment(0, 44.45, v1=444.5, v2=444.5, limits=lim51, shape="smooth")
    assert lin.case == "linear" and lin.duration == pytest.approx(0.1)
    assert [p.kind for p in lin.pieces] == ["velocity-cruise"]


def test_piece_kinds(lim51):
    seg = jp.plan_segment(0, 300, limits=lim51, shape="constant-jerk")
    assert [p.kind for p in seg.pieces] == [
        "acceleration-ramp-up",
        "acceleration-cruise",
        "acceleration-ramp-down",
        "velocity-cruise",
        "acceleration-ramp-up",
        "acceleration-cruise",
        "acceleration-ramp-down",
    ]
    q = seg.pieces[0]
    assert q.duration == q.end - q.start and len(q.coefficients) == 6


def test_limits_object():
    lim = jp.Limits(1, 2, 3)
    assert (lim.vmax, lim.amax, lim.jmax) == (1.0, 2.0, 3.0)
    assert lim == jp.Limits(vmax=1.0, amax=2.0, jmax=3.0)
    assert lim != jp.Limits(1, 2, 4)
    assert repr(lim) == "Limits(vmax=1.0, amax=2.0, jmax=3.0)"
    import pickle

    assert pickle.loads(pickle.dumps(lim)) == lim


def test_numpy_scalars_are_accepted(lim51):
    seg = jp.plan_segment(np.float64(0), np.int64(300), limits=lim51, shape="sine")
    assert seg.control_points[-1, 1] == 300.0


def test_positional_arguments(lim51):
    a = jp.plan_segment(0.0, 300.0, 0.0, 0.0, lim51, "smooth")
    b = jp.plan_segment(0.0, 300.0, limits=lim51, shape="smooth")
    assert a.duration == b.duration


limits_st = st.builds(
    jp.Limits,
    vmax=st.floats(1e-3, 1e3),
    amax=st.floats(1e-3, 1e4),
    jmax=st.floats(1e-2, 1e6),
)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    lim=limits_st,
    p1=st.floats(-1e3, 1e3),
    # Distances below 1e-6 are the core's own tests' business (see
    # test_tiny_distance_is_a_proper_segment).
    distance=st.one_of(st.just(0.0), st.floats(1e-6, 1e3), st.floats(1e-6, 1e3).map(lambda d: -d)),
    f1=st.one_of(st.just(0.0), st.just(1.0), st.floats(0.0, 1.0)),
    f2=st.one_of(st.just(0.0), st.just(1.0), st.floats(0.0, 1.0)),
    shape=st.sampled_from(jp.SHAPES),
)
def test_random_requests_keep_limits_and_end_conditions(lim, p1, distance, f1, f2, shape):
    p2 = p1 + distance
    direction = 1.0 if p2 >= p1 else -1.0
    v1, v2 = direction * f1 * lim.vmax, direction * f2 * lim.vmax
    try:
        seg = jp.plan_segment(p1, p2, v1=v1, v2=v2, limits=lim, shape=shape)
    except jp.InfeasibleError as e:
        # The reported bound is a speed we could ask for instead.
        assert math.isfinite(e.reachable_end_speed)
        assert abs(e.reachable_end_speed) <= lim.vmax
        assert e.needed_distance > e.distance >= 0
        return
    except ValueError as e:
        # Only the sine shape's usable speed is below vmax (design §3); speeds
        # like 1e-303 over no distance overflow the ramp time: a typed refusal.
        assume("exceeds the usable velocity limit" not in str(e))
        assume("overflow" not in str(e))
        raise
    n = seg.sample_count(1.0)
    assume(n < 2_000_000)
    dt = max(seg.duration / 2000, 1e-300) if seg.duration > 0 else 1.0
    check_samples(seg, lim, p1, p2, v1, v2, dt)


@pytest.mark.parametrize("distance", [5e-324, 1e-300])
def test_tiny_distance_is_a_proper_segment(distance):
    # (Once a core bug: the peak solve returned one control point, at p2.)
    seg = jp.plan_segment(0.0, distance, limits=jp.Limits(1, 1, 1), shape="sine")
    cp = seg.control_points
    assert cp.shape[0] >= 2
    assert cp[0, 1] == 0.0 and cp[-1, 1] == distance


@pytest.mark.parametrize("shape", ["sine", "smooth", "constant-jerk"])
def test_prescribed_duration(lim51, shape):
    # 300 mm from a moving, accelerating start, stretched to 2 s (the
    # minimum is about 0.9 s): it ends exactly then, at the target, within
    # the limits, from the exact start state (design §9).
    seg = jp.plan_segment(0.0, 300.0, v1=100.0, a1=1000.0, limits=lim51, shape=shape, duration=2.0)
    assert seg.duration == 2.0 and seg.requested_duration == 2.0
    assert not seg.duration_moved
    assert seg.at(0.0)[:3] == (0.0, 100.0, 1000.0)
    assert seg.at(2.0)[:3] == (300.0, 0.0, 0.0)
    s = seg.sample(0.001)
    assert np.max(np.abs(s.v)) <= lim51.vmax * SLACK
    assert np.max(np.abs(s.a)) <= lim51.amax * SLACK
    assert np.max(np.abs(s.j)) <= lim51.jmax * SLACK
    # Pickling keeps the prescribed duration.
    import pickle

    again = pickle.loads(pickle.dumps(seg))
    assert again.duration == 2.0 and again.requested_duration == 2.0
    # Time-optimal: no prescribed duration.
    assert jp.plan_segment(0.0, 300.0, limits=lim51, shape=shape).requested_duration is None


def test_prescribed_duration_below_minimum(lim51):
    with pytest.raises(ValueError, match=r"duration = 0\.1 is below") as e:
        jp.plan_segment(0.0, 300.0, limits=lim51, duration=0.1)
    assert e.value.field == "duration"
    with pytest.raises(ValueError, match="duration must be finite"):
        jp.plan_segment(0.0, 300.0, limits=lim51, duration=math.nan)
