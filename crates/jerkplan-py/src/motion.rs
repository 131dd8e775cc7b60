//! `plan_motion` and the `Motion` it returns: the core's n-axis motion
//! (design §10) behind a Python object, numpy in and out.

use crate::errors;
use crate::limits::Limits;
use crate::number::{number, optional_number};
use crate::output::{unsigned_zero, unsigned_zeros};
use crate::path::{numbers, type_name, AxisLimits};
use crate::samples::{checked_count, Columns, Samples};
use crate::segment::parse_shape;
use jerkplan::motion::{MotionLimits, MotionOptions, Sync, Target};
use numpy::PyArray1;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;

/// The limits a motion was planned under, owned.
#[derive(Clone)]
enum OwnedLimits {
    Same(jerkplan::Limits),
    PerAxis(AxisLimits),
}

/// Everything `plan_motion` was given, kept for pickling (re-planned: the
/// planner is deterministic, so the copy is bit-identical).
#[derive(Clone)]
struct Request {
    p1: Vec<f64>,
    p2: Option<Vec<f64>>,
    v1: Vec<f64>,
    v2: Vec<f64>,
    a1: Vec<f64>,
    limits: OwnedLimits,
    shape: jerkplan::Shape,
    sync: Sync,
    duration: Option<f64>,
}

/// Plans ``n`` axes from any state ``(p1, v1, a1)`` per axis to a target
/// per axis, ``(p2, v2)`` (position control) or ``target_velocity`` only
/// (velocity control), jerk-bounded and synchronised (design §10).
///
/// Args:
///     p1: start positions, one per axis (1 to 16 axes).
///     p2: target positions (position control); leave out for velocity
///         control.
///     v1, v2: start and target velocities (``None``: zeros).
///     a1: start accelerations (``None``: zeros).
///     limits: a :class:`Limits` (the same for every axis) or an
///         :class:`AxisLimits` (one per axis).
///     shape: ``"sine"`` (default), ``"smooth"`` or ``"constant-jerk"``
///         (time-optimal per axis: Ruckig's profile).
///     sync: ``"time"`` (every axis ends at the same instant, the slowest
///         axis's minimum or ``duration``, whichever is larger, moved on to
///         the next duration every axis can reach exactly), ``"phase"``
///         (where start and target are collinear, a straight line in joint
///         space with the limits projected on it; otherwise ``"time"``, and
///         :attr:`Motion.sync` says so) or ``"none"`` (each axis on its own
///         minimum; one that ends early goes on at its target velocity).
///     duration: a prescribed duration in seconds (at least it: the
///         smallest reachable one at or above it).
///     target_velocity: velocity control, keyword-only: reach these
///         velocities (at zero acceleration) as fast as the limits allow,
///         wherever that leaves the positions; ``0`` everywhere is an
///         emergency stop. Give it instead of ``p2`` and ``v2``.
///
/// Returns:
///     A :class:`Motion`.
///
/// Raises:
///     ValueError: a wrong length, a NaN or infinite value (the message and
///         the ``field`` and ``index`` attributes name the argument and the
///         axis), an unknown shape or sync.
///
/// >>> import jerkplan as jp
/// >>> lim = jp.Limits(vmax=1.0, amax=2.0, jmax=10.0)
/// >>> m = jp.plan_motion([0.0, 0.0], [1.0, 0.2], v1=[-0.5, 0.0], limits=lim,
/// ...                    shape="constant-jerk")
/// >>> bool(m.duration == m.axis_durations.max())
/// True
/// >>> p, v, a, j = m.at(m.duration)
/// >>> p.tolist(), v.tolist()
/// ([1.0, 0.2], [0.0, 0.0])
/// >>> s = m.sample(0.01)
/// >>> s.p.shape == (len(s), 2)
/// True
/// >>> stop = jp.plan_motion([0.0, 0.0], v1=[0.9, -0.4], target_velocity=[0.0, 0.0],
/// ...                       limits=lim)
/// >>> stop.at(stop.duration)[1].tolist()
/// [0.0, 0.0]
#[pyfunction]
#[pyo3(
    signature = (p1, p2 = None, v1 = None, v2 = None, a1 = None, limits = None, shape = "sine", sync = "time", duration = None, *, target_velocity = None),
    text_signature = "(p1, p2=None, v1=None, v2=None, a1=None, limits=None, shape=\"sine\", sync=\"time\", duration=None, *, target_velocity=None)"
)]
#[allow(clippy::too_many_arguments)]
pub fn plan_motion(
    py: Python<'_>,
    p1: &Bound<'_, PyAny>,
    p2: Option<&Bound<'_, PyAny>>,
    v1: Option<&Bound<'_, PyAny>>,
    v2: Option<&Bound<'_, PyAny>>,
    a1: Option<&Bound<'_, PyAny>>,
    limits: Option<&Bound<'_, PyAny>>,
    shape: &str,
    sync: &str,
    duration: Option<&Bound<'_, PyAny>>,
    target_velocity: Option<&Bound<'_, PyAny>>,
) -> PyResult<Motion> {
    let vector = |obj: Option<&Bound<'_, PyAny>>, name: &'static str| match obj {
        Some(o) if !o.is_none() => numbers(py, o, name, false).map(Some),
        _ => Ok(None),
    };
    let p1 = numbers(py, p1, "p1", false)?;
    let p2 = vector(p2, "p2")?;
    let target_velocity = vector(target_velocity, "target_velocity")?;
    let v2 = vector(v2, "v2")?;
    let (p2, v2) = match (p2, target_velocity) {
        (Some(_), Some(_)) => {
            return Err(errors::value_error(
                py,
                "target_velocity",
                "give p2 (position control) or target_velocity (velocity control), not both".into(),
            ))
        }
        (None, None) => {
            return Err(errors::missing_argument(
                "plan_motion",
                "p2 (or target_velocity)",
            ))
        }
        (None, Some(_)) if v2.is_some() => {
            return Err(errors::value_error(
                py,
                "v2",
                "v2 is the target velocity of position control; with target_velocity, \
                 leave it out"
                    .into(),
            ))
        }
        (Some(p2), None) => (Some(p2), v2.unwrap_or_default()),
        (None, Some(tv)) => (None, tv),
    };
    let limits = match limits {
        None => return Err(errors::missing_argument("plan_motion", "limits")),
        Some(l) => {
            if let Ok(l) = l.cast::<Limits>() {
                OwnedLimits::Same(l.get().inner)
            } else if let Ok(a) = l.cast::<AxisLimits>() {
                OwnedLimits::PerAxis(a.get().clone())
            } else {
                return Err(PyTypeError::new_err(format!(
                    "limits must be a Limits or an AxisLimits, got {}",
                    type_name(l)
                )));
            }
        }
    };
    let request = Request {
        p1,
        p2,
        v1: vector(v1, "v1")?.unwrap_or_default(),
        v2,
        a1: vector(a1, "a1")?.unwrap_or_default(),
        limits,
        shape: parse_shape(py, shape)?,
        sync: parse_sync(py, sync)?,
        duration: optional_number(py, duration, "duration")?,
    };
    plan(py, request)
}

/// `Sync::from_name`, or a `ValueError` listing the names.
fn parse_sync(py: Python<'_>, name: &str) -> PyResult<Sync> {
    Sync::from_name(name).ok_or_else(|| {
        let names: Vec<String> = Sync::ALL
            .iter()
            .map(|s| format!("'{}'", s.name()))
            .collect();
        errors::value_error(
            py,
            "sync",
            format!("sync must be one of {}, got '{name}'", names.join(", ")),
        )
    })
}

/// The one place `plan_motion` and `_restore_motion` call the core.
fn plan(py: Python<'_>, request: Request) -> PyResult<Motion> {
    let options = MotionOptions {
        shape: request.shape,
        sync: request.sync,
        duration: request.duration,
    };
    let target = match &request.p2 {
        Some(p2) => Target::Position {
            p2,
            v2: &request.v2,
        },
        None => Target::Velocity { v2: &request.v2 },
    };
    let result = match &request.limits {
        OwnedLimits::Same(l) => jerkplan::motion::plan_motion(
            &request.p1,
            &request.v1,
            &request.a1,
            &target,
            &MotionLimits::Same(*l),
            options,
        ),
        OwnedLimits::PerAxis(a) => {
            let (v, acc, j) = a.values();
            jerkplan::path::AxisLimits::new(v, acc, j).and_then(|a| {
                jerkplan::motion::plan_motion(
                    &request.p1,
                    &request.v1,
                    &request.a1,
                    &target,
                    &MotionLimits::PerAxis(a),
                    options,
                )
            })
        }
    };
    let inner = result.map_err(errors::core(py))?;
    Ok(Motion {
        inner: Box::new(inner),
        request,
    })
}

/// A planned motion of ``axes`` axes (returned by :func:`plan_motion`).
///
/// >>> import jerkplan as jp
/// >>> lim = jp.AxisLimits(vmax=[1.0, 2.0], amax=[2.0, 2.0], jmax=[10.0, 10.0])
/// >>> m = jp.plan_motion([0, 0], [1, 1], limits=lim, sync="phase")
/// >>> m.sync, m.axes
/// ('phase', 2)
/// >>> p, v, a, j = m.at(m.duration / 2)
/// >>> bool(abs(p[0] - p[1]) < 1e-12)
/// True
#[pyclass(frozen, module = "jerkplan._jerkplan")]
pub struct Motion {
    /// Boxed: the core's motion holds 16 axes' profiles by value.
    inner: Box<jerkplan::motion::Motion>,
    request: Request,
}

#[pymethods]
impl Motion {
    /// Total duration in seconds (the common end, or under ``sync="none"``
    /// the slowest axis's).
    #[getter]
    fn duration(&self) -> f64 {
        self.inner.duration()
    }

    /// Each axis's own minimum duration (what it would take alone), shape
    /// ``(axes,)``.
    #[getter]
    fn axis_durations<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.axis_durations())
    }

    /// When each axis reaches its target, shape ``(axes,)``: ``duration``
    /// for every axis except under ``sync="none"``.
    #[getter]
    fn axis_ends<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let ends: Vec<f64> = (0..self.inner.axes())
            .map(|k| self.inner.axis_end(k).unwrap_or(0.0))
            .collect();
        PyArray1::from_vec(py, ends)
    }

    /// Number of axes.
    #[getter]
    fn axes(&self) -> usize {
        self.inner.axes()
    }

    /// The synchronisation planned: ``"time"``, ``"phase"`` or ``"none"``;
    /// ``"time"`` where ``"phase"`` was asked for a request that is not
    /// collinear.
    #[getter]
    fn sync(&self) -> &'static str {
        self.inner.sync().name()
    }

    /// Whether the target was a velocity (``target_velocity``).
    #[getter]
    fn velocity_control(&self) -> bool {
        self.inner.is_velocity_control()
    }

    /// The shape it was planned with, by name.
    #[getter]
    fn shape(&self) -> &'static str {
        self.request.shape.name()
    }

    /// The most peak-velocity solver iterations any axis's profile took.
    #[getter]
    fn solver_iterations(&self) -> u32 {
        self.inner.solver_iterations()
    }

    /// The state ``(p, v, a, j)`` at time ``t``, four numpy arrays of shape
    /// ``(axes,)``. An axis that has ended goes on at its target velocity
    /// until ``duration``; outside ``[0, duration]`` the time is clamped.
    /// ``t`` must be finite.
    fn at<'py>(
        &self,
        py: Python<'py>,
        t: &Bound<'_, PyAny>,
    ) -> PyResult<[Bound<'py, PyArray1<f64>>; 4]> {
        let t = number(py, t, "t")?;
        errors::require_finite(py, "t", t)?;
        let n = self.inner.axes();
        let (mut p, mut v, mut a, mut j) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        self.inner.at(t, &mut p, &mut v, &mut a, &mut j);
        Ok([p, v, a, j].map(|mut x| {
            unsigned_zeros(&mut x);
            PyArray1::from_vec(py, x)
        }))
    }

    /// Samples every ``period`` seconds by the core's one rule (as
    /// :meth:`Segment.sample`): a :class:`Samples` with ``t`` shaped
    /// ``(n,)`` and ``p, v, a, j`` shaped ``(n, axes)``.
    ///
    /// >>> import jerkplan as jp
    /// >>> m = jp.plan_motion([0, 0, 0], [1, 2, 3], limits=jp.Limits(1, 1, 1))
    /// >>> s = m.sample(m.duration / 10)
    /// >>> len(s), s.p.shape[1], s.p[-1].tolist()
    /// (11, 3, [1.0, 2.0, 3.0])
    fn sample(&self, py: Python<'_>, period: &Bound<'_, PyAny>) -> PyResult<Samples> {
        let period = number(py, period, "period")?;
        let d = self.inner.axes();
        let n = checked_count(py, self.inner.duration(), period, d, false)?;
        let iter = self.inner.samples(period).map_err(errors::core(py))?;
        let cols = py.detach(move || {
            let mut c = Columns::new(n, d, false, false);
            let (mut p, mut v, mut a, mut j) =
                (vec![0.0; d], vec![0.0; d], vec![0.0; d], vec![0.0; d]);
            for s in iter {
                s.state(&mut p, &mut v, &mut a, &mut j);
                c.push(s.t, &p, &v, &a, &j);
            }
            c.unsigned_zeros();
            c
        });
        cols.into_samples(py, period, false)
    }

    /// How many samples :meth:`sample` gives for ``period``.
    fn sample_count(&self, py: Python<'_>, period: &Bound<'_, PyAny>) -> PyResult<u64> {
        let period = number(py, period, "period")?;
        self.inner.sample_count(period).map_err(errors::core(py))
    }

    /// Pickling (and ``copy``): re-planned from the request.
    ///
    /// >>> import pickle, jerkplan as jp
    /// >>> m = jp.plan_motion([0, 0], [1, -1], v1=[0.3, 0.1], limits=jp.Limits(1, 2, 10))
    /// >>> again = pickle.loads(pickle.dumps(m))
    /// >>> again.duration == m.duration, again.at(0.3)[0].tolist() == m.at(0.3)[0].tolist()
    /// (True, True)
    fn __reduce__(&self, py: Python<'_>) -> PyResult<(Py<PyAny>, Py<PyAny>)> {
        let r = &self.request;
        let f = py
            .import("jerkplan._jerkplan")?
            .getattr("_restore_motion")?
            .unbind();
        let limits: Py<PyAny> = match &r.limits {
            OwnedLimits::Same(l) => Py::new(py, Limits { inner: *l })?.into_any(),
            OwnedLimits::PerAxis(a) => Py::new(py, a.clone())?.into_any(),
        };
        let args = (
            r.p1.clone(),
            r.p2.clone(),
            r.v1.clone(),
            r.v2.clone(),
            r.a1.clone(),
            limits,
            r.shape.name(),
            r.sync.name(),
            r.duration,
        )
            .into_pyobject(py)?;
        Ok((f, args.into_any().unbind()))
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "Motion(axes={}, shape='{}', sync='{}', {}duration={})",
            self.inner.axes(),
            self.shape(),
            self.sync(),
            if self.velocity_control() {
                "velocity_control=True, "
            } else {
                ""
            },
            errors::repr(py, unsigned_zero(self.duration()))
        )
    }
}

/// Re-plans a pickled :class:`Motion` (its ``__reduce__``): the request by
/// position; ``p2 = None`` is velocity control with ``v2`` the target
/// velocity.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
#[pyo3(signature = (p1, p2, v1, v2, a1, limits, shape, sync, duration))]
fn _restore_motion(
    py: Python<'_>,
    p1: Vec<f64>,
    p2: Option<Vec<f64>>,
    v1: Vec<f64>,
    v2: Vec<f64>,
    a1: Vec<f64>,
    limits: &Bound<'_, PyAny>,
    shape: &str,
    sync: &str,
    duration: Option<f64>,
) -> PyResult<Motion> {
    let limits = if let Ok(l) = limits.cast::<Limits>() {
        OwnedLimits::Same(l.get().inner)
    } else {
        OwnedLimits::PerAxis(limits.cast::<AxisLimits>()?.get().clone())
    };
    plan(
        py,
        Request {
            p1,
            p2,
            v1,
            v2,
            a1,
            limits,
            shape: parse_shape(py, shape)?,
            sync: parse_sync(py, sync)?,
            duration,
        },
    )
}

/// Adds `plan_motion`, `Motion` and the sync names to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Motion>()?;
    m.add_function(wrap_pyfunction!(plan_motion, m)?)?;
    m.add_function(wrap_pyfunction!(_restore_motion, m)?)?;
    let names: Vec<&str> = Sync::ALL.iter().map(|s| s.name()).collect();
    m.add("SYNCS", pyo3::types::PyTuple::new(m.py(), names)?)?;
    Ok(())
}
