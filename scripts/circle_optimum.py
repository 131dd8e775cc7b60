#!/usr/bin/env python3
"""The time-optimal motion once round the circle of radius ``r``, rest to
rest, under norm limits (the reference of design §14's dense polylines and
``crates/jerkplan/tests/dense.rs``).

Along the arc it is a 1-D problem in the arc length ``s(t)``, curvature
``k = 1/r``: with speed ``v``, tangential acceleration ``a`` and the jerk
``w`` of ``s``, the motion's velocity, acceleration and jerk have norms

    |v| = v,  |acc|^2 = a^2 + (k v^2)^2,  |jerk|^2 = (w - k^2 v^3)^2 + (3 k v a)^2

(on a circle the curvature does not change, so the jerk's normal part is
``3 k v a`` only). Direct transcription: ``N`` intervals of one duration
``T/N``, ``w`` constant on each, ``s, v, a`` integrated exactly, the limits
at every node and interval midpoint, ``v >= 0``; IPOPT minimises ``T``. The
limits hold only at those points, so refine ``N`` until ``T`` converges.
The optimum along the arc is the figure: a motion inside a tube of radius
``delta`` around the 513-point polyline could run on a circle shorter by a
relative ``delta``, below the precision this comparison needs at 1e-3.

Needs ``casadi`` (IPOPT) and numpy, not jerkplan::

    python scripts/circle_optimum.py --N 100 200 400
"""

from __future__ import annotations

import argparse
import math
import sys


def optimum(n: int, radius: float, vmax: float, amax: float, jmax: float) -> tuple[float, str]:
    """The transcription's minimum duration with ``n`` intervals and IPOPT's
    return status."""
    import casadi as ca

    k = 1.0 / radius
    length = 2.0 * math.pi * radius
    opti = ca.Opti()
    big_t = opti.variable()
    w = opti.variable(n)
    s, v, a = opti.variable(n + 1), opti.variable(n + 1), opti.variable(n + 1)
    h = big_t / n

    def limits(v_, a_, w_):
        opti.subject_to(v_ >= 0)
        opti.subject_to(v_ <= vmax)
        opti.subject_to(a_**2 + (k * v_**2) ** 2 <= amax**2)
        opti.subject_to((w_ - k**2 * v_**3) ** 2 + (3 * k * v_ * a_) ** 2 <= jmax**2)

    for i in range(n):
        # Exact integration of constant jerk over the interval (and to its
        # midpoint).
        opti.subject_to(a[i + 1] == a[i] + w[i] * h)
        opti.subject_to(v[i + 1] == v[i] + a[i] * h + w[i] * h**2 / 2)
        opti.subject_to(s[i + 1] == s[i] + v[i] * h + a[i] * h**2 / 2 + w[i] * h**3 / 6)
        hm = h / 2
        limits(v[i] + a[i] * hm + w[i] * hm**2 / 2, a[i] + w[i] * hm, w[i])
        limits(v[i], a[i], w[i])
        limits(v[i + 1], a[i + 1], w[i])
    opti.subject_to([s[0] == 0, v[0] == 0, a[0] == 0])
    opti.subject_to([s[n] == length, v[n] == 0, a[n] == 0])
    opti.subject_to(big_t >= 0.1)
    # A feasible-looking start: a cruise at a fraction of the speed limit.
    t0 = length / (0.7 * vmax) + 2.0
    opti.set_initial(big_t, t0)
    grid = [i / n for i in range(n + 1)]
    opti.set_initial(s, [length * g for g in grid])
    opti.set_initial(v, [length / t0 * min(1.0, 8 * g, 8 * (1 - g)) for g in grid])
    opti.set_initial(a, 0.0)
    opti.set_initial(w, 0.0)
    opti.minimize(big_t)
    opti.solver("ipopt", {"print_time": False}, {"print_level": 0, "max_iter": 3000, "tol": 1e-10})
    try:
        sol = opti.solve()
        return float(sol.value(big_t)), "converged"
    except RuntimeError:
        return float(opti.debug.value(big_t)), "not converged"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--N", type=int, nargs="+", default=[100, 200, 400])
    ap.add_argument("--radius", type=float, default=1.0)
    ap.add_argument(
        "--limits", type=float, nargs=3, default=[1.0, 2.0, 10.0], metavar=("V", "A", "J")
    )
    args = ap.parse_args(argv)
    for n in args.N:
        t, status = optimum(n, args.radius, *args.limits)
        print(f"N = {n}: T = {t:.5f} s ({status})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
