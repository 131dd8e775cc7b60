//! Error codes (`jp_error`): `JP_OK`, one per core [`jerkplan::Error`]
//! variant with the number of [`jerkplan::Error::code`] and the name of
//! [`jerkplan::Error::name`] (`JP_` and the name in capitals), and the
//! binding's own from 100 on. "Status" in this ABI is the stream's motion
//! status (`jp_motion_status`), never an error code.

use core::ffi::{c_char, CStr};

use jerkplan::Error;

/// The error code every fallible `jp_` function returns (`JP_OK`: none).
/// Codes are stable and never reused: 1 to 99 are the core's
/// `Error::code()` numbers (named `JP_` + the core's `Error::name()`),
/// 100 and up are the C binding's own.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum jp_error {
    /// Success.
    JP_OK = 0,
    /// An input is NaN or infinite.
    JP_NOT_FINITE = 1,
    /// A limit or a period is zero or negative, a tightness or a speed
    /// negative, a quaternion zero.
    JP_NOT_POSITIVE = 2,
    /// A boundary speed exceeds the usable velocity limit of the shape.
    JP_SPEED_ABOVE_LIMIT = 3,
    /// A boundary velocity points away from the target.
    JP_VELOCITY_AWAY_FROM_TARGET = 4,
    /// The velocity change does not fit in the distance; the message gives
    /// the needed distance and the reachable end speed.
    JP_INFEASIBLE = 5,
    /// The numbers would overflow or underflow a double, or way points
    /// whose times a double cannot tell apart lose more than the
    /// resolution of their coordinates.
    JP_OUT_OF_RANGE = 6,
    /// An element of an array (way point, per-axis limit, ...) is NaN or
    /// infinite; the message names its index.
    JP_NOT_FINITE_AT = 7,
    /// An element of an array is out of its domain (negative tightness or
    /// speed, non-positive per-axis limit, zero quaternion, dimension 0).
    JP_OUT_OF_DOMAIN_AT = 8,
    /// A way point repeats the previous one; the message names its index.
    JP_REPEATED_WAYPOINT = 9,
    /// A path needs at least two way points.
    JP_TOO_FEW_WAYPOINTS = 10,
    /// An array or a dimension has the wrong length.
    JP_WRONG_LENGTH = 11,
    /// The streaming planner's window of way points is full (back-pressure:
    /// push again once the arm has passed a way point).
    JP_WINDOW_FULL = 12,
    /// The streaming planner is stopping: no push until it is at rest.
    JP_STOPPING = 13,
    /// The storage asked for (a stream's `capacity` way points of `dim`
    /// coordinates, or a path's) overflows `size_t` or cannot be allocated.
    JP_STORAGE_TOO_LARGE = 14,
    /// A limit is outside the range the planner can plan with; the message
    /// names it and gives the range.
    JP_LIMIT_OUT_OF_RANGE = 15,
    /// A per-axis limit is outside the range the planner can plan with; the
    /// message names it, its axis and the range.
    JP_LIMIT_OUT_OF_RANGE_AT = 16,
    /// A sampling would give more samples than the caller accepts (the
    /// message says the count and the cap).
    JP_TOO_MANY_SAMPLES = 17,
    /// The pushed way point equals the previous one.
    JP_REPEATS_PREVIOUS = 18,
    /// A prescribed duration is below the shortest the request can take;
    /// the message names `duration` and the minimum.
    JP_DURATION_BELOW_MINIMUM = 19,
    /// A stream's clock has run past its horizon (2^42 periods or more,
    /// where a double no longer resolves a tick to 1/1024 of the period):
    /// no push is taken (a stop still is); the message gives the horizon.
    JP_CLOCK_HORIZON = 20,
    /// A core error this version of the binding has no code for (the
    /// message says what it is).
    JP_OTHER_CORE_ERROR = 99,
    /// A required pointer argument is NULL.
    JP_NULL_POINTER = 100,
    /// A handle is not of the expected kind (a `jp_path` passed as a
    /// `jp_segment`, or, as far as it can be detected, one already freed).
    JP_BAD_HANDLE = 101,
    /// The caller's array is too small; `*n` holds the number needed.
    JP_BUFFER_TOO_SMALL = 102,
    /// An argument has no meaning: an unknown shape or limits kind, an
    /// index out of range, a misaligned pointer, no orientations.
    JP_INVALID_ARGUMENT = 103,
    /// A panic was caught at the boundary (a bug in jerkplan: please report
    /// it with the message).
    JP_PANIC = 104,
}

impl jp_error {
    /// Every status, for iteration in tests.
    pub(crate) const ALL: [jp_error; 27] = [
        jp_error::JP_OK,
        jp_error::JP_NOT_FINITE,
        jp_error::JP_NOT_POSITIVE,
        jp_error::JP_SPEED_ABOVE_LIMIT,
        jp_error::JP_VELOCITY_AWAY_FROM_TARGET,
        jp_error::JP_INFEASIBLE,
        jp_error::JP_OUT_OF_RANGE,
        jp_error::JP_NOT_FINITE_AT,
        jp_error::JP_OUT_OF_DOMAIN_AT,
        jp_error::JP_REPEATED_WAYPOINT,
        jp_error::JP_TOO_FEW_WAYPOINTS,
        jp_error::JP_WRONG_LENGTH,
        jp_error::JP_WINDOW_FULL,
        jp_error::JP_STOPPING,
        jp_error::JP_STORAGE_TOO_LARGE,
        jp_error::JP_LIMIT_OUT_OF_RANGE,
        jp_error::JP_LIMIT_OUT_OF_RANGE_AT,
        jp_error::JP_TOO_MANY_SAMPLES,
        jp_error::JP_REPEATS_PREVIOUS,
        jp_error::JP_DURATION_BELOW_MINIMUM,
        jp_error::JP_CLOCK_HORIZON,
        jp_error::JP_OTHER_CORE_ERROR,
        jp_error::JP_NULL_POINTER,
        jp_error::JP_BAD_HANDLE,
        jp_error::JP_BUFFER_TOO_SMALL,
        jp_error::JP_INVALID_ARGUMENT,
        jp_error::JP_PANIC,
    ];

    /// The status of a core error: the one whose number is its `code()`.
    pub fn from_core(e: &Error) -> jp_error {
        let code = e.code();
        jp_error::ALL
            .into_iter()
            .find(|s| *s as i32 == code && code != 0 && code < 99)
            .unwrap_or(jp_error::JP_OTHER_CORE_ERROR)
    }

    /// The enumerator's name, NUL-terminated.
    pub const fn name(self) -> &'static CStr {
        match self {
            jp_error::JP_OK => c"JP_OK",
            jp_error::JP_NOT_FINITE => c"JP_NOT_FINITE",
            jp_error::JP_NOT_POSITIVE => c"JP_NOT_POSITIVE",
            jp_error::JP_SPEED_ABOVE_LIMIT => c"JP_SPEED_ABOVE_LIMIT",
            jp_error::JP_VELOCITY_AWAY_FROM_TARGET => c"JP_VELOCITY_AWAY_FROM_TARGET",
            jp_error::JP_INFEASIBLE => c"JP_INFEASIBLE",
            jp_error::JP_OUT_OF_RANGE => c"JP_OUT_OF_RANGE",
            jp_error::JP_NOT_FINITE_AT => c"JP_NOT_FINITE_AT",
            jp_error::JP_OUT_OF_DOMAIN_AT => c"JP_OUT_OF_DOMAIN_AT",
            jp_error::JP_REPEATED_WAYPOINT => c"JP_REPEATED_WAYPOINT",
            jp_error::JP_TOO_FEW_WAYPOINTS => c"JP_TOO_FEW_WAYPOINTS",
            jp_error::JP_WRONG_LENGTH => c"JP_WRONG_LENGTH",
            jp_error::JP_WINDOW_FULL => c"JP_WINDOW_FULL",
            jp_error::JP_STOPPING => c"JP_STOPPING",
            jp_error::JP_STORAGE_TOO_LARGE => c"JP_STORAGE_TOO_LARGE",
            jp_error::JP_LIMIT_OUT_OF_RANGE => c"JP_LIMIT_OUT_OF_RANGE",
            jp_error::JP_LIMIT_OUT_OF_RANGE_AT => c"JP_LIMIT_OUT_OF_RANGE_AT",
            jp_error::JP_TOO_MANY_SAMPLES => c"JP_TOO_MANY_SAMPLES",
            jp_error::JP_REPEATS_PREVIOUS => c"JP_REPEATS_PREVIOUS",
            jp_error::JP_DURATION_BELOW_MINIMUM => c"JP_DURATION_BELOW_MINIMUM",
            jp_error::JP_CLOCK_HORIZON => c"JP_CLOCK_HORIZON",
            jp_error::JP_OTHER_CORE_ERROR => c"JP_OTHER_CORE_ERROR",
            jp_error::JP_NULL_POINTER => c"JP_NULL_POINTER",
            jp_error::JP_BAD_HANDLE => c"JP_BAD_HANDLE",
            jp_error::JP_BUFFER_TOO_SMALL => c"JP_BUFFER_TOO_SMALL",
            jp_error::JP_INVALID_ARGUMENT => c"JP_INVALID_ARGUMENT",
            jp_error::JP_PANIC => c"JP_PANIC",
        }
    }
}

/// The name of an error code (`"JP_INFEASIBLE"` for 5), or
/// `"JP_UNKNOWN_ERROR"` for a number that is no `jp_error`. Never NULL;
/// the string is static.
#[no_mangle]
pub extern "C" fn jp_error_name(code: i32) -> *const c_char {
    // Cannot panic: a search in a constant array.
    jp_error::ALL
        .into_iter()
        .find(|s| *s as i32 == code)
        .map_or(c"JP_UNKNOWN_ERROR", jp_error::name)
        .as_ptr()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every core variant maps to the code with its number (a new core
    /// variant must get its enumerator here, or it falls back to
    /// `JP_OTHER_CORE_ERROR`).
    #[test]
    fn core_errors_map_to_their_codes() {
        for e in crate::conformance::core_errors() {
            let s = jp_error::from_core(&e);
            assert_ne!(s, jp_error::JP_OTHER_CORE_ERROR, "{e:?}");
            assert_eq!(s as i32, e.code(), "{e:?}");
        }
    }

    #[test]
    fn names_match_enumerators_and_unknown_codes_have_one() {
        for s in jp_error::ALL {
            // SAFETY: jp_error_name returns a static NUL-terminated string.
            let name = unsafe { CStr::from_ptr(jp_error_name(s as i32)) };
            assert_eq!(name, s.name());
            assert!(format!("{s:?}") == name.to_str().unwrap());
        }
        // SAFETY: as above.
        let unknown = unsafe { CStr::from_ptr(jp_error_name(12345)) };
        assert_eq!(unknown, c"JP_UNKNOWN_ERROR");
    }
}
