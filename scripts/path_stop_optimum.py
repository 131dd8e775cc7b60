"""The time-optimal jerk-bounded stop along a blend's curve, then its outgoing line.

The curve is fixed: a blend ``x(sigma) = x1(sigma) + v_d·f(sigma)`` (design §5, Lloyd &
Hayward) from ``sigma0``, then the outgoing line; only the timing changes. With
``q`` the distance along the parameter (``sigma = sigma0 + q/(2ε)``, past ``sigma = 1``
the line's arc length) and ``w = q̇``, the chain rule gives (design §5,
"Stopping inside a blend"), with ``g = u1 + Δu·f'(sigma)``:

    velocity      w·g
    acceleration  ẇ·g + (w²/(2ε))·Δu·f''(sigma)
    jerk          ẅ·g + (3·w·ẇ/(2ε))·Δu·f''(sigma) + (w³/(4ε²))·Δu·f'''(sigma)

Direct transcription (casadi, IPOPT): the duration ``T`` free, ``N`` equal
intervals with ``ẅ`` constant on each (so ``q``, ``w``, ``ẇ`` are exact
cubics), the limits (norm or per axis) imposed at ``SUB`` points of every
interval, ``w ≥ 0``, rest at the end (``w = ẇ = 0``) before the outgoing
line's end. It is solved at ``N`` and ``2N`` intervals (each IPOPT run must
report success): the duration falls by about 1 % from 40 to 80 intervals
(ẅ constant on a uniform grid cannot switch exactly where the optimum
does), so the ``2N`` value is an upper estimate of the continuous optimum
and the two must agree to ``AGREE`` (relative). The ``2N`` solution is
re-sampled at ``CHECK`` points per interval, where its largest limit ratio
is reported (the limits are imposed only at the transcription's points, so
it may pass 1 by a little: then the duration is that little optimistic).

Used by ``scripts/stop_in_blend.py --optimum``; importable on its own.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

SUB = 3
CHECK = 40
AGREE = 2e-2


@dataclass
class Corner:
    """A blend of a planned path: way point ``p1``, unit directions, tightness,
    speed, the blend's ``k`` (15/2 or 5) and the outgoing line's straight part."""

    p1: np.ndarray
    u1: np.ndarray
    u2: np.ndarray
    eps: float
    speed: float
    k: float
    straight: float


def f_derivs(sigma, k, lib=np):
    """``f', f'', f'''`` of the blend polynomial, and the line's past ``sigma = 1``."""
    # f = (k - 5)sigma³ + (35/2 - 3k)sigma⁴ + (3k - 18)sigma⁵ + (6 - k)sigma⁶ (design §5).
    c3, c4, c5, c6 = k - 5.0, 17.5 - 3.0 * k, 3.0 * k - 18.0, 6.0 - k
    s = sigma
    f1 = 3 * c3 * s**2 + 4 * c4 * s**3 + 5 * c5 * s**4 + 6 * c6 * s**5
    f2 = 6 * c3 * s + 12 * c4 * s**2 + 20 * c5 * s**3 + 30 * c6 * s**4
    f3 = 6 * c3 + 24 * c4 * s + 60 * c5 * s**2 + 120 * c6 * s**3
    if lib is np:
        past = s >= 1.0
        return np.where(past, 1.0, f1), np.where(past, 0.0, f2), np.where(past, 0.0, f3)
    past = s >= 1.0
    return (
        ca.if_else(past, 1.0, f1),
        ca.if_else(past, 0.0, f2),
        ca.if_else(past, 0.0, f3),
    )


def kinematics(c: Corner, sigma0, q, w, wd, wdd, lib=np):
    """Velocity, acceleration and jerk vectors (lists of per-axis expressions)."""
    eps = c.eps
    sigma = sigma0 + q / (2.0 * eps)
    f1, f2, f3 = f_derivs(sigma, c.k, lib)
    du = c.u2 - c.u1
    v, a, j = [], [], []
    for m in range(len(c.u1)):
        g = c.u1[m] + du[m] * f1
        v.append(w * g)
        a.append(wd * g + w * w / (2 * eps) * du[m] * f2)
        j.append(wdd * g + 3 * w * wd / (2 * eps) * du[m] * f2 + w**3 / (4 * eps**2) * du[m] * f3)
    return v, a, j


def _solve(c: Corner, sigma0, limits, n, guess_t):
    """One transcription with ``n`` intervals (multiple shooting: the node
    states are variables, each interval's exact cubic an equality); ``(T, ẅ
    per interval)`` or ``None`` when IPOPT does not converge."""
    norm = limits["kind"] == "norm"
    lv, la, lj = (np.atleast_1d(np.asarray(limits[x], dtype=float)) for x in "vaj")
    # Scales: the variables IPOPT sees are O(1).
    s_w, s_a, s_j = c.speed, float(la.max()), float(lj.max())
    s_q = c.speed * guess_t
    T = ca.SX.sym("T")
    u = ca.SX.sym("u", n)
    qn = ca.SX.sym("q", n)
    wn = ca.SX.sym("w", n)
    an = ca.SX.sym("a", n)
    g, lbg, ubg = [], [], []

    def keep(expr, lo, hi):
        g.append(expr)
        lbg.append(lo)
        ubg.append(hi)

    def limit(vec, lim):
        if norm:
            keep(sum(x * x for x in vec) / lim[0] ** 2, -ca.inf, 1.0)
        else:
            for m, x in enumerate(vec):
                keep(x / lim[m], -1.0, 1.0)

    h = T / n
    q, w, wd = 0.0, c.speed, 0.0
    for i in range(n):
        jerk = u[i] * s_j
        for r in range(0, SUB + 1):
            t = h * r / SUB
            qs = q + w * t + wd * t**2 / 2 + jerk * t**3 / 6
            ws = w + wd * t + jerk * t**2 / 2
            wds = wd + jerk * t
            v, a, j = kinematics(c, sigma0, qs, ws, wds, jerk, lib=ca)
            if r > 0:
                keep(ws / s_w, 0.0, ca.inf)
                limit(v, lv)
                limit(a, la)
            limit(j, lj)
        q1 = q + w * h + wd * h**2 / 2 + jerk * h**3 / 6
        w1 = w + wd * h + jerk * h**2 / 2
        a1 = wd + jerk * h
        keep((q1 - qn[i] * s_q) / s_q, 0.0, 0.0)
        keep((w1 - wn[i] * s_w) / s_w, 0.0, 0.0)
        keep((a1 - an[i] * s_a) / s_a, 0.0, 0.0)
        q, w, wd = qn[i] * s_q, wn[i] * s_w, an[i] * s_a
    keep(w / s_w, 0.0, 0.0)
    keep(wd / s_a, 0.0, 0.0)
    on_line = 2 * c.eps * (1 - sigma0) + c.straight
    keep(q / s_q, -ca.inf, on_line / s_q)
    x = ca.vertcat(T, u, qn, wn, an)
    nlp = {"x": x, "f": T / guess_t, "g": ca.vertcat(*g)}
    solver = ca.nlpsol(
        "stop",
        "ipopt",
        nlp,
        {
            "print_time": False,
            "ipopt": {"print_level": 0, "max_iter": 3000, "tol": 1e-10, "sb": "yes"},
        },
    )
    # A guess: w falls as a cubic smoothstep from s to 0 over guess_t.
    tt = (np.arange(n) + 1.0) / n
    w_g = 1 - (3 * tt**2 - 2 * tt**3)
    a_g = -c.speed * 6 * tt * (1 - tt) / guess_t / s_a
    q_g = c.speed * guess_t * (tt - tt**3 + tt**4 / 2) / s_q
    u_g = -c.speed * 6 * (1 - 2 * (tt - 0.5 / n)) / guess_t**2 / s_j
    x0 = np.concatenate([[guess_t], u_g, q_g, w_g, a_g])
    lbx = np.concatenate([[1e-4], -np.inf * np.ones(4 * n)])
    res = solver(x0=x0, lbx=lbx, ubx=np.inf, lbg=lbg, ubg=ubg)
    if not solver.stats()["success"]:
        return None
    xs = np.asarray(res["x"]).reshape(-1)
    return float(xs[0]), xs[1 : n + 1] * s_j


def verify(c: Corner, sigma0, limits, t_total, u):
    """Largest ratio of |v|, |a|, |j| (or per axis) to its limit at ``CHECK``
    points per interval, and the end speed/acceleration left."""
    n = len(u)
    h = t_total / n
    q, w, wd = 0.0, c.speed, 0.0
    worst = 0.0
    for i in range(n):
        t = np.linspace(0.0, h, CHECK)
        qs = q + w * t + wd * t**2 / 2 + u[i] * t**3 / 6
        ws = w + wd * t + u[i] * t**2 / 2
        wds = wd + u[i] * t
        v, a, j = kinematics(c, sigma0, qs, ws, wds, u[i])
        v, a, j = np.array(v), np.array(a), np.array(j)
        if limits["kind"] == "norm":
            worst = max(
                worst,
                np.linalg.norm(v, axis=0).max() / limits["v"],
                np.linalg.norm(a, axis=0).max() / limits["a"],
                np.linalg.norm(j, axis=0).max() / limits["j"],
            )
        else:
            lv, la, lj = (np.asarray(limits[x])[:, None] for x in "vaj")
            worst = max(
                worst, (np.abs(v) / lv).max(), (np.abs(a) / la).max(), (np.abs(j) / lj).max()
            )
        q, w, wd = (
            q + w * h + wd * h**2 / 2 + u[i] * h**3 / 6,
            w + wd * h + u[i] * h**2 / 2,
            wd + u[i] * h,
        )
    return worst


def optimum(c: Corner, sigma0: float, limits: dict, n: int = 60, guess_t: float = 0.3):
    """The time-optimal stop along the curve from ``sigma0`` at the blend's speed
    (zero ``ẇ``): ``(T with 2n intervals, T with n, converged, worst limit
    ratio)``. ``converged``: both solved and within ``AGREE``."""
    a = _solve(c, sigma0, limits, n, guess_t)
    if a is None:
        return float("nan"), float("nan"), False, float("nan")
    b = _solve(c, sigma0, limits, 2 * n, a[0])
    if b is None:
        return a[0], a[0], False, verify(c, sigma0, limits, *a)
    ok = abs(a[0] - b[0]) <= AGREE * b[0]
    return b[0], a[0], ok, verify(c, sigma0, limits, *b)


def ramp_profile(s, cruise, decel, j_in, j_out, samples=4000):
    """A constant-jerk 1-D stop from speed ``s``: a cruise of length ``cruise``,
    a ramp to ``-decel`` at jerk ``j_in``, a hold, a ramp out at ``j_out`` (a
    triangle where ``s`` is too small); ``(T, q, w, w', w'')`` sampled."""
    k = 0.5 * (1 / j_in + 1 / j_out)
    a = min(decel, np.sqrt(s / k))
    h0, h1, h3 = cruise / s, a / j_in, a / j_out
    h2 = max(0.0, s / a - 0.5 * (h1 + h3))
    total = h0 + h1 + h2 + h3
    t = np.linspace(0.0, total, samples)
    u = np.where(t < h0, 0.0, np.where(t < h0 + h1, -j_in, np.where(t < h0 + h1 + h2, 0.0, j_out)))
    dt = t[1] - t[0]
    wd = np.cumsum(u) * dt
    w = s + np.cumsum(wd) * dt
    q = np.cumsum(w) * dt
    return total, q, w, wd, u


def best_ramp_profile(c: Corner, sigma0: float, limits: dict):
    """The quickest ``ramp_profile`` on a grid (cruise, deceleration, ramp-in
    jerk, ramp out at that jerk or at ``limits['j']``) whose sampled chain-rule
    |v|, |a|, |j| stay within norm limits; ``(T, cruise, decel, j_in, j_out)``."""
    best = None
    lv, la, lj = limits["v"], limits["a"], limits["j"]
    for cruise in np.linspace(0.0, 2 * c.eps * (1 - sigma0), 9)[:-1]:
        for decel in np.linspace(la / 8.9, la, 17):
            for j_in in np.linspace(lj / 17.8, lj, 22):
                for j_out in (j_in, lj):
                    total, q, w, wd, u = ramp_profile(c.speed, cruise, decel, j_in, j_out)
                    v, a, j = (np.array(x) for x in kinematics(c, sigma0, q, w, wd, u))
                    ok = (
                        np.linalg.norm(v, axis=0).max() <= lv
                        and np.linalg.norm(a, axis=0).max() <= la
                        and np.linalg.norm(j, axis=0).max() <= lj
                    )
                    if ok and (best is None or total < best[0]):
                        best = (total, cruise, decel, j_in, j_out)
    return best


if __name__ == "__main__":
    # The ramp-profile family against finishing the blend, on corner 1 of the
    # thesis 5.2 path (constant-jerk), as design 5 reports:
    #     python scripts/path_stop_optimum.py
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from stop_in_blend import PATH_52, THESIS, corner_of

    import jerkplan as jp

    path = jp.plan_path(PATH_52, jp.Limits(**THESIS), tightness=10.0, shape="constant-jerk")
    piece = next(p for p in path.pieces if p.kind == "blend")
    corner = corner_of(path, piece)
    norm = {"kind": "norm", "v": THESIS["vmax"], "a": THESIS["amax"], "j": THESIS["jmax"]}
    for sigma0 in (0.1, 0.3, 0.5, 0.7):
        print(f"sigma0 {sigma0}: best ramp profile (T, cruise, decel, j_in, j_out) =", end=" ")
        print(best_ramp_profile(corner, sigma0, norm), flush=True)
