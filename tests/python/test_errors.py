"""Every bad input raises ValueError (or InfeasibleError) naming the argument
and the value; no Rust panic (PanicException) ever reaches Python."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import jerkplan as jp

NAN, INF = math.nan, math.inf


@pytest.mark.parametrize("name", ["p1", "p2", "v1", "v2"])
@pytest.mark.parametrize("value", [NAN, INF, -INF])
def test_non_finite_inputs(lim51, name, value):
    args = {"p1": 0.0, "p2": 10.0, "v1": 0.0, "v2": 0.0}
    args[name] = value
    with pytest.raises(ValueError) as info:
        jp.plan_segment(limits=lim51, **args)
    assert name in str(info.value)
    assert repr(value) in str(info.value)
    assert info.value.field == name
    assert not isinstance(info.value, jp.InfeasibleError)


@pytest.mark.parametrize("name", ["vmax", "amax", "jmax"])
@pytest.mark.parametrize("value", [0.0, -1.0, -0.0, NAN, INF, -INF])
def test_bad_limits(name, value):
    args = {"vmax": 1.0, "amax": 2.0, "jmax": 3.0}
    args[name] = value
    with pytest.raises(ValueError, match=name) as info:
        jp.Limits(**args)
    assert repr(value) in str(info.value)


@pytest.mark.parametrize("shape", ["", "Sine", "cubic", "constant jerk", "sine "])
def test_unknown_shape(lim51, shape):
    with pytest.raises(ValueError, match="shape must be one of") as info:
        jp.plan_segment(0, 1, limits=lim51, shape=shape)
    assert repr(shape) in str(info.value)


def test_constant_jerk_alias(lim51):
    assert jp.plan_segment(0, 1, limits=lim51, shape="constant_jerk").shape == "constant-jerk"


@pytest.mark.parametrize("period", [0.0, -0.001, -0.0, NAN, INF, -INF])
def test_bad_period(lim51, period):
    seg = jp.plan_segment(0, 1, limits=lim51)
    for call in (seg.sample, seg.sample_count):
        with pytest.raises(ValueError, match="period must be") as info:
            call(period)
        assert repr(period) in str(info.value) and info.value.field == "period"


def test_too_many_samples_says_the_count_and_the_cap(lim51):
    seg = jp.plan_segment(0, 300, limits=lim51)
    count, cap = seg.sample_count(1e-12), jp.MAX_SAMPLE_VALUES // 5
    with pytest.raises(ValueError) as info:
        seg.sample(1e-12)
    assert str(info.value) == (
        f"period = 1e-12 gives {count} samples, more than the {cap} one call may return: "
        "use a larger period"
    )
    assert info.value.field == "period"


def test_a_tenth_of_the_duration_gives_eleven_samples(lim51):
    # The core's rule: k*period below T - eps*period, then T; no sample
    # 2.2e-16 s before the last one.
    for d in (1.0, 3.0, 300.0, 0.123):
        seg = jp.plan_segment(0, d, limits=lim51)
        s = seg.sample(seg.duration / 10)
        assert len(s) == 11 == seg.sample_count(seg.duration / 10)
        assert s.t[-1] == seg.duration
        assert (s.t[1:] - s.t[:-1]).min() > 0.99 * seg.duration / 10


@pytest.mark.parametrize("t", [NAN, INF, -INF])
def test_bad_time(lim51, t):
    seg = jp.plan_segment(0, 1, limits=lim51)
    with pytest.raises(ValueError, match="t must be finite"):
        seg.at(t)


def test_speed_above_limit(lim51):
    # A target speed beyond vmax is the one speed still refused (a start
    # beyond it is braked into the limit, design §8).
    with pytest.raises(ValueError, match=r"v2 = 500\.0 exceeds") as info:
        jp.plan_segment(0, 100, v2=500.0, limits=lim51)
    assert info.value.field == "v2"


def test_formerly_refused_requests_plan(lim51):
    # Start above vmax, a target velocity of the other sign, a speed change
    # the direct ramp cannot make in 1 mm, a start acceleration: all plan and
    # end exactly on the target (design §8).
    for kwargs in (
        dict(p1=0.0, p2=100.0, v1=500.0),
        dict(p1=0.0, p2=100.0, v2=-1.0),
        dict(p1=0.0, p2=1.0, v2=400.0, shape="smooth"),
        dict(p1=0.0, p2=10.0, v1=-400.0, a1=-1000.0),
    ):
        seg = jp.plan_segment(limits=lim51, **kwargs)
        p, v, a, _ = seg.at(seg.duration)
        assert (p, v, a) == (kwargs["p2"], kwargs.get("v2", 0.0), 0.0)
        assert seg.at(0.0)[2] == kwargs.get("a1", 0.0)


def test_smooth_start_jerk(lim51):
    seg = jp.plan_segment(0.0, 50.0, v1=100.0, limits=lim51, shape="smooth", a1=1000.0, j1=5e4)
    assert seg.at(0.0) == (0.0, 100.0, 1000.0, 5e4)
    assert seg.pieces[0].kind == "start-jerk-release"


def test_missing_limits():
    with pytest.raises(TypeError, match="limits"):
        jp.plan_segment(0, 1)


def test_wrong_types(lim51):
    with pytest.raises(TypeError):
        jp.plan_segment("0", 1, limits=lim51)
    with pytest.raises(TypeError):
        jp.plan_segment(0, 1, limits=(1, 2, 3))


def test_out_of_range(lim51):
    with pytest.raises(ValueError):
        jp.plan_segment(-1.7e308, 1.7e308, limits=lim51)


extreme = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 5e-324, 1e-300, 1e300, 1.7976931348623157e308]),
)


@settings(max_examples=1500, deadline=None)
@given(
    p1=extreme,
    p2=extreme,
    v1=extreme,
    v2=extreme,
    vmax=extreme,
    amax=extreme,
    jmax=extreme,
    shape=st.sampled_from([*jp.SHAPES, "bogus"]),
    dt=extreme,
)
def test_no_input_panics_or_crashes(p1, p2, v1, v2, vmax, amax, jmax, shape, dt):
    """Anything at all: a result or a ValueError, never a PanicException
    (which is a BaseException, so it would escape the except below)."""
    try:
        lim = jp.Limits(vmax, amax, jmax)
        seg = jp.plan_segment(p1, p2, v1, v2, limits=lim, shape=shape)
        seg.at(0.5)
        seg.control_points  # noqa: B018
        if seg.sample_count(dt) <= 10_000:
            s = seg.sample(dt)
            assert all(math.isfinite(x) for x in s.p)
    except ValueError:
        pass
