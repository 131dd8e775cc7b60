//! What the two sibling streams' exports share (`jp_through_stream_*`,
//! design §13, and `jp_tube_stream_*`, design §15): push, next, stop and
//! the queries, written once over [`Sibling`], the core streams' common
//! calls. Each export stays a `#[no_mangle]` function of its own file (the
//! header generator reads them there, with their own documentation) and
//! forwards here.

use core::ffi::c_char;

use jerkplan::stream::through::{ThroughLeg, ThroughStream};
use jerkplan::stream::tube::TubeStream;
use jerkplan::stream::{PushOutcome, Status};
use jerkplan::tube::TubePiece;
use jerkplan::Error;

use crate::boundary::{guard, guard_status, input, optional_out, write_out, Failure};
use crate::error::jp_error;
use crate::handle::{self, HandleKind};
use crate::stream::{jp_setpoint, next_into, outcome, state, JP_NO_PIECE};

/// The calls of the sibling core streams the shared bodies make (the
/// queries' values come from the core stream's own methods, in the
/// exports' closures).
pub(crate) trait Sibling: HandleKind {
    fn push(&mut self, point: &[f64]) -> Result<PushOutcome, Error>;
    /// Writes the next set-point; returns its time and status.
    fn next(&mut self, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64])
        -> (f64, Status);
    fn stop(&mut self) -> Result<(), Error>;
    fn dim(&self) -> usize;
    fn status(&self) -> Status;
}

/// Implements [`Sibling`] by the core stream's methods of the same names.
macro_rules! sibling {
    ($core:ty) => {
        impl Sibling for $core {
            fn push(&mut self, point: &[f64]) -> Result<PushOutcome, Error> {
                <$core>::push(self, point)
            }
            fn next(
                &mut self,
                p: &mut [f64],
                v: &mut [f64],
                a: &mut [f64],
                j: &mut [f64],
            ) -> (f64, Status) {
                let set = <$core>::next(self, p, v, a, j);
                (set.t, set.status)
            }
            fn stop(&mut self) -> Result<(), Error> {
                <$core>::stop(self)
            }
            fn dim(&self) -> usize {
                <$core>::dim(self)
            }
            fn status(&self) -> Status {
                <$core>::status(self)
            }
        }
    };
}
sibling!(ThroughStream<Vec<ThroughLeg>>);
sibling!(TubeStream<Vec<TubePiece>>);

/// The stream behind a handle, for a query.
///
/// # Safety
/// As [`handle::borrow`].
pub(crate) unsafe fn get<'a, S: Sibling>(s: *const S::Opaque) -> Result<&'a S, Failure> {
    // SAFETY: forwarded contract.
    unsafe { handle::borrow::<S>(s) }
}

/// The stream behind a handle, for a call that changes it.
///
/// # Safety
/// As [`handle::borrow_mut`].
pub(crate) unsafe fn get_mut<'a, S: Sibling>(s: *mut S::Opaque) -> Result<&'a mut S, Failure> {
    // SAFETY: forwarded contract.
    unsafe { handle::borrow_mut::<S>(s) }
}

/// `jp_*_stream_push`: `dim` doubles at `point`, the outcome (a
/// `jp_push_outcome`) in `*outcome` unless NULL.
///
/// # Safety
/// As the export's: `s` NULL or a live handle not in use by another
/// thread; `point` NULL or valid for reads of `dim` doubles; `outcome`
/// NULL or writable; `msg` NULL or valid for writes of `msg_len` bytes.
pub(crate) unsafe fn push<S: Sibling>(
    s: *mut S::Opaque,
    point: *const f64,
    dim: usize,
    outcome: *mut i32,
    msg: *mut c_char,
    msg_len: usize,
) -> jp_error {
    guard(msg, msg_len, || {
        // SAFETY: forwarded contract.
        let stream = unsafe { get_mut::<S>(s) }?;
        // SAFETY: forwarded contract: `point` has dim elements (the core
        // checks dim against the stream's).
        let point = unsafe { input(point, dim, "point is NULL") }?;
        let outcome_out = optional_out(outcome)?;
        let done = self::outcome(stream.push(point)?);
        if let Some(ptr) = outcome_out {
            // SAFETY: non-NULL and aligned (checked), writable (contract).
            unsafe { ptr.write(done as i32) };
        }
        Ok(())
    })
}

/// `jp_*_stream_next`: the set-point into `p`, `v`, `a`, `j` (`dim` each)
/// and `*out` (`piece_kind` always `JP_NO_PIECE`); any may be NULL.
///
/// # Safety
/// As the export's: `s` NULL or a live handle not in use by another
/// thread; each of `p`, `v`, `a`, `j` NULL or valid for writes of `dim`
/// doubles; `out` NULL or writable.
pub(crate) unsafe fn next<S: Sibling>(
    s: *mut S::Opaque,
    [p, v, a, j]: [*mut f64; 4],
    dim: usize,
    out: *mut jp_setpoint,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let stream = unsafe { get_mut::<S>(s) }?;
        let own = stream.dim();
        // SAFETY: forwarded contracts (dim doubles each; `out` one struct).
        unsafe {
            next_into(own, [p, v, a, j], dim, out, |[p, v, a, j]| {
                let (t, status) = stream.next(p, v, a, j);
                jp_setpoint {
                    t,
                    status: state(status) as i32,
                    piece_kind: JP_NO_PIECE,
                    piece_waypoint: 0,
                }
            })
        }
    })
}

/// `jp_*_stream_stop`.
///
/// # Safety
/// As the export's: `s` NULL or a live handle not in use by another
/// thread.
pub(crate) unsafe fn stop<S: Sibling>(s: *mut S::Opaque) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        Ok(unsafe { get_mut::<S>(s) }?.stop()?)
    })
}

/// A query's value, `value` of the stream (`status`, `time_to_end`,
/// `queued`, `time`, ...), written into `*out`; `what` names `out` when it
/// is NULL.
///
/// # Safety
/// As the export's: `s` NULL or a live handle not being changed by another
/// thread; `out` NULL or writable.
pub(crate) unsafe fn query<S: Sibling, T>(
    s: *const S::Opaque,
    out: *mut T,
    what: &'static str,
    value: impl FnOnce(&S) -> T,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let value = value(unsafe { get::<S>(s) }?);
        // SAFETY: forwarded contract.
        unsafe { write_out(out, what, value) }
    })
}

/// [`query`] of the status, as a `jp_motion_status`.
pub(crate) fn status<S: Sibling>(s: &S) -> i32 {
    state(s.status()) as i32
}
