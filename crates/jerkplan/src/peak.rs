//! The exact peak velocity of a segment (design §4): the root of
//! `S(v) = dist(v1 → v) + dist(v → v2) = D` on `[max(v1, v2), vmax]`.
//!
//! The thesis (case 2b) avoids this quartic with a template estimate; we
//! solve it exactly. With `v_lo = max(v1, v2)`, `δ = v_lo − min(v1, v2)` and
//! the change of variable `v = v_lo + x²`, each ramp's duration is
//! `2·sqrt(c/j)·sqrt(w)` (pulse) or `w/a + T_max` (sustained) with `w = x²`
//! or `x² + δ`, so `S(x)` is continuously differentiable, increasing, with a
//! finite slope at `x = 0` (where `S(v)` itself has an infinite one).
//!
//! Method: see [`solve`]: safeguarded Newton on `ln x`. Work bound: at
//! most [`crate::tolerance::ROOT_MAX_ITERATIONS`] = 64 iterations of one
//! `E`, one `E'` and two logarithms (about 60 flops, 3 square roots, an
//! exponential and a logarithm each); measured worst case 8 iterations
//! over 3,000,000 random requests (`tests/properties.rs`), 6 over the
//! boundary grid.

use crate::ramp::RampKinematics;
use crate::tolerance::{ROOT_MAX_ITERATIONS, ROOT_RELATIVE, ROOT_RESIDUAL};

/// `dS/dx` at `v = v_lo + x²`. The velocity changes are formed as `x²`
/// and `x² + δ`, never as `v − v_a`: that difference loses all digits of a
/// tiny `x²` next to a large `v_lo`.
fn slope(k: &RampKinematics, v_lo: f64, v_min: f64, x: f64) -> f64 {
    let x2 = x * x;
    let v = v_lo + x2;
    let mut ds = 0.0;
    for (va, w) in [(v_lo, x2), (v_min, x2 + (v_lo - v_min))] {
        // d/dx [(va + v)/2 · dur(w)] with dv/dx = dw/dx = 2x.
        ds += x * k.duration(w) + (va + v) * k.duration_slope_times(w, x);
    }
    ds
}

/// `E(x) = S(x) − S(0)`: the distance the peak adds to the direct ramp,
/// computed term by term so that a tiny `x` keeps full relative precision:
/// `E = (2v_lo + x²)/2·dur(x²) + x²/2·dur(x² + δ) + (v_lo + v_min)/2·(dur(x² + δ) − dur(δ))`.
fn excess(k: &RampKinematics, v_lo: f64, v_min: f64, x: f64) -> f64 {
    let (x2, delta) = (x * x, v_lo - v_min);
    0.5 * (2.0 * v_lo + x2) * k.duration(x2)
        + 0.5 * x2 * k.duration(x2 + delta)
        + 0.5 * (v_lo + v_min) * k.duration_increase(delta, x2)
}

/// The solution of `S = d`: `v_peak = v_lo + x²`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Peak {
    /// `sqrt(v_peak − v_lo)`: the ramps are built from `x²` and `x² + δ`
    /// directly, so that rounding `v_peak` cannot move the end point.
    pub x: f64,
    /// `S(x)`, the distance of the two ramps.
    pub distance: f64,
    /// Iterations taken.
    pub iterations: u32,
}

/// The root of `S(x) = d`, given `S(0) = direct ≤ d < S(x_hi)` with
/// `x_hi = sqrt(v_hi − v_lo)`.
///
/// Safeguarded Newton (Numerical Recipes' `rtsafe`, the book the thesis
/// cites as ref. [23]) on `g(y) = ln E(e^y) − ln(d − direct)`, `y = ln x`:
/// `E` grows like a power of `x` in every regime (x¹ near a moving start, x³
/// from rest, x² once sustained), so `g` is nearly linear in `y` and Newton
/// converges in a few steps from anywhere, for roots from 1e-150 to `x_hi`
/// alike. `E` is convex with `E(0) = 0`, so `E(x) ≤ x·E(x_hi)/x_hi`, which
/// brackets the root below by `x_hi·(d − direct)/E(x_hi)`. A Newton step
/// that leaves the bracket or stalls is replaced by a bisection.
pub(crate) fn solve(k: &RampKinematics, v1: f64, v2: f64, v_hi: f64, d: f64, direct: f64) -> Peak {
    let v_lo = v1.max(v2);
    let v_min = v1.min(v2);
    let r = d - direct;
    let x_hi = libm::sqrt((v_hi - v_lo).max(0.0));
    let e_hi = excess(k, v_lo, v_min, x_hi);
    let ln_r = libm::log(r);
    let mut hi = libm::log(x_hi);
    let mut lo = libm::log(x_hi * (r / e_hi))
        .max(libm::log(f64::MIN_POSITIVE))
        .min(hi);
    let mut y = lo;
    let mut dy_old = hi - lo;
    let mut iterations = 0;
    while iterations < ROOT_MAX_ITERATIONS {
        iterations += 1;
        let x = libm::exp(y);
        let e = excess(k, v_lo, v_min, x);
        let ds = slope(k, v_lo, v_min, x);
        if !(e > 0.0) {
            lo = y;
            y = 0.5 * (lo + hi);
            continue;
        }
        let g = libm::log(e) - ln_r;
        // Converged: E matches d − direct to a few ulps (the cruise, or the
        // last piece at round-off level, takes up the rest). E itself is a
        // sum of a few rounded terms, so g cannot resolve much below this.
        if libm::fabs(g) <= ROOT_RESIDUAL {
            break;
        }
        if g < 0.0 {
            lo = y;
        } else {
            hi = y;
        }
        // dg/dy = x·E'(x)/E(x).
        let dg = x * ds / e;
        let newton = y - g / dg;
        let dy = if dg > 0.0
            && newton > lo
            && newton < hi
            && libm::fabs(2.0 * g) <= libm::fabs(dy_old * dg)
        {
            g / dg
        } else {
            y - 0.5 * (lo + hi)
        };
        dy_old = dy;
        y -= dy;
        // y itself resolves only to its ulp: tolerances relative to |y|.
        let y_tol = ROOT_RELATIVE * libm::fabs(y).max(1.0);
        if libm::fabs(dy) <= y_tol || hi - lo <= y_tol {
            break;
        }
    }
    let x = libm::exp(y);
    Peak {
        x,
        distance: direct + excess(k, v_lo, v_min, x),
        iterations,
    }
}
