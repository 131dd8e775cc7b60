//! A segment from any start state `(p1, v1, a1)` to any target `(p2, v2, 0)`
//! (design §8, beyond the thesis): reversals, overshoot-and-return, a start
//! acceleration, a start outside the limits. Rest-to-rest and the other
//! requests the thesis's monotone segment plans ([`crate::segment`]) never
//! come here: their plans stay bit-for-bit the thesis's.
//!
//! # One algebra for every shape
//!
//! A ramp of a shape from acceleration `a` to `b` is the shape's template
//! scaled to the change `b − a` (design §3): it lasts `T = c·|b − a|/jmax`,
//! changes the velocity by `(a + b)/2·T` (the template is point-symmetric)
//! and moves `v·T + (m_a·a + m_b·b)·T²` with `m_a + m_b = 1/2`, `m_b` being
//! the shape's ramp-up distance coefficient `k` (constant-jerk 1/6, sine
//! 1/4 − 1/π², smooth 0.15). So a shape is the pair `(c, m_b)` and one
//! algorithm serves the three.
//!
//! # The profile
//!
//! `[brake] + part 1 + [cruise at ±vmax] + part 2`, where
//! - the **brake** (only for a start outside the limits: `|a1| > amax`, or a
//!   velocity that is, or will be, beyond `±vmax` even when the acceleration
//!   is taken to zero at once) is the quickest jerk-bounded one, constant
//!   jerk `∓jmax` (a ramp towards `∓amax`, then a hold there), as Ruckig's
//!   brake pre-trajectory (`src/ruckig/brake.cpp`), and ends at the first
//!   instant from which the limits can hold;
//! - **part 1** takes `(v1, a1)` to `(v_p, 0)`: if the peak acceleration `A1`
//!   has the sign of `a1` ("continue") it is the ramp `a1 → A1`, a hold at
//!   `A1` (only at `|A1| = amax`) and the ramp `A1 → 0`; otherwise it is the
//!   ramp `a1 → 0` followed by the velocity ramp `0 → A1 → 0` (for
//!   constant-jerk the two ramps of one jerk sign are one straight line, so
//!   nothing is lost; for the other shapes each ramp stays a whole template,
//!   so the acceleration never crosses zero inside a template, and the
//!   sine quintic's overshoot, relative to a ramp's change, stays within the
//!   compensation design §3 makes for changes up to `amax`);
//! - **part 2** is the velocity ramp `v_p → v2` (`0 → A2 → 0`, hold at `A2`
//!   only at `amax`).
//!
//! With the signs of `A1`, `A2` free this is Ruckig's UDDU and UDUD profile
//! families for a zero target acceleration (`position-third-step1.cpp`);
//! joining the two parts at zero acceleration loses nothing for
//! constant-jerk: by Feldbaum's theorem the unconstrained time-optimal triple
//! integrator switches at most twice, and with a zero target acceleration one
//! of its switches (or the velocity cruise) sits at `a = 0`.
//!
//! # The regimes, and why they are complete
//!
//! Part 1 is a function of `v_p` alone: `v_p − v_r` (with `v_r = v1 +
//! c·a1·|a1|/(2 jmax)` the speed where the direct ramp `a1 → 0` ends) fixes
//! the sign `s1` of `A1`, and the velocity change `s1·(v_p − u0) =
//! c·(α² − a0²/2)/jmax + α·h1` (`α = |A1|`; continue: `u0 = v1`,
//! `a0 = |a1|`; otherwise `u0 = v_r`, `a0 = 0`) is increasing in `α`, then in
//! the hold `h1` once `α = amax`. Part 2 likewise: `s2·(v2 − v_p) =
//! c·α2²/jmax + α2·h2`. So the whole profile is a function of the junction
//! speed `v_p ∈ [−vmax, vmax]`, and a plan is a root of `S(v_p) = D`
//! (`S` the distance of both parts; with `|v_p| = vmax` a cruise of
//! `(D − S)/v_p ≥ 0` also plans). `S` is not monotone (design §4): the
//! breakpoints `v_r`, the two speeds where `A1` saturates, `v2` and
//! `v2 ± c·amax²/jmax` cut `[−vmax, vmax]` into at most 7 intervals, each in
//! one regime (signs of `A1`, `A2`, each saturated or not), and in each
//! regime `S − D` is a polynomial of a natural parameter:
//!
//! | part 1 | part 2 | parameter | polynomial |
//! |---|---|---|---|
//! | pulse | pulse, reversal (`s2 = −s1`) | `u = α1 + α2` | `u⁴ + P·u² + Q·u − K²` where every ramp has one `m_b` and part 1 starts at zero acceleration or is constant jerk ([`reversal_roots`]) |
//! | pulse | pulse | `α1` | `(D − S1)² − W·R²`, degree 6 (`α2 = sqrt(W)`, `S2 = α2·R`) |
//! | pulse | sustained | `α1` | degree 4 |
//! | sustained | pulse | `α2` | degree 4 |
//! | sustained | sustained | `v_p` | degree 2 |
//!
//! All real roots in the interval are found ([`roots_in`]: isolation by the
//! roots of the derivatives, then a safeguarded Newton in each monotone
//! piece, capped at [`ROOT_MAX_ITERATIONS`] each), the squaring's spurious
//! roots dropped by the sign of `R`, and the fastest candidate, cruise
//! candidates at `±vmax` included, is planned. Every plan of the family is
//! one of these candidates, so the fastest of them is the fastest of the
//! family: for constant-jerk the time-optimal (checked against Ruckig in
//! `crates/jerkplan-reference/tests/ruckig_anystate.rs`).
//!
//! # Work (design §8)
//!
//! Most regimes hold no plan. Each has two lower bounds on its plans'
//! durations: the ramps' least, and the distance's `(|D| − tol)/reach`
//! with `reach` the largest speed towards `p2` its plans can have (its
//! ramps keep their accelerations' signs, so the speed is monotone between
//! the parts' end speeds: [`reach_of`]). Regimes are solved in the order of
//! the larger, and each skipped that a plan found beats; the dip family
//! likewise, and where it cannot move `D` at all ([`dip_can_reach`]).
//! Before a regime's polynomial is built, the
//! plan's own distance formulas are evaluated in interval arithmetic over
//! its whole parameter interval ([`regime_excludes_root`]); an enclosure
//! that misses `D` by more than [`ANYSTATE_EXCLUDE_RELATIVE`] of the
//! motion's scale skips the regime (~90 % of the pulse regimes tested on
//! random requests), and the dip family's two equations likewise. The
//! sustained–sustained regime, the one that most often holds the root, is
//! a quadratic in `v_p`: built in a degree-2 type and solved in closed
//! form ([`quadratic_roots`]); the pulse–sustained, sustained–pulse and
//! sustained dip quartics and the pulse–pulse sextic's factors are built
//! in a degree-4 type ([`Quart`], the same coefficients). A
//! reversal's pulse–pulse regime is, in `u =
//! α1 + α2`, a depressed quartic built from a few closed-form coefficients
//! ([`reversal_roots`]; the sextic is left only where the shape's ramps
//! mix `m_b`, the sine variant, or a continued sine/smooth pulse), and the
//! dip family's pulse equation a quintic in `α + b3` ([`dip_pulse`]).
//! Constant jerk leaves out the one-direction pulse–pulse regimes, which
//! never hold its fastest plan ([`enumerate_regimes`]). What remains is
//! isolated as before: a
//! polynomial whose Taylor expansion at its interval's midpoint cannot
//! reach zero ([`rootless_order`]) skips the isolation, and where it can,
//! the lowest derivative the same expansion proves rootless starts it (the
//! one above is monotone: no search for the higher derivatives' roots,
//! which were most of the work on the hardest requests), and a derivative
//! of degree ≤ 2 has its roots in closed form. A quartic that can have
//! roots (every regime polynomial of constant jerk, and the reversal and
//! one-sided quartics of the others) has them in closed form
//! ([`quartic_roots`]: Ferrari's resolvent cubic, each root polished by
//! Newton on the quartic), isolated as above only where the closed form
//! is ill-conditioned (a nearly double root, a polished value that is
//! not round-off, the quartic zero at an end, a root count that disagrees
//! with the signs at the ends: 3–7 % of the quartics reaching root finding
//! on random requests, `docs/anystate.md`). A regime root's secant polish on the
//! plan's own distance is skipped where the root already meets `D` to
//! round-off, and where its plan is slower than the best found by more
//! than [`ANYSTATE_POLISH_SKIP_RELATIVE`]. The formulas take `f64`
//! constants as scalars (a saturated peak is the scalar 1), products are
//! branch-free, and the dip family is tried only when its lower bound
//! ([`dip_bound`]) is not beaten. Hard cap
//! [`crate::tolerance::ANYSTATE_MAX_ITERATIONS`] (10,060) solver iterations
//! per plan; the worst measured is in `docs/anystate.md`.
//!
//! # Shape details
//!
//! - `sine`: the ramps of a pulse that starts at a non-zero acceleration
//!   (`a1 → 0`, `a1 → A1 → 0`, the dip family's three), whose `A·T` may
//!   exceed the speed they change, and the last ramp when `|v2|` is above
//!   the usable velocity ([`crate::Shape::usable_max_velocity`]), use
//!   the zero-end-jerk variant of the ramp quintic: the same duration
//!   `c·|Δa|/jmax` with the `3s² − 2s³` acceleration profile (`m_b` = 0.15,
//!   peak jerk `1.5/c·jmax` = 0.955 jmax). Its acceleration and velocity are
//!   monotone, so a start at `vmax` or at `amax` stays inside the limits,
//!   which the thesis quintic (overshooting by 8.1e-6·A·T) would not.
//! - `smooth`: a start jerk `j1` is first released to zero with a linear
//!   jerk ramp at the snap [`start_snap`] `= 6·jmax²/(c²·amax)` (8/3 of
//!   `jmax²/amax`), the snap of the smooth template's own full ramp, so the
//!   profile is jerk-continuous from the start state on.
//! - The brake is constant jerk for every shape (it is the quickest): a
//!   start outside the limits jumps in jerk, within `±jmax`.
//! - `sine` from a start above its usable speed but inside `vmax`
//!   ([`top_cruise`]): the ramp `a1 → 0`, a cruise at the speed it ends
//!   at, then part 2, every ramp the variant (monotone speed), competes
//!   with the brake to the usable speed followed by the regimes; the
//!   faster is planned. (Braking first forced a reversal on a start at
//!   `vmax` whose distance is a short cruise.) The solver's plan from the
//!   unbraked start with every ramp the variant (the shape's algorithm on
//!   the variant's data, `m_b` = 0.15, speed limit `vmax` itself: the
//!   variant does not overshoot) competes too: braking to the usable speed
//!   first forced reversals where the direct way to `v2` just fits.
//! - No bound on the `sine` and `smooth` durations against the
//!   time-optimal holds from a moving start (design §8 gives the proof and
//!   the measurements): their templates have the durations of constant
//!   jerk at `jmax/c`, and the time-optimal duration at `jmax/c` is not
//!   within any factor of the one at `jmax` where constant jerk's plan just
//!   fits the distance.

use crate::quintic::Quintic;
use crate::shape::{Shape, ShapeData};
use crate::tolerance::{
    ANYSTATE_ACCEPT_RELATIVE, ANYSTATE_BOUND_RELATIVE, ANYSTATE_BOUND_SLACK,
    ANYSTATE_EXCLUDE_RELATIVE, ANYSTATE_INTERVAL_MAX, ANYSTATE_POLISH_SKIP_RELATIVE,
    ANYSTATE_QUARTIC_SPLIT_RELATIVE, ANYSTATE_ROOT_BOUND_SLACK, ANYSTATE_SECANT_FLOOR,
    ANYSTATE_SECANT_STEP, ANYSTATE_SECANT_STEP_SMALL, ANYSTATE_SECANT_ULPS,
    ANYSTATE_TINY_ROOTS_RELATIVE, POLYNOMIAL_ZERO_ULPS, QUARTIC_POLISH_STEPS, ROOT_MAX_ITERATIONS,
    ROOT_RESIDUAL_ULPS, ROOT_RESIDUAL_ULPS_FINAL, ROOT_STEP_ULPS,
};
use core::ops::{Add, Mul, Sub};
use libm::{acos, cbrt, cos, fabs, sqrt};

/// Degree bound of the regime polynomials (the pulse–pulse one is sextic).
const N: usize = 7;

/// A polynomial's coefficients, lowest first, truncated at degree `M − 1`:
/// [`Poly`], [`Quart`] and [`Quad`] are this one type at three sizes, so
/// their arithmetic is one algorithm (the same sums in the same order at
/// every size, so a formula built in the smaller sizes gives the same
/// coefficients as in [`Poly`]). Fixed-size and `Copy`: nothing allocates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Series<const M: usize>(pub [f64; M]);

/// A polynomial of degree ≤ 6. Products beyond degree 6 never occur in the
/// regimes above (their degrees are listed in the module docs); the
/// truncation is there only so that the type stays `Copy` and fixed-size.
pub(crate) type Poly = Series<N>;

impl Poly {
    /// Horner over all seven coefficients, branch-free: leading zeros give
    /// exact zeros at any finite `x` (every evaluation point is finite).
    #[inline]
    fn eval(&self, x: f64) -> f64 {
        self.0.iter().rev().fold(0.0, |acc, &c| acc * x + c)
    }

    fn derivative(&self) -> Poly {
        let mut d = [0.0; N];
        for (i, slot) in d.iter_mut().enumerate().take(N - 1) {
            *slot = self.0.get(i + 1).copied().unwrap_or(0.0) * (i + 1) as f64;
        }
        Series(d)
    }

    fn degree(&self) -> usize {
        self.0.iter().rposition(|&c| c != 0.0).unwrap_or(0)
    }

    /// Horner over the coefficients up to `deg` only: bit-for-bit
    /// [`Poly::eval`] when those above are zero (a leading zero's `0·x + 0`
    /// is an exact zero), in fewer operations for the derivatives of the
    /// root isolation.
    /// Unrolled per degree: the iterator over a variable length cost more
    /// than the multiply-adds on the hardest requests.
    #[inline]
    fn eval_deg(&self, x: f64, deg: usize) -> f64 {
        horner(&self.0, x, deg)
    }

    /// `Σ|c_i|·|x|^i` up to `deg`: the round-off scale of
    /// [`Poly::eval_deg`] at `x`.
    #[inline]
    fn size_deg(&self, x: f64, deg: usize) -> f64 {
        horner(&self.0.map(fabs), fabs(x), deg)
    }
}

/// Horner over `c[0..=deg]`, unrolled for each degree (a degree above 6
/// is all seven coefficients).
#[inline]
fn horner(c: &[f64; N], x: f64, deg: usize) -> f64 {
    let [c0, c1, c2, c3, c4, c5, c6] = *c;
    match deg {
        0 => c0,
        1 => c1 * x + c0,
        2 => (c2 * x + c1) * x + c0,
        3 => ((c3 * x + c2) * x + c1) * x + c0,
        4 => (((c4 * x + c3) * x + c2) * x + c1) * x + c0,
        5 => ((((c5 * x + c4) * x + c3) * x + c2) * x + c1) * x + c0,
        _ => (((((c6 * x + c5) * x + c4) * x + c3) * x + c2) * x + c1) * x + c0,
    }
}

impl<const M: usize> Series<M> {
    /// The polynomial `x` (a size of at least 2).
    const X: Self = {
        let mut c = [0.0; M];
        if M > 1 {
            c[1] = 1.0;
        }
        Series(c)
    };
}

impl<const M: usize> From<f64> for Series<M> {
    #[inline]
    fn from(c: f64) -> Self {
        let mut p = [0.0; M];
        if let Some(c0) = p.first_mut() {
            *c0 = c;
        }
        Series(p)
    }
}

impl<const M: usize> Add for Series<M> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        let mut p = self.0;
        for (a, b) in p.iter_mut().zip(o.0) {
            *a += b;
        }
        Series(p)
    }
}

impl<const M: usize> Sub for Series<M> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        let mut p = self.0;
        for (a, b) in p.iter_mut().zip(o.0) {
            *a -= b;
        }
        Series(p)
    }
}

impl<const M: usize> Mul for Series<M> {
    type Output = Self;
    /// The product truncated at degree `M − 1`, branch-free: coefficient
    /// `k` is `Σ_{i ≤ k} a_i·b_{k−i}` summed from `a_0·b_k` in ascending
    /// `i` (a zero coefficient adds an exact zero), the triangle `i + j <
    /// M` of products (28 at degree 6, 15 at 4, 6 at 2), so that the
    /// compiler unrolls it; scanning for the degrees first cost more than
    /// the products it saved.
    #[inline]
    fn mul(self, o: Self) -> Self {
        Series(truncated_product(&self.0, &o.0))
    }
}

/// [`Series`]'s product (outside the `Mul` impl, whose sums would read as
/// suspicious there).
#[inline]
fn truncated_product<const M: usize>(a: &[f64; M], b: &[f64; M]) -> [f64; M] {
    let mut p = [0.0; M];
    for (k, s) in p.iter_mut().enumerate() {
        let mut terms = a.iter().zip(b.iter().take(k + 1).rev()).map(|(x, y)| x * y);
        if let Some(first) = terms.next() {
            *s = terms.fold(first, |acc, t| acc + t);
        }
    }
    p
}

/// What the distance formulas are evaluated in: `f64` for a candidate,
/// [`Poly`] for a regime's equation (the same formulas, so the equation and
/// the plan cannot disagree). The operations with an `f64` are there for
/// speed: a constant factor scales a polynomial instead of being multiplied
/// as one (the products were most of a plan's work, design §8).
trait Num:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + From<f64>
{
}
impl<
        T: Copy
            + Add<Output = T>
            + Sub<Output = T>
            + Mul<Output = T>
            + Add<f64, Output = T>
            + Sub<f64, Output = T>
            + Mul<f64, Output = T>
            + From<f64>,
    > Num for T
{
}

/// A [`Num`] that also takes values of the simpler `A` (`f64` or itself):
/// the formulas' constant peaks stay scalars.
trait Mixed<A>: Num + From<A> + Add<A, Output = Self> + Mul<A, Output = Self> {}
impl<A, T: Num + From<A> + Add<A, Output = T> + Mul<A, Output = T>> Mixed<A> for T {}

impl<const M: usize> Add<f64> for Series<M> {
    type Output = Self;
    #[inline]
    fn add(mut self, x: f64) -> Self {
        if let Some(c0) = self.0.first_mut() {
            *c0 += x;
        }
        self
    }
}

impl<const M: usize> Sub<f64> for Series<M> {
    type Output = Self;
    #[inline]
    fn sub(mut self, x: f64) -> Self {
        if let Some(c0) = self.0.first_mut() {
            *c0 -= x;
        }
        self
    }
}

impl<const M: usize> Mul<f64> for Series<M> {
    type Output = Self;
    #[inline]
    fn mul(mut self, x: f64) -> Self {
        for c in self.0.iter_mut() {
            *c *= x;
        }
        self
    }
}

const ZERO: Poly = Series([0.0; N]);

/// An interval `[lo, hi]` of reals: the regime formulas evaluated over a
/// whole parameter interval give an enclosure of the distance there
/// ([`regime_excludes_root`], design §8). Rounding is to nearest, not
/// outwards: the test that uses it keeps a margin far above the round-off.
#[derive(Clone, Copy, Debug)]
struct Iv {
    lo: f64,
    hi: f64,
}

/// `min` and `max` as one comparison each (`f64::min` also handles NaN,
/// which costs several instructions per call, and the enclosures are
/// evaluated only where no NaN can arise: [`ANYSTATE_INTERVAL_MAX`]).
#[inline]
fn mn(a: f64, b: f64) -> f64 {
    if a < b {
        a
    } else {
        b
    }
}

#[inline]
fn mx(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

impl Iv {
    #[inline]
    fn new(a: f64, b: f64) -> Iv {
        Iv {
            lo: mn(a, b),
            hi: mx(a, b),
        }
    }

    /// `sqrt` of the non-negative part (the formulas take `sqrt(max(w, 0))`).
    #[inline]
    fn sqrt(self) -> Iv {
        Iv {
            lo: sqrt(mx(self.lo, 0.0)),
            hi: sqrt(mx(self.hi, 0.0)),
        }
    }

    /// The largest magnitude in the interval.
    #[inline]
    fn mag(self) -> f64 {
        mx(fabs(self.lo), fabs(self.hi))
    }
}

impl From<f64> for Iv {
    #[inline]
    fn from(c: f64) -> Iv {
        Iv { lo: c, hi: c }
    }
}

impl Add for Iv {
    type Output = Iv;
    #[inline]
    fn add(self, o: Iv) -> Iv {
        Iv {
            lo: self.lo + o.lo,
            hi: self.hi + o.hi,
        }
    }
}

impl Sub for Iv {
    type Output = Iv;
    #[inline]
    fn sub(self, o: Iv) -> Iv {
        Iv {
            lo: self.lo - o.hi,
            hi: self.hi - o.lo,
        }
    }
}

impl Mul for Iv {
    type Output = Iv;
    #[inline]
    fn mul(self, o: Iv) -> Iv {
        let (a, b, c, d) = (
            self.lo * o.lo,
            self.lo * o.hi,
            self.hi * o.lo,
            self.hi * o.hi,
        );
        Iv {
            lo: mn(mn(a, b), mn(c, d)),
            hi: mx(mx(a, b), mx(c, d)),
        }
    }
}

impl Add<f64> for Iv {
    type Output = Iv;
    #[inline]
    fn add(self, x: f64) -> Iv {
        Iv {
            lo: self.lo + x,
            hi: self.hi + x,
        }
    }
}

impl Sub<f64> for Iv {
    type Output = Iv;
    #[inline]
    fn sub(self, x: f64) -> Iv {
        Iv {
            lo: self.lo - x,
            hi: self.hi - x,
        }
    }
}

impl Mul<f64> for Iv {
    type Output = Iv;
    #[inline]
    fn mul(self, x: f64) -> Iv {
        Iv::new(self.lo * x, self.hi * x)
    }
}

/// A polynomial of degree ≤ 2, coefficients lowest first: the
/// sustained–sustained regime's distance in `v_p` (module docs), built by
/// the plan's own formulas in 9 operations per product instead of
/// [`Poly`]'s 28 (the same sums in the same order, so the same
/// coefficients), and solved in closed form ([`quadratic_roots`]).
type Quad = Series<3>;

/// A polynomial of degree ≤ 4: the pulse–sustained and sustained–pulse
/// regimes' equations and the dip family's sustained one (quartics, module
/// docs; no product in their formulas exceeds degree 4), and the
/// pulse–pulse sextic's factors (cubics at most), built by the
/// plan's own formulas in 15 multiply-adds per product instead of
/// [`Poly`]'s 28 (the same sums in the same order, so the same
/// coefficients and the same plans, bit for bit), then solved as a
/// [`Poly`]. On the 16 constant-jerk requests of
/// `examples/anystate_hardest.txt` [`Poly`]'s products were ~700
/// instructions a plan, most of them these quartics' (design §8).
type Quart = Series<5>;

impl Quart {
    /// The same polynomial as a [`Poly`] (zeros above degree 4).
    #[inline]
    fn poly(self) -> Poly {
        let [c0, c1, c2, c3, c4] = self.0;
        Series([c0, c1, c2, c3, c4, 0.0, 0.0])
    }
}

/// The snap a `smooth` start jerk is released with: the peak snap
/// `6·A/T²` of the smooth template's full ramp to `amax`
/// (`T = c·amax/jmax`), i.e. `6·jmax²/(c²·amax)`.
pub(crate) fn start_snap(a_max: f64, j_max: f64) -> f64 {
    6.0 * j_max * (j_max / (1.5 * 1.5 * a_max))
}

/// The normalised problem: units where the usable `amax` and `jmax` are 1
/// (time `amax/jmax`, speed `amax²/jmax`, distance `amax³/jmax²`), so the
/// polynomials are well scaled whatever the user's units.
#[derive(Clone, Copy, Debug)]
struct Problem {
    c: f64,
    /// `m_b` of the shape's ramps.
    m: f64,
    /// `m_b` of the ramps touching a moving start (sine variant, see docs).
    m_first: f64,
    /// `m_b` of the last ramp.
    m_last: f64,
    v1: f64,
    a1: f64,
    v2: f64,
    d: f64,
    /// The round-off `D` carries ([`Request::d_round`]).
    d_round: f64,
    /// Whether the speeds and `D` are small enough for the interval
    /// enclosures ([`ANYSTATE_INTERVAL_MAX`]).
    intervals: bool,
    v_max: f64,
    /// Duration and distance of the ramp `a1 → 0`, and its end speed `v_r`.
    t_pre: f64,
    x_pre: f64,
    v_r: f64,
    /// The speed where part 1 saturates (its peak at 1, no hold), for
    /// `s1 = 1` and `s1 = −1`.
    v_sat: [f64; 2],
    /// How far a plan's speed can pass the largest of its ramps' end speeds
    /// ([`Regime::reach`]): the sine quintic's velocity overshoot
    /// (`overshoot_v·A·T` a ramp, `A ≤ 1`, `T ≤ 2c`, twice over at a
    /// junction, doubled), 0 for the monotone templates; and the junction
    /// speed's slack beyond `vmax` ([`ANYSTATE_BOUND_SLACK`]).
    reach_margin: f64,
}

/// One candidate plan, normalised: part 1 (sign, `|A1|`, hold), cruise,
/// part 2.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Plan {
    pub s1: f64,
    pub alpha1: f64,
    pub h1: f64,
    pub v_p: f64,
    pub t_cruise: f64,
    pub s2: f64,
    pub alpha2: f64,
    pub h2: f64,
    pub duration: f64,
    /// The dip family (module docs): part 1 alone, `a1 → s1·a3 → s1·alpha1
    /// → 0`, with `|a3| ≤ |a1|` of the sign of `a1`, and `v_p = v2`.
    pub dip: bool,
    pub a3: f64,
}

impl Problem {
    fn new(data: &ShapeData, r: &Request) -> Problem {
        let c = data.c;
        let m_first = if r.variant_first {
            VARIANT_K
        } else {
            data.k_up
        };
        let m_last = if r.variant_last { VARIANT_K } else { data.k_up };
        let t_pre = c * fabs(r.a1);
        let mut pb = Problem {
            c,
            m: data.k_up,
            m_first,
            m_last,
            v1: r.v1,
            a1: r.a1,
            v2: r.v2,
            d: r.d,
            d_round: r.d_round,
            intervals: fabs(r.v1) + fabs(r.v2) + r.v_max + fabs(r.d) <= ANYSTATE_INTERVAL_MAX,
            v_max: r.v_max,
            t_pre,
            x_pre: r.v1 * t_pre + (0.5 - m_first) * r.a1 * t_pre * t_pre,
            v_r: r.v1 + 0.5 * r.a1 * t_pre,
            v_sat: [0.0; 2],
            reach_margin: 8.0 * c * data.overshoot_v + ANYSTATE_BOUND_SLACK * r.v_max,
        };
        let (_, up, _) = pb.part1(1.0, 1.0, Some(0.0));
        let (_, down, _) = pb.part1(-1.0, 1.0, Some(0.0));
        pb.v_sat = [up, down];
        pb
    }

    /// Whether the family's fastest plan is the time-optimal one: every
    /// ramp constant jerk (`m_b = 1/6`, no sine variant).
    #[inline]
    fn time_optimal(&self) -> bool {
        self.m == CONSTANT_JERK_M && self.m_first == self.m && self.m_last == self.m
    }

    /// Whether the pulse–pulse regime of signs `s1`, `s2` is the reversal
    /// quartic of [`reversal_roots`]: `s2 = −s1`, every ramp's `m_b` the
    /// same and `a0·(6m − 1) = 0`.
    #[inline]
    fn reversal_quartic(&self, s1: f64, s2: f64) -> bool {
        let cont = s1 * self.a1 > 0.0;
        let m1 = if cont { self.m_first } else { self.m };
        let m = self.m;
        s2 == -s1 && m1 == m && self.m_last == m && (!cont || m == CONSTANT_JERK_M)
    }

    /// [`Problem::v_sat`] for the sign `s1`.
    #[inline]
    fn v_sat1(&self, s1: f64) -> f64 {
        if s1 > 0.0 {
            self.v_sat[0]
        } else {
            self.v_sat[1]
        }
    }

    /// The candidate whose junction speed is `v_p` (no cruise): part 1 to
    /// `v_p`, part 2 from it to `v2`.
    fn plan_of(&self, v_p: f64) -> Plan {
        let s1 = if v_p >= self.v_r { 1.0 } else { -1.0 };
        let (alpha1, h1) = self.part1_of(s1, v_p, self.v_sat1(s1));
        let (s2, alpha2, h2) = self.part2_of(v_p);
        Plan {
            s1,
            alpha1,
            h1,
            v_p,
            s2,
            alpha2,
            h2,
            ..Plan::default()
        }
    }

    /// Part 1 for sign `s1`: distance, end speed `v_p` and duration, for a
    /// peak `|A1| = alpha` and a hold `h` at it. The peak may be of a
    /// simpler type than the result (a saturated peak is the constant 1:
    /// its products are then scalings, design §8).
    fn part1<A: Num, T: Mixed<A>>(&self, s1: f64, alpha: A, h: Option<T>) -> (T, T, T) {
        let c = self.c;
        let cont = s1 * self.a1 > 0.0;
        let (u0, a0, x0, t0, m1) = if cont {
            (self.v1, fabs(self.a1), 0.0, 0.0, self.m_first)
        } else {
            (self.v_r, 0.0, self.x_pre, self.t_pre, self.m)
        };
        // Ramp s1·a0 → s1·alpha.
        let t1 = (alpha - a0) * c;
        let mut x = T::from(t1 * u0 + x0 + (alpha * (s1 * m1) + s1 * (0.5 - m1) * a0) * t1 * t1);
        let mut u = T::from((alpha + a0) * t1 * (0.5 * s1) + u0);
        // Hold at s1·alpha (`None`: none, and no products by zero).
        let mut t = T::from(t1 + t0);
        if let Some(h) = h {
            x = x + u * h + h * alpha * h * (0.5 * s1);
            u = u + h * alpha * s1;
            t = t + h;
        }
        // Ramp s1·alpha → 0; after a continued pulse it is the variant too
        // (its A·T may exceed the speed change, see the module docs).
        let m3 = if cont { self.m_first } else { self.m };
        let t3 = alpha * c;
        x = x + u * t3 + alpha * t3 * t3 * (s1 * (0.5 - m3));
        u = u + alpha * t3 * (0.5 * s1);
        (x, u, t + t3)
    }

    /// Part 2, the velocity ramp `v_p → v2` of sign `s2`, peak `alpha`,
    /// hold `h`: distance and duration.
    fn part2<A: Num, T: Mixed<A>>(&self, s2: f64, v_p: T, alpha: A, h: Option<T>) -> (T, T) {
        let c = self.c;
        let t5 = alpha * c;
        let mut x = v_p * t5 + alpha * t5 * t5 * (s2 * self.m);
        let mut u = v_p + alpha * t5 * (0.5 * s2);
        let mut t = T::from(t5 + t5);
        if let Some(h) = h {
            x = x + u * h + h * alpha * h * (0.5 * s2);
            u = u + h * alpha * s2;
            t = t + h;
        }
        x = x + u * t5 + alpha * t5 * t5 * (s2 * (0.5 - self.m_last));
        (x, t)
    }

    /// The dip family: ramp `a1 → σ·b3` (`b3 ≤ |a1|`), ramp `σ·b3 → σ·alpha`,
    /// hold `h`, ramp `σ·alpha → 0` ending the segment; distance, end speed
    /// and duration.
    fn dip<T: Num>(&self, b3: T, alpha: T, h: Option<T>) -> (T, T, T) {
        let c = self.c;
        let sg = if self.a1 > 0.0 { 1.0 } else { -1.0 };
        let b1 = fabs(self.a1);
        let mf = self.m_first;
        // (b1 − b3)·c, negated exactly.
        let ta = (b3 - b1) * (-c);
        let mut x = ta * self.v1 + (b3 * (sg * mf) + sg * (0.5 - mf) * b1) * ta * ta;
        let mut u = (b3 + b1) * ta * (0.5 * sg) + self.v1;
        let t1 = (alpha - b3) * c;
        x = x + u * t1 + (b3 * (sg * (0.5 - mf)) + alpha * (sg * mf)) * t1 * t1;
        u = u + (b3 + alpha) * t1 * (0.5 * sg);
        let mut t = ta + t1;
        if let Some(h) = h {
            x = x + u * h + alpha * h * h * (0.5 * sg);
            u = u + alpha * h * sg;
            t = t + h;
        }
        let t3 = alpha * c;
        x = x + u * t3 + alpha * t3 * t3 * (sg * (0.5 - mf));
        u = u + alpha * t3 * (0.5 * sg);
        (x, u, t + t3)
    }

    /// Whether a distance enclosure `x` (its terms' magnitude `size`, the
    /// duration at most `t`) misses `D` by more than
    /// [`ANYSTATE_EXCLUDE_RELATIVE`] of the motion's scale: the acceptance's
    /// scale in [`solve`] (every speed times the duration, and the
    /// acceleration's part) with the enclosure's largest.
    fn misses_d(&self, x: Iv, size: f64, t: f64) -> bool {
        let speeds = fabs(self.v1) + fabs(self.v2) + self.v_max + fabs(self.a1) * t;
        let scale = fabs(self.d) + size + t * speeds;
        let margin = ANYSTATE_EXCLUDE_RELATIVE * scale + self.d_round;
        let f = x - self.d;
        self.intervals && (f.lo > margin || f.hi < -margin)
    }

    /// Part 1's start speed and start peak for sign `s1`.
    fn part1_base(&self, s1: f64) -> (f64, f64) {
        if s1 * self.a1 > 0.0 {
            (self.v1, fabs(self.a1))
        } else {
            (self.v_r, 0.0)
        }
    }

    /// `|A1|` reaching `v_p` without a hold: `c·(α² − a0²/2) = s1·(v_p − u0)`.
    fn alpha1_of(&self, s1: f64, v_p: f64) -> f64 {
        let (u0, a0) = self.part1_base(s1);
        sqrt((s1 * (v_p - u0) / self.c + 0.5 * a0 * a0).max(a0 * a0))
    }

    /// Part 1 (peak, hold) reaching `v_p` of sign `s1`.
    fn part1_of(&self, s1: f64, v_p: f64, v_sat: f64) -> (f64, f64) {
        if s1 * (v_p - v_sat) >= 0.0 {
            (1.0, s1 * (v_p - v_sat))
        } else {
            (self.alpha1_of(s1, v_p).min(1.0), 0.0)
        }
    }

    /// Part 2 (sign, peak, hold) from `v_p` to `v2`.
    fn part2_of(&self, v_p: f64) -> (f64, f64, f64) {
        let s2 = if self.v2 >= v_p { 1.0 } else { -1.0 };
        let w = s2 * (self.v2 - v_p);
        if w >= self.c {
            (s2, 1.0, w - self.c)
        } else {
            (s2, sqrt(w / self.c), 0.0)
        }
    }

    /// The candidate's distance (its residual against `D` decides whether
    /// it is a plan) and its duration.
    fn evaluate(&self, p: &mut Plan) -> f64 {
        if p.dip {
            let (x, _, t) = self.dip(p.a3, p.alpha1, Some(p.h1));
            p.duration = t;
            return x;
        }
        let (x1, t1, x2, t2) = self.parts(p);
        p.duration = t1 + p.t_cruise + t2;
        x1 + p.v_p * p.t_cruise + x2
    }

    /// A plan's (not a dip's) two parts: distance and duration of part 1
    /// and of part 2, from which [`Problem::evaluate`] sums the plan's
    /// (so a cruise candidate in [`solve`] adds its cruise to them without
    /// solving the parts again, with the same sums).
    #[inline]
    fn parts(&self, p: &Plan) -> (f64, f64, f64, f64) {
        let (x1, u, t1) = self.part1(p.s1, p.alpha1, Some(p.h1));
        let (x2, t2) = self.part2(p.s2, p.v_p, p.alpha2, Some(p.h2));
        // v_p itself is kept as the root gave it (not u, which rounds
        // differently): the two differ by round-off.
        let _ = u;
        (x1, t1, x2, t2)
    }
}

/// One regime of the enumeration (module docs) and a lower bound on the
/// durations of its plans.
#[derive(Clone, Copy, Debug, Default)]
struct Regime {
    s1: f64,
    s2: f64,
    sat1: bool,
    sat2: bool,
    v_sat1: f64,
    lo: f64,
    hi: f64,
    bound: f64,
    /// The largest speed in the direction of `D` any plan of the regime can
    /// have ([`reach_of`]).
    reach: f64,
    /// The sort key of [`solve`]: the larger of `bound` and `|D|/reach`.
    key: f64,
}

/// Result of the any-state solve, normalised.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Solution {
    pub plan: Plan,
    pub iterations: u32,
}

/// The normalised inputs of [`solve`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct Request {
    pub v1: f64,
    pub a1: f64,
    pub v2: f64,
    pub d: f64,
    /// The round-off `D` itself carries (`p2 − p1` of two positions):
    /// a plan missing `D` by that much misses nothing.
    pub d_round: f64,
    pub v_max: f64,
    /// Whether the sine variant is used for the first ramps and the last.
    pub variant_first: bool,
    pub variant_last: bool,
}

/// `m_b` (the ramp-up distance coefficient) of the zero-end-jerk variant.
pub(crate) const VARIANT_K: f64 = 0.15;
/// Its normalised quintic (the smooth shape's).
pub(crate) const VARIANT_QUINTIC: [f64; 3] = [0.0, 0.25, -0.1];

/// The regimes with a non-empty junction-speed interval (design §8): part
/// 1 a pulse or sustained (`sat1`) in the direction `s1`, part 2 likewise
/// (`sat2`, `s2`), their speed ranges intersected with `[-vmax, vmax]`.
/// `bound` is left 0 ([`solve`] fills it in). Returns how many.
///
/// With `time_optimal` (constant jerk, [`Problem::time_optimal`]) the
/// pulse–pulse regimes of one direction (`s1 = s2`, neither saturated) are
/// left out: their plans switch the jerk at least three times with no
/// limit reached (`a1 → A1 → 0 → A2 → 0`, `+ − + −`, or after the ramp
/// `a1 → 0` of the other sign `− + − +`), and on an arc where no limit is
/// active the time-optimal jerk is bang-bang with at most two switches
/// (its switching function is a quadratic in time: Pontryagin, as in
/// Feldbaum's theorem of the module docs). So they never hold the fastest
/// plan, only where a part is empty, at the breakpoints `v_r` and `v2`,
/// which [`solve`] tries on their own. (Ruckig's step 1 has no such
/// profile either: `position-third-step1.cpp` enumerates UDDU of both jerk
/// signs only.) This was the one regime left as a sextic for constant
/// jerk ([`reversal_roots`] is the other direction).
fn enumerate_regimes(
    pb: &Problem,
    v2: f64,
    c: f64,
    time_optimal: bool,
    out: &mut [Regime; 16],
) -> usize {
    let vm = pb.v_max;
    let mut n = 0;
    for s1 in [1.0, -1.0] {
        let v_sat1 = pb.v_sat1(s1);
        // Part 1's speed ranges: pulse between v_r and v_sat1, sustained
        // beyond v_sat1 (in the direction s1).
        let (p_lo, p_hi, q_lo, q_hi) = if s1 > 0.0 {
            (pb.v_r, v_sat1, v_sat1, f64::INFINITY)
        } else {
            (v_sat1, pb.v_r, f64::NEG_INFINITY, v_sat1)
        };
        for s2 in [1.0, -1.0] {
            // Part 2's: pulse within c of v2, sustained beyond.
            let (r_lo, r_hi, t_lo, t_hi) = if s2 > 0.0 {
                (v2 - c, v2, f64::NEG_INFINITY, v2 - c)
            } else {
                (v2, v2 + c, v2 + c, f64::INFINITY)
            };
            for sat1 in [false, true] {
                let (a_lo, a_hi) = if sat1 { (q_lo, q_hi) } else { (p_lo, p_hi) };
                for sat2 in [false, true] {
                    if time_optimal && s1 == s2 && !sat1 && !sat2 {
                        continue;
                    }
                    let (b_lo, b_hi) = if sat2 { (t_lo, t_hi) } else { (r_lo, r_hi) };
                    // One comparison each (the ends are finite or ±inf).
                    let lo = mx(mx(a_lo, b_lo), -vm);
                    let hi = mn(mn(a_hi, b_hi), vm);
                    if !(lo <= hi) {
                        continue;
                    }
                    if let Some(slot) = out.get_mut(n) {
                        *slot = Regime {
                            s1,
                            s2,
                            sat1,
                            sat2,
                            v_sat1,
                            lo,
                            hi,
                            bound: 0.0,
                            reach: 0.0,
                            key: 0.0,
                        };
                        n += 1;
                    }
                }
            }
        }
    }
    n
}

/// Finds the fastest plan of the family for a normalised request whose start
/// is inside the limits (`|a1| ≤ 1`, `|v_r| ≤ v_max` up to round-off).
pub(crate) fn solve(data: &ShapeData, r: &Request) -> Option<Solution> {
    let c = data.c;
    let pb = Problem::new(data, r);
    let mut best: Option<Plan> = None;
    let mut iterations = 0u32;
    // A plan whose distance `x` is known (its duration set, as
    // `evaluate` sets it): kept if it meets `D` and is the fastest yet.
    let accept = |p: Plan, x: f64, best: &mut Option<Plan>| {
        // The distance scale of round-off: D and every speed times the
        // duration (and the part of the distance the acceleration makes).
        let scale = fabs(pb.d)
            + p.duration * (fabs(r.v1) + fabs(r.v2) + fabs(p.v_p) + fabs(r.a1) * p.duration);
        let ok = p.duration.is_finite()
            && fabs(x - pb.d) <= ANYSTATE_ACCEPT_RELATIVE * scale + r.d_round;

        if ok && best.is_none_or(|b| p.duration < b.duration) {
            *best = Some(p);
        }
    };
    let consider = |mut p: Plan, best: &mut Option<Plan>| {
        let x = pb.evaluate(&mut p);
        accept(p, x, best);
    };
    let vm = pb.v_max;
    // The regimes with a non-empty speed interval, each with a lower bound
    // on its plans' durations: part 1's duration grows with |v_p − v_r| and
    // part 2's with |v2 − v_p|, so the interval's points nearest v_r and v2
    // bound them; and a second bound from the distance, `|D|/reach`
    // (`far` below). Regimes are solved in the order of the larger, and
    // each skipped whose bound a plan found is as fast as.
    let mut regimes = [Regime::default(); 16];
    let n_regimes = enumerate_regimes(&pb, r.v2, c, pb.time_optimal(), &mut regimes);
    for g in regimes.iter_mut().take(n_regimes) {
        let near1 = pb.v_r.clamp(g.lo, g.hi);
        let near2 = pb.v2.clamp(g.lo, g.hi);
        let (alpha1, h1) = pb.part1_of(g.s1, near1, g.v_sat1);
        let (_, _, t1) = pb.part1(g.s1, alpha1, Some(h1));
        let (_, alpha2, h2) = pb.part2_of(near2);
        g.bound = t1 + 2.0 * c * alpha2 + h2;
        g.reach = reach_of(&pb, [pb.v1, pb.v_r, pb.v2], g.lo, g.hi);
        // The order of the solve: the larger of the two bounds (the
        // distance's without its tolerance); a regime that cannot move
        // towards `p2` last.
        g.key = if g.reach > 0.0 {
            mx(g.bound, fabs(pb.d) / g.reach)
        } else {
            f64::INFINITY
        };
    }
    let regimes = regimes.get_mut(..n_regimes).unwrap_or(&mut []);
    // Insertion sort of at most 16 by one comparison (a NaN key stays where
    // it is).
    for i in 1..regimes.len() {
        let mut k = i;
        while k > 0 && regimes.get(k).map(|g| g.key) < regimes.get(k - 1).map(|g| g.key) {
            regimes.swap(k, k - 1);
            k -= 1;
        }
    }
    let plan_of = |v_p: f64| pb.plan_of(v_p);
    // Cruise candidates at ±vmax: both parts fixed by v_p, the cruise takes
    // the rest of D if it is of the right sign. The parts are solved once:
    // the plan's distance and duration are `evaluate`'s sums of them with
    // the cruise (the second `evaluate` this replaces solved them again,
    // ~100 instructions a plan, `docs/anystate.md` eighth round).
    for v_p in [vm, -vm] {
        let mut p = plan_of(v_p);
        let (x1, t1, x2, t2) = pb.parts(&p);
        let x = x1 + v_p * p.t_cruise + x2;
        let tc = (pb.d - x) / v_p;
        if tc > 0.0 && tc.is_finite() {
            p.t_cruise = tc;
            p.duration = t1 + tc + t2;
            accept(p, x1 + v_p * tc + x2, &mut best);
        }
    }
    // The breakpoints themselves (a root there, e.g. v_p = v2 within
    // round-off of D, is where the squared equations are least precise).
    for v_p in [pb.v_r, pb.v2, pb.v2 - c, pb.v2 + c] {
        if fabs(v_p) <= vm {
            consider(plan_of(v_p), &mut best);
        }
    }
    // A bound no faster plan can beat, with a margin far below any
    // tolerance on durations (the bounds are computed as the plans are).
    let beaten = |bound: f64, best: &Option<Plan>| {
        best.is_some_and(|b| bound >= b.duration * (1.0 + ANYSTATE_BOUND_RELATIVE))
    };
    // The distance's bound (design §8): a plan whose speed in the
    // direction of `D` is at most `reach` lasts at least `(|D| − tol)/reach`,
    // `tol` the acceptance of `consider` at the best duration (which bounds
    // it for every faster plan), doubled for the round-off of the plans'
    // distances. Neither bound is monotone in the order of the keys, so a
    // beaten regime is skipped, not the rest.
    let far = |reach: f64, best: &Option<Plan>| {
        best.is_some_and(|b| {
            let tb = b.duration;
            let tol = ANYSTATE_ACCEPT_RELATIVE
                * (fabs(pb.d) + tb * (fabs(r.v1) + fabs(r.v2) + vm + fabs(r.a1) * tb))
                + r.d_round;
            let need = fabs(pb.d) - 2.0 * tol;
            need > 0.0 && !(need < reach * tb * (1.0 + ANYSTATE_BOUND_RELATIVE))
        })
    };
    for g in regimes.iter() {
        if beaten(g.bound, &best) || far(g.reach, &best) {
            continue;
        }
        let (a, b) = regime_param(&pb, g);
        // The reversal quartic is built in a few operations, and its
        // Taylor test ([`rootless_order`]) costs less than the enclosures.
        let quartic = !g.sat1 && !g.sat2 && pb.reversal_quartic(g.s1, g.s2);
        let narrowed = if quartic {
            Some((a, b))
        } else {
            regime_narrowed(&pb, g, a, b)
        };
        let Some((a, b)) = narrowed else {
            continue;
        };
        let mut roots = [0.0; 6];
        let (n, it) = regime_roots(&pb, g, a, b, &mut roots);
        iterations += it;
        for &tau in roots.iter().take(n) {
            let b = best.map(|b| b.duration);
            // The polished plan comes with its distance: not evaluated
            // again.
            if let Some((p, x)) = polish(&pb, g, tau, b, &mut iterations) {
                accept(p, x, &mut best);
            }
        }
    }
    if let Some(bound) = dip_bound(&pb) {
        // The dip's speed is monotone from v1 to v2 (its acceleration keeps
        // the sign of a1).
        let reach = reach_of(&pb, [pb.v1, pb.v2, pb.v2], pb.v1, pb.v2);
        if !beaten(bound, &best) && !far(reach, &best) && dip_can_reach(&pb, r, bound, reach) {
            iterations += dip_candidates(&pb, &mut |p| consider(p, &mut best));
        }
    }
    best.map(|plan| Solution { plan, iterations })
}

/// Whether the dip family can move `D` at all (design §8), given its
/// least duration `bound` ([`dip_bound`]) and its largest speed in the
/// direction of `D`, `reach`: its durations are at most `c·(b1 + K + 1)`
/// (a pulse lasts `c·(b1 + 2α − 2b3) ≤ c·(b1 + 2√K)`, as `α − b3 =
/// sqrt(K + b3²) − b3 ≤ √K`, and `2√K ≤ K + 1`; a sustained peak
/// `c·(b1 + K + (1 − b3)²)`), so it moves at most `reach` times that; and
/// its speed runs monotonically from `v1` to `v2`, so where both have the
/// sign of `D` it moves at least the smaller speed times `bound`. Either
/// bound missing `|D|` by more than twice `consider`'s acceptance at the
/// longest duration (round-off of the plans' distances included) rules
/// the family out.
fn dip_can_reach(pb: &Problem, r: &Request, bound: f64, reach: f64) -> bool {
    let c = pb.c;
    let b1 = fabs(pb.a1);
    let sg = if pb.a1 > 0.0 { 1.0 } else { -1.0 };
    let kk = sg * (pb.v2 - pb.v1) / c - 0.5 * b1 * b1;
    let t_max = c * (b1 + kk + 1.0);
    let tol = 2.0
        * (ANYSTATE_ACCEPT_RELATIVE
            * (fabs(pb.d) + t_max * (fabs(r.v1) + fabs(r.v2) + pb.v_max + fabs(r.a1) * t_max))
            + r.d_round);
    let dist = fabs(pb.d);
    let s = if pb.d >= 0.0 { 1.0 } else { -1.0 };
    let least = mn(s * pb.v1, s * pb.v2) - pb.reach_margin;
    let slack = 1.0 + ANYSTATE_BOUND_RELATIVE;
    // Written so that a NaN bound rules nothing out.
    let too_short = reach * t_max * slack < dist - tol;
    let too_long = least > 0.0 && least * bound > (dist + tol) * slack;
    !(too_short || too_long)
}

/// The largest speed in the direction of `D` (its sign; `+` for `D = 0`) of
/// a plan whose ramps end at the speeds `ends` and at a junction speed in
/// `[lo, hi]`, plus [`Problem::reach_margin`]. Every ramp keeps its
/// acceleration's sign (part 1 is `a1 → 0` then a pulse, or one continued
/// pulse; part 2 one pulse; module docs), so the speed is monotone between
/// those ends. Non-positive: no plan of the regime moves towards `p2`.
fn reach_of(pb: &Problem, ends: [f64; 3], lo: f64, hi: f64) -> f64 {
    let [e0, e1, e2] = ends;
    let reach = if pb.d >= 0.0 {
        mx(mx(e0, e1), mx(e2, hi))
    } else {
        -mn(mn(e0, e1), mn(e2, lo))
    };
    reach + pb.reach_margin
}

/// The sine plan from a start above the usable speed (design §8): the
/// direct ramp `a1 → 0` to `v_r`, a cruise at `v_r`, then part 2 to `v2`,
/// every ramp the zero-end-jerk variant (`r.variant_first` and
/// `r.variant_last` set), whose speed is monotone, so `|v| ≤ max(|v_r|,
/// |v1|, |v2|)` holds without the usable speed's margin. `None` when the
/// cruise would be negative (the distance is shorter than the ramps'), and
/// the caller brakes to the usable speed instead.
pub(crate) fn top_cruise(data: &ShapeData, r: &Request) -> Option<Solution> {
    let mut pb = Problem::new(data, r);
    pb.m = VARIANT_K;
    let mut p = pb.plan_of(pb.v_r);
    let x = pb.evaluate(&mut p);
    let tc = (pb.d - x) / pb.v_r;
    if !(tc >= 0.0 && tc.is_finite()) {
        return None;
    }
    p.t_cruise = tc;
    let _ = pb.evaluate(&mut p);
    Some(Solution {
        plan: p,
        iterations: 0,
    })
}

/// The quickest stop of the family from a normalised start `(v1, a1)`
/// (inside the limits): part 1 alone to `v_p = 0`, i.e. the ramp
/// `a1 → A1 → 0` with a hold at `amax` when `|A1|` saturates, or the ramp
/// `a1 → 0` then the pulse `0 → A1 → 0` when `a1` overshoots rest (module
/// docs). The velocity change of a ramp `a → b` is `(a + b)/2·c·|b − a|`, so
/// `A1` is closed-form ([`Problem::part1_of`]). Returns the normalised
/// distance and duration, the plan the any-state planner makes for the
/// target `(p1 + distance, 0)` when it is the fastest of its family (for
/// constant-jerk it is: the time-optimal stop switches at most twice).
pub(crate) fn quickest_stop(data: &ShapeData, v1: f64, a1: f64, variant_first: bool) -> (f64, f64) {
    let r = Request {
        v1,
        a1,
        v2: 0.0,
        d: 0.0,
        d_round: 0.0,
        v_max: f64::INFINITY,
        variant_first,
        variant_last: false,
    };
    let pb = Problem::new(data, &r);
    let mut p = pb.plan_of(0.0);
    let x = pb.evaluate(&mut p);
    (x, p.duration)
}

/// Most candidates [`candidates`] keeps: 2 cruises, 4 breakpoints, up to
/// 6 roots in each of at most 16 regimes and of the dip family's two
/// equations would be more, but distinct plans of the family are few
/// (Ruckig's step 1 finds at most 5 valid profiles); the rest are the same
/// plan found twice, merged.
pub(crate) const MAX_CANDIDATES: usize = 8;

/// Every plan of the family for a normalised request (not only the
/// fastest, as [`solve`] returns): the valid profiles of Ruckig's step 1
/// (`position_third_step1.cpp`), from which the blocked durations follow
/// (`block.hpp`, design §9). The same enumeration as [`solve`] without its
/// early exit: the cruises at `±vmax`, the breakpoints, every regime's
/// roots (polished), the dip family. Two candidates with the same duration
/// (to `same` relative) are one plan. Returns the count
/// (at most [`MAX_CANDIDATES`], sorted by duration) and the iterations.
pub(crate) fn candidates(
    data: &ShapeData,
    r: &Request,
    same: f64,
    out: &mut [Plan; MAX_CANDIDATES],
) -> (usize, u32) {
    let c = data.c;
    let pb = Problem::new(data, r);
    let mut n = 0usize;
    let mut iterations = 0u32;
    let consider = |mut p: Plan, out: &mut [Plan; MAX_CANDIDATES], n: &mut usize| {
        let x = pb.evaluate(&mut p);
        let scale = fabs(pb.d)
            + p.duration * (fabs(r.v1) + fabs(r.v2) + fabs(p.v_p) + fabs(r.a1) * p.duration);
        let ok = p.duration.is_finite()
            && fabs(x - pb.d) <= ANYSTATE_ACCEPT_RELATIVE * scale + r.d_round;
        if !ok {
            return;
        }
        // By duration alone: the same plan has two junction speeds where a
        // part is empty (a reversal from vmax to −vmax is part 2 after an
        // empty part 1 at v_p = vmax, and part 1 before an empty part 2 at
        // −vmax).
        let dup = out
            .iter()
            .take(*n)
            .any(|q| fabs(q.duration - p.duration) <= same * p.duration.max(q.duration));
        if dup {
            return;
        }
        // Full: keep the fastest (the slowest is dropped).
        let slot = if *n < MAX_CANDIDATES {
            *n += 1;
            *n - 1
        } else {
            let Some((i, slowest)) = out
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.duration.total_cmp(&b.1.duration))
            else {
                return;
            };
            if slowest.duration <= p.duration {
                return;
            }
            i
        };
        if let Some(s) = out.get_mut(slot) {
            *s = p;
        }
    };
    let vm = pb.v_max;
    for v_p in [vm, -vm] {
        let mut p = pb.plan_of(v_p);
        let x = pb.evaluate(&mut p);
        let tc = (pb.d - x) / v_p;
        if tc > 0.0 && tc.is_finite() {
            p.t_cruise = tc;
            consider(p, out, &mut n);
        }
    }
    for v_p in [pb.v_r, pb.v2, pb.v2 - c, pb.v2 + c] {
        if fabs(v_p) <= vm {
            consider(pb.plan_of(v_p), out, &mut n);
        }
    }
    let mut regimes = [Regime::default(); 16];
    // Every plan of the family, not only the fastest: no regime left out.
    let n_regimes = enumerate_regimes(&pb, r.v2, c, false, &mut regimes);
    for g in regimes.iter().take(n_regimes) {
        let (a, b) = regime_param(&pb, g);
        let Some((a, b)) = regime_narrowed(&pb, g, a, b) else {
            continue;
        };
        let mut roots = [0.0; 6];
        let (k, it) = regime_roots(&pb, g, a, b, &mut roots);
        iterations += it;
        for &tau in roots.iter().take(k) {
            if let Some((p, _)) = polish(&pb, g, tau, None, &mut iterations) {
                consider(p, out, &mut n);
            }
        }
    }
    if pb.a1 != 0.0 {
        let mut dips = [Plan::default(); 4];
        let mut n_dips = 0usize;
        iterations += dip_candidates(&pb, &mut |p| {
            if let Some(s) = dips.get_mut(n_dips) {
                *s = p;
                n_dips += 1;
            }
        });
        for p in dips.iter().take(n_dips) {
            consider(*p, out, &mut n);
        }
    }
    if let Some(found) = out.get_mut(..n) {
        found.sort_unstable_by(|a, b| a.duration.total_cmp(&b.duration));
    }
    (n, iterations)
}

/// The plan of the family whose junction speed is `v_p`, with a cruise at
/// `v_p` taking the rest of the distance (`t_cruise = (D − S(v_p))/v_p`,
/// which may be negative: then no plan cruises at `v_p`), duration
/// included: the timed planner's family (design §9: a lower cruise speed).
/// At `v_p = 0` the cruise is 0 (its length is then free).
pub(crate) fn cruise_plan(data: &ShapeData, r: &Request, v_p: f64) -> Plan {
    let pb = Problem::new(data, r);
    let mut p = pb.plan_of(v_p);
    let x = pb.evaluate(&mut p);
    let tc = if v_p == 0.0 { 0.0 } else { (pb.d - x) / v_p };
    p.t_cruise = tc;
    p.duration += tc;
    p
}

/// Velocity control (design §9): part 1 alone, from the start to `v2` at
/// zero acceleration, position free (`d` unused); the plan and its
/// distance. For constant-jerk the time-optimal velocity change (one jerk
/// switch at most, as Ruckig's `velocity_third_step1.cpp`).
pub(crate) fn velocity_plan(data: &ShapeData, r: &Request) -> (Plan, f64) {
    let pb = Problem::new(data, r);
    let mut p = pb.plan_of(r.v2);
    let x = pb.evaluate(&mut p);
    (p, x)
}

/// The plan of the family at junction speed `v_p` without a cruise, and its
/// distance `S(v_p)` (module docs).
pub(crate) fn plan_at_speed(data: &ShapeData, r: &Request, v_p: f64) -> (Plan, f64) {
    let pb = Problem::new(data, r);
    let mut p = pb.plan_of(v_p);
    let x = pb.evaluate(&mut p);
    (p, x)
}

/// The candidate at a regime root `tau`, the root refined by secant steps
/// on the distance computed as the plan is (at most 8): the regime
/// polynomials' coefficients lose relative precision on motions far smaller
/// than the limits' scale (a start acceleration of 1e-5·amax from rest),
/// the plan's own formulas do not. Returns the plan with its distance
/// (`evaluate`'s, so that [`solve`] need not evaluate it again).
fn polish(
    pb: &Problem,
    g: &Regime,
    tau: f64,
    best: Option<f64>,
    iterations: &mut u32,
) -> Option<(Plan, f64)> {
    // The plan at `t`, its distance and its residual against `D`.
    let at = |t: f64| -> Option<(Plan, f64, f64)> {
        let mut p = plan_at(pb, g.s1, g.s2, g.sat1, g.sat2, g.v_sat1, t)?;
        let x = pb.evaluate(&mut p);
        Some((p, x, x - pb.d))
    };
    let (mut p, mut x, mut f) = at(tau)?;
    // A root whose plan is already slower than the best found (`best`, the
    // minimum-time solve only) by more than the polish can change a
    // duration cannot become the best: not polished (rare, as the regimes
    // are solved in the order of their lower bounds: 8 instructions a
    // random constant-jerk plan, docs/anystate.md).
    if best.is_some_and(|b| p.duration > b * (1.0 + ANYSTATE_POLISH_SKIP_RELATIVE)) {
        return None;
    }
    // A root that already meets `D` to the plan formulas' own round-off
    // (a closed-form root, [`quartic_roots`], usually does) gains nothing
    // from secant steps: kept as it is. The scale is `consider`'s in
    // [`solve`]: `D` and every speed times the duration.
    let scale = fabs(pb.d)
        + p.duration * (fabs(pb.v1) + fabs(pb.v2) + fabs(p.v_p) + fabs(pb.a1) * p.duration);
    if fabs(f) <= ANYSTATE_SECANT_ULPS * scale {
        return Some((p, x));
    }
    let (mut t0, mut t1) = (
        tau,
        tau * (1.0 + ANYSTATE_SECANT_STEP) + ANYSTATE_SECANT_FLOOR,
    );
    let (_, mut f0) = (p, f);
    let mut f1 = at(t1).map_or(f64::NAN, |(_, _, f)| f);
    // A root this close to where the regime's plan stops existing (a
    // junction speed within the step of vmax, or the distance of part 2
    // changing sign: a reversal from -vmax back to -vmax whose parts nearly
    // cancel) has no plan at the step up: step down, then by the small
    // step either way. Unpolished, such a root missed D by 4.5e-5 of it and
    // an in-limit start at -vmax was refused (design §8).
    for (step, sign) in [
        (ANYSTATE_SECANT_STEP, -1.0),
        (ANYSTATE_SECANT_STEP_SMALL, 1.0),
        (ANYSTATE_SECANT_STEP_SMALL, -1.0),
    ] {
        if f1.is_finite() {
            break;
        }
        t1 = tau * (1.0 + sign * step) + sign * ANYSTATE_SECANT_FLOOR;
        f1 = at(t1).map_or(f64::NAN, |(_, _, f)| f);
    }
    for _ in 0..8 {
        if f == 0.0 || !(f1 != f0) || !f1.is_finite() {
            break;
        }
        *iterations += 1;
        let t2 = t1 - f1 * (t1 - t0) / (f1 - f0);
        let Some((p2, x2, f2)) = at(t2) else { break };
        if fabs(f2) < fabs(f) {
            p = p2;
            x = x2;
            f = f2;
        }
        (t0, f0, t1, f1) = (t1, f1, t2, f2);
        if fabs(t1 - t0) <= ANYSTATE_SECANT_ULPS * fabs(t1) {
            break;
        }
    }
    Some((p, x))
}

/// A lower bound on the dip family's durations, `None` when it has no plan
/// (design §8). With `K = σ(v2 − v1)/c − b1²/2` (`dip_candidates`) the
/// end speed fixes the peak: a pulse has `α² = K + b3²`, so `α ≥ b3` needs
/// `K ≥ 0`, and lasts `c·(b1 + 2α − 2·b3)`, decreasing in `b3`; a sustained
/// peak holds `h = c·(b3² + K − 1) ≥ 0` (impossible for `K < 0`, as
/// `b3 ≤ b1 ≤ 1`) and lasts `c·(b1 + K + (1 − b3)²)`, decreasing too. Both
/// are least at `b3 = b1`, whatever the distance.
fn dip_bound(pb: &Problem) -> Option<f64> {
    let c = pb.c;
    let sg = if pb.a1 > 0.0 { 1.0 } else { -1.0 };
    let b1 = fabs(pb.a1);
    let kk = sg * (pb.v2 - pb.v1) / c - 0.5 * b1 * b1;
    if pb.a1 == 0.0 || !(kk >= 0.0) {
        return None;
    }
    let w = kk + b1 * b1;
    Some(if w <= 1.0 {
        c * (2.0 * sqrt(w) - b1)
    } else {
        c * (b1 + kk + (1.0 - b1) * (1.0 - b1))
    })
}

/// The dip family's candidates (module docs): parameter `b3 ∈ [0, |a1|]`;
/// with a pulse `α² = K + b3²` (`K` from the end speed), squared as in the
/// pulse–pulse regime; sustained, the hold is a quadratic in `b3`.
/// Returns the iterations spent.
fn dip_candidates(pb: &Problem, consider: &mut dyn FnMut(Plan)) -> u32 {
    let c = pb.c;
    let sg = if pb.a1 > 0.0 { 1.0 } else { -1.0 };
    let b1 = fabs(pb.a1);
    let kk = sg * (pb.v2 - pb.v1) / c - 0.5 * b1 * b1;
    let mut iterations = 0;
    let plan = |b3: f64, alpha: f64, h: f64| Plan {
        s1: sg,
        alpha1: alpha,
        h1: h,
        v_p: pb.v2,
        dip: true,
        a3: b3,
        ..Plan::default()
    };
    let b3_range = Iv::new(0.0, b1);
    // Pulse: α = sqrt(W), W = K + b3², unless the enclosure of its
    // distance over b3 ∈ [0, b1] misses D (design §8).
    // (A peak beyond 1 is no pulse: it saturates.)
    let w_range = b3_range * b3_range + kk;
    let (xr, _, tr) = pb.dip(b3_range, w_range.sqrt(), None);
    if w_range.lo <= 1.0 && !pb.misses_d(xr, xr.mag(), tr.mag()) {
        iterations += dip_pulse(pb, kk, &plan, consider);
    }
    // Sustained: α = 1, h = σ(v2 − v1) − c(b1²/2 + 1 − b3²).
    let h0 = sg * (pb.v2 - pb.v1) - c * (0.5 * b1 * b1 + 1.0);
    let hr = b3_range * b3_range * c + h0;
    let (xr, _, tr) = pb.dip(b3_range, Iv::from(1.0), Some(hr));
    if hr.hi < 0.0 || pb.misses_d(xr, xr.mag(), tr.mag()) {
        return iterations;
    }
    let x = Quart::X;
    let h = x * x * c + Quart::from(h0);
    let (xs, _, _) = pb.dip(x, Quart::from(1.0), Some(h));
    let g = Poly::from(pb.d) - xs.poly();
    let mut roots = [0.0; 6];
    let (n, it) = roots_in(&g, 0.0, b1, &mut roots);
    iterations += it;
    for &r in roots.iter().take(n) {
        let hr = h.poly().eval(r);
        if hr >= 0.0 {
            consider(plan(r, 1.0, hr));
        }
    }
    iterations
}

/// The dip family's pulse candidates (`α = sqrt(K + b3²)`), the iterations
/// spent. As the reversal regime ([`reversal_roots`]), the end speed's
/// hyperbola `α² − b3² = K` is rational in `u = α + b3`: `α = (u + K/u)/2`,
/// `b3 = (u − K/u)/2`, and the dip's distance ([`Problem::dip`], a cubic in
/// `(b3, α)` with every ramp's `m_b = m_f`) times `u³` is the quintic
/// `Σ c_i·u^i` ([`dip_quintic`]), a quartic for constant jerk (`c1 = c5 =
/// 0` at `m_f = 1/6`): no square root, no squaring (the sextic in `b3` it
/// replaces had the squaring's spurious roots to drop). `u = b3 + sqrt(b3²
/// + K)` is increasing, so `b3 ∈ [0, b1]` is `u ∈ [sqrt(K), b1 + sqrt(b1²
/// + K)]`; a plan needs `α ≥ b3`, i.e. `K ≥ 0`.
fn dip_pulse(
    pb: &Problem,
    kk: f64,
    plan: &dyn Fn(f64, f64, f64) -> Plan,
    consider: &mut dyn FnMut(Plan),
) -> u32 {
    if !(kk >= 0.0) {
        return 0;
    }
    let b1 = fabs(pb.a1);
    let g = dip_quintic(pb, kk);
    let mut roots = [0.0; 6];
    let (n, iterations) = roots_in(&g, sqrt(kk), b1 + sqrt(b1 * b1 + kk), &mut roots);
    for &u in roots.iter().take(n) {
        // u = 0 is the factor the clearing of 1/u added (K = 0 there).
        let b3 = (0.5 * (u - kk / u)).clamp(0.0, b1);
        let al = sqrt(kk + b3 * b3);
        if u > 0.0 && al >= b3 && al <= 1.0 {
            consider(plan(b3, al, 0.0));
        }
    }
    iterations
}

/// The dip family's pulse distance minus `D`, times `u³`, in `u = α + b3`
/// ([`dip_pulse`]): coefficients from [`Problem::dip`] with `α = (u +
/// K/u)/2`, `b3 = (u − K/u)/2` (σ the sign of `a1`, `b1 = |a1|`).
fn dip_quintic(pb: &Problem, kk: f64) -> Poly {
    let c = pb.c;
    let sg = if pb.a1 > 0.0 { 1.0 } else { -1.0 };
    let b1 = fabs(pb.a1);
    let mf = pb.m_first;
    let (v1, d) = (pb.v1, pb.d);
    let (cc, b1b1) = (c * c, b1 * b1);
    Series([
        sg * 3.0 * kk * kk * kk * cc * (2.0 * mf - 1.0) / 8.0,
        -sg * kk * kk * b1 * cc * (6.0 * mf - 1.0) / 8.0,
        kk * c * (sg * (4.0 * kk * c + b1b1 * c * (5.0 - 6.0 * mf)) + 8.0 * v1) / 4.0,
        -d + sg * b1 * cc * (kk * (6.0 * mf - 1.0) + b1b1 * (2.0 - 4.0 * mf)) / 4.0 + b1 * c * v1,
        sg * cc * (kk * (3.0 - 6.0 * mf) + b1b1 * (12.0 * mf - 2.0)) / 8.0,
        -sg * b1 * cc * (6.0 * mf - 1.0) / 8.0,
        0.0,
    ])
}

/// The interval of a regime's natural parameter (module docs) over its
/// junction-speed interval `[g.lo, g.hi]`, ascending.
fn regime_param(pb: &Problem, g: &Regime) -> (f64, f64) {
    let (a, b) = match (g.sat1, g.sat2) {
        (false, _) => (pb.alpha1_of(g.s1, g.lo), pb.alpha1_of(g.s1, g.hi)),
        (true, false) => {
            let alpha2_of = |v_p: f64| sqrt((g.s2 * (pb.v2 - v_p) / pb.c).max(0.0));
            (alpha2_of(g.lo), alpha2_of(g.hi))
        }
        (true, true) => (g.lo, g.hi),
    };
    (a.min(b), a.max(b))
}

/// Whether the distance `S − D` provably stays off zero for the regime's
/// parameters in `[a, b]` (design §8): the plan's own formulas
/// ([`Problem::part1`], [`Problem::part2`]) evaluated in interval
/// arithmetic enclose `S − D` there, and an enclosure that misses zero by
/// more than [`ANYSTATE_EXCLUDE_RELATIVE`] of the motion's scale (far
/// above its round-off, and ten times the acceptance of a plan) holds no
/// plan. Tens of operations instead of building the regime's polynomial;
/// what it cannot exclude goes to the polynomial and its isolation.
fn regime_excludes_root(pb: &Problem, g: &Regime, a: f64, b: f64) -> bool {
    if !pb.intervals {
        return false;
    }
    let Some(((x1, t1), (x2, t2))) = regime_distance(pb, g, Iv::new(a, b)) else {
        return false;
    };
    pb.misses_d(x1 + x2, x1.mag() + x2.mag(), t1.mag() + t2.mag())
}

/// The part of a regime's parameter interval `[a, b]` that can hold a
/// plan, `None` if none ([`regime_excludes_root`]): when the whole
/// interval's enclosure does not exclude it, its quarters are tested too
/// (each is narrower, so its enclosure is tighter), and the interval from
/// the first quarter not excluded to the last is returned. A root outside
/// it would be in an excluded quarter; the isolation of the narrower
/// interval finds fewer critical points to bracket.
fn regime_narrowed(pb: &Problem, g: &Regime, a: f64, b: f64) -> Option<(f64, f64)> {
    if regime_excludes_root(pb, g, a, b) {
        return None;
    }
    // Only the pulse–pulse sextic is isolated by derivatives: the other
    // regimes are quartics (or the quadratic), whose roots come in closed
    // form whatever the interval ([`quartic_roots`]), so narrowing them
    // costs two enclosures and saves nothing (on the hardest constant-jerk
    // requests, regimes holding a root took 6 to 13 enclosures).
    if !pb.intervals || g.sat1 || g.sat2 {
        return Some((a, b));
    }
    let at = |k: u32| {
        if k == 2 {
            b
        } else {
            a + (b - a) * (f64::from(k) * 0.5)
        }
    };
    let (mut first, mut last) = (None, None);
    for k in 0..2 {
        let (lo, hi) = (at(k), at(k + 1));
        if !regime_excludes_root(pb, g, lo, hi) {
            first = first.or(Some(lo));
            last = Some(hi);
        }
    }
    Some((first?, last?))
}

/// `sqrt(max(x, 0))`, of a number or of an interval.
trait SqrtPos {
    fn sqrt_pos(self) -> Self;
}

impl SqrtPos for f64 {
    fn sqrt_pos(self) -> f64 {
        sqrt(self.max(0.0))
    }
}

impl SqrtPos for Iv {
    fn sqrt_pos(self) -> Iv {
        self.sqrt()
    }
}

/// Part 1's and part 2's (distance, duration) at the regime parameter
/// `tau` (a number, or an interval for [`regime_excludes_root`]), by the
/// plan's own formulas; `None` for the sustained–sustained regime, which is
/// solved in closed form instead (in fewer operations than its enclosure
/// would take).
#[allow(clippy::type_complexity)]
fn regime_distance<T: Num + SqrtPos>(pb: &Problem, g: &Regime, tau: T) -> Option<((T, T), (T, T))> {
    let (s1, s2, c) = (g.s1, g.s2, pb.c);
    let v2 = T::from(pb.v2);
    Some(match (g.sat1, g.sat2) {
        (false, false) => {
            let (x1, v_p, t1) = pb.part1::<T, T>(s1, tau, None);
            let alpha2 = ((v2 - v_p) * (s2 / c)).sqrt_pos();
            ((x1, t1), pb.part2::<T, T>(s2, v_p, alpha2, None))
        }
        (false, true) => {
            let (x1, v_p, t1) = pb.part1::<T, T>(s1, tau, None);
            let h2 = (v2 - v_p) * s2 - c;
            ((x1, t1), pb.part2::<f64, T>(s2, v_p, 1.0, Some(h2)))
        }
        (true, false) => {
            let v_p = v2 - tau * tau * (s2 * c);
            let h1 = (v_p - g.v_sat1) * s1;
            let (x1, _, t1) = pb.part1::<f64, T>(s1, 1.0, Some(h1));
            ((x1, t1), pb.part2::<T, T>(s2, v_p, tau, None))
        }
        (true, true) => return None,
    })
}

/// `m_b` of the constant-jerk ramp (`k_up` of [`Shape::ConstantJerk`]),
/// the one shape whose continued pulse keeps the reversal quartic
/// ([`reversal_roots`]).
const CONSTANT_JERK_M: f64 = 1.0 / 6.0;

/// The pulse–pulse regime of a reversal (`s2 = −s1`) as a depressed
/// quartic instead of the squared sextic (design §8), where the shape
/// allows it; `None` where it does not (the caller builds the sextic).
///
/// Part 1 changes the speed by `s1·c·(α1² − a0²/2)` and part 2 by
/// `−s1·c·α2²`, so the end speed fixes `α1² − α2² = K` with `K =
/// s1·(v2 − u0)/c + a0²/2`. In `u = α1 + α2` that is `α1 − α2 = K/u`:
/// `α1 = (u + K/u)/2`, `α2 = (u − K/u)/2`, both rational in `u` and no
/// square root (Ruckig's `time_none` takes the middle jerk phase's duration
/// as its unknown for the same reason; `u` is that phase's acceleration
/// swing, re-derived here for any `(c, m_b)`). The distance, a cubic in
/// `(α1, α2)`, becomes `S − D = s1·c²/(4u)·(u⁴ + P·u² + Q·u − K²)` with
/// `P = 4K + a0²(6m − 5) + 8·s1·u0/c`, `Q = 4·s1·(x0 − D − a0·c·u0)/c² +
/// 2·a0³(1 − 2m)` when every ramp has the same `m_b = m` and `a0·(6m − 1)
/// = 0`: the terms in `u⁻³`, `u⁻²` and `u²` of the general Laurent
/// polynomial carry the factors `m + m1 − m3 − m_last` and `a0·(6m1 − 1)`.
/// So every constant-jerk reversal and every other shape's reversal whose
/// part 1 starts at zero acceleration (and whose ramps are not the sine
/// variant's mix) is a quartic: degree 4 instead of 6, no spurious roots
/// of a squaring. `u = α1 + sqrt(α1² − K)` is increasing in `α1`, so the
/// regime's `α1 ∈ [a, b]` is `u ∈ [u(a), u(b)]`; the roots are returned as
/// `α1`, ascending, the regime's parameter ([`polish`] refines them on the
/// plan's own distance).
fn reversal_roots(
    pb: &Problem,
    s1: f64,
    s2: f64,
    a: f64,
    b: f64,
    out: &mut [f64; 6],
) -> Option<(usize, u32)> {
    if !pb.reversal_quartic(s1, s2) {
        return None;
    }
    let (u0, a0) = pb.part1_base(s1);
    let x0 = if s1 * pb.a1 > 0.0 { 0.0 } else { pb.x_pre };
    let (c, m) = (pb.c, pb.m);
    let k = s1 * (pb.v2 - u0) / c + 0.5 * a0 * a0;
    let p2 = 4.0 * k + a0 * a0 * (6.0 * m - 5.0) + 8.0 * s1 * u0 / c;
    let p1 = 4.0 * s1 * (x0 - pb.d - a0 * c * u0) / (c * c) + 2.0 * a0 * a0 * a0 * (1.0 - 2.0 * m);
    let quartic = Series([-(k * k), p1, p2, 0.0, 1.0, 0.0, 0.0]);
    let u_of = |alpha: f64| alpha + sqrt((alpha * alpha - k).max(0.0));
    let mut us = [0.0; 6];
    let (lo, hi) = (u_of(a), u_of(b));
    let (mut n, mut it) = roots_in(&quartic, lo, hi, &mut us);
    // A motion tiny against the limits (normalised D of 1e-25 and below,
    // from rest: K = 0, so `u = 0` is a root at the interval's end and
    // the closed form declines) has its roots far below the interval's
    // top (`u ~ |D|^(1/3)` in `[0, 2]`); the isolation's Newton steps
    // on `u⁴` then shrink `u` by only 3/4 each and its iteration cap
    // (`ROOT_MAX_ITERATIONS`) left the root at twice its value, whose plan
    // overshot `D` and was dropped (a 1e-30 move at limits of 2 refused,
    // design §10). Only where a returned root is not one to round-off of
    // `p` ([`POLYNOMIAL_ZERO_ULPS`]) — every converged root keeps its
    // bits — the interval's top is cut to Fujiwara's bound on the roots'
    // magnitude, `2·max(|P|^(1/2), |Q|^(1/3), (K²/2)^(1/4))` (the quartic
    // is monic with no cubic term), and the roots isolated again below it,
    // in units of it: at most one more isolation (bounded work).
    // Also where no positive root was returned but the bound lies far
    // below the top ([`ANYSTATE_TINY_ROOTS_RELATIVE`]): the knots (the
    // derivatives' roots, as slow to reach) were left as far off, and
    // the root missed (a 1e-100 move at limits of 2).
    let bound = || {
        2.0 * sqrt(fabs(p2))
            .max(cbrt(fabs(p1)))
            .max(sqrt(sqrt(0.5 * k * k)))
            * ANYSTATE_ROOT_BOUND_SLACK
    };
    let positive = us.iter().take(n).filter(|&&u| u > 0.0);
    let unconverged = positive
        .clone()
        .any(|&u| !(fabs(quartic.eval_deg(u, 4)) <= POLYNOMIAL_ZERO_ULPS * quartic.size_deg(u, 4)));
    if unconverged || (positive.count() == 0 && bound() < ANYSTATE_TINY_ROOTS_RELATIVE * hi) {
        // In `w = u/σ`, σ the bound, the quartic `w⁴ + (P/σ²)·w² +
        // (Q/σ³)·w − K²/σ⁴` has coefficients of order one: `u⁴` itself
        // underflows for a move of 1e-300 (`u ~ 1e-100`).
        let sigma = bound();
        if sigma < hi && sigma > 0.0 {
            let (s2, s3) = (sigma * sigma, sigma * sigma * sigma);
            let scaled = Series([-(k / s2) * (k / s2), p1 / s3, p2 / s2, 0.0, 1.0, 0.0, 0.0]);
            let mut again = [0.0; 6];
            let (m, it2) = roots_in(&scaled, lo / sigma, 1.0f64.max(lo / sigma), &mut again);
            it += it2;
            if m > 0 {
                for (u, w) in us.iter_mut().zip(again.iter().take(m)) {
                    *u = w * sigma;
                }
                n = m;
            }
        }
    }
    let mut found = 0;
    for &u in us.iter().take(n) {
        // u = 0 is the factor the clearing of 1/u added (K = 0 there).
        let alpha1 = 0.5 * (u + k / u);
        if u > 0.0 && alpha1.is_finite() {
            if let Some(slot) = out.get_mut(found) {
                *slot = alpha1.clamp(a, b);
                found += 1;
            }
        }
    }
    Some((found, it))
}

/// The roots (parameter values `[a, b]`, [`regime_param`]) of one
/// regime's equation; returns how many and the iterations.
fn regime_roots(pb: &Problem, g: &Regime, a: f64, b: f64, out: &mut [f64; 6]) -> (usize, u32) {
    let (s1, s2, v_sat1) = (g.s1, g.s2, g.v_sat1);
    let c = pb.c;
    let (x, d) = (Quart::X, Quart::from(pb.d));
    match (g.sat1, g.sat2) {
        (false, false) => {
            if let Some(found) = reversal_roots(pb, s1, s2, a, b, out) {
                return found;
            }
            // Parameter α1; α2 = sqrt(W), S2 = α2·R (module docs). The
            // factors are cubics at most ([`Quart`]), their products the
            // sextic.
            let (x1, v_p, _) = pb.part1::<Quart, Quart>(s1, x, None);
            let w = (Quart::from(pb.v2) - v_p) * (s2 / c);
            let r = v_p * (2.0 * c) + w * (s2 * c * c * (1.0 + pb.m - pb.m_last));
            let e = (d - x1).poly();
            let (w, r) = (w.poly(), r.poly());
            let g = e * e - w * r * r;
            roots_in(&g, a, b, out)
        }
        (false, true) => {
            let (x1, v_p, _) = pb.part1::<Quart, Quart>(s1, x, None);
            let h2 = (Quart::from(pb.v2) - v_p) * s2 - c;
            let (x2, _) = pb.part2(s2, v_p, 1.0, Some(h2));
            roots_in(&(d - x1 - x2).poly(), a, b, out)
        }
        (true, false) => {
            // Parameter α2: v_p = v2 − s2·c·α2².
            let v_p = Quart::from(pb.v2) - x * x * (s2 * c);
            let h1 = (v_p - Quart::from(v_sat1)) * s1;
            let (x1, _, _) = pb.part1(s1, 1.0, Some(h1));
            let (x2, _) = pb.part2(s2, v_p, x, None);
            roots_in(&(d - x1 - x2).poly(), a, b, out)
        }
        (true, true) => {
            let x = Series([0.0, 1.0, 0.0]);
            let h1 = (x - Quad::from(v_sat1)) * s1;
            let h2 = (Quad::from(pb.v2) - x) * s2 - c;
            let (x1, _, _) = pb.part1(s1, 1.0, Some(h1));
            let (x2, _) = pb.part2(s2, x, 1.0, Some(h2));
            let [c0, c1, c2] = (Quad::from(pb.d) - x1 - x2).0;
            quadratic_roots(&Series([c0, c1, c2, 0.0, 0.0, 0.0, 0.0]), a, b, out)
        }
    }
}

/// The candidate of a regime at parameter `tau`, `None` if it falls outside
/// the regime (a spurious root of the squared pulse–pulse equation, or a
/// speed beyond `vmax`).
fn plan_at(
    pb: &Problem,
    s1: f64,
    s2: f64,
    sat1: bool,
    sat2: bool,
    v_sat1: f64,
    tau: f64,
) -> Option<Plan> {
    let c = pb.c;
    let (alpha1, h1, v_p, alpha2, h2) = match (sat1, sat2) {
        (false, false) => {
            let (x1, v_p, _) = pb.part1(s1, tau, Some(0.0));
            let w = s2 * (pb.v2 - v_p) / c;
            let r = 2.0 * c * v_p + s2 * c * c * (1.0 + pb.m - pb.m_last) * w;
            // α2·R = D − S1 with α2 ≥ 0: the squaring's other branch is not
            // a plan.
            if (pb.d - x1) * r < 0.0 {
                return None;
            }
            (tau, 0.0, v_p, sqrt(w.max(0.0)), 0.0)
        }
        (false, true) => {
            let (_, v_p, _) = pb.part1(s1, tau, Some(0.0));
            (tau, 0.0, v_p, 1.0, (s2 * (pb.v2 - v_p) - c).max(0.0))
        }
        (true, false) => {
            let v_p = pb.v2 - s2 * c * tau * tau;
            (1.0, (s1 * (v_p - v_sat1)).max(0.0), v_p, tau, 0.0)
        }
        (true, true) => (
            1.0,
            (s1 * (tau - v_sat1)).max(0.0),
            tau,
            1.0,
            (s2 * (pb.v2 - tau) - c).max(0.0),
        ),
    };
    if !(fabs(v_p) <= pb.v_max * (1.0 + ANYSTATE_BOUND_SLACK))
        || !(alpha2 <= 1.0 + ANYSTATE_BOUND_SLACK)
    {
        return None;
    }
    Some(Plan {
        s1,
        alpha1: alpha1.min(1.0),
        h1,
        v_p: v_p.clamp(-pb.v_max, pb.v_max),
        t_cruise: 0.0,
        s2,
        alpha2: alpha2.min(1.0),
        h2,
        duration: 0.0,
        dip: false,
        a3: 0.0,
    })
}

/// All real roots of `p` in `[lo, hi]`, ascending, and the iterations
/// spent: the roots of `p'` (recursively, down to a line) cut `[lo, hi]`
/// into pieces where `p` is monotone, and each piece with a sign change
/// holds one root, found by safeguarded Newton ([`monotone_root`], at most
/// [`ROOT_MAX_ITERATIONS`] steps). A critical point where `p` vanishes to
/// round-off (a double root: `S` touching `D`) counts as a root. Work: at
/// most 21 root searches for a sextic.
pub(crate) fn roots_in(p: &Poly, lo: f64, hi: f64, out: &mut [f64; 6]) -> (usize, u32) {
    let n = p.degree();
    if n == 0 || !(lo <= hi) {
        return (0, 0);
    }
    if n <= 2 {
        return quadratic_roots(p, lo, hi, out);
    }
    // p^(start) has no root in [lo, hi] (at worst the constant p^(n)), so
    // p^(start−1) is monotone there: the isolation starts at that order,
    // with no knots.
    let start = rootless_order(p, n, lo, hi);
    if start == 0 {
        return (0, 0);
    }
    // A quartic in closed form where that can be trusted
    // ([`quartic_roots`]); the isolation below otherwise, its iterations
    // added to the attempt's.
    let mut attempt = 0;
    if n == 4 {
        match quartic_roots(p, lo, hi, out) {
            Ok(found) => return found,
            Err(it) => attempt = it,
        }
    }
    let (count, iterations) = isolate(p, n, start, lo, hi, out);
    (count, attempt + iterations)
}

/// [`roots_in`]'s isolation of the roots of `p` (degree `n`) in `[lo,
/// hi]`, from the derivative order `start` whose `p^(start)` has no root
/// there ([`rootless_order`]) down to `p`.
fn isolate(p: &Poly, n: usize, start: usize, lo: f64, hi: f64, out: &mut [f64; 6]) -> (usize, u32) {
    // derivs[i] = p^(i), up to p^(start).
    let mut derivs = [Series([0.0; N]); N + 1];
    derivs[0] = *p;
    for i in 1..=start {
        let prev = derivs.get(i - 1).copied().unwrap_or(ZERO);
        if let Some(d) = derivs.get_mut(i) {
            *d = prev.derivative();
        }
    }
    let mut iterations = 0;
    // Roots of the current level.
    let mut roots = [0.0; 6];
    let mut count = 0;
    for level in (0..start).rev() {
        let q = &derivs[level];
        let deg = n - level;
        if deg <= 2 && level > 0 {
            // A derivative of degree ≤ 2: its roots (knots of the level
            // above) in closed form ([`quadratic_roots`]), not by a search
            // in each monotone piece.
            let (m, it) = quadratic_roots(q, lo, hi, &mut roots);
            iterations += it;
            count = m;
            continue;
        }
        let mut next = [0.0; 6];
        let mut m = 0;
        let mut a = lo;
        let mut fa = q.eval_deg(a, deg);
        // Round-off of q at x, for the double-root test: the size of its
        // largest term there.
        let tiny = |x: f64| {
            let mut size: f64 = 0.0;
            let mut xi = 1.0;
            for c in q.0 {
                size = size.max(fabs(c) * xi);
                xi *= fabs(x);
            }
            POLYNOMIAL_ZERO_ULPS * size
        };
        let push = |x: f64, next: &mut [f64; 6], m: &mut usize| {
            if *m < 6 && (*m == 0 || next.get(*m - 1).is_none_or(|&l| x > l)) {
                if let Some(s) = next.get_mut(*m) {
                    *s = x;
                }
                *m += 1;
            }
        };
        if fa == 0.0 {
            push(a, &mut next, &mut m);
        }
        // The knots: this level's critical points, then the interval's end.
        let knots = roots
            .iter()
            .take(count)
            .copied()
            .chain(core::iter::once(hi));
        for (i, b) in knots.enumerate() {
            if !(b > a) {
                continue;
            }
            let fb = q.eval_deg(b, deg);
            if fb == 0.0 {
                push(b, &mut next, &mut m);
            } else if fa != 0.0 && (fa < 0.0) != (fb < 0.0) {
                // A knot (a derivative's root) needs only be where the
                // derivative is round-off; a root of p itself is
                // converged further (its plan's duration is compared
                // with Ruckig's to 1e-12, design §8).
                let residual = if level > 0 {
                    ROOT_RESIDUAL_ULPS
                } else {
                    ROOT_RESIDUAL_ULPS_FINAL
                };
                let (x, it) = monotone_root(q, &derivs[level + 1], deg, (a, b), (fa, fb), residual);
                iterations += it;
                push(x, &mut next, &mut m);
            } else if level == 0 && i < count && fabs(fb) <= tiny(b) {
                // A critical point of p where p vanishes to round-off.
                push(b, &mut next, &mut m);
            }
            a = b;
            fa = fb;
        }
        roots = next;
        count = m;
    }
    *out = roots;
    (count, iterations)
}

/// The real roots in `[lo, hi]` of `p` of degree 1 or 2, ascending, in
/// closed form (design §8: the sustained–sustained regime is a quadratic
/// in `v_p`): the stable pair `q = −(c1 + sign(c1)·sqrt(Δ))/2`, `q/c2`,
/// `c0/q`, each polished by one Newton step kept in `[lo, hi]` (counted as
/// an iteration). As [`roots_in`], a vertex inside where `p` vanishes to
/// round-off (`Δ < 0` by round-off: `S` touching `D`) is a root, and so is
/// an end where `p` is exactly zero.
fn quadratic_roots(p: &Poly, lo: f64, hi: f64, out: &mut [f64; 6]) -> (usize, u32) {
    let [c0, c1, c2, ..] = p.0;
    let eval = |x: f64| (c2 * x + c1) * x + c0;
    // The size of the largest term at x: the round-off scale of p(x).
    let tiny = |x: f64| POLYNOMIAL_ZERO_ULPS * mx(mx(fabs(c0), fabs(c1 * x)), fabs(c2 * x * x));
    let mut found = [0.0; 2];
    let mut m = 0usize;
    let mut cand = [f64::NAN; 2];
    if c2 == 0.0 {
        cand[0] = -c0 / c1;
    } else {
        let disc = c1 * c1 - 4.0 * c2 * c0;
        if disc >= 0.0 {
            let sq = sqrt(disc);
            let q = -0.5 * (c1 + if c1 >= 0.0 { sq } else { -sq });
            let (r1, r2) = (q / c2, if q != 0.0 { c0 / q } else { q / c2 });
            cand = [mn(r1, r2), mx(r1, r2)];
        } else {
            let v = -c1 / (2.0 * c2);
            if fabs(eval(v)) <= tiny(v) {
                cand[0] = v;
            }
        }
    }
    let mut iterations = 0;
    for r in cand {
        if !(r >= lo && r <= hi) {
            // An end where p is exactly zero is a root there.
            let end = if r < lo { lo } else { hi };
            if r.is_finite() && eval(end) == 0.0 && found.get(m.wrapping_sub(1)) != Some(&end) {
                if let Some(s) = found.get_mut(m) {
                    *s = end;
                    m += 1;
                }
            }
            continue;
        }
        // One Newton step, kept if it stays inside and does not grow |p|.
        let f = eval(r);
        let df = 2.0 * c2 * r + c1;
        let x = r - f / df;
        iterations += 1;
        let r = if x >= lo && x <= hi && fabs(eval(x)) <= fabs(f) {
            x
        } else {
            r
        };
        if m == 0 || found.get(m - 1).is_some_and(|&l| r > l) {
            if let Some(s) = found.get_mut(m) {
                *s = r;
                m += 1;
            }
        }
    }
    if let Some(dst) = out.get_mut(..m) {
        dst.copy_from_slice(found.get(..m).unwrap_or(&[]));
    }
    (m, iterations)
}

/// The real roots in `[lo, hi]` of `p` of degree 4, ascending, in closed
/// form (design §8: the reversal pulse–pulse regime, the pulse–sustained and
/// sustained–pulse regimes and the dip family's polynomials of constant
/// jerk are quartics), or `Err` with the iterations spent where the closed
/// form cannot be trusted, for [`roots_in`]'s isolation to take over.
///
/// Ferrari's method, as Ruckig's `solve_quart_monic` but derived again
/// here: `p` made monic and depressed (`x = y − a3/4`: `y⁴ + P·y² + Q·y +
/// R`), the largest root `m` of the resolvent cubic `m³ + P·m² + (P²/4 −
/// R)·m − Q²/8` ([`resolvent_root`], positive when `Q ≠ 0`) splits it
/// into `(y² + σ·y + P/2 + m − Q/(2σ))·(y² − σ·y + P/2 + m + Q/(2σ))`,
/// `σ = sqrt(2m)`, and each factor's roots are in closed form (`Q = 0`:
/// the biquadratic `z² + P·z + R` in `z = y²`). Every root is then
/// polished on `p` itself by at most [`QUARTIC_POLISH_STEPS`] Newton steps
/// (each an iteration), so the closed form's round-off (the depression, the
/// cubic's trigonometry) is gone where the root is simple.
///
/// Ill-conditioned, and isolated instead (counted: `Err`): a resolvent root
/// `m ≤ 0` (it is positive when `Q ≠ 0`), a factor's discriminant (or the
/// biquadratic's `z`) within [`ANYSTATE_QUARTIC_SPLIT_RELATIVE`] of its
/// scale (a double or nearly double root: `S` touching `D`), two roots
/// that polish to within that fraction of each other, a polished root
/// whose value is not round-off of `p` ([`POLYNOMIAL_ZERO_ULPS`] of its
/// terms), `p` exactly zero at an end (the isolation's own cases), any
/// non-finite intermediate, or a count of roots in `[lo, hi]` whose parity
/// disagrees with the signs of `p` at the ends (a root the closed form
/// placed on the wrong side of an end).
fn quartic_roots(p: &Poly, lo: f64, hi: f64, out: &mut [f64; 6]) -> Result<(usize, u32), u32> {
    let [e0, e1, e2, e3, e4, ..] = p.0;
    let (a3, a2, a1, a0) = (e3 / e4, e2 / e4, e1 / e4, e0 / e4);
    // Depressed: x = y − s, s = a3/4 (exactly zero for the reversal quartic).
    let s = 0.25 * a3;
    let s2 = s * s;
    let pp = a2 - 6.0 * s2;
    let qq = a1 - 2.0 * a2 * s + 8.0 * s2 * s;
    let rr = a0 - a1 * s + a2 * s2 - 3.0 * s2 * s2;
    let split = ANYSTATE_QUARTIC_SPLIT_RELATIVE;
    let mut iterations = 0u32;
    let mut ys = [f64::NAN; 4];
    // The roots of y² + b·y + c; Err if nearly double.
    let quad = |b: f64, c: f64, slots: &mut [f64]| -> Result<(), ()> {
        let disc = b * b - 4.0 * c;
        if !(fabs(disc) > split * (b * b + 4.0 * fabs(c))) {
            return Err(());
        }
        if disc > 0.0 {
            let sq = sqrt(disc);
            let q = -0.5 * (b + if b >= 0.0 { sq } else { -sq });
            if let [r1, r2, ..] = slots {
                *r1 = q;
                *r2 = if q != 0.0 { c / q } else { 0.0 };
            }
        }
        Ok(())
    };
    if qq == 0.0 {
        // Biquadratic: z = y² from z² + P·z + R, y = ±sqrt(z) for z > 0.
        // The scale of z (the roots' squares): |P| + sqrt(|R|) (Q = 0).
        let z_scale = fabs(pp) + sqrt(fabs(rr));
        let mut zs = [f64::NAN; 2];
        if quad(pp, rr, &mut zs).is_err() {
            return Err(iterations);
        }
        for (k, z) in zs.into_iter().enumerate() {
            if z.is_nan() {
                continue;
            }
            if !(fabs(z) > split * z_scale) {
                return Err(iterations);
            }
            if z > 0.0 {
                let y = sqrt(z);
                if let Some([lo_y, hi_y]) = ys.get_mut(2 * k..2 * k + 2) {
                    *lo_y = -y;
                    *hi_y = y;
                }
            }
        }
    } else {
        let (m, it) = resolvent_root(pp, 0.25 * pp * pp - rr, -0.125 * qq * qq);
        iterations += it;
        if !(m > 0.0) || !m.is_finite() {
            return Err(iterations);
        }
        let sigma = sqrt(2.0 * m);
        let half = 0.5 * pp + m;
        let shift = qq / (2.0 * sigma);
        let (first, second) = ys.split_at_mut(2);
        if quad(sigma, half - shift, first).is_err() || quad(-sigma, half + shift, second).is_err()
        {
            return Err(iterations);
        }
    }
    // Polished on p, kept in [lo, hi], ascending.
    let mut found = [0.0f64; 4];
    let mut n = 0usize;
    for y in ys {
        if y.is_nan() {
            continue;
        }
        let mut x = y - s;
        // A root well outside [lo, hi] is not the regime's (its polish is
        // not needed); one within the split's error of an end is polished
        // and then placed.
        if !(x >= lo - split * fabs(lo) - split * (hi - lo)
            && x <= hi + split * fabs(hi) + split * (hi - lo))
        {
            continue;
        }
        for _ in 0..QUARTIC_POLISH_STEPS {
            let f = p.eval_deg(x, 4);
            if fabs(f) <= ROOT_RESIDUAL_ULPS_FINAL * p.size_deg(x, 4) {
                break;
            }
            iterations += 1;
            let df = (((4.0 * e4 * x + 3.0 * e3) * x + 2.0 * e2) * x) + e1;
            x -= f / df;
        }
        if !x.is_finite() || fabs(p.eval_deg(x, 4)) > POLYNOMIAL_ZERO_ULPS * p.size_deg(x, 4) {
            return Err(iterations);
        }
        if !(x >= lo && x <= hi) {
            continue;
        }
        // Insertion, ascending.
        let mut i = n;
        while i > 0 && found.get(i - 1).is_some_and(|&l| l > x) {
            if let Some(&l) = found.get(i - 1) {
                if let Some(slot) = found.get_mut(i) {
                    *slot = l;
                }
            }
            i -= 1;
        }
        if let Some(slot) = found.get_mut(i) {
            *slot = x;
        }
        n += 1;
    }
    let roots = found.get(..n).unwrap_or(&[]);
    if roots
        .windows(2)
        .any(|w| !(w[1] - w[0] > split * mx(fabs(w[0]), fabs(w[1]))))
    {
        return Err(iterations);
    }
    let (f_lo, f_hi) = (p.eval_deg(lo, 4), p.eval_deg(hi, 4));
    if f_lo == 0.0 || f_hi == 0.0 || !(f_lo.is_finite() && f_hi.is_finite()) {
        return Err(iterations);
    }
    if ((f_lo < 0.0) != (f_hi < 0.0)) != (n % 2 == 1) {
        return Err(iterations);
    }
    if let Some(dst) = out.get_mut(..n) {
        dst.copy_from_slice(roots);
    }
    Ok((n, iterations))
}

/// The largest real root of the cubic `m³ + b·m² + c·m + d`, in closed form
/// (Cardano where one root is real, the trigonometric form where three
/// are: depressed by `m = z − b/3`), then at most two Newton steps on the
/// cubic (each an iteration) from above it, returned with the iterations.
fn resolvent_root(b: f64, c: f64, d: f64) -> (f64, u32) {
    let third = b / 3.0;
    let pz = c - b * third;
    let qz = (2.0 * third * third - c) * third + d;
    let w = -0.5 * qz;
    let p3 = pz / 3.0;
    let delta = w * w + p3 * p3 * p3;
    let z = if delta > 0.0 {
        let a = cbrt(fabs(w) + sqrt(delta));
        let a = if w < 0.0 { -a } else { a };
        if a != 0.0 {
            a - p3 / a
        } else {
            0.0
        }
    } else {
        let rho = sqrt(-p3);
        let cos3 = if rho > 0.0 {
            (w / (rho * rho * rho)).clamp(-1.0, 1.0)
        } else {
            1.0
        };
        2.0 * rho * cos(acos(cos3) / 3.0)
    };
    let mut m = z - third;
    let mut iterations = 0;
    for _ in 0..QUARTIC_POLISH_STEPS {
        let f = ((m + b) * m + c) * m + d;
        let df = (3.0 * m + 2.0 * b) * m + c;
        let size = ((fabs(m) + fabs(b)) * fabs(m) + fabs(c)) * fabs(m) + fabs(d);
        if fabs(f) <= ROOT_RESIDUAL_ULPS_FINAL * size || !(df != 0.0) {
            break;
        }
        iterations += 1;
        let next = m - f / df;
        // Keep the step only if it lowers |f| (round-off near a multiple
        // root can send Newton astray).
        if fabs(((next + b) * next + c) * next + d) <= fabs(f) {
            m = next;
        } else {
            break;
        }
    }
    (m, iterations)
}

/// The lowest derivative order `j ≤ n` (`n` the degree of `p`) at which
/// `p^(j)` provably has no root in `[lo, hi]`, `0` meaning `p` itself has
/// none: in the Taylor expansion at the midpoint `m`, `p(m + r·t) = Σ
/// b_k·t^k` (`r` the half-width, `|t| ≤ 1`), `p^(j)/j!` is `Σ_k C(k, j)·b_k
/// (r·t)^(k−j)`, and its constant term outweighing all the others and
/// their round-off proves it rootless. Most regimes have no root (~85 % of
/// those solved on random requests, design §8): this costs two Taylor
/// shifts (21 multiply-adds each for a sextic) instead of the isolation's
/// root searches; and where `p` has roots, `p^(j)` rootless makes
/// `p^(j−1)` monotone on `[lo, hi]`, so the isolation ([`roots_in`])
/// starts at order `j − 1` instead of at the line `p^(n−1)`.
fn rootless_order(p: &Poly, n: usize, lo: f64, hi: f64) -> usize {
    let m = 0.5 * (lo + hi);
    let r = 0.5 * (hi - lo);
    // Taylor shift by repeated synthetic division: b[k] = p^(k)(m)/k!.
    let mut b = p.0;
    for k in 0..n {
        for i in (k..n).rev() {
            let hi_c = b.get(i + 1).copied().unwrap_or(0.0);
            if let Some(c) = b.get_mut(i) {
                *c += m * hi_c;
            }
        }
    }
    // Σ_{k>j} C(k, j)·|b_k|·r^(k−j), the binomial built as it goes.
    let rest = |j: usize| {
        let (mut rest, mut rk, mut binom) = (0.0, 1.0, 1.0);
        for (i, &bk) in b.iter().enumerate().take(n + 1).skip(j + 1) {
            rk *= r;
            binom = binom * i as f64 / (i - j) as f64;
            rest += binom * fabs(bk) * rk;
        }
        rest
    };
    // Order 0 first (most regimes stop here): round-off of p(m), the size
    // of its largest term there.
    let mut size0: f64 = 0.0;
    let mut mi = 1.0;
    for c in p.0 {
        size0 = size0.max(fabs(c) * mi);
        mi *= fabs(m);
    }
    if fabs(b[0]) > rest(0) * (1.0 + POLYNOMIAL_ZERO_ULPS) + POLYNOMIAL_ZERO_ULPS * size0 {
        return 0;
    }
    // The same shift of |coefficients| at |m| gives, for each order, the
    // sum of its terms' magnitudes at m: the round-off scale of b[k].
    let mut size = p.0.map(fabs);
    let am = fabs(m);
    for k in 0..n {
        for i in (k..n).rev() {
            let hi_s = size.get(i + 1).copied().unwrap_or(0.0);
            if let Some(c) = size.get_mut(i) {
                *c += am * hi_s;
            }
        }
    }
    for j in 1..n {
        let (bj, sj) = (
            b.get(j).copied().unwrap_or(0.0),
            size.get(j).copied().unwrap_or(0.0),
        );
        if fabs(bj) > rest(j) * (1.0 + POLYNOMIAL_ZERO_ULPS) + POLYNOMIAL_ZERO_ULPS * sj {
            return j;
        }
    }
    n
}

/// The root of `q` (degree `deg`) on `[a, b]` where `q` is monotone and
/// changes sign (`fa = q(a)`, `fb = q(b)`), by Newton's method kept inside
/// the bracket (a step that leaves it is a bisection), from the secant
/// point of the bracket. It stops at a value within `residual` of the
/// terms' size `Σ|c_i|·|x|^i` (round-off: [`ROOT_RESIDUAL_ULPS`],
/// [`ROOT_RESIDUAL_ULPS_FINAL`]), or at a step or bracket within
/// [`ROOT_STEP_ULPS`] of the root.
fn monotone_root(
    q: &Poly,
    dq: &Poly,
    deg: usize,
    ab: (f64, f64),
    fab: (f64, f64),
    residual: f64,
) -> (f64, u32) {
    let ((mut a, mut b), (fa, fb)) = (ab, fab);
    let neg_at_a = fa < 0.0;
    // Regula falsi start (inside, as fa and fb differ in sign), the
    // midpoint if it rounds onto an end.
    let secant = a - fa * (b - a) / (fb - fa);
    let mut x = if secant > a && secant < b {
        secant
    } else {
        0.5 * (a + b)
    };
    let mut it = 0;
    while it < ROOT_MAX_ITERATIONS {
        it += 1;
        let f = q.eval_deg(x, deg);
        if fabs(f) <= residual * q.size_deg(x, deg) {
            return (x, it);
        }
        if (f < 0.0) == neg_at_a {
            a = x;
        } else {
            b = x;
        }
        let df = dq.eval_deg(x, deg - 1);
        let newton = x - f / df;
        let next = if newton > a && newton < b && df != 0.0 {
            newton
        } else {
            0.5 * (a + b)
        };
        if fabs(next - x) <= ROOT_STEP_ULPS * fabs(x) || b - a <= ROOT_STEP_ULPS * fabs(x) {
            return (next, it);
        }
        x = next;
    }
    (x, it)
}

/// Coefficients of a ramp quintic from acceleration `a` to `b` over `h`
/// (template `quintic` = c3, c4, c5 of design §3's normalised ramp up),
/// starting at position `x`, speed `u`.
pub(crate) fn ramp_quintic(
    t0: f64,
    h: f64,
    x: f64,
    u: f64,
    a: f64,
    b: f64,
    quintic: [f64; 3],
) -> Quintic {
    // The jerk scale Δa/h (about jmax/c) first, times the template's c,
    // then divided by h one at a time: each step is a normal number where
    // Δa·c (a subnormal Δa·c3, a start acceleration of 4.9e-320 under jmax
    // = 2.2e-16: the jerk 2e-4 over) or h², h³ (a ramp of 1.4e-108 s: h³
    // subnormal, 1.86·jmax) lose their bits (fuzz/regressions/segment/;
    // design §7.1, the limits are hard). The c before the divisions: a zero
    // c4, c5 (constant jerk) stays 0 where jerk/h/h overflows.
    let jerk = (b - a) / h;
    let [c3, c4, c5] = quintic;
    Quintic::new(
        t0,
        h,
        [x, u, 0.5 * a, jerk * c3, jerk * c4 / h, jerk * c5 / h / h],
    )
}

/// `(c3, c4, c5)` and `m_b` of the ramps of `shape`, or of the variant.
pub(crate) fn template(shape: Shape, variant: bool) -> ([f64; 3], f64) {
    if variant {
        (VARIANT_QUINTIC, VARIANT_K)
    } else {
        let d = shape.data();
        (d.quintic, d.k_up)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// (x − 1)(x − 2)(x − 3) = x³ − 6x² + 11x − 6: three roots.
    #[test]
    fn cubic_roots() {
        let p = Series([-6.0, 11.0, -6.0, 1.0, 0.0, 0.0, 0.0]);
        let mut out = [0.0; 6];
        let (n, _) = roots_in(&p, 0.0, 10.0, &mut out);
        assert_eq!(n, 3);
        for (r, e) in out.iter().zip([1.0, 2.0, 3.0]) {
            assert!((r - e).abs() < 1e-14, "{r}");
        }
        let (n, _) = roots_in(&p, 1.5, 2.5, &mut out);
        assert_eq!((n, (out[0] - 2.0).abs() < 1e-14), (1, true));
    }

    /// The interval enclosure of a regime's distance holds the distance at
    /// every parameter of the interval, and that distance is the plan's
    /// own ([`Problem::evaluate`] of [`plan_at`]): the exclusion test can
    /// only skip regimes without a plan (design §8).
    #[test]
    fn regime_enclosures_hold_the_plans_distances() {
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut unit = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut checked, mut excluded) = (0, 0);
        for shape in Shape::ALL {
            let data = shape.data();
            for _ in 0..300 {
                let v_max = 0.1 + 10.0 * unit();
                let r = Request {
                    v1: v_max * (2.0 * unit() - 1.0),
                    a1: 2.0 * unit() - 1.0,
                    v2: v_max * (2.0 * unit() - 1.0),
                    d: 40.0 * (2.0 * unit() - 1.0),
                    d_round: 0.0,
                    v_max,
                    variant_first: shape == Shape::Sine,
                    variant_last: false,
                };
                let pb = Problem::new(&data, &r);
                let mut regimes = [Regime::default(); 16];
                let n = enumerate_regimes(&pb, r.v2, data.c, false, &mut regimes);
                for g in regimes.iter().take(n) {
                    let (a, b) = regime_param(&pb, g);
                    let Some(((x1, _), (x2, _))) = regime_distance(&pb, g, Iv::new(a, b)) else {
                        continue;
                    };
                    let (lo, hi) = ((x1 + x2).lo, (x1 + x2).hi);
                    excluded += usize::from(regime_excludes_root(&pb, g, a, b));
                    for k in 0..=16 {
                        let tau = a + (b - a) * f64::from(k) / 16.0;
                        let ((y1, _), (y2, _)) = regime_distance(&pb, g, tau).unwrap();
                        let y = y1 + y2;
                        let slack = 1e-12 * (fabs(y1) + fabs(y2) + fabs(lo) + fabs(hi));
                        assert!(
                            y >= lo - slack && y <= hi + slack,
                            "{g:?} {tau}: {y} not in [{lo}, {hi}]"
                        );
                        if let Some(mut p) = plan_at(&pb, g.s1, g.s2, g.sat1, g.sat2, g.v_sat1, tau)
                        {
                            let x = pb.evaluate(&mut p);
                            let scale = fabs(y1) + fabs(y2) + p.duration * (2.0 * v_max + 1.0);
                            assert!(
                                fabs(x - y) <= 1e-12 * scale,
                                "{g:?} {tau}: plan {x}, regime {y}"
                            );
                            checked += 1;
                        }
                    }
                }
            }
        }
        // Enough plans compared, and the test does exclude regimes.
        assert!(checked > 10_000 && excluded > 100, "{checked} {excluded}");
    }

    /// The reversal quartic ([`reversal_roots`]) and the dip family's
    /// quintic ([`dip_quintic`]) in `u` are the plans' own distances: at
    /// random `u`, `s1·c²/(4u)·quartic(u)` is `S − D` of part 1 and part 2
    /// at `α1 = (u + K/u)/2`, `α2 = (u − K/u)/2` (whose end speed is `v2`),
    /// and `quintic(u)/u³` the dip's distance minus `D` at `α`, `b3` of
    /// `u`, for every shape the reductions apply to.
    #[test]
    fn reversal_and_dip_polynomials_are_the_plans_distances() {
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut unit = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut quartics, mut dips) = (0, 0);
        for shape in Shape::ALL {
            let data = shape.data();
            for _ in 0..400 {
                let r = Request {
                    v1: 4.0 * unit() - 2.0,
                    a1: 2.0 * unit() - 1.0,
                    v2: 4.0 * unit() - 2.0,
                    d: 20.0 * unit() - 10.0,
                    d_round: 0.0,
                    v_max: 2.0,
                    variant_first: false,
                    variant_last: false,
                };
                let pb = Problem::new(&data, &r);
                let u = 0.05 + 2.0 * unit();
                for s1 in [1.0, -1.0] {
                    let mut out = [0.0; 6];
                    if reversal_roots(&pb, s1, -s1, 0.0, 1.0, &mut out).is_none() {
                        continue;
                    }
                    // The quartic's coefficients, as reversal_roots builds them.
                    let (u0, a0) = pb.part1_base(s1);
                    let x0 = if s1 * pb.a1 > 0.0 { 0.0 } else { pb.x_pre };
                    let (c, m) = (pb.c, pb.m);
                    let k = s1 * (pb.v2 - u0) / c + 0.5 * a0 * a0;
                    let p2 = 4.0 * k + a0 * a0 * (6.0 * m - 5.0) + 8.0 * s1 * u0 / c;
                    let p1 = 4.0 * s1 * (x0 - pb.d - a0 * c * u0) / (c * c)
                        + 2.0 * a0 * a0 * a0 * (1.0 - 2.0 * m);
                    let q = Series([-(k * k), p1, p2, 0.0, 1.0, 0.0, 0.0]);
                    let (al1, al2) = (0.5 * (u + k / u), 0.5 * (u - k / u));
                    if al1 < a0 || al2 < 0.0 {
                        continue;
                    }
                    let (x1, v_p, _) = pb.part1::<f64, f64>(s1, al1, None);
                    let (x2, _) = pb.part2::<f64, f64>(-s1, v_p, al2, None);
                    let end = v_p - s1 * c * al2 * al2;
                    let want = x1 + x2 - pb.d;
                    let got = s1 * c * c / (4.0 * u) * q.eval(u);
                    let scale = fabs(x1) + fabs(x2) + fabs(pb.d) + 1.0;
                    assert!(fabs(end - pb.v2) <= 1e-12 * (1.0 + fabs(pb.v2)), "{end}");
                    assert!(fabs(got - want) <= 1e-11 * scale, "{shape:?}: {got} {want}");
                    quartics += 1;
                }
                let b1 = fabs(pb.a1);
                let sg = if pb.a1 > 0.0 { 1.0 } else { -1.0 };
                let kk = sg * (pb.v2 - pb.v1) / pb.c - 0.5 * b1 * b1;
                if kk > 0.0 {
                    let (al, b3) = (0.5 * (u + kk / u), 0.5 * (u - kk / u));
                    let (x, end, _) = pb.dip(b3, al, None);
                    let got = dip_quintic(&pb, kk).eval(u) / (u * u * u);
                    let scale = fabs(x) + fabs(pb.d) + 1.0;
                    assert!(fabs(end - pb.v2) <= 1e-12 * (1.0 + fabs(pb.v2)), "{end}");
                    assert!(fabs(got - (x - pb.d)) <= 1e-11 * scale, "{got} {x}");
                    dips += 1;
                }
            }
        }
        assert!(quartics > 500 && dips > 200, "{quartics} {dips}");
    }

    /// [`Quart`] builds the same coefficients as [`Poly`] (the regime
    /// polynomials of [`regime_roots`] and the sustained dip's, built both
    /// ways from the same formulas): the same roots, so the same plans
    /// (design §8).
    #[test]
    fn quart_builds_polys_coefficients() {
        let mut state = 0x3c6e_f372_fe94_f82b_u64;
        let mut unit = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut built = [0usize; 4];
        for shape in Shape::ALL {
            let data = shape.data();
            for _ in 0..300 {
                let v_max = 0.1 + 10.0 * unit();
                let r = Request {
                    v1: v_max * (2.0 * unit() - 1.0),
                    a1: 2.0 * unit() - 1.0,
                    v2: v_max * (2.0 * unit() - 1.0),
                    d: 40.0 * (2.0 * unit() - 1.0),
                    d_round: 0.0,
                    v_max,
                    variant_first: shape == Shape::Sine && unit() < 0.5,
                    variant_last: shape == Shape::Sine && unit() < 0.5,
                };
                let pb = Problem::new(&data, &r);
                let c = pb.c;
                let mut regimes = [Regime::default(); 16];
                let n = enumerate_regimes(&pb, r.v2, c, false, &mut regimes);
                for g in regimes.iter().take(n) {
                    let (s1, s2) = (g.s1, g.s2);
                    let (x, d) = (Poly::X, Poly::from(pb.d));
                    let (q, p) = match (g.sat1, g.sat2) {
                        (false, false) => {
                            let (x1, v_p, _) = pb.part1::<Poly, Poly>(s1, x, None);
                            let w = (Poly::from(pb.v2) - v_p) * (s2 / c);
                            let r = v_p * (2.0 * c) + w * (s2 * c * c * (1.0 + pb.m - pb.m_last));
                            let e = d - x1;
                            let (xq, vq, _) = pb.part1::<Quart, Quart>(s1, Quart::X, None);
                            let wq = (Quart::from(pb.v2) - vq) * (s2 / c);
                            let rq = vq * (2.0 * c) + wq * (s2 * c * c * (1.0 + pb.m - pb.m_last));
                            let eq = (Quart::from(pb.d) - xq).poly();
                            let (wq, rq) = (wq.poly(), rq.poly());
                            (eq * eq - wq * rq * rq, e * e - w * r * r)
                        }
                        (false, true) => {
                            let (x1, v_p, _) = pb.part1::<Poly, Poly>(s1, x, None);
                            let h2 = (Poly::from(pb.v2) - v_p) * s2 - c;
                            let (x2, _) = pb.part2(s2, v_p, 1.0, Some(h2));
                            let (xq, vq, _) = pb.part1::<Quart, Quart>(s1, Quart::X, None);
                            let hq = (Quart::from(pb.v2) - vq) * s2 - c;
                            let (x2q, _) = pb.part2(s2, vq, 1.0, Some(hq));
                            ((Quart::from(pb.d) - xq - x2q).poly(), d - x1 - x2)
                        }
                        (true, false) => {
                            let v_p = Poly::from(pb.v2) - x * x * (s2 * c);
                            let h1 = (v_p - Poly::from(g.v_sat1)) * s1;
                            let (x1, _, _) = pb.part1(s1, 1.0, Some(h1));
                            let (x2, _) = pb.part2(s2, v_p, x, None);
                            let xq = Quart::X;
                            let vq = Quart::from(pb.v2) - xq * xq * (s2 * c);
                            let hq = (vq - Quart::from(g.v_sat1)) * s1;
                            let (x1q, _, _) = pb.part1(s1, 1.0, Some(hq));
                            let (x2q, _) = pb.part2(s2, vq, xq, None);
                            ((Quart::from(pb.d) - x1q - x2q).poly(), d - x1 - x2)
                        }
                        (true, true) => continue,
                    };
                    assert_eq!(q, p, "{shape:?} {g:?}");
                    built[usize::from(g.sat1) + 2 * usize::from(g.sat2)] += 1;
                }
                // The sustained dip.
                let b1 = fabs(pb.a1);
                let sg = if pb.a1 > 0.0 { 1.0 } else { -1.0 };
                let h0 = sg * (pb.v2 - pb.v1) - c * (0.5 * b1 * b1 + 1.0);
                let x = Poly::X;
                let h = x * x * c + Poly::from(h0);
                let (xs, _, _) = pb.dip(x, Poly::from(1.0), Some(h));
                let xq = Quart::X;
                let hq = xq * xq * c + Quart::from(h0);
                let (xsq, _, _) = pb.dip(xq, Quart::from(1.0), Some(hq));
                assert_eq!(xsq.poly(), xs, "{shape:?} dip");
                assert_eq!(hq.poly(), h, "{shape:?} dip hold");
                built[3] += 1;
            }
        }
        assert!(built.iter().all(|&k| k > 100), "{built:?}");
    }

    /// The closed-form quadratic: two roots, one of them inside, a double
    /// root, a line, and a root exactly at an end.
    #[test]
    fn quadratic_roots_closed_form() {
        let mut out = [0.0; 6];
        // (x − 1)(x − 2) = x² − 3x + 2.
        let p = Series([2.0, -3.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
        assert_eq!(quadratic_roots(&p, 0.0, 10.0, &mut out).0, 2);
        assert_eq!((out[0], out[1]), (1.0, 2.0));
        assert_eq!(quadratic_roots(&p, 1.5, 10.0, &mut out).0, 1);
        assert_eq!(out[0], 2.0);
        assert_eq!(quadratic_roots(&p, 2.5, 10.0, &mut out).0, 0);
        // (x − 0.1)², whose discriminant rounds either way: one root or two
        // at 0.1 (as the isolation finds a touching critical point or a
        // sign change on both sides of it).
        let p = Series([0.01, -0.2, 1.0, 0.0, 0.0, 0.0, 0.0]);
        let (n, _) = quadratic_roots(&p, 0.0, 1.0, &mut out);
        assert!((1..=2).contains(&n), "{n}");
        assert!(out[..n].iter().all(|r| (r - 0.1).abs() < 1e-7), "{out:?}");
        // (x − 0.1)² + 1e-3 has none.
        let p = Series([0.011, -0.2, 1.0, 0.0, 0.0, 0.0, 0.0]);
        assert_eq!(quadratic_roots(&p, 0.0, 1.0, &mut out).0, 0);
        // 3 − 2x.
        let p = Series([3.0, -2.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        assert_eq!(roots_in(&p, 0.0, 2.0, &mut out).0, 1);
        assert_eq!(out[0], 1.5);
        // x² − 1 on [1, 2]: the root at the interval's end.
        let p = Series([-1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
        assert_eq!(quadratic_roots(&p, 1.0, 2.0, &mut out).0, 1);
        assert_eq!(out[0], 1.0);
    }

    /// (x − 1)(x − 2)…(x − 6) expanded: its terms cancel near each root
    /// (Σ|c_i|·|x|^i ~ 1e5 at x = 5, the derivative 24), so Newton's step
    /// there is round-off of hundreds of ulps of the root. The search stops
    /// where the value is round-off, in a few steps; without that stop it
    /// wanders on the noise until the bracket is 2 ulps wide (design §8).
    #[test]
    fn ill_conditioned_root_stops_at_round_off() {
        let mut p = Poly::from(1.0);
        for r in 1..=6 {
            p = p * (Poly::X - f64::from(r));
        }
        let dp = p.derivative();
        let (a, b) = (4.5, 5.5);
        let fab = (p.eval(a), p.eval(b));
        let (x, it) = monotone_root(&p, &dp, 6, (a, b), fab, ROOT_RESIDUAL_ULPS_FINAL);
        let (x_old, it_old) = monotone_root(&p, &dp, 6, (a, b), fab, 0.0);
        assert!(fabs(x - 5.0) <= 1e-12 && fabs(x_old - 5.0) <= 1e-12);
        // Measured: 6 steps, and 11 without the stop.
        assert!(it <= 8 && it < it_old, "{it} {it_old}");
        // And all six roots in [0.5, 6.5], each to 1e-10.
        let mut out = [0.0; 6];
        let (n, total) = roots_in(&p, 0.5, 6.5, &mut out);
        assert_eq!(n, 6, "{out:?} in {total} steps");
        for (k, r) in out.iter().enumerate() {
            assert!(fabs(r - (k + 1) as f64) <= 1e-10, "{out:?}");
        }
    }

    /// (x − 1)²(x + 1) has a double root at 1: found as a critical point.
    #[test]
    fn quartic_closed_form_matches_the_isolation() {
        // Quartics with 0, 2 or 4 real roots (a complex pair b ± ci) at
        // random scales, on random intervals: where the closed form is
        // trusted it finds the isolation's roots (same count, each to 1e-9
        // of the roots' scale); it must be trusted on most of them.
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let (mut trusted, mut with_roots) = (0, 0);
        for _ in 0..20_000 {
            let scale = 10f64.powf(3.0 * next());
            let factor = |real: bool, x: f64, y: f64| -> [f64; 3] {
                if real {
                    let (r1, r2) = (scale * x, scale * y);
                    [r1 * r2, -(r1 + r2), 1.0]
                } else {
                    let (b, c) = (scale * x, scale * (0.01 + y.abs()));
                    [b * b + c * c, -2.0 * b, 1.0]
                }
            };
            let (real_u, real_w) = (next() > -0.3, next() > 0.0);
            let u = factor(real_u, next(), next());
            let w = factor(real_w, next(), next());
            let lead = 10f64.powf(2.0 * next());
            let mut c = [0.0; N];
            for (i, &a) in u.iter().enumerate() {
                for (j, &b) in w.iter().enumerate() {
                    c[i + j] += lead * a * b;
                }
            }
            let p = Series(c);
            let (x, y) = (scale * next(), scale * next());
            let (lo, hi) = (x.min(y), x.max(y));
            let mut reference = [0.0; 6];
            let (n_ref, _) = isolate(&p, 4, 4, lo, hi, &mut reference);
            let mut closed = [0.0; 6];
            if let Ok((n, _)) = quartic_roots(&p, lo, hi, &mut closed) {
                trusted += 1;
                assert_eq!(
                    n, n_ref,
                    "{p:?} on [{lo}, {hi}]: {closed:?} against {reference:?}"
                );
                for (a, b) in closed.iter().zip(&reference).take(n) {
                    assert!((a - b).abs() <= 1e-9 * scale, "{p:?}: {a} against {b}");
                }
                with_roots += usize::from(n > 0);
            }
        }
        assert!(
            trusted > 19_900 && with_roots > 8_000,
            "{trusted} trusted, {with_roots} with roots"
        );
    }

    #[test]
    fn quartic_double_root_is_not_trusted() {
        // (x − 1)²(x + 2)(x − 3): the closed form declines (a nearly double
        // root) and roots_in's isolation finds 1 as the touching root.
        let p = Series([-6.0, 11.0, -3.0, -3.0, 1.0, 0.0, 0.0]);
        let mut out = [0.0; 6];
        assert!(quartic_roots(&p, 0.0, 2.0, &mut out).is_err());
        let (n, _) = roots_in(&p, 0.0, 2.0, &mut out);
        assert_eq!(n, 1);
        assert!((out[0] - 1.0).abs() < 1e-7);
    }

    #[test]
    fn double_root() {
        // (x² − 2x + 1)(x + 1) = x³ − x² − x + 1.
        let p = Series([1.0, -1.0, -1.0, 1.0, 0.0, 0.0, 0.0]);
        let mut out = [0.0; 6];
        let (n, _) = roots_in(&p, 0.0, 3.0, &mut out);
        assert_eq!(n, 1);
        assert!((out[0] - 1.0).abs() < 1e-7);
    }
}
