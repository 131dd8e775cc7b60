//! One `Samples` type for every sampled trajectory (segment, path, stream):
//! the core's set-points filled into numpy arrays, one allocation per
//! array, with the GIL released. The sampling rule and the count are the
//! core's ([`jerkplan::sampling`]); the one cap is [`MAX_SAMPLE_VALUES`].

use crate::output::unsigned_zeros;
use jerkplan::stream::Status;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1};
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;

use crate::errors;

/// Most numbers one call returns (8-byte floats: 2 GB). A sample of a
/// trajectory in `dim` axes is `1 + 4·dim` numbers (t, p, v, a, j), 13
/// more with orientations (q, w, dw, ddw); [`max_samples`] turns this one
/// cap into samples. Beyond it a call is refused (the core's
/// `TooManySamples`, which says the count and the cap) rather than left to
/// the operating system's out-of-memory killer.
pub const MAX_SAMPLE_VALUES: u64 = 250_000_000;

/// The most samples of `dim` axes (with orientations or not) one call
/// returns: [`MAX_SAMPLE_VALUES`] over the numbers per sample.
pub fn max_samples(dim: usize, oriented: bool) -> u64 {
    let per_sample = 1 + 4 * dim as u64 + if oriented { 13 } else { 0 };
    (MAX_SAMPLE_VALUES / per_sample).max(1)
}

/// The most samples one sampling call returns for a trajectory of ``dim``
/// axes (with orientations or not): ``MAX_SAMPLE_VALUES`` over the numbers
/// per sample (``1 + 4*dim``, 13 more with orientations). ``sample`` and
/// ``take`` refuse beyond it, saying the count and this cap.
///
/// >>> import jerkplan as jp
/// >>> jp.max_samples(1) == jp.MAX_SAMPLE_VALUES // 5
/// True
#[pyfunction]
#[pyo3(name = "max_samples", signature = (dim, oriented = false))]
pub fn py_max_samples(dim: usize, oriented: bool) -> u64 {
    max_samples(dim, oriented)
}

/// The core's sample count over `duration` at `period`, refused beyond the
/// cap for `dim` axes; as a `usize` for the allocations.
pub fn checked_count(
    py: Python<'_>,
    duration: f64,
    period: f64,
    dim: usize,
    oriented: bool,
) -> PyResult<usize> {
    let cap = max_samples(dim, oriented);
    let n = jerkplan::sampling::checked_sample_count(duration, period, cap)
        .map_err(errors::core(py))?;
    // n ≤ cap ≤ MAX_SAMPLE_VALUES fits in usize on every platform with numpy.
    usize::try_from(n).map_err(|_| PyRuntimeError::new_err("the sample count overflows usize"))
}

/// Samples of a trajectory at a fixed period: ``t`` shaped ``(n,)``; ``p,
/// v, a, j`` shaped ``(n,)`` for a segment, ``(n, dim)`` for a path or a
/// stream; ``status`` (streams) an array of ``n`` str (``"done"``,
/// ``"moving"``, ``"stopping"``); with orientations ``q`` ``(n, 4)`` (unit
/// quaternions ``w, x, y, z``) and ``w, dw, ddw`` ``(n, 3)`` (angular
/// velocity, acceleration, jerk, world frame). What a trajectory does not
/// have is ``None``.
#[pyclass(frozen, module = "jerkplan._jerkplan")]
pub struct Samples {
    period: f64,
    dim: usize,
    len: usize,
    t: Py<PyAny>,
    p: Py<PyAny>,
    v: Py<PyAny>,
    a: Py<PyAny>,
    j: Py<PyAny>,
    status: Option<Py<PyAny>>,
    /// q, w, dw, ddw.
    orientation: Option<[Py<PyAny>; 4]>,
}

impl Samples {
    fn angular(&self, py: Python<'_>, k: usize) -> Option<Py<PyAny>> {
        self.orientation
            .as_ref()
            .and_then(|o| o.get(k))
            .map(|x| x.clone_ref(py))
    }
}

#[pymethods]
impl Samples {
    /// The sampling period (a stream's set-point period).
    #[getter]
    fn period(&self) -> f64 {
        self.period
    }
    /// Number of axes (1 for a segment).
    #[getter]
    fn dim(&self) -> usize {
        self.dim
    }
    /// Times, seconds from the start, shape ``(n,)``.
    #[getter]
    fn t(&self, py: Python<'_>) -> Py<PyAny> {
        self.t.clone_ref(py)
    }
    /// Positions.
    #[getter]
    fn p(&self, py: Python<'_>) -> Py<PyAny> {
        self.p.clone_ref(py)
    }
    /// Velocities.
    #[getter]
    fn v(&self, py: Python<'_>) -> Py<PyAny> {
        self.v.clone_ref(py)
    }
    /// Accelerations.
    #[getter]
    fn a(&self, py: Python<'_>) -> Py<PyAny> {
        self.a.clone_ref(py)
    }
    /// Jerks.
    #[getter]
    fn j(&self, py: Python<'_>) -> Py<PyAny> {
        self.j.clone_ref(py)
    }
    /// A stream's status at each set-point (``n`` str), else ``None``.
    #[getter]
    fn status(&self, py: Python<'_>) -> Option<Py<PyAny>> {
        self.status.as_ref().map(|s| s.clone_ref(py))
    }
    /// Orientations ``(w, x, y, z)``, shape ``(n, 4)``, or ``None``.
    #[getter]
    fn q(&self, py: Python<'_>) -> Option<Py<PyAny>> {
        self.angular(py, 0)
    }
    /// Angular velocities (world frame), shape ``(n, 3)``, or ``None``.
    #[getter]
    fn w(&self, py: Python<'_>) -> Option<Py<PyAny>> {
        self.angular(py, 1)
    }
    /// Angular accelerations, shape ``(n, 3)``, or ``None``.
    #[getter]
    fn dw(&self, py: Python<'_>) -> Option<Py<PyAny>> {
        self.angular(py, 2)
    }
    /// Angular jerks, shape ``(n, 3)``, or ``None``.
    #[getter]
    fn ddw(&self, py: Python<'_>) -> Option<Py<PyAny>> {
        self.angular(py, 3)
    }

    fn __len__(&self) -> usize {
        self.len
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "Samples(n={}, dim={}, period={}{})",
            self.len,
            self.dim,
            errors::repr(py, self.period),
            if self.orientation.is_some() {
                ", oriented"
            } else {
                ""
            }
        )
    }
}

/// Samples as they are filled in Rust (GIL released), row after row.
pub struct Columns {
    dim: usize,
    t: Vec<f64>,
    p: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    j: Vec<f64>,
    /// A stream's statuses, as indices into [`Status::ALL`].
    status: Option<Vec<u8>>,
    /// q (4 per sample), w, dw, ddw (3 each).
    orientation: Option<[Vec<f64>; 4]>,
}

impl Columns {
    /// Room for `n` samples of `dim` axes; a status column for streams.
    pub fn new(n: usize, dim: usize, oriented: bool, status: bool) -> Self {
        let v = || Vec::with_capacity(n * dim);
        Columns {
            dim,
            t: Vec::with_capacity(n),
            p: v(),
            v: v(),
            a: v(),
            j: v(),
            status: status.then(|| Vec::with_capacity(n)),
            orientation: oriented.then(|| {
                [
                    Vec::with_capacity(4 * n),
                    Vec::with_capacity(3 * n),
                    Vec::with_capacity(3 * n),
                    Vec::with_capacity(3 * n),
                ]
            }),
        }
    }

    /// Appends one sample (`p`, `v`, `a`, `j` of `dim` values each).
    pub fn push(&mut self, t: f64, p: &[f64], v: &[f64], a: &[f64], j: &[f64]) {
        self.t.push(t);
        self.p.extend_from_slice(p);
        self.v.extend_from_slice(v);
        self.a.extend_from_slice(a);
        self.j.extend_from_slice(j);
    }

    /// `-0.0` as `+0.0` in `p, v, a, j` (see [`crate::output`]): every
    /// sampled trajectory passes here before it is handed to numpy.
    pub fn unsigned_zeros(&mut self) {
        for x in [&mut self.p, &mut self.v, &mut self.a, &mut self.j] {
            unsigned_zeros(x);
        }
        for x in self.orientation.iter_mut().flatten() {
            unsigned_zeros(x);
        }
    }

    /// Samples appended so far.
    pub fn rows(&self) -> usize {
        self.t.len()
    }

    /// Appends the sample's status (streams).
    pub fn push_status(&mut self, s: Status) {
        if let Some(c) = self.status.as_mut() {
            let code = Status::ALL.iter().position(|x| *x == s).unwrap_or(0);
            c.push(u8::try_from(code).unwrap_or(0));
        }
    }

    /// Appends the sample's orientation, if the columns carry them.
    pub fn push_orientation(&mut self, s: Option<&jerkplan::orientation::AngularState>) {
        if let (Some([q, w, dw, ddw]), Some(s)) = (self.orientation.as_mut(), s) {
            q.extend_from_slice(&s.q);
            w.extend_from_slice(&s.w);
            dw.extend_from_slice(&s.dw);
            ddw.extend_from_slice(&s.ddw);
        }
    }

    /// The numpy arrays; `flat` gives ``(n,)`` arrays for ``p, v, a, j``
    /// (a segment's), else ``(n, dim)``.
    pub fn into_samples(self, py: Python<'_>, period: f64, flat: bool) -> PyResult<Samples> {
        let n = self.t.len();
        let shaped = |x: Vec<f64>, cols: usize| -> PyResult<Py<PyAny>> {
            Array2::from_shape_vec((n, cols), x)
                .map(|a| a.into_pyarray(py).into_any().unbind())
                .map_err(|e| PyRuntimeError::new_err(e.to_string()))
        };
        let state = |x: Vec<f64>| -> PyResult<Py<PyAny>> {
            if flat {
                Ok(PyArray1::from_vec(py, x).into_any().unbind())
            } else {
                shaped(x, self.dim)
            }
        };
        let orientation = match self.orientation {
            Some([q, w, dw, ddw]) => Some([
                shaped(q, 4)?,
                shaped(w, 3)?,
                shaped(dw, 3)?,
                shaped(ddw, 3)?,
            ]),
            None => None,
        };
        let status = match self.status {
            Some(codes) => {
                // Codes to the core's names in numpy (one vectorised take).
                let names: Vec<&str> = Status::ALL.iter().map(|s| s.name()).collect();
                let names = py.import("numpy")?.call_method1("asarray", (names,))?;
                let codes = PyArray1::from_vec(py, codes);
                Some(names.call_method1("take", (codes,))?.unbind())
            }
            None => None,
        };
        Ok(Samples {
            period,
            dim: self.dim,
            len: n,
            t: PyArray1::from_vec(py, self.t).into_any().unbind(),
            p: state(self.p)?,
            v: state(self.v)?,
            a: state(self.a)?,
            j: state(self.j)?,
            status,
            orientation,
        })
    }
}

/// A segment's samples at `period` (the core's iterator).
pub fn sample(py: Python<'_>, segment: &jerkplan::Segment, period: f64) -> PyResult<Samples> {
    let n = checked_count(py, segment.duration(), period, 1, false)?;
    let iter = segment.samples(period).map_err(errors::core(py))?;
    let cols = py.detach(move || {
        let mut c = Columns::new(n, 1, false, false);
        for s in iter {
            let x = s.state;
            c.push(s.t, &[x.p], &[x.v], &[x.a], &[x.j]);
        }
        c.unsigned_zeros();
        c
    });
    cols.into_samples(py, period, true)
}

/// A path's samples at `period` (the core's [`jerkplan::path::Path::samples`]).
pub fn sample_path(
    py: Python<'_>,
    path: jerkplan::path::Path<'_>,
    period: f64,
    oriented: bool,
) -> PyResult<Samples> {
    let d = path.dim();
    let n = checked_count(py, path.duration(), period, d, oriented)?;
    let iter = path.samples(period).map_err(errors::core(py))?;
    let cols = py.detach(move || {
        let mut c = Columns::new(n, d, oriented, false);
        let (mut p, mut v, mut a, mut j) = (vec![0.0; d], vec![0.0; d], vec![0.0; d], vec![0.0; d]);
        for s in iter {
            s.state(&mut p, &mut v, &mut a, &mut j);
            c.push(s.t, &p, &v, &a, &j);
            c.push_orientation(s.orientation().as_ref());
        }
        c.unsigned_zeros();
        c
    });
    cols.into_samples(py, period, false)
}
