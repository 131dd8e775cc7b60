//! The exact peak velocity of a segment (SPEC §4): the root of
//! `S(v) = dist(v1 → v) + dist(v → v2) = D` on `[max(v1, v2), vmax]`.
//!
//! The thesis (case 2b) avoids this quartic with a template estimate; we
//! solve it exactly. With `v_lo = max(v1, v2)`, `δ = v_lo − min(v1, v2)` and
//! the change of variable `v = v_lo + x²`, each ramp's duration is
//! `2·sqrt(c/j)·sqrt(w)` (pulse) or `w/a + T_max` (sustained) with `w = x²`
//! or `x² + δ`, so `S(x)` is continuously differentiable, increasing, with a
//! finite slope at `x = 0` (where `S(v)` itself has an infinite one).
//!
//! Method: safeguarded Newton on `x` in the bracket `[0, sqrt(vmax − v_lo)]`
//! (Numerical Recipes' `rtsafe`, the book thesis ref. [23] cites): a Newton
//! step that leaves the bracket or fails to halve the previous step is
//! replaced by a bisection. Work bound: at most
//! [`crate::tolerance::ROOT_MAX_ITERATIONS`] = 64 iterations of one `S`, one
//! `S'` (about 40 flops and 2 square roots); the property tests measure the
//! worst case actually reached (see README).

use crate::ramp::RampKinematics;
use crate::tolerance::{ROOT_MAX_ITERATIONS, ROOT_RELATIVE};

/// `S(x)` and `dS/dx` at `v = v_lo + x²`.
fn s_and_slope(k: &RampKinematics, v_lo: f64, v_min: f64, x: f64) -> (f64, f64) {
    let v = v_lo + x * x;
    let mut s = 0.0;
    let mut ds = 0.0;
    for va in [v_lo, v_min] {
        let w = v - va;
        let dur = k.duration(w);
        s += 0.5 * (va + v) * dur;
        // d/dx [(va + v)/2 · dur(w)] with dv/dx = dw/dx = 2x.
        ds += x * dur + (va + v) * k.duration_slope_times(w, x);
    }
    (s, ds)
}

/// The peak velocity `v` with `S(v) = d`, given `S(v_lo) ≤ d < S(v_hi)`,
/// and the number of iterations it took.
pub(crate) fn solve(k: &RampKinematics, v1: f64, v2: f64, v_hi: f64, d: f64) -> (f64, u32) {
    let v_lo = v1.max(v2);
    let v_min = v1.min(v2);
    let mut lo = 0.0_f64;
    let mut hi = libm::sqrt((v_hi - v_lo).max(0.0));
    // Absolute scale of the bracket: a root near x = 0 never satisfies a
    // criterion relative to x alone.
    let x_scale = hi;
    let mut x = hi;
    let mut dx_old = hi - lo;
    let mut dx = dx_old;
    let mut iterations = 0;
    while iterations < ROOT_MAX_ITERATIONS {
        iterations += 1;
        let (s, ds) = s_and_slope(k, v_lo, v_min, x);
        let f = s - d;
        if f == 0.0 {
            break;
        }
        if f < 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        let newton_ok = ds > 0.0 && {
            let x_new = x - f / ds;
            x_new > lo && x_new < hi && libm::fabs(2.0 * f) <= libm::fabs(dx_old * ds)
        };
        dx_old = dx;
        if newton_ok {
            dx = f / ds;
            x -= dx;
        } else {
            dx = 0.5 * (hi - lo);
            x = lo + dx;
        }
        if libm::fabs(dx) <= ROOT_RELATIVE * x || hi - lo <= ROOT_RELATIVE * x_scale {
            break;
        }
    }
    (v_lo + x * x, iterations)
}
