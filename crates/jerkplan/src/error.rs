//! Typed errors: `Copy`, carrying numbers, never strings (no allocation), each
//! with a stable code for the C ABI.

use core::fmt;

/// Which input an [`Error`] is about: the caller's argument, by the name
/// all three APIs give it (Rust parameter, Python keyword, C parameter; see
/// [`Field::name`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Field {
    /// The start position `p1`.
    StartPosition,
    /// The end position `p2`.
    EndPosition,
    /// The start velocity `v1`.
    StartVelocity,
    /// The end velocity `v2`.
    EndVelocity,
    /// The start acceleration `a1`.
    StartAcceleration,
    /// The start jerk `j1`.
    StartJerk,
    /// The velocity limit.
    MaxVelocity,
    /// The acceleration limit.
    MaxAcceleration,
    /// The jerk limit.
    MaxJerk,
    /// A sampling period: of `samples`/`sample` and of a stream's ticks.
    Period,
    /// A way point's coordinates (paths).
    Waypoint,
    /// A way point's tightness (paths), or a stream's or a pushed point's.
    Tightness,
    /// A way point's requested speed (paths).
    Speed,
    /// A per-axis velocity limit.
    AxisMaxVelocity,
    /// A per-axis acceleration limit.
    AxisMaxAcceleration,
    /// A per-axis jerk limit.
    AxisMaxJerk,
    /// A way point's orientation quaternion.
    Orientation,
    /// The angular velocity limit.
    MaxAngularVelocity,
    /// The angular acceleration limit.
    MaxAngularAcceleration,
    /// The angular jerk limit.
    MaxAngularJerk,
    /// The dimension of a path's way points.
    Dimension,
    /// Caller-provided storage.
    Storage,
    /// The limits as a whole (per-axis limits of the wrong number of axes).
    Limits,
    /// The way point given to a stream's `push`.
    Point,
    /// The requested speed given to a stream's `push`.
    PointSpeed,
    /// The orientation given to a stream's `push`.
    PointOrientation,
    /// A stream's start position.
    Start,
    /// A stream's start orientation.
    StartOrientation,
    /// A stream's start angular velocity (a take-over of a rotating arm).
    StartAngularVelocity,
    /// A stream's start angular acceleration.
    StartAngularAcceleration,
    /// A stream's window size, in way points.
    Capacity,
    /// A prescribed duration (timed plans, design §9).
    Duration,
    /// A path's corner tolerance: the tube's radius (design §14).
    Tolerance,
}

impl Field {
    /// The argument's name as every API spells it: the Rust parameter, the
    /// Python keyword and the C parameter (the limits' own fields are named
    /// by their symbols `vmax`, `amax`, `jmax`, which are Python's keywords
    /// and the C struct's `max_velocity`, ... documented as such).
    ///
    /// ```
    /// use jerkplan::Field;
    /// assert_eq!(Field::Period.name(), "period");
    /// assert_eq!(Field::PointSpeed.name(), "speed");
    /// ```
    pub const fn name(self) -> &'static str {
        match self {
            Field::StartPosition => "p1",
            Field::EndPosition => "p2",
            Field::StartVelocity => "v1",
            Field::EndVelocity => "v2",
            Field::StartAcceleration => "a1",
            Field::StartJerk => "j1",
            Field::MaxVelocity => "vmax",
            Field::MaxAcceleration => "amax",
            Field::MaxJerk => "jmax",
            Field::Period => "period",
            Field::Waypoint => "points",
            Field::Tightness => "tightness",
            Field::Speed => "speeds",
            Field::AxisMaxVelocity => "vmax",
            Field::AxisMaxAcceleration => "amax",
            Field::AxisMaxJerk => "jmax",
            Field::Orientation => "orientations",
            Field::MaxAngularVelocity => "angular_limits.vmax",
            Field::MaxAngularAcceleration => "angular_limits.amax",
            Field::MaxAngularJerk => "angular_limits.jmax",
            Field::Dimension => "dim",
            Field::Storage => "storage",
            Field::Limits => "limits",
            Field::Point => "point",
            Field::PointSpeed => "speed",
            Field::PointOrientation => "orientation",
            Field::Start => "start",
            Field::StartOrientation => "start_orientation",
            Field::StartAngularVelocity => "start_angular_velocity",
            Field::StartAngularAcceleration => "start_angular_acceleration",
            Field::Capacity => "capacity",
            Field::Duration => "duration",
            Field::Tolerance => "tolerance",
        }
    }

    /// Whether the input is a quaternion (its domain: finite, not zero).
    const fn is_quaternion(self) -> bool {
        matches!(
            self,
            Field::Orientation | Field::PointOrientation | Field::StartOrientation
        )
    }

    /// Whether zero is in the input's domain (tightness 0 stops at the
    /// way point; a speed of 0 is a stop).
    const fn may_be_zero(self) -> bool {
        matches!(
            self,
            Field::Tightness | Field::Speed | Field::PointSpeed | Field::Duration
        )
    }
}

/// A number as Python's `repr` writes it (`nan`, `inf`, `-2.0`, `0.001`):
/// the messages quote the caller's values the same way in every binding.
struct Num(f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x.is_nan() {
            f.write_str("nan")
        } else if x.is_infinite() {
            f.write_str(if x > 0.0 { "inf" } else { "-inf" })
        } else {
            // Rust's Debug is the shortest round-trip form, with ".0" on
            // integers, as Python's repr.
            write!(f, "{x:?}")
        }
    }
}

/// Everything that can go wrong, with the numbers needed to act on it.
///
/// ```
/// use jerkplan::{plan_segment, Error, Limits, Shape};
/// let lim = Limits::new(1.0, 1.0, 1.0).unwrap();
/// // A target speed above the limit is refused, naming the argument.
/// match plan_segment(0.0, 1.0, 0.0, 1.5, 0.0, &lim, Shape::Sine) {
///     Err(Error::SpeedAboveLimit { field, limit, .. }) => {
///         assert_eq!((field.name(), limit), ("v2", 1.0))
///     }
///     other => panic!("{other:?}"),
/// }
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// An input is NaN or infinite.
    NotFinite {
        /// Which input.
        field: Field,
        /// Its value (for a quaternion, its first non-finite component).
        value: f64,
    },
    /// A limit (or a period) is zero or negative.
    NotPositive {
        /// Which input.
        field: Field,
        /// Its value.
        value: f64,
    },
    /// A boundary speed exceeds what the shape may use of the velocity limit
    /// (for `Sine`, slightly less than `vmax`: see [`crate::Shape::usable_max_velocity`]).
    SpeedAboveLimit {
        /// Which input.
        field: Field,
        /// Its value.
        value: f64,
        /// The largest accepted magnitude.
        limit: f64,
    },
    /// A boundary velocity points away from the target: the segment would
    /// have to reverse, which a single segment never does.
    VelocityAwayFromTarget {
        /// Which input.
        field: Field,
        /// Its value.
        value: f64,
    },
    /// Even the direct velocity ramp `v1 → v2` needs more distance than
    /// `|p2 − p1|` (design §4).
    Infeasible {
        /// The distance the direct ramp needs.
        needed_distance: f64,
        /// The distance requested, `|p2 − p1|`.
        distance: f64,
        /// The end speed reachable within `distance` nearest to the request:
        /// the largest reachable when speeding up, the lowest reached by
        /// slowing down continuously from `v1` when slowing down.
        reachable_end_speed: f64,
    },
    /// An element of a per-way-point or per-axis input is NaN or infinite.
    NotFiniteAt {
        /// Which input.
        field: Field,
        /// Index of the way point (or axis).
        index: usize,
        /// Its value (of a way point or quaternion: the first non-finite
        /// coordinate).
        value: f64,
    },
    /// An element that must be positive (a per-axis limit) or non-negative
    /// (a tightness, a speed) is not; or, of `points` (tube and through
    /// paths), way point `index` so far from `index − 1` that the span's
    /// length overflows `f64` (`value`: the largest coordinate difference).
    OutOfDomainAt {
        /// Which input.
        field: Field,
        /// Index of the way point (or axis).
        index: usize,
        /// Its value.
        value: f64,
    },
    /// Way point `index` equals way point `index − 1`.
    RepeatedWaypoint {
        /// Index of the second of the two.
        index: usize,
    },
    /// A path needs at least two way points.
    TooFewWaypoints {
        /// How many were given.
        count: usize,
    },
    /// An input slice has the wrong length.
    WrongLength {
        /// Which input.
        field: Field,
        /// The length it must have.
        expected: usize,
        /// The length it has.
        actual: usize,
    },
    /// The stream's window of way points is full: push again once the arm
    /// has passed one (back-pressure; nothing is dropped).
    WindowFull {
        /// The window's capacity in way points (the restart point included).
        capacity: usize,
    },
    /// The stream is stopping: way points are refused until it is at rest.
    Stopping,
    /// Storage for `capacity` way points of `dim` coordinates (per stream
    /// window, or a whole path) does not fit in memory: its length overflows
    /// `usize`, or the allocator refused it.
    StorageTooLarge {
        /// Way points asked for.
        capacity: usize,
        /// Their dimension.
        dim: usize,
    },
    /// The numbers are so far apart that a result would overflow or
    /// underflow `f64` (e.g. a jerk limit of 1e-300 with a distance of 1e300),
    /// or way points whose times f64 cannot tell apart lose more than the
    /// resolution of their coordinates (design §1, "Time resolution").
    OutOfRange,
    /// A limit is outside the range the planner can plan with, given the
    /// limits checked before it (see [`crate::Limits::new`]).
    LimitOutOfRange {
        /// Which limit.
        field: Field,
        /// Its value.
        value: f64,
        /// The smallest value accepted (with the limits before it).
        min: f64,
        /// The largest value accepted.
        max: f64,
    },
    /// A per-axis limit is outside the range the planner can plan with,
    /// given that axis's limits checked before it (see
    /// [`crate::path::AxisLimits::new`]: the rule of [`crate::Limits::new`],
    /// axis by axis).
    LimitOutOfRangeAt {
        /// Which limit.
        field: Field,
        /// The axis.
        index: usize,
        /// Its value.
        value: f64,
        /// The smallest value accepted (with the axis's limits before it).
        min: f64,
        /// The largest value accepted.
        max: f64,
    },
    /// Sampling at `period` gives more samples than the caller's cap (a
    /// binding's memory bound: see [`crate::sampling::checked_sample_count`]).
    TooManySamples {
        /// The period asked for.
        period: f64,
        /// The samples it gives ([`crate::sampling::sample_count`]).
        count: u64,
        /// The most the caller accepts.
        cap: u64,
    },
    /// The way point pushed to a stream equals the previous one.
    RepeatsPrevious,
    /// A prescribed duration is below the shortest the request can take
    /// (timed plans, design §9).
    DurationBelowMinimum {
        /// The duration asked for.
        value: f64,
        /// The shortest duration reachable.
        minimum: f64,
    },
    /// A stream's clock (a tick count times the period) has run past its
    /// horizon, at least 2^42 periods, beyond which f64 no longer resolves a
    /// tick to 1/1024 of the period (design §1, "The streams' clock"): no
    /// push is taken there (a stop still is).
    ClockHorizon {
        /// The horizon in seconds at this period
        /// ([`crate::resolution::clock_horizon`]).
        horizon: f64,
    },
}

impl Error {
    /// Stable numeric code (used by the C ABI; never reused).
    pub const fn code(&self) -> i32 {
        match self {
            Error::NotFinite { .. } => 1,
            Error::NotPositive { .. } => 2,
            Error::SpeedAboveLimit { .. } => 3,
            Error::VelocityAwayFromTarget { .. } => 4,
            Error::Infeasible { .. } => 5,
            Error::OutOfRange => 6,
            Error::NotFiniteAt { .. } => 7,
            Error::OutOfDomainAt { .. } => 8,
            Error::RepeatedWaypoint { .. } => 9,
            Error::TooFewWaypoints { .. } => 10,
            Error::WrongLength { .. } => 11,
            Error::WindowFull { .. } => 12,
            Error::Stopping => 13,
            Error::StorageTooLarge { .. } => 14,
            Error::LimitOutOfRange { .. } => 15,
            Error::LimitOutOfRangeAt { .. } => 16,
            Error::TooManySamples { .. } => 17,
            Error::RepeatsPrevious => 18,
            Error::DurationBelowMinimum { .. } => 19,
            Error::ClockHorizon { .. } => 20,
        }
    }

    /// Stable kebab-case name of the kind of error (the C constant is
    /// `JP_` and this in capitals, `-` as `_`: `JP_NOT_FINITE`).
    ///
    /// ```
    /// use jerkplan::Error;
    /// assert_eq!(Error::OutOfRange.name(), "out-of-range");
    /// ```
    pub const fn name(&self) -> &'static str {
        match self {
            Error::NotFinite { .. } => "not-finite",
            Error::NotPositive { .. } => "not-positive",
            Error::SpeedAboveLimit { .. } => "speed-above-limit",
            Error::VelocityAwayFromTarget { .. } => "velocity-away-from-target",
            Error::Infeasible { .. } => "infeasible",
            Error::OutOfRange => "out-of-range",
            Error::NotFiniteAt { .. } => "not-finite-at",
            Error::OutOfDomainAt { .. } => "out-of-domain-at",
            Error::RepeatedWaypoint { .. } => "repeated-waypoint",
            Error::TooFewWaypoints { .. } => "too-few-waypoints",
            Error::WrongLength { .. } => "wrong-length",
            Error::WindowFull { .. } => "window-full",
            Error::Stopping => "stopping",
            Error::StorageTooLarge { .. } => "storage-too-large",
            Error::LimitOutOfRange { .. } => "limit-out-of-range",
            Error::LimitOutOfRangeAt { .. } => "limit-out-of-range-at",
            Error::TooManySamples { .. } => "too-many-samples",
            Error::RepeatsPrevious => "repeats-previous",
            Error::DurationBelowMinimum { .. } => "duration-below-minimum",
            Error::ClockHorizon { .. } => "clock-horizon",
        }
    }

    /// The argument the error is about, if one (bindings expose it, e.g.
    /// as the Python exception's `field`).
    ///
    /// ```
    /// use jerkplan::{Error, Field};
    /// assert_eq!(Error::RepeatedWaypoint { index: 2 }.field(), Some(Field::Waypoint));
    /// ```
    pub const fn field(&self) -> Option<Field> {
        match *self {
            Error::NotFinite { field, .. }
            | Error::NotPositive { field, .. }
            | Error::SpeedAboveLimit { field, .. }
            | Error::VelocityAwayFromTarget { field, .. }
            | Error::NotFiniteAt { field, .. }
            | Error::OutOfDomainAt { field, .. }
            | Error::WrongLength { field, .. }
            | Error::LimitOutOfRange { field, .. }
            | Error::LimitOutOfRangeAt { field, .. } => Some(field),
            Error::Infeasible { .. } => Some(Field::EndVelocity),
            Error::RepeatedWaypoint { .. } | Error::TooFewWaypoints { .. } => Some(Field::Waypoint),
            Error::TooManySamples { .. } => Some(Field::Period),
            Error::RepeatsPrevious | Error::ClockHorizon { .. } => Some(Field::Point),
            Error::DurationBelowMinimum { .. } => Some(Field::Duration),
            // The storage asked for is sized by the window's (or path's)
            // way-point count: the caller's `capacity`.
            Error::StorageTooLarge { .. } => Some(Field::Capacity),
            Error::WindowFull { .. } | Error::Stopping | Error::OutOfRange => None,
        }
    }

    /// The element of [`Error::field`] it is about (a way point's or an
    /// axis's index), if one.
    pub const fn index(&self) -> Option<usize> {
        match *self {
            Error::NotFiniteAt { index, .. }
            | Error::OutOfDomainAt { index, .. }
            | Error::LimitOutOfRangeAt { index, .. }
            | Error::RepeatedWaypoint { index } => Some(index),
            _ => None,
        }
    }
}

/// The final human message: the argument by its name (and index), the
/// caller's value, and what its domain is. Bindings pass it through.
impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::NotFinite { field, value } if field.is_quaternion() => write!(
                f,
                "{} must be a quaternion (w, x, y, z) of finite numbers, got a component {}",
                field.name(),
                Num(value)
            ),
            Error::NotFinite { field, value } => {
                write!(f, "{} must be finite, got {}", field.name(), Num(value))
            }
            Error::NotPositive { field, .. } if field.is_quaternion() => {
                write!(f, "{} must not be the zero quaternion", field.name())
            }
            Error::NotPositive { field, value } if field.may_be_zero() && value.is_nan() => {
                write!(f, "{} must be a number >= 0, got nan", field.name())
            }
            Error::NotPositive { field, value } if field.may_be_zero() => write!(
                f,
                "{} must not be negative, got {}",
                field.name(),
                Num(value)
            ),
            Error::NotPositive { field, value } => {
                write!(f, "{} must be positive, got {}", field.name(), Num(value))
            }
            Error::SpeedAboveLimit {
                field,
                value,
                limit,
            } => write!(
                f,
                "{} = {} exceeds the usable velocity limit {} (its magnitude must be at most that)",
                field.name(),
                Num(value),
                Num(limit)
            ),
            Error::VelocityAwayFromTarget { field, value } => write!(
                f,
                "{} = {} points away from the target (from p1 to p2); a segment never reverses",
                field.name(),
                Num(value)
            ),
            Error::Infeasible {
                needed_distance,
                distance,
                reachable_end_speed,
            } => write!(
                f,
                "infeasible: going from v1 to v2 needs a distance of {}, only {} is available; \
                 the reachable end speed is {}",
                Num(needed_distance),
                Num(distance),
                Num(reachable_end_speed)
            ),
            Error::OutOfRange => write!(f, "the request's numbers overflow f64's range or resolution"),
            Error::DurationBelowMinimum { value, minimum } => write!(
                f,
                "duration = {} is below the shortest duration the request can take, {}",
                Num(value),
                Num(minimum)
            ),
            Error::ClockHorizon { horizon } => write!(
                f,
                "point cannot be pushed: the stream's clock has run past its horizon of \
                 2^42 periods or more ({} s at this period), where f64 no longer resolves \
                 a tick to 1/1024 of the period; stop() is still taken, start a new stream \
                 to go on",
                Num(horizon)
            ),
            Error::LimitOutOfRange {
                field,
                value,
                min,
                max,
            } => write!(
                f,
                "{} = {value:e} is outside the range the planner can plan with, \
                 [{min:e}, {max:e}] with the limits before it",
                field.name()
            ),
            Error::LimitOutOfRangeAt {
                field,
                index,
                value,
                min,
                max,
            } => write!(
                f,
                "{}[{index}] = {value:e} is outside the range the planner can plan with, \
                 [{min:e}, {max:e}] with axis {index}'s limits before it",
                field.name()
            ),
            Error::StorageTooLarge { capacity, dim } => write!(
                f,
                "capacity {capacity} is too large: storage for {capacity} way points of {dim} \
                 coordinates cannot be allocated"
            ),
            Error::WindowFull { capacity } => {
                let ahead = capacity.saturating_sub(1);
                write!(
                    f,
                    "the stream's window is full: capacity = {capacity} holds the re-plan's \
                     start point and {ahead} way point{} ahead of the arm; push again once the \
                     arm has passed one",
                    if ahead == 1 { "" } else { "s" }
                )
            }
            Error::Stopping => write!(
                f,
                "the stream is stopping (stop was called): push again once it is at rest \
                 (status 'done')"
            ),
            Error::NotFiniteAt {
                field,
                index,
                value,
            } if field.is_quaternion() => write!(
                f,
                "{}[{index}] must be a quaternion (w, x, y, z) of finite numbers, got a \
                 component {}",
                field.name(),
                Num(value)
            ),
            Error::NotFiniteAt {
                field: Field::Waypoint,
                index,
                value,
            } => write!(
                f,
                "points[{index}] must be finite, got a coordinate {}",
                Num(value)
            ),
            Error::NotFiniteAt {
                field,
                index,
                value,
            } => write!(
                f,
                "{}[{index}] must be finite, got {}",
                field.name(),
                Num(value)
            ),
            Error::OutOfDomainAt { field, index, .. } if field.is_quaternion() => {
                write!(f, "{}[{index}] must not be the zero quaternion", field.name())
            }
            Error::OutOfDomainAt {
                field: Field::Dimension,
                ..
            } => write!(f, "dim must be at least 1 (coordinates per way point)"),
            Error::OutOfDomainAt {
                field: Field::Waypoint,
                index,
                value,
            } => write!(
                f,
                "points[{index}] is too far from points[{}]: a coordinate differs by {}, and \
                 the span's length overflows f64",
                index.saturating_sub(1),
                Num(value)
            ),
            Error::OutOfDomainAt {
                field,
                index,
                value,
            } if field.may_be_zero() => write!(
                f,
                "{}[{index}] must not be negative, got {}",
                field.name(),
                Num(value)
            ),
            Error::OutOfDomainAt {
                field,
                index,
                value,
            } => write!(
                f,
                "{}[{index}] must be positive, got {}",
                field.name(),
                Num(value)
            ),
            Error::RepeatedWaypoint { index } => write!(
                f,
                "points[{index}] repeats points[{}]: neighbours must differ",
                index.saturating_sub(1)
            ),
            Error::TooFewWaypoints { count } => {
                write!(f, "points: a path needs at least two way points, got {count}")
            }
            Error::RepeatsPrevious => write!(
                f,
                "point repeats the previous way point: neighbours must differ"
            ),
            Error::TooManySamples { period, count, cap } => write!(
                f,
                "period = {} gives {count} samples, more than the {cap} one call may \
                 return: use a larger period",
                Num(period)
            ),
            Error::WrongLength {
                field: Field::PointOrientation,
                expected: 4,
                ..
            } => write!(
                f,
                "this stream carries orientations: push with an orientation (a quaternion w, x, y, z)"
            ),
            Error::WrongLength {
                field: Field::PointOrientation,
                ..
            } => write!(f, "orientation is given, but the stream has no orientations"),
            Error::WrongLength {
                field: Field::Start,
                expected,
                actual,
            } => write!(
                f,
                "start must have 1 to {expected} coordinates, got {actual}"
            ),
            Error::WrongLength {
                field: Field::Dimension,
                expected,
                actual,
            } => write!(f, "dim = {actual}, expected {expected}"),
            Error::WrongLength {
                field: Field::Capacity,
                expected,
                actual,
            } => write!(
                f,
                "capacity must be at least {expected} (the re-plan's start point and one way \
                 point), got {actual}"
            ),
            Error::WrongLength {
                field: Field::Limits,
                expected,
                actual,
            } => write!(
                f,
                "limits has {actual} axes, but the way points have {expected} coordinates"
            ),
            Error::WrongLength {
                field: Field::Point,
                expected,
                actual,
            } => write!(f, "point has {actual} coordinates, the stream has {expected}"),
            Error::WrongLength {
                field: field @ (Field::AxisMaxAcceleration | Field::AxisMaxJerk),
                expected,
                actual,
            } => write!(
                f,
                "{} has {actual} axes, vmax has {expected}: give one value per axis in each",
                field.name()
            ),
            Error::WrongLength {
                field: field @ (Field::Tightness | Field::Speed),
                expected,
                actual,
            } => write!(
                f,
                "{} has length {actual}, expected one per way point ({expected})",
                field.name()
            ),
            Error::WrongLength {
                field,
                expected,
                actual,
            } => write!(
                f,
                "{} has length {actual}, expected {expected}",
                field.name()
            ),
        }
    }
}

#[cfg(feature = "std")]
extern crate std;

#[cfg(feature = "std")]
impl std::error::Error for Error {}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_quoted_as_python_writes_them() {
        let mut buf = [0u8; 64];
        let cases = [
            (f64::NAN, "nan"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
            (-2.0, "-2.0"),
            (0.001, "0.001"),
        ];
        for (x, want) in cases {
            let mut w = Buf(&mut buf, 0);
            fmt::write(&mut w, format_args!("{}", Num(x))).unwrap();
            let n = w.1;
            assert_eq!(core::str::from_utf8(&buf[..n]).unwrap(), want);
        }
    }

    #[test]
    fn messages_name_the_argument_and_quote_the_value() {
        let mut buf = [0u8; 512];
        let cases: [(Error, &str); 6] = [
            (
                Error::NotPositive {
                    field: Field::Period,
                    value: -1.0,
                },
                "period must be positive, got -1.0",
            ),
            (
                Error::OutOfDomainAt {
                    field: Field::Speed,
                    index: 3,
                    value: -0.5,
                },
                "speeds[3] must not be negative, got -0.5",
            ),
            (
                Error::NotPositive {
                    field: Field::PointSpeed,
                    value: f64::NAN,
                },
                "speed must be a number >= 0, got nan",
            ),
            (
                Error::RepeatedWaypoint { index: 3 },
                "points[3] repeats points[2]: neighbours must differ",
            ),
            (
                Error::TooManySamples {
                    period: 1e-9,
                    count: 47_500_001,
                    cap: 27_777_777,
                },
                "period = 1e-9 gives 47500001 samples, more than the 27777777 one call may \
                 return: use a larger period",
            ),
            (
                Error::ClockHorizon {
                    horizon: 8589934592.0,
                },
                "point cannot be pushed: the stream's clock has run past its horizon of 2^42 \
                 periods or more (8589934592.0 s at this period), where f64 no longer \
                 resolves a tick to 1/1024 of the period; stop() is still taken, start a new \
                 stream to go on",
            ),
        ];
        for (e, want) in cases {
            let mut w = Buf(&mut buf, 0);
            fmt::write(&mut w, format_args!("{e}")).unwrap();
            let n = w.1;
            assert_eq!(core::str::from_utf8(&buf[..n]).unwrap(), want);
        }
    }

    /// A fixed buffer as a `fmt::Write` (the crate is `no_std`).
    struct Buf<'a>(&'a mut [u8], usize);

    impl fmt::Write for Buf<'_> {
        fn write_str(&mut self, s: &str) -> fmt::Result {
            let end = self.1 + s.len();
            self.0
                .get_mut(self.1..end)
                .ok_or(fmt::Error)?
                .copy_from_slice(s.as_bytes());
            self.1 = end;
            Ok(())
        }
    }
}
