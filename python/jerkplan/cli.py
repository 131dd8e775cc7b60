"""The ``jerkplan`` command line.

Errors are one line on stderr (``jerkplan: FILE: FIELD: what is wrong``) and a
non-zero exit status, never a traceback: 2 for bad input (files, arguments),
1 for a request that cannot be planned or an output that cannot be written.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
from collections.abc import Sequence
from pathlib import Path

from jerkplan import __version__
from jerkplan.io import InputError, load_request, write_csv, write_json
from jerkplan.plan import plan
from jerkplan.plot import PLOT_FORMATS
from jerkplan.progress import Steps

EXIT_OK = 0
EXIT_FAILED = 1
EXIT_BAD_INPUT = 2

MAIN_HELP = """\
Jerk-bounded trajectories (Macfarlane & Croft) from an input file, and the
thesis's figures.

examples:
  jerkplan demo --out figures
  jerkplan plan examples/01-reaches-amax-and-vmax.yaml --csv out.csv --plot out.png
  jerkplan plan examples/04-path-5.2.yaml --json path.json --plot path.png
"""

PLAN_HELP = """\
Plans the trajectory an input file describes and writes its samples (CSV),
its pieces and control points (JSON) and a plot (PNG, SVG or PDF). Without an
output option it prints a summary.

input file (YAML or JSON):
  limits: {vmax: 444.5, amax: 2540, jmax: 79760}   # limits on the norms, or:
  # axis_limits: {vmax: [1, 2], amax: [5, 5], jmax: [50, 20]}  # one per axis
  shape: sine                  # optional: sine (default), smooth, constant-jerk
  tightness: 10                # optional default for interior way points (paths)
  duration: 2.0                # optional (segments): end exactly then, or at the
                               # next duration the shape can end at
  waypoints:                   # at least two
    - {p: 0, v: 0}             # 1-D: p a number, v an optional velocity
    - {p: 300}
  # A 1-D file with two way points is a segment; anything else is a path:
  # p a list (all of one length), optional `speed` (absolute, units/s) and
  # `tightness` at interior way points, optional `q: [w, x, y, z]` at every
  # way point with top-level `angular_limits: {vmax: .., amax: .., jmax: ..}`
  # (radians).
  # through: true              # optional: exactly through every way point, free
  #                            # between them (design §12); limits or
  #                            # axis_limits, no tightness, speed, v, a, q or
  #                            # duration; repeats merged as for paths
  # tolerance: 5               # optional: never farther than 5 from the
  #                            # polyline (design §14); limits or axis_limits,
  #                            # no tightness, speed, v, a, q, duration or
  #                            # through: true

outputs:
  CSV   header t,p0..,v0..,a0..,j0.. (plus q0..q3,w0..w2 with orientations),
        one row per sample at t = k*period and the final instant, floats in full
        (round-trip) precision
  JSON  duration, shape, case, limits, pieces (kind, start, end) and the
        control points (for a path: the states where its pieces meet), and
        for paths the way points, effective tightness and way-point speeds
        (through: true: way-point times and velocities, and the duration
        stopping at every way point would take; tolerance: the tolerance,
        corner_deviations, corner_deviation_bounds, corner_reaches,
        corner_exit_reaches, corner_turn_accelerations, corner_speeds,
        segment_deviations and that duration)
  plot  p, v, a, j against t (for a path per axis, with |v|, |a|, |j| against
        norm limits); for a 2-D or 3-D path also the path itself, lines and
        blends in different colours
  Output files are written completely or not at all.

example:
  jerkplan plan examples/01-reaches-amax-and-vmax.yaml --period 0.001 \\
      --csv case1.csv --json case1.json --plot case1.png
"""

DEMO_HELP = """\
Writes the thesis's chapter 5 figures as PNG files: the three §5.1 cases
(reaches amax and vmax / amax only / neither; vmax 444.5 mm/s, amax 2540
mm/s², jmax 79760 mm/s³), each with the three shapes side by side, and the
§5.2 path (tightness 10, with the tightness-0 polyline for comparison).

example:
  jerkplan demo --out jerkplan-demo
"""


class UsageError(Exception):
    """A bad command-line argument (exit status 2)."""


def _positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be finite, got {text!r}")
    if not value > 0.0:
        raise argparse.ArgumentTypeError(f"must be positive, got {text!r}")
    return value


class _Parser(argparse.ArgumentParser):
    """argparse, with its errors as one line and exit status 2."""

    def error(self, message: str):  # type: ignore[override]
        raise UsageError(f"{self.prog}: {message} (see --help)")


def build_parser() -> argparse.ArgumentParser:
    fmt = argparse.RawDescriptionHelpFormatter
    parser = _Parser(prog="jerkplan", description=MAIN_HELP, formatter_class=fmt)
    parser.add_argument("--version", action="version", version=f"jerkplan {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True

    p = sub.add_parser(
        "plan",
        help="plan a trajectory from a YAML or JSON file",
        description=PLAN_HELP,
        formatter_class=fmt,
    )
    p.add_argument("input", metavar="INPUT", help="input file, .yaml, .yml or .json")
    p.add_argument(
        "--period",
        "--dt",
        dest="period",
        type=_positive_float,
        default=0.001,
        metavar="SECONDS",
        help="sampling period of the CSV (default 0.001; --dt is the old name)",
    )
    p.add_argument("--csv", metavar="OUT.csv", help="write the samples as CSV")
    p.add_argument("--json", metavar="OUT.json", help="write pieces and control points as JSON")
    p.add_argument("--plot", metavar="OUT.png|.svg|.pdf", help="write a plot of p, v, a, j")
    p.add_argument(
        "--no-progress",
        action="store_true",
        help="never show progress (the CSV's bar, the plot's steps; stderr, a terminal only)",
    )

    d = sub.add_parser(
        "demo",
        help="write the thesis's figures as PNG files",
        description=DEMO_HELP,
        formatter_class=fmt,
    )
    d.add_argument(
        "--out", metavar="DIR", default="jerkplan-demo", help="folder (default ./jerkplan-demo)"
    )
    d.add_argument("--no-progress", action="store_true", help="never show a progress bar")
    return parser


def _check_output(path: str | None, option: str, suffixes: Sequence[str] | None = None) -> None:
    if path is None:
        return
    if suffixes is not None:
        suffix = Path(path).suffix.lower()
        if suffix not in suffixes:
            raise UsageError(
                f"{option} {path}: unsupported format '{suffix}' (use {', '.join(suffixes)})"
            )
    parent = Path(path).parent
    if not parent.is_dir():
        raise UsageError(f"{option} {path}: the folder '{parent}' does not exist")
    if Path(path).is_dir():
        raise UsageError(f"{option} {path}: is a folder, not a file")


def cmd_plan(args: argparse.Namespace) -> int:
    # Outputs are checked before the (possibly long) work starts.
    _check_output(args.csv, "--csv")
    _check_output(args.json, "--json")
    _check_output(args.plot, "--plot", tuple(PLOT_FORMATS))
    progress = not args.no_progress
    # Reading and planning tens of thousands of way points takes seconds:
    # said on stderr once it runs longer than STEPS_DELAY (a terminal only).
    with Steps(args.input, 2, enable=progress) as steps:
        steps.step("reading")
        request = load_request(args.input)
        steps.step(f"planning {len(request.waypoints):,} way points")
        traj = plan(request)
    n = traj.sample_count(args.period)
    print(f"{args.input}: {traj.summary()}")
    if args.csv:
        try:
            rows = write_csv(args.csv, traj, args.period, progress=progress)
        except ValueError as e:
            # The core's message names the period and says the count and the cap.
            raise UsageError(f"--period: {e}") from None
        print(f"wrote {args.csv} ({rows} samples at period = {args.period!r} s)")
    elif n > 0:
        print(f"{n} samples at period = {args.period!r} s (write them with --csv)")
    if args.json:
        write_json(args.json, traj)
        print(f"wrote {args.json}")
    if args.plot:
        from jerkplan.plot import write_plot

        write_plot(traj, args.plot, progress=progress)
        print(f"wrote {args.plot}")
    return EXIT_OK


def cmd_demo(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from jerkplan.demo import run_demo

    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out {args.out}: exists and is not a folder")
    written = run_demo(out, progress=not args.no_progress, say=tqdm.write)
    print(f"{len(written)} figures in {out.resolve()}")
    return EXIT_OK


def _fail(message: str, status: int) -> int:
    print(f"jerkplan: {message}", file=sys.stderr)
    return status


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``jerkplan`` console script; returns the exit status."""
    try:
        try:
            args = build_parser().parse_args(argv)
        except SystemExit as e:  # --help, --version
            return int(e.code or 0)
        return cmd_plan(args) if args.command == "plan" else cmd_demo(args)
    except UsageError as e:
        return _fail(str(e).removeprefix("jerkplan: "), EXIT_BAD_INPUT)
    except InputError as e:
        from jerkplan._jerkplan import InfeasibleError

        status = EXIT_FAILED if isinstance(e.__cause__, InfeasibleError) else EXIT_BAD_INPUT
        return _fail(str(e), status)
    except OSError as e:
        where = e.filename or ""
        return _fail(f"{where}: cannot write: {e.strerror or e}", EXIT_FAILED)
    except KeyboardInterrupt:
        return _fail("interrupted", 130)
    except Exception as e:  # never a traceback for users; JERKPLAN_DEBUG=1 shows it
        if os.environ.get("JERKPLAN_DEBUG"):
            raise
        return _fail(f"internal error: {type(e).__name__}: {e} (JERKPLAN_DEBUG=1 shows more)", 70)


if __name__ == "__main__":
    sys.exit(main())
