# Thesis §5.1, case 3: a short move reaches neither amax nor vmax (a
# jerk-limited move; below 12.7 mm the sine shape cannot reach amax).
# Units: mm and s.
limits: {vmax: 444.5, amax: 2540, jmax: 79760}
shape: sine
waypoints:
  - {p: 0, v: 0}
  - {p: 3, v: 0}
