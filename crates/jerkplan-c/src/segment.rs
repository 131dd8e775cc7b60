//! One-dimensional segments between two way points (design §4): plan,
//! evaluate, control points, fixed-period samples.

use core::ffi::{c_char, c_int};

use jerkplan::{plan_segment, plan_segment_from, sampling, Error, Segment};

use crate::boundary::{fill_array, guard, guard_status, write_out, Failure};
use crate::error::jp_error;
use crate::handle::{self, HandleKind};
use crate::limits::{self, jp_limits};

/// A planned 1-D segment: at most seven quintics from rest acceleration,
/// up to 13 from any state. Created by
/// `jp_segment_plan`, freed by `jp_segment_free`. Immutable: any number of
/// threads may evaluate one handle at once.
pub struct jp_segment {
    _opaque: [u8; 0],
}

impl HandleKind for Segment {
    type Opaque = jp_segment;
    const TAG: u64 = u64::from_le_bytes(*b"jpsegmnt");
}

/// Position, velocity, acceleration and jerk at one instant.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct jp_state {
    /// Position.
    pub p: f64,
    /// Velocity.
    pub v: f64,
    /// Acceleration.
    pub a: f64,
    /// Jerk.
    pub j: f64,
}

/// A quintic control point: the end conditions shared by two adjacent
/// quintics (thesis §2.1).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct jp_control_point {
    /// Time from the segment's start.
    pub t: f64,
    /// Position.
    pub p: f64,
    /// Velocity.
    pub v: f64,
    /// Acceleration.
    pub a: f64,
}

/// One set-point of a fixed-period sampling.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct jp_sample {
    /// Time from the start: `k·period`, or the duration for the last sample.
    pub t: f64,
    /// Position.
    pub p: f64,
    /// Velocity.
    pub v: f64,
    /// Acceleration.
    pub a: f64,
    /// Jerk.
    pub j: f64,
}

/// Plans the fastest trajectory of `shape`'s family from any start state
/// `(p1, v1, a1)` to `(p2, v2)` at zero end acceleration under `limits`
/// (design §8): reversals and overshoot-and-return included; a start outside
/// the limits is first braked into them (constant jerk). The thesis's
/// requests (`a1 = 0`, monotone) are planned as the thesis does.
///
/// Velocities and the acceleration are signed along the axis. On success
/// `*out` is a new handle (free it with `jp_segment_free`) and `msg` holds
/// an empty string; on failure `*out` is NULL and `msg` says why (a
/// non-finite input, `|v2|` above vmax, numbers out of range).
///
/// `shape` is a `jp_shape`. `msg` may be NULL (no message); otherwise it is
/// written with at most `msg_len` bytes, always NUL-terminated.
///
/// # Safety
/// `out` is NULL or valid for a write of one pointer; `msg` is NULL or
/// valid for writes of `msg_len` bytes.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the C signature mirrors the core's
pub unsafe extern "C" fn jp_segment_plan(
    p1: f64,
    p2: f64,
    v1: f64,
    v2: f64,
    a1: f64,
    limits: jp_limits,
    shape: i32,
    out: *mut *mut jp_segment,
    msg: *mut c_char,
    msg_len: usize,
) -> jp_error {
    guard(msg, msg_len, || {
        // SAFETY: `out` is NULL or writable (contract); NULL is refused.
        unsafe { write_out(out, "out is NULL", core::ptr::null_mut()) }?;
        let limits = limits.to_core()?;
        let segment = plan_segment(p1, p2, v1, v2, a1, &limits, limits::shape(shape)?)?;
        // SAFETY: checked non-NULL and aligned just above.
        unsafe { out.write(handle::into_handle(segment)) };
        Ok(())
    })
}

/// `jp_segment_plan` from a full start state `(p, v, a, j)`: the start jerk
/// is used by `JP_SHAPE_SMOOTH`, which stays jerk-continuous (it releases
/// `j` to zero at the snap `6·jmax²/(c²·amax)`, c = 1.5); the other shapes
/// ignore it.
///
/// # Safety
/// As `jp_segment_plan`.
#[no_mangle]
pub unsafe extern "C" fn jp_segment_plan_from(
    start: jp_state,
    p2: f64,
    v2: f64,
    limits: jp_limits,
    shape: i32,
    out: *mut *mut jp_segment,
    msg: *mut c_char,
    msg_len: usize,
) -> jp_error {
    guard(msg, msg_len, || {
        // SAFETY: `out` is NULL or writable (contract); NULL is refused.
        unsafe { write_out(out, "out is NULL", core::ptr::null_mut()) }?;
        let limits = limits.to_core()?;
        let state = jerkplan::State {
            p: start.p,
            v: start.v,
            a: start.a,
            j: start.j,
        };
        let segment = plan_segment_from(&state, p2, v2, &limits, limits::shape(shape)?)?;
        // SAFETY: checked non-NULL and aligned just above.
        unsafe { out.write(handle::into_handle(segment)) };
        Ok(())
    })
}

/// `jp_segment_plan_from` ending exactly at `duration` seconds (design §9):
/// the same request stretched by a lower cruise speed between the ramps
/// (never by scaling time, so the start state is kept), or, where the shape
/// cannot end then (a blocked interval), at the next duration it can end
/// at; `*moved` (if not NULL) is then 1, else 0. A `duration` below the
/// shortest the request can take is `JP_DURATION_BELOW_MINIMUM` (the
/// message names `duration` and the minimum).
///
/// # Safety
/// As `jp_segment_plan`; `moved` is NULL or valid for a write of one `int`.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the C signature mirrors the core's
pub unsafe extern "C" fn jp_segment_plan_timed(
    start: jp_state,
    p2: f64,
    v2: f64,
    limits: jp_limits,
    shape: i32,
    duration: f64,
    out: *mut *mut jp_segment,
    moved: *mut c_int,
    msg: *mut c_char,
    msg_len: usize,
) -> jp_error {
    guard(msg, msg_len, || {
        // SAFETY: `out` is NULL or writable (contract); NULL is refused.
        unsafe { write_out(out, "out is NULL", core::ptr::null_mut()) }?;
        let limits = limits.to_core()?;
        let state = jerkplan::State {
            p: start.p,
            v: start.v,
            a: start.a,
            j: start.j,
        };
        let segment =
            jerkplan::plan_segment_timed(&state, p2, v2, &limits, limits::shape(shape)?, duration)?;
        if !moved.is_null() {
            let flag = c_int::from(segment.duration_moved());
            // SAFETY: non-NULL, so writable (contract); alignment checked.
            unsafe { write_out(moved, "moved is misaligned", flag) }?;
        }
        // SAFETY: checked non-NULL and aligned just above.
        unsafe { out.write(handle::into_handle(segment)) };
        Ok(())
    })
}

/// Frees a segment. NULL is ignored, and so is a handle of another kind.
///
/// # Safety
/// `segment` is NULL or a handle from `jp_segment_plan` not yet freed; it
/// is not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn jp_segment_free(segment: *mut jp_segment) {
    let _ = guard_status(|| {
        // SAFETY: forwarded contract.
        unsafe { handle::free::<Segment>(segment) };
        Ok(())
    });
}

/// The segment behind a handle, for the accessors.
///
/// # Safety
/// As [`handle::borrow`].
unsafe fn get<'a>(segment: *const jp_segment) -> Result<&'a Segment, Failure> {
    // SAFETY: forwarded contract.
    unsafe { handle::borrow::<Segment>(segment) }
}

/// The segment's duration, in `*duration`.
///
/// # Safety
/// `segment` is NULL or a live handle; `duration` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_segment_duration(
    segment: *const jp_segment,
    duration: *mut f64,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { write_out(duration, "duration is NULL", get(segment)?.duration()) }
    })
}

/// The state at time `t` from the segment's start, in `*state`. Outside
/// `[0, duration]` the time is clamped (at rest at the ends, zero
/// acceleration and jerk); a NaN time is taken as 0.
///
/// # Safety
/// `segment` is NULL or a live handle; `state` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_segment_at(
    segment: *const jp_segment,
    t: f64,
    state: *mut jp_state,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let s = unsafe { get(segment) }?.at(t);
        let value = jp_state {
            p: s.p,
            v: s.v,
            a: s.a,
            j: s.j,
        };
        // SAFETY: forwarded contract.
        unsafe { write_out(state, "state is NULL", value) }
    })
}

/// The control points `(t, p, v, a)`, 2 to 8 of them; the first and the
/// last are the way points exactly.
///
/// `*n` is always set to the number of control points. `buf == NULL` with
/// `cap == 0` only asks for that number (`JP_OK`); `cap < *n` is
/// `JP_BUFFER_TOO_SMALL` and writes nothing. A buffer of 8 always suffices.
///
/// # Safety
/// `segment` is NULL or a live handle; `buf` is NULL or valid for writes of
/// `cap` elements; `n` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_segment_control_points(
    segment: *const jp_segment,
    buf: *mut jp_control_point,
    cap: usize,
    n: *mut usize,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let points = unsafe { get(segment) }?.control_points();
        let elements = points.iter().map(|c| jp_control_point {
            t: c.t,
            p: c.p,
            v: c.v,
            a: c.a,
        });
        // SAFETY: forwarded contract.
        unsafe { fill_array(buf, cap, n, points.len(), elements) }
    })
}

/// Set-points every `period` (finite, > 0), by the core's one sampling
/// rule: `t = k·period` for every `k·period < T − ε·period` (`ε` = 1e-9,
/// `SAMPLE_END_RELATIVE`), then `t = T` last; so `period = T/10` gives 11
/// samples. Times are a tick count times `period`, never a running sum.
///
/// `*n` is always set to the number of samples (or `SIZE_MAX` with
/// `JP_TOO_MANY_SAMPLES` when it does not fit in memory). `buf == NULL`
/// with `cap == 0` only asks for that number (`JP_OK`); `cap < *n` is
/// `JP_BUFFER_TOO_SMALL` and writes nothing. A bad `period` is
/// `JP_NOT_FINITE` or `JP_NOT_POSITIVE`, with `*n` untouched.
///
/// # Safety
/// `segment` is NULL or a live handle; `buf` is NULL or valid for writes of
/// `cap` elements; `n` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_segment_sample(
    segment: *const jp_segment,
    period: f64,
    buf: *mut jp_sample,
    cap: usize,
    n: *mut usize,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let segment = unsafe { get(segment) }?;
        // SAFETY: forwarded contract.
        let count = unsafe { count_that_fits::<jp_sample>(segment.duration(), period, 1, n) }?;
        let elements = segment.samples(period)?.map(|s| jp_sample {
            t: s.t,
            p: s.state.p,
            v: s.state.v,
            a: s.state.a,
            j: s.state.j,
        });
        // SAFETY: forwarded contract.
        unsafe { fill_array(buf, cap, n, count, elements) }
    })
}

/// The core's sample count for `duration` at `period`, refused (with
/// `*n = SIZE_MAX`) when `per_sample` elements of `T` each could not be
/// one array in memory.
///
/// # Safety
/// `n` is NULL or writable.
pub(crate) unsafe fn count_that_fits<T>(
    duration: f64,
    period: f64,
    per_sample: usize,
    n: *mut usize,
) -> Result<usize, Failure> {
    let bytes = core::mem::size_of::<T>().saturating_mul(per_sample).max(1);
    let cap = (isize::MAX as usize / bytes) as u64;
    match sampling::checked_sample_count(duration, period, cap) {
        Ok(c) => usize::try_from(c).map_err(|_| Failure::Core(Error::OutOfRange)),
        Err(e @ Error::TooManySamples { .. }) => {
            // SAFETY: forwarded contract.
            unsafe { write_out(n, "n (the element count) is NULL", usize::MAX) }?;
            Err(e.into())
        }
        Err(e) => Err(e.into()),
    }
}
