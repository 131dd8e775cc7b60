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
        "limits: {vmax: 1, amax: 2, jmax: 3}\nwaypoints: [{p: 0, v: 2}, {p: 10}]\n",
        ".yaml",
        ["waypoints[0].v", "v1 = 2.0 exceeds"],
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


def test_infeasible_says_what_is_reachable(tmp_path, cli):
    src = write(tmp_path, "limits: {vmax: 444.5, amax: 2540, jmax: 79760}\n"
                "waypoints: [{p: 0}, {p: 1, v: 400}]\n")  # fmt: skip
    line = assert_one_line_error(cli("plan", str(src)), str(src), "waypoints[1].v", status=1)
    assert "infeasible" in line and "reachable end speed is" in line


@pytest.mark.parametrize(
    "waypoints",
    ["[{p: 0}, {p: 1}, {p: 2}]", "[{p: [0, 0]}, {p: [1, 1]}]"],
    ids=["1-D-three-points", "2-D"],
)
def test_paths_not_available_yet(tmp_path, cli, waypoints):
    src = write(tmp_path, f"limits: {{vmax: 1, amax: 2, jmax: 3}}\nwaypoints: {waypoints}\n")
    assert_one_line_error(
        cli("plan", str(src)),
        str(src),
        "paths through more than two way points are not available yet",
        status=1,
    )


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
    assert_one_line_error(r, "--dt", "MAX_SAMPLES", status=2)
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
