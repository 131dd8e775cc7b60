# Thesis §5.1, case 2: reaches amax but not vmax (peak speed about 298 mm/s
# with the sine shape). Units: mm and s.
limits: {vmax: 444.5, amax: 2540, jmax: 79760}
shape: sine
waypoints:
  - {p: 0, v: 0}
  - {p: 50, v: 0}
