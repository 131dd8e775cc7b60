"""``jp.plan_motion`` (design §10): n axes from any state, synchronised; numpy
in and out, the one ``Samples`` type, pickling, errors naming the axis."""

from __future__ import annotations

import copy
import pickle

import numpy as np
import pytest

import jerkplan as jp

LIM = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
AXIS = jp.AxisLimits(vmax=[1.0, 2.0, 0.5], amax=[2.0, 4.0, 1.0], jmax=[10.0, 20.0, 5.0])
P1 = [0.0, 0.5, -0.2]
P2 = [1.0, -0.5, 0.3]
V1 = [0.2, -0.3, 0.1]
A1 = [0.5, 0.0, -0.2]


def limit_ratios(s: jp.Samples, vmax, amax, jmax) -> tuple[float, float, float]:
    return (
        float((np.abs(s.v) / vmax).max()),
        float((np.abs(s.a) / amax).max()),
        float((np.abs(s.j) / jmax).max()),
    )


@pytest.mark.parametrize("shape", jp.SHAPES)
@pytest.mark.parametrize("sync", jp.SYNCS)
def test_position_control_ends_exactly_within_the_limits(shape, sync):
    m = jp.plan_motion(P1, P2, v1=V1, a1=A1, limits=AXIS, shape=shape, sync=sync)
    assert m.axes == 3 and m.shape == shape
    assert m.sync == ("time" if sync == "phase" else sync)  # not collinear: falls back
    s = m.sample(0.001)
    assert s.t.shape == (len(s),) and s.p.shape == (len(s), 3) and s.j.shape == (len(s), 3)
    assert s.t[-1] == m.duration
    vmax, amax, jmax = AXIS.vmax, AXIS.amax, AXIS.jmax
    assert max(limit_ratios(s, vmax, amax, jmax)) <= 1 + jp.LIMIT_RELATIVE
    ends = m.axis_ends
    for k in range(3):
        p, v, a, _ = m.at(ends[k])
        assert (p[k], v[k], a[k]) == (P2[k], 0.0, 0.0)
    if sync == "none":
        np.testing.assert_allclose(ends, m.axis_durations, rtol=1e-12)
    else:
        np.testing.assert_allclose(ends, m.duration, rtol=1e-12)
        assert m.duration >= m.axis_durations.max() * (1 - 1e-12)
    p, v, a, _ = m.at(0.0)
    assert p.tolist() == P1
    np.testing.assert_allclose(v, V1, atol=1e-12)


def test_phase_moves_on_the_straight_line():
    m = jp.plan_motion([0, 0, 0], [1, 2, -2], limits=AXIS, sync="phase")
    assert m.sync == "phase"
    s = m.sample(0.01)
    # Every sample on the line through p1 along (1, 2, -2).
    np.testing.assert_allclose(s.p[:, 1], 2 * s.p[:, 0], atol=1e-12)
    np.testing.assert_allclose(s.p[:, 2], -2 * s.p[:, 0], atol=1e-12)
    assert m.at(m.duration)[0].tolist() == [1.0, 2.0, -2.0]
    # Slower than time sync, never faster: the line obeys the projected limits.
    t = jp.plan_motion([0, 0, 0], [1, 2, -2], limits=AXIS, sync="time")
    assert m.duration >= t.duration * (1 - 1e-12)


def test_a_prescribed_duration_is_met():
    m = jp.plan_motion(P1, P2, v1=V1, limits=LIM, duration=10.0, shape="constant-jerk")
    assert m.duration >= 10.0
    assert m.at(m.duration)[0].tolist() == P2


def test_velocity_control_and_a_stop():
    m = jp.plan_motion(P1, v1=V1, a1=A1, target_velocity=[0.5, -0.5, 0.0], limits=LIM)
    assert m.velocity_control
    _, v, a, _ = m.at(m.duration)
    assert v.tolist() == [0.5, -0.5, 0.0] and a.tolist() == [0.0, 0.0, 0.0]
    stop = jp.plan_motion(P1, v1=V1, a1=A1, target_velocity=[0, 0, 0], limits=LIM)
    s = stop.sample(0.001)
    assert s.v[-1].tolist() == [0.0, 0.0, 0.0]
    assert max(limit_ratios(s, 1.0, 2.0, 10.0)) <= 1 + jp.LIMIT_RELATIVE


def test_pickle_and_copy_replan_bit_identically():
    for m in (
        jp.plan_motion(P1, P2, v1=V1, a1=A1, limits=AXIS, sync="none", duration=3.0),
        jp.plan_motion(P1, target_velocity=[0, 0, 0], v1=V1, limits=LIM),
    ):
        for again in (pickle.loads(pickle.dumps(m)), copy.deepcopy(m)):
            assert again.duration == m.duration and again.sync == m.sync
            assert again.at(0.37)[0].tolist() == m.at(0.37)[0].tolist()
            assert repr(again) == repr(m)


@pytest.mark.parametrize(
    ("kwargs", "field", "index", "message"),
    [
        ({"v1": [0.0, np.nan, 0.0]}, "v1", 1, "v1[1] must be finite, got nan"),
        ({"p2": [1.0, 2.0]}, "p2", None, "p2 has length 2, expected 3"),
        ({"duration": -1.0}, "duration", None, "duration must not be negative"),
        ({"sync": "fast"}, "sync", None, "sync must be one of 'time', 'phase', 'none'"),
    ],
)
def test_errors_name_the_argument_and_the_axis(kwargs, field, index, message):
    args = {"p2": P2, "limits": LIM, **kwargs}
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")) as e:
        jp.plan_motion(P1, **args)
    assert e.value.field == field
    if index is not None:
        assert e.value.index == index


def test_position_or_velocity_control_not_both():
    with pytest.raises(ValueError, match="not both"):
        jp.plan_motion(P1, P2, target_velocity=[0, 0, 0], limits=LIM)
    with pytest.raises(TypeError, match="p2"):
        jp.plan_motion(P1, limits=LIM)
    with pytest.raises(TypeError, match="limits"):
        jp.plan_motion(P1, P2)
