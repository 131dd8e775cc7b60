"""Example 01 (Python): one segment, thesis §5.1.

300 mm from rest to rest under vmax 444.5 mm/s, amax 2540 mm/s², jmax
79760 mm/s³ (the case that reaches both amax and vmax). Prints the case, the
duration and the control points; mirrored by
``crates/jerkplan/examples/01_segment.rs``::

    python3 examples/01_segment.py
"""

import jerkplan as jp


def main() -> int:
    limits = jp.Limits(vmax=444.5, amax=2540.0, jmax=79760.0)
    seg = jp.plan_segment(0.0, 300.0, v1=0.0, v2=0.0, limits=limits, shape="sine")
    cps = seg.control_points
    print(f"case: {seg.case}")
    print(f"duration: {seg.duration:.9f} s")
    print(f"peak velocity: {seg.peak_velocity:.9f} mm/s")
    print(f"control points ({len(cps)}):")
    print(f"{'t [s]':>12} {'p [mm]':>14} {'v [mm/s]':>14} {'a [mm/s^2]':>14}")
    for t, p, v, a in cps:
        print(f"{t:>12.9f} {p:>14.9f} {v:>14.9f} {a:>14.9f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
