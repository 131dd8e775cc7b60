//! `jerkplan._jerkplan`: the native module under the `jerkplan` Python
//! package. It translates between Python and the core crate and nothing
//! else — every number it returns was computed by `jerkplan` itself.
//!
//! No Rust panic reaches Python: the core has no panic reachable from input,
//! and this crate validates what it hands over (a finite time, a sample count
//! that fits in memory) before calling it.
#![forbid(unsafe_code)]
#![deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod chain;
mod errors;
mod limits;
mod motion;
mod number;
mod output;
mod path;
mod samples;
mod segment;
mod stream;
mod streaming;
mod through;
mod through_stream;
mod tube;
mod tube_stream;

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
    motion::register(m)?;
    through_stream::register(m)?;
    tube_stream::register(m)?;
    m.add("InfeasibleError", py.get_type::<errors::InfeasibleError>())?;
    let warning = py.get_type::<output::JerkplanWarning>();
    warning.setattr("__module__", "jerkplan")?;
    m.add("JerkplanWarning", warning)?;
    let shapes: Vec<&str> = jerkplan::Shape::ALL.iter().map(|s| s.name()).collect();
    m.add("SHAPES", pyo3::types::PyTuple::new(py, shapes)?)?;
    m.add("MAX_SAMPLE_VALUES", samples::MAX_SAMPLE_VALUES)?;
    m.add_function(wrap_pyfunction!(samples::py_max_samples, m)?)?;
    // The core's names, for `Literal` types and checks: every string the
    // binding returns is one of these (tests/python/test_names.py).
    let names = |v: Vec<&'static str>| pyo3::types::PyTuple::new(py, v);
    m.add(
        "CASES",
        names(jerkplan::Case::ALL.iter().map(|c| c.name()).collect())?,
    )?;
    let mut kinds: Vec<&str> = jerkplan::Phase::ALL.iter().map(|p| p.name()).collect();
    kinds.push(jerkplan::Case::Empty.name());
    m.add("SEGMENT_PIECE_KINDS", names(kinds)?)?;
    let path_kinds = jerkplan::path::PieceKind::ALL.iter().map(|k| k.name());
    m.add("PATH_PIECE_KINDS", names(path_kinds.collect())?)?;
    let statuses = jerkplan::stream::Status::ALL.iter().map(|s| s.name());
    m.add("STATUSES", names(statuses.collect())?)?;
    let outcomes = jerkplan::stream::PushOutcome::ALL.iter().map(|o| o.name());
    m.add("PUSH_OUTCOMES", names(outcomes.collect())?)?;
    m.add("LIMIT_RELATIVE", jerkplan::tolerance::LIMIT_RELATIVE)?;
    m.add("MAX_CONTROL_POINTS", jerkplan::segment::MAX_PIECES + 1)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
