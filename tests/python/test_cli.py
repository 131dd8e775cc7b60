"""The command line as a subprocess: outputs, and every bad-input class with
one line on stderr naming the file, the field and what is wrong."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import pytest

GOOD = """\
limits: {vmax: 444.5, amax: 2540, jmax: 79760}
shape: sine
waypoints:
  - {p: 0, v: 0}
  - {p: 300}
"""


def write(tmp_path: Path, text: str, name: str = "in.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def assert_one_line_error(result, *needles: str, status: int | None = None) -> str:
    assert result.returncode != 0, result.stdout
    if status is not None:
        assert result.returncode == status
    err = result.stderr
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    for needle in needles:
        assert needle in lines[0], lines[0]
    return lines[0]


def test_plan_writes_all_outputs(tmp_path, cli, examples):
    src = examples / "01-reaches-amax-and-vmax.yaml"
    out = {k: tmp_path / f"out.{k}" for k in ("csv", "json", "png")}
    r = cli("plan", str(src), "--dt", "0.001", "--csv", str(out["csv"]),
            "--json", str(out["json"]), "--plot", str(out["png"]))  # fmt: skip
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""
    assert "reaches-amax-and-vmax" in r.stdout
    for path in out.values():
        assert path.stat().st_size > 0
    assert out["png"].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert out["csv"].read_text().splitlines()[0] == "t,p0,v0,a0,j0"
    doc = json.loads(out["json"].read_text())
    assert doc["duration"] > 0 and doc["case"] == "reaches-amax-and-vmax"
    # No temporary files left behind.
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.csv", "out.json", "out.png"]


@pytest.mark.parametrize("suffix", [".svg", ".pdf"])
def test_plot_formats(tmp_path, cli, examples, suffix):
    out = tmp_path / f"p{suffix}"
    r = cli("plan", str(examples / "02-reaches-amax-only.yaml"), "--plot", str(out))
    assert r.returncode == 0, r.stderr
    head = out.read_bytes()[:5]
    assert head == (b"%PDF-" if suffix == ".pdf" else head)
    if suffix == ".svg":
        assert b"<svg" in out.read_bytes()[:2000]


def test_json_input(tmp_path, cli):
    src = write(tmp_path, json.dumps({
        "limits": {"vmax": 1, "amax": 2, "jmax": 10},
        "shape": "constant-jerk",
        "waypoints": [{"p": 1}, {"p": -2, "v": -0.5}],
    }), "in.json")  # fmt: skip
    r = cli("plan", str(src), "--csv", str(tmp_path / "o.csv"))
    assert r.returncode == 0, r.stderr


def test_console_script_help():
    exe = shutil.which("jerkplan")
    if exe is None:
        pytest.skip("the jerkplan console script is not on PATH")
    for args in (["--help"], ["plan", "--help"], ["demo", "--help"]):
        r = subprocess.run([exe, *args], capture_output=True, text=True, timeout=60)
        assert r.returncode == 0
        assert "example" in r.stdout


def test_version(cli):
    r = cli("--version")
    assert r.returncode == 0 and r.stdout.startswith("jerkplan ")


# (file text, suffix, what the one-line error must contain)
BAD_FILES = {
    "malformed-yaml": ("limits: {vmax: 1\nwaypoints: [", ".yaml", ["malformed YAML", "line"]),
    "malformed-json": ('{"limits": {"vmax": 1,}', ".json", ["malformed JSON", "line 1"]),
    "not-a-mapping": ("- 1\n- 2\n", ".yaml", ["expected a mapping"]),
    "missing-limits": ("waypoints: [{p: 0}, {p: 1}]\n", ".yaml", ["limits", "missing"]),
    "missing-limit": (
        "limits: {vmax: 1, amax: 2}\nwaypoints: [{p: 0}, {p: 1}]\n",
        ".yaml",
        ["limits.jmax", "missing"],
    ),
    "non-numeric-limit": (
        "limits: {vmax: fast, amax: 2, jmax: 3}\nwaypoints: [{p: 0}, {p: 1}]\n",
        ".yaml",
        ["limits.vmax", "must be a number", "'fast'"],
    ),
    "boolean-limit": (
        "limits: {vmax: yes, amax: 2, jmax: 3}\nwaypoints: [{p: 0}, {p: 1}]\n",
        ".yaml",
        ["limits.vmax", "must be a number"],
    ),
    "negative-limit": (
        "limits: {vmax: 1, amax: -2, jmax: 3}\nwaypoints: [{p: 0}, {p: 1}]\n",
        ".yaml",
        ["limits.amax", "must be positive", "-2.0"],
    ),
    "nan-limit": (
        "limits: {vmax: .nan, amax: 2, jmax: 3}\nwaypoints: [{p: 0}, {p: 1}]\n",
        ".yaml",
        ["limits.vmax", "finite", "nan"],
    ),
    "nan-json": (
        '{"limits": {"vmax": 1, "amax": 2, "jmax": 3}, "waypoints": [{"p": NaN}, {"p": 1}]}',
        ".json",
        ["waypoints[0].p", "finite", "nan"],
    ),
    "infinite-position": (
        "limits: {vmax: 1, amax: 2, jmax: 3}\nwaypoints: [{p: 0}, {p: .inf}]\n",
        ".yaml",
        ["waypoints[1].p", "finite", "inf"],
    ),
    "one-waypoint": (
        "limits: {vmax: 1, amax: 2, jmax: 3}\nwaypoints: [{p: 0}]\n",
        ".yaml",
        ["waypoints", "at least two", "got 1"],
    ),
    "no-waypoints": (
        "limits: {vmax: 1, amax: 2, jmax: 3}\n",
        ".yaml",
        ["waypoints", "missing"],
    ),
    "mixed-dimensions": (
        "limits: {vmax: 1, amax: 2, jmax: 3}\nwaypoints: [{p: [0, 0]}, {p: [1, 2, 3]}]\n",
        ".yaml",
        ["waypoints[1].p", "mixed dimensions", "3 coordinates", "2 coordinates"],
    ),
    "number-and-list": (
        "limits: {vmax: 1, amax: 2, jmax: 3}\nwaypoints: [{p: 0}, {p: [1, 2]}]\n",
        ".yaml",
        ["waypoints[1].p", "mixed dimensions"],
    ),
    "non-numeric-coordinate": (
        "limits: {vmax: 1, amax: 2, jmax: 3}\nwaypoints: [{p: [0, 0]}, {p: [1, x]}]\n",
        ".yaml",
        ["waypoints[1].p[1]", "must be a number"],
    ),
    "unknown-shape": (
        "limits: {vmax: 1, amax: 2, jmax: 3}\nshape: cubic\nwaypoints: [{p: 0}, {p: 1}]\n",
        ".yaml",
        ["shape", "must be one of", "'cubic'"],
    ),
    "unknown-key": (
        "limits: {vmax: 1, amax: 2, jmax: 3}\nwaypionts: [{p: 0}, {p: 1}]\n",
        ".yaml",
        ["waypionts", "unknown key"],
    ),
    "speed-at-end": (
        "limits: {vmax: 1, amax: 2, jmax: 3}\nwaypoints: [{p: [0, 0], speed: 1}, {p: [1, 1]}]\n",
        ".yaml",
        ["waypoints[0].speed", "interior"],
    ),
    "speed-above-limit": (
        "limits: {vmax: 1, amax: 2, jmax: 3}\nwaypoints: [{p: 0}, {p: 10, v: 2}]\n",
        ".yaml",
        ["waypoints[1].v", "v2 = 2.0 exceeds"],
    ),
    "start-acceleration-not-first": (
        "limits: {vmax: 1, amax: 2, jmax: 3}\nwaypoints: [{p: 0}, {p: 10, a: 1}]\n",
        ".yaml",
        ["waypoints[1].a", "first of two way points"],
    ),
    "empty-file": ("", ".yaml", ["expected a mapping", "nothing"]),
    "wrong-suffix": (GOOD, ".txt", ["unsupported file type '.txt'"]),
}


@pytest.mark.parametrize("name", BAD_FILES)
def test_bad_input_files(tmp_path, cli, name):
    text, suffix, needles = BAD_FILES[name]
    src = write(tmp_path, text, f"bad{suffix}")
    out = tmp_path / "out.csv"
    r = cli("plan", str(src), "--csv", str(out))
    assert_one_line_error(r, str(src), *needles, status=2)
    assert not out.exists()


def test_missing_file(tmp_path, cli):
    src = tmp_path / "nope.yaml"
    assert_one_line_error(cli("plan", str(src)), str(src), "no such file", status=2)


def test_any_start_state_plans(tmp_path, cli):
    # Once refused (1 mm cannot reach 400 mm/s), now an overshoot and return;
    # the first way point may carry a start acceleration (design §8).
    src = write(tmp_path, "limits: {vmax: 444.5, amax: 2540, jmax: 79760}\n"
                "waypoints: [{p: 0, v: -100, a: 2000}, {p: 1, v: 400}]\n")  # fmt: skip
    out = tmp_path / "out.csv"
    r = cli("plan", str(src), "--csv", str(out))
    assert r.returncode == 0, r.stderr
    assert out.exists()


def test_segment_duration(tmp_path, cli):
    # A prescribed duration (design §9): the CSV's last row is at it, at the
    # target; below the minimum, a one-line error naming the field.
    src = write(tmp_path, "limits: {vmax: 444.5, amax: 2540, jmax: 79760}\n"
                "duration: 2.0\nwaypoints: [{p: 0, v: 100, a: 1000}, {p: 300}]\n")  # fmt: skip
    out = tmp_path / "out.csv"
    r = cli("plan", str(src), "--csv", str(out))
    assert r.returncode == 0, r.stderr
    last = out.read_text().strip().splitlines()[-1].split(",")
    assert float(last[0]) == 2.0 and float(last[1]) == 300.0
    src = write(tmp_path, "limits: {vmax: 444.5, amax: 2540, jmax: 79760}\n"
                "duration: 0.1\nwaypoints: [{p: 0}, {p: 300}]\n", "short.yaml")  # fmt: skip
    assert_one_line_error(cli("plan", str(src)), str(src), "duration", "below", status=2)
    src = write(tmp_path, "limits: {vmax: 1, amax: 1, jmax: 1}\n"
                "duration: 2.0\nwaypoints: [{p: [0, 0]}, {p: [1, 1]}]\n", "path.yaml")  # fmt: skip
    assert_one_line_error(cli("plan", str(src)), str(src), "duration", "1-D segments", status=2)


@pytest.mark.parametrize(
    ("waypoints", "dim", "pieces"),
    [
        # Collinear: the middle way point is passed through, no blend.
        ("[{p: 0}, {p: 1}, {p: 2}]", 1, 2),
        ("[{p: [0, 0]}, {p: [1, 1]}]", 2, 1),
        ("[{p: [0, 0, 0]}, {p: [1, 0, 0], speed: 0.5, tightness: 0.2}, {p: [1, 1, 1]}]", 3, 3),
    ],
    ids=["1-D-three-points", "2-D-two-points", "3-D"],
)
def test_paths_plan(tmp_path, cli, waypoints, dim, pieces):
    src = write(tmp_path, f"limits: {{vmax: 1, amax: 2, jmax: 3}}\ntightness: 0.3\n"
                f"waypoints: {waypoints}\n")  # fmt: skip
    csv, js = tmp_path / "o.csv", tmp_path / "o.json"
    r = cli("plan", str(src), "--csv", str(csv), "--json", str(js), "--dt", "0.01")
    assert r.returncode == 0, r.stderr
    assert f"path, {dim}-D" in r.stdout
    header = csv.read_text().splitlines()[0].split(",")
    assert header == ["t"] + [f"{q}{k}" for q in "pvaj" for k in range(dim)]
    doc = json.loads(js.read_text())
    assert doc["kind"] == "path" and doc["dimension"] == dim and len(doc["pieces"]) == pieces
    assert {p["kind"] for p in doc["pieces"]} <= {"line", "blend"}
    if dim == 1:
        # Collinear way points pass through without a blend or a stop: the
        # arm is moving at the middle one and at every sample in between.
        assert [p["kind"] for p in doc["pieces"]] == ["line", "line"]
        assert doc["waypoint_speeds"][0] == doc["waypoint_speeds"][2] == 0.0
        assert doc["waypoint_speeds"][1] > 0.0
        assert doc["control_points"]["v"][1] == [doc["waypoint_speeds"][1]]
        # (Away from the ends: the sine shape's quintic dips 8e-6·Δv below
        # its start speed there, Shape::velocity_overshoot.)
        v = [float(row.split(",")[2]) for row in csv.read_text().splitlines()[1:]]
        assert min(v[len(v) // 4 : 3 * len(v) // 4]) > 0.5 * doc["waypoint_speeds"][1]


def test_thesis_path_writes_all_outputs(tmp_path, cli, examples):
    out = {k: tmp_path / f"out.{k}" for k in ("csv", "json", "png")}
    r = cli("plan", str(examples / "04-path-5.2.yaml"), "--csv", str(out["csv"]),
            "--json", str(out["json"]), "--plot", str(out["png"]))  # fmt: skip
    assert r.returncode == 0, r.stderr
    assert "path, 2-D, 5 way points" in r.stdout and "3 blends" in r.stdout
    assert out["png"].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    header = out["csv"].read_text().splitlines()[0]
    assert header == "t,p0,p1,v0,v1,a0,a1,j0,j1"
    doc = json.loads(out["json"].read_text())
    assert doc["effective_tightness"] == [0.0, 10.0, 10.0, 10.0, 0.0]
    assert doc["corners"] == ["stop", "blend", "blend", "blend", "stop"]
    assert len(doc["waypoint_speeds"]) == 5 and doc["waypoints"][0] == [10.0, 10.0]
    assert [p["kind"] for p in doc["pieces"]][:2] == ["line", "blend"]
    assert doc["limits"] == {"vmax": 259.0, "amax": 890.0, "jmax": 8900.0}


def test_axis_limits_and_orientations(tmp_path, cli):
    src = write(
        tmp_path,
        """\
axis_limits: {vmax: [1, 2, 1], amax: [5, 5, 5], jmax: [50, 50, 20]}
angular_limits: {vmax: 1, amax: 2, jmax: 10}
tightness: 0.1
waypoints:
  - {p: [0, 0, 0], q: [1, 0, 0, 0]}
  - {p: [1, 0, 0], q: [0.7071067811865476, 0, 0, 0.7071067811865476]}
  - {p: [1, 1, 0], q: [0, 0, 0, 1]}
""",
    )
    csv, js, png = tmp_path / "o.csv", tmp_path / "o.json", tmp_path / "o.png"
    r = cli("plan", str(src), "--csv", str(csv), "--json", str(js), "--plot", str(png))
    assert r.returncode == 0, r.stderr
    assert "per-axis limits, with orientations" in r.stdout
    header = csv.read_text().splitlines()[0].split(",")
    assert header[-7:] == ["q0", "q1", "q2", "q3", "w0", "w1", "w2"] and len(header) == 20
    doc = json.loads(js.read_text())
    assert doc["axis_limits"]["jmax"] == [50.0, 50.0, 20.0] and "limits" not in doc
    assert doc["angular_limits"] == {"vmax": 1.0, "amax": 2.0, "jmax": 10.0}


LIM = "limits: {vmax: 1, amax: 2, jmax: 3}\n"
# (file text, what the one-line error must contain)
BAD_PATH_FILES = {
    "negative-speed": (
        LIM + "waypoints: [{p: [0, 0]}, {p: [1, 1], speed: -1}, {p: [2, 0]}]\n",
        ["waypoints[1].speed", "must be zero or positive"],
    ),
    "negative-tightness": (
        LIM + "waypoints: [{p: [0, 0]}, {p: [1, 1], tightness: -1}, {p: [2, 0]}]\n",
        ["waypoints[1].tightness", "must be zero or positive"],
    ),
    "negative-default-tightness": (
        LIM + "tightness: -2\nwaypoints: [{p: [0, 0]}, {p: [1, 1]}]\n",
        ["tightness", "must be zero or positive"],
    ),
    "v-on-a-path": (
        LIM + "waypoints: [{p: 0}, {p: 1, v: 0.5}, {p: 2}]\n",
        ["waypoints[1].v", "give a path's speed as 'speed'"],
    ),
    "both-limits": (
        LIM + "axis_limits: {vmax: [1], amax: [1], jmax: [1]}\nwaypoints: [{p: 0}, {p: 1}]\n",
        ["axis_limits", "not both"],
    ),
    "axis-limits-length": (
        "axis_limits: {vmax: [1, 1], amax: [1, 1], jmax: [1]}\n"
        "waypoints: [{p: [0, 0]}, {p: [1, 1]}]\n",
        ["axis_limits.jmax", "has 1 value, the way points have 2 coordinates"],
    ),
    "axis-limit-negative": (
        "axis_limits: {vmax: [1, -1], amax: [1, 1], jmax: [1, 1]}\n"
        "waypoints: [{p: [0, 0]}, {p: [1, 1]}]\n",
        ["axis_limits.vmax[1]", "must be positive"],
    ),
    "axis-limits-not-a-list": (
        "axis_limits: {vmax: 1, amax: [1], jmax: [1]}\nwaypoints: [{p: [0]}, {p: [1]}]\n",
        ["axis_limits.vmax", "must be a list of numbers"],
    ),
    "no-limits-at-all": (
        "waypoints: [{p: [0, 0]}, {p: [1, 1]}]\n",
        ["limits", "missing", "axis_limits"],
    ),
    "q-at-some": (
        LIM + "angular_limits: {vmax: 1, amax: 1, jmax: 1}\n"
        "waypoints: [{p: [0, 0], q: [1, 0, 0, 0]}, {p: [1, 1]}]\n",
        ["waypoints[1].q", "every way point or at none"],
    ),
    "q-zero": (
        LIM + "angular_limits: {vmax: 1, amax: 1, jmax: 1}\n"
        "waypoints: [{p: [0, 0], q: [1, 0, 0, 0]}, {p: [1, 1], q: [0, 0, 0, 0]}]\n",
        ["waypoints[1].q", "zero quaternion"],
    ),
    "q-three-numbers": (
        LIM + "angular_limits: {vmax: 1, amax: 1, jmax: 1}\n"
        "waypoints: [{p: [0, 0], q: [1, 0, 0]}, {p: [1, 1], q: [1, 0, 0, 0]}]\n",
        ["waypoints[0].q", "[w, x, y, z]"],
    ),
    "q-nan": (
        LIM + "angular_limits: {vmax: 1, amax: 1, jmax: 1}\n"
        "waypoints: [{p: [0, 0], q: [1, 0, 0, .nan]}, {p: [1, 1], q: [1, 0, 0, 0]}]\n",
        ["waypoints[0].q[3]", "finite"],
    ),
    "angular-limits-missing": (
        LIM + "waypoints: [{p: [0, 0], q: [1, 0, 0, 0]}, {p: [1, 1], q: [1, 0, 0, 0]}]\n",
        ["angular_limits", "missing"],
    ),
    "angular-limits-without-q": (
        LIM + "angular_limits: {vmax: 1, amax: 1, jmax: 1}\nwaypoints: [{p: 0}, {p: 1}]\n",
        ["angular_limits", "no way point has an orientation"],
    ),
    "angular-limit-zero": (
        LIM + "angular_limits: {vmax: 1, amax: 0, jmax: 1}\n"
        "waypoints: [{p: [0, 0], q: [1, 0, 0, 0]}, {p: [1, 1], q: [1, 0, 0, 0]}]\n",
        ["angular_limits.amax", "must be positive"],
    ),
}


@pytest.mark.parametrize("name", BAD_PATH_FILES)
def test_bad_path_files(tmp_path, cli, name):
    text, needles = BAD_PATH_FILES[name]
    src = write(tmp_path, text)
    out = tmp_path / "out.csv"
    r = cli("plan", str(src), "--csv", str(out))
    assert_one_line_error(r, str(src), *needles, status=2)
    assert not out.exists()


def test_thesis_path_example_is_valid_input(examples):
    from jerkplan.io import load_request

    req = load_request(examples / "04-path-5.2.yaml")
    assert req.dimension == 2 and len(req.waypoints) == 5 and req.tightness == 10


@pytest.mark.parametrize("dt", ["0", "-1", "nan", "inf", "abc"])
def test_bad_dt(tmp_path, cli, examples, dt):
    r = cli("plan", str(examples / "01-reaches-amax-and-vmax.yaml"), f"--dt={dt}")
    assert_one_line_error(r, "--dt", status=2)


def test_too_many_samples_keeps_existing_output(tmp_path, cli, examples):
    out = tmp_path / "out.csv"
    out.write_text("old contents\n")
    r = cli("plan", str(examples / "01-reaches-amax-and-vmax.yaml"), "--dt", "1e-12",
            "--csv", str(out))  # fmt: skip
    assert_one_line_error(r, "--period", "one call may return", status=2)
    assert out.read_text() == "old contents\n"
    assert [p.name for p in tmp_path.iterdir()] == ["out.csv"]


def test_bad_output_paths(tmp_path, cli, examples):
    src = str(examples / "01-reaches-amax-and-vmax.yaml")
    assert_one_line_error(
        cli("plan", src, "--plot", str(tmp_path / "x.jpg")), "--plot", "'.jpg'", status=2
    )
    assert_one_line_error(
        cli("plan", src, "--csv", str(tmp_path / "no" / "x.csv")), "does not exist", status=2
    )


def test_unknown_command_is_one_line(cli):
    assert_one_line_error(cli("frobnicate"), "invalid choice", status=2)
    assert_one_line_error(cli("plan"), "INPUT", status=2)


@pytest.mark.parametrize(
    "text",
    [
        LIM + "waypoints: [{p: [0, 0]}, {p: [1, 1]}, {p: [1, 1]}]\n",
        LIM + "waypoints: [{p: 0}, {p: 1}, {p: 1}]\n",
    ],
)
def test_repeated_way_points_are_merged_with_a_warning(tmp_path, cli, text):
    # A legal request is planned (issue 11, item 4): the repeat is merged and
    # the JerkplanWarning says so on stderr.
    r = cli("plan", str(write(tmp_path, text)))
    assert r.returncode == 0, r.stderr
    assert "JerkplanWarning" in r.stderr and "merged" in r.stderr


def test_through_writes_all_outputs(tmp_path, cli, examples):
    """``through: true``: every way point in the CSV exactly at the time the
    JSON gives for it, faster than stopping, within the norm limits."""
    import numpy as np

    from jerkplan.io import read_csv

    out = {k: tmp_path / f"out.{k}" for k in ("csv", "json", "png")}
    src = str(examples / "06-through-5.2.yaml")
    r = cli("plan", src, "--period", "0.0005", "--csv", str(out["csv"]),
            "--json", str(out["json"]), "--plot", str(out["png"]))  # fmt: skip
    assert r.returncode == 0, r.stderr
    assert "through path, 2-D, 5 way points" in r.stdout
    assert out["png"].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    doc = json.loads(out["json"].read_text())
    assert doc["kind"] == "through" and doc["limits"] == {"vmax": 259, "amax": 890, "jmax": 8900}
    assert doc["source_indices"] == [0, 1, 2, 3, 4] and doc["merged_waypoints"] == []
    times, vel = doc["waypoint_times"], doc["waypoint_velocities"]
    assert len(times) == 5 and times[0] == 0.0 and times[-1] == doc["duration"]
    assert doc["duration"] < doc["stop_duration"]
    assert vel[0] == [0.0, 0.0] and vel[-1] == [0.0, 0.0] and any(vel[2])
    assert [p["kind"] for p in doc["pieces"]] == ["motion"] * 4
    assert [p["start"] for p in doc["pieces"]] == times[:-1]
    assert doc["control_points"]["p"] == doc["waypoints"]
    csv = read_csv(out["csv"])
    assert list(csv) == ["t", "p0", "p1", "v0", "v1", "a0", "a1", "j0", "j1"]
    assert csv["t"][-1] == doc["duration"] and [csv["p0"][-1], csv["p1"][-1]] == [100.0, 10.0]
    tol = 1 + 1e-9
    for name, bound in (("v", 259.0), ("a", 890.0), ("j", 8900.0)):
        assert np.hypot(csv[f"{name}0"], csv[f"{name}1"]).max() <= bound * tol
    # The CSV passes each interior way point: the sample nearest its time is
    # within one period's travel of it.
    for t, w in zip(times[1:-1], doc["waypoints"][1:-1]):
        i = int(np.argmin(np.abs(csv["t"] - t)))
        gap = np.hypot(csv["p0"][i] - w[0], csv["p1"][i] - w[1])
        assert gap <= 259.0 * 0.0005


AXES = "axis_limits: {vmax: [1, 1], amax: [2, 2], jmax: [10, 10]}\nthrough: true\n"
# (file text, what the one-line error must contain)
BAD_THROUGH_FILES = {
    "tightness": (
        AXES + "tightness: 1\nwaypoints: [{p: [0, 0]}, {p: [1, 1]}, {p: [2, 0]}]\n",
        ["tightness", "not used with through: true"],
    ),
    "waypoint-tightness": (
        AXES + "waypoints: [{p: [0, 0]}, {p: [1, 1], tightness: 1}, {p: [2, 0]}]\n",
        ["waypoints[1].tightness", "not used with through: true"],
    ),
    "speed": (
        AXES + "waypoints: [{p: [0, 0]}, {p: [1, 1], speed: 1}, {p: [2, 0]}]\n",
        ["waypoints[1].speed", "not used with through: true"],
    ),
    "orientations": (
        AXES + "angular_limits: {vmax: 1, amax: 1, jmax: 1}\n"
        "waypoints: [{p: [0, 0], q: [1, 0, 0, 0]}, {p: [1, 1], q: [1, 0, 0, 0]}]\n",
        ["waypoints[0].q", "no orientations"],
    ),
    "segment-velocity": (
        "axis_limits: {vmax: [1], amax: [2], jmax: [10]}\nthrough: true\n"
        "waypoints: [{p: 0, v: 0.5}, {p: 1}]\n",
        ["waypoints[0].v", "not used with through: true"],
    ),
    "duration": (
        "axis_limits: {vmax: [1], amax: [2], jmax: [10]}\nthrough: true\nduration: 3\n"
        "waypoints: [{p: 0}, {p: 1}]\n",
        ["duration", "not used with through: true"],
    ),
    "not-a-boolean": (
        "axis_limits: {vmax: [1], amax: [2], jmax: [10]}\nthrough: 'yes'\n"
        "waypoints: [{p: 0}, {p: 1}]\n",
        ["through", "must be true or false"],
    ),
    "nan-coordinate": (
        AXES + "waypoints: [{p: [0, 0]}, {p: [1, .nan]}, {p: [2, 0]}]\n",
        ["waypoints[1].p[1]", "finite"],
    ),
    # Finite, but the span's length overflows f64: named as the file's.
    "span-overflows": (
        AXES + "waypoints: [{p: [0, 0]}, {p: [1, 0]}, {p: [1, 0]}, {p: [1.0e300, 1.0e300]}]\n",
        ["waypoints[3].p", "points[3] is too far", "the span's length overflows f64"],
    ),
}


def test_a_tube_span_that_overflows_names_the_way_point(tmp_path, cli):
    text = (
        "limits: {vmax: 1, amax: 2, jmax: 10}\ntolerance: 0.1\n"
        "waypoints: [{p: [0, 0]}, {p: [1, 0]}, {p: [1.0e300, 1.0e300]}]\n"
    )
    needles = ["waypoints[2].p", "points[2] is too far", "the span's length overflows f64"]
    assert_refused(tmp_path, cli, text, needles)


def assert_refused(tmp_path, cli, text: str, needles: list[str]) -> None:
    """The file is refused with one line (exit 2) and writes nothing."""
    src = write(tmp_path, text)
    out = tmp_path / "out.csv"
    r = cli("plan", str(src), "--csv", str(out))
    assert_one_line_error(r, str(src), *needles, status=2)
    assert not out.exists()


@pytest.mark.parametrize("name", BAD_THROUGH_FILES)
def test_bad_through_files(tmp_path, cli, name):
    assert_refused(tmp_path, cli, *BAD_THROUGH_FILES[name])


def test_through_repeated_way_points_are_merged_with_a_warning(tmp_path, cli):
    """``through: true`` merges consecutive repeats as paths do (the
    JerkplanWarning on stderr names the file's indices): the same plan as the
    file without them, the JSON's way points the planned ones, with the
    file's index of each and the merged ones; the norms held in the CSV."""
    import numpy as np

    from jerkplan.io import read_csv

    head = "limits: {vmax: 1, amax: 2, jmax: 10}\nshape: constant-jerk\nthrough: true\n"
    pts = "[{p: [0, 0]}, {p: [1, 0]}, {p: [1, 0]}, {p: [1, 1]}, {p: [1, 1]}, {p: [2, 1]}]"
    a, b, c = tmp_path / "a.json", tmp_path / "b.json", tmp_path / "a.csv"
    src = write(tmp_path, head + f"waypoints: {pts}\n", "r.yaml")
    r = cli("plan", str(src), "--json", str(a), "--csv", str(c), "--period", "0.001")
    assert r.returncode == 0, r.stderr
    assert "JerkplanWarning" in r.stderr and "points [2, 4] repeat" in r.stderr
    assert "through path, 2-D, 4 way points, shape constant-jerk, norm limits" in r.stdout
    distinct = "waypoints: [{p: [0, 0]}, {p: [1, 0]}, {p: [1, 1]}, {p: [2, 1]}]\n"
    q = cli("plan", str(write(tmp_path, head + distinct, "d.yaml")), "--json", str(b))
    assert q.returncode == 0 and q.stderr == "", q.stderr
    doc, want = json.loads(a.read_text()), json.loads(b.read_text())
    assert doc["waypoints"] == want["waypoints"] == [[0, 0], [1, 0], [1, 1], [2, 1]]
    assert doc["source_indices"] == [0, 1, 3, 5] and doc["merged_waypoints"] == [2, 4]
    assert want["source_indices"] == [0, 1, 2, 3] and want["merged_waypoints"] == []
    for key in ("duration", "stop_duration", "waypoint_times", "pieces", "control_points"):
        assert doc[key] == want[key], key
    csv = read_csv(c)
    for name, bound in (("v", 1.0), ("a", 2.0), ("j", 10.0)):
        assert np.hypot(csv[f"{name}0"], csv[f"{name}1"]).max() <= bound * (1 + 1e-9)
    # The same file under per-axis limits (equal rows): not the norm plan.
    rows = "axis_limits: {vmax: [1, 1], amax: [2, 2], jmax: [10, 10]}\n"
    rows += "shape: constant-jerk\nthrough: true\n" + distinct
    e = tmp_path / "e.json"
    assert cli("plan", str(write(tmp_path, rows, "e.yaml")), "--json", str(e)).returncode == 0
    assert json.loads(e.read_text())["duration"] < want["duration"]


def test_through_all_way_points_equal_is_at_rest(tmp_path, cli):
    """All equal: one CSV row at the point, at rest, duration 0."""
    from jerkplan.io import read_csv

    text = "limits: {vmax: 1, amax: 2, jmax: 10}\nthrough: true\n"
    text += "waypoints: [{p: [1, 2]}, {p: [1, 2]}, {p: [1, 2]}]\n"
    a, c = tmp_path / "a.json", tmp_path / "a.csv"
    r = cli("plan", str(write(tmp_path, text)), "--json", str(a), "--csv", str(c))
    assert r.returncode == 0, r.stderr
    assert "all 3 way points are equal" in r.stderr
    doc = json.loads(a.read_text())
    assert doc["duration"] == 0.0 and doc["waypoints"] == [[1.0, 2.0]]
    assert doc["merged_waypoints"] == [1, 2] and doc["waypoint_times"] == [0.0]
    csv = read_csv(c)
    assert csv["t"].tolist() == [0.0] and (csv["p0"][0], csv["p1"][0]) == (1.0, 2.0)


def test_through_error_names_the_files_way_point(tmp_path, cli):
    """A bad way point after a merged repeat is named by its index in the
    file (the file check finds it first; ``plan_path``'s own mapping of the
    core's index is tested in test_through.py)."""
    text = "limits: {vmax: 1, amax: 2, jmax: 10}\nthrough: true\n"
    text += "waypoints: [{p: [0, 0]}, {p: [0, 0]}, {p: [1, 0]}, {p: [1, .inf]}]\n"
    assert_refused(tmp_path, cli, text, ["waypoints[3].p", "finite"])


def test_through_two_way_points_in_one_dimension(tmp_path, cli):
    """A 1-D file with two way points is a segment, unless ``through: true``:
    then it is one rest-to-rest motion, as long as the segment."""
    seg = "axis_limits: {vmax: [1], amax: [2], jmax: [10]}\nshape: constant-jerk\n"
    seg += "waypoints: [{p: 0}, {p: 3}]\n"
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    assert cli("plan", str(write(tmp_path, seg, "s.yaml")), "--json", str(a)).returncode == 0
    r = cli("plan", str(write(tmp_path, "through: true\n" + seg, "t.yaml")), "--json", str(b))
    assert r.returncode == 0, r.stderr
    ds, dt = json.loads(a.read_text()), json.loads(b.read_text())
    assert (ds["kind"], dt["kind"]) == ("segment", "through")
    assert dt["duration"] == pytest.approx(ds["duration"], rel=1e-12)
    assert dt["waypoint_times"] == [0.0, dt["duration"]]


def polyline_distance(points, xy):
    """Each row of ``xy``'s distance from the polyline through ``points``."""
    import numpy as np

    w = np.asarray(points, dtype=float)
    best = np.full(len(xy), np.inf)
    for a, b in zip(w[:-1], w[1:]):
        d = b - a
        s = np.clip((xy - a) @ d / (d @ d), 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(xy - a - s[:, None] * d, axis=1))
    return best


def test_tolerance_writes_all_outputs(tmp_path, cli, examples):
    """``tolerance: 5``: every CSV sample inside the tube and within the norm
    limits; each corner's JSON deviation within its bound, the bound within
    the tolerance, the samples of its time span reaching its deviation;
    faster than stopping, at rest at the last way point."""
    import numpy as np

    from jerkplan.io import read_csv

    out = {k: tmp_path / f"out.{k}" for k in ("csv", "json", "png")}
    src = str(examples / "07-tolerance-5.2.yaml")
    r = cli("plan", src, "--period", "0.0005", "--csv", str(out["csv"]),
            "--json", str(out["json"]), "--plot", str(out["png"]))  # fmt: skip
    assert r.returncode == 0, r.stderr
    assert "tube path, 2-D, 5 way points, shape sine, norm limits, tolerance 5.0" in r.stdout
    assert out["png"].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    doc = json.loads(out["json"].read_text())
    assert doc["kind"] == "tube" and doc["tolerance"] == 5.0
    assert doc["limits"] == {"vmax": 259.0, "amax": 890.0, "jmax": 8900.0}
    assert doc["duration"] < doc["stop_duration"]
    dev, bound = doc["corner_deviations"], doc["corner_deviation_bounds"]
    reach, speeds = doc["corner_reaches"], doc["corner_speeds"]
    assert len(dev) == len(bound) == len(reach) == len(speeds) == 3
    assert all(0.0 < d <= b <= 5.0 for d, b in zip(dev, bound))
    assert all(r > 0.0 for r in reach) and all(0.0 < s <= 259.0 for s in np.ravel(speeds))
    exits, turns = doc["corner_exit_reaches"], doc["corner_turn_accelerations"]
    assert len(exits) == len(turns) == 3
    assert all(e >= r > 0.0 for e, r in zip(exits, reach)) and turns == [0.0, 0.0, 0.0]  # sine
    pieces = doc["pieces"]
    assert [p["kind"] for p in pieces] == ["line", "corner"] * 3 + ["line"]
    assert [p["waypoint"] for p in pieces] == [0, 1, 1, 2, 2, 3, 3]
    assert pieces[0]["start"] == 0.0 and pieces[-1]["end"] == doc["duration"]
    assert all(a["end"] == b["start"] for a, b in zip(pieces[:-1], pieces[1:]))
    cp = doc["control_points"]
    assert cp["p"][0] == doc["waypoints"][0] and cp["p"][-1] == doc["waypoints"][-1]
    csv = read_csv(out["csv"])
    assert list(csv) == ["t", "p0", "p1", "v0", "v1", "a0", "a1", "j0", "j1"]
    assert csv["t"][-1] == doc["duration"] and [csv["p0"][-1], csv["p1"][-1]] == [100.0, 10.0]
    assert [csv["v0"][-1], csv["v1"][-1]] == [0.0, 0.0]
    xy = np.column_stack([csv["p0"], csv["p1"]])
    gap = polyline_distance(doc["waypoints"], xy)
    assert gap.max() <= 5.0 * (1 + 1e-9)
    assert np.hypot(csv["v0"], csv["v1"]).max() <= 259.0 * (1 + 1e-9)
    assert np.hypot(csv["a0"], csv["a1"]).max() <= 890.0 * (1 + 1e-9)
    for c, d, b in zip(pieces[1::2], dev, bound):
        inside = (csv["t"] >= c["start"]) & (csv["t"] <= c["end"])
        assert 0.95 * d <= gap[inside].max() <= b * (1 + 1e-9)
    # Along a line the path moves on its segment's straight line (across it:
    # round-off of 100 mm; along it, sine's retrograde start may step
    # micrometres back past the way point).
    w = np.asarray(doc["waypoints"])
    for line in pieces[::2]:
        on = (csv["t"] >= line["start"]) & (csv["t"] <= line["end"])
        a, d = w[line["waypoint"]], w[line["waypoint"] + 1] - w[line["waypoint"]]
        r = xy[on] - a
        across = np.abs(d[0] * r[:, 1] - d[1] * r[:, 0]) / np.linalg.norm(d)
        assert across.max() <= 1e-9 * 100.0


def test_tolerance_json_input_per_axis_limits(tmp_path, cli):
    """A JSON file with ``axis_limits`` and ``tolerance``: per-axis limits kept
    in the CSV, the corner within the tolerance."""
    import numpy as np

    from jerkplan.io import read_csv

    text = json.dumps(
        {
            "axis_limits": {"vmax": [1, 2], "amax": [2, 4], "jmax": [10, 10]},
            "shape": "constant-jerk",
            "tolerance": 0.05,
            "waypoints": [{"p": [0, 0]}, {"p": [1, 0]}, {"p": [1, 1]}],
        }
    )
    src = write(tmp_path, text, "in.json")
    a, c = tmp_path / "a.json", tmp_path / "a.csv"
    r = cli("plan", str(src), "--json", str(a), "--csv", str(c))
    assert r.returncode == 0, r.stderr
    assert "tube path, 2-D, 3 way points, shape constant-jerk, per-axis limits" in r.stdout
    doc = json.loads(a.read_text())
    assert doc["kind"] == "tube" and doc["axis_limits"]["vmax"] == [1.0, 2.0]
    assert doc["duration"] < doc["stop_duration"]
    assert 0.0 < doc["corner_deviations"][0] <= doc["corner_deviation_bounds"][0] <= 0.05
    csv = read_csv(c)
    for k, (vmax, amax) in enumerate([(1, 2), (2, 4)]):
        assert np.abs(csv[f"v{k}"]).max() <= vmax * (1 + 1e-9)
        assert np.abs(csv[f"a{k}"]).max() <= amax * (1 + 1e-9)
    xy = np.column_stack([csv["p0"], csv["p1"]])
    assert polyline_distance(doc["waypoints"], xy).max() <= 0.05 * (1 + 1e-9)


def test_tolerance_repeated_way_points_are_merged_with_a_warning(tmp_path, cli):
    """``tolerance:`` merges consecutive repeats as paths do (the
    JerkplanWarning on stderr names the file's indices): the same plan as the
    file without them, the JSON's way points the planned ones, with the
    file's index of each and the merged ones."""
    head = "limits: {vmax: 1, amax: 2, jmax: 10}\nshape: constant-jerk\ntolerance: 0.05\n"
    pts = "[{p: [0, 0]}, {p: [1, 0]}, {p: [1, 0]}, {p: [1, 1]}, {p: [1, 1]}, {p: [2, 1]}]"
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    r = cli("plan", str(write(tmp_path, head + f"waypoints: {pts}\n", "r.yaml")), "--json", str(a))
    assert r.returncode == 0, r.stderr
    assert "JerkplanWarning" in r.stderr and "points [2, 4] repeat" in r.stderr
    assert "tube path, 2-D, 4 way points" in r.stdout
    distinct = "waypoints: [{p: [0, 0]}, {p: [1, 0]}, {p: [1, 1]}, {p: [2, 1]}]\n"
    q = cli("plan", str(write(tmp_path, head + distinct, "d.yaml")), "--json", str(b))
    assert q.returncode == 0 and q.stderr == "", q.stderr
    doc, want = json.loads(a.read_text()), json.loads(b.read_text())
    assert doc["waypoints"] == want["waypoints"] == [[0, 0], [1, 0], [1, 1], [2, 1]]
    assert doc["source_indices"] == [0, 1, 3, 5] and doc["merged_waypoints"] == [2, 4]
    assert want["source_indices"] == [0, 1, 2, 3] and want["merged_waypoints"] == []
    for key in ("duration", "stop_duration", "corner_deviations", "pieces", "control_points"):
        assert doc[key] == want[key], key


def test_tolerance_all_way_points_equal_is_at_rest(tmp_path, cli):
    """All equal: one CSV row at the point, at rest, duration 0, as paths."""
    from jerkplan.io import read_csv

    text = "limits: {vmax: 1, amax: 2, jmax: 10}\ntolerance: 0.05\n"
    text += "waypoints: [{p: [1, 2]}, {p: [1, 2]}, {p: [1, 2]}]\n"
    a, c = tmp_path / "a.json", tmp_path / "a.csv"
    r = cli("plan", str(write(tmp_path, text)), "--json", str(a), "--csv", str(c))
    assert r.returncode == 0, r.stderr
    assert "all 3 way points are equal" in r.stderr
    doc = json.loads(a.read_text())
    assert doc["duration"] == 0.0 and doc["waypoints"] == [[1.0, 2.0]]
    assert doc["merged_waypoints"] == [1, 2] and doc["corner_deviations"] == []
    csv = read_csv(c)
    assert csv["t"].tolist() == [0.0] and (csv["p0"][0], csv["p1"][0]) == (1.0, 2.0)
    assert not any(csv[k][0] for k in ("v0", "v1", "a0", "a1", "j0", "j1"))


def test_tolerance_two_way_points_in_one_dimension(tmp_path, cli):
    """A 1-D file with two way points is a segment, unless ``tolerance`` is
    given: then a tube path of one line and no corners, as long as the
    segment."""
    seg = "limits: {vmax: 1, amax: 2, jmax: 10}\nshape: constant-jerk\n"
    seg += "waypoints: [{p: 0}, {p: 3}]\n"
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    assert cli("plan", str(write(tmp_path, seg, "s.yaml")), "--json", str(a)).returncode == 0
    r = cli("plan", str(write(tmp_path, "tolerance: 0.1\n" + seg, "t.yaml")), "--json", str(b))
    assert r.returncode == 0, r.stderr
    ds, dt = json.loads(a.read_text()), json.loads(b.read_text())
    assert (ds["kind"], dt["kind"]) == ("segment", "tube")
    assert dt["duration"] == pytest.approx(ds["duration"], rel=1e-12)
    assert [p["kind"] for p in dt["pieces"]] == ["line"]
    assert dt["corner_deviations"] == [] and dt["corner_speeds"] == []


TOL = LIM + "tolerance: 0.1\n"
TOL_POINTS = "waypoints: [{p: [0, 0]}, {p: [1, 0]}, {p: [1, 1]}]\n"
# (file text, what the one-line error must contain)
BAD_TOLERANCE_FILES = {
    "tightness": (
        TOL + "tightness: 1\n" + TOL_POINTS,
        ["tightness", "not used with tolerance"],
    ),
    "waypoint-tightness": (
        TOL + "waypoints: [{p: [0, 0]}, {p: [1, 0], tightness: 1}, {p: [1, 1]}]\n",
        ["waypoints[1].tightness", "not used with tolerance"],
    ),
    "speed": (
        TOL + "waypoints: [{p: [0, 0]}, {p: [1, 0], speed: 1}, {p: [1, 1]}]\n",
        ["waypoints[1].speed", "not used with tolerance"],
    ),
    "orientations": (
        TOL + "waypoints: [{p: [0, 0], q: [1, 0, 0, 0]}, {p: [1, 1], q: [1, 0, 0, 0]}]\n",
        ["waypoints[0].q", "no orientations"],
    ),
    "through": (
        TOL + "through: true\n" + TOL_POINTS,
        ["through", "not used with tolerance"],
    ),
    "through-per-axis": (
        "axis_limits: {vmax: [1, 1], amax: [2, 2], jmax: [10, 10]}\ntolerance: 0.1\n"
        "through: true\n" + TOL_POINTS,
        ["through", "not used with tolerance"],
    ),
    "duration": (
        TOL + "duration: 3\nwaypoints: [{p: 0}, {p: 1}]\n",
        ["duration", "not used with tolerance"],
    ),
    "segment-velocity": (
        TOL + "waypoints: [{p: 0, v: 0.5}, {p: 1}]\n",
        ["waypoints[0].v", "not used with tolerance"],
    ),
    "zero": (
        LIM + "tolerance: 0\n" + TOL_POINTS,
        ["tolerance", "must be positive"],
    ),
    "negative": (
        LIM + "tolerance: -0.5\n" + TOL_POINTS,
        ["tolerance", "must be positive"],
    ),
    "text": (
        LIM + "tolerance: '0.1'\n" + TOL_POINTS,
        ["tolerance", "must be a number"],
    ),
    "boolean": (
        LIM + "tolerance: true\n" + TOL_POINTS,
        ["tolerance", "must be a number"],
    ),
    "not-finite": (
        LIM + "tolerance: .inf\n" + TOL_POINTS,
        ["tolerance", "must be finite"],
    ),
}


@pytest.mark.parametrize("name", BAD_TOLERANCE_FILES)
def test_bad_tolerance_files(tmp_path, cli, name):
    assert_refused(tmp_path, cli, *BAD_TOLERANCE_FILES[name])
