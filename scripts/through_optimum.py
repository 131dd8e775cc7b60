#!/usr/bin/env python3
"""The time-optimal motion through every way point exactly (the reference of
design §12 and ``crates/jerkplan/tests/through.rs``), by direct transcription.

The motion is split into sections between consecutive way points; each has
``N`` intervals of one free length ``h_s``; the jerk is constant per interval
and axis and ``p, v, a`` are integrated exactly. Limits hold per axis ("axis")
or on the Euclidean norms ("norm"): the jerk on every interval, the
acceleration at the nodes (it is linear in between), the velocity at the
nodes and at each interval's middle Bernstein point ``v + a h / 2`` (the
quadratic ``v(t)`` stays in the hull of its three Bernstein points). So every
solution is a feasible trajectory and its duration an upper bound on the
minimum; refine ``N`` until it converges. Rest at both ends; every interior
way point hit exactly, velocity and acceleration free there.

Needs ``casadi`` (IPOPT) and numpy, not jerkplan::

    python scripts/through_optimum.py --case thesis --kind axis   # 1.7680 s at N = 160
    python scripts/through_optimum.py --case thesis --kind norm   # 1.8436 s
    python scripts/through_optimum.py --case random               # the 2-D..7-D paths
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

THESIS = np.array([[10, 10], [2, 80], [100, 100], [150, 50], [100, 10]], float)
THESIS_LIMITS = (259.0, 890.0, 8900.0)
RANDOM_LIMITS = (1.0, 2.0, 10.0)


def random_paths() -> list[np.ndarray]:
    """The seeded paths of tests/through.rs: 5 way points in [-1, 1]^d, d = 2..7,
    rounded to 6 decimals (as the test holds them)."""
    rng = np.random.default_rng(2026)
    return [np.round(rng.uniform(-1, 1, size=(5, d)), 6) for d in range(2, 8)]


def initial(pts: np.ndarray, n: int, vmax: float, amax: float) -> dict:
    """Each section rest to rest on a quintic (minimum-jerk) profile."""
    hs, ps, vs, accs = [], [], [], []
    for s in range(len(pts) - 1):
        d = pts[s + 1] - pts[s]
        length = np.abs(d).max()
        t = max(1.875 * length / vmax, np.sqrt(5.77 * length / amax), 1e-3)
        tau = np.linspace(0, 1, n + 1)[(1 if s else 0) :]
        f = 10 * tau**3 - 15 * tau**4 + 6 * tau**5
        fd = (30 * tau**2 - 60 * tau**3 + 30 * tau**4) / t
        fdd = (60 * tau - 180 * tau**2 + 120 * tau**3) / t**2
        ps.append(pts[s][:, None] + d[:, None] * f)
        vs.append(d[:, None] * fd)
        accs.append(d[:, None] * fdd)
        hs.append(t / n)
    h = np.array(hs)
    a = np.concatenate(accs, axis=1)
    return {
        "h": h,
        "P": np.concatenate(ps, 1),
        "V": np.concatenate(vs, 1),
        "A": a,
        "U": np.diff(a, axis=1) / np.repeat(h, n),
    }


def refine(sol: dict, factor: int) -> dict:
    """The same trajectory with every interval split in ``factor``."""
    h, u = sol["h"] / factor, np.repeat(sol["U"], factor, axis=1)
    n = u.shape[1] // len(h)
    big_h = np.repeat(h, n)
    p, v, a = [sol["P"][:, 0]], [sol["V"][:, 0]], [sol["A"][:, 0]]
    for i in range(u.shape[1]):
        dt, j = big_h[i], u[:, i]
        p.append(p[-1] + v[-1] * dt + a[-1] * dt**2 / 2 + j * dt**3 / 6)
        v.append(v[-1] + a[-1] * dt + j * dt**2 / 2)
        a.append(a[-1] + j * dt)
    return {"h": h, "P": np.array(p).T, "V": np.array(v).T, "A": np.array(a).T, "U": u}


def feet(pts: np.ndarray, sol: dict, n: int) -> np.ndarray:
    """Foot-point parameters of ``sol``'s Bernstein control points on their
    sections' segments, shape ``(4, intervals)`` (the tube's start values)."""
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


def solve(
    pts: np.ndarray,
    kind: str,
    n: int,
    limits,
    init: dict,
    tube: float | None = None,
    near_point: bool = True,
) -> dict:
    """One NLP. ``tube``: instead of hitting every interior way point, pass
    within ``tube`` of it, and keep every interval's four Bernstein control
    points of ``p(t)`` in the capsule of that radius around its section's
    segment (convex, so the whole cubic stays inside the tube), each with a
    foot-point parameter in [0, 1] (``scripts/tube_optimum.py``).
    ``near_point=False`` drops the pass within ``tube`` of the way point:
    the section boundary is then only in both sections' capsules (the node
    is a control point of both), which is the tube itself, the polyline's
    points within ``tube`` (a sharp turn's capsules overlap far from the
    way point on its inner side)."""
    import casadi as ca

    vmax, amax, jmax = limits
    d, sections = pts.shape[1], len(pts) - 1
    m = sections * n
    # Scaled units (time amax/jmax, length amax^3/jmax^2): limits of order 1.
    t0, l0 = amax / jmax, amax**3 / jmax**2
    v0, a0, j0 = l0 / t0, l0 / t0**2, l0 / t0**3
    vm, am, jm = vmax / v0, amax / a0, jmax / j0
    w = pts / l0
    h = ca.SX.sym("h", sections)
    p, v, a = (ca.SX.sym(c, d, m + 1) for c in "PVA")
    u = ca.SX.sym("U", d, m)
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
    for s in range(sections + 1):
        k = s * n
        if tube is None or s in (0, sections):
            lb["P"][:, k] = ub["P"][:, k] = w[s]
        elif near_point:
            g.append(ca.sumsqr(p[:, k] - w[s]))
            lbg.append(np.array([-inf]))
            ubg.append(np.array([(tube / l0) ** 2]))
        if s in (0, sections):
            for key in "VA":
                lb[key][:, k] = ub[key][:, k] = 0.0
    lam = ca.SX.sym("L", 4, m if tube is not None else 0)
    if tube is not None:
        ctrl = [p0, p0 + vv0 * hh / 3, p[:, 1:] - v[:, 1:] * hh / 3, p[:, 1:]]
        for c in range(4):
            for i in range(m):
                foot = w[i // n] + lam[c, i] * (w[i // n + 1] - w[i // n])
                g.append(ca.sumsqr(ctrl[c][:, i] - foot))
                lbg.append(np.array([-inf]))
                ubg.append(np.array([(tube / l0) ** 2]))
    x = ca.vertcat(h, ca.vec(p), ca.vec(v), ca.vec(a), ca.vec(u), ca.vec(lam))
    order = ("P", "V", "A", "U")
    nl = lam.numel()
    lbx = np.concatenate(
        [np.full(sections, 1e-6)] + [lb[k].ravel(order="F") for k in order] + [np.zeros(nl)]
    )
    ubx = np.concatenate(
        [np.full(sections, 1e3)] + [ub[k].ravel(order="F") for k in order] + [np.ones(nl)]
    )
    scale = {"P": l0, "V": v0, "A": a0, "U": j0}
    lam0 = feet(pts, init, n).ravel(order="F") if tube is not None else np.zeros(0)
    x0 = np.concatenate(
        [init["h"] / t0] + [init[k].ravel(order="F") / scale[k] for k in order] + [lam0]
    )
    opts = {
        "ipopt.print_level": 0,
        "print_time": False,
        "ipopt.sb": "yes",
        "ipopt.tol": 1e-9,
        "ipopt.max_iter": 3000,
    }
    solver = ca.nlpsol("s", "ipopt", {"x": x, "f": n * ca.sum1(h), "g": ca.vertcat(*g)}, opts)
    r = solver(x0=x0, lbx=lbx, ubx=ubx, lbg=np.concatenate(lbg), ubg=np.concatenate(ubg))
    status = solver.stats()["return_status"]
    z = np.asarray(r["x"]).ravel()
    out, i = {"h": z[:sections] * t0}, sections
    for k, rows, cols in (("P", d, m + 1), ("V", d, m + 1), ("A", d, m + 1), ("U", d, m)):
        out[k] = z[i : i + rows * cols].reshape((rows, cols), order="F") * scale[k]
        i += rows * cols
    out["T"], out["status"], out["N"] = float(n * out["h"].sum()), status, n
    return out


def optimum(
    pts: np.ndarray,
    kind: str,
    limits,
    ns: list[int],
    tube: float | None = None,
    keep: dict | None = None,
    near_point: bool = True,
) -> float:
    """The converged duration over the ladder ``ns``; ``keep`` (a dict), if
    given, receives the last converged solution (``h``, ``P``, ``V``, ``A``,
    ``U``, ``T``, ``N``)."""
    sol = None
    for n in ns:
        init = initial(pts, n, limits[0], limits[1]) if sol is None else refine(sol, n // sol["N"])
        new = solve(pts, kind, n, limits, init, tube, near_point)
        print(f"  N = {n:3d}: T = {new['T']:.5f} s ({new['status']})", flush=True)
        if new["status"] in ("Solve_Succeeded", "Solved_To_Acceptable_Level"):
            sol = new
    if sol is not None and keep is not None:
        keep.update(sol)
    return sol["T"] if sol else float("nan")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--case", choices=["thesis", "random"], default="thesis")
    ap.add_argument("--kind", choices=["axis", "norm"], default="axis")
    ap.add_argument("--N", type=int, nargs="*", default=[40, 80, 160])
    args = ap.parse_args(argv)
    if args.case == "thesis":
        print(f"thesis 5.2, {args.kind} limits")
        print(f"optimum {optimum(THESIS, args.kind, THESIS_LIMITS, args.N):.4f} s")
    else:
        for pts in random_paths():
            print(f"random {pts.shape[1]}-D, {args.kind} limits")
            print(f"optimum {optimum(pts, args.kind, RANDOM_LIMITS, args.N):.4f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
