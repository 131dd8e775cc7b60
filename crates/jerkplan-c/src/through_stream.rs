//! The through-mode stream (design §13): way points pushed while the arm
//! moves, every one hit exactly, the motion between them free; one
//! set-point per period out. The handle owns the core's `ThroughStream`
//! and its legs (allocated once, at creation).

use core::ffi::c_char;

use jerkplan::motion::MotionLimits;
use jerkplan::path::PathLimits;
use jerkplan::stream::through::{inscribed_limits, ThroughLeg, ThroughStream};
use jerkplan::Error;

use crate::boundary::{guard, guard_status, input, write_out};
use crate::error::jp_error;
use crate::handle::{self, HandleKind};
use crate::limits;
use crate::path::{jp_path_limits, path_limits};
use crate::sibling;
use crate::stream::jp_setpoint;

/// A through-mode streaming planner. Created by `jp_through_stream_new`,
/// freed by `jp_through_stream_free`. Not thread-safe: use one handle from
/// one thread at a time.
pub struct jp_through_stream {
    _opaque: [u8; 0],
}

type Core = ThroughStream<Vec<ThroughLeg>>;

impl HandleKind for Core {
    type Opaque = jp_through_stream;
    const TAG: u64 = u64::from_le_bytes(*b"jpthstrm");
}

/// A through stream at rest at `start` (`dim` coordinates, 1 to 16),
/// emitting one set-point per `period` through `jp_through_stream_next`.
///
/// - `capacity` ≥ 1: way points that may be ahead of the arm (a push
///   beyond that is `JP_WINDOW_FULL`). A push's work does not grow with
///   it: at most 13 motion plans.
/// - `limits`: in norm or per axis, as `jp_through_plan` takes them
///   (`jp_path_limits`). `JP_LIMITS_NORM` plans every leg with each axis
///   under the norm limits over `√dim` (the box inside the norm ball,
///   design §13: a push's bounded work cannot share them out per segment
///   as `jp_through_plan` does); `JP_LIMITS_PER_AXIS` each axis under its
///   own.
/// - `period` > 0; `shape`: a `jp_shape`.
///
/// The library allocates the legs here, once; no later call allocates.
/// On success `*out` is a new handle (free it with
/// `jp_through_stream_free`) and `msg` is empty; on failure `*out` is NULL
/// and `msg` says why.
///
/// # Safety
/// `limits` is NULL or points to a valid struct whose per-axis arrays
/// (when used) have `dim` elements; `start` is NULL or valid for reads of
/// `dim` doubles; `out` is NULL or writable;
/// `msg` is NULL or valid for writes of `msg_len` bytes.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the C signature mirrors the core's
pub unsafe extern "C" fn jp_through_stream_new(
    dim: usize,
    capacity: usize,
    limits: *const jp_path_limits,
    period: f64,
    shape: i32,
    start: *const f64,
    out: *mut *mut jp_through_stream,
    msg: *mut c_char,
    msg_len: usize,
) -> jp_error {
    guard(msg, msg_len, || {
        // SAFETY: `out` is NULL or writable (contract); NULL is refused.
        unsafe { write_out(out, "out is NULL", core::ptr::null_mut()) }?;
        crate::boundary::dimension(dim)?;
        // SAFETY: forwarded contract: `start` has dim elements.
        let start = unsafe { input(start, dim, "start is NULL") }?;
        let shape = limits::shape(shape)?;
        let mut legs = Vec::new();
        if legs.try_reserve_exact(capacity).is_err() {
            return Err(Error::StorageTooLarge { capacity, dim }.into());
        }
        legs.resize(capacity, ThroughLeg::default());
        // SAFETY: forwarded contract.
        let stream = match unsafe { path_limits(limits, dim) }? {
            PathLimits::Norm(l) => {
                let b = inscribed_limits(&l, dim)?;
                ThroughStream::new(legs, &MotionLimits::Same(b), period, shape, start)?
            }
            PathLimits::PerAxis(a) => {
                ThroughStream::new(legs, &MotionLimits::PerAxis(a), period, shape, start)?
            }
        };
        // SAFETY: `out` checked non-NULL and aligned above.
        unsafe { out.write(handle::into_handle(stream)) };
        Ok(())
    })
}

/// Frees a through stream. NULL is ignored, and so is a handle of another
/// kind.
///
/// # Safety
/// `s` is NULL or a handle from `jp_through_stream_new` not yet freed; it
/// is not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn jp_through_stream_free(s: *mut jp_through_stream) {
    let _ = guard_status(|| {
        // SAFETY: forwarded contract.
        unsafe { handle::free::<Core>(s) };
        Ok(())
    });
}

/// Adds a way point (`dim` doubles): the motion now ends at rest there,
/// passing the previous last way point at a velocity chosen for time
/// (design §13). `*outcome` (NULL: not wanted) is a `jp_push_outcome`:
/// `JP_PUSH_FROM_REST` (the arm was at rest), `JP_PUSH_BLENDED` (it now
/// passes the previous way point moving) or `JP_PUSH_STOPS_AT_PREVIOUS`
/// (stopping there is as fast). Refused, with nothing changed:
/// `JP_WINDOW_FULL` (`capacity` way points ahead), `JP_STOPPING`, a point
/// of the wrong length or not finite.
///
/// # Safety
/// `s` is NULL or a live handle not in use by another thread; `point` is
/// NULL or valid for reads of `dim` doubles; `outcome` is NULL or
/// writable; `msg` is NULL or valid for writes of `msg_len` bytes.
#[no_mangle]
pub unsafe extern "C" fn jp_through_stream_push(
    s: *mut jp_through_stream,
    point: *const f64,
    dim: usize,
    outcome: *mut i32,
    msg: *mut c_char,
    msg_len: usize,
) -> jp_error {
    // SAFETY: forwarded contract.
    unsafe { sibling::push::<Core>(s, point, dim, outcome, msg, msg_len) }
}

/// The set-point for the next period: `dim` values each into `p`, `v`,
/// `a`, `j` (`dim` must be the stream's), and in `*out` its time and
/// status (`piece_kind` is always `JP_NO_PIECE`). Any output may be NULL.
/// After the last leg: at rest exactly at the last way point. The
/// real-time call: bounded work, no allocation.
///
/// # Safety
/// `s` is NULL or a live handle not in use by another thread; each of `p`,
/// `v`, `a`, `j` is NULL or valid for writes of `dim` doubles; `out` is
/// NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_through_stream_next(
    s: *mut jp_through_stream,
    p: *mut f64,
    v: *mut f64,
    a: *mut f64,
    j: *mut f64,
    dim: usize,
    out: *mut jp_setpoint,
) -> jp_error {
    // SAFETY: forwarded contract.
    unsafe { sibling::next::<Core>(s, [p, v, a, j], dim, out) }
}

/// The quickest stop from the state at the next tick: the synchronised
/// stop of `jp_motion_plan` (velocity control to zero, every axis at rest
/// at the same instant), wherever that leaves the arm; the way points
/// ahead are dropped. Pushes are `JP_STOPPING` until the arm is at rest.
/// At rest it does nothing.
///
/// # Safety
/// `s` is NULL or a live handle not in use by another thread.
#[no_mangle]
pub unsafe extern "C" fn jp_through_stream_stop(s: *mut jp_through_stream) -> jp_error {
    // SAFETY: forwarded contract.
    unsafe { sibling::stop::<Core>(s) }
}

/// What the stream is doing at the time of its next set-point, a
/// `jp_motion_status`, in `*state`.
///
/// # Safety
/// `s` is NULL or a live handle not being changed by another thread;
/// `state` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_through_stream_status(
    s: *const jp_through_stream,
    state: *mut i32,
) -> jp_error {
    // SAFETY: forwarded contract.
    unsafe { sibling::query::<Core, _>(s, state, "state is NULL", sibling::status) }
}

/// Time left until the known motion ends at rest (0 at rest), in `*t`.
///
/// # Safety
/// `s` is NULL or a live handle not being changed by another thread; `t`
/// is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_through_stream_time_to_end(
    s: *const jp_through_stream,
    t: *mut f64,
) -> jp_error {
    // SAFETY: forwarded contract.
    unsafe { sibling::query::<Core, _>(s, t, "t is NULL", |s| s.time_to_end()) }
}

/// Way points ahead of the arm, in `*n`.
///
/// # Safety
/// `s` is NULL or a live handle not being changed by another thread; `n`
/// is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_through_stream_queued(
    s: *const jp_through_stream,
    n: *mut usize,
) -> jp_error {
    // SAFETY: forwarded contract.
    unsafe { sibling::query::<Core, _>(s, n, "n is NULL", |s| s.queued()) }
}

/// Time of the next set-point, `k·period` after `k` calls of
/// `jp_through_stream_next`, in `*t`.
///
/// # Safety
/// `s` is NULL or a live handle not being changed by another thread; `t`
/// is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_through_stream_time(
    s: *const jp_through_stream,
    t: *mut f64,
) -> jp_error {
    // SAFETY: forwarded contract.
    unsafe { sibling::query::<Core, _>(s, t, "t is NULL", |s| s.time()) }
}
