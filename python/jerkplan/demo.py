"""``jerkplan demo``: the thesis's chapter 5 figures.

§5.1: three point-to-point moves under vmax = 444.5 mm/s, amax = 2540 mm/s²,
jmax = 79760 mm/s³, one figure per case with the three shapes side by side.
§5.2: the 2-D path through five way points with tightness 10, straight parts
and blends in different colours, beside the tightness-0 polyline (which stops
at every way point) for comparison. The same requests are in the
repository's ``examples/`` folder.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

from jerkplan._jerkplan import SHAPES, Limits, plan_segment
from jerkplan.io import Request, Waypoint
from jerkplan.plan import plan_path_request
from jerkplan.plot import save_figure, shapes_figure, trajectory_figure
from jerkplan.progress import bar
from jerkplan.trajectory import PathTrajectory, SegmentTrajectory

DEFAULT_OUT = "jerkplan-demo"

#: Thesis §5.1 limits (mm, s).
LIMITS_5_1 = {"vmax": 444.5, "amax": 2540.0, "jmax": 79760.0}


@dataclass(frozen=True)
class Case51:
    """One §5.1 move from rest to rest, and the case it must hit."""

    file: str
    title: str
    distance: float
    case: str


CASES_5_1 = (
    # Reaching amax from rest takes a velocity change of amax²·c/jmax
    # (127 mm/s for sine), reaching vmax then 100 mm for both ramps (sine).
    Case51(
        "5.1-case1-reaches-amax-and-vmax.png",
        "reaches amax and vmax",
        300.0,
        "reaches-amax-and-vmax",
    ),
    Case51("5.1-case2-reaches-amax-only.png", "reaches amax, not vmax", 50.0, "reaches-amax"),
    Case51(
        "5.1-case3-reaches-neither.png", "reaches neither amax nor vmax", 3.0, "reaches-neither"
    ),
)

#: Thesis §5.2 path (mm, s).
LIMITS_5_2 = {"vmax": 259.0, "amax": 890.0, "jmax": 8900.0}
WAYPOINTS_5_2 = ((10.0, 10.0), (2.0, 80.0), (100.0, 100.0), (150.0, 50.0), (100.0, 10.0))
TIGHTNESS_5_2 = 10.0
PATH_FILE = "5.2-path.png"


def case_figure(case: Case51):
    lim = Limits(**LIMITS_5_1)
    trajs = [
        SegmentTrajectory(plan_segment(0.0, case.distance, limits=lim, shape=shape))
        for shape in SHAPES
    ]
    title = (
        f"Thesis §5.1, {case.title}: 0 → {case.distance:g} mm from rest to rest "
        f"(vmax {lim.vmax:g} mm/s, amax {lim.amax:g} mm/s², jmax {lim.jmax:g} mm/s³)"
    )
    return shapes_figure(trajs, title, units="mm")


def path_request() -> Request:
    """The §5.2 request, as the input file ``examples/04-path-5.2.yaml`` states it."""
    return Request(
        source="thesis §5.2",
        limits=Limits(**LIMITS_5_2),
        shape="sine",
        waypoints=tuple(Waypoint(p) for p in WAYPOINTS_5_2),
        tightness=TIGHTNESS_5_2,
    )


def path_trajectories() -> tuple[PathTrajectory, PathTrajectory]:
    """The §5.2 path with tightness 10, and with tightness 0 (the polyline)."""
    request = path_request()
    blended = plan_path_request(request)
    polyline = plan_path_request(replace(request, tightness=0.0))
    return blended, polyline


def path_durations() -> tuple[float, float]:
    """Durations of the §5.2 path with tightness 10 and with tightness 0."""
    blended, polyline = path_trajectories()
    return blended.duration, polyline.duration


def path_figure(say: Callable[[str], None] | None = None):
    """The §5.2 figure: the path beside p, v, a, j (blends shaded), with the
    tightness-0 polyline drawn for comparison; ``say`` gets both durations."""
    blended, polyline = path_trajectories()
    if say is not None:
        say(
            f"§5.2 path: {blended.duration:.4f} s with tightness {TIGHTNESS_5_2:g}, "
            f"{polyline.duration:.4f} s with tightness 0 (stopping at every way point)"
        )
    lim = blended.limits
    title = (
        f"Thesis §5.2: path through five way points, tightness {TIGHTNESS_5_2:g} mm, "
        f"sine shape: {blended.duration:.3f} s (tightness 0: {polyline.duration:.3f} s)\n"
        f"vmax {lim.vmax:g} mm/s, amax {lim.amax:g} mm/s², jmax {lim.jmax:g} mm/s³ "
        f"on the norms"
    )
    # The demo's own bar counts the figures: no second progress line.
    return trajectory_figure(blended, title=title, units="mm", compare=polyline, progress=False)


def run_demo(
    out_dir: str | Path = DEFAULT_OUT,
    progress: bool = True,
    say: Callable[[str], None] = print,
) -> list[Path]:
    """Writes the figures into ``out_dir`` (created if needed); returns their paths."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    jobs: list[tuple[str, Callable[[], object]]] = [
        (c.file, lambda c=c: case_figure(c)) for c in CASES_5_1
    ]
    jobs.append((PATH_FILE, lambda: path_figure(say)))
    written: list[Path] = []
    with bar(total=len(jobs), desc="demo figures", unit="figure", enable=progress) as pb:
        for name, make in jobs:
            target = out / name
            save_figure(make(), target, progress=False)
            written.append(target)
            say(f"wrote {target}")
            pb.update(1)
    return written
