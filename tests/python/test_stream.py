"""jp.Stream: the core's streaming planner through Python.

Pushed all at once it is the planned path, bit for bit; pushed one by one
at random moments every set-point stays within the limits, p, v, a stay
continuous from tick to tick, and the motion ends at rest exactly at the
last way point; late pushes, a full window, stop() and every bad input
behave as documented. With orientations the same holds for q, w, dw, ddw
(design §5, §7).
"""

from __future__ import annotations

import copy
import math
import pickle

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import jerkplan as jp

SLACK = 1.0 + 1e-9  # design §7: limits hold to 1e-9 relative
PATH_52 = [[10.0, 10.0], [2.0, 80.0], [100.0, 100.0], [150.0, 50.0], [100.0, 10.0]]
LIM_52 = jp.Limits(vmax=259.0, amax=890.0, jmax=8900.0)
OUTCOMES = {
    "blended",
    "from-rest",
    "stops-at-previous-decelerating",
    "stops-at-previous-cannot-reach-blend",
    "stops-at-previous",
}


def stream_52(**kw) -> jp.Stream:
    args = {"start": PATH_52[0], "tightness": 10.0, "capacity": 8, **kw}
    return jp.Stream(LIM_52, 0.001, **args)


def run_to_rest(s: jp.Stream, limit: int = 10_000_000) -> jp.Samples:
    out = s.take(limit, until_done=True)
    assert out.status[-1] == "done"
    return out


def concat(parts: list[jp.Samples]) -> dict[str, np.ndarray]:
    return {k: np.concatenate([getattr(x, k) for x in parts]) for k in "tpvaj"}


def check_motion(x: dict[str, np.ndarray], limits, dt: float) -> None:
    """Limits (norm or per axis), and p, v, a continuous tick to tick."""
    v, a, j, p = x["v"], x["a"], x["j"], x["p"]
    assert np.isfinite(np.stack([p, v, a, j])).all()
    if isinstance(limits, jp.Limits):
        vmax, jmax = (np.full(p.shape[1], x) for x in (limits.vmax, limits.jmax))
        for arr, m in ((v, limits.vmax), (a, limits.amax), (j, limits.jmax)):
            assert np.linalg.norm(arr, axis=1).max() <= m * SLACK
    else:
        vmax, jmax = limits.vmax, limits.jmax
        for arr, m in ((v, vmax), (a, limits.amax), (j, jmax)):
            assert (np.abs(arr) <= m * SLACK).all()
    # Trapezoid rule with |a'| <= jmax and |v''| <= jmax, per component
    # (a component of a norm-bounded vector is bounded by the norm).
    dv = np.diff(v, axis=0) - dt * (a[1:] + a[:-1]) / 2
    assert (np.abs(dv) <= jmax * dt**2 / 4 * SLACK + 1e-12 * vmax).all()
    dp = np.diff(p, axis=0) - dt * (v[1:] + v[:-1]) / 2
    scale = np.abs(p).max()
    assert (np.abs(dp) <= jmax * dt**3 / 12 * SLACK + 1e-13 * scale + 1e-12 * vmax * dt).all()


# -- strategies --------------------------------------------------------------

# Integers (exact zeros, collinear and reversing points likely) and reals
# to 1e-6 (no neighbours 1e-300 apart: plan_path refuses those too, with
# the same typed OutOfRange error).
coordinate = st.one_of(
    st.integers(-20, 20).map(float), st.floats(-20.0, 20.0).map(lambda x: round(x, 6))
)


@st.composite
def waypoints(draw, min_points: int = 2, max_points: int = 6) -> np.ndarray:
    d = draw(st.integers(1, 4))
    n = draw(st.integers(min_points, max_points))
    pts = [draw(st.lists(coordinate, min_size=d, max_size=d))]
    while len(pts) < n:
        q = draw(st.lists(coordinate, min_size=d, max_size=d))
        if q == pts[-1]:
            # Neighbours must differ: move one coordinate (exact zeros and
            # repeats stay likely elsewhere).
            q[0] += 1.0
        pts.append(q)
    return np.array(pts, dtype=float)


@st.composite
def limits_for(draw, d: int):
    pos = st.floats(0.5, 20.0)
    if draw(st.booleans()):
        return jp.Limits(draw(pos), draw(pos) * 2, draw(pos) * 20)
    return jp.AxisLimits(
        vmax=[draw(pos) for _ in range(d)],
        amax=[draw(pos) * 2 for _ in range(d)],
        jmax=[draw(pos) * 20 for _ in range(d)],
    )


# No request, a stop, or a speed (not so slow that a path takes hours).
speed = st.one_of(st.none(), st.just(0.0), st.floats(0.05, 30.0), st.just(math.inf))
shapes = st.sampled_from(["sine", "smooth", "constant-jerk"])
tightness = st.one_of(st.just(0.0), st.floats(0.0, 5.0))
periods = st.sampled_from([0.01, 0.005, 0.02])
FAST = settings(
    max_examples=200,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.large_base_example],
)


# -- pushed all at once: the planned path --------------------------------------


@FAST
@given(data=st.data(), pts=waypoints(), shape=shapes, eps=tightness, dt=periods)
def test_all_pushed_first_is_plan_path(data, pts, shape, eps, dt):
    lim = data.draw(limits_for(pts.shape[1]))
    speeds = data.draw(st.lists(speed, min_size=len(pts), max_size=len(pts)))
    speeds[0] = speeds[-1] = None
    path = jp.plan_path(pts, lim, tightness=eps, speeds=speeds, shape=shape)
    s = jp.Stream(lim, dt, start=pts[0], shape=shape, capacity=len(pts), tightness=eps)
    outcomes = [s.push(q, speed=v) for q, v in zip(pts[1:], speeds[1:])]
    assert outcomes[0] == "from-rest"
    assert set(outcomes) <= OUTCOMES
    assert s.queued == len(pts) - 1
    assert s.time_to_end == path.duration
    ref = path.sample(dt)
    out = s.take(len(ref))
    # Same t = k·dt except the last (the path's final instant, the stream's
    # next tick at or past it); every state bit for bit.
    np.testing.assert_array_equal(out.t[:-1], ref.t[:-1])
    for k in "pvaj":
        np.testing.assert_array_equal(getattr(out, k), getattr(ref, k), err_msg=k)
    assert out.status[-1] == "done" and set(out.status[:-1]) == {"moving"}
    assert s.status == "done" and s.time_to_end == 0.0 and s.queued == 0
    # At rest it repeats the last way point.
    sp = s.next()
    assert sp.p.tolist() == pts[-1].tolist() and sp.piece is None
    assert not sp.v.any() and not sp.a.any() and not sp.j.any()


def test_52_all_pushed_first():
    path = jp.plan_path(PATH_52, LIM_52, tightness=10.0)
    s = stream_52()
    assert [s.push(q) for q in PATH_52[1:]] == ["from-rest"] + ["blended"] * 3
    ref = path.sample(0.001)
    out = s.take(len(ref))
    np.testing.assert_array_equal(out.p, ref.p)
    np.testing.assert_array_equal(out.v, ref.v)
    assert out.p[-1].tolist() == [100.0, 10.0]


# -- pushed one by one, at random moments ------------------------------------


@FAST
@given(
    data=st.data(),
    pts=waypoints(min_points=2, max_points=7),
    shape=shapes,
    eps=tightness,
    dt=periods,
    capacity=st.integers(2, 5),
)
def test_random_pushes_stay_within_limits(data, pts, shape, eps, dt, capacity):
    lim = data.draw(limits_for(pts.shape[1]))
    s = jp.Stream(lim, dt, start=pts[0], shape=shape, capacity=capacity, tightness=eps)
    parts = []
    for q in pts[1:]:
        wait = data.draw(st.one_of(st.just(0), st.integers(0, 400)))
        parts.append(s.take(wait))
        per_point_eps = data.draw(st.one_of(st.none(), tightness))
        for _ in range(100_000):
            try:
                outcome = s.push(q, tightness=per_point_eps)
                break
            except jp.WindowFullError as e:
                assert e.capacity == capacity
                assert s.queued == capacity - 1
                parts.append(s.take(10))
        else:
            pytest.fail("the window never freed")
        assert outcome in OUTCOMES
    parts.append(run_to_rest(s))
    x = concat(parts)
    np.testing.assert_array_equal(x["t"], np.arange(len(x["t"])) * dt)
    check_motion(x, lim, dt)
    # Ends at rest, exactly at the last way point.
    assert x["p"][-1].tolist() == pts[-1].tolist()
    assert not x["v"][-1].any() and not x["a"][-1].any()
    assert s.status == "done" and s.queued == 0 and s.current_piece is None


def test_pushes_while_moving_blend():
    s = stream_52()
    assert s.push(PATH_52[1]) == "from-rest"
    parts = []
    for q in PATH_52[2:]:
        parts.append(s.take(200))
        assert s.status == "moving"
        assert s.push(q) == "blended" or q == PATH_52[2]
    parts.append(run_to_rest(s))
    x = concat(parts)
    check_motion(x, LIM_52, 0.001)
    assert x["p"][-1].tolist() == [100.0, 10.0]


# -- late pushes ---------------------------------------------------------------


def test_late_pushes_stop_at_previous():
    # 0.2 s into the first line the arm is too fast to slow to the sharp
    # corner's blend speed before the blend: it stops at (2, 80). Within
    # 50 ms of a stop it is in its last deceleration.
    s = stream_52()
    assert s.push(PATH_52[1]) == "from-rest"
    parts = [s.take(200)]
    assert s.push(PATH_52[2]) == "stops-at-previous-cannot-reach-blend"
    while s.time_to_end > 0.05:
        parts.append(s.take(1))
    assert s.time_to_end > 0.0 and s.status == "moving"
    assert s.push(PATH_52[3]) == "stops-at-previous-decelerating"
    parts.append(run_to_rest(s))
    x = concat(parts)
    check_motion(x, LIM_52, 0.001)
    assert x["p"][-1].tolist() == [150.0, 50.0]
    # It did stop at each corner (between two ticks: the set-point nearest
    # the corner is within a tick's creep of it, nearly at rest).
    speed = np.linalg.norm(x["v"], axis=1)
    for corner in PATH_52[1:3]:
        gap = np.linalg.norm(x["p"] - corner, axis=1)
        k = gap.argmin()
        assert gap[k] < 1e-4 and speed[k] < 1.0


def test_push_at_rest_starts_from_rest():
    s = stream_52()
    s.push(PATH_52[1])
    run_to_rest(s)
    assert s.push(PATH_52[2]) == "from-rest"
    assert run_to_rest(s).p[-1].tolist() == PATH_52[2]


# -- the window ----------------------------------------------------------------


def test_full_window_raises_and_changes_nothing():
    s = stream_52(capacity=3)
    s.push(PATH_52[1])
    s.push(PATH_52[2])
    before = (s.time_to_end, s.queued)
    with pytest.raises(jp.WindowFullError, match=r"capacity = 3") as e:
        s.push(PATH_52[3])
    assert isinstance(e.value, RuntimeError) and not isinstance(e.value, ValueError)
    assert e.value.capacity == 3
    assert (s.time_to_end, s.queued) == before
    # Once the arm has passed a way point, the same push goes through.
    while s.queued == 2:
        s.take(10)
    assert s.push(PATH_52[3]) in OUTCOMES
    assert run_to_rest(s).p[-1].tolist() == PATH_52[3]


# -- stop ----------------------------------------------------------------------


@pytest.mark.parametrize("shape", ["sine", "smooth", "constant-jerk"])
@pytest.mark.parametrize("t_stop", [0.05, 0.2, 0.35, 0.6, 1.0])
def test_stop_on_a_line_brakes_from_the_next_tick(shape, t_stop):
    """Issue 8: 0 -> 300 mm at the thesis limits; stop() during the ramp or
    the cruise brakes from the next tick, not from the ramp's or cruise's end."""
    lim = jp.Limits(vmax=259.0, amax=890.0, jmax=8900.0)
    s = jp.Stream(lim, 0.001, start=[0.0], shape=shape)
    s.push([300.0])
    before = s.take(round(t_stop / 0.001))
    v0, a0 = before.v[-1, 0], before.a[-1, 0]
    s.stop()
    stop = run_to_rest(s)
    x = concat([before, stop])
    check_motion(x, lim, 0.001)
    assert not stop.v[-1].any() and not stop.a[-1].any()
    # A generous bound on any shape's quickest stop from that state (a ramp
    # of |a| to zero, a pulse to -amax and back, the speed at amax: c <= pi/2).
    bound = math.pi / 2 * 3 * lim.amax / lim.jmax + v0 / lim.amax + 0.002
    assert stop.t[-1] - before.t[-1] <= bound
    assert stop.p[-1, 0] < 300.0
    if a0 <= 0.0:
        # On the cruise: the speed falls within a few ticks (the sine
        # quintic's start overshoot, 8.1e-6·A·T, allowed).
        rise = 1e-5 * math.pi / 2 * lim.amax**2 / lim.jmax if shape == "sine" else 1e-12 * v0
        assert (np.diff(stop.v[:12, 0]) <= rise).all() and stop.v[11, 0] < v0 - rise


def test_stop_comes_to_rest_and_a_later_push_continues():
    s = stream_52()
    for q in PATH_52[1:]:
        s.push(q)
    parts = [s.take(300)]
    assert s.queued == 4
    discarded = s.stop()
    assert isinstance(discarded, int) and 0 <= discarded <= 4
    assert s.status == "stopping"
    assert s.stop() == 0  # already stopping
    with pytest.raises(jp.StoppingError, match="stopping") as e:
        s.push([0.0, 0.0])
    assert isinstance(e.value, RuntimeError)
    stop = run_to_rest(s)
    parts.append(stop)
    assert s.status == "done" and s.time_to_end == 0.0
    assert s.stop() == 0  # at rest
    rest = stop.p[-1].tolist()
    assert not stop.v[-1].any() and not stop.a[-1].any()
    # It stopped early: the motion pushed would have taken much longer.
    assert stop.t[-1] < jp.plan_path(PATH_52, LIM_52, tightness=10.0).duration
    assert rest != PATH_52[-1]
    assert s.push(PATH_52[-1]) == "from-rest"
    parts.append(run_to_rest(s))
    x = concat(parts)
    check_motion(x, LIM_52, 0.001)
    assert x["p"][-1].tolist() == PATH_52[-1]


# -- set-points and properties -----------------------------------------------


def test_next_and_properties():
    s = stream_52(shape="smooth")
    assert (s.dim, s.capacity, s.period, s.shape, s.tightness) == (2, 8, 0.001, "smooth", 10.0)
    assert s.limits == LIM_52
    assert (s.status, s.time, s.time_to_end, s.queued, s.current_piece) == ("done", 0, 0, 0, None)
    sp = s.next()  # at rest at the start
    assert (sp.t, sp.status, sp.p.tolist(), sp.piece) == (0.0, "done", PATH_52[0], None)
    assert s.time == 0.001
    s.push(PATH_52[1])
    s.push(PATH_52[2])
    assert s.status == "moving" and s.queued == 2 and s.time_to_end > 0
    sp = s.next()
    assert sp.t == 0.001 and sp.status == "moving" and sp.p.shape == (2,)
    assert sp.piece.kind == "line" and sp.piece.waypoint == 0
    assert s.current_piece.kind == "line"
    assert "SetPoint(t=0.001, status='moving'" in repr(sp)
    assert repr(s).startswith("Stream(dim=2, capacity=8, period=0.001, shape='smooth'")
    out = s.take(0)
    assert len(out) == 0 and out.p.shape == (0, 2) and out.status.shape == (0,)
    out = s.take(3)
    assert out.t.tolist() == [k * 0.001 for k in (2, 3, 4)] and out.dim == 2 and out.period == 0.001
    assert repr(out) == "Samples(n=3, dim=2, period=0.001)"
    kinds = {p.kind for p in [s.next().piece for _ in range(3000)] if p is not None}
    assert kinds == {"line", "blend"}


def test_per_axis_stream_and_numpy_input():
    lim = jp.AxisLimits(vmax=[1.0, 2.0, 0.5], amax=[5.0, 5.0, 5.0], jmax=[50.0, 80.0, 20.0])
    s = jp.Stream(lim, 0.002, start=np.zeros(3), tightness=0.1)
    assert s.limits == lim
    assert s.push(np.array([1.0, 0.5, 0.2])) == "from-rest"
    assert s.push((1, 1, 1), speed=0.3, tightness=0.05) == "blended"
    x = concat([run_to_rest(s)])
    check_motion(x, lim, 0.002)
    assert x["p"][-1].tolist() == [1.0, 1.0, 1.0]


def test_speed_request_lowers_the_speed():
    lim = jp.Limits(1.0, 5.0, 50.0)
    fast, slow = (jp.Stream(lim, 0.01, start=[0.0, 0.0], tightness=0.2) for _ in range(2))
    fast.push([2.0, 0.0])
    fast.push([2.0, 2.0])
    slow.push([2.0, 0.0], speed=0.1)
    slow.push([2.0, 2.0])
    assert slow.time_to_end > fast.time_to_end


# -- bad input -----------------------------------------------------------------


@pytest.mark.parametrize(
    ("kwargs", "field", "message"),
    [
        ({"period": 0.0}, "period", "period must be positive, got 0.0"),
        ({"period": -1.0}, "period", "period must be positive, got -1.0"),
        ({"period": math.nan}, "period", "period must be finite, got nan"),
        ({"period": math.inf}, "period", "period must be finite, got inf"),
        ({"tightness": -1.0}, "tightness", "tightness must not be negative, got -1.0"),
        ({"tightness": math.nan}, "tightness", "tightness must be finite, got nan"),
        ({"tightness": math.inf}, "tightness", "tightness must be finite, got inf"),
        ({"capacity": 1}, "capacity", "capacity must be 2 to 100000, got 1"),
        ({"capacity": -5}, "capacity", "capacity must be 2 to 100000, got -5"),
        ({"capacity": 10**6}, "capacity", "capacity must be 2 to 100000, got 1000000"),
        ({"start": []}, "start", "start must have 1 to 16 coordinates, got 0"),
        ({"start": [0.0] * 17}, "start", "start must have 1 to 16 coordinates, got 17"),
        ({"start": [0.0, math.nan]}, "start", "start[1] must be finite, got nan"),
        ({"start": [math.inf, 0.0]}, "start", "start[0] must be finite, got inf"),
        ({"start": "ab"}, "start", "start must be a sequence of numbers, got str"),
        ({"start": 3.0}, "start", "start must be a sequence of numbers, got float"),
        ({"start": [0.0, "x"]}, "start", "start[1] must be a number, got 'x'"),
        ({"shape": "square"}, "shape", "shape must be one of 'sine', 'smooth'"),
        (
            {"limits": jp.AxisLimits([1.0], [1.0], [1.0])},
            "limits",
            "limits has 1 axes, but the way points have 2 coordinates",
        ),
    ],
)
def test_bad_constructor_arguments(kwargs, field, message):
    args = {"limits": LIM_52, "period": 0.001, "start": [0.0, 0.0], **kwargs}
    with pytest.raises(ValueError) as e:
        jp.Stream(args.pop("limits"), args.pop("period"), **args)
    assert message in str(e.value)
    assert e.value.field == field


def test_bad_constructor_types():
    with pytest.raises(TypeError, match="limits must be a Limits or an AxisLimits, got tuple"):
        jp.Stream((1.0, 1.0, 1.0), 0.001, start=[0.0])
    with pytest.raises(TypeError):
        jp.Stream(LIM_52, 0.001)  # start is required
    with pytest.raises(TypeError):
        jp.Stream(LIM_52, 0.001, [0.0])  # start is keyword-only
    per_axis_17 = jp.AxisLimits([1.0] * 17, [1.0] * 17, [1.0] * 17)
    with pytest.raises(ValueError, match="start must have 1 to 16 coordinates, got 17"):
        jp.Stream(per_axis_17, 0.001, start=[0.0] * 17)


@pytest.mark.parametrize(
    ("args", "kwargs", "field", "message"),
    [
        (([1.0],), {}, "point", "point has 1 coordinates, the stream has 2"),
        (([1.0, 2.0, 3.0],), {}, "point", "point has 3 coordinates, the stream has 2"),
        (([1.0, math.nan],), {}, "point", "point[1] must be finite, got nan"),
        (([-math.inf, 1.0],), {}, "point", "point[0] must be finite, got -inf"),
        (("ab",), {}, "point", "point must be a sequence of numbers, got str"),
        (([[1.0, 2.0]],), {}, "point", "point[0] must be a number, got [1.0, 2.0]"),
        (([10.0, 10.0],), {}, "point", "point repeats the previous way point"),
        (([1.0, 2.0],), {"speed": -1.0}, "speed", "speed must not be negative, got -1.0"),
        (([1.0, 2.0],), {"speed": math.nan}, "speed", "got nan"),
        (([1.0, 2.0],), {"tightness": -0.5}, "tightness", "tightness must not be negative"),
        (([1.0, 2.0],), {"tightness": math.nan}, "tightness", "got nan"),
        (([1.0, 2.0],), {"tightness": math.inf}, "tightness", "got inf"),
    ],
)
def test_bad_push_arguments(args, kwargs, field, message):
    s = stream_52()
    with pytest.raises(ValueError) as e:
        s.push(*args, **kwargs)
    assert message in str(e.value)
    assert e.value.field == field
    # Nothing changed: still at rest, and a good push works.
    assert s.status == "done" and s.queued == 0
    assert s.push([1.0, 2.0]) == "from-rest"


def test_repeated_point_while_moving_is_refused():
    s = stream_52()
    s.push(PATH_52[1])
    s.take(100)
    with pytest.raises(ValueError, match=r"point repeats the previous way point"):
        s.push(PATH_52[1])
    assert s.push(PATH_52[2]) in OUTCOMES


def test_bad_take_arguments():
    s = stream_52()
    for n in (-1, 10**12):
        with pytest.raises(ValueError, match="n must be 0 to") as e:
            s.take(n)
        assert e.value.field == "n"
    with pytest.raises(TypeError):
        s.take(1.5)
    assert s.time == 0.0  # nothing emitted


# -- regressions (core bugs, fixed) --------------------------------------------


def test_restart_at_a_per_axis_line_limit():
    # A push re-plans from a cruise at the old line's per-axis limit; the new
    # line (from the restart point, same direction up to rounding) once came
    # out with a limit one ulp lower, and plan_path_continuing refused
    # v1 = 1.4142135623730951 > 1.414213562373095.
    lim = jp.AxisLimits(vmax=[1.0, 1.0, 1.0], amax=[2.0, 2.0, 1.0], jmax=[20.0, 20.0, 10.0])
    s = jp.Stream(lim, 0.01, start=[0.0, 1.0, 0.0], shape="smooth", capacity=3)
    assert s.push([0.0, -1.0, 2.0]) == "from-rest"
    parts = [s.take(1)]
    assert s.push([0.0, 0.0, 0.0]) in OUTCOMES
    parts.append(run_to_rest(s))
    x = concat(parts)
    check_motion(x, lim, 0.01)
    assert x["p"][-1].tolist() == [0.0, 0.0, 0.0]


def test_push_after_a_collinear_pass_through():
    # -1 -> 0 -> 1 passes 0 without a blend; a push one tick later once
    # re-planned from the pass-through point and was refused with
    # RepeatedWaypoint { index: 1 }, although it differs from the last.
    lim = jp.AxisLimits(vmax=[2.0], amax=[2.0], jmax=[20.0])
    s = jp.Stream(lim, 0.01, start=[-1.0], shape="smooth", capacity=4)
    assert s.push([0.0]) == "from-rest"
    assert s.push([1.0]) == "blended"
    parts = [s.take(1)]
    assert s.push([0.0]) in OUTCOMES
    parts.append(run_to_rest(s))
    x = concat(parts)
    check_motion(x, lim, 0.01)
    assert x["p"][-1].tolist() == [0.0]
    assert x["p"][:, 0].max() > 0.99  # it went to 1 first (at rest there between ticks)


# -- orientations --------------------------------------------------------------

H = math.sqrt(0.5)
PATH_Q = [[0.0, 0.0, 0.0], [0.3, 0.0, 0.0], [0.3, 0.3, 0.0], [0.0, 0.3, 0.1]]
Q = [[1.0, 0.0, 0.0, 0.0], [H, 0.0, 0.0, H], [0.0, 0.0, 0.0, 1.0], [H, H, 0.0, 0.0]]
LIM_Q = jp.Limits(1.0, 5.0, 50.0)
ALIM_Q = jp.Limits(2.0, 10.0, 100.0)
ANGULAR = ("q", "w", "dw", "ddw")


def oriented(**kw) -> jp.Stream:
    args = {
        "period": 0.001,
        "start": PATH_Q[0],
        "start_orientation": Q[0],
        "angular_limits": ALIM_Q,
        "tightness": 0.05,
        "capacity": 8,
        **kw,
    }
    return jp.Stream(LIM_Q, **args)


def oriented_to_rest(s: jp.Stream) -> jp.Samples:
    # (26 numbers a set-point: take() allows fewer than run_to_rest's default.)
    return run_to_rest(s, 1_000_000)


def concat_oriented(parts: list[jp.Samples]) -> dict[str, np.ndarray]:
    return {k: np.concatenate([getattr(x, k) for x in parts]) for k in ("t", *"pvaj", *ANGULAR)}


def same_orientation(a, b) -> bool:
    a, b = np.asarray(a, float), np.asarray(b, float)
    return abs(abs(a @ b) / np.linalg.norm(a) / np.linalg.norm(b) - 1.0) < 1e-9


def check_orientation(x: dict[str, np.ndarray], alim: jp.Limits, dt: float) -> None:
    """Angular limits, unit quaternions, and q moving at most |w|max·dt/2."""
    q, w, dw, ddw = (x[k] for k in ANGULAR)
    assert q.shape[1] == 4 and w.shape[1] == dw.shape[1] == ddw.shape[1] == 3
    assert np.isfinite(np.hstack([q, w, dw, ddw])).all()
    for arr, m in ((w, alim.vmax), (dw, alim.amax), (ddw, alim.jmax)):
        assert np.linalg.norm(arr, axis=1).max() <= m * SLACK
    assert (np.abs(np.linalg.norm(q, axis=1) - 1.0) <= 1e-12).all()
    # |dq/dt| = |w|/2 for a unit quaternion (and the core keeps q's sign).
    dq = np.linalg.norm(np.diff(q, axis=0), axis=1)
    assert (dq <= 0.5 * alim.vmax * dt * SLACK + 1e-12).all()


def test_oriented_all_pushed_first_is_plan_path():
    for shape in jp.SHAPES:
        path = jp.plan_path(
            PATH_Q, LIM_Q, tightness=0.05, shape=shape, orientations=Q, angular_limits=ALIM_Q
        )
        s = oriented(shape=shape)
        # The rotations outlast their lines: the path stops at every way
        # point (no blend piece), and the pushes say so (issue 8).
        assert [p.kind for p in path.pieces] == ["line"] * 3
        assert [s.push(x, orientation=q) for x, q in zip(PATH_Q[1:], Q[1:])] == (
            ["from-rest"] + ["stops-at-previous"] * 2
        )
        assert s.time_to_end == path.duration
        ref = path.sample(0.001)
        out = s.take(len(ref))
        np.testing.assert_array_equal(out.t[:-1], ref.t[:-1])
        for k in (*"pvaj", *ANGULAR):
            np.testing.assert_array_equal(getattr(out, k), getattr(ref, k), err_msg=k)
        assert out.status[-1] == "done"
        assert same_orientation(out.q[-1], Q[-1]) and not out.w[-1].any()
        # One set-point, as next() gives it: the same numbers.
        sp = s.next()
        assert sp.q.tolist() == out.q[-1].tolist() and not sp.w.any()
        assert not sp.dw.any() and not sp.ddw.any()


# Quaternions with exact zeros, repeats (no turn), half turns and random ones;
# not near zero (the core refuses only exactly zero).
quaternion = st.one_of(
    st.sampled_from([[1.0, 0, 0, 0], [0, 1.0, 0, 0], [0, 0, 0, -1.0], [H, 0, H, 0]]),
    st.lists(st.integers(-1, 1).map(float), min_size=4, max_size=4).filter(any),
    st.lists(st.floats(-1.0, 1.0), min_size=4, max_size=4).filter(
        lambda q: np.linalg.norm(q) > 0.1
    ),
)


@FAST
@given(data=st.data(), pts=waypoints(), shape=shapes, eps=tightness, dt=periods)
def test_oriented_all_pushed_first_is_plan_path_random(data, pts, shape, eps, dt):
    lim = data.draw(limits_for(pts.shape[1]))
    pos = st.floats(0.5, 20.0)
    alim = jp.Limits(data.draw(pos), data.draw(pos) * 2, data.draw(pos) * 20)
    qs = data.draw(st.lists(quaternion, min_size=len(pts), max_size=len(pts)))
    speeds = data.draw(st.lists(speed, min_size=len(pts), max_size=len(pts)))
    speeds[0] = speeds[-1] = None
    path = jp.plan_path(
        pts, lim, tightness=eps, speeds=speeds, shape=shape, orientations=qs, angular_limits=alim
    )
    s = jp.Stream(
        lim,
        dt,
        start=pts[0],
        shape=shape,
        capacity=len(pts),
        tightness=eps,
        start_orientation=qs[0],
        angular_limits=alim,
    )
    outcomes = [s.push(x, speed=v, orientation=q) for x, v, q in zip(pts[1:], speeds[1:], qs[1:])]
    assert outcomes[0] == "from-rest" and set(outcomes) <= OUTCOMES
    # The stream ends at the core's Path::motion_end, which for a rotation
    # outlasting the translation (the last line stretched for it) is
    # recomputed from the rotation plan and may differ from the path's
    # duration in the last bits.
    assert math.isclose(s.time_to_end, path.duration, rel_tol=4 * 2**-52)
    ref = path.sample(dt)
    out = s.take(len(ref))
    # Same t = k·dt except the last: there the path's state at the stream's
    # time (its rotation may end a few ulps after path.duration, see above).
    np.testing.assert_array_equal(out.t[:-1], ref.t[:-1])
    last = (*path.at(out.t[-1]), *path.orientation_at(out.t[-1]))
    for k, end in zip((*"pvaj", *ANGULAR), last):
        got = getattr(out, k)
        np.testing.assert_array_equal(got[:-1], getattr(ref, k)[:-1], err_msg=k)
        # The last set-point is the stream's exact rest (v = a = j = 0 at
        # the way point); the path evaluated at that time, when it falls a
        # few ulps before the path's own end, is the profile's last bits
        # (a velocity of -5.8e-18 was seen): equal to 64 ulps of the scale.
        scale = max(1.0, float(np.max(np.abs(end))))
        np.testing.assert_allclose(got[-1], end, rtol=0, atol=64 * 2**-52 * scale, err_msg=k)
    assert out.status[-1] == "done"


@settings(
    max_examples=100,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.large_base_example],
)
@given(
    data=st.data(),
    pts=waypoints(min_points=2, max_points=6),
    shape=shapes,
    eps=tightness,
    dt=periods,
    capacity=st.integers(2, 5),
)
def test_random_oriented_pushes_keep_every_promise(data, pts, shape, eps, dt, capacity):
    lim = data.draw(limits_for(pts.shape[1]))
    pos = st.floats(0.5, 20.0)
    alim = jp.Limits(data.draw(pos), data.draw(pos) * 2, data.draw(pos) * 20)
    qs = data.draw(st.lists(quaternion, min_size=len(pts), max_size=len(pts)))
    s = jp.Stream(
        lim,
        dt,
        start=pts[0],
        shape=shape,
        capacity=capacity,
        tightness=eps,
        start_orientation=qs[0],
        angular_limits=alim,
    )
    stop_after = data.draw(st.one_of(st.none(), st.integers(1, len(pts) - 1)))
    parts = []
    for i, (x, q) in enumerate(zip(pts[1:], qs[1:]), start=1):
        parts.append(s.take(data.draw(st.one_of(st.just(0), st.integers(0, 400)))))
        for _ in range(100_000):
            try:
                outcome = s.push(x, orientation=q, tightness=data.draw(st.none() | tightness))
                break
            except jp.WindowFullError:
                assert s.queued == capacity - 1
                parts.append(s.take(10))
        else:
            pytest.fail("the window never freed")
        assert outcome in OUTCOMES
        if i == stop_after:
            parts.append(s.take(data.draw(st.integers(0, 200))))
            s.stop()
            break
    parts.append(oriented_to_rest(s))
    x = concat_oriented(parts)
    np.testing.assert_array_equal(x["t"], np.arange(len(x["t"])) * dt)
    check_motion(x, lim, dt)
    check_orientation(x, alim, dt)
    # Ends at rest: exactly at the last way point in its orientation, or
    # (stopped) in one of the way points' orientations.
    assert not x["v"][-1].any() and not x["w"][-1].any() and not x["dw"][-1].any()
    if stop_after is None:
        assert x["p"][-1].tolist() == pts[-1].tolist()
        assert same_orientation(x["q"][-1], qs[-1])
    else:
        assert any(same_orientation(x["q"][-1], q) for q in qs[: stop_after + 1])
    sp = s.next()
    assert sp.q.tolist() == x["q"][-1].tolist() and s.status == "done"


def test_oriented_pushes_while_moving_and_properties():
    s = oriented()
    assert s.angular_limits == ALIM_Q and "oriented" in repr(s)
    sp = s.next()  # at rest, in the start orientation
    assert sp.q.tolist() == Q[0] and sp.w.tolist() == [0.0] * 3 and "q=array" in repr(sp)
    assert s.push(PATH_Q[1], orientation=np.array(Q[1])) == "from-rest"
    parts = []
    for x, q in zip(PATH_Q[2:], Q[2:]):
        parts.append(s.take(150))
        assert s.push(x, orientation=tuple(q)) in OUTCOMES
    parts.append(oriented_to_rest(s))
    assert "oriented" in repr(parts[0]) and parts[0].q.shape == (150, 4)
    x = concat_oriented(parts)
    check_motion(x, LIM_Q, 0.001)
    check_orientation(x, ALIM_Q, 0.001)
    assert x["p"][-1].tolist() == PATH_Q[-1] and same_orientation(x["q"][-1], Q[-1])
    # A quaternion is normalised, and -q is the same orientation.
    s.push(PATH_Q[0], orientation=[-2.0, 0.0, 0.0, 0.0])
    end = oriented_to_rest(s)
    assert same_orientation(end.q[-1], Q[0])
    check_orientation(concat_oriented([end]), ALIM_Q, 0.001)


def test_non_oriented_stream_has_no_orientation_arrays():
    s = stream_52()
    assert s.angular_limits is None and "oriented" not in repr(s)
    s.push(PATH_52[1])
    sp, out = s.next(), s.take(3)
    assert (sp.q, sp.w, sp.dw, sp.ddw) == (None, None, None, None)
    assert (out.q, out.w, out.dw, out.ddw) == (None, None, None, None)
    assert "oriented" not in repr(out) and "q=" not in repr(sp)


@pytest.mark.parametrize(
    ("kwargs", "field", "message"),
    [
        (
            {"angular_limits": None},
            "angular_limits",
            "angular_limits (a Limits, in radians) is required with start_orientation",
        ),
        (
            {"start_orientation": None},
            "angular_limits",
            "angular_limits is given without start_orientation",
        ),
        (
            {"start_orientation": [0, 0, 0, 0]},
            "start_orientation",
            "start_orientation must not be the zero quaternion",
        ),
        (
            {"start_orientation": [1, math.nan, 0, 0]},
            "start_orientation",
            "start_orientation must be a quaternion (w, x, y, z) of finite numbers, got a "
            "component nan",
        ),
        (
            {"start_orientation": [1, 0, 0]},
            "start_orientation",
            "start_orientation must be a quaternion of 4 numbers (w, x, y, z), got 3",
        ),
        (
            {"start_orientation": "wxyz"},
            "start_orientation",
            "start_orientation must be a sequence of numbers, got str",
        ),
        ({"period": 0.0}, "period", "period must be positive, got 0.0"),
    ],
)
def test_bad_oriented_constructor_arguments(kwargs, field, message):
    with pytest.raises(ValueError) as e:
        oriented(**kwargs)
    assert message in str(e.value)
    assert e.value.field == field


def test_bad_oriented_constructor_types():
    with pytest.raises(TypeError, match="angular_limits must be a Limits, got tuple"):
        oriented(angular_limits=(1.0, 1.0, 1.0))
    axis = jp.AxisLimits([1.0] * 3, [1.0] * 3, [1.0] * 3)
    with pytest.raises(TypeError, match="angular_limits must be a Limits, got AxisLimits"):
        oriented(angular_limits=axis)


@pytest.mark.parametrize(
    ("kwargs", "field", "message"),
    [
        ({}, "orientation", "this stream carries orientations: push with an orientation"),
        ({"orientation": None}, "orientation", "(a quaternion w, x, y, z)"),
        (
            {"orientation": [0.0, 0.0, 0.0, 0.0]},
            "orientation",
            "orientation must not be the zero quaternion",
        ),
        (
            {"orientation": [1.0, 0.0, math.inf, 0.0]},
            "orientation",
            "orientation must be a quaternion (w, x, y, z) of finite numbers, got a component inf",
        ),
        (
            {"orientation": [1.0] * 5},
            "orientation",
            "orientation must be a quaternion of 4 numbers (w, x, y, z), got 5",
        ),
        ({"orientation": 1.0}, "orientation", "orientation must be a sequence of numbers"),
        ({"orientation": [1, "x", 0, 0]}, "orientation", "orientation[1] must be a number"),
        # The point is still checked first, as without orientations.
        ({"point": [1.0], "orientation": [1, 0, 0, 0]}, "point", "point has 1 coordinates"),
        ({"point": PATH_Q[0], "orientation": Q[1]}, "point", "repeats the previous way point"),
        ({"speed": -1.0, "orientation": Q[1]}, "speed", "speed must not be negative"),
    ],
)
def test_bad_oriented_push_arguments(kwargs, field, message):
    s = oriented()
    args = {"point": PATH_Q[1], **kwargs}
    with pytest.raises(ValueError) as e:
        s.push(**args)
    assert message in str(e.value)
    assert e.value.field == field
    # Nothing changed: still at rest, and a good push works.
    assert s.status == "done" and s.queued == 0
    assert s.push(PATH_Q[1], orientation=Q[1]) == "from-rest"


def test_orientation_on_a_plain_stream_is_refused():
    s = stream_52()
    with pytest.raises(ValueError, match="orientation is given, but the stream has no") as e:
        s.push(PATH_52[1], orientation=[1.0, 0.0, 0.0, 0.0])
    assert e.value.field == "orientation"
    assert s.status == "done" and s.queued == 0
    assert s.push(PATH_52[1], orientation=None) == "from-rest"


def test_oriented_full_window_and_stop():
    s = oriented(capacity=3)
    s.push(PATH_Q[1], orientation=Q[1])
    s.push(PATH_Q[2], orientation=Q[2])
    with pytest.raises(jp.WindowFullError):
        s.push(PATH_Q[3], orientation=Q[3])
    parts = [s.take(300)]
    s.stop()
    with pytest.raises(jp.StoppingError):
        s.push(PATH_Q[3], orientation=Q[3])
    parts.append(oriented_to_rest(s))
    x = concat_oriented(parts)
    check_motion(x, LIM_Q, 0.001)
    check_orientation(x, ALIM_Q, 0.001)
    assert any(same_orientation(x["q"][-1], q) for q in Q[:3])
    assert s.push(PATH_Q[3], orientation=Q[3]) == "from-rest"
    end = oriented_to_rest(s)
    assert end.p[-1].tolist() == PATH_Q[3] and same_orientation(end.q[-1], Q[3])


# -- regression (core bug, fixed) --------------------------------------------


@pytest.mark.parametrize("same", [[1.0, 0.0, 0.0, 0.0], [-2.0, 0.0, 0.0, 0.0]])
def test_push_on_a_section_without_rotation(same):
    # Equal orientations (up to sign and scale) at both ends of the section
    # the arm is on: the re-plan once carried its zero-angle rotation, which
    # "ended" at its start and never at the pinned first corner, and every
    # push while moving was refused with OutOfRange.
    s = oriented()
    assert s.push(PATH_Q[1], orientation=same) == "from-rest"
    parts = [s.take(10)]
    assert s.push(PATH_Q[2], orientation=Q[2]) in OUTCOMES
    parts.append(oriented_to_rest(s))
    x = concat_oriented(parts)
    check_motion(x, LIM_Q, 0.001)
    check_orientation(x, ALIM_Q, 0.001)
    assert x["p"][-1].tolist() == PATH_Q[2] and same_orientation(x["q"][-1], Q[2])


# -- taking over a moving arm (issue 8) ---------------------------------------


def test_take_over_a_moving_arm():
    lim = jp.Limits(1.0, 5.0, 50.0)
    for shape in jp.SHAPES:
        s = jp.Stream(
            lim,
            0.001,
            start=[0.0, 0.0],
            shape=shape,
            tightness=0.05,
            start_velocity=[0.6, 0.0],
            start_acceleration=[2.0, 0.0],
        )
        assert s.status == "moving" and s.queued == 1
        # On the line: no stop first, so no certificate (design §11).
        assert s.take_over_proof is None
        first = s.next()
        assert first.p.tolist() == [0.0, 0.0]
        assert abs(first.v[0] - 0.6) < 1e-12 and abs(first.a[0] - 2.0) < 1e-9
        # Straight ahead: the stop's end is passed, not stopped at.
        assert s.push([2.0, 0.0]) == "blended"
        c = pickle.loads(pickle.dumps(s))
        out = s.take(100_000, until_done=True)
        assert out.p[-1].tolist() == [2.0, 0.0] and str(out.status[-1]) == "done"
        assert np.linalg.norm(out.v[out.p[:, 0] < 1.5], axis=1).min() > 0.5
        assert np.linalg.norm(out.v, axis=1).max() <= lim.vmax * SLACK
        assert np.linalg.norm(out.a, axis=1).max() <= lim.amax * SLACK
        assert (c.take(100_000, until_done=True).p == out.p).all()
    # Only the velocity: the acceleration is zero (and the other way round).
    s = jp.Stream(lim, 0.001, start=[0.0], start_velocity=[-0.5])
    assert s.next().v.tolist() == [-0.5]
    s = jp.Stream(lim, 0.001, start=[0.0], start_acceleration=[1.0])
    sp = s.next()
    assert sp.v.tolist() == [0.0] and abs(sp.a[0] - 1.0) < 1e-9


def test_take_over_stops_first():
    """Issue 8: the starts the line rule cannot take are planned by stopping
    first (design §11): an acceleration across the velocity, and a braking
    start whose stop along the line turns back. The first set-point is the
    arm's state, no piece during the stop, a push meanwhile goes from its
    rest point; stop() during it drops that push and rests at the same
    point; the limits hold throughout."""
    lim = jp.Limits(1.0, 5.0, 50.0)
    for shape in ("sine", "smooth", "constant-jerk"):
        for v0, a0 in (([0.5, 0.0], [0.0, 3.0]), ([0.01, 0.0], [-4.0, 0.0])):

            def new(shape=shape, v0=v0, a0=a0):
                return jp.Stream(
                    lim,
                    0.001,
                    start=[0.0, 0.0],
                    shape=shape,
                    tightness=0.05,
                    start_velocity=v0,
                    start_acceleration=a0,
                )

            alone = new()
            # The stop's velocity norm is proven within vmax throughout.
            t_in, peak = alone.take_over_proof
            assert t_in == 0.0 and 0.0 < peak <= lim.vmax * SLACK
            first = alone.next()
            assert first.p.tolist() == [0.0, 0.0] and first.piece is None
            assert np.abs(first.v - v0).max() < 1e-12 and np.abs(first.a - a0).max() < 1e-9
            out = alone.take(100_000, until_done=True)
            rest = out.p[-1]
            assert out.v[-1].tolist() == [0.0, 0.0] and out.a[-1].tolist() == [0.0, 0.0]
            assert np.linalg.norm(out.v, axis=1).max() <= lim.vmax * SLACK
            assert np.linalg.norm(out.a, axis=1).max() <= lim.amax * SLACK
            assert np.linalg.norm(out.j, axis=1).max() <= lim.jmax * SLACK
            pushed = new()
            pushed.next()
            assert pushed.push([1.0, 1.0]) == "from-rest"
            out = pushed.take(100_000, until_done=True)
            assert out.p[-1].tolist() == [1.0, 1.0]
            assert np.linalg.norm(out.v, axis=1).max() <= lim.vmax * SLACK
            stopped = new()
            stopped.next()
            stopped.push([1.0, 1.0])
            assert stopped.stop() == 1 and stopped.status == "stopping"
            out = stopped.take(100_000, until_done=True)
            assert (out.p[-1] == rest).all()


def test_take_over_brakes_back_inside():
    """Issue 8, design §11: at |v| = vmax = 0.1 with 4 across the velocity
    no stop keeps |v| within vmax (|v| grows at once); the take-over, refused
    before, brakes back inside: |a| and |j| within their limits at every
    set-point, |v| within vmax from the first set-point back inside on,
    and a push during the brake is reached at exact rest. The stream's
    take_over_proof says when |v| is back within vmax and bounds it before
    (the README's figures: about 0.157 s and 0.176)."""
    lim = jp.Limits(0.1, 5.0, 50.0)
    for shape in ("sine", "smooth", "constant-jerk"):
        s = jp.Stream(
            lim,
            0.001,
            start=[0.0, 0.0],
            shape=shape,
            start_velocity=[0.1, 0.0],
            start_acceleration=[0.0, 4.0],
        )
        t_in, peak = s.take_over_proof
        assert 0.155 < t_in < 0.159 and 0.175 < peak < 0.177, (shape, t_in, peak)
        first = s.next()
        assert first.piece is None and abs(first.a[1] - 4.0) < 1e-9
        assert s.push([0.3, -0.2]) == "from-rest"
        assert copy.copy(s).take_over_proof == pickle.loads(pickle.dumps(s)).take_over_proof
        assert s.take_over_proof == (t_in, peak)
        out = s.take(100_000, until_done=True)
        speed = np.linalg.norm(out.v, axis=1)
        # What the proof promises, at every set-point.
        assert (speed[out.t >= t_in] <= lim.vmax * SLACK).all(), shape
        assert max(speed.max(), np.linalg.norm(first.v)) <= peak * SLACK, shape
        assert np.linalg.norm(out.a, axis=1).max() <= lim.amax * SLACK
        assert np.linalg.norm(out.j, axis=1).max() <= lim.jmax * SLACK
        over = np.flatnonzero(speed > lim.vmax * SLACK)
        assert over.size > 0, shape
        # Over the limit only in one stretch from the start: inside from t_in on.
        assert over.tolist() == list(range(over[-1] + 1)), shape
        assert out.t[over[-1]] < t_in, shape
        assert out.p[-1].tolist() == [0.3, -0.2]
        assert out.v[-1].tolist() == [0.0, 0.0] and out.a[-1].tolist() == [0.0, 0.0]


def test_take_over_proof_beyond_vmax_on_the_line():
    """Design §11: |v| = 1.2 along the line under vmax 1 is braked inside;
    its proof says so (t_in > 0, peak at least 1.2), and every set-point
    keeps it."""
    lim = jp.Limits(1.0, 5.0, 50.0)
    for shape in ("sine", "smooth", "constant-jerk"):
        s = jp.Stream(lim, 0.001, start=[0.0], shape=shape, start_velocity=[1.2])
        t_in, peak = s.take_over_proof
        assert 0.1 < t_in < 0.2 and peak >= 1.2, (shape, t_in, peak)
        out = s.take(100_000, until_done=True)
        speed = np.abs(out.v[:, 0])
        assert (speed[out.t >= t_in] <= lim.vmax * SLACK).all(), shape
        assert speed.max() <= peak * SLACK and out.v[-1].tolist() == [0.0], shape


def test_take_over_with_orientations():
    # Issue 8: the translation moving, the orientation at rest (refused
    # with a ValueError before). The first set-point is the arm's state,
    # the angular limits hold, the end is the last way point's pose.
    lim = jp.Limits(1.0, 5.0, 50.0)
    alim = jp.Limits(1.5, 6.0, 60.0)
    for shape in jp.SHAPES:
        s = jp.Stream(
            lim,
            0.001,
            start=[0.0, 0.0, 0.0],
            shape=shape,
            start_velocity=[0.4, 0.0, 0.0],
            start_acceleration=[0.0, 1.0, 0.0],
            start_orientation=[1, 0, 0, 0],
            angular_limits=alim,
        )
        first = s.next()
        assert np.allclose(first.v, [0.4, 0.0, 0.0]) and np.allclose(first.a, [0.0, 1.0, 0.0])
        assert np.array_equal(first.q, [1.0, 0.0, 0.0, 0.0]) and not np.any(first.w)
        h = 0.5**0.5
        s.push([0.5, 0.3, 0.0], orientation=[h, 0, 0, h])
        out = s.take(100_000, until_done=True)
        check_orientation({"q": out.q, "w": out.w, "dw": out.dw, "ddw": out.ddw}, alim, 0.001)
        assert np.array_equal(out.p[-1], [0.5, 0.3, 0.0])
        assert same_orientation(out.q[-1], [h, 0, 0, h]) and not out.w[-1].any()


def test_take_over_of_a_rotating_arm():
    # Issue 8 (design §11, "A rotating arm"): angular velocity across the
    # angular acceleration, the translation moving. The first set-point is
    # the arm's state (q, w, dw too), the angular limits hold with q and w
    # continuous, the arm is at rest before it follows the pushed way point,
    # the end is its pose; stop() right after rests where the brake ends; a
    # copy and a pickle resume bit for bit. Refused before (no such
    # arguments).
    lim = jp.Limits(1.0, 5.0, 50.0)
    alim = jp.Limits(1.5, 6.0, 60.0)
    w0, dw0 = [0.8, -0.6, 0.3], [-2.0, 3.5, 1.0]
    h = 0.5**0.5
    for shape in jp.SHAPES:
        for stop in (False, True):
            s = jp.Stream(
                lim,
                0.001,
                start=[0.0, 0.0, 0.0],
                shape=shape,
                start_velocity=[0.4, 0.0, 0.0],
                start_acceleration=[1.0, 0.0, 0.0],
                start_orientation=[1, 0, 0, 0],
                angular_limits=alim,
                start_angular_velocity=w0,
                start_angular_acceleration=dw0,
            )
            if stop:
                assert s.stop() == 0
            else:
                assert s.push([0.5, 0.3, 0.0], orientation=[h, 0, 0, h]) == "from-rest"
            twin = pickle.loads(pickle.dumps(s))
            out = s.take(100_000, until_done=True)
            again = twin.take(100_000, until_done=True)
            np.testing.assert_array_equal(out.q, again.q)
            assert np.allclose(out.v[0], [0.4, 0.0, 0.0]) and np.allclose(out.a[0], [1.0, 0.0, 0.0])
            assert np.array_equal(out.q[0], [1.0, 0.0, 0.0, 0.0])
            assert np.allclose(out.w[0], w0, atol=1e-12) and np.allclose(out.dw[0], dw0, atol=1e-9)
            check_orientation({"q": out.q, "w": out.w, "dw": out.dw, "ddw": out.ddw}, alim, 0.001)
            # w continuous: trapezoid-consistent with dw (|ddw| <= jmax).
            rw = np.linalg.norm(
                np.diff(out.w, axis=0) - 0.0005 * (out.dw[1:] + out.dw[:-1]), axis=1
            )
            assert (rw <= alim.jmax * 1e-6 / 4 * SLACK + 1e-12 * alim.vmax).all()
            still = (
                (np.linalg.norm(out.v, axis=1) == 0)
                & (np.linalg.norm(out.a, axis=1) == 0)
                & (np.linalg.norm(out.w, axis=1) == 0)
            )
            assert still[1:].any() and not out.w[-1].any() and not out.v[-1].any()
            if not stop:
                assert np.array_equal(out.p[-1], [0.5, 0.3, 0.0])
                assert same_orientation(out.q[-1], [h, 0, 0, h])
    with pytest.raises(ValueError, match="start_orientation"):
        jp.Stream(lim, 0.001, start=[0.0, 0.0, 0.0], start_angular_velocity=w0)
    with pytest.raises(ValueError, match="start_angular_velocity"):
        jp.Stream(
            lim,
            0.001,
            start=[0.0, 0.0, 0.0],
            start_orientation=[1, 0, 0, 0],
            angular_limits=alim,
            start_angular_velocity=[1.0, 0.0],
        )
