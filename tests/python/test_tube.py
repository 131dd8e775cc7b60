"""``jp.plan_path(points, limits, tolerance=δ)`` (design §14): never farther
than δ from the polyline, at rest at both ends, limits held (norm or per
axis), never slower than stopping, each corner's deviation reported, and the
arguments it does not use refused by name."""

from __future__ import annotations

import numpy as np
import pytest

import jerkplan as jp

THESIS = np.array([[10, 10], [2, 80], [100, 100], [150, 50], [100, 10]], float)
NORM = jp.Limits(vmax=259.0, amax=890.0, jmax=8900.0)
AXES = jp.AxisLimits(vmax=[259.0, 259.0], amax=[890.0, 890.0], jmax=[8900.0, 8900.0])


def polyline_distance(p: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """Distance of every row of ``p`` to the polyline through ``pts``."""
    best = np.full(len(p), np.inf)
    for a, b in zip(pts[:-1], pts[1:]):
        ab = b - a
        t = np.clip((p - a) @ ab / (ab @ ab), 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(a + t[:, None] * ab - p, axis=1))
    return best


def check(path: jp.TubePath, pts: np.ndarray, limits) -> np.ndarray:
    s = path.sample(path.duration / 20000)
    assert isinstance(s, jp.Samples) and s.p.shape == (len(s), pts.shape[1])
    assert s.p[0].tolist() == pts[0].tolist() and s.p[-1].tolist() == pts[-1].tolist()
    p, v, _, _ = path.at(path.duration)
    assert p.tolist() == pts[-1].tolist() and v.tolist() == [0.0] * len(v)
    tol = 1 + jp.LIMIT_RELATIVE
    if isinstance(limits, jp.Limits):
        for x, lim in ((s.v, limits.vmax), (s.a, limits.amax), (s.j, limits.jmax)):
            assert np.linalg.norm(x, axis=1).max() <= lim * tol
    else:
        for x, lim in ((s.v, limits.vmax), (s.a, limits.amax), (s.j, limits.jmax)):
            assert (np.abs(x) <= np.asarray(lim) * tol).all()
    dist = polyline_distance(s.p, pts)
    assert dist.max() <= path.tolerance * tol
    assert path.duration <= path.stop_duration
    devs = path.corner_deviations
    assert devs.shape == (len(pts) - 2,)
    assert (devs <= path.corner_deviation_bounds).all()
    assert (path.corner_deviation_bounds <= path.tolerance).all()
    return dist


@pytest.mark.parametrize("shape", jp.SHAPES)
@pytest.mark.parametrize("limits", [NORM, AXES], ids=["norm", "per-axis"])
def test_thesis_path_inside_the_tube(shape, limits):
    path = jp.plan_path(THESIS, limits, shape=shape, tolerance=5.0)
    assert isinstance(path, jp.TubePath) and len(path) == 5 and path.dim == 2
    assert path.shape == shape and path.tolerance == 5.0
    dist = check(path, THESIS, limits)
    # Faster than stopping: it cuts the corners, by at most the tolerance.
    assert path.duration < 0.85 * path.stop_duration
    assert path.corner_reaches.shape == (3,) and path.corner_speeds.shape == (3, 2)
    assert (path.corner_speeds[path.corner_reaches > 0] > 0).any()
    # The reported deviations are what the samples show.
    assert dist.max() <= path.corner_deviations.max() * (1 + 1e-9)
    assert repr(path).startswith("TubePath(waypoints=5, dim=2, shape=")
    # Each corner's time span: in order, inside the path, and where the
    # samples leave the polyline (outside every span they are on it).
    times = path.corner_times
    assert times.shape == (3, 2) and (times[:, 0] <= times[:, 1]).all()
    assert (times[1:, 0] >= times[:-1, 1]).all()
    assert times[0, 0] > 0 and times[-1, 1] < path.duration
    s = path.sample(path.duration / 20000)
    spans = [(s.t >= a) & (s.t <= b) for a, b in times]
    on_lines = ~np.logical_or.reduce(spans)
    # (Sine's retrograde start steps micrometres back past way point 0.)
    assert dist[on_lines].max() <= 1e-3 * dist.max()
    bounds = path.corner_deviation_bounds
    for span, d, b in zip(spans, path.corner_deviations, bounds):
        assert 0.99 * d <= dist[span].max() <= b * (1 + 1e-9)


def test_random_paths_in_every_dimension():
    rng = np.random.default_rng(11)
    for d in range(1, 8):
        pts = rng.uniform(-1, 1, size=(5, d))
        for limits in (
            jp.Limits(vmax=1.0, amax=2.0, jmax=10.0),
            jp.AxisLimits(vmax=[1.0] * d, amax=[2.0] * d, jmax=[10.0] * d),
        ):
            path = jp.plan_path(pts, limits, shape="constant-jerk", tolerance=0.05)
            check(path, pts, limits)


def test_a_larger_tolerance_cuts_more():
    small = jp.plan_path(THESIS, NORM, shape="constant-jerk", tolerance=1.0)
    large = jp.plan_path(THESIS, NORM, shape="constant-jerk", tolerance=10.0)
    assert large.duration < small.duration < small.stop_duration
    assert large.corner_deviations.max() > small.tolerance


@pytest.mark.parametrize(
    ("kw", "field"),
    [
        ({"through": True}, "tolerance"),
        ({"tightness": 5.0}, "tightness"),
        ({"tightness": [0.0, 1.0, 1.0, 1.0, 0.0]}, "tightness"),
        ({"speeds": [None] * 5}, "speeds"),
    ],
)
def test_tolerance_refuses_what_it_does_not_use(kw, field):
    with pytest.raises(ValueError, match="not used with") as e:
        jp.plan_path(THESIS, NORM, tolerance=1.0, **kw)
    assert e.value.field == field


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf")])
def test_a_bad_tolerance_names_it(bad):
    with pytest.raises(ValueError, match="tolerance") as e:
        jp.plan_path(THESIS, NORM, tolerance=bad)
    assert e.value.field == "tolerance"


def test_the_json_document_carries_corner_deviations():
    from jerkplan.io import trajectory_document

    class Fake:
        """What the document reads of a trajectory, with corner deviations."""

        limits = NORM
        control_points = type("CP", (), {k: np.zeros((1, 2)) for k in "tpva"})()
        source, kind, dimension, shape, case, duration, pieces = "x", "path", 2, "sine", "", 1.0, []
        corner_deviations = np.array([0.5, 0.25])

    assert trajectory_document(Fake())["corner_deviations"] == [0.5, 0.25]
