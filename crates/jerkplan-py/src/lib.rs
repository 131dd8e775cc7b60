//! `jerkplan._jerkplan`: the native module under the `jerkplan` Python
//! package. It translates between Python and the core crate and nothing
//! else — every number it returns was computed by `jerkplan` itself.
//!
//! No Rust panic reaches Python: the core has no panic reachable from input,
//! and this crate validates what it hands over (a finite time, a sample count
//! that fits in memory) before calling it.
#![forbid(unsafe_code)]
#![deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod errors;
mod limits;
mod number;
mod output;
mod path;
mod samples;
mod segment;
mod stream;

use pyo3::prelude::*;

/// Native core of jerkplan. Use the `jerkplan` package, not this module.
#[pymodule]
fn _jerkplan(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<limits::Limits>()?;
    m.add_class::<segment::Segment>()?;
    m.add_class::<segment::Piece>()?;
    m.add_class::<samples::Samples>()?;
    m.add_function(wrap_pyfunction!(segment::plan_segment, m)?)?;
    m.add_function(wrap_pyfunction!(segment::_restore_segment, m)?)?;
    path::register(m)?;
    stream::register(m)?;
    m.add("InfeasibleError", py.get_type::<errors::InfeasibleError>())?;
    let warning = py.get_type::<output::JerkplanWarning>();
    warning.setattr("__module__", "jerkplan")?;
    m.add("JerkplanWarning", warning)?;
    let shapes: Vec<&str> = jerkplan::Shape::ALL.iter().map(|s| s.name()).collect();
    m.add("SHAPES", pyo3::types::PyTuple::new(py, shapes)?)?;
    m.add("MAX_SAMPLES", samples::MAX_SAMPLES)?;
    m.add("LIMIT_RELATIVE", jerkplan::tolerance::LIMIT_RELATIVE)?;
    m.add("MAX_CONTROL_POINTS", jerkplan::segment::MAX_PIECES + 1)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
