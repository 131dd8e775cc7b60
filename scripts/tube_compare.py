#!/usr/bin/env python3
"""Sets jerkplan's tube plan (``plan_path(..., tolerance=0.2)``, constant-jerk)
of one seeded random path against ``scripts/tube_optimum.py --dump``'s
profile of it (design §14, where the 4-D and 5-D plans lose):

    python scripts/tube_optimum.py --case random --kind axis --dims 4 5 \
        --delta 0.2 --pass tube --N 10 --dump /tmp/opt
    python scripts/tube_compare.py 4 axis /tmp/opt-random4d-axis-0.2.csv

Prints the path's segments and turns, the closest passes of non-adjacent
segments (a shortcut needs them within 2δ), each way point's pass (the
speed where the nearest point on the polyline crosses it, the closest
distance to it), the time spent per stretch of 0.1 of arc length (by the
nearest point's arc length, its running maximum) with the mean speeds and
deviations there, and the time from each segment's middle to the next's
(the regions of the corners) for both. The optimum is integrated between
its nodes with its piecewise-constant jerk; jerkplan's plan is sampled every
0.5 ms. Needs numpy and jerkplan (``pip install .``).
"""

import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from through_optimum import random_paths

import jerkplan as jp

dim, kind, csv = int(sys.argv[1]), sys.argv[2], sys.argv[3]
delta = 0.2
pts = next(p for p in random_paths() if p.shape[1] == dim)
seg = np.diff(pts, axis=0)
L = np.linalg.norm(seg, axis=1)
cum = np.concatenate([[0], np.cumsum(L)])
u = seg / L[:, None]
print("segment lengths", np.round(L, 3), "total", round(cum[-1], 3))
print(
    "turns (deg)",
    [
        round(float(np.degrees(np.arccos(np.clip(u[i] @ u[i + 1], -1, 1)))), 1)
        for i in range(len(u) - 1)
    ],
)
for i in range(len(L)):
    for k in range(i + 2, len(L)):
        # closest pass of segments i and k, sampled
        a = pts[i] + np.linspace(0, 1, 2001)[:, None] * seg[i]
        lam = np.clip((a - pts[k]) @ seg[k] / L[k] ** 2, 0, 1)
        d = np.linalg.norm(a - pts[k] - lam[:, None] * seg[k], axis=1).min()
        print(f"  segments {i},{k} closest {d:.3f}")


def project(p):
    best = np.full(len(p), np.inf)
    s = np.zeros(len(p))
    sg = np.zeros(len(p), int)
    for i in range(len(L)):
        lam = np.clip((p - pts[i]) @ seg[i] / L[i] ** 2, 0, 1)
        d = np.linalg.norm(pts[i] + lam[:, None] * seg[i] - p, axis=1)
        better = d < best
        best = np.where(better, d, best)
        s = np.where(better, cum[i] + lam * L[i], s)
        sg = np.where(better, i, sg)
    return best, s, sg


# the optimum: integrate the piecewise-constant jerk between nodes
o = np.genfromtxt(csv, delimiter=",", names=True)
t = o["t"]
P = np.stack([o[f"p{k}"] for k in range(dim)], 1)
V = np.stack([o[f"v{k}"] for k in range(dim)], 1)
A = np.stack([o[f"a{k}"] for k in range(dim)], 1)
J = np.stack([o[f"j{k}"] for k in range(dim)], 1)
ts, ps, vs = [], [], []
for i in range(len(t) - 1):
    h = t[i + 1] - t[i]
    for tau in np.linspace(0, h, 40, endpoint=False):
        ts.append(t[i] + tau)
        ps.append(P[i] + V[i] * tau + A[i] * tau**2 / 2 + J[i] * tau**3 / 6)
        vs.append(V[i] + A[i] * tau + J[i] * tau**2 / 2)
ts.append(t[-1])
ps.append(P[-1])
vs.append(V[-1])
opt = (np.array(ts), np.array(ps), np.array(vs))
nsec = len(L)
n = (len(t) - 1) // nsec
print(
    "optimum T",
    t[-1],
    "sections' times",
    np.round(np.diff(t[::n]), 4),
    "speeds at section ends",
    np.round(o["speed"][::n], 3),
)

lim = (
    jp.Limits(1.0, 2.0, 10.0)
    if kind == "norm"
    else jp.AxisLimits([1.0] * dim, [2.0] * dim, [10.0] * dim)
)
path = jp.plan_path(pts, lim, shape="constant-jerk", tolerance=delta)
sm = path.sample(0.0005)
ours = (np.arange(len(sm)) * 0.0005, np.asarray(sm.p), np.asarray(sm.v))
print("ours T", path.duration)


def report(name, tr):
    tt, p, v = tr
    d, s, _ = project(p)
    sp = np.linalg.norm(v, axis=1)
    print(f"--- {name}: T {tt[-1]:.4f}, max deviation {d.max():.4f}")
    for w in range(1, len(pts) - 1):
        k = np.argmax(s >= cum[w])
        dw = np.linalg.norm(p - pts[w], axis=1)
        m = np.argmin(dw)
        print(
            f"  wp{w}: projection crosses at t {tt[k]:.3f} speed {sp[k]:.3f}; "
            f"closest {dw[m]:.3f} at t {tt[m]:.3f} speed {sp[m]:.3f}"
        )
    return tt, s, sp, d


R = {nm: report(nm, tr) for nm, tr in (("optimum", opt), ("ours", ours))}
# time per arc stretch: bins of 0.1 along the arc
edges = np.unique(np.concatenate([np.arange(0, cum[-1], 0.1), cum]))
print(
    "arc bin            opt time  ours time  diff    opt v   ours v  (mean speeds)  "
    "ours dev opt dev"
)
tot = 0
for a, b in zip(edges[:-1], edges[1:]):
    row = []
    for nm in ("optimum", "ours"):
        tt, s, sp, d = R[nm]
        # first time s >= a, first time s >= b (s is not monotone; use running max)
        sm_ = np.maximum.accumulate(s)
        ta, tb = (
            tt[np.argmax(sm_ >= a - 1e-12)],
            tt[np.argmax(sm_ >= b - 1e-9)] if b < cum[-1] else tt[-1],
        )
        msk = (sm_ >= a) & (sm_ <= b)
        row.append((tb - ta, sp[msk].mean() if msk.any() else 0, d[msk].max() if msk.any() else 0))
    seg_i = np.searchsorted(cum, (a + b) / 2) - 1
    tot += row[1][0] - row[0][0]
    print(
        f"[{a:5.2f},{b:5.2f}] s{seg_i}  {row[0][0]:7.4f}  {row[1][0]:7.4f}  "
        f"{row[1][0] - row[0][0]:+7.4f}  {row[0][1]:6.3f}  {row[1][1]:6.3f}   "
        f"{row[1][2]:.3f} {row[0][2]:.3f}  cum {tot:+.3f}"
    )
mids = [0.0] + [0.5 * (cum[i] + cum[i + 1]) for i in range(len(L))] + [cum[-1]]
out = []
for nm in ("optimum", "ours"):
    tt, s, sp, d = R[nm]
    sm_ = np.maximum.accumulate(s)
    times = [tt[np.argmax(sm_ >= m - 1e-12)] if m < cum[-1] else tt[-1] for m in mids]
    out.append(np.diff(times))
print(
    "REGIONS (start-mid0, corner1 mid0-mid1, corner2, corner3, mid3-end): opt",
    np.round(out[0], 3),
    "ours",
    np.round(out[1], 3),
    "diff",
    np.round(out[1] - out[0], 3),
)
for nm, (_tt, p, v) in (("optimum", opt), ("ours", ours)):
    _, s, _ = project(p)
    sp = np.linalg.norm(v, axis=1)
    sm_ = np.maximum.accumulate(s)
    least = [sp[(sm_ >= a) & (sm_ <= b)].min() for a, b in zip(mids[1:-2], mids[2:-1])]
    print(
        f"{nm}: least speed in each corner's region", np.round(least, 3), "top", round(sp.max(), 3)
    )
print(
    "optimum at its section ends: tangential",
    np.round(o["tangential"][::n], 2),
    "normal",
    np.round(o["normal"][::n], 2),
)
