//! jerkplan against Ruckig, the time-optimal reference (the `ruckig` crate,
//! C++ through cxx). The crate holds what needs Ruckig, so that the core
//! crate `jerkplan` builds its examples and tests without the C++ library:
//!
//! - `tests/ruckig_reference.rs`: `ConstantJerk` durations equal Ruckig's
//!   within 1e-9 relative; `Sine` and `Smooth` stay within their worst
//!   duration ratios (design §3).
//! - `tests/ruckig_anystate.rs`, `tests/ruckig_timed.rs`,
//!   `tests/ruckig_motion.rs`: the same from any state (design §8), with
//!   prescribed durations (design §9) and for many axes (design §10).
//! - `benches/segment.rs`, `anystate.rs`, `timed.rs`, `motion.rs`: time per
//!   plan, ours and Ruckig's, on the same inputs in one run.
//!
//! This library is what they share, written once:
//!
//! - [`ruckig`]: the adaptor from our requests to Ruckig's input, its
//!   `calculate`, and its own precision constants.
//! - [`requests`]: the random requests (the core crate's
//!   `tests/common/requests.rs`, included, not copied), the in-limit filter
//!   of Ruckig's brake, and the count and seed from the environment.
//! - [`timing`]: mean time per call, the median and worst over inputs, and
//!   the criterion group of the plan benches.
//!
//! ```text
//! cargo test --release -p jerkplan-reference -- --nocapture
//! cargo bench -p jerkplan-reference --bench segment
//! ```
#![forbid(unsafe_code)]

pub mod requests;
pub mod ruckig;
pub mod timing;
