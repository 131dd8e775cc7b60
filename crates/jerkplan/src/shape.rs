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
                // `sine_overshoot_constants`), rounded up: design §3's 0.049 %
                // and 8.1e-6·A·T.
                overshoot_a: 4.892_301_0e-4,
                overshoot_v: 8.119_800_6e-6,
                dip_p: 1.711_505_6e-7,
            },
            // k = 3/20 makes c3 = 0, c4 = 1/4, c5 = −1/10: a'' = 3s² − 2s³.
            Shape::Smooth => ShapeData {
                c: 1.5,
                k_up: 0.15,
                quintic: [0.0, 0.25, -0.1],
                overshoot_a: 0.0,
                overshoot_v: 0.0,
                dip_p: 0.0,
            },
            // k = 1/6 makes the quintic the cubic s³/6.
            Shape::ConstantJerk => ShapeData {
                c: 1.0,
                k_up: 1.0 / 6.0,
                quintic: [1.0 / 6.0, 0.0, 0.0],
                overshoot_a: 0.0,
                overshoot_v: 0.0,
                dip_p: 0.0,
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
