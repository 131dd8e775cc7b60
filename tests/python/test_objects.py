"""Issue 11, items 4 and 6: one ValueError for numbers beyond a double,
limits in the planner's range, repeated way points merged, changed values
warned about, pickling and copying, no negative zero in outputs, plots."""

from __future__ import annotations

import contextlib
import copy
import pickle
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import jerkplan as jp
from jerkplan.plot import AXIS_COLOURS, axis_style, envelope

HUGE = 10**400
LIM = jp.Limits(vmax=1.0, amax=5.0, jmax=50.0)


@contextlib.contextmanager
def quiet():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", jp.JerkplanWarning)
        yield


@pytest.mark.parametrize(
    ("call", "field"),
    [
        (lambda: jp.Limits(HUGE, 1, 1), "vmax"),
        (lambda: jp.Limits(1, 1, jmax=HUGE), "jmax"),
        (lambda: jp.AxisLimits([1, HUGE], [1, 1], [1, 1]), "vmax"),
        (lambda: jp.plan_segment(HUGE, 1, limits=LIM), "p1"),
        (lambda: jp.plan_segment(0, 1, v2=-HUGE, limits=LIM), "v2"),
        (lambda: jp.plan_segment(0, 1, limits=LIM).at(HUGE), "t"),
        (lambda: jp.plan_segment(0, 1, limits=LIM).sample(HUGE), "period"),
        (lambda: jp.plan_path([[0, 0], [1, HUGE]], LIM), "points"),
        (lambda: jp.plan_path([0, HUGE], LIM), "points"),
        (lambda: jp.plan_path([[0, 0], [1, 1]], LIM, tightness=HUGE), "tightness"),
        (lambda: jp.plan_path([[0, 0], [1, 1], [2, 0]], LIM, tightness=[0, HUGE, 0]), "tightness"),
        (lambda: jp.plan_path([[0, 0], [1, 1]], LIM, speeds=[0, HUGE]), "speeds"),
        (lambda: jp.plan_path([[0, 0], [1, 1]], LIM).at(HUGE), "t"),
        (lambda: jp.Stream(LIM, HUGE, start=[0]), "period"),
        (lambda: jp.Stream(LIM, 0.01, start=[HUGE]), "start"),
        (lambda: jp.Stream(LIM, 0.01, start=[0], capacity=HUGE), "capacity"),
        (lambda: jp.Stream(LIM, 0.01, start=[0], tightness=HUGE), "tightness"),
        (lambda: jp.Stream(LIM, 0.01, start=[0]).push([HUGE]), "point"),
        (lambda: jp.Stream(LIM, 0.01, start=[0]).push([1], speed=HUGE), "speed"),
        (lambda: jp.Stream(LIM, 0.01, start=[0]).push([1], tightness=HUGE), "tightness"),
        (lambda: jp.Stream(LIM, 0.01, start=[0]).take(HUGE), "n"),
    ],
)
def test_a_number_beyond_a_double_is_one_value_error_naming_the_argument(call, field):
    with pytest.raises(ValueError) as e:
        call()
    assert not isinstance(e.value, OverflowError)
    assert e.value.field == field
    assert str(e.value).startswith(field)
    assert "out of range" in str(e.value)


def test_text_is_still_a_type_error_naming_the_argument():
    with pytest.raises(TypeError, match="p1 must be a number, got str"):
        jp.plan_segment("a", 1, limits=LIM)


def test_limits_outside_the_planners_range_are_refused_naming_the_limit():
    with pytest.raises(ValueError) as e:
        jp.Limits(1, 2, jmax=1e150)
    assert e.value.field == "jmax"
    assert str(e.value).startswith("jmax = 1e150 is outside the range")
    # The upper end quoted is cbrt(1e100 * amax**2): jmax**3/amax**2 <= 1e100.
    top = float(str(e.value).split(", ")[-1].split("]")[0])
    assert top == pytest.approx((1e100 * 4) ** (1 / 3), rel=1e-12)
    # Just inside it plans.
    lim = jp.Limits(1, 2, jmax=top * 0.999)
    assert jp.plan_segment(0, 1, limits=lim).duration > 0


def test_repeated_way_points_are_merged_and_reported():
    pts = [[0, 0], [1, 0], [1, 0], [1, 0], [1, 1]]
    with pytest.warns(jp.JerkplanWarning, match=r"points \[2, 3\] repeat"):
        path = jp.plan_path(pts, LIM, tightness=0.1, speeds=[None, 0.5, 0.2, None, None])
    assert path.merged_waypoints == [2, 3]
    assert path.source_indices.tolist() == [0, 1, 4]
    assert path.speeds.tolist() == [0.0, 0.2, 0.0]  # the lowest of the run
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        same = jp.plan_path([[0, 0], [1, 0], [1, 1]], LIM, tightness=0.1, speeds=[None, 0.2, None])
    assert path.duration == same.duration
    assert np.array_equal(path.sample(0.01).p, same.sample(0.01).p)


@pytest.mark.parametrize("oriented", [False, True])
def test_all_equal_way_points_plan_a_path_at_rest(oriented):
    extra = {"orientations": [[0, 0, 0, 2]] * 3, "angular_limits": LIM} if oriented else {}
    with pytest.warns(jp.JerkplanWarning, match=r"^all 3 way points are equal"):
        path = jp.plan_path([[1, 2]] * 3, LIM, speeds=[None, 0.5, None], **extra)
    assert path.duration == 0.0 and path.pieces == []
    assert path.merged_waypoints == [1, 2] and path.source_indices.tolist() == [0]
    assert path.waypoints.tolist() == [[1.0, 2.0]] and path.speeds.tolist() == [0.0]
    for t in (-1.0, 0.0, 2.0):
        p, v, a, j = path.at(t)
        assert p.tolist() == [1.0, 2.0] and not (v.any() or a.any() or j.any())
    s = path.sample(0.01)
    assert len(s) == 1 and s.p.tolist() == [[1.0, 2.0]]
    if oriented:
        assert path.orientation_at(0.0)[0].tolist() == [0.0, 0.0, 0.0, 1.0]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        back = pickle.loads(pickle.dumps(path))
    assert back.waypoints.tolist() == [[1.0, 2.0]] and back.duration == 0.0
    # Like a segment from p to p.
    assert jp.plan_segment(1, 1, limits=LIM).duration == 0.0


def test_axis_limits_outside_the_planners_range_name_the_axis():
    with pytest.raises(ValueError) as e:
        jp.AxisLimits(vmax=[1, 1], amax=[2, 2], jmax=[20, 1e150])
    assert (e.value.field, e.value.index) == ("jmax", 1)
    assert str(e.value).startswith("jmax[1] = 1e150 is outside the range")
    # The same range as Limits for that axis.
    with pytest.raises(ValueError) as one:
        jp.Limits(1, 2, 1e150)
    assert str(e.value).split("[")[2].split("]")[0] == str(one.value).split("[")[1].split("]")[0]


def test_long_index_lists_in_warnings_are_shortened():
    pts = np.repeat(np.cumsum(np.random.default_rng(3).uniform(-1, 1, (200, 2)), axis=0), 2, axis=0)
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        path = jp.plan_path(pts, LIM, tightness=50.0)
    messages = [str(x.message) for x in w]
    assert messages[0].startswith("200 points (the first 5: [1, 3, 5, 7, 9], ...) repeat")
    assert any(m.startswith("tightness clamped at 198 way points (the first 5") for m in messages)
    assert all(len(m) < 300 for m in messages)
    assert path.merged_waypoints == list(range(1, 400, 2))


def test_a_repeat_with_another_orientation_is_still_refused():
    q = [[1, 0, 0, 0], [1, 0, 0, 0], [0, 0, 0, 1]]
    with pytest.raises(ValueError, match=r"points\[2\] repeats points\[1\]"):
        jp.plan_path([[0], [1], [1]], LIM, orientations=q, angular_limits=LIM)


def test_errors_after_a_merge_name_the_callers_index():
    with quiet(), pytest.raises(ValueError, match=r"tightness\[3\]") as e:
        jp.plan_path([[0, 0], [0, 0], [1, 0], [1, 1]], LIM, tightness=[0, 0, 0, -1])
    assert e.value.index == 3


def test_end_speeds_and_clamped_tightness_are_warned_and_exposed():
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        path = jp.plan_path([[0, 0], [1, 0], [1, 1]], LIM, tightness=5.0, speeds=[0.3, None, 0.4])
    messages = [str(x.message) for x in w if issubclass(x.category, jp.JerkplanWarning)]
    assert any(m.startswith("speeds[0] = 0.3 is ignored") for m in messages)
    assert any(m.startswith("speeds[2] = 0.4 is ignored") for m in messages)
    assert any(m.startswith("tightness clamped at way points [1]") for m in messages)
    assert issubclass(jp.JerkplanWarning, UserWarning)
    assert path.speeds.tolist() == [0.0, np.inf, 0.0]
    assert path.tightness.tolist() == [0.0, 5.0, 0.0]
    assert 0 < path.effective_tightness[1] <= 0.5
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # nothing changed: no warning
        jp.plan_path([[0, 0], [1, 0], [1, 1]], LIM, tightness=0.1, speeds=[None, 0.4, 0])


def _same_segment(a, b):
    assert np.array_equal(a.control_points, b.control_points)
    assert [p.coefficients for p in a.pieces] == [p.coefficients for p in b.pieces]
    sa, sb = a.sample(0.001), b.sample(0.001)
    for k in "tpvaj":
        assert np.array_equal(getattr(sa, k), getattr(sb, k))


@pytest.mark.parametrize(
    "clone", [lambda x: pickle.loads(pickle.dumps(x)), copy.copy, copy.deepcopy]
)
def test_segments_and_paths_pickle_and_copy_bit_identically(clone):
    seg = jp.plan_segment(0.5, -3.0, v1=-0.2, limits=LIM, shape="smooth")
    _same_segment(seg, clone(seg))
    pts = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [1, 1, 1]]
    axis = jp.AxisLimits([1, 2, 3], [5, 5, 5], [50, 40, 30])
    q = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 0]]
    for path in (
        jp.plan_path(pts, LIM, tightness=0.2, speeds=[None, 0.3, None, None]),
        jp.plan_path(pts, axis, tightness=[0, 0.1, 0.3, 0], shape="constant-jerk"),
        jp.plan_path(pts, LIM, orientations=q, angular_limits=jp.Limits(2, 10, 100)),
    ):
        again = clone(path)
        assert again.duration == path.duration
        assert np.array_equal(again.effective_tightness, path.effective_tightness)
        sa, sb = path.sample(0.003), again.sample(0.003)
        for k in ("t", "p", "v", "a", "j", "q", "w"):
            x, y = getattr(sa, k), getattr(sb, k)
            assert (x is None and y is None) or np.array_equal(x, y)


def test_a_pickled_path_does_not_warn_again():
    with quiet():
        path = jp.plan_path([[0, 0], [0, 0], [1, 0]], LIM, speeds=[1, None, None])
    data = pickle.dumps(path)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        again = pickle.loads(data)
    assert again.merged_waypoints == [1]


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), oriented=st.booleans(), steps=st.integers(0, 40))
def test_a_restored_stream_resumes_bit_identically(seed, oriented, steps):
    rng = np.random.default_rng(seed)
    kw = {}
    if oriented:
        kw = {"start_orientation": [1, 0, 0, 0], "angular_limits": jp.Limits(2, 10, 100)}
    s = jp.Stream(LIM, 0.001, start=[0.0, 0.0, 0.0], tightness=0.05, capacity=4, **kw)

    def drive_push(point, speed=None):
        q = rng.normal(size=4) if oriented else None
        return s.push(point, speed=speed, orientation=q)

    for _ in range(steps):
        r = rng.uniform()
        if r < 0.3:
            with contextlib.suppress(jp.WindowFullError, jp.StoppingError):
                drive_push(rng.uniform(-1, 1, size=3), speed=rng.choice([None, 0.5]))
        elif r < 0.35:
            s.stop()
        else:
            s.take(int(rng.integers(0, 400)))
    restored = [pickle.loads(pickle.dumps(s)), copy.copy(s), copy.deepcopy(s)]
    assert all(r.time == s.time and r.status == s.status for r in restored)
    expected = s.take(3000)
    for r in restored:
        got = r.take(3000)
        for k in ("t", "p", "v", "a", "j", "status", "q", "w", "dw", "ddw"):
            x, y = getattr(expected, k), getattr(got, k)
            assert (x is None and y is None) or np.array_equal(x, y), k


def test_a_copy_is_independent():
    s = jp.Stream(LIM, 0.01, start=[0.0])
    c = copy.copy(s)
    s.push([1.0])
    assert c.push([-1.0]) == "from-rest"
    assert s.take(1000, until_done=True).p[-1].tolist() == [1.0]
    assert c.take(1000, until_done=True).p[-1].tolist() == [-1.0]


def test_no_negative_zero_in_outputs():
    # A move towards negative p ends at rest with v, a computed as -0.0.
    seg = jp.plan_segment(1.0, -1.0, limits=LIM)
    s = seg.sample(0.001)
    for x in (s.p, s.v, s.a, s.j, seg.control_points, np.array(seg.at(seg.duration))):
        assert not np.any((x == 0) & np.signbit(x))
    path = jp.plan_path([[0, 0], [-1, 0], [-1, -1]], LIM, tightness=0.1)
    ps = path.sample(0.001)
    for x in (ps.p, ps.v, ps.a, ps.j, *path.at(path.duration)):
        assert not np.any((x == 0) & np.signbit(x))
    st_ = jp.Stream(LIM, 0.001, start=[0.0, 0.0])
    st_.push([-1.0, -1.0])
    out = st_.take(10_000, until_done=True)
    sp = st_.next()
    for x in (out.p, out.v, out.a, out.j, sp.v, sp.a):
        assert not np.any((x == 0) & np.signbit(x))


def test_axis_styles_differ_for_forty_axes_and_repeat_after():
    styles = [axis_style(AXIS_COLOURS, k) for k in range(40)]
    assert len(set(styles)) == 40
    assert len(AXIS_COLOURS) == 10


def test_the_envelope_keeps_every_peak():
    rng = np.random.default_rng(3)
    t = np.linspace(0.0, 1.0, 1_000_003)
    y = rng.normal(size=(t.size, 2))
    y[123_457, 0] = 50.0  # a one-sample spike
    te, ye = envelope(t, y, columns=500)
    assert te.shape == (1000, 2) and ye.shape == (1000, 2)
    assert ye[:, 0].max() == 50.0
    assert ye.min(axis=0).tolist() == y.min(axis=0).tolist()
    assert ye.max(axis=0).tolist() == y.max(axis=0).tolist()
    assert np.all(np.diff(te[:, 0]) >= 0)  # in time order
    short = np.arange(10.0)
    assert envelope(short, short)[1] is short


def test_path_plot_labels_way_points_from_zero():
    from jerkplan.plot import trajectory_figure
    from jerkplan.trajectory import PathTrajectory

    path = jp.plan_path([[0, 0], [1, 0], [1, 1]], LIM, tightness=0.1)
    fig = trajectory_figure(PathTrajectory(path, "t"))
    texts = [t.get_text() for ax in fig.axes for t in ax.texts]
    assert {"p0", "p1", "p2"} <= set(texts)
    assert "p3" not in texts
