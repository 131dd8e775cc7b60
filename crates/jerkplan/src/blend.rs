//! The Lloyd–Hayward blend around an interior way point (thesis eqs. 20–23,
//! design §5).
//!
//! The path leaves the incoming line at `p1a = p1 − ε·u1` and joins the
//! outgoing one at `p1b = p1 + ε·u2`, at speed `s` and zero acceleration at
//! both ends, in time `2τ = 2ε/s`. With `σ = (t − t_start)/(2τ)`:
//!
//! `x(σ) = p1a + 2ε·u1·σ + v_d·f(σ)`, `v_d = 2ε(u2 − u1)`,
//! `f = α(σ)(σ − 1/2) − k·β(σ)`, `α = 6σ⁵ − 15σ⁴ + 10σ³`, `β = σ³(σ − 1)³`,
//!
//! so `f = (k−5)σ³ + (35/2 − 3k)σ⁴ + (3k − 18)σ⁵ + (6 − k)σ⁶`, and
//! velocity `s(u1 + (u2 − u1)f')`, acceleration `(s²/2ε)(u2 − u1)f''`, jerk
//! `(s³/4ε²)(u2 − u1)f'''`. `|u2 − u1| = 2 sin(φ/2)` for a turn of `φ`.

use libm::{cbrt, fabs, sqrt};

/// A blend polynomial: `k` and the bounds of eqs. 24 and 27 it implies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlendShape {
    /// `f`'s coefficients of `σ³..σ⁶`.
    f: [f64; 4],
    /// `max |f''|` on `[0, 1]`.
    pub max_f2: f64,
    /// `max |f'''|` on `[0, 1]`.
    pub max_f3: f64,
    /// `f(1/2)`: the blend passes `4·f(1/2)·ε·sin(φ/2)` inside the corner.
    pub f_half: f64,
    /// The roots of `f''''` (where `f'''` peaks inside `[0, 1]`).
    f4_roots: [f64; 2],
}

impl BlendShape {
    /// `k = 15/2`: the thesis's blend (eqs. 24, 27 exact). `max|f''| = 5/4`,
    /// `max|f'''| = 15` at σ = 0 and 1, so jerk jumps at the blend's ends.
    pub const THESIS: BlendShape = BlendShape {
        f: [2.5, -5.0, 4.5, -1.5],
        max_f2: 1.25,
        max_f3: 15.0,
        f_half: 0.117_187_5,
        // f'''' = −120 + 540σ − 540σ²: σ = (1 ± 1/3)/2.
        f4_roots: [1.0 / 3.0, 2.0 / 3.0],
    };

    /// `k = 5`: `f'' = 30σ²(σ − 1)²`, zero jerk at both ends (jerk-continuous
    /// with straight lines), `max|f''| = 15/8`, `max|f'''| = 10/√3`.
    pub const SMOOTH: BlendShape = BlendShape {
        f: [0.0, 2.5, -3.0, 1.0],
        max_f2: 1.875,
        max_f3: 5.773_502_691_896_258,
        f_half: 0.078_125,
        // f'''' = 60 − 360σ + 360σ²: σ = (1 ± 1/√3)/2.
        f4_roots: [0.211_324_865_405_187_1, 0.788_675_134_594_812_9],
    };

    /// `f`, `f'`, `f''`, `f'''` at `σ`.
    pub fn eval(&self, s: f64) -> [f64; 4] {
        let [c3, c4, c5, c6] = self.f;
        let s2 = s * s;
        [
            s2 * s * (c3 + s * (c4 + s * (c5 + s * c6))),
            s2 * (3.0 * c3 + s * (4.0 * c4 + s * (5.0 * c5 + s * 6.0 * c6))),
            s * (6.0 * c3 + s * (12.0 * c4 + s * (20.0 * c5 + s * 30.0 * c6))),
            6.0 * c3 + s * (24.0 * c4 + s * (60.0 * c5 + s * 120.0 * c6)),
        ]
    }

    /// `max |f'''|` over `[lo, hi]` within `[0, 1]`: at an end or where
    /// `f'''' = 24c₄ + 120c₅σ + 360c₆σ²` vanishes (a quadratic, solved in
    /// closed form). A stop inside a blend (design §5, "Stopping inside a
    /// blend") bounds the jerk of the curve's part it runs through with it.
    ///
    /// ```
    /// use jerkplan::blend::BlendShape;
    /// let b = BlendShape::THESIS;
    /// assert_eq!(b.max_f3_on(0.0, 1.0), b.max_f3);
    /// assert!(b.max_f3_on(0.5, 0.6) < 0.1 * b.max_f3);
    /// ```
    pub fn max_f3_on(&self, lo: f64, hi: f64) -> f64 {
        // The same candidates (the ends and the roots of f''''), unsigned.
        let (m_lo, m_hi) = self.f3_range_on(lo, hi);
        fabs(m_lo).max(fabs(m_hi))
    }

    /// The least and largest `f'''` over `[lo, hi]` within `[0, 1]`
    /// (signed): at an end or where `f''''` vanishes, as
    /// [`BlendShape::max_f3_on`]. The staged stop inside a blend (design
    /// §5, "Stopping inside a blend") bounds the curve's jerk with its sign,
    /// so that the parameter's own jerk may cancel part of it.
    ///
    /// ```
    /// use jerkplan::blend::BlendShape;
    /// let b = BlendShape::SMOOTH;
    /// // f''' = 60σ(1 − σ)(1 − 2σ): positive before the middle, negative after.
    /// let (lo, hi) = b.f3_range_on(0.0, 1.0);
    /// assert!((hi - b.max_f3).abs() < 1e-12 && (lo + b.max_f3).abs() < 1e-12);
    /// assert!(b.f3_range_on(0.6, 0.9).1 < 0.0);
    /// ```
    pub fn f3_range_on(&self, lo: f64, hi: f64) -> (f64, f64) {
        let [_, c4, c5, c6] = self.f;
        let f3 = |s: f64| self.eval(s)[3];
        let (mut m_lo, mut m_hi) = (f3(lo).min(f3(hi)), f3(lo).max(f3(hi)));
        let (qa, qb, qc) = (360.0 * c6, 120.0 * c5, 24.0 * c4);
        let disc = qb * qb - 4.0 * qa * qc;
        let mut inner = |s: f64| {
            if s > lo && s < hi {
                m_lo = m_lo.min(f3(s));
                m_hi = m_hi.max(f3(s));
            }
        };
        if qa != 0.0 && disc >= 0.0 {
            let root = sqrt(disc);
            inner((-qb - root) / (2.0 * qa));
            inner((-qb + root) / (2.0 * qa));
        } else if qa == 0.0 && qb != 0.0 {
            inner(-qc / qb);
        }
        (m_lo, m_hi)
    }

    /// [`BlendShape::f3_range_on`] where `f'''` at `lo` and `hi` is known
    /// (`f3_lo`, `f3_hi`, from [`BlendShape::eval`]): only the peaks of
    /// `f'''` inside are evaluated, at the roots of `f''''` kept with the
    /// shape. The staged stop's certificate bounds every stretch with it
    /// (design §5, "The staged stop").
    ///
    /// ```
    /// use jerkplan::blend::BlendShape;
    /// let b = BlendShape::SMOOTH;
    /// let (lo, hi) = (0.1, 0.6);
    /// let r = b.f3_range_from(lo, hi, b.eval(lo)[3], b.eval(hi)[3]);
    /// let s = b.f3_range_on(lo, hi);
    /// assert!((r.0 - s.0).abs() < 1e-12 && (r.1 - s.1).abs() < 1e-12);
    /// ```
    pub fn f3_range_from(&self, lo: f64, hi: f64, f3_lo: f64, f3_hi: f64) -> (f64, f64) {
        let (mut m_lo, mut m_hi) = (f3_lo.min(f3_hi), f3_lo.max(f3_hi));
        for s in self.f4_roots {
            if s > lo && s < hi {
                let x = self.eval(s)[3];
                m_lo = m_lo.min(x);
                m_hi = m_hi.max(x);
            }
        }
        (m_lo, m_hi)
    }

    /// The highest blend speed whose acceleration and jerk stay within
    /// `a_max`, `j_max` when `|Δu|` (the turn's `|u2 − u1|`, in norm or per
    /// axis) is `du` (eqs. 26, 28 in component or norm form):
    /// `(s²/2ε)·du·max|f''| ≤ a_max`, `(s³/4ε²)·du·max|f'''| ≤ j_max`.
    /// Infinite when `du = 0` (no turn).
    pub fn speed_cap(&self, eps: f64, du: f64, a_max: f64, j_max: f64) -> f64 {
        if !(du > 0.0) {
            return f64::INFINITY;
        }
        // Root by root: ε·a_max and ε²·j_max overflow for numbers the caps
        // themselves can hold (found by `fuzz/`: ε = 4e299 with limits of
        // 1e300 gave an infinite cap, and a blend at 1.45·jmax).
        let by_a = sqrt(eps) * sqrt(a_max) * sqrt(2.0 / (du * self.max_f2));
        let ce = cbrt(eps);
        let by_j = ce * ce * cbrt(j_max) * cbrt(4.0 / (du * self.max_f3));
        by_a.min(by_j)
    }

    /// The smallest tightness whose [`BlendShape::speed_cap`] allows speed
    /// `s` (the inverse of eqs. 26 and 28): `ε ≥ s²·du·max|f''|/(2 a_max)`
    /// and `ε ≥ sqrt(s³·du·max|f'''|/(4 j_max))`. 0 when `du = 0`.
    ///
    /// ```
    /// use jerkplan::blend::BlendShape;
    /// let b = BlendShape::THESIS;
    /// let s = b.speed_cap(10.0, 1.2, 890.0, 8900.0);
    /// let eps = b.tightness_for(s, 1.2, 890.0, 8900.0);
    /// assert!((eps - 10.0).abs() < 1e-12);
    /// ```
    pub fn tightness_for(&self, s: f64, du: f64, a_max: f64, j_max: f64) -> f64 {
        if !(du > 0.0) {
            return 0.0;
        }
        let by_a = s * s * du * self.max_f2 / (2.0 * a_max);
        let by_j = sqrt(s * s * s * du * self.max_f3 / (4.0 * j_max));
        by_a.max(by_j)
    }

    /// `[A, B]` of this blend's [`BlendShape::tightness_for`] at a turn
    /// `du` under `a_max` and `j_max`: `ε(s) = max(A·s², B·s^1.5)` with
    /// `A = du·max|f''|/(2 a_max)` (eq. 26) and `B = sqrt(du·max|f'''|/(4
    /// j_max))` (eq. 28). The path planner keeps them per corner, so that a
    /// blend's tightness can follow its planned speed without its geometry.
    /// `[0, 0]` when `du = 0`.
    pub(crate) fn need_coefficients(&self, du: f64, a_max: f64, j_max: f64) -> [f64; 2] {
        if !(du > 0.0) {
            return [0.0, 0.0];
        }
        [
            du * self.max_f2 / (2.0 * a_max),
            sqrt(du * self.max_f3 / (4.0 * j_max)),
        ]
    }
}
