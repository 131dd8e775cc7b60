//! A curved corner of a tube path (design §14, "Curved corners"): a
//! quintic Bézier `x(u)` from the entry point `A = p − e·u_1` to the exit
//! point `B = p + e·u_2`, tangent to both segments with zero curvature at
//! both ends, played as `x(u(t))` by ONE 1-D profile `u(t)` of design §8
//! from `(0, s_in, 0)` to `(L, s_out, 0)`.
//!
//! `A` and `B` may also lie off the polyline, moved sideways by the
//! offsets of their segments (design §14: the lines there are moved alike).
//! The control points are `P_0 = A`, `P_1 = A + h·u_1`, `P_2 = A + 2h·u_1`,
//! `P_3 = B − 2h·u_2`, `P_4 = B − h·u_2`, `P_5 = B` with `h = r·e` (`r` the
//! corner's handle), and `u = L·w` with `L = 5h`, so `dx/du = u_1` at `A`
//! and `u_2` at `B` (the speed is `u̇` there, the lines' speed) and
//! `d²x/du² = 0` at both ends (`P_0, P_1, P_2` and `P_3, P_4, P_5`
//! collinear): the acceleration `x'·ü + x''·u̇²` is 0 where the corner meets
//! its lines, as theirs is.
//!
//! The limits are kept by the chain rule of the dense spline (design §14):
//! with `D1`, `D2`, `D3` bounds on `|x'|`, `|x''|`, `|x'''|` over the curve
//! (the largest norm, or per axis absolute value, of the Bernstein
//! coefficients of each derivative: a norm is convex, so a Bézier's lies
//! under its control points') and the profile's own hard limits `V`, `A`,
//! `J` (design §7), per norm or axis
//! `D1·V ≤ vmax`, `D1·A + D2·V² ≤ amax`, `D1·J + 3·D2·V·A + D3·V³ ≤ jmax`.
//! Unlike the motion of design §10 inside a box inscribed in the norm ball,
//! the acceleration may point anywhere in the ball.
//!
//! The profile must move forwards only (the bounds hold for `u` in
//! `[0, L]`): it is checked at [`TUBE_BEND_SAMPLES`] samples `h` apart, where
//! `(v_k + v_{k+1})/2 > A·h/2` proves `u̇ > 0` between them (`|ü| ≤ A`, so
//! `u̇(t) ≥ max(v_k − A·(t − t_k), v_{k+1} − A·(t_{k+1} − t))`, whose
//! smallest value is that average less `A·h/2`).
//!
//! [`TUBE_BEND_SAMPLES`]: crate::tube::TUBE_BEND_SAMPLES

use crate::limits::Limits;
use crate::motion::{plan_motion, Motion, MotionLimits, Target, MAX_AXES};
use crate::path::PathLimits;
use crate::shape::Shape;
use crate::spline::shrunk_limits;
use crate::tube::TUBE_BEND_BOUND_SAMPLES;
use libm::{cbrt, fabs, sqrt};

/// A curved corner's quintic: power-basis coefficients in `w = u/L` and
/// the parameter length `L` (0: no curve).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Bend {
    pub(crate) c: [[f64; MAX_AXES]; 6],
    pub(crate) len: f64,
}

/// Bounds on `|x'|`, `|x''|`, `|x'''|` (in `u`): one entry under norm
/// limits, one per axis under per-axis limits.
#[derive(Clone, Copy, Default)]
pub(crate) struct BendBounds {
    pub(crate) d: [[f64; MAX_AXES]; 3],
}

/// Entry `k` of a vector of coefficients `f(q_axis)`: its norm under norm
/// limits, axis `k`'s absolute value per axis.
fn value(
    q: &[[[f64; 5]; 4]; MAX_AXES],
    dim: usize,
    limits: &PathLimits<'_>,
    k: usize,
    f: impl Fn(&[[f64; 5]; 4]) -> f64,
) -> f64 {
    match limits {
        PathLimits::Norm(_) => sqrt(q.iter().take(dim).map(|qk| f(qk) * f(qk)).sum()),
        PathLimits::PerAxis(_) => q.get(k).map_or(0.0, |qk| fabs(f(qk))),
    }
}

fn entries(limits: &PathLimits<'_>, dim: usize) -> usize {
    match limits {
        PathLimits::Norm(_) => 1,
        PathLimits::PerAxis(_) => dim.min(MAX_AXES),
    }
}

impl Bend {
    /// The curve from `a` (tangent `u1`) to `b` (tangent `u2`) with handle
    /// `h` (in length: the inner control points `h` and `2h` from the
    /// ends), with its bounds under `limits`.
    pub(crate) fn new(
        ends: [&[f64; MAX_AXES]; 2],
        u1: &[f64; MAX_AXES],
        u2: &[f64; MAX_AXES],
        h: f64,
        limits: &PathLimits<'_>,
        dim: usize,
    ) -> Option<(Bend, BendBounds)> {
        if !(h > 0.0 && h.is_finite()) {
            return None;
        }
        let [pa, pb] = ends;
        let mut bend = Bend {
            len: 5.0 * h,
            ..Bend::default()
        };
        let mut points = [[0.0; 6]; MAX_AXES];
        for k in 0..MAX_AXES {
            let (a, b) = (pa[k], pb[k]);
            let q = [
                a,
                a + h * u1[k],
                a + 2.0 * h * u1[k],
                b - 2.0 * h * u2[k],
                b - h * u2[k],
                b,
            ];
            points[k] = q;
            // Bernstein to power basis; the `w²` term is
            // `10·(P_2 − 2P_1 + P_0)`, exactly 0 here (zero curvature at
            // `A`), so it is written as such rather than rounded.
            bend.c[0][k] = q[0];
            bend.c[1][k] = 5.0 * (q[1] - q[0]);
            bend.c[2][k] = 0.0;
            bend.c[3][k] = 10.0 * (q[3] - 3.0 * q[2] + 3.0 * q[1] - q[0]);
            bend.c[4][k] = 5.0 * (q[4] - 4.0 * q[3] + 6.0 * q[2] - 4.0 * q[1] + q[0]);
            bend.c[5][k] = q[5] - 5.0 * q[4] + 10.0 * q[3] - 10.0 * q[2] + 5.0 * q[1] - q[0];
        }
        let bounds = bend.bounds(&points, limits, dim);
        Some((bend, bounds))
    }

    /// `x`, `dx/du`, `d²x/du²`, `d³x/du³` of axis `k` at parameter `u`
    /// (clamped to `[0, L]`).
    pub(crate) fn derivatives(&self, k: usize, u: f64) -> [f64; 4] {
        let w = (u / self.len).clamp(0.0, 1.0);
        let c = [0, 1, 2, 3, 4, 5].map(|i| self.c[i][k]);
        let (l1, l2) = (1.0 / self.len, 1.0 / (self.len * self.len));
        let l3 = l2 * l1;
        [
            c[0] + w * (c[1] + w * (c[2] + w * (c[3] + w * (c[4] + w * c[5])))),
            l1 * (c[1] + w * (2.0 * c[2] + w * (3.0 * c[3] + w * (4.0 * c[4] + w * 5.0 * c[5])))),
            l2 * (2.0 * c[2] + w * (6.0 * c[3] + w * (12.0 * c[4] + w * 20.0 * c[5]))),
            l3 * (6.0 * c[3] + w * (24.0 * c[4] + w * 60.0 * c[5])),
        ]
    }

    /// `D1`, `D2`, `D3` of the curve with control points `points` (per
    /// axis) under `limits` (module docs): the largest norm (or
    /// per axis absolute value) of each derivative's Bernstein
    /// coefficients, `dx/du` of degree 4, `d²x/du²` of 3, `d³x/du³` of 2.
    fn bounds(
        &self,
        points: &[[f64; 6]; MAX_AXES],
        limits: &PathLimits<'_>,
        dim: usize,
    ) -> BendBounds {
        let dim = dim.min(MAX_AXES);
        // Per axis: the Bernstein coefficients of each derivative in `u`,
        // `dx/du` (degree 4) to `d⁴x/du⁴` (degree 1).
        let mut q = [[[0.0; 5]; 4]; MAX_AXES];
        for (k, qk) in q.iter_mut().enumerate().take(dim) {
            let p = points[k];
            for (i, x) in qk[0].iter_mut().enumerate() {
                *x = 5.0 * (p[i + 1] - p[i]) / self.len;
            }
            for m in 1..4 {
                let degree = 5 - m;
                for i in 0..degree {
                    qk[m][i] = degree as f64 * (qk[m - 1][i + 1] - qk[m - 1][i]) / self.len;
                }
            }
        }
        let n = entries(limits, dim);
        // The hulls: a norm (or absolute value) is convex, so a Bézier's
        // lies under its largest coefficient's.
        let mut hull = [[0.0f64; MAX_AXES]; 4];
        for (m, hm) in hull.iter_mut().enumerate() {
            for i in 0..5 - m {
                for (k, h) in hm.iter_mut().enumerate().take(n) {
                    *h = h.max(value(&q, dim, limits, k, |qk| qk[m][i]));
                }
            }
        }
        // Tighter, from samples: `|x⁽ᵐ⁾|` is Lipschitz in `u` with the
        // bound on `|x⁽ᵐ⁺¹⁾|`, so between two samples `Δu` apart it is at
        // most their mean plus that bound times `Δu/2`. From the third
        // derivative down (the fourth, linear, is exact at its ends), each
        // using the tighter bound of the next.
        let du = self.len / TUBE_BEND_BOUND_SAMPLES as f64;
        let mut b = BendBounds::default();
        let mut next = hull[3];
        for m in (0..3).rev() {
            let mut top = [0.0f64; MAX_AXES];
            let mut prev = [0.0f64; MAX_AXES];
            for s in 0..=TUBE_BEND_BOUND_SAMPLES {
                let u = du * s as f64;
                let mut d = [0.0; MAX_AXES];
                for (k, dk) in d.iter_mut().enumerate().take(dim) {
                    *dk = self.derivatives(k, u)[m + 1];
                }
                for k in 0..n {
                    let f = match limits {
                        PathLimits::Norm(_) => sqrt(d.iter().take(dim).map(|x| x * x).sum()),
                        PathLimits::PerAxis(_) => fabs(d[k]),
                    };
                    if s > 0 {
                        top[k] = top[k].max(0.5 * (prev[k] + f) + 0.5 * next[k] * du);
                    }
                    prev[k] = f;
                }
            }
            for k in 0..n {
                b.d[m][k] = hull[m][k].min(top[k]);
            }
            next = b.d[m];
        }
        b
    }

    /// The largest speed `u̇` the bounds allow at all:
    /// `min(vmax/D1, √(amax/D2), ∛(jmax/D3))` over the entries.
    pub(crate) fn speed_cap(b: &BendBounds, limits: &PathLimits<'_>, dim: usize) -> f64 {
        let mut cap = f64::INFINITY;
        for k in 0..entries(limits, dim) {
            let [vm, am, jm] = shrunk_limits(limits, k);
            let [d1, d2, d3] = [0, 1, 2].map(|m| b.d[m][k]);
            if d1 > 0.0 {
                cap = cap.min(vm / d1);
            }
            if d2 > 0.0 {
                cap = cap.min(sqrt(am / d2));
            }
            if d3 > 0.0 {
                cap = cap.min(cbrt(jm / d3));
            }
        }
        cap
    }

    /// The largest `u̇` any profile of [`Bend::profile_limits`] may have:
    /// `min(vmax/D1)` over the entries (it refuses a speed above it).
    pub(crate) fn top_speed(b: &BendBounds, limits: &PathLimits<'_>, dim: usize) -> f64 {
        let mut top = f64::INFINITY;
        for k in 0..entries(limits, dim) {
            let [vm, _, _] = shrunk_limits(limits, k);
            if b.d[0][k] > 0.0 {
                top = top.min(vm / b.d[0][k]);
            }
        }
        top
    }

    /// The profile's limits at speed `v`: `A` a share `share` of the
    /// acceleration the bounds leave at `v`, `J` all the jerk left at `v`
    /// and `A` (module docs); `None` if nothing is left.
    pub(crate) fn profile_limits(
        b: &BendBounds,
        limits: &PathLimits<'_>,
        dim: usize,
        v: f64,
        share: f64,
    ) -> Option<Limits> {
        let (mut a_left, mut v_top) = (f64::INFINITY, f64::INFINITY);
        let n = entries(limits, dim);
        for k in 0..n {
            let [vm, am, _] = shrunk_limits(limits, k);
            let [d1, d2, _] = [0, 1, 2].map(|m| b.d[m][k]);
            if d1 > 0.0 {
                v_top = v_top.min(vm / d1);
                a_left = a_left.min((am - d2 * v * v) / d1);
            }
        }
        let a = share * a_left;
        let mut j_left = f64::INFINITY;
        for k in 0..n {
            let [_, _, jm] = shrunk_limits(limits, k);
            let [d1, d2, d3] = [0, 1, 2].map(|m| b.d[m][k]);
            if d1 > 0.0 {
                j_left = j_left.min((jm - 3.0 * d2 * v * a - d3 * v * v * v) / d1);
            }
        }
        if !(v <= v_top) {
            return None;
        }
        Limits::positive(v, a, j_left).ok()
    }

    /// The profile along the curve from `s_in` to `s_out` (both > 0) under
    /// `lim`, if it moves forwards only (module docs).
    pub(crate) fn profile(
        &self,
        lim: &Limits,
        shape: Shape,
        s_in: f64,
        s_out: f64,
        samples: usize,
    ) -> Option<Motion> {
        let usable = shape.usable_max_velocity(lim);
        if !(s_in > 0.0 && s_out > 0.0 && s_in <= usable && s_out <= usable) {
            return None;
        }
        let target = Target::Position {
            p2: &[self.len],
            v2: &[s_out],
        };
        let m = plan_motion(
            &[0.0],
            &[s_in],
            &[0.0],
            &target,
            &MotionLimits::Same(*lim),
            crate::tube::options(shape),
        )
        .ok()?;
        let t = m.duration();
        let h = t / samples as f64;
        let mut prev = s_in;
        for k in 1..=samples {
            let v = m.axis_at(0, h * k as f64).map_or(f64::NAN, |s| s.v);
            if !(0.5 * (prev + v) > 0.5 * lim.max_acceleration() * h) {
                return None;
            }
            prev = v;
        }
        Some(m)
    }
}

/// The state of a curved corner at `t` into it: `x(u)` with the chain rule
/// (module docs), into the path's axes.
#[allow(clippy::too_many_arguments)]
pub(crate) fn eval(
    m: &Motion,
    bend: &Bend,
    dim: usize,
    t: f64,
    p: &mut [f64],
    v: &mut [f64],
    a: &mut [f64],
    j: &mut [f64],
) {
    let Some(s) = m.axis_at(0, t) else {
        return;
    };
    for k in 0..dim.min(MAX_AXES) {
        let [x, x1, x2, x3] = bend.derivatives(k, s.p);
        let out = [
            x,
            x1 * s.v,
            x1 * s.a + x2 * s.v * s.v,
            x1 * s.j + 3.0 * x2 * s.v * s.a + x3 * s.v * s.v * s.v,
        ];
        for (o, y) in [&mut *p, &mut *v, &mut *a, &mut *j].into_iter().zip(out) {
            if let Some(o) = o.get_mut(k) {
                *o = y;
            }
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::path::AxisLimits;

    fn norm(x: &[f64]) -> f64 {
        sqrt(x.iter().map(|y| y * y).sum())
    }

    /// A corner of 100° moved off its way point at both ends, in 3-D.
    fn corner(limits: &PathLimits<'_>) -> (Bend, BendBounds) {
        let u1 = [1.0, 0.0, 0.0];
        let (c, s) = (libm::cos(1.745), libm::sin(1.745));
        let u2 = [c, s * 0.6, s * 0.8];
        let mut a3 = [0.0; MAX_AXES];
        let mut b3 = [0.0; MAX_AXES];
        let (mut v1, mut v2) = ([0.0; MAX_AXES], [0.0; MAX_AXES]);
        for k in 0..3 {
            v1[k] = u1[k];
            v2[k] = u2[k];
            a3[k] = -0.4 * u1[k] + [0.0, 0.01, -0.02][k];
            b3[k] = 0.4 * u2[k] + [0.0, 0.02, 0.01][k];
        }
        Bend::new([&a3, &b3], &v1, &v2, 0.35 * 0.4, limits, 3).unwrap()
    }

    #[test]
    fn the_bounds_hold_and_the_profile_keeps_every_limit() {
        let l = Limits::new(1.0, 2.0, 10.0).unwrap();
        let (v, a, j) = ([1.0, 0.8, 1.2], [2.0, 1.5, 2.5], [10.0, 8.0, 12.0]);
        let axes = AxisLimits::new(&v, &a, &j).unwrap();
        for limits in [PathLimits::Norm(l), PathLimits::PerAxis(axes)] {
            let (bend, b) = corner(&limits);
            let n = entries(&limits, 3);
            // Every bound above the derivative at 20,000 points.
            for s in 0..=20_000 {
                let u = bend.len * s as f64 / 20_000.0;
                let d: [[f64; 3]; 4] = {
                    let mut d = [[0.0; 3]; 4];
                    for k in 0..3 {
                        let x = bend.derivatives(k, u);
                        for m in 0..4 {
                            d[m][k] = x[m];
                        }
                    }
                    d
                };
                for m in 0..3 {
                    for k in 0..n {
                        let f = if n == 1 {
                            norm(&d[m + 1])
                        } else {
                            d[m + 1][k].abs()
                        };
                        assert!(f <= b.d[m][k] * (1.0 + 1e-12), "m {m} k {k} at {u}: {f}");
                    }
                }
            }
            // A profile that slows from 0.8 to 0.3 of its top speed: every
            // limit at 20,000 samples of the corner.
            let cap = Bend::speed_cap(&b, &limits, 3);
            let lim = Bend::profile_limits(&b, &limits, 3, 0.6 * cap, 0.5).unwrap();
            let m = bend
                .profile(&lim, Shape::ConstantJerk, 0.6 * cap, 0.2 * cap, 128)
                .unwrap();
            let t_end = m.duration();
            for s in 0..=20_000 {
                let t = t_end * s as f64 / 20_000.0;
                let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
                eval(&m, &bend, 3, t, &mut p, &mut v, &mut a, &mut j);
                match limits {
                    PathLimits::Norm(l) => {
                        assert!(norm(&v) <= l.max_velocity() * (1.0 + 1e-12));
                        assert!(norm(&a) <= l.max_acceleration() * (1.0 + 1e-12));
                        assert!(norm(&j) <= l.max_jerk() * (1.0 + 1e-12));
                    }
                    PathLimits::PerAxis(_) => {
                        for k in 0..3 {
                            assert!(v[k].abs() <= [1.0, 0.8, 1.2][k] * (1.0 + 1e-12));
                            assert!(a[k].abs() <= [2.0, 1.5, 2.5][k] * (1.0 + 1e-12));
                            assert!(j[k].abs() <= [10.0, 8.0, 12.0][k] * (1.0 + 1e-12));
                        }
                    }
                }
            }
            // It ends at its exit point, at the exit speed along `u2`.
            let (mut p, mut v) = ([0.0; 3], [0.0; 3]);
            eval(
                &m,
                &bend,
                3,
                t_end,
                &mut p,
                &mut v,
                &mut [0.0; 3],
                &mut [0.0; 3],
            );
            let (c, s) = (libm::cos(1.745), libm::sin(1.745));
            let want = [0.4 * c, 0.4 * s * 0.6 + 0.02, 0.4 * s * 0.8 + 0.01];
            for k in 0..3 {
                assert!((p[k] - want[k]).abs() < 1e-12, "{p:?}");
            }
            assert!((norm(&v) - 0.2 * cap).abs() < 1e-9 * cap);
        }
    }

    #[test]
    fn a_profile_that_would_move_backwards_is_refused() {
        let limits = PathLimits::Norm(Limits::new(1.0, 2.0, 10.0).unwrap());
        let (bend, b) = corner(&limits);
        let cap = Bend::speed_cap(&b, &limits, 3);
        let lim = Bend::profile_limits(&b, &limits, 3, 0.9 * cap, 0.5).unwrap();
        // A stop at either end is not moving forwards there.
        assert!(bend
            .profile(&lim, Shape::ConstantJerk, 0.0, 0.5 * cap, 128)
            .is_none());
        assert!(bend
            .profile(&lim, Shape::ConstantJerk, 0.5 * cap, 0.0, 128)
            .is_none());
        // Past the top speed the bounds do not hold.
        assert!(Bend::profile_limits(&b, &limits, 3, 1.01 * cap, 0.5).is_none());
    }
}
