"""``jp.TubeStream`` (design §15): inside the tube of radius ``tolerance``
around the way points pushed, limits held (norm or per axis), ends exactly
at the last way point at rest, never slower than stopping at every way
point; pushes while moving; ``stop()`` along the path; the errors."""

from __future__ import annotations

import numpy as np
import pytest

import jerkplan as jp

THESIS = np.array([[10, 10], [2, 80], [100, 100], [150, 50], [100, 10]], float)
NORM = jp.Limits(vmax=259.0, amax=890.0, jmax=8900.0)
AXES = jp.AxisLimits(vmax=[259.0, 259.0], amax=[890.0, 890.0], jmax=[8900.0, 8900.0])
PERIOD = 0.001
SLACK = 1 + jp.LIMIT_RELATIVE


def polyline_distance(p: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """Distance of every row of ``p`` to the polyline through ``pts``."""
    best = np.full(len(p), np.inf)
    for a, b in zip(pts[:-1], pts[1:]):
        ab = b - a
        t = np.clip((p - a) @ ab / (ab @ ab), 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(a + t[:, None] * ab - p, axis=1))
    return best


def within_limits(out: jp.Samples, limits) -> bool:
    if isinstance(limits, jp.Limits):
        pairs = ((out.v, limits.vmax), (out.a, limits.amax), (out.j, limits.jmax))
        return all(np.linalg.norm(x, axis=1).max() <= lim * SLACK for x, lim in pairs)
    pairs = ((out.v, limits.vmax), (out.a, limits.amax), (out.j, limits.jmax))
    return all((np.abs(x) <= np.asarray(lim) * SLACK).all() for x, lim in pairs)


@pytest.mark.parametrize("limits", [NORM, AXES], ids=["norm", "per-axis"])
@pytest.mark.parametrize("shape", jp.SHAPES)
def test_pushed_first_stays_in_the_tube(shape, limits):
    s = jp.TubeStream(limits, PERIOD, start=THESIS[0], tolerance=5.0, shape=shape)
    outcomes = [s.push(w) for w in THESIS[1:]]
    assert outcomes[0] == "from-rest" and "blended" in outcomes
    assert s.queued == 4 and s.status == "moving" and s.capacity == 16
    assert 0 < s.deviation_bound <= 5.0
    end = s.time_to_end
    out = s.take(100_000, until_done=True)
    assert out.status[-1] == "done" and (out.status[:-1] == "moving").all()
    assert out.p[-1].tolist() == THESIS[-1].tolist() and out.v[-1].tolist() == [0.0, 0.0]
    assert out.t[-1] >= end > out.t[-2]
    assert within_limits(out, limits)
    assert polyline_distance(out.p, THESIS).max() <= 5.0 * SLACK
    offline = jp.plan_path(THESIS, limits, shape=shape, tolerance=5.0)
    # The bounded rule: faster than stopping and, on this path, not faster
    # than the offline search (design §15 gives the gap; on some random
    # paths the bounded rule is the faster).
    assert end < offline.stop_duration
    assert end >= offline.duration * (1 - jp.LIMIT_RELATIVE)
    assert s.next().p.tolist() == THESIS[-1].tolist() and s.status == "done"


def test_pushes_while_moving_stay_in_the_tube_of_the_points_pushed():
    rng = np.random.default_rng(3)
    lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
    for dim in (2, 3, 7):
        pts = rng.uniform(-1, 1, size=(6, dim))
        s = jp.TubeStream(lim, PERIOD, start=pts[0], tolerance=0.1, shape="constant-jerk")
        rows, k, outcomes = [], 1, []
        while True:
            while k < len(pts) and s.time_to_end <= 1.5:
                outcomes.append(s.push(pts[k]))
                k += 1
            out = s.take(50)
            # Inside the tube of the way points pushed so far.
            assert polyline_distance(out.p, pts[:k]).max() <= 0.1 * SLACK
            rows.append(out)
            if k == len(pts) and out.status[-1] == "done":
                break
        p = np.concatenate([r.p for r in rows])
        v, a = np.concatenate([r.v for r in rows]), np.concatenate([r.a for r in rows])
        assert np.linalg.norm(v, axis=1).max() <= SLACK
        assert np.linalg.norm(a, axis=1).max() <= 2 * SLACK
        # p, v, a continuous across every re-plan.
        assert np.linalg.norm(np.diff(p, axis=0), axis=1).max() <= PERIOD * SLACK
        assert np.linalg.norm(np.diff(v, axis=0), axis=1).max() <= 2 * PERIOD * SLACK
        assert np.linalg.norm(np.diff(a, axis=0), axis=1).max() <= 10 * PERIOD * SLACK
        assert p[-1].tolist() == pts[-1].tolist()
        assert "blended" in outcomes


def test_stop_and_errors():
    lim = jp.Limits(1.0, 2.0, 10.0)
    s = jp.TubeStream(lim, PERIOD, start=[0.0, 0.0], tolerance=0.05, capacity=2)
    assert s.push([1.0, 0.0]) == "from-rest" and s.push([1.0, 1.0]) == "blended"
    with pytest.raises(jp.WindowFullError):
        s.push([2.0, 1.0])
    with pytest.raises(ValueError, match="point"):
        s.push([1.0])
    with pytest.raises(ValueError, match="point"):
        s.push([1.0, float("nan")])
    with pytest.raises(ValueError, match="repeats the previous way point") as e:
        s.push([1.0, 1.0])
    assert e.value.field == "point"
    s.take(800)
    assert s.status == "moving"
    s.stop()
    assert s.status == "stopping" and s.queued == 0
    with pytest.raises(jp.StoppingError):
        s.push([0.0, 0.0])
    out = s.take(100_000, until_done=True)
    assert out.status[-1] == "done" and out.v[-1].tolist() == [0.0, 0.0]
    assert (out.status[:-1] == "stopping").all()
    # Stopped on the first segment, inside the tube.
    assert polyline_distance(out.p, np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])).max() <= 0.05
    assert s.push([0.0, 0.0]) == "from-rest"
    assert s.take(100_000, until_done=True).p[-1].tolist() == [0.0, 0.0]
    for bad in (0.0, -1.0, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="tolerance") as e:
            jp.TubeStream(lim, PERIOD, start=[0.0], tolerance=bad)
        assert e.value.field == "tolerance"
    with pytest.raises(ValueError, match="capacity"):
        jp.TubeStream(lim, PERIOD, start=[0.0], tolerance=0.1, capacity=0)
    with pytest.raises(TypeError, match="Limits or an AxisLimits"):
        jp.TubeStream(1.0, PERIOD, start=[0.0], tolerance=0.1)
    with pytest.raises(ValueError):
        jp.TubeStream(AXES, PERIOD, start=[0.0, 0.0, 0.0], tolerance=0.1)
    assert "TubeStream(dim=2, tolerance=0.05" in repr(s)
