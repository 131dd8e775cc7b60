"""Example 06: the thesis §5.2 way points passed exactly (design §12), then
streamed (design §13); mirrored by ``examples/c/06_through.cpp``.

Per-axis limits at the thesis's norm limits over √2 (so the norms stay
within 259 mm/s, 890 mm/s², 8900 mm/s³), constant-jerk. Prints the offline
plan's duration, way-point times and velocities, and the stream's end.
"""

from __future__ import annotations

import jerkplan as jp

POINTS = [[10, 10], [2, 80], [100, 100], [150, 50], [100, 10]]
LIMITS = jp.AxisLimits(vmax=[183.1, 183.1], amax=[629.3, 629.3], jmax=[6293.0, 6293.0])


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
