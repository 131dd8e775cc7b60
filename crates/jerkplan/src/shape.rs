//! Acceleration ramp shapes (design §3). A shape is data — its ramp-time
//! factor, its distance coefficient and its normalised quintic — read by the
//! one planner in [`crate::segment`]; there is no planner per shape.
//!
//! A ramp takes acceleration from 0 to `A` in time `T = c·A/j_max`. With
//! `s = t/T`, the ramp's quintic (eq. 1 with the control points of eq. 13) is
//! `x(s) = v·T·s + A·T²·(c3·s³ + c4·s⁴ + c5·s⁵)`, where the three numbers
//! follow from the ramp's end conditions `x(1) = v·T + k·A·T²`,
//! `x'(1) = v + A·T/2`, `x''(1) = A`:
//! `c3 = 10k − 3/2`, `c4 = 5/2 − 15k`, `c5 = 6k − 1`.

use core::f64::consts::PI;

/// The acceleration template of a velocity ramp.
///
/// ```
/// use jerkplan::Shape;
/// // The ramp-up time for acceleration A is c·A/jmax.
/// assert_eq!(Shape::ConstantJerk.ramp_time_factor(), 1.0);
/// assert_eq!(Shape::default(), Shape::Sine);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Shape {
    /// The thesis's sine template `A/2·(1 − cos πs)` (eq. 2), joined by
    /// quintics that only approximate it (see [`Shape::acceleration_overshoot`]).
    #[default]
    Sine,
    /// `A·(3s² − 2s³)`: exact as a quintic, jerk-continuous everywhere.
    Smooth,
    /// `A·s`: cubic ramps, the classic seven-phase S-curve, time-optimal.
    ConstantJerk,
}

/// `1/4 − 1/π²`: the sine template's ramp-up distance coefficient (design §3).
const SINE_K: f64 = 0.25 - 1.0 / (PI * PI);

/// The numbers that define a shape for the planner.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ShapeData {
    /// `c` in `T = c·A/j_max` (eq. 2 for sine: `c = π/2`).
    pub c: f64,
    /// `k` in the ramp-up distance `v·T + k·A·T²`; the ramp down uses `1/2 − k`.
    pub k_up: f64,
    /// `c3, c4, c5` of the normalised ramp-up quintic (module docs).
    pub quintic: [f64; 3],
    /// Relative excess of the quintic's acceleration over `A` (0 if exact).
    pub overshoot_a: f64,
    /// Excess of the quintic's velocity beyond its end speed, in units of `A·T`.
    pub overshoot_v: f64,
    /// Retrograde position dip of a ramp from rest, in units of `A·T²`.
    pub dip_p: f64,
    /// Peak jerk of the ramp quintic, in units of `j_max`.
    pub jerk_peak: f64,
    /// Jerk of the ramp quintic at both its ends, in units of `j_max`.
    pub jerk_ends: f64,
}

impl Shape {
    /// All shapes, for iteration in tests and tools.
    pub const ALL: [Shape; 3] = [Shape::Sine, Shape::Smooth, Shape::ConstantJerk];

    pub(crate) const fn data(self) -> ShapeData {
        match self {
            Shape::Sine => ShapeData {
                c: PI / 2.0,
                k_up: SINE_K,
                quintic: [10.0 * SINE_K - 1.5, 2.5 - 15.0 * SINE_K, 6.0 * SINE_K - 1.0],
                // Measured on the quintic above by its analytic extrema (test
                // `sine_overshoot_constants` recomputes them), rounded up in
                // magnitude at the eighth digit: design §3's 0.049 %, 8.1e-6·A·T,
                // 1.7e-7·A·T², and a jerk peaking at 0.980·jmax that is
                // −0.0505·jmax at both ends of the ramp.
                overshoot_a: 4.892_301_0e-4,
                overshoot_v: 8.119_800_6e-6,
                dip_p: 1.711_505_6e-7,
                jerk_peak: 0.980_162_41,
                jerk_ends: -0.050_465_498,
            },
            // k = 3/20 makes c3 = 0, c4 = 1/4, c5 = −1/10: a'' = 3s² − 2s³.
            Shape::Smooth => ShapeData {
                c: 1.5,
                k_up: 0.15,
                quintic: [0.0, 0.25, -0.1],
                overshoot_a: 0.0,
                overshoot_v: 0.0,
                dip_p: 0.0,
                // Jerk 6s(1 − s)·A/T, 1.5·A/T = jmax at s = 1/2, 0 at the ends.
                jerk_peak: 1.0,
                jerk_ends: 0.0,
            },
            // k = 1/6 makes the quintic the cubic s³/6.
            Shape::ConstantJerk => ShapeData {
                c: 1.0,
                k_up: 1.0 / 6.0,
                quintic: [1.0 / 6.0, 0.0, 0.0],
                overshoot_a: 0.0,
                overshoot_v: 0.0,
                dip_p: 0.0,
                // Constant jerk A/T = jmax throughout.
                jerk_peak: 1.0,
                jerk_ends: 1.0,
            },
        }
    }

    /// `c` in the ramp time `T = c·A/jmax`: π/2, 1.5, 1.
    pub const fn ramp_time_factor(self) -> f64 {
        self.data().c
    }

    /// How far the shape's quintic overshoots the ramp's peak acceleration,
    /// relative (sine: 4.8923e-4; smooth and constant-jerk: 0). The planner
    /// plans with `amax / (1 + this)`, so the samples never exceed `amax`.
    pub const fn acceleration_overshoot(self) -> f64 {
        self.data().overshoot_a
    }

    /// How far the shape's quintic overshoots a ramp's end speed (and dips
    /// below its start speed), in units of `A·T` (sine: 8.1198e-6; others 0).
    /// This is also the retrograde velocity dip of a sine start from rest.
    pub const fn velocity_overshoot(self) -> f64 {
        self.data().overshoot_v
    }

    /// The peak jerk of a ramp's quintic relative to `jmax` (sine:
    /// 0.98016241; smooth and constant-jerk: 1).
    ///
    /// ```
    /// use jerkplan::Shape;
    /// assert!(Shape::Sine.peak_jerk_ratio() < 1.0);
    /// assert_eq!(Shape::ConstantJerk.peak_jerk_ratio(), 1.0);
    /// ```
    pub const fn peak_jerk_ratio(self) -> f64 {
        self.data().jerk_peak
    }

    /// The jerk of a ramp's quintic at both its ends, relative to `jmax`
    /// (sine: −0.050465498, so the jerk jumps by up to 0.101·jmax where two
    /// ramps meet at a control point; smooth: 0; constant-jerk: 1).
    ///
    /// ```
    /// use jerkplan::Shape;
    /// assert!(Shape::Sine.end_jerk_ratio().abs() < 0.051);
    /// assert_eq!(Shape::Smooth.end_jerk_ratio(), 0.0);
    /// ```
    pub const fn end_jerk_ratio(self) -> f64 {
        self.data().jerk_ends
    }

    /// The acceleration the planner plans with: `amax / (1 + overshoot)`.
    ///
    /// ```
    /// use jerkplan::Shape;
    /// assert_eq!(Shape::Smooth.usable_max_acceleration(10.0), 10.0);
    /// assert!(Shape::Sine.usable_max_acceleration(10.0) < 10.0);
    /// ```
    pub fn usable_max_acceleration(self, max_acceleration: f64) -> f64 {
        max_acceleration / (1.0 + self.data().overshoot_a)
    }

    /// The highest speed a segment of this shape may start, end or cruise at:
    /// `vmax` less the velocity overshoot of the largest ramp that can occur
    /// (its `A·T` is at most `c·A²/jmax` and at most `vmax`).
    ///
    /// ```
    /// use jerkplan::{Limits, Shape};
    /// let lim = Limits::new(444.5, 2540.0, 79760.0).unwrap();
    /// assert_eq!(Shape::ConstantJerk.usable_max_velocity(&lim), 444.5);
    /// let v = Shape::Sine.usable_max_velocity(&lim);
    /// assert!(v < 444.5 && v > 444.49);
    /// ```
    pub fn usable_max_velocity(self, limits: &crate::Limits) -> f64 {
        let d = self.data();
        if d.overshoot_v == 0.0 {
            return limits.max_velocity();
        }
        let a = self.usable_max_acceleration(limits.max_acceleration());
        let at_max = d.c * a * (a / limits.max_jerk());
        limits.max_velocity() - d.overshoot_v * at_max.min(limits.max_velocity())
    }

    /// The largest retrograde motion of a ramp from (or to) rest, in
    /// distance units: the sine quintic starts with a small negative jerk,
    /// so a start from rest first moves backwards by `1.7116e-7·A·T²`
    /// (and a stop overshoots the target by as much before settling on it).
    /// `A` is at most the usable `amax` and at most `sqrt(vmax·jmax/c)`.
    /// Zero for `Smooth` and `ConstantJerk`.
    ///
    /// ```
    /// use jerkplan::{Limits, Shape};
    /// let lim = Limits::new(444.5, 2540.0, 79760.0).unwrap();
    /// // About a micrometre with the thesis limits (mm): 1.7e-7·A·T².
    /// let dip = Shape::Sine.retrograde_dip(&lim);
    /// assert!(dip > 1e-6 && dip < 1.2e-6);
    /// assert_eq!(Shape::Smooth.retrograde_dip(&lim), 0.0);
    /// ```
    pub fn retrograde_dip(self, limits: &crate::Limits) -> f64 {
        let d = self.data();
        let j = limits.max_jerk();
        let a = self
            .usable_max_acceleration(limits.max_acceleration())
            .min(libm::sqrt(limits.max_velocity() * j / d.c));
        d.dip_p * d.c * d.c * a * (a / j) * (a / j)
    }

    /// The name used by the bindings and file formats: `sine`, `smooth`,
    /// `constant-jerk`.
    pub const fn name(self) -> &'static str {
        match self {
            Shape::Sine => "sine",
            Shape::Smooth => "smooth",
            Shape::ConstantJerk => "constant-jerk",
        }
    }

    /// The inverse of [`Shape::name`] (also accepts `constant_jerk`).
    pub fn from_name(name: &str) -> Option<Shape> {
        match name {
            "sine" => Some(Shape::Sine),
            "smooth" => Some(Shape::Smooth),
            "constant-jerk" | "constant_jerk" => Some(Shape::ConstantJerk),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// How far a constant in [`Shape::data`] may lie above what it records:
    /// they are rounded up in magnitude at the eighth significant digit.
    const ROUNDED_UP_RELATIVE: f64 = 1e-7;
    /// Round-off of evaluating the normalised quintic (coefficients below 1,
    /// `s` in `[0, 1]`): a few ulps of 1.
    const EVALUATION: f64 = 8.0 * f64::EPSILON;

    /// Roots in `[0, 1]` of `a·s² + b·s + c` (stable form; `a = 0` linear).
    fn roots_in_unit(a: f64, b: f64, c: f64) -> [Option<f64>; 2] {
        let unit = |s: f64| (0.0..=1.0).contains(&s).then_some(s);
        if a == 0.0 {
            return [(b != 0.0).then(|| -c / b).and_then(unit), None];
        }
        let disc = b * b - 4.0 * a * c;
        if disc < 0.0 {
            return [None, None];
        }
        let q = -0.5 * (b + libm::copysign(libm::sqrt(disc), b));
        let r1 = if q != 0.0 { c / q } else { 0.0 };
        [unit(q / a), unit(r1)]
    }

    /// Extremes `(min, max)` over `s ∈ [0, 1]` of a polynomial `f` whose
    /// derivative is the quadratic `d2·s² + d1·s + d0`: at the ends or at the
    /// derivative's roots.
    fn extremes(f: impl Fn(f64) -> f64, d2: f64, d1: f64, d0: f64) -> (f64, f64) {
        let mut at = [Some(0.0), Some(1.0), None, None];
        let [r0, r1] = roots_in_unit(d2, d1, d0);
        at[2] = r0;
        at[3] = r1;
        at.iter()
            .flatten()
            .map(|&s| f(s))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                (lo.min(x), hi.max(x))
            })
    }

    /// `recorded` is `computed` rounded up in magnitude at the eighth digit.
    fn assert_recorded(what: &str, shape: Shape, recorded: f64, computed: f64) {
        let excess = if computed < 0.0 {
            computed - recorded
        } else {
            recorded - computed
        };
        assert!(
            excess >= -EVALUATION && excess <= ROUNDED_UP_RELATIVE * computed.abs() + EVALUATION,
            "{shape:?} {what}: shape.rs has {recorded:e}, the quintic gives {computed:e}"
        );
    }

    /// The overshoot and jerk constants in [`Shape::data`] are those of the
    /// ramp quintic itself, recomputed here by its analytic extrema (the
    /// roots of its derivatives, quadratics on the quintic's unit ramp
    /// `x(s) = c3·s³ + c4·s⁴ + c5·s⁵`, `v = 0`, `A = T = 1`) and checked by
    /// dense sampling: changing a constant or the quintic fails this.
    #[test]
    fn sine_overshoot_constants() {
        for shape in Shape::ALL {
            let d = shape.data();
            let [c3, c4, c5] = d.quintic;
            let x = |s: f64| s * s * s * (c3 + s * (c4 + s * c5));
            let v = |s: f64| s * s * (3.0 * c3 + s * (4.0 * c4 + s * 5.0 * c5));
            let a = |s: f64| s * (6.0 * c3 + s * (12.0 * c4 + s * 20.0 * c5));
            let j = |s: f64| 6.0 * c3 + s * (24.0 * c4 + s * 60.0 * c5);
            // The quintic is the ramp: x(1) = k, x'(1) = 1/2, x''(1) = 1
            // (module docs), with sine's k = 1/4 − 1/π² (design §3).
            for (what, got, want) in [
                ("x(1)", x(1.0), d.k_up),
                ("v(1)", v(1.0), 0.5),
                ("a(1)", a(1.0), 1.0),
            ] {
                assert!(
                    (got - want).abs() <= EVALUATION,
                    "{shape:?} {what} = {got}, want {want}"
                );
            }
            if shape == Shape::Sine {
                assert!((d.k_up - (0.25 - 1.0 / (PI * PI))).abs() <= EVALUATION);
            }
            // x' = v, x'' = a, x''' = j, x'''' = 24·c4 + 120·c5·s.
            let (_, a_max) = extremes(a, 60.0 * c5, 24.0 * c4, 6.0 * c3);
            let (v_min, _) = extremes(v, 20.0 * c5, 12.0 * c4, 6.0 * c3);
            let (x_min, _) = extremes(x, 5.0 * c5, 4.0 * c4, 3.0 * c3);
            let (j_lo, j_hi) = extremes(j, 0.0, 120.0 * c5, 24.0 * c4);
            // Jerk in units of jmax: x'''·(A/T)/jmax with jmax = c·A/T.
            let (j_lo, j_hi) = (j_lo / d.c, j_hi / d.c);
            let (j0, j1) = (j(0.0) / d.c, j(1.0) / d.c);
            assert!(
                (j0 - j1).abs() <= EVALUATION,
                "{shape:?}: ramp ends' jerk {j0} ≠ {j1}"
            );
            assert_recorded(
                "acceleration overshoot",
                shape,
                d.overshoot_a,
                (a_max - 1.0).max(0.0),
            );
            assert_recorded(
                "velocity overshoot",
                shape,
                d.overshoot_v,
                (-v_min).max(0.0),
            );
            assert_recorded("position dip", shape, d.dip_p, (-x_min).max(0.0));
            assert_recorded("peak jerk", shape, d.jerk_peak, j_hi.max(-j_lo));
            assert_recorded("end jerk", shape, d.jerk_ends, j0);
            // The acceleration dips below zero near s = 0 by as much as it
            // overshoots A near s = 1 (design §3: "dips 0.049 %·A").
            let (a_min, _) = extremes(a, 60.0 * c5, 24.0 * c4, 6.0 * c3);
            assert!(((-a_min).max(0.0) - (a_max - 1.0).max(0.0)).abs() <= EVALUATION);

            // Dense sampling finds no more than the analytic extrema (and
            // comes within the grid's resolution of them).
            const SAMPLES: u32 = 200_000;
            let grid = |f: &dyn Fn(f64) -> f64| {
                (0..=SAMPLES)
                    .map(|i| f(f64::from(i) / f64::from(SAMPLES)))
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
                        (lo.min(y), hi.max(y))
                    })
            };
            // A step of h = 1/SAMPLES misses an extremum by at most
            // max|f''|·h²/8; every f'' here is below 100.
            let miss = 100.0 / (8.0 * f64::from(SAMPLES) * f64::from(SAMPLES)) + EVALUATION;
            for (what, (lo, hi), (glo, ghi)) in [
                ("a", (a_min, a_max), grid(&a)),
                ("v", (v_min, v(1.0)), grid(&v)),
                ("x", (x_min, x(1.0)), grid(&x)),
            ] {
                assert!(
                    glo >= lo - EVALUATION && glo <= lo + miss,
                    "{shape:?} min {what}"
                );
                assert!(
                    ghi <= hi + EVALUATION && ghi >= hi - miss,
                    "{shape:?} max {what}"
                );
            }
        }
    }
}
