//! Motions of many axes from any state to any state, synchronised (design
//! §10): plan, evaluate, fixed-period samples.

use core::ffi::c_char;

use jerkplan::motion::{plan_motion, Motion, MotionLimits, MotionOptions, Sync, Target, MAX_AXES};
use jerkplan::path::AxisLimits;
use jerkplan::{Error, Field};

use crate::boundary::{fill_array, guard, guard_status, input, optional_input, write_out, Failure};
use crate::curve;
use crate::error::jp_error;
use crate::handle::{self, HandleKind};
use crate::limits::{self, jp_limits};

/// A planned motion of up to 16 axes. Created by `jp_motion_plan`, freed by
/// `jp_motion_free`. Immutable: any number of threads may evaluate one
/// handle at once.
pub struct jp_motion {
    _opaque: [u8; 0],
}

impl HandleKind for Motion {
    type Opaque = jp_motion;
    const TAG: u64 = u64::from_le_bytes(*b"jpmotion");
}

/// How the axes of a motion are timed against each other. Functions take
/// it as an `int32_t` (an out-of-range number is `JP_INVALID_ARGUMENT`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum jp_sync {
    /// Every axis ends at the same instant: the smallest duration at or
    /// above every axis's minimum and the prescribed one that every axis
    /// reaches exactly.
    JP_SYNC_TIME = 0,
    /// Where the request is collinear, a straight line in joint space (the
    /// limits projected on it); otherwise `JP_SYNC_TIME`, which
    /// `jp_motion_sync` then reports.
    JP_SYNC_PHASE = 1,
    /// Every axis on its own minimum; one that ends early goes on at its
    /// target velocity.
    JP_SYNC_NONE = 2,
}

/// The C number of a core synchronisation.
pub(crate) fn sync_code(s: Sync) -> jp_sync {
    match s {
        Sync::Time => jp_sync::JP_SYNC_TIME,
        Sync::Phase => jp_sync::JP_SYNC_PHASE,
        Sync::None => jp_sync::JP_SYNC_NONE,
    }
}

/// The core synchronisation of a C `jp_sync` number.
pub(crate) fn sync(code: i32) -> Result<Sync, Failure> {
    Sync::ALL
        .into_iter()
        .find(|s| sync_code(*s) as i32 == code)
        .ok_or(Failure::InvalidValue(
            "sync must be a jp_sync (0, 1 or 2)",
            i64::from(code),
        ))
}

/// Plans a motion of `axes` axes (1 to 16) from `(p1, v1, a1)` per axis
/// (`axes` values each) to a target (design §10):
///
/// - position control: `p2` non-NULL, with target velocities `v2` (NULL:
///   zeros), reached at zero acceleration;
/// - velocity control: `p2` NULL, `v2` the target velocities (NULL: zeros,
///   an emergency stop), reached as fast as the limits allow wherever that
///   leaves the positions.
///
/// `v1` and `a1` may be NULL (zeros). `limits` holds `limits_len` structs:
/// 1 (the same for every axis) or `axes` (one per axis). `shape` is a
/// `jp_shape`, `sync` a `jp_sync`. `duration` is a prescribed duration (≥
/// 0; 0 for none): the motion takes the smallest reachable duration at or
/// above it.
///
/// On success `*out` is a new handle (free it with `jp_motion_free`) and
/// `msg` holds an empty string; on failure `*out` is NULL and `msg` says
/// why, naming the argument and the axis (`v1[2] must be finite, got nan`).
///
/// # Safety
/// Every non-NULL array is valid for reads of `axes` doubles (`limits` of
/// `limits_len` structs); `out` is NULL or writable; `msg` is NULL or valid
/// for writes of `msg_len` bytes.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the C signature mirrors the core's
pub unsafe extern "C" fn jp_motion_plan(
    axes: usize,
    p1: *const f64,
    v1: *const f64,
    a1: *const f64,
    p2: *const f64,
    v2: *const f64,
    limits: *const jp_limits,
    limits_len: usize,
    shape: i32,
    sync_kind: i32,
    duration: f64,
    out: *mut *mut jp_motion,
    msg: *mut c_char,
    msg_len: usize,
) -> jp_error {
    guard(msg, msg_len, || {
        // SAFETY: `out` is NULL or writable (contract); NULL is refused.
        unsafe { write_out(out, "out is NULL", core::ptr::null_mut()) }?;
        if axes == 0 || axes > MAX_AXES {
            return Err(Error::WrongLength {
                field: Field::StartPosition,
                expected: if axes == 0 { 1 } else { MAX_AXES },
                actual: axes,
            }
            .into());
        }
        // SAFETY: forwarded contract: each array has `axes` doubles.
        let p1 = unsafe { input(p1, axes, "p1 is NULL") }?;
        // SAFETY: as above.
        let v1 = unsafe { optional_input(v1, axes) }?.unwrap_or(&[]);
        // SAFETY: as above.
        let a1 = unsafe { optional_input(a1, axes) }?.unwrap_or(&[]);
        // SAFETY: as above.
        let p2 = unsafe { optional_input(p2, axes) }?;
        // SAFETY: as above.
        let v2 = unsafe { optional_input(v2, axes) }?.unwrap_or(&[]);
        let zeros = [0.0; MAX_AXES];
        let target = match p2 {
            Some(p2) => Target::Position { p2, v2 },
            None => Target::Velocity {
                v2: if v2.is_empty() {
                    zeros.get(..axes).unwrap_or(&[])
                } else {
                    v2
                },
            },
        };
        let options = MotionOptions {
            shape: limits::shape(shape)?,
            sync: sync(sync_kind)?,
            duration: (duration != 0.0).then_some(duration),
        };
        // SAFETY: forwarded contract: `limits_len` structs.
        let motion = unsafe {
            with_motion_limits(limits, limits_len, axes, |l| {
                plan_motion(p1, v1, a1, &target, l, options)
            })
        }?;
        // SAFETY: checked non-NULL and aligned above.
        unsafe { out.write(handle::into_handle(motion)) };
        Ok(())
    })
}

/// Runs `plan` under the caller's `limits_len` limit structs: 1 (the same
/// for every axis) or `axes` (one per axis); any other count is
/// `JP_WRONG_LENGTH` on the limits (`jp_motion_plan`'s limits).
///
/// # Safety
/// `limits` is NULL or valid for reads of `limits_len` structs.
pub(crate) unsafe fn with_motion_limits<R>(
    limits: *const jp_limits,
    limits_len: usize,
    axes: usize,
    plan: impl FnOnce(&MotionLimits<'_>) -> Result<R, Error>,
) -> Result<R, Failure> {
    match limits_len {
        1 => {
            // SAFETY: forwarded contract: NULL (refused) or one struct.
            let l = unsafe { crate::boundary::input_ref(limits, "limits is NULL") }?;
            Ok(plan(&MotionLimits::Same(l.to_core()?))?)
        }
        n if n == axes => {
            let per_axis = per_axis_limits(limits, axes)?;
            let (v, a, j) = (&per_axis[0], &per_axis[1], &per_axis[2]);
            let range = ..axes;
            let l = AxisLimits::new(
                v.get(range).unwrap_or(&[]),
                a.get(range).unwrap_or(&[]),
                j.get(range).unwrap_or(&[]),
            )?;
            Ok(plan(&MotionLimits::PerAxis(l))?)
        }
        n => Err(Error::WrongLength {
            field: Field::Limits,
            expected: axes,
            actual: n,
        }
        .into()),
    }
}

/// The caller's `axes` limit structs as three arrays (velocity,
/// acceleration, jerk).
fn per_axis_limits(limits: *const jp_limits, axes: usize) -> Result<[[f64; MAX_AXES]; 3], Failure> {
    if limits.is_null() {
        return Err(Failure::null("limits is NULL"));
    }
    let mut out = [[0.0; MAX_AXES]; 3];
    for k in 0..axes.min(MAX_AXES) {
        // SAFETY: non-NULL, and `limits` holds `axes` structs (the
        // caller's contract); `input_ref` checks the alignment.
        let l = unsafe { crate::boundary::input_ref(limits.wrapping_add(k), "limits is NULL") }?;
        for (column, x) in out
            .iter_mut()
            .zip([l.max_velocity, l.max_acceleration, l.max_jerk])
        {
            if let Some(slot) = column.get_mut(k) {
                *slot = x;
            }
        }
    }
    Ok(out)
}

/// Frees a motion. NULL is ignored, and so is a handle of another kind.
///
/// # Safety
/// `motion` is NULL or a handle from `jp_motion_plan` not yet freed; it is
/// not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn jp_motion_free(motion: *mut jp_motion) {
    let _ = guard_status(|| {
        // SAFETY: forwarded contract.
        unsafe { handle::free::<Motion>(motion) };
        Ok(())
    });
}

/// The motion behind a handle, for the accessors.
///
/// # Safety
/// As [`handle::borrow`].
unsafe fn get<'a>(motion: *const jp_motion) -> Result<&'a Motion, Failure> {
    // SAFETY: forwarded contract.
    unsafe { handle::borrow::<Motion>(motion) }
}

/// The motion's duration, in `*duration`.
///
/// # Safety
/// `motion` is NULL or a live handle; `duration` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_motion_duration(
    motion: *const jp_motion,
    duration: *mut f64,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { write_out(duration, "duration is NULL", get(motion)?.duration()) }
    })
}

/// The number of axes, in `*axes`.
///
/// # Safety
/// `motion` is NULL or a live handle; `axes` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_motion_axes(motion: *const jp_motion, axes: *mut usize) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { write_out(axes, "axes is NULL", get(motion)?.axes()) }
    })
}

/// The synchronisation planned (a `jp_sync`), in `*sync`: the one asked
/// for, except `JP_SYNC_PHASE` on a request that is not collinear, planned
/// as `JP_SYNC_TIME`.
///
/// # Safety
/// `motion` is NULL or a live handle; `sync` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_motion_sync(motion: *const jp_motion, sync: *mut i32) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let s = sync_code(unsafe { get(motion) }?.sync()) as i32;
        // SAFETY: forwarded contract.
        unsafe { write_out(sync, "sync is NULL", s) }
    })
}

/// Each axis's own minimum duration (what it would take alone), `*n` of
/// them (the axis count), by the fill-an-array protocol (`buf == NULL,
/// cap == 0` asks for the count; `cap < *n` is `JP_BUFFER_TOO_SMALL`).
///
/// # Safety
/// `motion` is NULL or a live handle; `buf` is NULL or valid for writes of
/// `cap` doubles; `n` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_motion_axis_durations(
    motion: *const jp_motion,
    buf: *mut f64,
    cap: usize,
    n: *mut usize,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let d = unsafe { get(motion) }?.axis_durations();
        // SAFETY: forwarded contract.
        unsafe { fill_array(buf, cap, n, d.len(), d.iter().copied()) }
    })
}

/// Position, velocity, acceleration and jerk of every axis at time `t`,
/// `axes` values each (`axes` must be the motion's, else
/// `JP_WRONG_LENGTH`). Any of `p`, `v`, `a`, `j` may be NULL. An axis that
/// has ended goes on at its target velocity until the duration; outside
/// `[0, duration]` the time is clamped; a NaN time is taken as 0.
///
/// # Safety
/// `motion` is NULL or a live handle; each of `p`, `v`, `a`, `j` is NULL or
/// valid for writes of `axes` doubles.
#[no_mangle]
pub unsafe extern "C" fn jp_motion_at(
    motion: *const jp_motion,
    t: f64,
    p: *mut f64,
    v: *mut f64,
    a: *mut f64,
    j: *mut f64,
    axes: usize,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { curve::at(get(motion)?, t, [p, v, a, j], axes) }
    })
}

/// Samples every `period` by the core's one rule (as `jp_segment_sample`):
/// `t` (NULL or `cap` doubles) and row-major `p`, `v`, `a`, `j` (NULL or
/// `cap·axes` doubles each, sample after sample). `*n` is set to the number
/// of samples; with every array NULL and `cap == 0` that is all;
/// `cap < *n` is `JP_BUFFER_TOO_SMALL` and writes nothing.
///
/// # Safety
/// `motion` is NULL or a live handle; the arrays as above; `n` is NULL or
/// writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // one output array per quantity
pub unsafe extern "C" fn jp_motion_sample(
    motion: *const jp_motion,
    period: f64,
    t: *mut f64,
    p: *mut f64,
    v: *mut f64,
    a: *mut f64,
    j: *mut f64,
    axes: usize,
    cap: usize,
    n: *mut usize,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { curve::sample(get(motion)?, period, t, [p, v, a, j], axes, cap, n) }
    })
}
