//! Paths through many way points in `dim` dimensions (design §5): straight
//! lines joined by blends, optional orientations.
//!
//! The core plans into slots the caller provides and returns a `Path` that
//! borrows them and the way points. Here the library is the caller: the
//! handle is the core's `PlannedPath` (copies of the way points and the
//! per-way-point slots, on the heap, allocated once per plan), and every
//! accessor takes its borrowing view with `PlannedPath::path` (O(1), no
//! re-planning).

use core::ffi::c_char;

use jerkplan::orientation::Orientations;
use jerkplan::path::{AxisLimits, PathLimits, PathOptions, PieceKind};
use jerkplan::storage::PlannedPath;

use crate::boundary::{
    fill_array, guard, guard_status, input, input_ref, optional_input, write_out, Failure,
};
use crate::curve;
use crate::error::jp_error;
use crate::handle::{self, HandleKind};
use crate::limits::{self, jp_limits};

/// A planned path. Created by `jp_path_plan`, freed by `jp_path_free`; owns
/// copies of the way points and every per-way-point plan. Immutable: any
/// number of threads may evaluate one handle at once.
pub struct jp_path {
    _opaque: [u8; 0],
}

/// Which limits a path obeys.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum jp_limits_kind {
    /// On the Euclidean norms of velocity, acceleration and jerk
    /// (`jp_path_limits.norm`).
    JP_LIMITS_NORM = 0,
    /// On every axis separately (the three `axis_` arrays, `dim` each).
    JP_LIMITS_PER_AXIS = 1,
}

/// The limits of a path: in norm, or per axis.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct jp_path_limits {
    /// A `jp_limits_kind`.
    pub kind: i32,
    /// The limits for `JP_LIMITS_NORM` (ignored otherwise).
    pub norm: jp_limits,
    /// `dim` velocity limits for `JP_LIMITS_PER_AXIS` (ignored otherwise).
    pub axis_max_velocity: *const f64,
    /// `dim` acceleration limits for `JP_LIMITS_PER_AXIS`.
    pub axis_max_acceleration: *const f64,
    /// `dim` jerk limits for `JP_LIMITS_PER_AXIS`.
    pub axis_max_jerk: *const f64,
}

/// What a piece of a path is.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum jp_piece_kind {
    /// A straight line with a 1-D profile.
    JP_PIECE_LINE = 0,
    /// A blend around an interior way point.
    JP_PIECE_BLEND = 1,
}

/// The C kind of a core piece (named `JP_PIECE_` + `PieceKind::name()`).
pub(crate) fn piece_kind(k: PieceKind) -> jp_piece_kind {
    match k {
        PieceKind::Line => jp_piece_kind::JP_PIECE_LINE,
        PieceKind::Blend => jp_piece_kind::JP_PIECE_BLEND,
    }
}

/// One piece of a path in time.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct jp_path_piece {
    /// Line or blend.
    pub kind: jp_piece_kind,
    /// The way point it belongs to (a blend's corner, a line's start).
    pub waypoint: usize,
    /// Start time.
    pub start: f64,
    /// End time.
    pub end: f64,
}

/// What the planner decided for one way point.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct jp_waypoint_info {
    /// Effective tightness ε (after the clamp that keeps blends from
    /// overlapping; 0: the path stops exactly at the way point).
    pub effective_tightness: f64,
    /// Planned speed through the way point (0 at both ends and at stops).
    pub speed: f64,
}

/// Orientation and its derivatives at one instant (world frame, radians).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct jp_angular_state {
    /// Unit quaternion `(w, x, y, z)`.
    pub q: [f64; 4],
    /// Angular velocity.
    pub angular_velocity: [f64; 3],
    /// Angular acceleration.
    pub angular_acceleration: [f64; 3],
    /// Angular jerk.
    pub angular_jerk: [f64; 3],
}

/// What a `jp_path` points to: the core's path with its own storage.
impl HandleKind for PlannedPath {
    type Opaque = jp_path;
    const TAG: u64 = u64::from_le_bytes(*b"jppath\0\0");
}

/// Plans a path through `n` way points of `dim` coordinates each
/// (`points[n·dim]`, way point after way point), starting and ending at
/// rest.
///
/// - `limits`: in norm or per axis (`jp_path_limits`).
/// - `tightness`: the blend size ε of every interior way point (distance
///   units, ≥ 0; 0 stops at every way point). `tightness_per_waypoint`:
///   NULL, or `n` values overriding it (first and last unused).
/// - `speeds`: NULL, or `n` requested speeds through the way points
///   (`INFINITY`: as fast as allowed; first and last unused).
/// - `shape`: a `jp_shape`; `JP_SHAPE_SMOOTH` also selects the
///   jerk-continuous blend.
/// - `orientations`: NULL, or `n·4` quaternions `(w, x, y, z)`, one per
///   way point (need not be normalised). Then `angular_limits` must be
///   non-NULL (radians); it is ignored otherwise.
///
/// The library copies the way points and allocates every per-way-point plan
/// inside the handle: the caller's arrays may be freed once this returns.
/// On success `*out` is a new handle (free it with `jp_path_free`) and
/// `msg` holds an empty string; on failure `*out` is NULL and `msg` says
/// why (at most `msg_len` bytes, NUL-terminated; `msg` may be NULL).
///
/// # Safety
/// Every non-NULL array pointer is valid for reads of the length given
/// above; `limits` and `angular_limits` are NULL or point to valid structs
/// whose per-axis arrays (when used) have `dim` elements; `out` is NULL or
/// writable; `msg` is NULL or valid for writes of `msg_len` bytes.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // the C signature mirrors the core's
pub unsafe extern "C" fn jp_path_plan(
    points: *const f64,
    n: usize,
    dim: usize,
    limits: *const jp_path_limits,
    tightness: f64,
    tightness_per_waypoint: *const f64,
    speeds: *const f64,
    shape: i32,
    orientations: *const f64,
    angular_limits: *const jp_limits,
    out: *mut *mut jp_path,
    msg: *mut c_char,
    msg_len: usize,
) -> jp_error {
    guard(msg, msg_len, || {
        // SAFETY: `out` is NULL or writable (contract); NULL is refused.
        unsafe { write_out(out, "out is NULL", core::ptr::null_mut()) }?;
        let too_many = Failure::Binding(jp_error::JP_INVALID_ARGUMENT, "n·dim overflows size_t");
        let coordinates = n.checked_mul(dim).ok_or(too_many)?;
        let quaternions = n.checked_mul(4).ok_or(too_many)?;
        // SAFETY: forwarded contract: `points` has n·dim elements.
        let points = unsafe { input(points, coordinates, "points is NULL") }?;
        // SAFETY: forwarded contract.
        let limits = unsafe { path_limits(limits, dim) }?;
        // SAFETY: forwarded contract: NULL or n elements.
        let tightness_per_waypoint = unsafe { optional_input(tightness_per_waypoint, n) }?;
        // SAFETY: forwarded contract: NULL or n elements.
        let speeds = unsafe { optional_input(speeds, n) }?;
        let options = PathOptions {
            tightness,
            tightness_per_waypoint,
            speeds,
            shape: limits::shape(shape)?,
        };
        // SAFETY: forwarded contract: NULL or n·4 elements.
        let quaternions = unsafe { optional_input(orientations, quaternions) }?;
        let orientations = match quaternions {
            None => None,
            Some(quaternions) => {
                let what = "angular_limits is NULL but orientations is not";
                // SAFETY: forwarded contract.
                let l = unsafe { input_ref(angular_limits, what) }?;
                Some(Orientations {
                    quaternions,
                    limits: l.to_core_angular()?,
                })
            }
        };
        let planned = PlannedPath::plan(points, dim, &limits, &options, orientations.as_ref())?;
        let h = handle::into_handle(planned);
        // SAFETY: `out` checked non-NULL and aligned above.
        unsafe { out.write(h) };
        Ok(())
    })
}

/// The core's limits of a `jp_path_limits`: in norm, or per axis (the
/// three arrays, `dim` each). Shared by `jp_path_plan`, `jp_tube_plan`,
/// `jp_through_plan` and `jp_through_stream_new`.
///
/// # Safety
/// `limits` is NULL or points to a valid struct whose per-axis arrays (for
/// `JP_LIMITS_PER_AXIS`) are valid for reads of `dim` doubles for `'a`.
pub(crate) unsafe fn path_limits<'a>(
    limits: *const jp_path_limits,
    dim: usize,
) -> Result<PathLimits<'a>, Failure> {
    // SAFETY: forwarded contract.
    let limits = unsafe { input_ref(limits, "limits is NULL") }?;
    match limits.kind {
        0 => Ok(PathLimits::Norm(limits.norm.to_core()?)),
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
            Ok(PathLimits::PerAxis(AxisLimits::new(v, a, j)?))
        }
        k => Err(Failure::InvalidValue(
            "limits->kind must be a jp_limits_kind (0 or 1)",
            i64::from(k),
        )),
    }
}

/// Frees a path. NULL is ignored, and so is a handle of another kind.
///
/// # Safety
/// `path` is NULL or a handle from `jp_path_plan` not yet freed; it is not
/// used afterwards.
#[no_mangle]
pub unsafe extern "C" fn jp_path_free(path: *mut jp_path) {
    let _ = guard_status(|| {
        // SAFETY: forwarded contract.
        unsafe { handle::free::<PlannedPath>(path) };
        Ok(())
    });
}

/// The path behind a handle, for the accessors.
///
/// # Safety
/// As [`handle::borrow`].
unsafe fn get<'a>(path: *const jp_path) -> Result<&'a PlannedPath, Failure> {
    // SAFETY: forwarded contract.
    unsafe { handle::borrow::<PlannedPath>(path) }
}

/// The path's total duration, in `*duration`.
///
/// # Safety
/// `path` is NULL or a live handle; `duration` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_path_duration(path: *const jp_path, duration: *mut f64) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { write_out(duration, "duration is NULL", get(path)?.path().duration()) }
    })
}

/// The dimension of the path's way points, in `*dim`.
///
/// # Safety
/// `path` is NULL or a live handle; `dim` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_path_dimension(path: *const jp_path, dim: *mut usize) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { write_out(dim, "dim is NULL", get(path)?.path().dim()) }
    })
}

/// The number of way points, in `*n`.
///
/// # Safety
/// `path` is NULL or a live handle; `n` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_path_waypoint_count(path: *const jp_path, n: *mut usize) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { write_out(n, "n is NULL", get(path)?.path().len()) }
    })
}

/// Position, velocity, acceleration and jerk at time `t`, `dim` values each
/// (`dim` must be the path's, else `JP_WRONG_LENGTH`). Any of `p`, `v`,
/// `a`, `j` may be NULL (not wanted). Outside `[0, duration]` the path is
/// at rest at its ends; a NaN time is taken as 0.
///
/// # Safety
/// `path` is NULL or a live handle; each of `p`, `v`, `a`, `j` is NULL or
/// valid for writes of `dim` doubles.
#[no_mangle]
pub unsafe extern "C" fn jp_path_at(
    path: *const jp_path,
    t: f64,
    p: *mut f64,
    v: *mut f64,
    a: *mut f64,
    j: *mut f64,
    dim: usize,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contracts.
        unsafe { curve::at(&get(path)?.path(), t, [p, v, a, j], dim) }
    })
}

/// Orientation, angular velocity, acceleration and jerk at time `t`, in
/// `*state`; at rest outside `[0, duration]`. `JP_INVALID_ARGUMENT` for a
/// path planned without orientations.
///
/// # Safety
/// `path` is NULL or a live handle; `state` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_path_orientation_at(
    path: *const jp_path,
    t: f64,
    state: *mut jp_angular_state,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let path = unsafe { get(path) }?.path();
        let s = path.orientation_at(t).ok_or(Failure::Binding(
            jp_error::JP_INVALID_ARGUMENT,
            "the path was planned without orientations",
        ))?;
        let value = jp_angular_state {
            q: s.q,
            angular_velocity: s.w,
            angular_acceleration: s.dw,
            angular_jerk: s.ddw,
        };
        // SAFETY: forwarded contract.
        unsafe { write_out(state, "state is NULL", value) }
    })
}

/// The pieces (lines and blends) in time order.
///
/// `*n` is always set to the number of pieces (at most `2·n_waypoints`).
/// `buf == NULL` with `cap == 0` only asks for that number (`JP_OK`);
/// `cap < *n` is `JP_BUFFER_TOO_SMALL` and writes nothing.
///
/// # Safety
/// `path` is NULL or a live handle; `buf` is NULL or valid for writes of
/// `cap` elements; `n` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_path_pieces(
    path: *const jp_path,
    buf: *mut jp_path_piece,
    cap: usize,
    n: *mut usize,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let path = unsafe { get(path) }?.path();
        let pieces = path.pieces().map(|q| jp_path_piece {
            kind: piece_kind(q.kind),
            waypoint: q.waypoint,
            start: q.start,
            end: q.end,
        });
        // SAFETY: forwarded contract.
        unsafe { fill_array(buf, cap, n, path.pieces().count(), pieces) }
    })
}

/// What the planner decided for way point `index`: its effective tightness
/// and planned speed, in `*info`. `JP_INVALID_ARGUMENT` for an index past
/// the last way point.
///
/// # Safety
/// `path` is NULL or a live handle; `info` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn jp_path_waypoint_info(
    path: *const jp_path,
    index: usize,
    info: *mut jp_waypoint_info,
) -> jp_error {
    guard_status(|| {
        // SAFETY: forwarded contract.
        let path = unsafe { get(path) }?.path();
        let w = path.waypoint(index).ok_or(Failure::Binding(
            jp_error::JP_INVALID_ARGUMENT,
            "index is past the last way point",
        ))?;
        let value = jp_waypoint_info {
            effective_tightness: w.effective_tightness(),
            speed: w.speed(),
        };
        // SAFETY: forwarded contract.
        unsafe { write_out(info, "info is NULL", value) }
    })
}

/// Samples the path every `period` (finite, > 0) by the core's one
/// sampling rule (as `jp_segment_sample`: `t = k·period` below
/// `T − ε·period`, then `T` last): sample `k`'s time goes to `t[k]` and its
/// position, velocity, acceleration and jerk to `p`, `v`, `a`, `j` at
/// `[k·dim .. (k + 1)·dim]` (row after row). Any of `t`, `p`, `v`, `a`, `j`
/// may be NULL (not wanted); `dim` must be the path's (`JP_WRONG_LENGTH`).
///
/// `*n` is always set to the number of samples (or `SIZE_MAX` with
/// `JP_TOO_MANY_SAMPLES` when they could not be in memory). `cap` is the
/// number of samples the arrays hold: `cap == 0` with every array NULL only
/// asks for `*n` (`JP_OK`); `cap < *n` is `JP_BUFFER_TOO_SMALL` and writes
/// nothing. A bad `period` is `JP_NOT_FINITE` or `JP_NOT_POSITIVE`, with
/// `*n` untouched.
///
/// # Safety
/// `path` is NULL or a live handle; `t` is NULL or valid for writes of
/// `cap` doubles; each of `p`, `v`, `a`, `j` is NULL or valid for writes of
/// `cap·dim` doubles; `n` is NULL or writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)] // one output array per quantity
pub unsafe extern "C" fn jp_path_sample(
    path: *const jp_path,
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
        unsafe { curve::sample(&get(path)?.path(), period, t, [p, v, a, j], dim, cap, n) }
    })
}
