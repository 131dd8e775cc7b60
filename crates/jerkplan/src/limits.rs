//! Kinematic limits, validated once in their constructor (past that point the
//! type says the values are sane).

use crate::error::{Error, Field};

/// Velocity, acceleration and jerk limits of one degree of freedom (or of a
/// path's norm). All strictly positive and finite, and within the range the
/// planner can plan with ([`Limits::new`]).
///
/// ```
/// use jerkplan::{Error, Field, Limits};
/// let lim = Limits::new(2.0, 10.0, 100.0).unwrap();
/// assert_eq!(lim.max_velocity(), 2.0);
/// assert!(Limits::new(2.0, -1.0, 100.0).is_err());
/// // A full ramp to amax = 2 under jmax = 1e150 lasts 2e-150 s: its
/// // quintic's coefficients (~ jmax³/amax²) overflow a double.
/// match Limits::new(1.0, 2.0, 1e150) {
///     Err(Error::LimitOutOfRange { field: Field::MaxJerk, min, max, .. }) => {
///         assert!(min <= 1.0 && max < 1e150)
///     }
///     other => panic!("{other:?}"),
/// }
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    v_max: f64,
    a_max: f64,
    j_max: f64,
}

impl Limits {
    /// Checks that every limit is finite and strictly positive, and that the
    /// quantities the planner derives from the limits alone lie within
    /// [`DERIVED_MIN`, `DERIVED_MAX`]: `vmax`, `amax` and `jmax` themselves,
    /// the time `vmax/amax` and the distance `vmax²/amax` of reaching the
    /// velocity limit, the full ramp's time `amax/jmax` (eq. 2 without the
    /// shape factor) and velocity change `amax²/jmax` (eq. 7), and the top
    /// coefficient scale of its quintic, `amax/T_max³ ~ jmax³/amax²`. The
    /// check is made in that order, each limit against the range the ones
    /// before it leave: the error names the first limit outside its range
    /// ([`Error::LimitOutOfRange`], with the range). Within it, every
    /// rest-to-rest request over a distance within 1e±6 of `vmax²/amax`
    /// plans in every shape (`tests/limits_range.rs`).
    pub fn new(max_velocity: f64, max_acceleration: f64, max_jerk: f64) -> Result<Self, Error> {
        let lim = Self::positive(max_velocity, max_acceleration, max_jerk)?;
        let check = |field: Field, value: f64, (min, max): (f64, f64)| {
            if (min..=max).contains(&value) {
                Ok(())
            } else {
                Err(Error::LimitOutOfRange {
                    field,
                    value,
                    min,
                    max,
                })
            }
        };
        check(Field::MaxVelocity, max_velocity, (DERIVED_MIN, DERIVED_MAX))?;
        check(
            Field::MaxAcceleration,
            max_acceleration,
            acceleration_range(max_velocity),
        )?;
        check(Field::MaxJerk, max_jerk, jerk_range(max_acceleration))?;
        Ok(lim)
    }

    /// Finite and strictly positive only: for limits derived inside the
    /// planner (a per-axis path's limits along one line), whose range the
    /// planning itself checks (`Error::OutOfRange`).
    pub(crate) fn positive(
        max_velocity: f64,
        max_acceleration: f64,
        max_jerk: f64,
    ) -> Result<Self, Error> {
        check_positive(max_velocity, Field::MaxVelocity)?;
        check_positive(max_acceleration, Field::MaxAcceleration)?;
        check_positive(max_jerk, Field::MaxJerk)?;
        Ok(Limits {
            v_max: max_velocity,
            a_max: max_acceleration,
            j_max: max_jerk,
        })
    }

    /// [`Limits::new`] for angular limits (radians): the same checks, with
    /// errors about `angular_limits.vmax` (and `amax`, `jmax`), so that a
    /// binding that takes both kinds of limits as plain numbers names the
    /// one that is wrong.
    ///
    /// ```
    /// use jerkplan::Limits;
    /// let e = Limits::angular(1.0, 0.0, 1.0).unwrap_err();
    /// assert_eq!(e.to_string(), "angular_limits.amax must be positive, got 0.0");
    /// ```
    pub fn angular(max_velocity: f64, max_acceleration: f64, max_jerk: f64) -> Result<Self, Error> {
        check_positive(max_velocity, Field::MaxAngularVelocity)?;
        check_positive(max_acceleration, Field::MaxAngularAcceleration)?;
        check_positive(max_jerk, Field::MaxAngularJerk)?;
        Limits::new(max_velocity, max_acceleration, max_jerk)
    }

    /// The velocity limit.
    pub const fn max_velocity(&self) -> f64 {
        self.v_max
    }

    /// The acceleration limit.
    pub const fn max_acceleration(&self) -> f64 {
        self.a_max
    }

    /// The jerk limit.
    pub const fn max_jerk(&self) -> f64 {
        self.j_max
    }
}

// The range of the limits and their derived quantities, named (with why
// their values) in `tolerance` and re-exported here beside `Limits::new`.
pub use crate::tolerance::{DERIVED_MAX, DERIVED_MIN};

/// The acceleration limits that keep `amax`, `vmax/amax` and `vmax²/amax`
/// within `[DERIVED_MIN, DERIVED_MAX]` (for `vmax` within it, never empty).
pub fn acceleration_range(max_velocity: f64) -> (f64, f64) {
    let v = max_velocity;
    let lo = DERIVED_MIN.max(v / DERIVED_MAX).max(v * v / DERIVED_MAX);
    let hi = DERIVED_MAX.min(v / DERIVED_MIN).min(v * v / DERIVED_MIN);
    (lo, hi)
}

/// The jerk limits that keep `jmax`, `amax/jmax`, `amax²/jmax` and
/// `jmax³/amax²` within `[DERIVED_MIN, DERIVED_MAX]`, for `amax` within
/// it (never empty: `jmax = amax` is always inside).
pub fn jerk_range(max_acceleration: f64) -> (f64, f64) {
    let a = max_acceleration;
    let a2 = a * a;
    let lo = DERIVED_MIN
        .max(a / DERIVED_MAX)
        .max(a2 / DERIVED_MAX)
        .max(libm::cbrt(DERIVED_MIN * a2));
    let hi = DERIVED_MAX
        .min(a / DERIVED_MIN)
        .min(a2 / DERIVED_MIN)
        .min(libm::cbrt(DERIVED_MAX * a2));
    (lo, hi)
}

/// Finite and strictly positive, or the matching error.
pub(crate) fn check_positive(value: f64, field: Field) -> Result<(), Error> {
    if !value.is_finite() {
        Err(Error::NotFinite { field, value })
    } else if value <= 0.0 {
        Err(Error::NotPositive { field, value })
    } else {
        Ok(())
    }
}
