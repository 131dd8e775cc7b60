//! Paths within a tolerance of the polyline (design §14): a straight line
//! along every segment and a corner motion around every interior way point
//! that never leaves the tube of radius `tolerance`, at rest at both ends.
//!
//! The core plans into one `TubePiece` per line and corner that the caller
//! provides; here the library is the caller: the handle owns copies of the
//! way points and the pieces (allocated once per plan), and every accessor
//! takes its borrowing view with `Tube::from_planned` (checks the way
//! points, the lengths and the time-resolution rule, one comparison per
//! piece where no piece collapses; no re-planning).

use core::ffi::c_char;

use jerkplan::tube::{plan_tube, Tube, TubePiece};

use crate::boundary::{fill_array, guard, guard_status, owned_points, write_out, Failure};
use crate::curve;
use crate::error::jp_error;
use crate::handle::{self, HandleKind};
use crate::limits;
use crate::path::{jp_path_limits, path_limits};

/// A planned tube path. Created by `jp_tube_plan`, freed by
/// `jp_tube_free`; owns copies of the way points and every line's and
/// corner's motion. Immutable: any number of threads may evaluate one
/// handle at once.
pub struct jp_tube {
    _opaque: [u8; 0],
}

/// What the planner decided at one interior way point (its corner).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct jp_tube_corner {
    /// The interior way point the corner goes around (1 to `n − 2`).
    pub waypoint: usize,
    /// When the corner starts, from the path's start.
    pub start: f64,
    /// How long it takes (0 when it stops at its way point, and on a path
    /// that is one spline through every way point, design §14's dense
    /// polylines, which passes through it at speed).
    pub duration: f64,
    /// Its largest distance from its two segments, to round-off (on a
    /// spline path, the spline's distance from the polyline near it).
    pub deviation: f64,
    /// The proven bound on that distance between samples (at most the
    /// tolerance).
    pub deviation_bound: f64,
    /// How far before its way point, along the incoming segment, it leaves
    /// the polyline (0 when it stops there, and on a spline path).
    pub reach: f64,
    /// Its entry speed along the incoming segment.
    pub speed_in: f64,
    /// Its exit speed along the outgoing segment.
    pub speed_out: f64,
    /// How far after its way point, along the outgoing segment, it rejoins
    /// the polyline: `reach`, but where the planner lengthened the exit of
    /// a corner whose entry a short segment before caps (design §14,
    /// skewed reaches); 0 when it stops there, and on a spline path.
    pub exit_reach: f64,
    /// For a corner of turning acceleration (design §14, constant-jerk),
    /// its acceleration at its middle instant across the turn, along
    /// `u2 − u1` normalised (`u1`, `u2` the unit directions of its
    /// segments in and out); 0 for every other corner.
    pub turn_acceleration: f64,
}

/// What a `jp_tube` points to: the way points and the planned pieces.
pub(crate) struct PlannedTube {
    points: Vec<f64>,
    dim: usize,
    pieces: Vec<TubePiece>,
}

impl HandleKind for PlannedTube {
    type Opaque = jp_tube;
    const TAG: u64 = u64::from_le_bytes(*b"jptube\0\0");
}

impl PlannedTube {
    /// The core's view. The pieces were planned from these very points,
    /// so its length checks pass; were they ever to fail, the caller gets
    /// the core's error, never a panic.
    fn view(&self) -> Result<Tube<'_>, Failure> {
        Ok(Tube::from_planned(&self.points, self.dim, &self.pieces)?)
    }
}

/// Plans a path of `dim` axes (1 to 16) along the polyline of `n` way
/// points (`points[n·dim]`, way point after way point) that never leaves
/// the tube of radius `tolerance` (finite, > 0) around it: exactly on each
/// segment, a corner motion around each interior way point, at rest at
/// both ends, never slower than stopping at every way point (design §14).
///
/// `limits`: in norm or per axis, as `jp_path_plan` takes them
/// (`jp_path_limits`). `shape` is a `jp_shape`. Planning searches (about
/// 0.5 to 2 s for five way points): plan once, evaluate many times.
///
/// The library copies the way points: the caller's array may be freed once
/// this returns. On success `*out` is a new handle (free it with
/// `jp_tube_free`) and `msg` holds an empty string; on failure `*out` is
/// NULL and `msg` says why (a bad tolerance is named `tolerance`).
///
/// ```c
/// jp_path_limits lim = {JP_LIMITS_NORM, {200.0, 2000.0, 20000.0}, NULL, NULL, NULL};
/// jp_tube *path;
/// jp_tube_plan(points, 5, 2, &lim, JP_SHAPE_SINE, 5.0, &path, msg, sizeof msg);
/// ```
///
/// # Safety
/// `points` is NULL or valid for reads of `n·dim` doubles; `limits` is
/// NULL or points to a valid struct whose per-axis arrays (when used) have
/// `dim` elements; `out` is NULL or writable; `msg` is NULL or valid for
/// writes of `msg_len` bytes.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the C signature mirrors the core's
pub unsafe extern "C" fn jp_tube_plan(
    points: *const f64,
    n: usize,
    dim: usize,
    limits: *const jp_path_limits,
    shape: i32,
    tolerance: f64,
    out: *mut *mut jp_tube,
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
        // A line per segment, a corner per interior way point.
        let mut pieces = vec![TubePiece::default(); n.saturating_mul(2).saturating_sub(3)];
        plan_tube(&points, dim, &limits, shape, tolerance, &mut pieces)?;
        let h = handle::into_handle(PlannedTube {
            points,
            dim,
            pieces,
        });
        // SAFETY: `out` checked non-NULL and aligned above.
        unsafe { out.write(h) };
        Ok(())
    })
}

/// Frees a tube path. NULL is ignored, and so is a handle of another kind.
///
/// # Safety
/// `path` is NULL or a handle from `jp_tube_plan` not yet freed; it is not
/// used afterwards.
#[no_mangle]
pub unsafe extern "C" fn jp_tube_free(path: *mut jp_tube) {
    let _ = guard_status(|| {
        // SAFETY: forwarded contract.
        unsafe { handle::free::<PlannedTube>(path) };
        Ok(())
    });
}

/// The path behind a handle, for the accessors.
///
/// # Safety
/// As [`handle::borrow`].
unsafe fn get<'a>(path: *const jp_tube) -> Result<&'a PlannedTube, Failure> {
    // SAFETY: forwarded contract.
    unsafe { handle::borrow::<PlannedTube>(path) }
}

/// The path's total duration, in `*duration`.
///
/// # Safety
/// `path` is NULL or a live handle; `duration` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_tube_duration(path: *const jp_tube, duration: *mut f64) -> jp_error {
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
pub unsafe extern "C" fn jp_tube_stop_duration(
    path: *const jp_tube,
    duration: *mut f64,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe {
            write_out(
                duration,
                "duration is NULL",
                get(path)?.view()?.stop_duration(),
            )
        }
    })
}

/// The number of axes, in `*dim`.
///
/// # Safety
/// `path` is NULL or a live handle; `dim` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_tube_dimension(path: *const jp_tube, dim: *mut usize) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { write_out(dim, "dim is NULL", get(path)?.dim) }
    })
}

/// The number of corners (one per interior way point: the way point count
/// minus 2), in `*n`.
///
/// # Safety
/// `path` is NULL or a live handle; `n` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_tube_corner_count(path: *const jp_tube, n: *mut usize) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let count = unsafe { get(path) }?.view()?.corners().count();
        // SAFETY: forwarded contract.
        unsafe { write_out(n, "n is NULL", count) }
    })
}

/// Every corner in order (way point 1 first), `*n` of them, by the
/// fill-an-array protocol (`buf == NULL, cap == 0` asks for the count;
/// `cap < *n` is `JP_BUFFER_TOO_SMALL` and writes nothing).
///
/// # Safety
/// `path` is NULL or a live handle; `buf` is NULL or valid for writes of
/// `cap` structs; `n` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_tube_corners(
    path: *const jp_tube,
    buf: *mut jp_tube_corner,
    cap: usize,
    n: *mut usize,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let path = unsafe { get(path) }?.view()?;
        let corners = path.corners().enumerate().map(|(i, c)| {
            let (speed_in, speed_out) = c.speeds();
            jp_tube_corner {
                waypoint: i + 1,
                start: c.start(),
                duration: c.duration(),
                deviation: c.deviation(),
                deviation_bound: c.deviation_bound(),
                reach: c.reach(),
                speed_in,
                speed_out,
                exit_reach: c.exit_reach(),
                turn_acceleration: c.turn_acceleration(),
            }
        });
        let count = path.corners().count();
        // SAFETY: forwarded contract.
        unsafe { fill_array(buf, cap, n, count, corners) }
    })
}

/// Position, velocity, acceleration and jerk at time `t`, `dim` values each
/// (`dim` must be the path's, else `JP_WRONG_LENGTH`). Any of `p`, `v`,
/// `a`, `j` may be NULL (not wanted). Outside `[0, duration]` the time is
/// clamped; at the end the last way point exactly, at rest.
///
/// # Safety
/// `path` is NULL or a live handle; each of `p`, `v`, `a`, `j` is NULL or
/// valid for writes of `dim` doubles.
#[no_mangle]
pub unsafe extern "C" fn jp_tube_at(
    path: *const jp_tube,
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
pub unsafe extern "C" fn jp_tube_sample(
    path: *const jp_tube,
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
