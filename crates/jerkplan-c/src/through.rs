//! Paths through every way point exactly (design §12): one synchronised
//! any-state motion per pair of way points, through each interior way
//! point at a chosen velocity, at rest at both ends.
//!
//! The core plans into one `ThroughPiece` per segment that the caller
//! provides; here the library is the caller: the handle owns copies of the
//! way points and the pieces (allocated once per plan), and every accessor
//! takes its borrowing view with `Through::from_planned` (checks the way
//! points, the lengths and the time-resolution rule, one comparison per
//! piece where no piece collapses; no re-planning).

use core::ffi::c_char;

use jerkplan::motion::{MotionLimits, MAX_AXES};
use jerkplan::path::PathLimits;
use jerkplan::through::{plan_through, plan_through_norm, Through, ThroughPiece};

use crate::boundary::{fill_array, guard, guard_status, owned_points, write_out, Failure};
use crate::curve;
use crate::error::jp_error;
use crate::handle::{self, HandleKind};
use crate::limits;
use crate::path::{jp_path_limits, path_limits};

/// A planned through path. Created by `jp_through_plan`, freed by
/// `jp_through_free`; owns copies of the way points and every segment's
/// motion. Immutable: any number of threads may evaluate one handle at
/// once.
pub struct jp_through {
    _opaque: [u8; 0],
}

/// What a `jp_through` points to: the way points and the planned pieces.
pub(crate) struct PlannedThrough {
    points: Vec<f64>,
    dim: usize,
    pieces: Vec<ThroughPiece>,
}

impl HandleKind for PlannedThrough {
    type Opaque = jp_through;
    const TAG: u64 = u64::from_le_bytes(*b"jpthroug");
}

impl PlannedThrough {
    /// The core's view. The pieces were planned from these very points,
    /// so its length checks pass; were they ever to fail, the caller gets
    /// the core's error, never a panic.
    fn view(&self) -> Result<Through<'_>, Failure> {
        Ok(Through::from_planned(&self.points, self.dim, &self.pieces)?)
    }
}

/// Plans a path of `dim` axes (1 to 16) through `n` way points
/// (`points[n·dim]`, way point after way point) exactly, at rest at both
/// ends and through each interior way point at a velocity chosen for time,
/// never slower than stopping at every way point (design §12).
///
/// `limits`: in norm or per axis, as `jp_path_plan` and `jp_tube_plan`
/// take them (`jp_path_limits`): `JP_LIMITS_NORM` bounds `|v|`, `|a|`,
/// `|j|` of the vector (`plan_through_norm`: each segment shares them out
/// between the axes), `JP_LIMITS_PER_AXIS` each axis (the same on every
/// axis: equal arrays). `shape` is a `jp_shape`. Planning searches (about
/// 0.3 to 2 s for five way points under norm limits): plan once, evaluate
/// many times.
///
/// The library copies the way points: the caller's array may be freed once
/// this returns. On success `*out` is a new handle (free it with
/// `jp_through_free`) and `msg` holds an empty string; on failure `*out` is
/// NULL and `msg` says why (a non-finite coordinate names its way point).
///
/// ```c
/// jp_path_limits lim = {JP_LIMITS_NORM, {259.0, 890.0, 8900.0}, NULL, NULL, NULL};
/// jp_through *path;
/// jp_through_plan(points, 5, 2, &lim, JP_SHAPE_CONSTANT_JERK, &path, msg, sizeof msg);
/// ```
///
/// # Safety
/// `points` is NULL or valid for reads of `n·dim` doubles; `limits` is
/// NULL or points to a valid struct whose per-axis arrays (when used) have
/// `dim` elements; `out` is NULL or writable; `msg` is NULL or valid for
/// writes of `msg_len` bytes.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the C signature mirrors the core's
pub unsafe extern "C" fn jp_through_plan(
    points: *const f64,
    n: usize,
    dim: usize,
    limits: *const jp_path_limits,
    shape: i32,
    out: *mut *mut jp_through,
    msg: *mut c_char,
    msg_len: usize,
) -> jp_error {
    guard(msg, msg_len, || {
        // SAFETY: `out` is NULL or writable (contract); NULL is refused.
        unsafe { write_out(out, "out is NULL", core::ptr::null_mut()) }?;
        // SAFETY: forwarded contract: `points` has n·dim elements.
        let points = unsafe { owned_points(points, n, dim) }?;
        // SAFETY: forwarded contract.
        let limits = unsafe { path_limits(limits, dim) }?;
        let shape = limits::shape(shape)?;
        let mut pieces = vec![ThroughPiece::default(); n.saturating_sub(1)];
        match limits {
            PathLimits::Norm(l) => plan_through_norm(&points, dim, &l, shape, &mut pieces)?,
            PathLimits::PerAxis(a) => {
                plan_through(&points, dim, &MotionLimits::PerAxis(a), shape, &mut pieces)?
            }
        };
        let h = handle::into_handle(PlannedThrough {
            points,
            dim,
            pieces,
        });
        // SAFETY: `out` checked non-NULL and aligned above.
        unsafe { out.write(h) };
        Ok(())
    })
}

/// Frees a through path. NULL is ignored, and so is a handle of another
/// kind.
///
/// # Safety
/// `path` is NULL or a handle from `jp_through_plan` not yet freed; it is
/// not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn jp_through_free(path: *mut jp_through) {
    let _ = guard_status(|| {
        // SAFETY: forwarded contract.
        unsafe { handle::free::<PlannedThrough>(path) };
        Ok(())
    });
}

/// The path behind a handle, for the accessors.
///
/// # Safety
/// As [`handle::borrow`].
unsafe fn get<'a>(path: *const jp_through) -> Result<&'a PlannedThrough, Failure> {
    // SAFETY: forwarded contract.
    unsafe { handle::borrow::<PlannedThrough>(path) }
}

/// The path's total duration, in `*duration`.
///
/// # Safety
/// `path` is NULL or a live handle; `duration` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_through_duration(
    path: *const jp_through,
    duration: *mut f64,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { write_out(duration, "duration is NULL", get(path)?.view()?.duration()) }
    })
}

/// What stopping at every way point would take, in `*duration`: the
/// baseline the path never exceeds.
///
/// # Safety
/// `path` is NULL or a live handle; `duration` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_through_stop_duration(
    path: *const jp_through,
    duration: *mut f64,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let d = unsafe { get(path) }?.view()?.stop_duration();
        // SAFETY: forwarded contract.
        unsafe { write_out(duration, "duration is NULL", d) }
    })
}

/// The number of axes, in `*dim`.
///
/// # Safety
/// `path` is NULL or a live handle; `dim` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_through_dimension(
    path: *const jp_through,
    dim: *mut usize,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { write_out(dim, "dim is NULL", get(path)?.dim) }
    })
}

/// The number of way points, in `*n`.
///
/// # Safety
/// `path` is NULL or a live handle; `n` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_through_waypoint_count(
    path: *const jp_through,
    n: *mut usize,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { write_out(n, "n is NULL", get(path)?.view()?.len()) }
    })
}

/// When the path is at each way point (0 at the first, the duration at the
/// last), `*n` of them (the way point count), by the fill-an-array protocol
/// (`buf == NULL, cap == 0` asks for the count; `cap < *n` is
/// `JP_BUFFER_TOO_SMALL` and writes nothing).
///
/// # Safety
/// `path` is NULL or a live handle; `buf` is NULL or valid for writes of
/// `cap` doubles; `n` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_through_waypoint_times(
    path: *const jp_through,
    buf: *mut f64,
    cap: usize,
    n: *mut usize,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let path = unsafe { get(path) }?.view()?;
        let times = (0..path.len()).map(|i| path.waypoint_time(i).unwrap_or(f64::NAN));
        // SAFETY: forwarded contract.
        unsafe { fill_array(buf, cap, n, path.len(), times) }
    })
}

/// The velocity through each way point (zero at both ends), row-major:
/// way point `i`'s axis `k` at `buf[i·dim + k]`; `*n` is the way point
/// count times the dimension, by the fill-an-array protocol.
///
/// # Safety
/// `path` is NULL or a live handle; `buf` is NULL or valid for writes of
/// `cap` doubles; `n` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_through_waypoint_velocities(
    path: *const jp_through,
    buf: *mut f64,
    cap: usize,
    n: *mut usize,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let path = unsafe { get(path) }?.view()?;
        let dim = path.dim();
        let velocities = (0..path.len()).flat_map(|i| {
            let mut v = [0.0; MAX_AXES];
            path.waypoint_velocity(i, &mut v);
            v.into_iter().take(dim)
        });
        let count = path.len().saturating_mul(dim);
        // SAFETY: forwarded contract.
        unsafe { fill_array(buf, cap, n, count, velocities) }
    })
}

/// Position, velocity, acceleration and jerk at time `t`, `dim` values each
/// (`dim` must be the path's, else `JP_WRONG_LENGTH`). Any of `p`, `v`,
/// `a`, `j` may be NULL (not wanted). At a way point's time, the segment
/// that starts there; outside `[0, duration]` the time is clamped, and at
/// the end the way point exactly, at rest.
///
/// # Safety
/// `path` is NULL or a live handle; each of `p`, `v`, `a`, `j` is NULL or
/// valid for writes of `dim` doubles.
#[no_mangle]
pub unsafe extern "C" fn jp_through_at(
    path: *const jp_through,
    t: f64,
    p: *mut f64,
    v: *mut f64,
    a: *mut f64,
    j: *mut f64,
    dim: usize,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { curve::at(&get(path)?.view()?, t, [p, v, a, j], dim) }
    })
}

/// Samples the path every `period` (finite, > 0) by the core's one rule,
/// as `jp_path_sample`: `t` (NULL or `cap` doubles) and row-major `p`,
/// `v`, `a`, `j` (NULL or `cap·dim` doubles each). `*n` is set to the
/// number of samples; with every array NULL and `cap == 0` that is all;
/// `cap < *n` is `JP_BUFFER_TOO_SMALL` and writes nothing.
///
/// # Safety
/// `path` is NULL or a live handle; the arrays as above; `n` is NULL or
/// writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // one output array per quantity
pub unsafe extern "C" fn jp_through_sample(
    path: *const jp_through,
    period: f64,
    t: *mut f64,
    p: *mut f64,
    v: *mut f64,
    a: *mut f64,
    j: *mut f64,
    dim: usize,
    cap: usize,
    n: *mut usize,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { curve::sample(&get(path)?.view()?, period, t, [p, v, a, j], dim, cap, n) }
    })
}
