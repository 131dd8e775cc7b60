"""``jp.plan_path(points, limits, tolerance=δ)`` (design §14): never farther
than δ from the polyline, at rest at both ends, limits held (norm or per
axis), never slower than stopping, each corner's deviation reported, and the
arguments it does not use refused by name; consecutive repeated way points
merged into the first of their run, as for paths."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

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
    # A line may be moved sideways within the tube (design §14), by the
    # offset its corners report.
    moved = np.abs(path.corner_offsets).max()
    assert path.corner_offsets.shape == (3, 2) and moved < path.tolerance
    assert dist[on_lines].max() <= moved + 1e-3 * dist.max()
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


# ------------------------------------------- repeated way points (merged)


def plan_quietly(pts, limits, **kw):
    """``plan_path(..., tolerance=...)`` and the JerkplanWarnings it gave."""
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        path = jp.plan_path(pts, limits, **kw)
    return path, [str(x.message) for x in w if issubclass(x.category, jp.JerkplanWarning)]


@pytest.mark.parametrize("limits", [NORM, AXES], ids=["norm", "per-axis"])
def test_repeated_way_points_are_merged_and_reported(limits):
    # The thesis path with way points 1 and 3 given three and two times: the
    # same plan as the distinct points, bit for bit, and the merge reported.
    given = THESIS[[0, 1, 1, 1, 2, 3, 3, 4]]
    path, messages = plan_quietly(given, limits, shape="constant-jerk", tolerance=5.0)
    assert len(messages) == 1 and messages[0].startswith("points [2, 3, 6] repeat")
    assert "TubePath.merged_waypoints" in messages[0]
    assert path.merged_waypoints == [2, 3, 6]
    assert path.source_indices.tolist() == [0, 1, 4, 5, 7]
    np.testing.assert_array_equal(path.waypoints, THESIS)
    assert len(path) == 5 and repr(path).startswith("TubePath(waypoints=5,")
    direct = jp.plan_path(THESIS, limits, shape="constant-jerk", tolerance=5.0)
    assert path.duration == direct.duration and path.stop_duration == direct.stop_duration
    for name in ("corner_deviations", "corner_deviation_bounds", "corner_times", "corner_speeds"):
        np.testing.assert_array_equal(getattr(path, name), getattr(direct, name))
    s, d = path.sample(0.01), direct.sample(0.01)
    np.testing.assert_array_equal(s.p, d.p)
    np.testing.assert_array_equal(s.v, d.v)
    # The per-corner arrays are per planned corner; source_indices[1:-1]
    # names the caller's way point of each.
    assert path.corner_deviations.shape == (3,)
    assert given[path.source_indices[1:-1]].tolist() == THESIS[1:-1].tolist()
    check(path, THESIS, limits)


def test_no_repeat_no_warning_and_identity_indices():
    path, messages = plan_quietly(THESIS, NORM, shape="constant-jerk", tolerance=5.0)
    assert messages == [] and path.merged_waypoints == []
    assert path.source_indices.tolist() == [0, 1, 2, 3, 4]


@pytest.mark.parametrize("limits", [NORM, jp.AxisLimits([1.0] * 3, [2.0] * 3, [10.0] * 3)])
def test_all_equal_way_points_are_at_rest(limits):
    path, messages = plan_quietly([[1, 2, 3]] * 4, limits, tolerance=0.1)
    assert len(messages) == 1 and messages[0].startswith("all 4 way points are equal")
    assert path.duration == 0.0 and path.stop_duration == 0.0 and len(path) == 1
    assert path.merged_waypoints == [1, 2, 3] and path.source_indices.tolist() == [0]
    assert path.waypoints.tolist() == [[1.0, 2.0, 3.0]]
    assert path.corner_deviations.shape == (0,) and path.corner_times.shape == (0, 2)
    s = path.sample(0.01)
    assert len(s) == 1 and s.p.tolist() == [[1.0, 2.0, 3.0]]
    for t in (-1.0, 0.0, 1.0):
        p, v, a, j = path.at(t)
        assert p.tolist() == [1.0, 2.0, 3.0] and not (v.any() or a.any() or j.any())
    # The same as Path gives for the same points.
    rest, _ = plan_quietly([[1, 2, 3]] * 4, limits)
    assert rest.duration == path.duration and rest.merged_waypoints == path.merged_waypoints


@pytest.mark.parametrize(
    ("pts", "limits", "field", "index"),
    [
        # All equal, but the request is still checked as any tube request.
        ([[0, 0], [0, 0]], NORM, "tolerance", None),
        ([[0, 0], [0, 0]], jp.AxisLimits([1.0], [1.0], [1.0]), "limits", None),
        ([[np.inf, 0], [np.inf, 0]], NORM, "points", 0),
        # After merges: the caller's index, not the planned one (2).
        ([[0, 0], [0, 0], [1, 0], [1, 0], [2, np.inf]], NORM, "points", 4),
    ],
)
def test_errors_after_merging_name_the_callers_way_point(pts, limits, field, index):
    tolerance = 0.0 if field == "tolerance" else 0.1
    with pytest.raises(ValueError) as e:
        jp.plan_path(pts, limits, tolerance=tolerance)
    assert e.value.field == field and getattr(e.value, "index", None) == index
    if index is not None:
        assert f"points[{index}]" in str(e.value)


def test_a_span_whose_length_overflows_names_the_callers_way_point():
    # Finite coordinates, but the span's squared length overflows f64: the
    # tube and through modes refuse it by the caller's index (after the merge
    # of [2] into [1]); a path without a tolerance plans it (its lengths are
    # computed scaled).
    pts = [[0, 0], [1, 0], [1, 0], [1e300, 1e300], [0, 1]]
    lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
    for kw in ({"tolerance": 0.1}, {"through": True}):
        with pytest.raises(ValueError) as e, warnings.catch_warnings():
            warnings.simplefilter("ignore", jp.JerkplanWarning)
            jp.plan_path(pts, lim, **kw)
        assert e.value.field == "points" and e.value.index == 3, kw
        assert "points[3] is too far" in str(e.value)
        assert "the span's length overflows f64" in str(e.value)
    path, _ = plan_quietly(pts, lim)
    assert np.isfinite(path.duration) and path.duration > 1e300


@st.composite
def repeated_polylines(draw):
    """2-D polylines of 2 to 5 grid points, each given 1 to 3 times in a row."""
    n = draw(st.integers(2, 5))
    cells = st.tuples(st.integers(-3, 3), st.integers(-3, 3))
    points = draw(st.lists(cells, min_size=n, max_size=n))
    times = draw(st.lists(st.integers(1, 3), min_size=n, max_size=n))
    return [p for p, k in zip(points, times) for _ in range(k)]


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(given_points=repeated_polylines())
def test_random_repeats_are_merged(given_points):
    pts = np.asarray(given_points, dtype=float) * 0.5
    lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
    path, messages = plan_quietly(pts, lim, shape="constant-jerk", tolerance=0.05)
    keep = [0] + [i for i in range(1, len(pts)) if (pts[i] != pts[i - 1]).any()]
    merged = [i for i in range(len(pts)) if i not in keep]
    assert path.source_indices.tolist() == keep and path.merged_waypoints == merged
    np.testing.assert_array_equal(path.waypoints, pts[keep])
    assert len(messages) == (1 if merged else 0)
    if len(keep) == 1:
        assert path.duration == 0.0 and messages[0].startswith("all")
        return
    if merged:
        assert str(merged[:5])[1:-1] in messages[0]
    # The plan of the distinct points, bit for bit; inside the tube, at rest
    # at the ends. (The limits are test_random_paths_in_every_dimension's:
    # grid points bring collinear chains, on which constant-jerk exceeds
    # amax, merged or not: test_collinear_chain_keeps_amax.)
    direct = jp.plan_path(pts[keep], lim, shape="constant-jerk", tolerance=0.05)
    assert path.duration == direct.duration
    np.testing.assert_array_equal(path.corner_deviations, direct.corner_deviations)
    s = path.sample(path.duration / 2000)
    np.testing.assert_array_equal(s.p, direct.sample(path.duration / 2000).p)
    assert s.p[0].tolist() == pts[0].tolist() and s.p[-1].tolist() == pts[-1].tolist()
    assert polyline_distance(s.p, pts[keep]).max() <= 0.05 * (1 + jp.LIMIT_RELATIVE)


def test_collinear_chain_keeps_amax():
    # Found by test_random_repeats_are_merged: the corner after the
    # collinear way point was planned from the braking its line carried in,
    # outside the corner's acceleration box, and reached |a| = 2.000377.
    pts = np.array([[0, 0], [0, -0.5], [0, -1], [1, 0.5]], float)
    lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
    check(jp.plan_path(pts, lim, shape="constant-jerk", tolerance=0.05), pts, lim)


# ------------------------------------------- dense polylines (one spline)


def circle(n: int) -> np.ndarray:
    """``n`` points on the circle of radius 1, the last the first again."""
    th = 2 * np.pi * np.arange(n) / (n - 1)
    pts = np.column_stack([np.cos(th), np.sin(th)])
    pts[-1] = pts[0]
    return pts


# The circle's time-optimal along the arc (``python scripts/circle_optimum.py``,
# design §14) and the 1.10x target of issue 10.
CIRCLE_OPTIMUM = 6.9880
DENSE_LIMITS = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)


@pytest.mark.parametrize("shape", jp.SHAPES)
def test_the_513_point_circle_is_one_spline_near_its_optimum(shape):
    pts = circle(513)
    path = jp.plan_path(pts, DENSE_LIMITS, shape=shape, tolerance=1e-3)
    assert isinstance(path, jp.TubePath) and path.spline
    check(path, pts, DENSE_LIMITS)
    if shape == "constant-jerk":
        assert path.duration <= 1.10 * CIRCLE_OPTIMUM
    # Every way point is passed through at speed, in no time.
    times = path.corner_times
    assert (times[:, 0] == times[:, 1]).all() and (path.corner_reaches == 0).all()
    assert (path.corner_speeds[:, 0] == path.corner_speeds[:, 1]).all()
    assert (path.corner_speeds[10:-10] > 0.5).all()
    for t, w in zip(times[::64, 0], pts[1:-1:64]):
        p, _, _, _ = path.at(t)
        assert np.linalg.norm(p - w) <= 1e-12


def test_a_coarse_circle_keeps_its_corners():
    # 33 points: the spline through them bulges 4.7e-3 out, past 1e-3.
    pts = circle(33)[:9]
    path = jp.plan_path(pts, DENSE_LIMITS, tolerance=1e-3)
    assert not path.spline
    check(path, pts, DENSE_LIMITS)


def test_the_cli_plans_a_dense_circle(tmp_path):
    from jerkplan.cli import main

    pts = circle(129)
    src = tmp_path / "circle.json"
    import json

    src.write_text(json.dumps({
        "limits": {"vmax": 1, "amax": 2, "jmax": 10},
        "shape": "constant-jerk",
        "tolerance": 1e-3,
        "waypoints": [{"p": p.tolist()} for p in pts],
    }))  # fmt: skip
    out = tmp_path / "out.json"
    assert main(["plan", str(src), "--json", str(out)]) == 0
    doc = json.loads(out.read_text())
    assert doc["kind"] == "tube" and doc["duration"] < doc["stop_duration"]
    assert doc["spline"] is True
    kinds = [p["kind"] for p in doc["pieces"]]
    assert kinds == ["spline", "corner"] * 127 + ["spline"]
    assert max(doc["corner_deviations"]) <= 1e-3


def test_sharp_corners_split_the_spline_into_runs():
    # Three sides of a square (sharp corners at way points 60 and 120), then
    # a half circle tangent to the last side back to the start.
    corners = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    sides = [a + (b - a) * s for a, b in zip(corners, corners[1:]) for s in np.arange(60) / 60]
    th = np.pi / 2 + np.pi * np.arange(101) / 100
    pts = np.vstack([sides, np.column_stack([0.5 * np.cos(th), 0.5 + 0.5 * np.sin(th)])])
    path = jp.plan_path(pts, DENSE_LIMITS, shape="sine", tolerance=1e-3)
    assert path.spline and path.spline_segments.all()
    check(path, pts, DENSE_LIMITS)
    stopped = np.flatnonzero((path.corner_speeds == 0).all(axis=1)) + 1
    assert stopped.tolist()[:2] == [60, 120] and len(stopped) <= 4
    assert path.duration < 0.15 * path.stop_duration


@pytest.mark.parametrize("shape", jp.SHAPES)
def test_the_json_reports_each_corners_real_deviation(tmp_path, shape):
    """The CLI's JSON gives each corner's deviation as ``TubePath.corner_deviations``
    does, and that figure is the real largest distance (design §14): about
    200,000 samples of the path, refined by a golden section around the
    largest, find the same to 1e-12 relative."""
    import json

    from jerkplan.cli import main

    pts = np.array([[0, 0], [1, 0], [1, 1]], float)
    src = tmp_path / "corner.json"
    src.write_text(json.dumps({
        "limits": {"vmax": 1, "amax": 2, "jmax": 10},
        "shape": shape,
        "tolerance": 0.05,
        "waypoints": [{"p": p.tolist()} for p in pts],
    }))  # fmt: skip
    out = tmp_path / "out.json"
    assert main(["plan", str(src), "--json", str(out)]) == 0
    doc = json.loads(out.read_text())
    path = jp.plan_path(pts, jp.Limits(1, 2, 10), shape=shape, tolerance=0.05)
    assert doc["corner_deviations"] == path.corner_deviations.tolist()
    assert doc["corner_deviation_bounds"] == path.corner_deviation_bounds.tolist()
    s = path.sample(path.duration / 200_000)
    dist = polyline_distance(s.p, pts)
    k = int(np.argmax(dist))
    lo, hi = s.t[max(k - 1, 0)], s.t[min(k + 1, len(s.t) - 1)]

    def at(t: float) -> float:
        return float(polyline_distance(path.at(t)[0][None, :], pts)[0])

    best, golden = float(dist[k]), (5**0.5 - 1) / 2
    for _ in range(80):
        m1, m2 = hi - golden * (hi - lo), lo + golden * (hi - lo)
        f1, f2 = at(m1), at(m2)
        best = max(best, f1, f2)
        lo, hi = (m1, hi) if f1 < f2 else (lo, m2)
    reported = max(doc["corner_deviations"])
    assert reported > 0 and abs(reported - best) <= 1e-12 * best
    assert reported <= max(doc["corner_deviation_bounds"]) <= 0.05


def test_a_lines_overshoot_is_reported_per_segment(tmp_path):
    """At a reversal ``sine`` stops and each line leaves rest moving back a
    little, past the way point (design §3): ``segment_deviations`` (and the
    JSON's) report that overshoot exactly, as dense sampling of the path
    refined around its bump finds it, to 1e-12 relative."""
    import json

    from jerkplan.cli import main

    pts = np.array([[0, 0], [1, 0], [0, 0]], float)
    path = jp.plan_path(pts, jp.Limits(1, 2, 10), shape="sine", tolerance=0.1)
    assert path.corner_deviations.tolist() == [0.0]
    s = path.sample(path.duration / 200_000)
    dist = polyline_distance(s.p, pts)
    k = int(np.argmax(dist))
    lo, hi = s.t[max(k - 1, 0)], s.t[min(k + 1, len(s.t) - 1)]
    best, golden = float(dist[k]), (5**0.5 - 1) / 2
    for _ in range(80):
        m1, m2 = hi - golden * (hi - lo), lo + golden * (hi - lo)
        f1, f2 = (float(polyline_distance(path.at(t)[0][None, :], pts)[0]) for t in (m1, m2))
        best = max(best, f1, f2)
        lo, hi = (m1, hi) if f1 < f2 else (lo, m2)
    reported = float(path.segment_deviations.max())
    assert path.segment_deviations.shape == (2,)
    assert best > 0 and abs(reported - best) <= 1e-12 * best
    src = tmp_path / "back.json"
    src.write_text(json.dumps({
        "limits": {"vmax": 1, "amax": 2, "jmax": 10},
        "shape": "sine",
        "tolerance": 0.1,
        "waypoints": [{"p": p.tolist()} for p in pts],
    }))  # fmt: skip
    out = tmp_path / "out.json"
    assert main(["plan", str(src), "--json", str(out)]) == 0
    doc = json.loads(out.read_text())
    assert doc["segment_deviations"] == path.segment_deviations.tolist()


@pytest.mark.parametrize("limits", [NORM, AXES], ids=["norm", "per-axis"])
def test_corners_report_their_exit_reach_and_turn_acceleration(limits):
    """``corner_exit_reaches`` (design §14: the exit reach, at least the
    entry reach) and ``corner_turn_accelerations`` (a corner of turning
    acceleration's acceleration across the turn at its middle instant, the
    core's ``TubePiece::turn_acceleration``; 0 elsewhere), checked against
    the sampled motion on the thesis path at δ = 1, constant-jerk."""
    path = jp.plan_path(THESIS, limits, shape="constant-jerk", tolerance=1.0)
    reach, exits = path.corner_reaches, path.corner_exit_reaches
    turns = path.corner_turn_accelerations
    assert exits.shape == turns.shape == (3,)
    assert (exits >= reach).all() and (exits[reach > 0] > 0).all()
    pts = np.asarray(THESIS, dtype=float)
    turning = 0
    for k, ((t0, t1), mu) in enumerate(zip(path.corner_times, turns)):
        if mu == 0.0:
            continue
        turning += 1
        u1, u2 = pts[k + 1] - pts[k], pts[k + 2] - pts[k + 1]
        u1, u2 = u1 / np.linalg.norm(u1), u2 / np.linalg.norm(u2)
        lat = (u2 - u1) / np.linalg.norm(u2 - u1)
        _, _, a, _ = path.at(0.5 * (t0 + t1))
        assert abs(float(a @ lat) - mu) <= 1e-9 * mu
    assert turning >= 1
    # The CLI's trajectory (its JSON) carries both.
    from jerkplan.trajectory import TubeTrajectory

    traj = TubeTrajectory(path, limits)
    assert (traj.corner_exit_reaches == exits).all()
    assert (traj.corner_turn_accelerations == turns).all()
