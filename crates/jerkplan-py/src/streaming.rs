//! What the three stream classes share (`Stream`, `ThroughStream`,
//! `TubeStream`): the count check and the GIL-free loop of `take`, the
//! capacity of the two siblings, and their common methods, written once
//! here ([`stream_pymethods!`], [`sibling_pymethods!`]) instead of once per
//! class. The core streams differ in how they plan (design §7, §13, §15),
//! not in how they are played: `next` writes p, v, a, j and reports a time
//! and a status.

use crate::errors;
use crate::number::integer;
use crate::samples::{self, Columns, MAX_SAMPLE_VALUES};
use crate::stream::MAX_STREAM_CAPACITY;
use jerkplan::orientation::AngularState;
use jerkplan::stream::{Status, MAX_STREAM_AXES};
use pyo3::prelude::*;

/// `take`'s `n` as a count: 0 to the cap of every sampling call
/// ([`samples::max_samples`], `MAX_SAMPLE_VALUES` numbers) for `d` axes;
/// else a `ValueError` naming `n`.
pub fn take_count(
    py: Python<'_>,
    n: &Bound<'_, PyAny>,
    d: usize,
    oriented: bool,
) -> PyResult<usize> {
    let n = integer(py, n, "n")?;
    let cap = samples::max_samples(d, oriented);
    match u64::try_from(n) {
        Ok(k) if k <= cap => Ok(usize::try_from(k).unwrap_or(0)),
        _ => Err(errors::value_error(
            py,
            "n",
            format!(
                "n must be 0 to {cap} (the set-points of {d} axes one call may return: \
                 MAX_SAMPLE_VALUES = {MAX_SAMPLE_VALUES} numbers), got {n}"
            ),
        )),
    }
}

/// `n` set-points of `d` axes from `next` (which writes p, v, a, j and
/// returns the time, the status and, for a stream with orientations, the
/// angular state), into columns allocated once, with the GIL released;
/// with `until_done`, up to the first `"done"`.
pub fn take_rows<F>(
    py: Python<'_>,
    n: usize,
    d: usize,
    oriented: bool,
    until_done: bool,
    mut next: F,
) -> Columns
where
    F: FnMut(&mut [f64], &mut [f64], &mut [f64], &mut [f64]) -> (f64, Status, Option<AngularState>)
        + Send,
{
    py.detach(move || {
        let mut c = Columns::new(n, d, oriented, true);
        let mut row = [[0.0; MAX_STREAM_AXES]; 4];
        for _ in 0..n {
            let [p, v, a, j] = &mut row;
            let (p, v, a, j) = (&mut p[..d], &mut v[..d], &mut a[..d], &mut j[..d]);
            let (t, status, orientation) = next(p, v, a, j);
            c.push(t, p, v, a, j);
            c.push_status(status);
            if oriented {
                c.push_orientation(orientation.as_ref());
            }
            if until_done && status == Status::Done {
                break;
            }
        }
        c.unsigned_zeros();
        c
    })
}

/// A sibling stream's `capacity` (way points that may be ahead of the
/// arm): 1 to `MAX_STREAM_CAPACITY`, 16 when `None`; else a `ValueError`
/// naming it.
pub fn sibling_capacity(py: Python<'_>, capacity: Option<&Bound<'_, PyAny>>) -> PyResult<usize> {
    let capacity = match capacity.filter(|c| !c.is_none()) {
        Some(c) => integer(py, c, "capacity")?,
        None => 16,
    };
    match usize::try_from(capacity) {
        Ok(c) if (1..=MAX_STREAM_CAPACITY).contains(&c) => Ok(c),
        _ => Err(errors::value_error(
            py,
            "capacity",
            format!("capacity must be 1 to {MAX_STREAM_CAPACITY}, got {capacity}"),
        )),
    }
}

/// `#[pymethods] impl $class { ... }` with the class's own methods and the
/// getters every stream class has (`status`, `time`, `time_to_end`,
/// `queued`, `period`, `shape`), for a class whose core stream is
/// `self.inner` and whose shape is `self.shape`.
macro_rules! stream_pymethods {
    ($class:ident { $($own:tt)* }) => {
        #[pymethods]
        impl $class {
            $($own)*

            /// ``"done"`` (at rest at the last way point), ``"moving"`` or
            /// ``"stopping"`` (carrying out :meth:`stop`), at :attr:`time`.
            #[getter]
            fn status(&self) -> &'static str {
                self.inner.status().name()
            }

            /// Time of the next set-point, ``k * period`` after ``k``
            /// set-points.
            #[getter]
            fn time(&self) -> f64 {
                self.inner.time()
            }

            /// Time left from :attr:`time` to the end of the motion known so
            /// far (0 at rest).
            #[getter]
            fn time_to_end(&self) -> f64 {
                self.inner.time_to_end()
            }

            /// Way points of the known motion not yet passed (in a
            /// :class:`Stream`, a blended way point counts as passed at the
            /// middle of its blend).
            #[getter]
            fn queued(&self) -> usize {
                self.inner.queued()
            }

            /// The set-point period in seconds.
            #[getter]
            fn period(&self) -> f64 {
                self.inner.period()
            }

            /// The shape, by name.
            #[getter]
            fn shape(&self) -> &'static str {
                self.shape.name()
            }
        }
    };
}
pub(crate) use stream_pymethods;

/// [`stream_pymethods!`] for a sibling stream (`ThroughStream`,
/// `TubeStream`), adding what the two share besides: `next` and `take`
/// (plain set-points: no piece, no orientation), `push` (its outcome by
/// name; the doc comments in `push: { ... }` say what it means for the
/// class), `stop` (documented by `stop: { ... }`) and `dim`.
macro_rules! sibling_pymethods {
    (
        $class:ident,
        push: { $(#[$push_doc:meta])* },
        stop: { $(#[$stop_doc:meta])* },
        { $($own:tt)* }
    ) => {
        $crate::streaming::stream_pymethods!($class {
            $($own)*

            $(#[$push_doc])*
            fn push(&mut self, py: Python<'_>, point: &Bound<'_, PyAny>) -> PyResult<&'static str> {
                let point = $crate::path::numbers(py, point, "point", false)?;
                let outcome = self.inner.push(&point).map_err($crate::errors::core(py))?;
                Ok(jerkplan::stream::PushOutcome::name(outcome))
            }

            /// The set-point of the next period, a :class:`SetPoint` (``t``,
            /// ``status``, ``p``, ``v``, ``a``, ``j``; ``piece`` is ``None``).
            /// At rest it repeats the last way point exactly, with zero
            /// velocity, acceleration and jerk.
            fn next(&mut self, py: Python<'_>) -> $crate::stream::SetPoint {
                let d = self.inner.dim();
                let [mut p, mut v, mut a, mut j] = [0; 4].map(|_| vec![0.0; d]);
                let sp = self.inner.next(&mut p, &mut v, &mut a, &mut j);
                $crate::stream::SetPoint::plain(py, sp.t, sp.status, [p, v, a, j])
            }

            /// The next ``n`` set-points at once (as ``n`` calls of
            /// :meth:`next`), filled in Rust with the GIL released: a
            /// :class:`Samples` with a ``status`` column. With
            /// ``until_done=True`` it stops after the first set-point whose
            /// status is ``"done"``.
            #[pyo3(signature = (n, until_done = false))]
            fn take(
                &mut self,
                py: Python<'_>,
                n: &Bound<'_, PyAny>,
                until_done: bool,
            ) -> PyResult<$crate::samples::Samples> {
                let d = self.inner.dim();
                let n = $crate::streaming::take_count(py, n, d, false)?;
                let stream = &mut self.inner;
                let cols = $crate::streaming::take_rows(py, n, d, false, until_done, |p, v, a, j| {
                    let sp = stream.next(p, v, a, j);
                    (sp.t, sp.status, None)
                });
                cols.into_samples(py, self.inner.period(), false)
            }

            $(#[$stop_doc])*
            fn stop(&mut self, py: Python<'_>) -> PyResult<()> {
                self.inner.stop().map_err($crate::errors::core(py))
            }

            /// Number of axes.
            #[getter]
            fn dim(&self) -> usize {
                self.inner.dim()
            }
        });
    };
}
pub(crate) use sibling_pymethods;
