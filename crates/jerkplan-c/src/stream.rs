//! The streaming (online) planner (thesis ch. 2; the core's
//! `jerkplan::stream`): way points pushed while the arm moves, one
//! set-point per period out.
//!
//! The core plans into storage the caller provides. Here the library is the
//! caller: the core's [`HeapBuffers`] holds both windows on the heap, sized
//! once by `jp_stream_new` (or `jp_stream_new_oriented`, which adds a
//! quaternion and a rotation slot per way point) from the runtime `dim` and
//! `capacity`, and owned by the handle. Nothing else allocates: a push
//! re-plans inside the windows, and `jp_stream_next` (the real-time call)
//! and `jp_stream_orientation` only evaluate.
//!
//! Unlike `jp_segment` and `jp_path`, a `jp_stream` changes with every
//! call: one handle must not be used from two threads at once (it may move
//! between threads).

use core::ffi::c_char;

use jerkplan::storage::{HeapBuffers, StreamSizes};
use jerkplan::stream::{LateReason, PushOutcome, Status, Stream, StreamLimits, MAX_STREAM_AXES};
use jerkplan::{Error, Field, Shape};

use crate::boundary::{
    guard, guard_status, input, input_ref, optional_out, optional_output, output, write_out,
    Failure,
};
use crate::error::jp_error;
use crate::handle::{self, HandleKind};
use crate::limits::{self, jp_limits};
use crate::path::{jp_path_limits, piece_kind};

/// A streaming planner. Created by `jp_stream_new`, freed by
/// `jp_stream_free`; owns its way-point windows. Not thread-safe: use one
/// handle from one thread at a time.
pub struct jp_stream {
    _opaque: [u8; 0],
}

/// What `jp_stream_push` did with a way point (written as an `int32_t`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum jp_push_outcome {
    /// The previous last way point is now blended (or passed) on the way to
    /// the new one.
    JP_PUSH_BLENDED = 0,
    /// The arm was at rest: a new motion starts from where it is.
    JP_PUSH_FROM_REST = 1,
    /// Too late to blend: the arm is already in its last deceleration into
    /// the previous way point; it stops there, then goes on.
    JP_PUSH_STOPS_AT_PREVIOUS_DECELERATING = 2,
    /// Too late to blend: from the arm's speed the blend the new way point
    /// asks for cannot be reached; it stops at the previous way point, then
    /// goes on.
    JP_PUSH_STOPS_AT_PREVIOUS_CANNOT_REACH_BLEND = 3,
    /// Not late, but the arm stops at the previous way point as the path is
    /// planned: a reversal, a tightness or speed of 0 there, or a rotation
    /// the translation stops for.
    JP_PUSH_STOPS_AT_PREVIOUS = 4,
}

/// What a stream is doing (written as an `int32_t`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum jp_motion_status {
    /// At rest at the last way point; nothing left to do.
    JP_MOTION_DONE = 0,
    /// Following the path.
    JP_MOTION_MOVING = 1,
    /// Following a `jp_stream_stop` to rest.
    JP_MOTION_STOPPING = 2,
}

/// `jp_setpoint.piece_kind` at rest: no piece holds the set-point.
pub const JP_NO_PIECE: i32 = -1;

/// What `jp_stream_next` returns besides the state it writes.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct jp_setpoint {
    /// Time of the set-point: `k·period` for the k-th call since
    /// `jp_stream_new` (a tick count times the period, no drift).
    pub t: f64,
    /// The stream's state at `t`, a `jp_motion_status`.
    pub status: i32,
    /// The piece of the active path holding `t`: a `jp_piece_kind`, or
    /// `JP_NO_PIECE` at rest.
    pub piece_kind: i32,
    /// The way point that piece belongs to (a blend's corner, a line's
    /// start), counted in the active plan: every re-plan numbers from 0, its
    /// start point. 0 at rest.
    pub piece_waypoint: usize,
}

impl HandleKind for Stream<HeapBuffers> {
    type Opaque = jp_stream;
    const TAG: u64 = u64::from_le_bytes(*b"jpstream");
}

/// The stream behind a handle, for reading.
///
/// # Safety
/// As [`handle::borrow`].
unsafe fn get<'a>(s: *const jp_stream) -> Result<&'a Stream<HeapBuffers>, Failure> {
    // SAFETY: forwarded contract.
    unsafe { handle::borrow::<Stream<HeapBuffers>>(s) }
}

/// The stream behind a handle, for a call that changes it.
///
/// # Safety
/// As [`handle::borrow_mut`].
unsafe fn get_mut<'a>(s: *mut jp_stream) -> Result<&'a mut Stream<HeapBuffers>, Failure> {
    // SAFETY: forwarded contract.
    unsafe { handle::borrow_mut::<Stream<HeapBuffers>>(s) }
}

/// The C number of a core status (named `JP_MOTION_` + `Status::name()`).
pub(crate) fn state(s: Status) -> jp_motion_status {
    match s {
        Status::Done => jp_motion_status::JP_MOTION_DONE,
        Status::Moving => jp_motion_status::JP_MOTION_MOVING,
        Status::Stopping => jp_motion_status::JP_MOTION_STOPPING,
    }
}

/// The C number of a push outcome (named `JP_PUSH_` + `PushOutcome::name()`).
pub(crate) fn outcome(o: PushOutcome) -> jp_push_outcome {
    match o {
        PushOutcome::Blended => jp_push_outcome::JP_PUSH_BLENDED,
        PushOutcome::FromRest => jp_push_outcome::JP_PUSH_FROM_REST,
        PushOutcome::StopsAtPrevious(LateReason::Decelerating) => {
            jp_push_outcome::JP_PUSH_STOPS_AT_PREVIOUS_DECELERATING
        }
        PushOutcome::StopsAtPrevious(LateReason::CannotReachBlend) => {
            jp_push_outcome::JP_PUSH_STOPS_AT_PREVIOUS_CANNOT_REACH_BLEND
        }
        PushOutcome::Stops => jp_push_outcome::JP_PUSH_STOPS_AT_PREVIOUS,
    }
}

/// A stream at rest at `start` (`dim` coordinates), emitting one set-point
/// per `period` through `jp_stream_next`.
///
/// - `dim`: 1 to 16 (`JP_WRONG_LENGTH` otherwise).
/// - `capacity`: way points per window, the re-plan's start point
///   included (≥ 2): at most `capacity − 1` way points ahead of the arm are
///   known at once; a push beyond that is `JP_WINDOW_FULL`. A push re-plans
///   over the window, so its work grows with `capacity`.
/// - `limits`: in norm or per axis (`jp_path_limits`; per-axis arrays of
///   `dim` values).
/// - `period` > 0; `shape`: a `jp_shape`; `tightness` ≥ 0: the
///   blend size of way points pushed without one.
///
/// The library allocates both windows here, once; no later call allocates.
/// On success `*out` is a new handle (free it with `jp_stream_free`) and
/// `msg` holds an empty string; on failure `*out` is NULL and `msg` says
/// why (at most `msg_len` bytes, NUL-terminated; `msg` may be NULL).
///
/// # Safety
/// `limits` is NULL or points to a valid struct whose per-axis arrays (when
/// used) have `dim` elements; `start` is NULL or valid for reads of `dim`
/// doubles; `out` is NULL or writable; `msg` is NULL or valid for writes of
/// `msg_len` bytes.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the C signature mirrors the core's
pub unsafe extern "C" fn jp_stream_new(
    dim: usize,
    capacity: usize,
    limits: *const jp_path_limits,
    period: f64,
    shape: i32,
    tightness: f64,
    start: *const f64,
    out: *mut *mut jp_stream,
    msg: *mut c_char,
    msg_len: usize,
) -> jp_error {
    guard(msg, msg_len, || {
        // SAFETY: forwarded contract.
        unsafe {
            new_stream(
                dim,
                capacity,
                limits,
                shape,
                start,
                false,
                out,
                |b, l, shape, x| Stream::new(b, l, period, shape, tightness, x),
            )
        }
    })
}

/// `jp_stream_new` for an arm that is already moving (issue 8): the first
/// set-point is `start` with velocity `start_velocity` and acceleration
/// `start_acceleration` (`dim` doubles each), and p, v, a stay continuous
/// from there. Until a way point is pushed, the arm makes the quickest stop
/// along the line of its velocity (of its acceleration if the velocity is
/// zero); the end of that stop is the motion's first way point, which a
/// push blends, passes or reverses at. Where that line rule cannot apply
/// (an acceleration across the velocity, or a braking start whose stop
/// would turn back on the line) the stream first brings the arm to rest
/// with the synchronised quickest stop from (v, a) (no piece of the path:
/// `JP_NO_PIECE`), and way points pushed meanwhile start from that rest
/// point (design §11). Refused, besides `jp_stream_new`'s refusals: a NaN
/// or infinite element (`JP_NOT_FINITE_AT`). All zeros: as
/// `jp_stream_new`.
///
/// # Safety
/// As `jp_stream_new`; `start_velocity` and `start_acceleration` are NULL
/// or valid for reads of `dim` doubles.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the C signature mirrors the core's
pub unsafe extern "C" fn jp_stream_new_moving(
    dim: usize,
    capacity: usize,
    limits: *const jp_path_limits,
    period: f64,
    shape: i32,
    tightness: f64,
    start: *const f64,
    start_velocity: *const f64,
    start_acceleration: *const f64,
    out: *mut *mut jp_stream,
    msg: *mut c_char,
    msg_len: usize,
) -> jp_error {
    guard(msg, msg_len, || {
        // SAFETY: `out` is NULL or writable (contract); NULL is refused.
        unsafe { write_out(out, "out is NULL", core::ptr::null_mut()) }?;
        // The dimension is checked before anything of `dim` elements is
        // read (`new_stream` checks it again, with the allocation).
        StreamSizes::new(dim, capacity, false)?;
        // SAFETY: forwarded contract: both have dim elements.
        let v = unsafe { input(start_velocity, dim, "start_velocity is NULL") }?;
        // SAFETY: as above.
        let a = unsafe { input(start_acceleration, dim, "start_acceleration is NULL") }?;
        // SAFETY: forwarded contract.
        unsafe {
            new_stream(
                dim,
                capacity,
                limits,
                shape,
                start,
                false,
                out,
                |b, l, shape, x| Stream::new_moving(b, l, period, shape, tightness, x, v, a),
            )
        }
    })
}

/// `jp_stream_new` with orientations (design §5): the stream starts at rest
/// at `start` in the orientation `start_orientation`, a quaternion `(w, x, y, z)` of
/// 4 doubles (need not be normalised; finite and not zero), and its
/// rotations obey `angular_limits` (on the norms of the angular velocity,
/// acceleration and jerk, radians). Way points are then pushed with
/// `jp_stream_push_oriented` (`jp_stream_push` is `JP_WRONG_LENGTH`), and
/// `jp_stream_orientation` gives the orientation of the last set-point.
///
/// The other arguments, the allocation (here: also a quaternion and a
/// rotation slot per way point, once) and `out`, `msg` as for
/// `jp_stream_new`. A NaN or infinite `start_orientation` is
/// `JP_NOT_FINITE`, a zero one `JP_NOT_POSITIVE`.
///
/// # Safety
/// As `jp_stream_new`; `angular_limits` is NULL or points to a valid
/// struct; `start_orientation` is NULL or valid for reads of 4 doubles.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the C signature mirrors the core's
pub unsafe extern "C" fn jp_stream_new_oriented(
    dim: usize,
    capacity: usize,
    limits: *const jp_path_limits,
    angular_limits: *const jp_limits,
    period: f64,
    shape: i32,
    tightness: f64,
    start: *const f64,
    start_orientation: *const f64,
    out: *mut *mut jp_stream,
    msg: *mut c_char,
    msg_len: usize,
) -> jp_error {
    guard(msg, msg_len, || {
        // SAFETY: `out` is NULL or writable (contract); NULL is refused.
        unsafe { write_out(out, "out is NULL", core::ptr::null_mut()) }?;
        // SAFETY: forwarded contract.
        let angular = unsafe { input_ref(angular_limits, "angular_limits is NULL") }?;
        // SAFETY: forwarded contract: `start_orientation` has 4 elements.
        let start_q = unsafe { quaternion(start_orientation, "start_orientation is NULL") }?;
        let angular = angular.to_core_angular()?;
        // SAFETY: forwarded contract.
        unsafe {
            new_stream(
                dim,
                capacity,
                limits,
                shape,
                start,
                true,
                out,
                |b, l, shape, x| {
                    Stream::new_oriented(b, l, angular, period, shape, tightness, x, &start_q)
                },
            )
        }
    })
}

/// `jp_stream_new_moving` with orientations (issue 8): a take-over of an
/// arm whose translation is moving (`start_velocity`, `start_acceleration`,
/// `dim` doubles each, as `jp_stream_new_moving`) and whose orientation
/// `start_orientation` (4 doubles, as `jp_stream_new_oriented`) may be
/// rotating (`start_angular_velocity`, `start_angular_acceleration`: 3
/// doubles each, world frame, as `jp_stream_orientation` gives them; zeros
/// for an orientation at rest, which then stays so until a pushed way
/// point's rotation starts). A rotating arm is first brought to rest,
/// rotation and translation together (design §11, "A rotating arm"), and
/// pushes meanwhile are planned from there. Refusals: those of both, and
/// `JP_NOT_FINITE` naming `start_angular_velocity` or
/// `start_angular_acceleration`.
///
/// # Safety
/// As `jp_stream_new_oriented`; `start_velocity` and `start_acceleration`
/// are NULL or valid for reads of `dim` doubles, `start_angular_velocity`
/// and `start_angular_acceleration` NULL or valid for reads of 3.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the C signature mirrors the core's
pub unsafe extern "C" fn jp_stream_new_moving_oriented(
    dim: usize,
    capacity: usize,
    limits: *const jp_path_limits,
    angular_limits: *const jp_limits,
    period: f64,
    shape: i32,
    tightness: f64,
    start: *const f64,
    start_orientation: *const f64,
    start_velocity: *const f64,
    start_acceleration: *const f64,
    start_angular_velocity: *const f64,
    start_angular_acceleration: *const f64,
    out: *mut *mut jp_stream,
    msg: *mut c_char,
    msg_len: usize,
) -> jp_error {
    guard(msg, msg_len, || {
        // SAFETY: `out` is NULL or writable (contract); NULL is refused.
        unsafe { write_out(out, "out is NULL", core::ptr::null_mut()) }?;
        // The dimension is checked before anything of `dim` elements is
        // read (`new_stream` checks it again, with the allocation).
        StreamSizes::new(dim, capacity, true)?;
        // SAFETY: forwarded contract: 3 elements each.
        let w0 = unsafe { vector3(start_angular_velocity, "start_angular_velocity is NULL") }?;
        // SAFETY: as above.
        let dw0 = unsafe {
            vector3(
                start_angular_acceleration,
                "start_angular_acceleration is NULL",
            )
        }?;
        // SAFETY: forwarded contract.
        let angular = unsafe { input_ref(angular_limits, "angular_limits is NULL") }?;
        // SAFETY: forwarded contract: `start_orientation` has 4 elements.
        let start_q = unsafe { quaternion(start_orientation, "start_orientation is NULL") }?;
        let angular = angular.to_core_angular()?;
        // SAFETY: forwarded contract: both have dim elements.
        let v = unsafe { input(start_velocity, dim, "start_velocity is NULL") }?;
        // SAFETY: as above.
        let a = unsafe { input(start_acceleration, dim, "start_acceleration is NULL") }?;
        // SAFETY: forwarded contract.
        unsafe {
            new_stream(
                dim,
                capacity,
                limits,
                shape,
                start,
                true,
                out,
                |b, l, shape, x| {
                    Stream::new_moving_oriented(
                        b, l, angular, period, shape, tightness, x, &start_q, v, a, &w0, &dw0,
                    )
                },
            )
        }
    })
}

/// A caller's 3-vector, copied.
///
/// # Safety
/// `x` is NULL or valid for reads of 3 doubles.
unsafe fn vector3(x: *const f64, what: &'static str) -> Result<[f64; 3], Failure> {
    // SAFETY: forwarded contract.
    let x = unsafe { input(x, 3, what) }?;
    let mut out = [0.0; 3];
    out.copy_from_slice(x);
    Ok(out)
}

/// A caller's quaternion `(w, x, y, z)`, copied.
///
/// # Safety
/// `q` is NULL or valid for reads of 4 doubles.
unsafe fn quaternion(q: *const f64, what: &'static str) -> Result<[f64; 4], Failure> {
    // SAFETY: forwarded contract.
    let q = unsafe { input(q, 4, what) }?;
    let mut out = [0.0; 4];
    out.copy_from_slice(q);
    Ok(out)
}

/// The body shared by `jp_stream_new` and `jp_stream_new_oriented`:
/// clears `*out`, checks the dimension before allocating, converts the
/// limits and the shape, reads `start`, allocates the storage (with
/// orientation storage when `oriented`) and lets `make` build the core
/// stream.
///
/// # Safety
/// As `jp_stream_new`.
#[allow(clippy::too_many_arguments)] // the common arguments of both exports
unsafe fn new_stream(
    dim: usize,
    capacity: usize,
    limits: *const jp_path_limits,
    shape: i32,
    start: *const f64,
    oriented: bool,
    out: *mut *mut jp_stream,
    make: impl FnOnce(HeapBuffers, StreamLimits, Shape, &[f64]) -> Result<Stream<HeapBuffers>, Error>,
) -> Result<(), Failure> {
    // SAFETY: `out` is NULL or writable (contract); NULL is refused.
    unsafe { write_out(out, "out is NULL", core::ptr::null_mut()) }?;
    // The core sizes the storage (dimension and capacity checked once, in
    // `StreamSizes::new`) before anything of `dim` elements is read.
    let buffers = HeapBuffers::new(dim, capacity, oriented)?;
    // SAFETY: forwarded contract.
    let limits = unsafe { stream_limits(limits, dim) }?;
    let shape = limits::shape(shape)?;
    // SAFETY: forwarded contract: `start` has dim elements.
    let start = unsafe { input(start, dim, "start is NULL") }?;
    let stream = make(buffers, limits, shape, start)?;
    let h = handle::into_handle(stream);
    // SAFETY: `out` checked non-NULL and aligned above.
    unsafe { out.write(h) };
    Ok(())
}

/// The core's stream limits from a C `jp_path_limits` of `dim` axes.
///
/// # Safety
/// `limits` is NULL or points to a valid struct whose per-axis arrays
/// (when used) have `dim` elements.
unsafe fn stream_limits(
    limits: *const jp_path_limits,
    dim: usize,
) -> Result<StreamLimits, Failure> {
    // SAFETY: forwarded contract.
    let limits = unsafe { input_ref(limits, "limits is NULL") }?;
    Ok(match limits.kind {
        0 => StreamLimits::Norm(limits.norm.to_core()?),
        1 => {
            let (v, a, j) = (
                limits.axis_max_velocity,
                limits.axis_max_acceleration,
                limits.axis_max_jerk,
            );
            // SAFETY: forwarded contract: each per-axis array has dim
            // elements.
            let v = unsafe { input(v, dim, "limits->axis_max_velocity is NULL") }?;
            // SAFETY: as above.
            let a = unsafe { input(a, dim, "limits->axis_max_acceleration is NULL") }?;
            // SAFETY: as above.
            let j = unsafe { input(j, dim, "limits->axis_max_jerk is NULL") }?;
            StreamLimits::per_axis(v, a, j)?
        }
        k => {
            return Err(Failure::InvalidValue(
                "limits->kind must be a jp_limits_kind (0 or 1)",
                i64::from(k),
            ))
        }
    })
}

/// Frees a stream. NULL is ignored, and so is a handle of another kind.
///
/// # Safety
/// `s` is NULL or a handle from `jp_stream_new` not yet freed; it is not
/// used afterwards.
#[no_mangle]
pub unsafe extern "C" fn jp_stream_free(s: *mut jp_stream) {
    let _ = guard_status(|| {
        // SAFETY: forwarded contract.
        unsafe { handle::free::<Stream<HeapBuffers>>(s) };
        Ok(())
    });
}

/// Adds a way point (`dim` coordinates, the stream's dimension) at the end
/// of the motion; the part not yet executed is re-planned from the next
/// zero-acceleration instant.
///
/// - `speed`: the requested speed through it (absolute, ≥ 0; `INFINITY` or
///   NaN: as fast as allowed).
/// - `tightness`: its blend size (≥ 0; NaN: the stream's default).
/// - `outcome`: NULL, or where the `jp_push_outcome` goes.
///
/// Refused, with nothing changed: `JP_WINDOW_FULL` when `capacity − 1` way
/// points are already ahead of the arm (push again once it has passed
/// one), `JP_STOPPING` while a `jp_stream_stop` is under way, and bad
/// input (`JP_WRONG_LENGTH`, `JP_NOT_FINITE_AT`, `JP_NOT_POSITIVE`,
/// `JP_REPEATS_PREVIOUS`, ...; the message names the argument). A stream
/// from `jp_stream_new_oriented` takes `jp_stream_push_oriented`: here it
/// is `JP_WRONG_LENGTH` (no orientation given). `msg` as for
/// `jp_stream_new`.
///
/// # Safety
/// `s` is NULL or a live handle not in use by another thread; `point` is
/// NULL or valid for reads of `dim` doubles; `outcome` is NULL or writable;
/// `msg` is NULL or valid for writes of `msg_len` bytes.
#[no_mangle]
pub unsafe extern "C" fn jp_stream_push(
    s: *mut jp_stream,
    point: *const f64,
    dim: usize,
    speed: f64,
    tightness: f64,
    outcome: *mut i32,
    msg: *mut c_char,
    msg_len: usize,
) -> jp_error {
    guard(msg, msg_len, || {
        // SAFETY: forwarded contract.
        let stream = unsafe { get_mut(s) }?;
        // SAFETY: forwarded contract: `point` has dim elements (the core
        // checks dim against the stream's).
        let point = unsafe { input(point, dim, "point is NULL") }?;
        let outcome = optional_out(outcome)?;
        let speed = (!speed.is_nan()).then_some(speed);
        let tightness = (!tightness.is_nan()).then_some(tightness);
        let done = self::outcome(stream.push(point, speed, tightness)?);
        if let Some(ptr) = outcome {
            // SAFETY: non-NULL and aligned (checked), writable (contract).
            unsafe { ptr.write(done as i32) };
        }
        Ok(())
    })
}

/// `jp_stream_push` for a stream from `jp_stream_new_oriented`, with the
/// `orientation` to reach at the way point: a quaternion `(w, x, y, z)`
/// of 4 doubles (need not be normalised). The rotation toward it starts
/// when the arm passes the previous way point and ends when it passes this
/// one; a rotation in progress is never changed by a re-plan (so a push
/// may make the arm stop at the previous way point:
/// `JP_PUSH_STOPS_AT_PREVIOUS_CANNOT_REACH_BLEND`).
///
/// Refused, with nothing changed, as `jp_stream_push`, and also: a NaN or
/// infinite `orientation` (`JP_NOT_FINITE`), a zero one
/// (`JP_NOT_POSITIVE`), `orientation` NULL (`JP_NULL_POINTER`), a stream
/// without orientations
/// (`JP_WRONG_LENGTH`).
///
/// # Safety
/// As `jp_stream_push`; `orientation` is NULL or valid for reads of 4
/// doubles.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the C signature mirrors the core's
pub unsafe extern "C" fn jp_stream_push_oriented(
    s: *mut jp_stream,
    point: *const f64,
    dim: usize,
    orientation: *const f64,
    speed: f64,
    tightness: f64,
    outcome: *mut i32,
    msg: *mut c_char,
    msg_len: usize,
) -> jp_error {
    guard(msg, msg_len, || {
        // SAFETY: forwarded contract.
        let stream = unsafe { get_mut(s) }?;
        // SAFETY: forwarded contract: `point` has dim elements (the core
        // checks dim against the stream's).
        let point = unsafe { input(point, dim, "point is NULL") }?;
        // SAFETY: forwarded contract: `orientation` has 4 elements.
        let q = unsafe { quaternion(orientation, "orientation is NULL") }?;
        let outcome = optional_out(outcome)?;
        let speed = (!speed.is_nan()).then_some(speed);
        let tightness = (!tightness.is_nan()).then_some(tightness);
        let done = self::outcome(stream.push_oriented(point, &q, speed, tightness)?);
        if let Some(ptr) = outcome {
            // SAFETY: non-NULL and aligned (checked), writable (contract).
            unsafe { ptr.write(done as i32) };
        }
        Ok(())
    })
}

/// The orientation of the last set-point (`jp_stream_next`; before the
/// first call, the start orientation at rest): the unit quaternion `(w, x,
/// y, z)` in `q[4]`, the angular velocity, acceleration and jerk (world
/// frame, radians) in `w[3]`, `dw[3]`, `ddw[3]`. Any output may be NULL
/// (not wanted). `JP_INVALID_ARGUMENT` for a stream created without
/// orientations (`jp_stream_new`); nothing is written then.
///
/// Real-time like `jp_stream_next`: no allocation, no lock; it does not
/// advance the stream.
///
/// # Safety
/// `s` is NULL or a live handle not being changed by another thread; `q`
/// is NULL or valid for writes of 4 doubles, each of `w`, `dw`, `ddw` NULL
/// or valid for writes of 3.
#[no_mangle]
pub unsafe extern "C" fn jp_stream_orientation(
    s: *const jp_stream,
    q: *mut f64,
    w: *mut f64,
    dw: *mut f64,
    ddw: *mut f64,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let state = unsafe { get(s) }?.orientation().ok_or(Failure::Binding(
            jp_error::JP_INVALID_ARGUMENT,
            "the stream was created without orientations (jp_stream_new)",
        ))?;
        // SAFETY: forwarded contracts (4, 3, 3, 3 doubles).
        let outputs = unsafe {
            [
                (optional_output(q, 4)?, &state.q[..]),
                (optional_output(w, 3)?, &state.w[..]),
                (optional_output(dw, 3)?, &state.dw[..]),
                (optional_output(ddw, 3)?, &state.ddw[..]),
            ]
        };
        for (out, value) in outputs {
            if !out.is_empty() {
                out.copy_from_slice(value);
            }
        }
        Ok(())
    })
}

/// The set-point of the next tick: position, velocity, acceleration and
/// jerk, `dim` values each (`dim` must be the stream's, else
/// `JP_WRONG_LENGTH`), and in `*out` its time, state and piece. Any of
/// `p`, `v`, `a`, `j`, `out` may be NULL (not wanted). Call it once per
/// period: every call advances the stream's clock by one tick.
///
/// The real-time call: bounded work, no allocation, no lock.
///
/// # Safety
/// `s` is NULL or a live handle not in use by another thread; each of `p`,
/// `v`, `a`, `j` is NULL or valid for writes of `dim` doubles; `out` is
/// NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_stream_next(
    s: *mut jp_stream,
    p: *mut f64,
    v: *mut f64,
    a: *mut f64,
    j: *mut f64,
    dim: usize,
    out: *mut jp_setpoint,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let stream = unsafe { get_mut(s) }?;
        let own = stream.dim();
        // SAFETY: forwarded contracts (dim doubles each; `out` one struct).
        unsafe {
            next_into(own, [p, v, a, j], dim, out, |[p, v, a, j]| {
                let set = stream.next(p, v, a, j);
                let (piece_kind, piece_waypoint) = match set.piece {
                    Some(q) => (piece_kind(q.kind) as i32, q.waypoint),
                    None => (JP_NO_PIECE, 0),
                };
                jp_setpoint {
                    t: set.t,
                    status: state(set.status) as i32,
                    piece_kind,
                    piece_waypoint,
                }
            })
        }
    })
}

/// The body of `jp_stream_next`, `jp_through_stream_next` and
/// `jp_tube_stream_next`: `dim`
/// checked against the stream's `own`, the caller's arrays (a NULL one
/// replaced by scratch on the stack: the core writes every axis), one
/// `step` of the stream, and its set-point into `*out` (NULL: not wanted).
///
/// # Safety
/// Each of `p`, `v`, `a`, `j` is NULL or valid for writes of `dim`
/// doubles; `out` is NULL or writable.
pub(crate) unsafe fn next_into(
    own: usize,
    [p, v, a, j]: [*mut f64; 4],
    dim: usize,
    out: *mut jp_setpoint,
    step: impl FnOnce([&mut [f64]; 4]) -> jp_setpoint,
) -> Result<(), Failure> {
    if dim != own {
        return Err(Error::WrongLength {
            field: Field::Dimension,
            expected: own,
            actual: dim,
        }
        .into());
    }
    let out = optional_out(out)?;
    // SAFETY: forwarded contracts (dim doubles each).
    let (p, v, a, j) = unsafe {
        (
            optional_output(p, dim)?,
            optional_output(v, dim)?,
            optional_output(a, dim)?,
            optional_output(j, dim)?,
        )
    };
    let mut scratch = [[0.0; MAX_STREAM_AXES]; 4];
    let [sp, sv, sa, sj] = &mut scratch;
    let value = step([
        or_scratch(p, sp),
        or_scratch(v, sv),
        or_scratch(a, sa),
        or_scratch(j, sj),
    ]);
    if let Some(ptr) = out {
        // SAFETY: non-NULL and aligned (checked), writable (contract).
        unsafe { ptr.write(value) };
    }
    Ok(())
}

/// `out` if the caller wants it, else the spare buffer.
fn or_scratch<'a>(out: &'a mut [f64], spare: &'a mut [f64]) -> &'a mut [f64] {
    if out.is_empty() {
        spare
    } else {
        out
    }
}

/// The quickest jerk-bounded stop along the current path: from the next
/// tick when it is on a line piece (braking from the arm's speed and
/// acceleration there), else from the next zero-acceleration instant (a
/// blend is finished first); the limits hold through it (design §7). The
/// way points beyond the stop are discarded; their number goes to
/// `*discarded` (NULL: not wanted). Pushes are refused (`JP_STOPPING`)
/// until the arm is at rest; stopping a stream at rest or already stopping
/// does nothing (0 discarded).
///
/// # Safety
/// `s` is NULL or a live handle not in use by another thread; `discarded`
/// is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_stream_stop(s: *mut jp_stream, discarded: *mut usize) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let stream = unsafe { get_mut(s) }?;
        let discarded = optional_out(discarded)?;
        let n = stream.stop()?;
        if let Some(ptr) = discarded {
            // SAFETY: non-NULL and aligned (checked), writable (contract).
            unsafe { ptr.write(n) };
        }
        Ok(())
    })
}

/// What the stream is doing at the time of its next set-point, a
/// `jp_motion_status`, in `*state`.
///
/// # Safety
/// `s` is NULL or a live handle not being changed by another thread;
/// `state` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_stream_status(s: *const jp_stream, state: *mut i32) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { write_out(state, "state is NULL", self::state(get(s)?.status()) as i32) }
    })
}

/// Time left until the end of the known motion (0 at rest), from the next
/// set-point's time, in `*t`.
///
/// # Safety
/// `s` is NULL or a live handle not being changed by another thread; `t`
/// is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_stream_time_to_end(s: *const jp_stream, t: *mut f64) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { write_out(t, "t is NULL", get(s)?.time_to_end()) }
    })
}

/// Way points of the known motion not yet passed, in `*n` (a blended way
/// point counts as passed at the middle of its blend).
///
/// # Safety
/// `s` is NULL or a live handle not in use by another thread; `n` is NULL
/// or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_stream_queued(s: *const jp_stream, n: *mut usize) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { write_out(n, "n is NULL", get(s)?.queued()) }
    })
}

/// What is proven of the velocity norm of a take-over's stop first
/// (`jp_stream_new_moving` under norm limits, where the stream first
/// stops the arm; design §11): `*proven` is 1, `*t_in` the time (s, from
/// the first set-point) from which `|v| ≤ vmax`, and `*peak` a bound on
/// `|v|` over the whole stop. `t_in` is 0 where the stop is within vmax
/// throughout, above 0 for a start outside the velocity limit's reach (at
/// or near vmax with a large acceleration across it), braked back inside.
/// Every other stream (at rest, a take-over on the line of its velocity,
/// per-axis limits): `*proven` is 0 and `*t_in`, `*peak` are NaN.
/// `t_in` and `peak` may be NULL (not wanted); `proven` may not.
///
/// ```c
/// /* vmax 0.1, amax 5, jmax 50; |v| = 0.1 along x, 4 across it. */
/// int32_t proven = 0;
/// double t_in = 0.0, peak = 0.0;
/// jp_stream_take_over_proof(s, &proven, &t_in, &peak);
/// /* proven == 1, t_in ≈ 0.157 s, peak ≈ 0.176 */
/// ```
///
/// # Safety
/// `s` is NULL or a live handle not being changed by another thread;
/// `proven` is NULL or writable; `t_in` and `peak` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_stream_take_over_proof(
    s: *const jp_stream,
    proven: *mut i32,
    t_in: *mut f64,
    peak: *mut f64,
) -> jp_error {
    guard_status(|| {
        // Every pointer checked before anything is written.
        let proven = output(proven, "proven is NULL")?;
        let (t_in, peak) = (optional_out(t_in)?, optional_out(peak)?);
        // SAFETY: forwarded contract.
        let proof = unsafe { get(s) }?.take_over_proof();
        let (t, bound) = proof.map_or((f64::NAN, f64::NAN), |p| (p.t_in, p.peak));
        // SAFETY: each non-NULL and aligned (checked), writable (contract).
        unsafe {
            proven.write(i32::from(proof.is_some()));
            for (ptr, value) in [(t_in, t), (peak, bound)] {
                if let Some(ptr) = ptr {
                    ptr.write(value);
                }
            }
        }
        Ok(())
    })
}

/// What is proven of a rotating take-over's angular brake
/// (`jp_stream_new_moving_oriented` with a start angular velocity or
/// acceleration; design §11, "A rotating arm"), as
/// `jp_stream_take_over_proof` of the translation: `*proven` is 1, `|ω|`
/// is within the angular `vmax` from `*t_in` on (0: throughout) and at
/// most `*peak` over the brake; `|dω|` and `|ddω|` keep the angular `amax`
/// and `jmax` throughout. Every other stream: `*proven` is 0 and `*t_in`,
/// `*peak` are NaN. `t_in` and `peak` may be NULL (not wanted); `proven`
/// may not.
///
/// # Safety
/// `s` is NULL or a live handle not being changed by another thread;
/// `proven` is NULL or writable; `t_in` and `peak` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_stream_take_over_angular_proof(
    s: *const jp_stream,
    proven: *mut i32,
    t_in: *mut f64,
    peak: *mut f64,
) -> jp_error {
    guard_status(|| {
        // Every pointer checked before anything is written.
        let proven = output(proven, "proven is NULL")?;
        let (t_in, peak) = (optional_out(t_in)?, optional_out(peak)?);
        // SAFETY: forwarded contract.
        let proof = unsafe { get(s) }?.take_over_angular_proof();
        let (t, bound) = proof.map_or((f64::NAN, f64::NAN), |p| (p.t_in, p.peak));
        // SAFETY: each non-NULL and aligned (checked), writable (contract).
        unsafe {
            proven.write(i32::from(proof.is_some()));
            for (ptr, value) in [(t_in, t), (peak, bound)] {
                if let Some(ptr) = ptr {
                    ptr.write(value);
                }
            }
        }
        Ok(())
    })
}

/// Time of the next set-point, `k·period` after `k` calls of
/// `jp_stream_next`, in `*t`.
///
/// # Safety
/// `s` is NULL or a live handle not being changed by another thread; `t`
/// is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_stream_time(s: *const jp_stream, t: *mut f64) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { write_out(t, "t is NULL", get(s)?.time()) }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::limits::{jp_limits, jp_shape};
    use crate::path::jp_limits_kind;
    use core::cell::Cell;
    use jerkplan::stream::ArrayBuffers;
    use jerkplan::{Limits, Shape};
    use std::alloc::{GlobalAlloc, Layout, System};

    /// Counts the allocations of the current thread (tests run in
    /// parallel threads; each looks at its own).
    struct Counting;
    thread_local! {
        static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
    }

    // SAFETY: forwards every call unchanged to the system allocator.
    unsafe impl GlobalAlloc for Counting {
        unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
            let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
            // SAFETY: forwarded contract.
            unsafe { System.alloc(layout) }
        }
        unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
            // SAFETY: forwarded contract.
            unsafe { System.dealloc(ptr, layout) }
        }
    }

    #[global_allocator]
    static GLOBAL: Counting = Counting;

    fn allocations() -> usize {
        ALLOCATIONS.with(Cell::get)
    }

    const PATH_5_2: [f64; 10] = [
        10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
    ];

    fn new_5_2(capacity: usize) -> *mut jp_stream {
        let limits = jp_path_limits {
            kind: jp_limits_kind::JP_LIMITS_NORM as i32,
            norm: jp_limits {
                max_velocity: 259.0,
                max_acceleration: 890.0,
                max_jerk: 8900.0,
            },
            axis_max_velocity: core::ptr::null(),
            axis_max_acceleration: core::ptr::null(),
            axis_max_jerk: core::ptr::null(),
        };
        let mut s = core::ptr::null_mut();
        // SAFETY: valid pointers of the documented lengths.
        let st = unsafe {
            jp_stream_new(
                2,
                capacity,
                &limits,
                0.001,
                0,
                10.0,
                PATH_5_2.as_ptr(),
                &mut s,
                core::ptr::null_mut(),
                0,
            )
        };
        assert_eq!(st, jp_error::JP_OK);
        s
    }

    /// The handle is the core's stream, translated: pushes arriving late
    /// (while the arm moves) give the same outcomes and bit-identical
    /// set-points as `Stream<ArrayBuffers>`.
    #[test]
    fn the_handle_is_the_core_stream() {
        let s = new_5_2(8);
        let lim = StreamLimits::Norm(Limits::new(259.0, 890.0, 8900.0).unwrap());
        let mut core_stream = Stream::new(
            ArrayBuffers::<2, 8>::new(),
            lim,
            0.001,
            Shape::Sine,
            10.0,
            &PATH_5_2[..2],
        )
        .unwrap();
        let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
        let (mut q, mut qv, mut qa, mut qj) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
        let mut next = 1;
        let mut outcomes = vec![];
        for _ in 0..100_000 {
            let mut left = 0.0;
            // SAFETY: live handle, writable output.
            let st = unsafe { jp_stream_time_to_end(s, &mut left) };
            assert_eq!(st, jp_error::JP_OK);
            assert_eq!(left, core_stream.time_to_end());
            if next < 5 && left <= 0.3 {
                let w = &PATH_5_2[2 * next..2 * next + 2];
                let mut o = -1;
                // SAFETY: live handle, 2 doubles, writable outcome.
                let st = unsafe {
                    jp_stream_push(
                        s,
                        w.as_ptr(),
                        2,
                        f64::NAN,
                        f64::NAN,
                        &mut o,
                        core::ptr::null_mut(),
                        0,
                    )
                };
                assert_eq!(st, jp_error::JP_OK);
                assert_eq!(o, outcome(core_stream.push(w, None, None).unwrap()) as i32);
                outcomes.push(o);
                next += 1;
            }
            let mut sp = jp_setpoint {
                t: -1.0,
                status: -1,
                piece_kind: -2,
                piece_waypoint: 99,
            };
            // SAFETY: live handle, 2 doubles each, writable set-point.
            let st = unsafe {
                jp_stream_next(
                    s,
                    p.as_mut_ptr(),
                    v.as_mut_ptr(),
                    a.as_mut_ptr(),
                    j.as_mut_ptr(),
                    2,
                    &mut sp,
                )
            };
            assert_eq!(st, jp_error::JP_OK);
            let core_sp = core_stream.next(&mut q, &mut qv, &mut qa, &mut qj);
            assert_eq!((p, v, a, j), (q, qv, qa, qj));
            assert_eq!(sp.t, core_sp.t);
            assert_eq!(sp.status, state(core_sp.status) as i32);
            match core_sp.piece {
                None => assert_eq!((sp.piece_kind, sp.piece_waypoint), (JP_NO_PIECE, 0)),
                Some(x) => assert_eq!(sp.piece_waypoint, x.waypoint),
            }
            if next == 5 && sp.status == jp_motion_status::JP_MOTION_DONE as i32 {
                break;
            }
        }
        assert_eq!(p, [100.0, 10.0]);
        assert_eq!(outcomes.len(), 4);
        assert_eq!(outcomes[0], jp_push_outcome::JP_PUSH_FROM_REST as i32);
        // SAFETY: live handle, freed once.
        unsafe { jp_stream_free(s) };
    }

    /// `jp_stream_next` is the real-time call: it allocates nothing, also
    /// across re-plans and with outputs left NULL.
    #[test]
    fn next_does_not_allocate() {
        let s = new_5_2(4);
        let (mut p, mut v, mut a, mut j) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
        let mut sp = jp_setpoint {
            t: 0.0,
            status: 0,
            piece_kind: 0,
            piece_waypoint: 0,
        };
        let mut ticks = 0usize;
        let mut next = 1;
        loop {
            let mut left = 0.0;
            // SAFETY: live handle, writable output.
            unsafe { jp_stream_time_to_end(s, &mut left) };
            if next < 5 && left <= 0.05 {
                let w = &PATH_5_2[2 * next..2 * next + 2];
                // SAFETY: live handle, 2 doubles; outcome and msg not wanted.
                let st = unsafe {
                    jp_stream_push(
                        s,
                        w.as_ptr(),
                        2,
                        f64::NAN,
                        f64::NAN,
                        core::ptr::null_mut(),
                        core::ptr::null_mut(),
                        0,
                    )
                };
                assert_eq!(st, jp_error::JP_OK);
                next += 1;
            }
            let before = allocations();
            // SAFETY: live handle, 2 doubles each (or NULL), writable out.
            let st = unsafe {
                if ticks % 2 == 0 {
                    jp_stream_next(
                        s,
                        p.as_mut_ptr(),
                        v.as_mut_ptr(),
                        a.as_mut_ptr(),
                        j.as_mut_ptr(),
                        2,
                        &mut sp,
                    )
                } else {
                    let null = core::ptr::null_mut();
                    jp_stream_next(s, p.as_mut_ptr(), null, null, null, 2, null.cast())
                }
            };
            assert_eq!(
                allocations(),
                before,
                "jp_stream_next allocated at tick {ticks}"
            );
            assert_eq!(st, jp_error::JP_OK);
            ticks += 1;
            if next == 5 && sp.status == jp_motion_status::JP_MOTION_DONE as i32 && ticks % 2 == 1 {
                break;
            }
            assert!(ticks < 100_000);
        }
        assert_eq!(p, [100.0, 10.0]);
        // SAFETY: live handle, freed once.
        unsafe { jp_stream_free(s) };
        // The counter does count.
        let before = allocations();
        drop(std::hint::black_box(vec![0u8; 16]));
        assert_eq!(allocations(), before + 1);
    }

    /// A 3-D square with a lift, and an orientation per way point: a
    /// quarter turn about z, a half turn, a quarter turn about y, a quarter
    /// turn about x given in the other hemisphere (−q), back to the start.
    const SQUARE: [f64; 18] = [
        0.0, 0.0, 0.0, 0.3, 0.0, 0.0, 0.3, 0.3, 0.0, 0.0, 0.3, 0.1, 0.0, 0.0, 0.1, 0.2, 0.1, 0.0,
    ];
    const H: f64 = core::f64::consts::FRAC_1_SQRT_2;
    const TURNS: [[f64; 4]; 6] = [
        [1.0, 0.0, 0.0, 0.0],
        [H, 0.0, 0.0, H],
        [0.0, 0.0, 0.0, 1.0],
        [0.0, H, 0.0, H],
        [-H, -H, 0.0, 0.0],
        [1.0, 0.0, 0.0, 0.0],
    ];

    fn new_square(capacity: usize, start_q: &[f64; 4]) -> *mut jp_stream {
        let limits = jp_path_limits {
            kind: jp_limits_kind::JP_LIMITS_NORM as i32,
            norm: jp_limits {
                max_velocity: 1.0,
                max_acceleration: 5.0,
                max_jerk: 50.0,
            },
            axis_max_velocity: core::ptr::null(),
            axis_max_acceleration: core::ptr::null(),
            axis_max_jerk: core::ptr::null(),
        };
        let angular = jp_limits {
            max_velocity: 2.0,
            max_acceleration: 10.0,
            max_jerk: 100.0,
        };
        let mut s = core::ptr::null_mut();
        // SAFETY: valid pointers of the documented lengths.
        let st = unsafe {
            jp_stream_new_oriented(
                3,
                capacity,
                &limits,
                &angular,
                0.001,
                jp_shape::JP_SHAPE_SMOOTH as i32,
                0.05,
                SQUARE.as_ptr(),
                start_q.as_ptr(),
                &mut s,
                core::ptr::null_mut(),
                0,
            )
        };
        assert_eq!(st, jp_error::JP_OK);
        s
    }

    /// Runs the square through a handle and through the core's
    /// `Stream<OrientedArrayBuffers>` side by side, pushing the next way
    /// point whenever at most `lead` seconds of known motion are left (and
    /// again every tick while it is refused); asserts equal statuses and
    /// outcomes, bit-identical set-points and orientations. Returns the
    /// push statuses and outcomes seen, and the final orientation.
    fn oriented_side_by_side(turns: &[[f64; 4]; 6], lead: f64) -> (Vec<(jp_error, i32)>, [f64; 4]) {
        use jerkplan::stream::OrientedArrayBuffers;
        let s = new_square(8, &turns[0]);
        let lim = StreamLimits::Norm(Limits::new(1.0, 5.0, 50.0).unwrap());
        let alim = Limits::new(2.0, 10.0, 100.0).unwrap();
        let mut core_stream = Stream::new_oriented(
            OrientedArrayBuffers::<3, 8>::new(),
            lim,
            alim,
            0.001,
            Shape::Smooth,
            0.05,
            &SQUARE[..3],
            &turns[0],
        )
        .unwrap();
        let (mut p, mut v, mut a, mut j) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
        let (mut x, mut xv, mut xa, mut xj) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
        let (mut q, mut w, mut dw, mut ddw) = ([0.0; 4], [0.0; 3], [0.0; 3], [0.0; 3]);
        // Before any set-point: at rest in the start orientation.
        // SAFETY: live handle, outputs of 4, 3, 3, 3 doubles.
        let st = unsafe {
            jp_stream_orientation(
                s,
                q.as_mut_ptr(),
                w.as_mut_ptr(),
                dw.as_mut_ptr(),
                ddw.as_mut_ptr(),
            )
        };
        assert_eq!(st, jp_error::JP_OK);
        assert_eq!((q, w), (turns[0], [0.0; 3]));
        let mut pushes = vec![];
        let mut next = 1;
        for _ in 0..100_000 {
            if next < 6 && (next == 1 || core_stream.time_to_end() <= lead) {
                let pt = &SQUARE[3 * next..3 * next + 3];
                // A push without orientation is refused, nothing changed.
                // SAFETY: live handle, 3 doubles.
                let st = unsafe {
                    jp_stream_push(
                        s,
                        pt.as_ptr(),
                        3,
                        f64::NAN,
                        f64::NAN,
                        core::ptr::null_mut(),
                        core::ptr::null_mut(),
                        0,
                    )
                };
                assert_eq!(st, jp_error::JP_WRONG_LENGTH);
                let mut o = -1;
                // SAFETY: live handle, 3 and 4 doubles, writable outcome.
                let st = unsafe {
                    jp_stream_push_oriented(
                        s,
                        pt.as_ptr(),
                        3,
                        turns[next].as_ptr(),
                        f64::NAN,
                        f64::NAN,
                        &mut o,
                        core::ptr::null_mut(),
                        0,
                    )
                };
                match core_stream.push_oriented(pt, &turns[next], None, None) {
                    Ok(want) => {
                        assert_eq!((st, o), (jp_error::JP_OK, outcome(want) as i32));
                        next += 1;
                    }
                    Err(e) => assert_eq!((st, o), (jp_error::from_core(&e), -1)),
                }
                pushes.push((st, o));
            }
            let mut sp = jp_setpoint {
                t: -1.0,
                status: -1,
                piece_kind: -2,
                piece_waypoint: 99,
            };
            // SAFETY: live handle, 3 doubles each, writable set-point.
            let st = unsafe {
                jp_stream_next(
                    s,
                    p.as_mut_ptr(),
                    v.as_mut_ptr(),
                    a.as_mut_ptr(),
                    j.as_mut_ptr(),
                    3,
                    &mut sp,
                )
            };
            assert_eq!(st, jp_error::JP_OK);
            let core_sp = core_stream.next(&mut x, &mut xv, &mut xa, &mut xj);
            assert_eq!((p, v, a, j), (x, xv, xa, xj), "t = {}", sp.t);
            assert_eq!((sp.t, sp.status), (core_sp.t, state(core_sp.status) as i32));
            // SAFETY: live handle, outputs of 4, 3, 3, 3 doubles.
            let st = unsafe {
                jp_stream_orientation(
                    s,
                    q.as_mut_ptr(),
                    w.as_mut_ptr(),
                    dw.as_mut_ptr(),
                    ddw.as_mut_ptr(),
                )
            };
            assert_eq!(st, jp_error::JP_OK);
            let o = core_stream.orientation().unwrap();
            assert_eq!((q, w, dw, ddw), (o.q, o.w, o.dw, o.ddw), "t = {}", sp.t);
            if next == 6 && sp.status == jp_motion_status::JP_MOTION_DONE as i32 {
                break;
            }
        }
        assert_eq!(
            (p, v, w),
            ([0.2, 0.1, 0.0], [0.0; 3], [0.0; 3]),
            "lead {lead}"
        );
        // SAFETY: live handle, freed once.
        unsafe { jp_stream_free(s) };
        (pushes, q)
    }

    /// The oriented handle is the core's oriented stream, translated: way
    /// points pushed before the motion starts and while the arm moves give
    /// the same statuses and outcomes, bit-identical set-points and
    /// bit-identical orientations as `Stream<OrientedArrayBuffers>`.
    #[test]
    fn the_oriented_handle_is_the_core_stream() {
        let mut seen = std::collections::HashSet::new();
        for lead in [10.0, 0.3, 0.02] {
            let (pushes, q) = oriented_side_by_side(&TURNS, lead);
            assert!(pushes.iter().all(|(st, _)| *st == jp_error::JP_OK));
            seen.extend(pushes.into_iter().map(|(_, o)| o));
            // Back at the start orientation (up to the sign of q).
            let dot: f64 = q.iter().zip(&TURNS[0]).map(|(a, b)| a * b).sum();
            assert!((dot.abs() - 1.0).abs() < 1e-12, "lead {lead}: {q:?}");
        }
        // These turns outlast their lines, so the path stops at every way
        // point: a push in time says so (issue 8: it said "blended").
        let want = [
            jp_push_outcome::JP_PUSH_FROM_REST as i32,
            jp_push_outcome::JP_PUSH_STOPS_AT_PREVIOUS as i32,
            jp_push_outcome::JP_PUSH_STOPS_AT_PREVIOUS_DECELERATING as i32,
        ];
        assert!(want.iter().all(|o| seen.contains(o)), "seen {seen:?}");
        // One orientation for every way point (zero rotations): where the
        // core refuses a push while the arm moves (today it does here,
        // with JP_OUT_OF_RANGE, until the arm is in its last
        // deceleration), the handle refuses it with the same status and
        // both streams go on alike.
        let (pushes, q) = oriented_side_by_side(&[TURNS[0]; 6], 1.0);
        assert!(pushes.iter().any(|(st, _)| *st == jp_error::JP_OK));
        assert_eq!(q, TURNS[0]);
    }

    /// `jp_stream_next` and `jp_stream_orientation` allocate nothing on an
    /// oriented stream, across re-plans and with outputs left NULL; a
    /// stream without orientations says so.
    #[test]
    fn oriented_next_and_orientation_do_not_allocate() {
        let s = new_square(4, &TURNS[0]);
        let (mut p, mut q, mut w) = ([0.0; 3], [0.0; 4], [0.0; 3]);
        let mut sp = jp_setpoint {
            t: 0.0,
            status: 0,
            piece_kind: 0,
            piece_waypoint: 0,
        };
        let null: *mut f64 = core::ptr::null_mut();
        let (mut ticks, mut next) = (0usize, 1);
        loop {
            let mut left = 0.0;
            // SAFETY: live handle, writable output.
            unsafe { jp_stream_time_to_end(s, &mut left) };
            if next < 6 && left <= 0.05 {
                let pt = &SQUARE[3 * next..3 * next + 3];
                // SAFETY: live handle, 3 and 4 doubles; outputs not wanted.
                let st = unsafe {
                    jp_stream_push_oriented(
                        s,
                        pt.as_ptr(),
                        3,
                        TURNS[next].as_ptr(),
                        f64::NAN,
                        f64::NAN,
                        null.cast(),
                        null.cast(),
                        0,
                    )
                };
                assert_eq!(st, jp_error::JP_OK);
                next += 1;
            }
            let before = allocations();
            // SAFETY: live handle, 3 doubles (or NULL), writable out; 4 and
            // 3 doubles (or NULL) for the orientation.
            let (st, so) = unsafe {
                let st = jp_stream_next(s, p.as_mut_ptr(), null, null, null, 3, &mut sp);
                let so = if ticks % 2 == 0 {
                    jp_stream_orientation(s, q.as_mut_ptr(), w.as_mut_ptr(), null, null)
                } else {
                    jp_stream_orientation(s, null, null, null, null)
                };
                (st, so)
            };
            assert_eq!(allocations(), before, "allocated at tick {ticks}");
            assert_eq!((st, so), (jp_error::JP_OK, jp_error::JP_OK));
            ticks += 1;
            if next == 6 && sp.status == jp_motion_status::JP_MOTION_DONE as i32 && ticks % 2 == 1 {
                break;
            }
            assert!(ticks < 100_000);
        }
        assert_eq!((p, q, w), ([0.2, 0.1, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0; 3]));
        // SAFETY: live handle, freed once.
        unsafe { jp_stream_free(s) };

        // Without orientations: a clear status, nothing written.
        let s = new_5_2(4);
        q = [7.0; 4];
        // SAFETY: live handle, 4 doubles.
        let st = unsafe { jp_stream_orientation(s, q.as_mut_ptr(), null, null, null) };
        assert_eq!((st, q), (jp_error::JP_INVALID_ARGUMENT, [7.0; 4]));
        // SAFETY: live handle, 2 and 4 doubles.
        let st = unsafe {
            jp_stream_push_oriented(
                s,
                PATH_5_2[2..].as_ptr(),
                2,
                TURNS[1].as_ptr(),
                f64::NAN,
                f64::NAN,
                null.cast(),
                null.cast(),
                0,
            )
        };
        assert_eq!(st, jp_error::JP_WRONG_LENGTH);
        // SAFETY: live handle, freed once.
        unsafe { jp_stream_free(s) };
    }
}
