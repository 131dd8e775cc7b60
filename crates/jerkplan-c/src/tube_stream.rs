//! The tolerance-mode stream (design §15): way points pushed while the arm
//! moves, the motion inside the tube of radius `tolerance` around them;
//! one set-point per period out. The handle owns the core's `TubeStream`
//! and its pieces (allocated once, at creation).

use core::ffi::c_char;

use jerkplan::stream::tube::TubeStream;
use jerkplan::tube::TubePiece;
use jerkplan::Error;

use crate::boundary::{guard, guard_status, input, write_out};
use crate::error::jp_error;
use crate::handle::{self, HandleKind};
use crate::limits;
use crate::path::{jp_path_limits, path_limits};
use crate::sibling;
use crate::stream::jp_setpoint;

/// A tolerance-mode streaming planner. Created by `jp_tube_stream_new`,
/// freed by `jp_tube_stream_free`. Not thread-safe: use one handle from
/// one thread at a time.
pub struct jp_tube_stream {
    _opaque: [u8; 0],
}

type Core = TubeStream<Vec<TubePiece>>;

impl HandleKind for Core {
    type Opaque = jp_tube_stream;
    const TAG: u64 = u64::from_le_bytes(*b"jptubstr");
}

/// A tube stream at rest at `start` (`dim` coordinates, 1 to 16),
/// emitting one set-point per `period` through `jp_tube_stream_next`,
/// never farther than `tolerance` from the polyline of the way points
/// pushed.
///
/// - `capacity` ≥ 1: way points that may be ahead of the arm (a push
///   beyond that is `JP_WINDOW_FULL`). A push's work does not grow with
///   it (design §15: at most 3,112 motion plans, 168 of them corners
///   of several axes).
/// - `limits`: a `jp_path_limits`, in norm or per axis (`dim` each), as
///   `jp_tube_plan`.
/// - `period` > 0; `shape`: a `jp_shape`; `tolerance` > 0 and finite.
///
/// The library allocates the pieces here, once (two per way point
/// ahead); no later call allocates. On success `*out` is a new handle
/// (free it with `jp_tube_stream_free`) and `msg` is empty; on failure
/// `*out` is NULL and `msg` says why.
///
/// # Safety
/// `limits` is NULL or valid as `jp_tube_plan` says; `start` is NULL or
/// valid for reads of `dim` doubles; `out` is NULL or writable; `msg` is
/// NULL or valid for writes of `msg_len` bytes.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the C signature mirrors the core's
pub unsafe extern "C" fn jp_tube_stream_new(
    dim: usize,
    capacity: usize,
    limits: *const jp_path_limits,
    period: f64,
    shape: i32,
    tolerance: f64,
    start: *const f64,
    out: *mut *mut jp_tube_stream,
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
        // SAFETY: forwarded contract.
        let limits = unsafe { path_limits(limits, dim) }?;
        let count = capacity.saturating_mul(2);
        let mut pieces = Vec::new();
        if pieces.try_reserve_exact(count).is_err() {
            return Err(Error::StorageTooLarge { capacity, dim }.into());
        }
        pieces.resize(count, TubePiece::default());
        let stream = TubeStream::new(pieces, &limits, period, shape, tolerance, start)?;
        // SAFETY: `out` checked non-NULL and aligned above.
        unsafe { out.write(handle::into_handle(stream)) };
        Ok(())
    })
}

/// Frees a tube stream. NULL is ignored, and so is a handle of another
/// kind.
///
/// # Safety
/// `s` is NULL or a handle from `jp_tube_stream_new` not yet freed; it
/// is not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn jp_tube_stream_free(s: *mut jp_tube_stream) {
    let _ = guard_status(|| {
        // SAFETY: forwarded contract.
        unsafe { handle::free::<Core>(s) };
        Ok(())
    });
}

/// Adds a way point (`dim` doubles): the motion now ends at rest there,
/// passing the previous last way point by a corner inside the tube
/// (design §15). `*outcome` (NULL: not wanted) is a `jp_push_outcome`:
/// `JP_PUSH_FROM_REST` (the arm was at rest), `JP_PUSH_BLENDED` (it now
/// passes the previous way point moving) or `JP_PUSH_STOPS_AT_PREVIOUS`
/// (stopping there is as fast, or no corner fits). Refused, with nothing
/// changed: `JP_WINDOW_FULL` (`capacity` way points ahead), `JP_STOPPING`,
/// `JP_REPEATS_PREVIOUS` (the last way point again), a point of the
/// wrong length or not finite.
///
/// # Safety
/// `s` is NULL or a live handle not in use by another thread; `point` is
/// NULL or valid for reads of `dim` doubles; `outcome` is NULL or
/// writable; `msg` is NULL or valid for writes of `msg_len` bytes.
#[no_mangle]
pub unsafe extern "C" fn jp_tube_stream_push(
    s: *mut jp_tube_stream,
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
/// After the last piece: at rest exactly at the last way point. The
/// real-time call: bounded work, no allocation.
///
/// # Safety
/// `s` is NULL or a live handle not in use by another thread; each of `p`,
/// `v`, `a`, `j` is NULL or valid for writes of `dim` doubles; `out` is
/// NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_tube_stream_next(
    s: *mut jp_tube_stream,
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

/// Stops along the planned path (design §15): on a line, the quickest
/// stop along it from the state at the next tick; in a corner, the corner
/// is finished and the arm stops on the line after it; inside the tube
/// and the limits. The way points ahead are dropped. Pushes are
/// `JP_STOPPING` until the arm is at rest. At rest it does nothing.
///
/// # Safety
/// `s` is NULL or a live handle not in use by another thread.
#[no_mangle]
pub unsafe extern "C" fn jp_tube_stream_stop(s: *mut jp_tube_stream) -> jp_error {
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
pub unsafe extern "C" fn jp_tube_stream_status(
    s: *const jp_tube_stream,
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
pub unsafe extern "C" fn jp_tube_stream_time_to_end(
    s: *const jp_tube_stream,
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
pub unsafe extern "C" fn jp_tube_stream_queued(
    s: *const jp_tube_stream,
    n: *mut usize,
) -> jp_error {
    // SAFETY: forwarded contract.
    unsafe { sibling::query::<Core, _>(s, n, "n is NULL", |s| s.queued()) }
}

/// Time of the next set-point, `k·period` after `k` calls of
/// `jp_tube_stream_next`, in `*t`.
///
/// # Safety
/// `s` is NULL or a live handle not being changed by another thread; `t`
/// is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_tube_stream_time(s: *const jp_tube_stream, t: *mut f64) -> jp_error {
    // SAFETY: forwarded contract.
    unsafe { sibling::query::<Core, _>(s, t, "t is NULL", |s| s.time()) }
}

/// The largest deviation bound (design §14) of the pieces not yet
/// finished, in `*bound`: the most the motion ahead leaves the polyline
/// (0 when it stops at every way point ahead).
///
/// # Safety
/// `s` is NULL or a live handle not being changed by another thread;
/// `bound` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_tube_stream_deviation_bound(
    s: *const jp_tube_stream,
    bound: *mut f64,
) -> jp_error {
    // SAFETY: forwarded contract.
    unsafe {
        sibling::query::<Core, _>(s, bound, "bound is NULL", |s| {
            s.pieces()
                .map(TubePiece::deviation_bound)
                .fold(0.0, f64::max)
        })
    }
}
