//! Kinematic limits, validated once in their constructor (past that point the
//! type says the values are sane).

use crate::error::{Error, Field};

/// Velocity, acceleration and jerk limits of one degree of freedom (or of a
/// path's norm). All strictly positive and finite.
///
/// ```
/// use jerkplan::Limits;
/// let lim = Limits::new(2.0, 10.0, 100.0).unwrap();
/// assert_eq!(lim.max_velocity(), 2.0);
/// assert!(Limits::new(2.0, -1.0, 100.0).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    v_max: f64,
    a_max: f64,
    j_max: f64,
}

impl Limits {
    /// Checks that every limit is finite and strictly positive.
    pub fn new(max_velocity: f64, max_acceleration: f64, max_jerk: f64) -> Result<Self, Error> {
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
