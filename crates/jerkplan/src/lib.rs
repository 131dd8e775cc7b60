//! # jerkplan — real-time, jerk-bounded trajectories
//!
//! The core of jerkplan: Macfarlane & Croft's planner ("Jerk-bounded
//! manipulator trajectory planning: design for real-time applications",
//! IEEE T-RA 19(1), 2003) with Lloyd & Hayward's blend (IJRR 12(4), 1993).
//! Between two way points it plans a cascade of at most seven quintics
//! joined at at most eight control points, shaped by an acceleration
//! template ([`Shape`]), near time-optimal under velocity, acceleration and
//! jerk limits.
//!
//! The mathematics, with every constant and how each promise is checked, is
//! in the repository's `docs/design.md`; "design §n" in these docs and the
//! comments cites its sections, "eq. n" and "thesis §n" the equations and
//! sections of the thesis that restates the method (design.md, references).
//!
//! The pipeline of design §1 reads off the modules: [`limits`] → [`shape`] →
//! ramp (one velocity ramp) → peak (the exact peak velocity) → [`segment`]
//! (the case analysis of thesis §3.5) → [`quintic`] → [`sampling`]; through
//! many way points, [`path`] (straight lines, effective tightness,
//! look-ahead speed passes) with [`blend`] (eqs. 20–23) and [`orientation`];
//! online, [`stream`] (way points pushed while the arm moves, set-points at
//! a fixed period), working in [`storage`] whose owner is a type parameter
//! (fixed arrays, the caller's slices, or the heap with the `alloc`
//! feature). Tolerances are named in [`tolerance`]. In joint space, [`motion`]
//! moves many axes synchronised (design §10) and [`through`] hits every way
//! point exactly with a sequence of such motions (design §12).
//!
//! `no_std`, no heap allocation (the `alloc` feature, implied by the default
//! `std`, only adds heap-owned storage for the bindings), no `unsafe`, and no
//! panic reachable from any input: every failure is a typed [`Error`].
//!
//! ```
//! use jerkplan::{plan_segment, Limits, Shape};
//! let lim = Limits::new(1.0, 2.0, 10.0).unwrap();
//! let seg = plan_segment(0.0, 1.0, 0.0, 0.0, 0.0, &lim, Shape::Sine).unwrap();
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

#[cfg(feature = "alloc")]
extern crate alloc;

mod anystate;
mod bend;
pub mod blend;
pub mod chain;
pub mod error;
pub mod limits;
pub mod motion;
pub mod orientation;
pub mod path;
mod peak;
pub mod quintic;
mod ramp;
mod resolution;
pub mod sampling;
pub mod segment;
pub mod shape;
pub mod spline;
pub mod storage;
pub mod stream;
pub mod through;
pub mod timed;
pub mod tolerance;
pub mod tube;
pub mod velocity;

pub use error::{Error, Field};
pub use limits::Limits;
pub use quintic::{Quintic, State};
pub use sampling::{PathSample, PathSamples, Sample, SampleTimes, Samples};
pub use segment::{plan_segment, plan_segment_from, Case, ControlPoint, Phase, Segment};
pub use shape::Shape;
pub use timed::{plan_segment_timed, reachable_durations, Reachable};
pub use velocity::{plan_velocity, plan_velocity_timed, reachable_velocity_durations};
