//! What `ThroughPath` and `TubePath` share: a chain of motions of the core
//! (`jerkplan::chain::ChainPath`) evaluated at a time and sampled at a
//! period, as numpy arrays.

use crate::errors;
use crate::number::number;
use crate::output::unsigned_zeros;
use crate::samples::{checked_count, Columns, Samples};
use jerkplan::chain::{ChainPath, ChainSamples};
use numpy::PyArray1;
use pyo3::prelude::*;

/// The state `(p, v, a, j)` of `view` (`dim` axes) at `t`, four arrays of
/// shape `(dim,)`; `t` must be finite.
pub fn at<'py, P: ChainPath>(
    py: Python<'py>,
    view: P,
    dim: usize,
    t: &Bound<'_, PyAny>,
) -> PyResult<[Bound<'py, PyArray1<f64>>; 4]> {
    let t = number(py, t, "t")?;
    errors::require_finite(py, "t", t)?;
    let (mut p, mut v, mut a, mut j) = (
        vec![0.0; dim],
        vec![0.0; dim],
        vec![0.0; dim],
        vec![0.0; dim],
    );
    view.state_at(t, &mut p, &mut v, &mut a, &mut j);
    Ok([p, v, a, j].map(|mut x| {
        unsigned_zeros(&mut x);
        PyArray1::from_vec(py, x)
    }))
}

/// `view`'s samples every `period` by the core's one rule, the GIL
/// released while they are evaluated.
pub fn sample<P: ChainPath + Send>(
    py: Python<'_>,
    view: P,
    dim: usize,
    period: &Bound<'_, PyAny>,
) -> PyResult<Samples> {
    let period = number(py, period, "period")?;
    let n = checked_count(py, view.duration(), period, dim, false)?;
    let iter = ChainSamples::new(view, period).map_err(errors::core(py))?;
    let cols = py.detach(move || {
        let mut c = Columns::new(n, dim, false, false);
        let (mut p, mut v, mut a, mut j) = (
            vec![0.0; dim],
            vec![0.0; dim],
            vec![0.0; dim],
            vec![0.0; dim],
        );
        for s in iter {
            s.state(&mut p, &mut v, &mut a, &mut j);
            c.push(s.t, &p, &v, &a, &j);
        }
        c.unsigned_zeros();
        c
    });
    cols.into_samples(py, period, false)
}
