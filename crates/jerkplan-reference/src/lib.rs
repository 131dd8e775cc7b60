//! jerkplan against Ruckig, the time-optimal reference (the `ruckig` crate,
//! C++ through cxx). This crate has no code of its own: it holds what needs
//! Ruckig, so that the core crate `jerkplan` builds its examples and tests
//! without the C++ library.
//!
//! - `tests/ruckig_reference.rs`: `ConstantJerk` durations equal Ruckig's
//!   within 1e-9 relative; `Sine` and `Smooth` stay within their worst
//!   duration ratios (docs/design.md §3).
//! - `benches/segment.rs`: time per plan, ours and Ruckig's, on the same
//!   inputs in one run.
//!
//! The shared helpers (`check_segment`, the request generator) are the core
//! crate's `tests/common/`, included by path.
//!
//! ```text
//! cargo test --release -p jerkplan-reference -- --nocapture
//! cargo bench -p jerkplan-reference --bench segment
//! ```
#![no_std]
#![forbid(unsafe_code)]
