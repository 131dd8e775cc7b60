# The thesis §5.2 way points, passed exactly (design §12): one synchronised
# motion per pair of way points, through p1..p3 moving, free between them.
# Through mode bounds each axis on its own (here each at the thesis's
# norm limits divided by √2, so the norms stay within them too).
# Units: mm and s.
axis_limits: {vmax: [183.1, 183.1], amax: [629.3, 629.3], jmax: [6293, 6293]}
shape: constant-jerk
through: true
waypoints:
  - {p: [10, 10]}
  - {p: [2, 80]}
  - {p: [100, 100]}
  - {p: [150, 50]}
  - {p: [100, 10]}
