//! Limits and shapes, as C passes them: plain structs and integers, checked
//! here and turned into the core's validated types.

use jerkplan::{Limits, Shape};

use crate::boundary::Failure;

/// Velocity, acceleration and jerk limits (strictly positive, finite),
/// passed by value. Checked by the core (`JP_NOT_FINITE`, `JP_NOT_POSITIVE`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct jp_limits {
    /// Velocity limit.
    pub max_velocity: f64,
    /// Acceleration limit.
    pub max_acceleration: f64,
    /// Jerk limit.
    pub max_jerk: f64,
}

impl jp_limits {
    pub(crate) fn to_core(self) -> Result<Limits, Failure> {
        Ok(Limits::new(
            self.max_velocity,
            self.max_acceleration,
            self.max_jerk,
        )?)
    }

    /// As angular limits: errors name `angular_limits.vmax` and so on.
    pub(crate) fn to_core_angular(self) -> Result<Limits, Failure> {
        Ok(Limits::angular(
            self.max_velocity,
            self.max_acceleration,
            self.max_jerk,
        )?)
    }
}

/// The acceleration template of the velocity ramps (design §3). Functions
/// take it as an `int32_t`, so that an out-of-range number is an error
/// (`JP_INVALID_ARGUMENT`), not undefined behaviour.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum jp_shape {
    /// The thesis's sine template (the default).
    JP_SHAPE_SINE = 0,
    /// `A·(3s² − 2s³)`: exact as a quintic, jerk-continuous.
    JP_SHAPE_SMOOTH = 1,
    /// Cubic ramps: the seven-phase S-curve, time-optimal.
    JP_SHAPE_CONSTANT_JERK = 2,
}

/// The core shape of a C `jp_shape` number.
pub(crate) fn shape(code: i32) -> Result<Shape, Failure> {
    match code {
        0 => Ok(Shape::Sine),
        1 => Ok(Shape::Smooth),
        2 => Ok(Shape::ConstantJerk),
        _ => Err(Failure::InvalidValue(
            "shape must be a jp_shape (0, 1 or 2)",
            i64::from(code),
        )),
    }
}
