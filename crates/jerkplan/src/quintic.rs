//! One quintic piece, eq. 1 in local time `τ = t − t0` (eq. 13 with `t1 = 0`:
//! `b0 = x1, b1 = v1, b2 = a1/2`), its evaluation, and the analytic extrema
//! of its velocity, acceleration and jerk over the piece.

use libm::{fabs, sqrt};

/// Position, velocity, acceleration and jerk at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct State {
    /// Position.
    pub p: f64,
    /// Velocity.
    pub v: f64,
    /// Acceleration.
    pub a: f64,
    /// Jerk.
    pub j: f64,
}

/// `p(τ) = b0 + b1·τ + … + b5·τ⁵` on `τ ∈ [0, duration]`, starting at `t0`.
///
/// ```
/// use jerkplan::Quintic;
/// // p = τ³ on [0, 2]: p(1) = 1, v(1) = 3, a(1) = 6, j = 6.
/// let q = Quintic::new(0.0, 2.0, [0.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
/// let s = q.at_local(1.0);
/// assert_eq!((s.p, s.v, s.a, s.j), (1.0, 3.0, 6.0, 6.0));
/// assert_eq!(q.max_abs_velocity(), 12.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Quintic {
    /// Start time of the piece within its trajectory.
    pub t0: f64,
    /// Length of the piece in time.
    pub duration: f64,
    /// `b0..b5` in local time.
    pub coefficients: [f64; 6],
}

impl Quintic {
    /// A piece from its start time, duration and local coefficients.
    pub const fn new(t0: f64, duration: f64, coefficients: [f64; 6]) -> Self {
        Quintic {
            t0,
            duration,
            coefficients,
        }
    }

    /// The state at local time `tau` (Horner form; no clamping).
    ///
    /// The derivative factors multiply the coefficients, never `tau`:
    /// `tau * 5.0 * b5` would overflow to `inf · 0 = NaN` on a cruise piece
    /// longer than ~3.6e307 (found by `tests/no_panic.rs`).
    pub fn at_local(&self, tau: f64) -> State {
        let [b0, b1, b2, b3, b4, b5] = self.coefficients;
        State {
            p: b0 + tau * (b1 + tau * (b2 + tau * (b3 + tau * (b4 + tau * b5)))),
            v: b1 + tau * (2.0 * b2 + tau * (3.0 * b3 + tau * (4.0 * b4 + tau * (5.0 * b5)))),
            a: 2.0 * b2 + tau * (6.0 * b3 + tau * (12.0 * b4 + tau * (20.0 * b5))),
            j: 6.0 * b3 + tau * (24.0 * b4 + tau * (60.0 * b5)),
        }
    }

    /// The largest |jerk| on the piece: jerk is quadratic, so the endpoints
    /// and the vertex.
    pub fn max_abs_jerk(&self) -> f64 {
        let [_, _, _, b3, b4, b5] = self.coefficients;
        let j = |t: f64| fabs(6.0 * b3 + t * (24.0 * b4 + t * (60.0 * b5)));
        let mut m = j(0.0).max(j(self.duration));
        if b5 != 0.0 {
            // j' = 24 b4 + 120 b5 τ = 0.
            let t = -24.0 * b4 / (120.0 * b5);
            if t > 0.0 && t < self.duration {
                m = m.max(j(t));
            }
        }
        m
    }

    /// The largest |acceleration| on the piece: at the endpoints and at the
    /// real roots of the (quadratic) jerk inside it.
    pub fn max_abs_acceleration(&self) -> f64 {
        let [_, _, b2, b3, b4, b5] = self.coefficients;
        let a = |t: f64| fabs(2.0 * b2 + t * (6.0 * b3 + t * (12.0 * b4 + t * (20.0 * b5))));
        let mut m = a(0.0).max(a(self.duration));
        for t in quadratic_roots(60.0 * b5, 24.0 * b4, 6.0 * b3)
            .into_iter()
            .flatten()
        {
            if t > 0.0 && t < self.duration {
                m = m.max(a(t));
            }
        }
        m
    }

    /// The largest |velocity| on the piece: at the endpoints and at the real
    /// roots of the (cubic) acceleration, found by bisection inside each
    /// interval where the acceleration is monotone (between jerk roots).
    pub fn max_abs_velocity(&self) -> f64 {
        let [_, b1, b2, b3, b4, b5] = self.coefficients;
        let v =
            |t: f64| fabs(b1 + t * (2.0 * b2 + t * (3.0 * b3 + t * (4.0 * b4 + t * (5.0 * b5)))));
        let acc = |t: f64| 2.0 * b2 + t * (6.0 * b3 + t * (12.0 * b4 + t * (20.0 * b5)));
        let h = self.duration;
        let mut knots = [0.0, h, h, h];
        let mut n = 1;
        for t in quadratic_roots(60.0 * b5, 24.0 * b4, 6.0 * b3)
            .into_iter()
            .flatten()
        {
            if t > 0.0 && t < h {
                knots[n] = t;
                n += 1;
            }
        }
        if n == 3 && knots[1] > knots[2] {
            knots.swap(1, 2);
        }
        knots[n] = h;
        let mut m = v(0.0).max(v(h));
        for w in knots[..=n].windows(2) {
            let (mut lo, mut hi) = (w[0], w[1]);
            let (flo, fhi) = (acc(lo), acc(hi));
            if flo == 0.0 || fhi == 0.0 || (flo < 0.0) == (fhi < 0.0) {
                m = m.max(v(lo)).max(v(hi));
                continue;
            }
            // 80 halvings: far below one ulp of any interval in a double.
            for _ in 0..80 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                if (acc(mid) < 0.0) == (flo < 0.0) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            m = m.max(v(lo)).max(v(hi));
        }
        m
    }
}

impl Quintic {
    /// The smallest and largest position on the piece, exact (design §14:
    /// a line's overshoot past its segment's ends): at the ends and at the
    /// real roots of the (quartic) velocity. The velocity is monotone
    /// between the roots of the (cubic) acceleration, which is monotone
    /// between the roots of the (quadratic) jerk, so each root is isolated
    /// in a monotone interval and found by bisection to adjacent doubles,
    /// as in [`Quintic::max_abs_velocity`]: at most 3 + 4 searches of at
    /// most 80 halvings.
    ///
    /// ```
    /// use jerkplan::Quintic;
    /// // p = τ − τ³ on [0, 2]: the velocity 1 − 3τ² vanishes at 1/√3.
    /// let q = Quintic::new(0.0, 2.0, [0.0, 1.0, 0.0, -1.0, 0.0, 0.0]);
    /// let (lo, hi) = q.position_range();
    /// assert_eq!(lo, -6.0);
    /// let t = 1.0 / 3f64.sqrt();
    /// assert!((hi - (t - t * t * t)).abs() < 1e-15);
    /// ```
    pub fn position_range(&self) -> (f64, f64) {
        let [_, b1, b2, b3, b4, b5] = self.coefficients;
        let h = self.duration;
        let acc = |t: f64| 2.0 * b2 + t * (6.0 * b3 + t * (12.0 * b4 + t * (20.0 * b5)));
        let vel = |t: f64| b1 + t * (2.0 * b2 + t * (3.0 * b3 + t * (4.0 * b4 + t * (5.0 * b5))));
        // The jerk's roots split the piece where the acceleration is monotone.
        let mut jerk_knots = [0.0; 4];
        let mut n = 1;
        for t in quadratic_roots(60.0 * b5, 24.0 * b4, 6.0 * b3)
            .into_iter()
            .flatten()
        {
            if t > 0.0 && t < h {
                jerk_knots[n] = t;
                n += 1;
            }
        }
        if n == 3 && jerk_knots[1] > jerk_knots[2] {
            jerk_knots.swap(1, 2);
        }
        jerk_knots[n] = h;
        // The acceleration's roots split it where the velocity is monotone.
        let mut acc_knots = [0.0; 5];
        let mut m = 1;
        for w in jerk_knots[..=n].windows(2) {
            if let Some((t, _)) = monotone_root(&acc, w[0], w[1]) {
                if t > acc_knots[m - 1] && t < h {
                    acc_knots[m] = t;
                    m += 1;
                }
            }
        }
        acc_knots[m] = h;
        let pos = |t: f64| self.at_local(t).p;
        let (mut lo, mut hi) = (pos(0.0).min(pos(h)), pos(0.0).max(pos(h)));
        for w in acc_knots[..=m].windows(2) {
            if let Some((a, b)) = monotone_root(&vel, w[0], w[1]) {
                // Both ends of the root's last bracket (adjacent doubles,
                // or closer than the position can tell): the extremum.
                for x in [pos(a), pos(b)] {
                    lo = lo.min(x);
                    hi = hi.max(x);
                }
            }
        }
        (lo, hi)
    }
}

/// The root of `f` on `[lo, hi]` where `f` is monotone, if it changes sign
/// there (or vanishes at an end): bisection to adjacent doubles (80
/// halvings are far below one ulp of any interval in a double): the last
/// bracket.
fn monotone_root(f: &impl Fn(f64) -> f64, lo: f64, hi: f64) -> Option<(f64, f64)> {
    let (flo, fhi) = (f(lo), f(hi));
    if flo == 0.0 {
        return Some((lo, lo));
    }
    if fhi == 0.0 {
        return Some((hi, hi));
    }
    if (flo < 0.0) == (fhi < 0.0) {
        return None;
    }
    let (mut lo, mut hi) = (lo, hi);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if (f(mid) < 0.0) == (flo < 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some((lo, hi))
}

/// Real roots of `a·x² + b·x + c` (numerically stable form), `None` where
/// there is none.
fn quadratic_roots(a: f64, b: f64, c: f64) -> [Option<f64>; 2] {
    if a == 0.0 {
        return if b == 0.0 {
            [None, None]
        } else {
            [Some(-c / b), None]
        };
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return [None, None];
    }
    let q = -0.5 * (b + if b < 0.0 { -sqrt(disc) } else { sqrt(disc) });
    let r1 = q / a;
    let r2 = if q != 0.0 { c / q } else { r1 };
    [Some(r1), Some(r2)]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Regression: a cruise piece (`b2..b5 = 0`) longer than ~3.6e307 gave
    /// NaN velocity, acceleration and jerk because `tau * 5.0` overflowed
    /// before meeting the zero `b5` (`inf · 0`).
    #[test]
    fn huge_cruise_stays_finite() {
        let q = Quintic::new(0.0, 1.7e308, [-1e3, -1.0, 0.0, 0.0, 0.0, 0.0]);
        let s = q.at_local(9e307);
        assert_eq!((s.v, s.a, s.j), (-1.0, 0.0, 0.0));
        assert_eq!(s.p, -1e3 - 9e307);
        assert_eq!(q.max_abs_velocity(), 1.0);
        assert_eq!(q.max_abs_acceleration(), 0.0);
        assert_eq!(q.max_abs_jerk(), 0.0);
    }

    /// `position_range` holds every one of 20,001 samples and is reached
    /// by the best of them to within the samples' resolution, on quintics
    /// with up to four velocity roots in the piece (a fixed pseudo-random
    /// family, so that the test is the same every run).
    #[test]
    fn position_range_is_the_extremum() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for _ in 0..500 {
            let c = [
                next(),
                next(),
                next() * 4.0,
                next() * 8.0,
                next() * 8.0,
                next() * 4.0,
            ];
            let q = Quintic::new(0.0, 1.5, c);
            let (lo, hi) = q.position_range();
            let (mut s_lo, mut s_hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for k in 0..=20_000 {
                let p = q.at_local(1.5 * k as f64 / 20_000.0).p;
                s_lo = s_lo.min(p);
                s_hi = s_hi.max(p);
            }
            // Below or above every sample (to round-off) …
            assert!(lo <= s_lo + 1e-14 && hi >= s_hi - 1e-14, "{c:?}");
            // … and no farther than a sample's step can hide: |p''| ≤ 570
            // on this family, (h/2)²·570/2 ≈ 4e-7 with h = 7.5e-5.
            assert!(s_lo - lo <= 5e-7 && hi - s_hi <= 5e-7, "{c:?}");
        }
    }
}
