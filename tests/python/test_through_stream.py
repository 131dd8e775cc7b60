"""``jp.ThroughStream`` (design §13): every way point hit, per-axis or norm
limits held, ends exactly at the last way point at rest, never slower than
stopping at every way point; pushes while moving; ``stop()``; the errors."""

from __future__ import annotations

import numpy as np
import pytest

import jerkplan as jp

THESIS = [[10, 10], [2, 80], [100, 100], [150, 50], [100, 10]]
AXES = jp.AxisLimits(vmax=[259.0, 259.0], amax=[890.0, 890.0], jmax=[8900.0, 8900.0])
PERIOD = 0.001


def within_limits(out: jp.Samples, vmax, amax, jmax) -> bool:
    tol = 1 + jp.LIMIT_RELATIVE
    return bool(
        (np.abs(out.v) <= np.asarray(vmax) * tol).all()
        and (np.abs(out.a) <= np.asarray(amax) * tol).all()
        and (np.abs(out.j) <= np.asarray(jmax) * tol).all()
    )


def passes(out: jp.Samples, points, vmax) -> bool:
    """Every way point within one period's travel of a set-point."""
    reach = float(np.linalg.norm(vmax)) * PERIOD * (1 + jp.LIMIT_RELATIVE)
    return all(np.linalg.norm(out.p - np.asarray(w, float), axis=1).min() <= reach for w in points)


@pytest.mark.parametrize("shape", jp.SHAPES)
def test_pushed_first_passes_every_way_point(shape):
    s = jp.ThroughStream(AXES, PERIOD, start=THESIS[0], shape=shape)
    outcomes = [s.push(w) for w in THESIS[1:]]
    assert outcomes[0] == "from-rest" and "blended" in outcomes
    assert s.queued == 4 and s.status == "moving"
    end = s.time_to_end
    out = s.take(100_000, until_done=True)
    assert out.status[-1] == "done" and (out.status[:-1] == "moving").all()
    assert out.p[-1].tolist() == THESIS[-1] and out.v[-1].tolist() == [0.0, 0.0]
    assert out.t[-1] >= end > out.t[-2]
    assert within_limits(out, [259.0] * 2, [890.0] * 2, [8900.0] * 2)
    assert passes(out, THESIS, [259.0] * 2)
    offline = jp.plan_path(THESIS, AXES, shape=shape, through=True)
    # The bounded rule: never slower than stopping, never faster than the
    # offline search by more than round-off (design §13 gives the gap).
    assert end < offline.stop_duration
    assert end >= offline.duration * (1 - jp.LIMIT_RELATIVE)
    assert s.next().p.tolist() == THESIS[-1] and s.status == "done"


@pytest.mark.parametrize("shape", jp.SHAPES)
def test_norm_limits_are_the_inscribed_box(shape):
    """A ``Limits`` bounds the norms: the stream plans each axis under the
    limits over sqrt(d) (design §13), the very plan of an ``AxisLimits``
    with those rows (to round-off: the core plans one set of limits for all
    axes and per-axis limits by different arithmetic; the Rust test
    through_stream.rs checks the stream against the offline bounded plan
    exactly), so its norms hold at every set-point."""
    lim = jp.Limits(vmax=259.0, amax=890.0, jmax=8900.0)
    r = np.sqrt(2)
    box = jp.AxisLimits(vmax=[259.0 / r] * 2, amax=[890.0 / r] * 2, jmax=[8900.0 / r] * 2)
    outs = []
    for limits in (lim, box):
        s = jp.ThroughStream(limits, PERIOD, start=THESIS[0], shape=shape)
        for w in THESIS[1:]:
            s.push(w)
        outs.append(s.take(100_000, until_done=True))
    norm, boxed = outs
    assert norm.t.tolist() == boxed.t.tolist()
    assert np.abs(norm.p - boxed.p).max() <= jp.LIMIT_RELATIVE * 259.0
    assert norm.p[-1].tolist() == THESIS[-1] and norm.v[-1].tolist() == [0.0, 0.0]
    tol = 1 + jp.LIMIT_RELATIVE
    for x, bound in ((norm.v, lim.vmax), (norm.a, lim.amax), (norm.j, lim.jmax)):
        assert np.sqrt((x**2).sum(axis=1)).max() <= bound * tol
    assert passes(norm, THESIS, [259.0 / r] * 2)
    # Slower than the offline norm search (design §13 gives by how much),
    # never faster than it.
    offline = jp.plan_path(THESIS, lim, shape=shape, through=True)
    assert norm.t[-1] >= offline.duration * (1 - jp.LIMIT_RELATIVE)


def test_pushes_while_moving_under_norm_limits():
    rng = np.random.default_rng(3)
    lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
    for dim in (1, 3, 6):
        pts = rng.uniform(-1, 1, size=(7, dim))
        s = jp.ThroughStream(lim, PERIOD, start=pts[0], shape="constant-jerk", capacity=2)
        rows, k, outcomes = [], 1, []
        while True:
            while k < len(pts) and s.time_to_end <= 1.0:
                outcomes.append(s.push(pts[k]))
                k += 1
            out = s.take(100)
            rows.append(out)
            if k == len(pts) and out.status[-1] == "done":
                break
        p = np.concatenate([r.p for r in rows])
        v, a = np.concatenate([r.v for r in rows]), np.concatenate([r.a for r in rows])
        tol = 1 + jp.LIMIT_RELATIVE
        # A Limits bounds the norms (each axis under 1/sqrt(d) of them).
        assert np.sqrt((v**2).sum(axis=1)).max() <= tol
        assert np.sqrt((a**2).sum(axis=1)).max() <= 2 * tol
        # p, v, a continuous across every re-plan.
        assert np.abs(np.diff(p, axis=0)).max() <= PERIOD * tol
        assert np.abs(np.diff(v, axis=0)).max() <= 2 * PERIOD * tol
        assert np.abs(np.diff(a, axis=0)).max() <= 10 * PERIOD * tol
        assert p[-1].tolist() == pts[-1].tolist()
        assert "blended" in outcomes


def test_stop_and_errors():
    s = jp.ThroughStream(jp.Limits(1.0, 2.0, 10.0), PERIOD, start=[0.0, 0.0], capacity=2)
    assert s.push([1.0, 0.5]) == "from-rest" and s.push([2.0, 1.0]) == "blended"
    with pytest.raises(jp.WindowFullError):
        s.push([3.0, 1.0])
    with pytest.raises(ValueError, match="point"):
        s.push([1.0])
    with pytest.raises(ValueError, match="point"):
        s.push([1.0, float("nan")])
    s.take(800)
    assert s.status == "moving"
    s.stop()
    assert s.status == "stopping" and s.queued == 0
    with pytest.raises(jp.StoppingError):
        s.push([0.0, 0.0])
    out = s.take(100_000, until_done=True)
    assert out.status[-1] == "done" and out.v[-1].tolist() == [0.0, 0.0]
    assert (out.status[:-1] == "stopping").all()
    assert s.push([0.0, 0.0]) == "from-rest"
    assert s.take(100_000, until_done=True).p[-1].tolist() == [0.0, 0.0]
    with pytest.raises(ValueError, match="capacity"):
        jp.ThroughStream(jp.Limits(1.0, 2.0, 10.0), PERIOD, start=[0.0], capacity=0)
    with pytest.raises(TypeError, match="Limits or an AxisLimits"):
        jp.ThroughStream(1.0, PERIOD, start=[0.0])
    with pytest.raises(ValueError):
        jp.ThroughStream(AXES, PERIOD, start=[0.0, 0.0, 0.0])
    assert "ThroughStream(dim=2" in repr(s)
