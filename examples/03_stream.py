"""Example 03 (Python): the thesis §5.2 path streamed to a 1 kHz controller,
with the way points arriving late. Mirrored by ``examples/c/03_stream.cpp``.

A simulated control loop asks the stream for one set-point per millisecond.
The way points (10, 10), (2, 80), (100, 100), (150, 50), (100, 10) are not
known in advance: each is pushed only when the arm is within ``lead``
seconds of the end of the motion known so far (default 0.05 s; the first
argument overrides it). With 50 ms left the arm is already in its last
deceleration, so it stops at each way point before going on; with a lead of
a second or so the pushes come in time to blend.

vmax 259 mm/s, amax 890 mm/s², jmax 8900 mm/s³ on the norms, tightness
10 mm. Prints a summary: set-points, push outcomes, the worst ratios to the
limits, the final position. Exits 1 if a set-point exceeds a limit by more
than 1e-9 relative or the arm does not end at rest at (100, 10)::

    python3 examples/03_stream.py          # lead 0.05 s
    python3 examples/03_stream.py 1.0      # in time to blend
"""

from __future__ import annotations

import argparse
import math
from collections import Counter

import numpy as np

import jerkplan as jp

POINTS = [[10.0, 10.0], [2.0, 80.0], [100.0, 100.0], [150.0, 50.0], [100.0, 10.0]]
VMAX, AMAX, JMAX = 259.0, 890.0, 8900.0
PERIOD = 0.001  # 1 kHz
SLACK = 1.0 + 1e-9  # design §7: limits hold to 1e-9 relative


def lead_seconds(text: str) -> float:
    x = float(text)
    if not math.isfinite(x) or x < 0:
        raise argparse.ArgumentTypeError(f"lead must be finite and >= 0, got {text}")
    return x


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("lead", nargs="?", type=lead_seconds, default=0.05, help="seconds")
    lead = parser.parse_args(argv).lead

    limits = jp.Limits(vmax=VMAX, amax=AMAX, jmax=JMAX)
    stream = jp.Stream(limits, PERIOD, start=POINTS[0], capacity=8, tightness=10.0)
    outcomes: Counter[str] = Counter()
    worst = np.zeros(3)  # |v|/vmax, |a|/amax, |j|/jmax
    to_send = POINTS[1:]
    setpoints = 0
    # The controller: one set-point per tick; an hour of ticks at most.
    for _ in range(3_600_000):
        if to_send and stream.time_to_end <= lead:
            outcomes[stream.push(to_send.pop(0))] += 1
        sp = stream.next()
        setpoints += 1
        ratio = np.array([np.linalg.norm(x) for x in (sp.v, sp.a, sp.j)]) / (VMAX, AMAX, JMAX)
        # fmax keeps a NaN visible: it fails the check below.
        worst = np.where(np.isnan(ratio), np.nan, np.fmax(worst, ratio))
        if not to_send and sp.status == "done":
            break

    at_rest = (
        sp.status == "done" and sp.p.tolist() == POINTS[-1] and not sp.v.any() and not sp.a.any()
    )
    within = bool((worst <= SLACK).all())
    print(f"03_stream: lead {lead:g} s, {setpoints} set-points ({sp.t:.3f} s)")
    print("pushes: " + ", ".join(f"{n} {name}" for name, n in sorted(outcomes.items())))
    print(
        f"worst |v|/vmax {worst[0]:.9f}, |a|/amax {worst[1]:.9f}, |j|/jmax {worst[2]:.9f}"
        + ("" if within else "  EXCEEDS A LIMIT")
    )
    print(f"final ({sp.p[0]:.9g}, {sp.p[1]:.9g})" + (" at rest" if at_rest else " NOT AT REST"))
    return 0 if within and at_rest else 1


if __name__ == "__main__":
    raise SystemExit(main())
