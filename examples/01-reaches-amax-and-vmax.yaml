# Thesis §5.1, case 1: a long move reaches both amax and vmax.
# Units: mm and s. Plot it:
#   jerkplan plan examples/01-reaches-amax-and-vmax.yaml --plot case1.png
limits: {vmax: 444.5, amax: 2540, jmax: 79760}
shape: sine
waypoints:
  - {p: 0, v: 0}
  - {p: 300, v: 0}
