//! Vectorised sampling: the core's fixed-period sampler filling numpy arrays,
//! one allocation per array, with the GIL released.

use crate::errors;
use crate::output::unsigned_zeros;
use numpy::PyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// Most samples one call returns (5 arrays of 8-byte floats: 2 GB). Beyond
/// that the request is refused with a `ValueError` naming `dt` rather than
/// left to the operating system's out-of-memory killer.
pub const MAX_SAMPLES: u64 = 50_000_000;

/// Samples of a trajectory at a fixed period: numpy arrays ``t, p, v, a, j``
/// of equal length, ``t = k*dt`` and the final instant last.
#[pyclass(frozen, module = "jerkplan._jerkplan")]
pub struct Samples {
    dt: f64,
    t: Py<PyArray1<f64>>,
    p: Py<PyArray1<f64>>,
    v: Py<PyArray1<f64>>,
    a: Py<PyArray1<f64>>,
    j: Py<PyArray1<f64>>,
    len: usize,
}

#[pymethods]
impl Samples {
    /// The sampling period.
    #[getter]
    fn dt(&self) -> f64 {
        self.dt
    }
    /// Times, seconds from the start.
    #[getter]
    fn t(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.t.clone_ref(py)
    }
    /// Positions.
    #[getter]
    fn p(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.p.clone_ref(py)
    }
    /// Velocities.
    #[getter]
    fn v(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.v.clone_ref(py)
    }
    /// Accelerations.
    #[getter]
    fn a(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.a.clone_ref(py)
    }
    /// Jerks.
    #[getter]
    fn j(&self, py: Python<'_>) -> Py<PyArray1<f64>> {
        self.j.clone_ref(py)
    }

    fn __len__(&self) -> usize {
        self.len
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!("Samples(n={}, dt={})", self.len, errors::repr(py, self.dt))
    }
}

struct Columns {
    t: Vec<f64>,
    p: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    j: Vec<f64>,
}

pub fn sample(py: Python<'_>, segment: &jerkplan::Segment, dt: f64) -> PyResult<Samples> {
    let iter = segment
        .samples(dt)
        .map_err(|e| errors::to_py(py, e, |_| dt))?;
    let n = segment
        .sample_count(dt)
        .map_err(|e| errors::to_py(py, e, |_| dt))?;
    if n > MAX_SAMPLES {
        return Err(errors::value_error(
            py,
            "dt",
            format!(
                "dt = {} gives {n} samples over a duration of {}, more than \
                 MAX_SAMPLES = {MAX_SAMPLES}; use a larger dt",
                errors::repr(py, dt),
                errors::repr(py, segment.duration())
            ),
        ));
    }
    // n <= MAX_SAMPLES fits in usize on every platform with numpy.
    let n = usize::try_from(n).map_err(|_| PyValueError::new_err("too many samples"))?;
    let cols = py.detach(move || {
        let mut c = Columns {
            t: Vec::with_capacity(n),
            p: Vec::with_capacity(n),
            v: Vec::with_capacity(n),
            a: Vec::with_capacity(n),
            j: Vec::with_capacity(n),
        };
        for s in iter {
            c.t.push(s.t);
            c.p.push(s.state.p);
            c.v.push(s.state.v);
            c.a.push(s.state.a);
            c.j.push(s.state.j);
        }
        for x in [&mut c.p, &mut c.v, &mut c.a, &mut c.j] {
            unsigned_zeros(x);
        }
        c
    });
    let len = cols.t.len();
    Ok(Samples {
        dt,
        t: PyArray1::from_vec(py, cols.t).unbind(),
        p: PyArray1::from_vec(py, cols.p).unbind(),
        v: PyArray1::from_vec(py, cols.v).unbind(),
        a: PyArray1::from_vec(py, cols.a).unbind(),
        j: PyArray1::from_vec(py, cols.j).unbind(),
        len,
    })
}
