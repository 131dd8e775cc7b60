# Thesis §5.2: a 2-D path through five way points, blended at the interior
# ones with tightness 10. Units: mm and s.
limits: {vmax: 259, amax: 890, jmax: 8900}
shape: sine
tightness: 10
waypoints:
  - {p: [10, 10]}
  - {p: [2, 80]}
  - {p: [100, 100]}
  - {p: [150, 50]}
  - {p: [100, 10]}
