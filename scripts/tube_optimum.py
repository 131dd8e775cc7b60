#!/usr/bin/env python3
"""The time-optimal motion inside a tube of radius delta around the polyline
(the reference of design §13 and ``crates/jerkplan/tests/tube.rs``), by
direct transcription, as ``scripts/through_optimum.py`` does for exact
pass-through (same sections, intervals, exact integration and limits).

The motion is split into sections, one per segment; each section's end (the
pass near an interior way point) is within delta of it, velocity and
acceleration free there; rest at both ends. The tube: on every interval of
section ``s`` the four Bernstein control points of the cubic ``p(t)`` lie in
the capsule of radius delta around segment ``s`` (a convex set, so the
whole cubic does), each with its own foot-point parameter in [0, 1]. So
every solution is a feasible trajectory inside the tube and its duration an
upper bound on the minimum; refine ``N`` until it converges. The start is
the rest-to-rest quintic of every section (feasible), so IPOPT finds a
local optimum.

Needs ``casadi`` (IPOPT) and numpy, not jerkplan::

    python scripts/tube_optimum.py --case thesis --kind norm --delta 5
    python scripts/tube_optimum.py --case random --dims 3 6 --delta 0.05 0.2
"""

from __future__ import annotations

import argparse
import sys

import numpy as np
from through_optimum import RANDOM_LIMITS, THESIS, THESIS_LIMITS, initial, random_paths, refine


def feet(pts: np.ndarray, sol: dict, n: int) -> np.ndarray:
    """Foot-point parameters of ``sol``'s control points on their segments."""
    h = np.repeat(sol["h"], n)
    p, v = sol["P"], sol["V"]
    ctrl = [p[:, :-1], p[:, :-1] + v[:, :-1] * h / 3, p[:, 1:] - v[:, 1:] * h / 3, p[:, 1:]]
    m = p.shape[1] - 1
    lam = np.zeros((4, m))
    for i in range(m):
        a, b = pts[i // n], pts[i // n + 1]
        for c in range(4):
            lam[c, i] = np.clip((ctrl[c][:, i] - a) @ (b - a) / ((b - a) @ (b - a)), 0, 1)
    return lam


def solve(pts: np.ndarray, kind: str, delta: float, n: int, limits, init: dict) -> dict:
    import casadi as ca

    vmax, amax, jmax = limits
    d, sections = pts.shape[1], len(pts) - 1
    m = sections * n
    t0, l0 = amax / jmax, amax**3 / jmax**2
    v0, a0, j0 = l0 / t0, l0 / t0**2, l0 / t0**3
    vm, am, jm, r = vmax / v0, amax / a0, jmax / j0, delta / l0
    w = pts / l0
    h = ca.SX.sym("h", sections)
    p, v, a = (ca.SX.sym(c, d, m + 1) for c in "PVA")
    u = ca.SX.sym("U", d, m)
    lam = ca.SX.sym("L", 4, m)
    hh = ca.repmat(ca.horzcat(*[ca.repmat(h[s], 1, n) for s in range(sections)]), d, 1)
    p0, vv0, aa0 = p[:, :-1], v[:, :-1], a[:, :-1]
    mid = vv0 + aa0 * hh / 2
    g = [
        p[:, 1:] - (p0 + vv0 * hh + aa0 * hh**2 / 2 + u * hh**3 / 6),
        v[:, 1:] - (vv0 + aa0 * hh + u * hh**2 / 2),
        a[:, 1:] - (aa0 + u * hh),
    ]
    lbg = [np.zeros(x.numel()) for x in g]
    ubg = [np.zeros(x.numel()) for x in g]
    g = [ca.vec(x) for x in g]
    inf = np.inf
    lb = {k: np.full((d, m + 1), -inf) for k in "PVA"}
    ub = {k: np.full((d, m + 1), inf) for k in "PVA"}
    lb["U"], ub["U"] = np.full((d, m), -inf), np.full((d, m), inf)
    if kind == "axis":
        for k, lim in (("V", vm), ("A", am), ("U", jm)):
            lb[k][:], ub[k][:] = -lim, lim
        g.append(ca.vec(mid))
        lbg.append(np.full(d * m, -vm))
        ubg.append(np.full(d * m, vm))
    else:
        for x, lim in ((v, vm), (mid, vm), (a, am), (u, jm)):
            g.append(ca.vec(ca.sum1(x**2)))
            lbg.append(np.full(x.shape[1], -inf))
            ubg.append(np.full(x.shape[1], lim**2))
    for key, k, val in (("P", 0, w[0]), ("P", m, w[-1])):
        lb[key][:, k] = ub[key][:, k] = val
    for key in "VA":
        lb[key][:, 0] = ub[key][:, 0] = lb[key][:, m] = ub[key][:, m] = 0.0
    for s in range(1, sections):
        g.append(ca.sumsqr(p[:, s * n] - w[s]))
        lbg.append(np.array([-inf]))
        ubg.append(np.array([r**2]))
    hd = ca.repmat(ca.horzcat(*[ca.repmat(h[s], 1, n) for s in range(sections)]), d, 1)
    ctrl = [p0, p0 + vv0 * hd / 3, p[:, 1:] - v[:, 1:] * hd / 3, p[:, 1:]]
    for c in range(4):
        for i in range(m):
            s = i // n
            foot = w[s] + lam[c, i] * (w[s + 1] - w[s])
            g.append(ca.sumsqr(ctrl[c][:, i] - foot))
            lbg.append(np.array([-inf]))
            ubg.append(np.array([r**2]))
    x = ca.vertcat(h, ca.vec(p), ca.vec(v), ca.vec(a), ca.vec(u), ca.vec(lam))
    order = ("P", "V", "A", "U")
    lbx = np.concatenate(
        [np.full(sections, 1e-6)] + [lb[k].ravel(order="F") for k in order] + [np.zeros(4 * m)]
    )
    ubx = np.concatenate(
        [np.full(sections, 1e3)] + [ub[k].ravel(order="F") for k in order] + [np.ones(4 * m)]
    )
    scale = {"P": l0, "V": v0, "A": a0, "U": j0}
    x0 = np.concatenate(
        [init["h"] / t0]
        + [init[k].ravel(order="F") / scale[k] for k in order]
        + [feet(pts, init, n).ravel(order="F")]
    )
    opts = {
        "ipopt.print_level": 0,
        "print_time": False,
        "ipopt.sb": "yes",
        "ipopt.tol": 1e-9,
        "ipopt.max_iter": 3000,
    }
    solver = ca.nlpsol("s", "ipopt", {"x": x, "f": n * ca.sum1(h), "g": ca.vertcat(*g)}, opts)
    res = solver(x0=x0, lbx=lbx, ubx=ubx, lbg=np.concatenate(lbg), ubg=np.concatenate(ubg))
    status = solver.stats()["return_status"]
    z = np.asarray(res["x"]).ravel()
    out, i = {"h": z[:sections] * t0}, sections
    for k, rows, cols in (("P", d, m + 1), ("V", d, m + 1), ("A", d, m + 1), ("U", d, m)):
        out[k] = z[i : i + rows * cols].reshape((rows, cols), order="F") * scale[k]
        i += rows * cols
    out["T"], out["status"], out["N"] = float(n * out["h"].sum()), status, n
    return out


def optimum(pts: np.ndarray, kind: str, delta: float, limits, ns: list[int]) -> float:
    sol = None
    for n in ns:
        init = initial(pts, n, limits[0], limits[1]) if sol is None else refine(sol, n // sol["N"])
        new = solve(pts, kind, delta, n, limits, init)
        print(f"  N = {n:3d}: T = {new['T']:.5f} s ({new['status']})", flush=True)
        if new["status"] in ("Solve_Succeeded", "Solved_To_Acceptable_Level"):
            sol = new
    return sol["T"] if sol else float("nan")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--case", choices=["thesis", "random"], default="thesis")
    ap.add_argument("--kind", choices=["axis", "norm"], default="axis")
    ap.add_argument("--delta", type=float, nargs="+", default=[5.0])
    ap.add_argument("--dims", type=int, nargs="*", default=[3, 6], help="random paths' dimensions")
    ap.add_argument("--N", type=int, nargs="*", default=[40, 80])
    args = ap.parse_args(argv)
    for delta in args.delta:
        if args.case == "thesis":
            print(f"thesis 5.2, {args.kind} limits, tube {delta}")
            t = optimum(THESIS, args.kind, delta, THESIS_LIMITS, args.N)
            print(f"optimum {t:.4f} s", flush=True)
        else:
            for pts in random_paths():
                if pts.shape[1] not in args.dims:
                    continue
                print(f"random {pts.shape[1]}-D, {args.kind} limits, tube {delta}")
                t = optimum(pts, args.kind, delta, RANDOM_LIMITS, args.N)
                print(f"optimum {t:.4f} s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
