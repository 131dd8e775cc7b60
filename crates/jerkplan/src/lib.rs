//! # jerkplan — real-time, jerk-bounded trajectories
//!
//! The core of jerkplan: Macfarlane & Croft's planner (as restated in the
//! thesis in `shared/seed/`, with the gaps filled in `SPEC.md`). Between two
//! way points it plans a cascade of at most seven quintics joined at at most
//! eight control points, shaped by an acceleration template ([`Shape`]),
//! near time-optimal under velocity, acceleration and jerk limits.
//!
//! The pipeline of SPEC §1 reads off the modules: [`limits`] → [`shape`] →
//! ramp (one velocity ramp) → peak (the exact peak velocity) → [`segment`]
//! (the case analysis of thesis §3.5) → [`quintic`] → [`sampling`]; through
//! many way points, [`path`] (straight lines, effective tightness,
//! look-ahead speed passes) with [`blend`] (eqs. 20–23) and [`orientation`];
//! online, [`stream`] (way points pushed while the arm moves, set-points at
//! a fixed period). Tolerances are named in [`tolerance`].
//!
//! `no_std`, no heap allocation, no `unsafe`, and no panic reachable from
//! any input: every failure is a typed [`Error`].
//!
//! ```
//! use jerkplan::{plan_segment, Limits, Shape};
//! let lim = Limits::new(1.0, 2.0, 10.0).unwrap();
//! let seg = plan_segment(0.0, 1.0, 0.0, 0.0, &lim, Shape::Sine).unwrap();
//! for s in seg.samples(0.001).unwrap() {
//!     assert!(s.state.v.abs() <= 1.0 * (1.0 + 1e-9));
//! }
//! ```
#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![deny(clippy::panic, clippy::unwrap_used, clippy::expect_used)]
// `!(x > 0.0)` is deliberate throughout: it is true for NaN, which is the
// point of writing it that way.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod blend;
pub mod error;
pub mod limits;
pub mod orientation;
pub mod path;
mod peak;
pub mod quintic;
mod ramp;
pub mod sampling;
pub mod segment;
pub mod shape;
pub mod stream;
pub mod tolerance;

pub use error::{Error, Field};
pub use limits::Limits;
pub use quintic::{Quintic, State};
pub use sampling::{PathSample, PathSamples, Sample, SampleTimes, Samples};
pub use segment::{plan_segment, Case, ControlPoint, Phase, Segment};
pub use shape::Shape;
