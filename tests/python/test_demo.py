"""``jerkplan demo`` in a temporary folder writes valid PNGs (the §5.1 cases
and the §5.2 path) and prints the §5.2 durations; the plots of n-D
trajectories."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib import image

import jerkplan as jp
from jerkplan import demo
from jerkplan.trajectory import ControlPoints, PieceSpan, SampleTable, Trajectory

PNG = b"\x89PNG\r\n\x1a\n"


def test_demo_writes_pngs(tmp_path, cli):
    out = tmp_path / "figs"
    r = cli("demo", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted([*(c.file for c in demo.CASES_5_1), "5.2-path.png"])
    blended, polyline = demo.path_durations()
    assert blended < polyline
    assert f"{blended:.4f} s with tightness 10, {polyline:.4f} s with tightness 0" in r.stdout
    for name in names:
        path = out / name
        assert path.read_bytes()[:8] == PNG
        pixels = image.imread(path)
        assert pixels.shape[0] > 800 and pixels.shape[1] > 1000
        assert pixels.std() > 0.05  # not blank
        assert str(path) in r.stdout  # it says where it wrote them


def test_demo_default_folder(tmp_path, cli):
    r = cli("demo", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert len(list((tmp_path / "jerkplan-demo").glob("*.png"))) >= 3


def test_demo_out_is_a_file(tmp_path, cli):
    f = tmp_path / "file"
    f.write_text("")
    r = cli("demo", "--out", str(f))
    assert r.returncode == 2 and "not a folder" in r.stderr


def test_demo_cases_hit_their_case():
    lim = jp.Limits(**demo.LIMITS_5_1)
    for c in demo.CASES_5_1:
        for shape in jp.SHAPES:
            assert jp.plan_segment(0, c.distance, limits=lim, shape=shape).case == c.case


class FakePath(Trajectory):
    """A 2-D stand-in for the core's future paths: two lines and a blend."""

    kind = "path"
    dimension = 2
    shape = "sine"
    case = None
    source = "fake"

    def __init__(self):
        self.limits = jp.Limits(259, 890, 8900)
        self.duration = 3.0
        self.waypoints = [(0.0, 0.0), (100.0, 0.0), (100.0, 100.0)]
        self.pieces = [PieceSpan("line", 0, 1), PieceSpan("blend", 1, 2),
                       PieceSpan("line", 2, 3)]  # fmt: skip
        t = np.array([0.0, 1.0, 2.0, 3.0])
        p = np.array([[0, 0], [90, 0], [100, 10], [100, 100.0]])
        self.control_points = ControlPoints(t, p, np.zeros_like(p), np.zeros_like(p))

    def sample(self, dt):
        t = np.append(np.arange(0, self.duration, dt), self.duration)
        s = np.clip(t / self.duration, 0, 1)
        p = np.column_stack([100 * np.minimum(2 * s, 1), 100 * np.maximum(2 * s - 1, 0)])
        z = np.zeros_like(p)
        return SampleTable(t, p, z, z, z)

    def sample_count(self, dt):
        return len(self.sample(dt).t)


@pytest.mark.parametrize("suffix", [".png", ".svg"])
def test_path_figure_draws(tmp_path, suffix):
    from jerkplan.plot import save_figure, trajectory_figure

    fig = trajectory_figure(FakePath(), units="mm")
    colours = {line.get_color() for line in fig.axes[-1].get_lines()}
    assert {"#1f77b4", "#ff7f0e"} <= colours  # line and blend differ
    save_figure(fig, tmp_path / f"path{suffix}")
    assert (tmp_path / f"path{suffix}").stat().st_size > 1000


def test_path_figure_colours_pieces_and_compares():
    said: list[str] = []
    fig = demo.path_figure(say=said.append)
    path_ax = fig.axes[4]
    colours = {line.get_color() for line in path_ax.get_lines()}
    assert {"#1f77b4", "#ff7f0e", "#8c8c8c"} <= colours  # line, blend, polyline
    labels = path_ax.get_legend_handles_labels()[1]
    assert "line" in labels and "blend" in labels and "way points" in labels
    assert len(said) == 1 and "tightness 0" in said[0]


@pytest.mark.parametrize("dim", [1, 2, 3, 6])
@pytest.mark.parametrize("per_axis", [False, True])
def test_plots_of_real_paths(tmp_path, dim, per_axis):
    from jerkplan.plot import save_figure, trajectory_figure
    from jerkplan.trajectory import PathTrajectory

    rng = np.random.default_rng(dim)
    pts = rng.uniform(-10, 10, size=(4, dim))
    lim = jp.AxisLimits([5] * dim, [20] * dim, [200] * dim) if per_axis else jp.Limits(5, 20, 200)
    traj = PathTrajectory(jp.plan_path(pts, lim, tightness=1.0), source="random")
    assert len(traj.control_points) == len(traj.pieces) + 1
    fig = trajectory_figure(traj, units="m")
    assert len(fig.axes) >= (5 if dim in (2, 3) else 4)
    save_figure(fig, tmp_path / "p.png")
    assert (tmp_path / "p.png").read_bytes()[:8] == PNG
