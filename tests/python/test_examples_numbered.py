"""The numbered Python examples (``examples/0N_*.py``, mirrored in Rust and
C++) run as scripts: exit code 0 and the numbers the library gives."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

import jerkplan as jp

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def run(name: str, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, str(EXAMPLES / name), *args],
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_every_numbered_example_is_tested():
    assert sorted(p.name for p in EXAMPLES.glob("[0-9][0-9]_*.py")) == [
        "01_segment.py",
        "02_path.py",
        "03_stream.py",
        "05_iiwa.py",
        "06_through.py",
    ]


def test_01_segment():
    r = run("01_segment.py")
    assert r.returncode == 0, r.stderr
    seg = jp.plan_segment(0.0, 300.0, limits=jp.Limits(444.5, 2540.0, 79760.0))
    lines = r.stdout.splitlines()
    assert lines[0] == "case: reaches-amax-and-vmax"
    assert lines[1] == f"duration: {seg.duration:.9f} s"
    assert lines[3] == "control points (8):"
    rows = [[float(x) for x in line.split()] for line in lines[5:]]
    assert len(rows) == 8
    assert rows[-1] == [round(seg.duration, 9), 300.0, 0.0, 0.0]
    assert rows == [[round(x, 9) for x in cp] for cp in seg.control_points.tolist()]


def test_02_path():
    r = run("02_path.py")
    assert r.returncode == 0, r.stderr
    pts = [[10, 10], [2, 80], [100, 100], [150, 50], [100, 10]]
    lim = jp.Limits(259.0, 890.0, 8900.0)
    d10 = jp.plan_path(pts, lim, tightness=10.0).duration
    d0 = jp.plan_path(pts, lim, tightness=0.0).duration
    assert d10 < d0
    assert f"tightness 10: duration {d10:.9f} s" in r.stdout
    assert f"tightness 0:  duration {d0:.9f} s" in r.stdout
    assert r.stdout.count("  blend ") == 3 and r.stdout.count("  line ") == 4


@pytest.mark.parametrize(
    ("lead", "pushes"),
    [
        ([], "pushes: 1 from-rest, 3 stops-at-previous-decelerating"),
        (
            ["1.0"],
            "pushes: 3 blended, 1 from-rest",
        ),
    ],
)
def test_03_stream(lead, pushes):
    r = run("03_stream.py", *lead)
    assert r.returncode == 0, r.stdout + r.stderr
    assert pushes in r.stdout
    assert "final (100, 10) at rest" in r.stdout
    assert "EXCEEDS" not in r.stdout
    worst = r.stdout.split("worst ")[1].split("\n")[0]
    ratios = [float(part.split()[-1]) for part in worst.split(", ")]
    # Blending every corner (lead 1 s, issue 8) the arm peaks at 0.76 vmax
    # on these short lines, as the offline path does.
    assert len(ratios) == 3 and all(0.7 < x <= 1.0 + 1e-9 for x in ratios)


def test_03_stream_refuses_a_bad_lead():
    r = run("03_stream.py", "--", "-1")
    assert r.returncode == 2 and "lead must be finite and >= 0" in r.stderr


def test_05_iiwa_small_and_headless():
    pytest.importorskip("pybullet")
    r = run("05_iiwa.py", "--scale", "0.2", "--switch", "0.3")
    assert r.returncode == 0, r.stdout + r.stderr
    out = r.stdout
    assert out.startswith("7 joints from kuka_iiwa/model.urdf:")
    assert "motion 2: -> second, sync time" in out
    assert "within the URDF position range: True; ends exactly on second: True" in out
    error = float(out.split("tracking error: max ")[1].split()[0])
    # A small motion tracked by pybullet's position control (0.005 rad here).
    assert 0.0 < error < 0.05


def test_06_through():
    r = run("06_through.py")
    assert r.returncode == 0, r.stderr
    pts = [[10, 10], [2, 80], [100, 100], [150, 50], [100, 10]]
    lim = jp.Limits(vmax=259.0, amax=890.0, jmax=8900.0)
    path = jp.plan_path(pts, lim, shape="constant-jerk", through=True)
    lines = r.stdout.splitlines()
    assert lines[0] == (
        f"duration {path.duration:.6f} s (stopping at every way point {path.stop_duration:.6f} s)"
    )
    assert len(lines) == 7 and lines[3].startswith(
        f"  way point 2 at {path.waypoint_times[2]:.6f} s"
    )
    assert lines[-1].startswith("streamed: ") and "at rest at (100, 10)" in lines[-1]
