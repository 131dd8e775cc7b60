"""Example 06: the thesis §5.2 way points passed exactly (design §12), then
streamed (design §13); mirrored by ``examples/c/06_through.cpp``.

The thesis's norm limits (|v| ≤ 259 mm/s, |a| ≤ 890 mm/s², |j| ≤ 8900
mm/s³), constant-jerk: the offline plan shares them out between the axes
per segment; the stream plans each axis under them over √2 (design §13).
For per-axis limits give a ``jp.AxisLimits``. Prints the offline plan's
duration, way-point times and velocities, and the stream's end.
"""

from __future__ import annotations

import jerkplan as jp

POINTS = [[10, 10], [2, 80], [100, 100], [150, 50], [100, 10]]
LIMITS = jp.Limits(vmax=259.0, amax=890.0, jmax=8900.0)


def main() -> None:
    path = jp.plan_path(POINTS, LIMITS, shape="constant-jerk", through=True)
    print(
        f"duration {path.duration:.6f} s (stopping at every way point {path.stop_duration:.6f} s)"
    )
    for i, (t, v) in enumerate(zip(path.waypoint_times, path.waypoint_velocities)):
        print(f"  way point {i} at {t:.6f} s, velocity ({v[0] + 0.0:.3f}, {v[1] + 0.0:.3f})")

    # Streamed: each way point pushed once less than 1 s of motion is left.
    s = jp.ThroughStream(LIMITS, 0.001, start=POINTS[0], shape="constant-jerk", capacity=4)
    outcomes, k = [], 1
    while True:
        if k < len(POINTS) and s.time_to_end <= 1.0:
            outcomes.append(s.push(POINTS[k]))
            k += 1
        sp = s.next()
        if k == len(POINTS) and sp.status == "done":
            break
    x, y = sp.p.tolist()
    print(
        f"streamed: {outcomes.count('blended')} of {len(outcomes)} pushes pass the previous "
        f"way point, at rest at ({x:g}, {y:g}) at {sp.t:.3f} s"
    )


if __name__ == "__main__":
    main()
