//! Random segment requests shared by the property tests, the Ruckig
//! reference, the benchmark and the instruction-count example (each includes
//! this file with `#[path]`). Distances and limits are log-uniform over six
//! orders of magnitude (1e-3 ..= 1e3), and the boundary speeds hit exact
//! zeros, the usable velocity limit and `v1 = v2` on purpose (Ruckig's
//! `fill_or_zero`), mirrored for negative distances.
#![allow(dead_code)]

use jerkplan::{Limits, Shape};

/// One planning request: `plan_segment(p1, p2, v1, v2, a1, &limits, shape)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Request {
    pub p1: f64,
    pub p2: f64,
    pub v1: f64,
    pub v2: f64,
    pub a1: f64,
    pub limits: Limits,
}

/// `10^(-3 + 6u)` for `u ∈ [0, 1]`: log-uniform on `[1e-3, 1e3]`.
pub fn log_scale(u: f64) -> f64 {
    10f64.powf(-3.0 + 6.0 * u.clamp(0.0, 1.0))
}

/// Raw random draws: eight numbers in `[0, 1)` and four selectors.
pub type Raw = ([f64; 8], [u8; 4]);

/// Builds a request for `shape` from raw draws.
///
/// Selectors: `s[0]` the distance (0: `D = 0`, else log-uniform, negative
/// half the time via `s[3]`); `s[1]`, `s[2]` the start and end speed
/// (0: zero, 1: the usable limit, 2: equal to the other one, else a
/// fraction of the usable limit, log-uniform or uniform).
pub fn make_request(shape: Shape, raw: Raw) -> Request {
    let (u, s) = raw;
    let vmax = log_scale(u[0]);
    let amax = log_scale(u[1]);
    let jmax = log_scale(u[2]);
    let limits = Limits::new(vmax, amax, jmax).expect("limits in range");
    let v_usable = shape.usable_max_velocity(&limits);
    let d = if s[0] % 16 == 0 { 0.0 } else { log_scale(u[3]) };
    let sign = if s[3] % 2 == 0 { 1.0 } else { -1.0 };
    let speed = |sel: u8, x: f64| match sel % 8 {
        0 => 0.0,
        1 => v_usable,
        // "log-uniform fraction": 1e-6 ..= 1 of the usable limit.
        3 | 4 => v_usable * 10f64.powf(-6.0 * x),
        _ => v_usable * x,
    };
    let v1 = speed(s[1], u[4]);
    let mut v2 = speed(s[2], u[5]);
    if s[2] % 8 == 2 {
        v2 = v1;
    }
    let p1 = match s[3] / 2 % 4 {
        0 => 0.0,
        1 => -log_scale(u[6]),
        _ => log_scale(u[6]),
    };
    // D = 0 with a velocity: the direction is the velocities' (both must then
    // share it, which `sign` ensures).
    Request {
        p1,
        p2: p1 + sign * d,
        v1: sign * v1,
        v2: sign * v2,
        a1: 0.0,
        limits,
    }
}

/// An any-state request (design §8): the limits and distance as
/// [`make_request`], but `v1`, `v2` and `a1` of either sign and independent
/// of the direction of travel, each an exact zero, exactly the limit, or a
/// uniform fraction of it (selectors `s[1]`, `s[2]`, and `s[0] / 16` for
/// `a1`). With `outside`, the start may also lie beyond the limits (up to
/// twice `vmax` and `amax`): the brake's cases.
pub fn make_anystate_request(raw: Raw, outside: bool) -> Request {
    let (u, s) = raw;
    let vmax = log_scale(u[0]);
    let amax = log_scale(u[1]);
    let jmax = log_scale(u[2]);
    let limits = Limits::new(vmax, amax, jmax).expect("limits in range");
    let d = if s[0] % 16 == 0 { 0.0 } else { log_scale(u[3]) };
    let sign = if s[3] % 2 == 0 { 1.0 } else { -1.0 };
    let reach = if outside { 2.0 } else { 1.0 };
    let value = |sel: u8, x: f64, limit: f64| match sel % 8 {
        0 => 0.0,
        1 => limit,
        2 => -limit,
        3 => limit * 10f64.powf(-6.0 * x) * if sel & 8 == 0 { 1.0 } else { -1.0 },
        _ => limit * reach * (2.0 * x - 1.0),
    };
    let v1 = value(s[1], u[4], vmax);
    let v2 = value(s[2], u[5], vmax).clamp(-vmax, vmax);
    let a1 = value(s[0] / 16, u[7], amax);
    let p1 = match s[3] / 2 % 4 {
        0 => 0.0,
        1 => -log_scale(u[6]),
        _ => log_scale(u[6]),
    };
    Request {
        p1,
        p2: p1 + sign * d,
        v1,
        v2,
        a1,
        limits,
    }
}

/// A small, dependency-free generator (SplitMix64) for the bench and the
/// example, where proptest is not wanted.
pub struct SplitMix(pub u64);

impl SplitMix {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    pub fn raw(&mut self) -> Raw {
        let mut u = [0.0; 8];
        for x in &mut u {
            *x = self.unit();
        }
        let b = self.next_u64().to_le_bytes();
        (u, [b[0], b[1], b[2], b[3]])
    }
}

/// `n` requests for `shape` that plan successfully, from a fixed seed.
pub fn random_feasible(shape: Shape, n: usize, seed: u64) -> Vec<Request> {
    let mut rng = SplitMix(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let r = make_request(shape, rng.raw());
        if plan(shape, &r).is_ok() {
            out.push(r);
        }
    }
    out
}

/// The `n` requests needing the most peak-solver iterations among `pool`
/// random feasible ones (fixed seed), hardest first.
pub fn hardest(shape: Shape, n: usize, pool: usize, seed: u64) -> Vec<Request> {
    let mut all: Vec<(u32, Request)> = random_feasible(shape, pool, seed)
        .into_iter()
        .map(|r| (plan(shape, &r).map_or(0, |s| s.solver_iterations()), r))
        .collect();
    all.sort_by_key(|x| std::cmp::Reverse(x.0));
    all.into_iter().take(n).map(|(_, r)| r).collect()
}

pub fn plan(shape: Shape, r: &Request) -> Result<jerkplan::Segment, jerkplan::Error> {
    jerkplan::plan_segment(r.p1, r.p2, r.v1, r.v2, r.a1, &r.limits, shape)
}
