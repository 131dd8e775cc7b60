# The thesis §5.2 way points, passed exactly (design §12): one synchronised
# motion per pair of way points, through p1..p3 moving, free between them.
# Under the thesis's norm limits (|v|, |a|, |j| of the vector; each segment
# shares them out between the axes); `axis_limits` bounds each axis instead.
# Units: mm and s.
limits: {vmax: 259, amax: 890, jmax: 8900}
shape: constant-jerk
through: true
waypoints:
  - {p: [10, 10]}
  - {p: [2, 80]}
  - {p: [100, 100]}
  - {p: [150, 50]}
  - {p: [100, 10]}
