"""``jp.plan_path(points, limits, through=True)`` (design §12): every way
point hit exactly, free between them, at rest at both ends, per-axis limits
held, never slower than stopping, samples of the one ``Samples`` type."""

from __future__ import annotations

import numpy as np
import pytest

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


def test_same_limits_for_every_axis_and_random_paths():
    rng = np.random.default_rng(7)
    lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
    for d in range(1, 8):
        pts = rng.uniform(-1, 1, size=(6, d))
        path = jp.plan_path(pts, lim, shape="constant-jerk", through=True)
        check(path, pts, [1.0] * d, [2.0] * d, [10.0] * d)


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
