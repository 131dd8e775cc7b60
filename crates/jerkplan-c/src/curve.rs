//! What motions, paths, through paths and tube paths share at the
//! boundary: every axis evaluated at a time into the caller's `dim`-long
//! arrays (`jp_*_at`), and fixed-period samples into row-major arrays by
//! the core's one sampling rule (`jp_*_sample`). One body each, so the four
//! kinds cannot drift apart in their checks or their buffer protocol.

use jerkplan::motion::Motion;
use jerkplan::path::Path;
use jerkplan::through::Through;
use jerkplan::tube::Tube;
use jerkplan::{Error, Field, SampleTimes};

use crate::boundary::{optional_output, write_out, Failure};
use crate::error::jp_error;

/// A trajectory of `dim` axes over `[0, duration]`, evaluated at any time.
pub(crate) trait Curve {
    /// The axis count.
    fn dim(&self) -> usize;
    /// The duration in seconds.
    fn duration(&self) -> f64;
    /// Every axis's state at `t` into the arrays (each `dim` long, or
    /// empty: not wanted).
    fn eval(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]);
}

impl Curve for Motion {
    fn dim(&self) -> usize {
        self.axes()
    }
    fn duration(&self) -> f64 {
        Motion::duration(self)
    }
    fn eval(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        self.at(t, p, v, a, j);
    }
}

impl Curve for Path<'_> {
    fn dim(&self) -> usize {
        Path::dim(self)
    }
    fn duration(&self) -> f64 {
        Path::duration(self)
    }
    fn eval(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        // The piece it returns is for `jp_path_pieces`, not wanted here.
        let _ = self.at(t, p, v, a, j);
    }
}

impl Curve for Through<'_> {
    fn dim(&self) -> usize {
        Through::dim(self)
    }
    fn duration(&self) -> f64 {
        Through::duration(self)
    }
    fn eval(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        self.at(t, p, v, a, j);
    }
}

impl Curve for Tube<'_> {
    fn dim(&self) -> usize {
        Tube::dim(self)
    }
    fn duration(&self) -> f64 {
        Tube::duration(self)
    }
    fn eval(&self, t: f64, p: &mut [f64], v: &mut [f64], a: &mut [f64], j: &mut [f64]) {
        self.at(t, p, v, a, j);
    }
}

/// `JP_WRONG_LENGTH` on the dimension unless `dim` is the curve's.
pub(crate) fn same_dim(c: &impl Curve, dim: usize) -> Result<(), Failure> {
    if dim != c.dim() {
        return Err(Error::WrongLength {
            field: Field::Dimension,
            expected: c.dim(),
            actual: dim,
        }
        .into());
    }
    Ok(())
}

/// The body of every `jp_*_at`: `dim` checked, then each non-NULL array
/// gets `dim` values.
///
/// # Safety
/// Each of `p`, `v`, `a`, `j` is NULL or valid for writes of `dim` doubles.
pub(crate) unsafe fn at(
    c: &impl Curve,
    t: f64,
    [p, v, a, j]: [*mut f64; 4],
    dim: usize,
) -> Result<(), Failure> {
    same_dim(c, dim)?;
    // SAFETY: forwarded contracts (dim doubles each).
    let (p, v, a, j) = unsafe {
        (
            optional_output(p, dim)?,
            optional_output(v, dim)?,
            optional_output(a, dim)?,
            optional_output(j, dim)?,
        )
    };
    c.eval(t, p, v, a, j);
    Ok(())
}

/// The body of every `jp_*_sample`: `t = k·period` below `T − ε·period`,
/// then `T` (the core's [`SampleTimes`]); sample `k`'s time to `t[k]`, its
/// state to row `k` (`dim` values) of `p`, `v`, `a`, `j`. `*n` is always
/// set to the count (`SIZE_MAX` with `JP_TOO_MANY_SAMPLES` when it could
/// not be in memory); `cap == 0` with every array NULL only asks for it;
/// `cap < *n` is `JP_BUFFER_TOO_SMALL` and writes nothing.
///
/// # Safety
/// `t` is NULL or valid for writes of `cap` doubles; each of `p`, `v`,
/// `a`, `j` is NULL or valid for writes of `cap·dim` doubles; `n` is NULL
/// or writable.
pub(crate) unsafe fn sample(
    c: &impl Curve,
    period: f64,
    t: *mut f64,
    [p, v, a, j]: [*mut f64; 4],
    dim: usize,
    cap: usize,
    n: *mut usize,
) -> Result<(), Failure> {
    same_dim(c, dim)?;
    let per_sample = dim.saturating_mul(4).saturating_add(1);
    // SAFETY: forwarded contract.
    let count =
        unsafe { crate::segment::count_that_fits::<f64>(c.duration(), period, per_sample, n) }?;
    // SAFETY: forwarded contract.
    unsafe { write_out(n, "n (the element count) is NULL", count) }?;
    let wanted = [t, p, v, a, j].iter().any(|x| !x.is_null());
    if cap == 0 && !wanted {
        return Ok(());
    }
    if cap < count {
        return Err(Failure::Binding(
            jp_error::JP_BUFFER_TOO_SMALL,
            "buffer too small: *n holds the number of samples needed",
        ));
    }
    // count·dim fits: count_that_fits bounded count·(4·dim + 1) doubles.
    let rows = count * dim;
    // SAFETY: forwarded contracts: t holds cap ≥ count doubles, the others
    // cap·dim ≥ rows.
    let (ts, ps, vs, as_, js) = unsafe {
        (
            optional_output(t, count)?,
            optional_output(p, rows)?,
            optional_output(v, rows)?,
            optional_output(a, rows)?,
            optional_output(j, rows)?,
        )
    };
    for (k, tk) in SampleTimes::new(c.duration(), period)?
        .enumerate()
        .take(count)
    {
        if let Some(x) = ts.get_mut(k) {
            *x = tk;
        }
        c.eval(
            tk,
            row(ps, k, dim),
            row(vs, k, dim),
            row(as_, k, dim),
            row(js, k, dim),
        );
    }
    Ok(())
}

/// Row `k` of `dim` values of a row-major array; an empty array (a NULL
/// output) gives an empty row, which every curve's `at` leaves alone.
fn row(s: &mut [f64], k: usize, dim: usize) -> &mut [f64] {
    s.get_mut(k * dim..(k + 1) * dim).unwrap_or(&mut [])
}
