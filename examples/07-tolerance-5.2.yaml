# The thesis §5.2 way points, never farther than 5 mm from the polyline
# (design §14): a straight line along every segment and a corner motion
# around every interior way point that stays inside the tube of radius 5,
# at rest at both ends. The thesis's limits, on the norms. Units: mm and s.
limits: {vmax: 259, amax: 890, jmax: 8900}
shape: sine
tolerance: 5
waypoints:
  - {p: [10, 10]}
  - {p: [2, 80]}
  - {p: [100, 100]}
  - {p: [150, 50]}
  - {p: [100, 10]}
