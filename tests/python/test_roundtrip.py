"""CSV and JSON outputs read back to exactly what the core computed."""

from __future__ import annotations

import json

import numpy as np
import pytest

import jerkplan as jp
from jerkplan.io import csv_header, load_request, read_csv, read_json, write_csv, write_json
from jerkplan.plan import plan
from jerkplan.trajectory import SegmentTrajectory


@pytest.fixture
def traj(lim51):
    seg = jp.plan_segment(-3.25, 47.0, v1=12.5, v2=0.0, limits=lim51, shape="sine")
    return SegmentTrajectory(seg, source="test")


def test_csv_round_trip_is_exact(tmp_path, traj):
    path = tmp_path / "s.csv"
    dt = 0.0007
    rows = write_csv(path, traj, dt, progress=False)
    back = read_csv(path)
    s = traj.segment.sample(dt)
    assert list(back) == ["t", "p0", "v0", "a0", "j0"] == csv_header(1)
    assert rows == len(s) == len(back["t"])
    for name, column in (("t", s.t), ("p0", s.p), ("v0", s.v), ("a0", s.a), ("j0", s.j)):
        np.testing.assert_array_equal(back[name], column)  # full precision: bit for bit
    assert back["t"][-1] == traj.duration


def test_csv_header_n_d():
    assert csv_header(2) == ["t", "p0", "p1", "v0", "v1", "a0", "a1", "j0", "j1"]


def test_csv_small_chunks(tmp_path, traj):
    path = tmp_path / "s.csv"
    write_csv(path, traj, 0.01, progress=False, chunk=7)
    np.testing.assert_array_equal(read_csv(path)["p0"], traj.segment.sample(0.01).p)


def test_json_round_trip(tmp_path, traj):
    path = tmp_path / "t.json"
    write_json(path, traj)
    doc = read_json(path)
    seg = traj.segment
    assert doc["duration"] == seg.duration
    assert doc["shape"] == "sine" and doc["case"] == seg.case and doc["dimension"] == 1
    assert doc["limits"] == {"vmax": 444.5, "amax": 2540.0, "jmax": 79760.0}
    assert [(p["kind"], p["start"], p["end"]) for p in doc["pieces"]] == [
        (p.kind, p.start, p.end) for p in seg.pieces
    ]
    assert doc["pieces"][0]["coefficients"] == list(seg.pieces[0].coefficients)
    cp = doc["control_points"]
    got = np.column_stack([cp["t"], np.asarray(cp["p"])[:, 0], np.asarray(cp["v"])[:, 0],
                           np.asarray(cp["a"])[:, 0]])  # fmt: skip
    np.testing.assert_array_equal(got, seg.control_points)
    json.loads(path.read_text())  # strict JSON: no NaN tokens


def test_example_files_plan(examples):
    cases = {
        "01-reaches-amax-and-vmax.yaml": "reaches-amax-and-vmax",
        "02-reaches-amax-only.yaml": "reaches-amax",
        "03-reaches-neither.yaml": "reaches-neither",
    }
    for name, case in cases.items():
        t = plan(load_request(examples / name))
        assert t.case == case, name


def test_examples_match_the_demo(examples):
    from jerkplan import demo

    for i, c in enumerate(demo.CASES_5_1, start=1):
        (path,) = examples.glob(f"0{i}-*.yaml")
        req = load_request(path)
        lim = req.limits
        assert (lim.vmax, lim.amax, lim.jmax) == tuple(demo.LIMITS_5_1.values())
        assert [w.p[0] for w in req.waypoints] == [0.0, c.distance]
    req = load_request(examples / "04-path-5.2.yaml")
    assert tuple(w.p for w in req.waypoints) == demo.WAYPOINTS_5_2
    lim = req.limits
    assert (lim.vmax, lim.amax, lim.jmax) == tuple(demo.LIMITS_5_2.values())
    assert req.tightness == demo.TIGHTNESS_5_2
    # The tolerance example: the same way points and limits, δ = 5.
    req = load_request(examples / "07-tolerance-5.2.yaml")
    assert tuple(w.p for w in req.waypoints) == demo.WAYPOINTS_5_2
    assert (req.limits.vmax, req.limits.amax, req.limits.jmax) == tuple(demo.LIMITS_5_2.values())
    assert (req.tolerance, req.tightness) == (5.0, None)


def test_atomic_write_leaves_nothing_on_error(tmp_path):
    from jerkplan.io import atomic_write

    target = tmp_path / "x.txt"
    target.write_text("keep")
    with pytest.raises(RuntimeError), atomic_write(target) as f:
        f.write("partial")
        raise RuntimeError("boom")
    assert target.read_text() == "keep"
    assert [p.name for p in tmp_path.iterdir()] == ["x.txt"]


@pytest.fixture
def path_traj():
    from jerkplan.trajectory import PathTrajectory

    h = 0.5**0.5
    path = jp.plan_path(
        [[0, 0, 0], [1.5, 0, 0.25], [1.5, 1, 0], [0, 1, 1]],
        jp.AxisLimits([1, 2, 1.5], [5, 5, 8], [50, 40, 60]),
        tightness=[0, 0.3, 0.1, 0],
        speeds=[None, 0.8, None, None],
        shape="smooth",
        orientations=[[1, 0, 0, 0], [h, 0, 0, h], [h, h, 0, 0], [1, 0, 0, 0]],
        angular_limits=jp.Limits(2, 4, 20),
    )
    return PathTrajectory(path, source="test")


def test_path_csv_round_trip_is_exact(tmp_path, path_traj):
    path = tmp_path / "p.csv"
    dt = 0.0013
    rows = write_csv(path, path_traj, dt, progress=False)
    back = read_csv(path)
    s = path_traj.path.sample(dt)
    assert list(back) == csv_header(3, oriented=True)
    assert list(back)[-7:] == ["q0", "q1", "q2", "q3", "w0", "w1", "w2"]
    assert rows == len(s) == len(back["t"])
    np.testing.assert_array_equal(back["t"], s.t)
    for name, table in (("p", s.p), ("v", s.v), ("a", s.a), ("j", s.j), ("w", s.w)):
        for k in range(table.shape[1]):
            np.testing.assert_array_equal(back[f"{name}{k}"], table[:, k])
    for k in range(4):
        np.testing.assert_array_equal(back[f"q{k}"], s.q[:, k])


def test_path_json_round_trip(tmp_path, path_traj):
    out = tmp_path / "p.json"
    write_json(out, path_traj)
    doc = read_json(out)
    p = path_traj.path
    assert doc["kind"] == "path" and doc["dimension"] == 3 and doc["case"] is None
    assert doc["duration"] == p.duration and doc["shape"] == "smooth"
    assert doc["axis_limits"] == {"vmax": [1.0, 2.0, 1.5], "amax": [5.0, 5.0, 8.0],
                                  "jmax": [50.0, 40.0, 60.0]}  # fmt: skip
    assert doc["angular_limits"] == {"vmax": 2.0, "amax": 4.0, "jmax": 20.0}
    assert [(q["kind"], q["waypoint"], q["start"], q["end"]) for q in doc["pieces"]] == [
        (q.kind, q.waypoint, q.start, q.end) for q in p.pieces
    ]
    assert doc["effective_tightness"] == p.effective_tightness.tolist()
    assert doc["waypoint_speeds"] == p.waypoint_speeds.tolist()
    assert doc["waypoints"] == p.waypoints.tolist()
    # The control points are the states where the pieces meet.
    cp = doc["control_points"]
    assert cp["t"] == [0.0, *(q.end for q in p.pieces)]
    for k, t in enumerate(cp["t"]):
        assert cp["p"][k] == p.at(t)[0].tolist()
    json.loads(out.read_text())  # strict JSON


def test_path_example_plans(examples):
    t = plan(load_request(examples / "04-path-5.2.yaml"))
    assert t.kind == "path" and [p.kind for p in t.pieces].count("blend") == 3
