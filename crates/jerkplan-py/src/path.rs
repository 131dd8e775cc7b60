//! `plan_path`, `AxisLimits` and the `Path` they give: the core's paths
//! (design §5) behind Python objects. The `Path` owns the way points and the
//! planner's slots and rebuilds the core's view of them with
//! [`jerkplan::path::Path::from_parts`] on every call: nothing is planned
//! twice, nothing is computed here.

use crate::errors;
use crate::limits::Limits;
use crate::number::{self, number};
use crate::output::{self, unsigned_zero, unsigned_zeros};
use crate::samples::{self, Samples};
use crate::segment::parse_shape;
use jerkplan::orientation::{Orientations, RotationPlan};
use jerkplan::path::{PathLimits, PathOptions, WaypointPlan};
use jerkplan::storage::PlannedPath;
use jerkplan::{Error, Field, Shape};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::{PyOverflowError, PyRuntimeError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyInt, PyString};

/// Per-axis velocity, acceleration and jerk limits (joint space): one value
/// per axis in each, all finite and > 0, the three of one length, and each
/// axis's three within the range the planner can plan with (the rule of
/// :class:`Limits`, axis by axis).
///
/// Validated once, here, by the core; a ``ValueError`` names the list and
/// the axis (and the range).
///
/// >>> import jerkplan as jp
/// >>> lim = jp.AxisLimits(vmax=[1.0, 2.0], amax=[10.0, 10.0], jmax=[100.0, 50.0])
/// >>> lim.dim, lim.jmax.tolist()
/// (2, [100.0, 50.0])
/// >>> jp.AxisLimits(vmax=[1.0, 2.0], amax=[10.0, -1.0], jmax=[100.0, 50.0])
/// Traceback (most recent call last):
///     ...
/// ValueError: amax[1] must be positive, got -1.0
/// >>> jp.AxisLimits(vmax=[1.0, 2.0], amax=[10.0, 10.0], jmax=[100.0, 1e150])
/// Traceback (most recent call last):
///     ...
/// ValueError: jmax[1] = 1e150 is outside the range the planner can plan with, [...] with axis 1's limits before it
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
        let x = match item.extract::<f64>() {
            Err(e) if e.is_instance_of::<PyOverflowError>(py) => {
                let what = format!("{name}[{index}]");
                let err = number::too_large(py, name, &what, &item);
                return Err(match err.value(py).setattr("index", index) {
                    Ok(()) => err,
                    Err(e) => e,
                });
            }
            x => x,
        };
        let x = x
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
    if kind == "O" {
        too_large_element(py, &array, name)?;
    }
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

/// An object array (numpy's result for an `int` beyond a double, such as
/// `10**400`): the first such element as a `ValueError` naming it
/// (`points[2][1]`), with the way point's `index`; `Ok` when there is none
/// (the array is then refused for its dtype).
fn too_large_element(py: Python<'_>, array: &Bound<'_, PyAny>, name: &'static str) -> PyResult<()> {
    let shape: Vec<usize> = array.getattr("shape")?.extract()?;
    let cols = match shape.as_slice() {
        [_, d] => (*d).max(1),
        _ => 1,
    };
    for (k, item) in array.call_method0("ravel")?.try_iter()?.enumerate() {
        let item = item?;
        if item.is_instance_of::<pyo3::types::PyInt>()
            && item
                .extract::<f64>()
                .is_err_and(|e| e.is_instance_of::<PyOverflowError>(py))
        {
            let (i, j) = (k / cols, k % cols);
            let what = if shape.len() == 2 {
                format!("{name}[{i}][{j}]")
            } else {
                format!("{name}[{i}]")
            };
            let err = number::too_large(py, name, &what, &item);
            return Err(match err.value(py).setattr("index", i) {
                Ok(()) => err,
                Err(e) => e,
            });
        }
    }
    Ok(())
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
    /// The core's path with its own storage.
    planned: PlannedPath,
    dim: usize,
    limits: OwnedLimits,
    angular_limits: Option<jerkplan::Limits>,
    shape: Shape,
    /// The user's index of every planned way point (repeats merged).
    source: Vec<usize>,
    /// What was asked, for pickling.
    request: PathRequest,
}

impl Path {
    /// The user's per-way-point values as planned (merged like the
    /// points), or `fill` everywhere when none were given.
    fn applied(&self, values: Option<&[f64]>, fill: f64) -> Vec<f64> {
        let m = self.planned.plans().len();
        let mut out: Vec<f64> = match values {
            Some(v) => {
                let mut out = Vec::with_capacity(m);
                for (k, &i) in self.source.iter().enumerate() {
                    let end = self.source.get(k + 1).copied().unwrap_or(i + 1);
                    let run = v.get(i..end).unwrap_or(&[]);
                    out.push(run.iter().copied().fold(f64::INFINITY, f64::min));
                }
                out
            }
            None => vec![fill; m],
        };
        out.iter_mut().for_each(|x| {
            if x.is_nan() {
                *x = f64::INFINITY;
            }
        });
        out
    }

    /// The requested tightness per planned way point, 0 at the ends.
    fn requested_tightness(&self) -> Vec<f64> {
        let r = &self.request;
        let mut t = self.applied(r.tight_each.as_deref(), r.tightness);
        let m = t.len();
        for k in [0, m.saturating_sub(1)] {
            if let Some(x) = t.get_mut(k) {
                *x = 0.0;
            }
        }
        t
    }

    /// What changed of what the caller gave, as one `JerkplanWarning` each.
    fn warn_changes(&self, py: Python<'_>) -> PyResult<()> {
        let n = self.request.points.len() / self.dim.max(1);
        warn_merged(py, "Path", &self.source, n)?;
        if let Some(s) = &self.request.speeds {
            for i in [0, n.saturating_sub(1)] {
                if let Some(&x) = s.get(i).filter(|x| x.is_finite() && **x != 0.0) {
                    output::warn(
                        py,
                        &format!(
                            "speeds[{i}] = {} is ignored: a path starts and ends at rest (Path.speeds holds the speeds used)",
                            errors::repr(py, x)
                        ),
                    )?;
                }
            }
        }
        let asked = self.requested_tightness();
        // Clamped: a blend asked for more than half of an adjacent line
        // (the core's clamp, design §5). Not a blend that took less because
        // its planned speed needs less (issue 10): that is the tightness
        // working as the largest a blend may take, not a change of the
        // request.
        let pts = self.planned.points();
        let d = self.dim.max(1);
        let line = |k: usize| -> f64 {
            match (
                pts.get(k * d..(k + 1) * d),
                pts.get((k + 1) * d..(k + 2) * d),
            ) {
                (Some(a), Some(b)) => a
                    .iter()
                    .zip(b)
                    .map(|(x, y)| (y - x) * (y - x))
                    .sum::<f64>()
                    .sqrt(),
                _ => f64::INFINITY,
            }
        };
        let clamped: Vec<usize> = self
            .planned
            .plans()
            .iter()
            .zip(&asked)
            .enumerate()
            .filter(|(k, (w, &a))| {
                let before = k.checked_sub(1).map_or(f64::INFINITY, line);
                w.effective_tightness() > 0.0 && a > 0.5 * before.min(line(*k))
            })
            .map(|(k, _)| self.source.get(k).copied().unwrap_or(k))
            .collect();
        if !clamped.is_empty() {
            output::warn(
                py,
                &format!(
                    "tightness clamped at {} to half of an adjacent line, so that neighbouring blends do not overlap (Path.effective_tightness holds the values used)",
                    index_summary("way points", &clamped)
                ),
            )?;
        }
        Ok(())
    }

    /// The core's view of the owned storage (never re-plans).
    fn view(&self) -> PyResult<jerkplan::path::Path<'_>> {
        Ok(self.planned.path())
    }

    fn per_waypoint(&self, py: Python<'_>, f: impl Fn(&WaypointPlan) -> f64) -> Py<PyArray1<f64>> {
        let x: Vec<f64> = self
            .planned
            .plans()
            .iter()
            .map(|w| unsigned_zero(f(w)))
            .collect();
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
        let n = self.planned.plans().len();
        let a = Array2::from_shape_vec((n, self.dim), self.planned.points().to_vec())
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

    /// The requested speed through every planned way point, shape ``(n,)``,
    /// as the planner used it: ``inf`` where none was requested (``None``,
    /// NaN), 0 at both ends (a path starts and ends at rest: a speed given
    /// there is ignored, with a :class:`JerkplanWarning`), the lowest of a
    /// run of merged repeats. The planned speeds are
    /// :attr:`waypoint_speeds` (never above these).
    ///
    /// >>> import warnings, jerkplan as jp
    /// >>> with warnings.catch_warnings(record=True) as w:
    /// ...     warnings.simplefilter("always")
    /// ...     path = jp.plan_path([[0, 0], [1, 0], [1, 1]], jp.Limits(1, 5, 50),
    /// ...                         speeds=[0.5, 0.2, None])
    /// >>> path.speeds.tolist(), [str(x.message)[:26] for x in w]
    /// ([0.0, 0.2, 0.0], ['speeds[0] = 0.5 is ignored'])
    #[getter]
    fn speeds(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        let mut s = self.applied(self.request.speeds.as_deref(), f64::INFINITY);
        let m = s.len();
        for k in [0, m.saturating_sub(1)] {
            if let Some(x) = s.get_mut(k) {
                *x = 0.0;
            }
        }
        PyArray1::from_vec(py, s).unbind()
    }

    /// The requested tightness of every planned way point, shape ``(n,)``,
    /// 0 at both ends (unused there); :attr:`effective_tightness` is what
    /// the planner made of it.
    #[getter]
    fn tightness(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        PyArray1::from_vec(py, self.requested_tightness()).unbind()
    }

    /// The user's indices of the way points merged into the one before
    /// them (consecutive repeats: same coordinates, and same orientation
    /// when oriented), a list, empty when none were.
    ///
    /// >>> import warnings, jerkplan as jp
    /// >>> with warnings.catch_warnings():
    /// ...     warnings.simplefilter("ignore", jp.JerkplanWarning)
    /// ...     path = jp.plan_path([[0, 0], [1, 0], [1, 0], [1, 1]], jp.Limits(1, 5, 50))
    /// >>> path.merged_waypoints, path.source_indices.tolist(), len(path.waypoints)
    /// ([2], [0, 1, 3], 3)
    #[getter]
    fn merged_waypoints(&self) -> Vec<usize> {
        merged_indices(&self.source, self.request.points.len() / self.dim.max(1))
    }

    /// For every planned way point (:attr:`waypoints`, the indices of
    /// :attr:`pieces`), the index of the caller's way point it is, shape
    /// ``(n,)``: ``0, 1, ..., n-1`` unless repeats were merged.
    #[getter]
    fn source_indices<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<u64>> {
        source_index_array(py, &self.source)
    }

    /// Pickling (and ``copy``): re-planned from the request as given, which
    /// gives a bit-identical path (the planner is deterministic); no
    /// warning is repeated.
    ///
    /// >>> import pickle, jerkplan as jp
    /// >>> path = jp.plan_path([[0, 0], [1, 0], [1, 1]], jp.Limits(1, 5, 50), tightness=0.1)
    /// >>> pickle.loads(pickle.dumps(path)).duration == path.duration
    /// True
    fn __reduce__(&self, py: Python<'_>) -> PyResult<(Py<PyAny>, Py<PyAny>)> {
        let r = &self.request;
        let f = py
            .import("jerkplan._jerkplan")?
            .getattr("_restore_path")?
            .unbind();
        let limits = match &r.limits {
            OwnedLimits::Norm(l) => Py::new(py, Limits { inner: *l })?.into_any(),
            OwnedLimits::PerAxis(a) => Py::new(py, a.clone())?.into_any(),
        };
        let orientation = match &r.orientation {
            Some((q, l)) => Some((q.clone(), Py::new(py, Limits { inner: *l })?)),
            None => None,
        };
        let args = (
            r.points.clone(),
            r.dim,
            limits,
            r.tightness,
            r.tight_each.clone(),
            r.speeds.clone(),
            r.shape.name(),
            orientation,
        )
            .into_pyobject(py)?;
        Ok((f, args.into_any().unbind()))
    }

    /// What the path does at every way point, by name: ``"blend"``,
    /// ``"pass"`` (collinear: straight through without stopping) or
    /// ``"stop"`` (always at both ends); the planner takes the faster of
    /// blending and stopping at each corner.
    #[getter]
    fn corners(&self) -> Vec<&'static str> {
        self.planned
            .plans()
            .iter()
            .map(|w| w.corner().name())
            .collect()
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
        t: &Bound<'_, PyAny>,
    ) -> PyResult<(
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
    )> {
        let t = number(py, t, "t")?;
        errors::require_finite(py, "t", t)?;
        let d = self.dim;
        let (mut p, mut v, mut a, mut j) = (vec![0.0; d], vec![0.0; d], vec![0.0; d], vec![0.0; d]);
        self.view()?.at(t, &mut p, &mut v, &mut a, &mut j);
        for x in [&mut p, &mut v, &mut a, &mut j] {
            unsigned_zeros(x);
        }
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
        t: &Bound<'_, PyAny>,
    ) -> PyResult<
        Option<(
            Bound<'py, PyArray1<f64>>,
            Bound<'py, PyArray1<f64>>,
            Bound<'py, PyArray1<f64>>,
            Bound<'py, PyArray1<f64>>,
        )>,
    > {
        let t = number(py, t, "t")?;
        errors::require_finite(py, "t", t)?;
        let row = |x: &[f64]| {
            let mut x = x.to_vec();
            unsigned_zeros(&mut x);
            PyArray1::from_vec(py, x)
        };
        Ok(self
            .view()?
            .orientation_at(t)
            .map(|s| (row(&s.q), row(&s.w), row(&s.dw), row(&s.ddw))))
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
    fn sample(&self, py: Python<'_>, period: &Bound<'_, PyAny>) -> PyResult<Samples> {
        let period = number(py, period, "period")?;
        samples::sample_path(py, self.view()?, period, self.planned.rotations().is_some())
    }

    /// How many samples :meth:`sample` gives for ``period`` (the core's
    /// count).
    fn sample_count(&self, py: Python<'_>, period: &Bound<'_, PyAny>) -> PyResult<u64> {
        let period = number(py, period, "period")?;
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
            self.planned.plans().len(),
            self.shape.name(),
            if self.planned.rotations().is_some() {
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
/// (thesis ch. 4, design §5): straight lines, each with a 1-D profile, joined
/// around every interior way point by a blend that leaves the incoming line
/// ``ε`` (the tightness) before the point and joins the outgoing one ``ε``
/// after it. The path starts and ends at rest; speeds through the way points
/// are as high as the limits, the blends and the lengths of the lines allow
/// (backward and forward look-ahead passes).
///
/// Args:
///     points: the way points, an array of shape ``(n, d)``, ``n >= 2``,
///         ``d >= 1`` (a 1-D sequence of numbers is ``n`` points in 1-D).
///         Consecutive repeats (same coordinates, and same orientation)
///         are merged into the first of them, with a
///         :class:`JerkplanWarning` (:attr:`Path.merged_waypoints`); when
///         all are equal, the path stays at rest at ``points[0]`` (duration
///         0).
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
///     through: keyword-only; ``True`` plans through every way point
///         exactly, free between them (joint space, design §12): one
///         time-synchronised motion per pair of way points, through each
///         interior one at a velocity chosen for time, never slower than
///         stopping at each. ``limits`` as for paths: a :class:`Limits`
///         bounds the norms ``|v|``, ``|a|``, ``|j|`` (each segment shares
///         them out between the axes); an :class:`AxisLimits` each axis
///         (the same limits on every axis: equal rows, which is what a
///         :class:`Limits` meant here before). No ``tightness``,
///         ``speeds`` or ``orientations``. Repeated way points are merged
///         as for paths (:attr:`ThroughPath.merged_waypoints`, with a
///         :class:`JerkplanWarning`); all equal: at rest, duration 0.
///     tolerance: keyword-only; a positive number plans a path that never
///         leaves the tube of that radius around the polyline (design §14):
///         lines along the segments and a time-synchronised corner motion
///         at each interior way point, chosen for time, never slower than
///         stopping at each. ``limits`` as for paths (a :class:`Limits`:
///         on the norms). Not with ``through=True``, ``tightness``,
///         ``speeds`` or ``orientations`` (a ValueError names the one
///         given). Repeated way points are merged as for paths
///         (:attr:`TubePath.merged_waypoints`, with a
///         :class:`JerkplanWarning`); all equal: at rest, duration 0.
///
/// Returns:
///     A :class:`Path`, planned in Rust with the GIL released (other Python
///     threads run meanwhile; the way points are read from Python first);
///     with ``through=True`` a :class:`ThroughPath`; with ``tolerance`` a
///     :class:`TubePath`.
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
/// >>> import warnings
/// >>> with warnings.catch_warnings(record=True) as w:
/// ...     warnings.simplefilter("always")
/// ...     rest = jp.plan_path([[0, 0], [0, 0]], lim)
/// >>> rest.duration, rest.merged_waypoints, str(w[0].message)[:40]
/// (0.0, [1], 'all 2 way points are equal: the path sta')
#[pyfunction]
#[pyo3(
    signature = (points, limits, tightness = None, speeds = None, shape = "sine", orientations = None, angular_limits = None, *, through = false, tolerance = None),
    text_signature = "(points, limits, tightness=0.0, speeds=None, shape=\"sine\", orientations=None, angular_limits=None, *, through=False, tolerance=None)"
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
    through: bool,
    tolerance: Option<&Bound<'_, PyAny>>,
) -> PyResult<Py<PyAny>> {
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
    if let Some(tol) = tolerance.filter(|t| !t.is_none()) {
        if through {
            return Err(errors::value_error(
                py,
                "tolerance",
                "tolerance is not used with through=True (every way point is hit exactly)".into(),
            ));
        }
        let given = [
            ("tightness", tightness),
            ("speeds", speeds),
            ("orientations", orientations),
            ("angular_limits", angular_limits),
        ];
        if let Some((name, _)) = given.iter().find(|(_, x)| x.is_some_and(|x| !x.is_none())) {
            return Err(errors::value_error(
                py,
                name,
                format!("{name} is not used with tolerance (the tube's radius sets every corner)"),
            ));
        }
        let tol = number(py, tol, "tolerance")?;
        let shape = parse_shape(py, shape)?;
        let path = crate::tube::plan(py, pts, dim, limits, shape, tol)?;
        return Ok(Py::new(py, path)?.into_any());
    }
    if through {
        let given = [
            ("tightness", tightness),
            ("speeds", speeds),
            ("orientations", orientations),
            ("angular_limits", angular_limits),
        ];
        if let Some((name, _)) = given.iter().find(|(_, x)| x.is_some_and(|x| !x.is_none())) {
            return Err(errors::value_error(
                py,
                name,
                format!("{name} is not used with through=True (every way point is hit exactly)"),
            ));
        }
        let shape = parse_shape(py, shape)?;
        let path = crate::through::plan(py, pts, dim, limits, shape)?;
        return Ok(Py::new(py, path)?.into_any());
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
        Some(t) if t.is_instance_of::<PyInt>() || t.is_instance_of::<PyFloat>() => {
            (number(py, t, "tightness")?, None)
        }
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
    let request = PathRequest {
        points: pts,
        dim,
        limits: owned,
        tightness: tight,
        tight_each,
        speeds,
        shape,
        orientation,
    };
    Ok(Py::new(py, plan_request(py, request, true)?)?.into_any())
}

/// What `plan_path` was given, parsed (not yet merged): a `Path` keeps it,
/// so that pickling re-plans it (bit-identical: the planner is
/// deterministic).
#[derive(Clone)]
struct PathRequest {
    points: Vec<f64>,
    dim: usize,
    limits: OwnedLimits,
    tightness: f64,
    tight_each: Option<Vec<f64>>,
    speeds: Option<Vec<f64>>,
    shape: Shape,
    /// Quaternions (4 per way point) and the angular limits.
    orientation: Option<(Vec<f64>, jerkplan::Limits)>,
}

/// The request with consecutive repeated way points merged (same
/// coordinates, and same quaternion when oriented): the user's index of
/// every kept way point, and the merged request's per-way-point values —
/// the smallest speed and tightness of each run of repeats (a request only
/// ever lowers a speed or a blend).
struct Merged {
    source: Vec<usize>,
    points: Vec<f64>,
    tight_each: Option<Vec<f64>>,
    speeds: Option<Vec<f64>>,
    quaternions: Option<Vec<f64>>,
}

fn merge_repeats(r: &PathRequest, n: usize) -> Merged {
    let d = r.dim;
    let row = |x: &[f64], i: usize, w: usize| x.get(i * w..(i + 1) * w).unwrap_or(&[]).to_vec();
    let quats = r.orientation.as_ref().map(|(q, _)| q.as_slice());
    let mut m = Merged {
        source: Vec::with_capacity(n),
        points: Vec::with_capacity(r.points.len()),
        tight_each: r.tight_each.as_ref().map(|_| Vec::with_capacity(n)),
        speeds: r.speeds.as_ref().map(|_| Vec::with_capacity(n)),
        quaternions: quats.map(|_| Vec::with_capacity(4 * n)),
    };
    for i in 0..n {
        let p = row(&r.points, i, d);
        let repeat = m.source.last().is_some_and(|&k| {
            row(&r.points, k, d) == p && quats.is_none_or(|q| row(q, k, 4) == row(q, i, 4))
        });
        let at = |x: &Option<Vec<f64>>| x.as_ref().and_then(|v| v.get(i).copied());
        if repeat {
            if let (Some(t), Some(x)) = (m.tight_each.as_mut(), at(&r.tight_each)) {
                if let Some(last) = t.last_mut() {
                    *last = last.min(x);
                }
            }
            if let (Some(s), Some(x)) = (m.speeds.as_mut(), at(&r.speeds)) {
                if let Some(last) = s.last_mut() {
                    *last = last.min(x);
                }
            }
            continue;
        }
        m.source.push(i);
        m.points.extend_from_slice(&p);
        if let (Some(t), Some(x)) = (m.tight_each.as_mut(), at(&r.tight_each)) {
            t.push(x);
        }
        if let (Some(s), Some(x)) = (m.speeds.as_mut(), at(&r.speeds)) {
            s.push(x);
        }
        if let (Some(o), Some(q)) = (m.quaternions.as_mut(), quats) {
            o.extend_from_slice(&row(q, i, 4));
        }
    }
    m
}

/// The first `m` way points of `points` (`dim` coordinates each) as a numpy
/// array of shape `(m, dim)`: a merged path's planned way points (the
/// through and tube paths' `waypoints`).
pub(crate) fn planned_waypoints<'py>(
    py: Python<'py>,
    points: &[f64],
    dim: usize,
    m: usize,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let rows: Vec<Vec<f64>> = points
        .chunks_exact(dim.max(1))
        .take(m)
        .map(<[f64]>::to_vec)
        .collect();
    PyArray2::from_vec2(py, &rows).map_err(|e| PyRuntimeError::new_err(e.to_string()))
}

/// `source` (the caller's index of every planned way point) as a numpy
/// array of shape `(n,)`: the paths' `source_indices`.
pub(crate) fn source_index_array<'py>(
    py: Python<'py>,
    source: &[usize],
) -> Bound<'py, PyArray1<u64>> {
    let s: Vec<u64> = source.iter().map(|&i| i as u64).collect();
    PyArray1::from_vec(py, s)
}

/// The user's indices `0..n` that are not in `source` (sorted, as
/// `merge_repeats` builds it): the merged way points, in O(n).
pub(crate) fn merged_indices(source: &[usize], n: usize) -> Vec<usize> {
    let mut kept = source.iter().peekable();
    (0..n)
        .filter(|i| {
            if kept.peek() == Some(&i) {
                kept.next();
                false
            } else {
                true
            }
        })
        .collect()
}

/// The `JerkplanWarning` of merged repeats (none when nothing was merged):
/// `class` (`Path`, `TubePath`) names the attributes that list them; `source`
/// is the user's index of every planned way point of the `n` given.
pub(crate) fn warn_merged(py: Python<'_>, class: &str, source: &[usize], n: usize) -> PyResult<()> {
    let merged = merged_indices(source, n);
    if source.len() == 1 {
        output::warn(
            py,
            &format!(
                "all {n} way points are equal: the path stays at rest at points[0] (duration 0; {class}.merged_waypoints lists the {} merged into it)",
                merged.len()
            ),
        )?;
    } else if !merged.is_empty() {
        output::warn(
            py,
            &format!(
                "{} repeat the way point before them and were merged into it ({class}.merged_waypoints lists them all; {class}.source_indices maps the planned way points to yours)",
                index_summary("points", &merged)
            ),
        )?;
    }
    Ok(())
}

/// Consecutive repeated way points (`dim` coordinates each, compared
/// exactly, as `merge_repeats` compares them without orientations) merged
/// into the first of their run: the user's index of every kept way point
/// and the kept points.
pub(crate) fn merge_points(points: &[f64], dim: usize) -> (Vec<usize>, Vec<f64>) {
    let d = dim.max(1);
    let mut source: Vec<usize> = Vec::with_capacity(points.len() / d);
    let mut kept = Vec::with_capacity(points.len());
    for (i, p) in points.chunks_exact(d).enumerate() {
        let last = source.last().and_then(|&k| points.get(k * d..(k + 1) * d));
        if last == Some(p) {
            continue;
        }
        source.push(i);
        kept.extend_from_slice(p);
    }
    (source, kept)
}

/// How many indices a warning lists before it says "and N more": a warning
/// is a line for a person, the full list is in the returned `Path`.
const WARNING_INDICES: usize = 5;

/// `"{what} [3, 7]"`, or for long lists `"1204 {what} (the first 5: [3, 7,
/// 9, 12, 15], ...)"`.
fn index_summary(what: &str, indices: &[usize]) -> String {
    match indices.get(..WARNING_INDICES) {
        Some(first) if indices.len() > WARNING_INDICES => {
            format!(
                "{} {what} (the first {WARNING_INDICES}: {first:?}, ...)",
                indices.len()
            )
        }
        _ => format!("{what} {indices:?}"),
    }
}

/// The index of a core error about the merged way points, as the user's.
pub(crate) fn unmerged(err: Error, source: &[usize]) -> Error {
    let user = |i: usize| source.get(i).copied().unwrap_or(i);
    match err {
        Error::NotFiniteAt {
            field,
            index,
            value,
        } => Error::NotFiniteAt {
            field,
            index: user(index),
            value,
        },
        Error::OutOfDomainAt {
            field,
            index,
            value,
        } => Error::OutOfDomainAt {
            field,
            index: user(index),
            value,
        },
        Error::RepeatedWaypoint { index } => Error::RepeatedWaypoint { index: user(index) },
        other => other,
    }
}

/// Plans a parsed request: merges repeated way points, plans in the core,
/// and (with `warn`) tells the user with a :class:`JerkplanWarning` what was
/// changed of what they gave: merged way points, end speeds ignored (a
/// path starts and ends at rest), tightness clamped to half a line.
fn plan_request(py: Python<'_>, request: PathRequest, warn: bool) -> PyResult<Path> {
    let (dim, shape) = (request.dim, request.shape);
    let n = request.points.len() / dim.max(1);
    // Lengths against the user's way points, before merging changes n.
    for (field, values) in [
        (Field::Tightness, &request.tight_each),
        (Field::Speed, &request.speeds),
    ] {
        if let Some(v) = values.as_ref().filter(|v| v.len() != n) {
            let err = Error::WrongLength {
                field,
                expected: n,
                actual: v.len(),
            };
            return Err(errors::to_py(py, err));
        }
    }
    let merged = merge_repeats(&request, n);
    let m = merged.source.len();
    let options = PathOptions {
        tightness: request.tightness,
        tightness_per_waypoint: merged.tight_each.as_deref(),
        speeds: merged.speeds.as_deref(),
        shape,
    };
    let mut plans = vec![WaypointPlan::default(); m];
    let mut rotations = request
        .orientation
        .as_ref()
        .map(|_| vec![RotationPlan::default(); m]);
    let axis_view;
    let path_limits = match &request.limits {
        OwnedLimits::Norm(l) => PathLimits::Norm(*l),
        OwnedLimits::PerAxis(a) => {
            axis_view = a.inner()?;
            PathLimits::PerAxis(axis_view)
        }
    };
    // The core's planning touches no Python object and is long for many
    // way points (64,000: about 0.1 s): the interpreter is released
    // meanwhile, so other threads (the progress line's clock) run.
    let result = py.detach(|| {
        if m == 1 && n >= 2 {
            // Every way point equals the first: the path counterpart of a
            // segment from p to p, planned as a path at rest there (one slot,
            // duration 0; `Path::at_rest`), the merge reported like any
            // other. The user's request is checked as the planner checks any
            // (finite points, tightness, speeds, axes), with the user's indices.
            let user_options = PathOptions {
                tightness: request.tightness,
                tightness_per_waypoint: request.tight_each.as_deref(),
                speeds: request.speeds.as_deref(),
                shape,
            };
            match jerkplan::path::validate(&request.points, dim, &path_limits, &user_options, n)
                .and(Ok((
                    &request.orientation,
                    &merged.quaternions,
                    rotations.as_mut(),
                ))) {
                Err(e) => Err(e),
                Ok((Some((_, lim)), Some(q), Some(r))) => {
                    let o = Orientations {
                        quaternions: q,
                        limits: *lim,
                    };
                    jerkplan::orientation::RotationPlan::at_rest(&o).map(|slot| {
                        r.iter_mut().for_each(|x| *x = slot);
                    })
                }
                Ok(_) => Ok(()),
            }
        } else {
            match (
                &request.orientation,
                &merged.quaternions,
                rotations.as_mut(),
            ) {
                (Some((_, lim)), Some(q), Some(r)) => {
                    let o = Orientations {
                        quaternions: q,
                        limits: *lim,
                    };
                    jerkplan::path::plan_path_oriented(
                        &merged.points,
                        dim,
                        &path_limits,
                        &options,
                        &o,
                        &mut plans,
                        r,
                    )
                    .map(|_| ())
                }
                _ => jerkplan::path::plan_path(
                    &merged.points,
                    dim,
                    &path_limits,
                    &options,
                    &mut plans,
                )
                .map(|_| ()),
            }
        }
    });
    result.map_err(|e| errors::to_py(py, unmerged(e, &merged.source)))?;
    let planned =
        PlannedPath::from_parts(merged.points, dim, plans, rotations).map_err(errors::core(py))?;
    let path = Path {
        planned,
        dim,
        limits: request.limits.clone(),
        angular_limits: request.orientation.as_ref().map(|(_, l)| *l),
        shape,
        source: merged.source,
        request,
    };
    if warn {
        path.warn_changes(py)?;
    }
    Ok(path)
}

/// Re-plans a pickled :class:`Path` (its ``__reduce__``), without the
/// warnings the first planning gave.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn _restore_path(
    py: Python<'_>,
    points: Vec<f64>,
    dim: usize,
    limits: &Bound<'_, PyAny>,
    tightness: f64,
    tight_each: Option<Vec<f64>>,
    speeds: Option<Vec<f64>>,
    shape: &str,
    orientation: Option<(Vec<f64>, PyRef<'_, Limits>)>,
) -> PyResult<Path> {
    let limits = if let Ok(l) = limits.cast::<Limits>() {
        OwnedLimits::Norm(l.get().inner)
    } else {
        OwnedLimits::PerAxis(limits.cast::<AxisLimits>()?.get().clone())
    };
    let request = PathRequest {
        points,
        dim,
        limits,
        tightness,
        tight_each,
        speeds,
        shape: parse_shape(py, shape)?,
        orientation: orientation.map(|(q, l)| (q, l.inner)),
    };
    plan_request(py, request, false)
}

/// For the module: registers the classes and the function.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<AxisLimits>()?;
    m.add_class::<Path>()?;
    crate::through::register(m)?;
    crate::tube::register(m)?;
    m.add_class::<PathPiece>()?;
    m.add_function(pyo3::wrap_pyfunction!(plan_path, m)?)?;
    m.add_function(pyo3::wrap_pyfunction!(_restore_path, m)?)?;
    Ok(())
}
