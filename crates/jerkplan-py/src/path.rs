//! `plan_path`, `AxisLimits` and the `Path` they give: the core's paths
//! (SPEC §5) behind Python objects. The `Path` owns the way points and the
//! planner's slots and rebuilds the core's view of them with
//! [`jerkplan::path::Path::from_parts`] on every call: nothing is planned
//! twice, nothing is computed here.

use crate::errors;
use crate::limits::Limits;
use crate::samples::{self, Samples};
use crate::segment::parse_shape;
use jerkplan::orientation::{Orientations, RotationPlan};
use jerkplan::path::{PathLimits, PathOptions, WaypointPlan};
use jerkplan::Shape;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::PyString;

/// Per-axis velocity, acceleration and jerk limits (joint space): one value
/// per axis in each, all finite and > 0, the three of one length.
///
/// Validated once, here; a ``ValueError`` names the list and the axis.
///
/// >>> import jerkplan as jp
/// >>> lim = jp.AxisLimits(vmax=[1.0, 2.0], amax=[10.0, 10.0], jmax=[100.0, 50.0])
/// >>> lim.dim, lim.jmax.tolist()
/// (2, [100.0, 50.0])
/// >>> jp.AxisLimits(vmax=[1.0, 2.0], amax=[10.0, -1.0], jmax=[100.0, 50.0])
/// Traceback (most recent call last):
///     ...
/// ValueError: amax[1] must be positive, got -1.0
#[pyclass(frozen, eq, module = "jerkplan._jerkplan")]
#[derive(Clone, PartialEq)]
pub struct AxisLimits {
    v: Vec<f64>,
    a: Vec<f64>,
    j: Vec<f64>,
}

impl AxisLimits {
    /// The limits per axis: velocity, acceleration, jerk.
    pub(crate) fn values(&self) -> (&[f64], &[f64], &[f64]) {
        (&self.v, &self.a, &self.j)
    }

    /// The core's view (validated in the constructor, so this cannot fail).
    fn inner(&self) -> PyResult<jerkplan::path::AxisLimits<'_>> {
        jerkplan::path::AxisLimits::new(&self.v, &self.a, &self.j)
            .map_err(|e| PyRuntimeError::new_err(format!("AxisLimits lost its validity: {e}")))
    }
}

#[pymethods]
impl AxisLimits {
    #[new]
    #[pyo3(signature = (vmax, amax, jmax))]
    fn new(
        py: Python<'_>,
        vmax: &Bound<'_, PyAny>,
        amax: &Bound<'_, PyAny>,
        jmax: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let v = numbers(py, vmax, "vmax", false)?;
        let a = numbers(py, amax, "amax", false)?;
        let j = numbers(py, jmax, "jmax", false)?;
        if v.is_empty() {
            return Err(errors::value_error(
                py,
                "vmax",
                "vmax must have at least one axis, got none".into(),
            ));
        }
        match jerkplan::path::AxisLimits::new(&v, &a, &j) {
            Ok(_) => Ok(AxisLimits { v, a, j }),
            Err(e) => Err(errors::to_py(py, e)),
        }
    }

    /// Velocity limit per axis, a numpy array of shape ``(dim,)``.
    #[getter]
    fn vmax<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.v)
    }

    /// Acceleration limit per axis, shape ``(dim,)``.
    #[getter]
    fn amax<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.a)
    }

    /// Jerk limit per axis, shape ``(dim,)``.
    #[getter]
    fn jmax<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.j)
    }

    /// Number of axes.
    #[getter]
    fn dim(&self) -> usize {
        self.v.len()
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        let list = |x: &[f64]| {
            let items: Vec<String> = x.iter().map(|&y| errors::repr(py, y)).collect();
            format!("[{}]", items.join(", "))
        };
        format!(
            "AxisLimits(vmax={}, amax={}, jmax={})",
            list(&self.v),
            list(&self.a),
            list(&self.j)
        )
    }

    fn __getnewargs__(&self) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        (self.v.clone(), self.a.clone(), self.j.clone())
    }
}

/// A `ValueError` about element `index` of argument `field`: its `field`
/// and `index` attributes say which (the command line maps them back to
/// the file's way points).
pub(crate) fn indexed_error(
    py: Python<'_>,
    field: &'static str,
    index: usize,
    message: String,
) -> PyErr {
    let err = errors::value_error(py, field, message);
    match err.value(py).setattr("index", index) {
        Ok(()) => err,
        Err(e) => e,
    }
}

/// A sequence of numbers (not text). With `none_is_inf`, `None` and NaN
/// elements become `+inf` (a speed without a request).
pub(crate) fn numbers(
    py: Python<'_>,
    obj: &Bound<'_, PyAny>,
    name: &'static str,
    none_is_inf: bool,
) -> PyResult<Vec<f64>> {
    let what = if none_is_inf {
        "a sequence of numbers (or None)"
    } else {
        "a sequence of numbers"
    };
    let not_a_sequence = || {
        errors::value_error(
            py,
            name,
            format!("{name} must be {what}, got {}", type_name(obj)),
        )
    };
    if obj.is_instance_of::<PyString>() {
        return Err(not_a_sequence());
    }
    let iter = obj.try_iter().map_err(|_| not_a_sequence())?;
    let mut out = Vec::new();
    for (index, item) in iter.enumerate() {
        let item = item?;
        if none_is_inf && item.is_none() {
            out.push(f64::INFINITY);
            continue;
        }
        let x = item
            .extract::<f64>()
            .ok()
            .filter(|_| !item.is_instance_of::<PyString>())
            .ok_or_else(|| {
                indexed_error(
                    py,
                    name,
                    index,
                    format!(
                        "{name}[{index}] must be a number{}, got {}",
                        if none_is_inf { " or None" } else { "" },
                        item.repr().map_or_else(|_| "?".into(), |r| r.to_string())
                    ),
                )
            })?;
        out.push(if none_is_inf && x.is_nan() {
            f64::INFINITY
        } else {
            x
        });
    }
    Ok(out)
}

/// A shape as Python writes it: `()`, `(3,)`, `(2, 2, 2)`.
fn tuple(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => {
            let items: Vec<String> = shape.iter().map(|n| n.to_string()).collect();
            format!("({})", items.join(", "))
        }
    }
}

pub(crate) fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map_or_else(|_| "?".into(), |n| n.to_string())
}

/// A numeric array of `rows` (or any number when `None`) rows of `cols`
/// (or any number) columns, as a flat row-major `Vec`; a 1-D input is one
/// column. Text and objects are refused, so are other shapes.
fn matrix(
    py: Python<'_>,
    obj: &Bound<'_, PyAny>,
    name: &'static str,
    want: &str,
    rows: Option<usize>,
    cols: Option<usize>,
) -> PyResult<(Vec<f64>, usize, usize)> {
    let np = py.import("numpy")?;
    let bad =
        |detail: String| errors::value_error(py, name, format!("{name} must be {want}, {detail}"));
    let array = np
        .call_method1("asarray", (obj,))
        .map_err(|e| bad(format!("got {} ({e})", type_name(obj))))?;
    let kind: String = array.getattr("dtype")?.getattr("kind")?.extract()?;
    if !"biuf".contains(kind.as_str()) || kind.len() != 1 {
        let dtype = array.getattr("dtype")?.str()?.to_string();
        return Err(bad(format!("got an array of {dtype}")));
    }
    let array = array.call_method1("astype", ("float64",))?;
    let array = array.cast_into::<PyArrayDyn<f64>>().map_err(PyErr::from)?;
    let shape = array.shape().to_vec();
    let (n, d) = match shape.as_slice() {
        [n] if cols.is_none_or(|c| c == 1) => (*n, 1),
        [n, d] => (*n, *d),
        _ => return Err(bad(format!("got shape {}", tuple(&shape)))),
    };
    if rows.is_some_and(|r| r != n) || cols.is_some_and(|c| c != d) {
        return Err(bad(format!("got shape ({n}, {d})")));
    }
    let ro = array.readonly();
    Ok((ro.as_array().iter().copied().collect(), n, d))
}

/// The kind of limits a path was planned under, owned.
#[derive(Clone)]
enum OwnedLimits {
    Norm(jerkplan::Limits),
    PerAxis(AxisLimits),
}

/// A planned path (returned by :func:`plan_path`): straight lines joined by
/// blends around the interior way points, in ``dim`` dimensions, starting
/// and ending at rest at the first and last way point.
///
/// >>> import jerkplan as jp
/// >>> path = jp.plan_path([[0, 0], [1, 0], [1, 1]], jp.Limits(1, 5, 50), tightness=0.1)
/// >>> [(p.kind, p.waypoint) for p in path.pieces]
/// [('line', 0), ('blend', 1), ('line', 1)]
/// >>> p, v, a, j = path.at(path.duration)
/// >>> p.tolist(), v.tolist()
/// ([1.0, 1.0], [0.0, 0.0])
#[pyclass(frozen, module = "jerkplan._jerkplan")]
pub struct Path {
    points: Vec<f64>,
    dim: usize,
    plans: Vec<WaypointPlan>,
    rotations: Option<Vec<RotationPlan>>,
    limits: OwnedLimits,
    angular_limits: Option<jerkplan::Limits>,
    shape: Shape,
}

impl Path {
    /// The core's view of the owned storage (never re-plans).
    fn view(&self) -> PyResult<jerkplan::path::Path<'_>> {
        jerkplan::path::Path::from_parts(
            &self.points,
            self.dim,
            &self.plans,
            self.rotations.as_deref(),
        )
        .map_err(|e| PyRuntimeError::new_err(format!("a planned path lost its storage: {e}")))
    }

    fn per_waypoint(&self, py: Python<'_>, f: impl Fn(&WaypointPlan) -> f64) -> Py<PyArray1<f64>> {
        let x: Vec<f64> = self.plans.iter().map(f).collect();
        PyArray1::from_vec(py, x).unbind()
    }
}

#[pymethods]
impl Path {
    /// Total duration in seconds.
    #[getter]
    fn duration(&self) -> PyResult<f64> {
        Ok(self.view()?.duration())
    }

    /// Dimension of the way points.
    #[getter]
    fn dim(&self) -> usize {
        self.dim
    }

    /// The way points, a numpy array of shape ``(n, dim)``.
    #[getter]
    fn waypoints<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let n = self.plans.len();
        let a = Array2::from_shape_vec((n, self.dim), self.points.clone())
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
        Ok(a.into_pyarray(py))
    }

    /// The effective tightness ``ε`` of every way point, shape ``(n,)``: the
    /// requested one, clamped so that neighbouring blends never overlap
    /// (at most half of each adjacent straight length), 0 at a stop (the
    /// ends, reversals, way points whose blend speed came out 0).
    #[getter]
    fn effective_tightness(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.per_waypoint(py, WaypointPlan::effective_tightness)
    }

    /// The planned speed through every way point, shape ``(n,)``, in
    /// distance units per second (the norm of the velocity; along the path
    /// for per-axis limits): 0 at both ends and at stops.
    #[getter]
    fn waypoint_speeds(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.per_waypoint(py, WaypointPlan::speed)
    }

    /// The pieces in time order, each a :class:`PathPiece`.
    #[getter]
    fn pieces(&self) -> PyResult<Vec<PathPiece>> {
        Ok(self
            .view()?
            .pieces()
            .map(|p| PathPiece {
                kind: p.kind.name(),
                waypoint: p.waypoint,
                start: p.start,
                end: p.end,
            })
            .collect())
    }

    /// The shape it was planned with, by name.
    #[getter]
    fn shape(&self) -> &'static str {
        self.shape.name()
    }

    /// The limits it was planned under: a :class:`Limits` (on the norms of
    /// v, a, j) or an :class:`AxisLimits` (per axis).
    #[getter]
    fn limits(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        Ok(match &self.limits {
            OwnedLimits::Norm(l) => Py::new(py, Limits { inner: *l })?.into_any(),
            OwnedLimits::PerAxis(a) => Py::new(py, a.clone())?.into_any(),
        })
    }

    /// The angular limits, or ``None`` when the path has no orientations.
    #[getter]
    fn angular_limits(&self) -> Option<Limits> {
        self.angular_limits.map(|inner| Limits { inner })
    }

    /// The state ``(p, v, a, j)`` at time ``t``, four numpy arrays of shape
    /// ``(dim,)``. Outside ``[0, duration]`` the path is at rest at its
    /// first or last way point. ``t`` must be finite.
    ///
    /// >>> import jerkplan as jp
    /// >>> path = jp.plan_path([[0, 0], [3, 4]], jp.Limits(1, 1, 1))
    /// >>> [x.tolist() for x in path.at(-1.0)]
    /// [[0.0, 0.0], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0]]
    #[allow(clippy::type_complexity)]
    fn at<'py>(
        &self,
        py: Python<'py>,
        t: f64,
    ) -> PyResult<(
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
    )> {
        errors::require_finite(py, "t", t)?;
        let d = self.dim;
        let (mut p, mut v, mut a, mut j) = (vec![0.0; d], vec![0.0; d], vec![0.0; d], vec![0.0; d]);
        self.view()?.at(t, &mut p, &mut v, &mut a, &mut j);
        Ok((
            PyArray1::from_vec(py, p),
            PyArray1::from_vec(py, v),
            PyArray1::from_vec(py, a),
            PyArray1::from_vec(py, j),
        ))
    }

    /// The orientation ``(q, w, dw, ddw)`` at time ``t``: the unit
    /// quaternion ``(w, x, y, z)`` (shape ``(4,)``) and the angular
    /// velocity, acceleration and jerk in the world frame (shape ``(3,)``);
    /// ``None`` when the path has no orientations.
    #[allow(clippy::type_complexity)]
    fn orientation_at<'py>(
        &self,
        py: Python<'py>,
        t: f64,
    ) -> PyResult<
        Option<(
            Bound<'py, PyArray1<f64>>,
            Bound<'py, PyArray1<f64>>,
            Bound<'py, PyArray1<f64>>,
            Bound<'py, PyArray1<f64>>,
        )>,
    > {
        errors::require_finite(py, "t", t)?;
        Ok(self.view()?.orientation_at(t).map(|s| {
            (
                PyArray1::from_slice(py, &s.q),
                PyArray1::from_slice(py, &s.w),
                PyArray1::from_slice(py, &s.dw),
                PyArray1::from_slice(py, &s.ddw),
            )
        }))
    }

    /// Samples every ``period`` seconds by the core's one rule (as
    /// :meth:`Segment.sample`: ``t = k*period`` below ``duration -
    /// eps*period``, then ``t = duration``). Returns :class:`Samples`,
    /// arrays shaped ``(samples, axes)``, filled in Rust with the GIL
    /// released; at most ``MAX_SAMPLE_VALUES`` numbers (``1 + 4*dim`` per
    /// sample, 13 more with orientations) per call.
    ///
    /// >>> import jerkplan as jp
    /// >>> path = jp.plan_path([[0, 0, 0], [1, 0, 0], [1, 1, 1]], jp.Limits(1, 5, 50))
    /// >>> s = path.sample(0.01)
    /// >>> s.p.shape == (len(s), 3), bool(s.t[-1] == path.duration), s.q is None
    /// (True, True, True)
    fn sample(&self, py: Python<'_>, period: f64) -> PyResult<Samples> {
        samples::sample_path(py, self.view()?, period, self.rotations.is_some())
    }

    /// How many samples :meth:`sample` gives for ``period`` (the core's
    /// count).
    fn sample_count(&self, py: Python<'_>, period: f64) -> PyResult<u64> {
        self.view()?.sample_count(period).map_err(errors::core(py))
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        let kind = match self.limits {
            OwnedLimits::Norm(_) => "norm",
            OwnedLimits::PerAxis(_) => "per-axis",
        };
        let duration = self.view().map_or(f64::NAN, |v| v.duration());
        format!(
            "Path(dim={}, waypoints={}, shape='{}', limits='{kind}'{}, duration={})",
            self.dim,
            self.plans.len(),
            self.shape.name(),
            if self.rotations.is_some() {
                ", oriented"
            } else {
                ""
            },
            errors::repr(py, duration)
        )
    }
}

/// One piece of a :class:`Path` in time: ``kind`` is ``"line"`` (a line
/// with a 1-D profile, leaving way point ``waypoint``) or ``"blend"`` (the
/// curve around interior way point ``waypoint``); ``start`` and ``end`` are
/// times from the path's start.
#[pyclass(frozen, get_all, module = "jerkplan._jerkplan")]
#[derive(Clone)]
pub struct PathPiece {
    kind: &'static str,
    waypoint: usize,
    start: f64,
    end: f64,
}

impl From<jerkplan::path::PathPiece> for PathPiece {
    fn from(p: jerkplan::path::PathPiece) -> Self {
        PathPiece {
            kind: p.kind.name(),
            waypoint: p.waypoint,
            start: p.start,
            end: p.end,
        }
    }
}

#[pymethods]
impl PathPiece {
    /// ``end - start``.
    #[getter]
    fn duration(&self) -> f64 {
        self.end - self.start
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "PathPiece(kind='{}', waypoint={}, start={}, end={})",
            self.kind,
            self.waypoint,
            errors::repr(py, self.start),
            errors::repr(py, self.end)
        )
    }
}

/// Plans a jerk-bounded path through way points in any number of dimensions
/// (thesis ch. 4, SPEC §5): straight lines, each with a 1-D profile, joined
/// around every interior way point by a blend that leaves the incoming line
/// ``ε`` (the tightness) before the point and joins the outgoing one ``ε``
/// after it. The path starts and ends at rest; speeds through the way points
/// are as high as the limits, the blends and the lengths of the lines allow
/// (backward and forward look-ahead passes).
///
/// Args:
///     points: the way points, an array of shape ``(n, d)``, ``n >= 2``,
///         ``d >= 1`` (a 1-D sequence of numbers is ``n`` points in 1-D).
///         Neighbours must differ.
///     limits: a :class:`Limits` (on the norms ``|v|``, ``|a|``, ``|j|``,
///         Cartesian) or an :class:`AxisLimits` (per axis, joint space; ``d``
///         values each). Required.
///     tightness: ``ε`` in distance units, ``>= 0``: one number for every
///         interior way point, or a sequence of ``n`` (first and last
///         unused, but checked). 0 stops at the point; larger values are
///         clamped to half of each adjacent line (see
///         :attr:`Path.effective_tightness`).
///     speeds: ``None`` or ``n`` requested speeds through the way points,
///         absolute, in distance units per second (the speed along the
///         path); ``None`` or NaN entries (and ``inf``) mean no request,
///         as fast as allowed. First and last unused: a path starts and ends
///         at rest. A request only ever lowers the planned speed.
///     shape: the ramp shape of the straight pieces, ``"sine"`` (default),
///         ``"smooth"`` (also picks the jerk-continuous blend) or
///         ``"constant-jerk"``.
///     orientations: ``None`` or an ``(n, 4)`` array of quaternions ``(w, x,
///         y, z)``, normalised by the planner (so not zero). Between way
///         points the orientation turns the shortest way about one axis,
///         from rest to rest; the translation waits for a longer rotation.
///     angular_limits: a :class:`Limits` in radians, required with (and
///         only with) ``orientations``.
///
/// Returns:
///     A :class:`Path`.
///
/// Raises:
///     ValueError: any bad input; the message names the argument and, for
///         one way point's value, its index (``points[3] repeats
///         points[2]``), also given as the exception's ``field`` and
///         ``index`` attributes (the core's message, passed through).
///     TypeError: ``limits`` or ``angular_limits`` of the wrong type.
///
/// Example (thesis §5.2, mm and s):
///
/// >>> import jerkplan as jp
/// >>> pts = [[10, 10], [2, 80], [100, 100], [150, 50], [100, 10]]
/// >>> lim = jp.Limits(vmax=259.0, amax=890.0, jmax=8900.0)
/// >>> path = jp.plan_path(pts, lim, tightness=10.0)
/// >>> path.dim, len(path.pieces)
/// (2, 7)
/// >>> path.effective_tightness.tolist()
/// [0.0, 10.0, 10.0, 10.0, 0.0]
/// >>> s = path.sample(0.001)
/// >>> bool((abs(s.v) ** 2).sum(axis=1).max() ** 0.5 <= lim.vmax * (1 + 1e-9))
/// True
/// >>> jp.plan_path([[0, 0], [0, 0]], lim)
/// Traceback (most recent call last):
///     ...
/// ValueError: points[1] repeats points[0]: neighbours must differ
#[pyfunction]
#[pyo3(
    signature = (points, limits, tightness = None, speeds = None, shape = "sine", orientations = None, angular_limits = None),
    text_signature = "(points, limits, tightness=0.0, speeds=None, shape=\"sine\", orientations=None, angular_limits=None)"
)]
#[allow(clippy::too_many_arguments)]
pub fn plan_path(
    py: Python<'_>,
    points: &Bound<'_, PyAny>,
    limits: &Bound<'_, PyAny>,
    tightness: Option<&Bound<'_, PyAny>>,
    speeds: Option<&Bound<'_, PyAny>>,
    shape: &str,
    orientations: Option<&Bound<'_, PyAny>>,
    angular_limits: Option<&Bound<'_, PyAny>>,
) -> PyResult<Path> {
    let (pts, n, dim) = matrix(
        py,
        points,
        "points",
        "an (n, d) array of numbers",
        None,
        None,
    )?;
    if dim == 0 {
        return Err(errors::value_error(
            py,
            "points",
            format!("points must have at least one coordinate per way point, got shape ({n}, 0)"),
        ));
    }
    let owned = if let Ok(l) = limits.cast::<Limits>() {
        OwnedLimits::Norm(l.get().inner)
    } else if let Ok(a) = limits.cast::<AxisLimits>() {
        OwnedLimits::PerAxis(a.get().clone())
    } else {
        return Err(PyTypeError::new_err(format!(
            "limits must be a Limits or an AxisLimits, got {}",
            type_name(limits)
        )));
    };
    let shape = parse_shape(py, shape)?;
    let (tight, tight_each) = match tightness {
        None => (0.0, None),
        Some(t) if t.is_none() => (0.0, None),
        Some(t) => match t.extract::<f64>() {
            Ok(x) if !t.is_instance_of::<PyString>() => (x, None),
            _ => (0.0, Some(numbers(py, t, "tightness", false)?)),
        },
    };
    let speeds = match speeds {
        Some(s) if !s.is_none() => Some(numbers(py, s, "speeds", true)?),
        _ => None,
    };
    let orientation = match (orientations.filter(|o| !o.is_none()), angular_limits) {
        (Some(o), Some(l)) if !l.is_none() => {
            let lim = l.cast::<Limits>().map_err(|_| {
                PyTypeError::new_err(format!(
                    "angular_limits must be a Limits, got {}",
                    type_name(l)
                ))
            })?;
            let (q, _, _) = matrix(
                py,
                o,
                "orientations",
                &format!("an ({n}, 4) array of quaternions (w, x, y, z), one per way point"),
                Some(n),
                Some(4),
            )?;
            Some((q, lim.get().inner))
        }
        (Some(_), _) => {
            return Err(errors::value_error(
                py,
                "angular_limits",
                "angular_limits (a Limits, in radians) is required with orientations".into(),
            ))
        }
        (None, Some(l)) if !l.is_none() => {
            return Err(errors::value_error(
                py,
                "angular_limits",
                "angular_limits is given without orientations".into(),
            ))
        }
        (None, _) => None,
    };
    let options = PathOptions {
        tightness: tight,
        tightness_per_waypoint: tight_each.as_deref(),
        speeds: speeds.as_deref(),
        shape,
    };
    let mut plans = vec![WaypointPlan::default(); n];
    let mut rotations = orientation
        .as_ref()
        .map(|_| vec![RotationPlan::default(); n]);
    let result = {
        let axis_view;
        let path_limits = match &owned {
            OwnedLimits::Norm(l) => PathLimits::Norm(*l),
            OwnedLimits::PerAxis(a) => {
                axis_view = a.inner()?;
                PathLimits::PerAxis(axis_view)
            }
        };
        match (&orientation, rotations.as_mut()) {
            (Some((q, lim)), Some(r)) => {
                let o = Orientations {
                    quaternions: q,
                    limits: *lim,
                };
                jerkplan::path::plan_path_oriented(
                    &pts,
                    dim,
                    &path_limits,
                    &options,
                    &o,
                    &mut plans,
                    r,
                )
                .map(|_| ())
            }
            _ => {
                jerkplan::path::plan_path(&pts, dim, &path_limits, &options, &mut plans).map(|_| ())
            }
        }
    };
    result.map_err(errors::core(py))?;
    Ok(Path {
        points: pts,
        dim,
        plans,
        rotations,
        limits: owned,
        angular_limits: orientation.map(|(_, l)| l),
        shape,
    })
}

/// For the module: registers the classes and the function.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<AxisLimits>()?;
    m.add_class::<Path>()?;
    m.add_class::<PathPiece>()?;
    m.add_function(pyo3::wrap_pyfunction!(plan_path, m)?)?;
    Ok(())
}
