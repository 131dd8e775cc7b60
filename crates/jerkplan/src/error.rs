//! Typed errors: `Copy`, carrying numbers, never strings (no allocation), each
//! with a stable code for the C ABI.

use core::fmt;

/// Which input a [`Error`] is about.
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
    /// A sampling period.
    Period,
    /// A way point's coordinates (paths).
    Waypoint,
    /// A way point's tightness (paths).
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
}

impl Field {
    /// The name users see in messages (matches the Python keyword arguments).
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
            Field::Period => "dt",
            Field::Waypoint => "points",
            Field::Tightness => "tightness",
            Field::Speed => "speeds",
            Field::AxisMaxVelocity => "vmax",
            Field::AxisMaxAcceleration => "amax",
            Field::AxisMaxJerk => "jmax",
            Field::Orientation => "orientations",
            Field::MaxAngularVelocity => "angular vmax",
            Field::MaxAngularAcceleration => "angular amax",
            Field::MaxAngularJerk => "angular jmax",
            Field::Dimension => "dimension",
            Field::Storage => "storage",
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
    },
    /// An element that must be positive (a per-axis limit) or non-negative
    /// (a tightness, a speed) is not.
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
    /// underflow `f64` (e.g. a jerk limit of 1e-300 with a distance of 1e300).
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
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::NotFinite { field } => write!(f, "{} must be finite", field.name()),
            Error::NotPositive { field, value } => match field {
                // Zero is a valid tightness (stop at the way point).
                Field::Tightness | Field::Speed => {
                    write!(f, "{} must not be negative, got {value}", field.name())
                }
                _ => write!(f, "{} must be positive, got {value}", field.name()),
            },
            Error::SpeedAboveLimit {
                field,
                value,
                limit,
            } => write!(
                f,
                "{} = {value} exceeds the usable velocity limit {limit}",
                field.name()
            ),
            Error::VelocityAwayFromTarget { field, value } => {
                write!(f, "{} = {value} points away from the target", field.name())
            }
            Error::Infeasible {
                needed_distance,
                distance,
                reachable_end_speed,
            } => write!(
                f,
                "infeasible: the velocity change needs a distance of {needed_distance}, \
                 only {distance} is available; the reachable end speed is {reachable_end_speed}"
            ),
            Error::OutOfRange => write!(f, "the request's numbers overflow f64"),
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
            Error::WindowFull { capacity } => write!(
                f,
                "the stream's window of {capacity} way points is full; push again once the arm passes one"
            ),
            Error::Stopping => write!(f, "the stream is stopping; push again once it is at rest"),
            Error::StorageTooLarge { capacity, dim } => write!(
                f,
                "capacity {capacity} is too large: storage for {capacity} way points of {dim} \
                 coordinates cannot be allocated"
            ),
            Error::NotFiniteAt { field, index } => {
                write!(f, "{}[{index}] must be finite", field.name())
            }
            Error::OutOfDomainAt {
                field,
                index,
                value,
            } => match field {
                Field::Tightness | Field::Speed => {
                    write!(
                        f,
                        "{}[{index}] must not be negative, got {value}",
                        field.name()
                    )
                }
                Field::Orientation => {
                    write!(f, "{}[{index}] must not be the zero quaternion", field.name())
                }
                _ => write!(f, "{}[{index}] must be positive, got {value}", field.name()),
            },
            Error::RepeatedWaypoint { index } => write!(
                f,
                "way point {index} repeats way point {}",
                index.saturating_sub(1)
            ),
            Error::TooFewWaypoints { count } => {
                write!(f, "a path needs at least two way points, got {count}")
            }
            Error::WrongLength {
                field: Field::Orientation,
                expected: 4,
                actual: 0,
            } => write!(
                f,
                "this stream carries orientations: push with one (a quaternion w, x, y, z)"
            ),
            Error::WrongLength {
                field: Field::Orientation,
                expected: 0,
                actual: 4,
            } => write!(f, "this stream has no orientations: push without one"),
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
