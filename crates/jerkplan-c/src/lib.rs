//! # jerkplan-c — the C ABI of jerkplan
//!
//! `libjerkplan.{a,so}` and `include/jerkplan.h` (generated from this crate
//! by cbindgen: see `tests/header.rs`). The binding translates; the
//! mathematics is in the core crate only.
//!
//! Conventions, the same for every function:
//!
//! - Fallible functions return a [`jp_error`]: `JP_OK` (0), one code per
//!   core error (its `Error::code()` number), or the binding's own (100 and
//!   up: NULL pointer, bad handle, buffer too small, invalid argument,
//!   panic). `jp_error_name` names any code.
//! - The planners write a message into a caller-supplied `char *msg,
//!   size_t msg_len`: always NUL-terminated, truncated at a UTF-8
//!   character boundary, empty on success; `msg` may be NULL.
//! - Every export runs behind a panic boundary (`std::panic::catch_unwind`;
//!   the library must be built with `panic = "unwind"`, cargo's default),
//!   checks every pointer for NULL and alignment, and checks handles for
//!   their kind. Results go through output pointers, written only after
//!   the checks.
//! - Handles (`jp_segment`, `jp_motion`, `jp_path`, `jp_through`,
//!   `jp_tube`, `jp_stream`, `jp_through_stream`, `jp_tube_stream`) are opaque, created and freed by
//!   the library. Segments, motions and paths are immutable after planning
//!   (safe to share between threads); a stream changes with every push and
//!   set-point, so one thread at a time uses it.
//! - Arrays the caller fills in (`jp_segment_control_points`,
//!   `jp_segment_sample`, `jp_path_pieces`) take `buf, cap, size_t *n`:
//!   `*n` is set to the full count; `buf == NULL, cap == 0` is a count
//!   query; `cap < *n` is `JP_BUFFER_TOO_SMALL` and writes nothing.
//!
//! The pipeline reads off the modules: [`limits`] → [`segment`] (design §4)
//! → [`motion`] (many axes, design §10) → [`path`] (design §5) and
//! [`through`] (exactly through the way points, design §12) and [`tube`]
//! (within a tolerance of the polyline, design §14) → [`stream`]
//! (the online planner: way points in, one set-point per period out) and
//! [`through_stream`] (through mode, streamed, design §13); [`tube_stream`]
//! (tolerance mode, streamed, design §15); [`error`]
//! holds the error codes. Every
//! C enumerator is `JP_` + a prefix + the core's `name()` of the value in
//! capitals (`JP_PIECE_LINE` is `PieceKind::Line`, "line"), checked by a
//! test.
#![deny(missing_docs)]
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]
// The C names (`jp_segment`, `JP_OK`) are the API.
#![allow(non_camel_case_types)]

mod boundary;
#[cfg(test)]
mod conformance;
mod curve;
pub mod error;
mod handle;
pub mod limits;
pub mod motion;
pub mod path;
pub mod segment;
mod sibling;
pub mod stream;
pub mod through;
pub mod through_stream;
pub mod tube;
pub mod tube_stream;

use core::ffi::{c_char, CStr};

pub use error::jp_error;
pub use limits::{jp_limits, jp_shape};
pub use motion::{jp_motion, jp_sync};
pub use path::{
    jp_angular_state, jp_limits_kind, jp_path, jp_path_limits, jp_path_piece, jp_piece_kind,
    jp_waypoint_info,
};
pub use segment::{jp_control_point, jp_sample, jp_segment, jp_state};
pub use stream::{jp_motion_status, jp_push_outcome, jp_setpoint, jp_stream, JP_NO_PIECE};
pub use through::jp_through;
pub use through_stream::jp_through_stream;
pub use tube::{jp_tube, jp_tube_corner};
pub use tube_stream::jp_tube_stream;

/// `CARGO_PKG_VERSION`, NUL-terminated.
const VERSION: &CStr =
    match CStr::from_bytes_with_nul(concat!(env!("CARGO_PKG_VERSION"), "\0").as_bytes()) {
        Ok(v) => v,
        Err(_) => c"unknown",
    };

/// The library's version, `"MAJOR.MINOR.PATCH"`. Never NULL; the string is
/// static.
#[no_mangle]
pub extern "C" fn jp_version() -> *const c_char {
    VERSION.as_ptr()
}
