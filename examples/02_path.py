"""Example 02 (Python): the thesis §5.2 path.

Way points (10, 10), (2, 80), (100, 100), (150, 50), (100, 10) mm under vmax
259 mm/s, amax 890 mm/s², jmax 8900 mm/s³ on the norms. Planned with
tightness 10 mm (blends around the corners) and 0 (a stop at each corner);
prints both durations and, for tightness 10, the pieces and the speeds
through the way points. Mirrored by ``examples/c/02_path.cpp``::

    python3 examples/02_path.py
"""

import jerkplan as jp

POINTS = [[10, 10], [2, 80], [100, 100], [150, 50], [100, 10]]


def main() -> int:
    limits = jp.Limits(vmax=259.0, amax=890.0, jmax=8900.0)
    blended = jp.plan_path(POINTS, limits, tightness=10.0)
    stopping = jp.plan_path(POINTS, limits, tightness=0.0)
    print(f"tightness 10: duration {blended.duration:.9f} s")
    print(f"tightness 0:  duration {stopping.duration:.9f} s")
    print("speeds through the way points (tightness 10), mm/s:")
    print("  " + ", ".join(f"{v:.3f}" for v in blended.waypoint_speeds))
    print("pieces (tightness 10):")
    for piece in blended.pieces:
        span = f"{piece.start:.6f} s to {piece.end:.6f} s"
        print(f"  {piece.kind:<8} way point {piece.waypoint}: {span}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
