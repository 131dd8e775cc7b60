//! Shared checks of the design §7 promises on a planned segment.
#![allow(dead_code)]

use jerkplan::tolerance::LIMIT_RELATIVE;
use jerkplan::{Limits, Segment};

/// What a check found: the worst ratios to the limits and the worst
/// discontinuities, for reporting.
#[derive(Debug, Default, Clone, Copy)]
pub struct Report {
    pub v_ratio: f64,
    pub a_ratio: f64,
    pub j_ratio: f64,
}

impl Report {
    pub fn merge(&mut self, o: Report) {
        self.v_ratio = self.v_ratio.max(o.v_ratio);
        self.a_ratio = self.a_ratio.max(o.a_ratio);
        self.j_ratio = self.j_ratio.max(o.j_ratio);
    }
}

/// Checks limits by the analytic extrema of every quintic and by `dense`
/// samples per piece, continuity of p, v, a at every control point, and the
/// exact end conditions. Panics with the failing numbers.
pub fn check_segment(
    seg: &Segment,
    p1: f64,
    p2: f64,
    v1: f64,
    v2: f64,
    lim: &Limits,
    dense: usize,
) -> Report {
    let (vm, am, jm) = (lim.max_velocity(), lim.max_acceleration(), lim.max_jerk());
    let mut r = Report::default();
    let scale_p = p1
        .abs()
        .max(p2.abs())
        .max((p2 - p1).abs())
        .max(f64::MIN_POSITIVE);
    let pieces = seg.pieces();
    assert!(
        !pieces.is_empty() && pieces.len() <= 7,
        "{} pieces",
        pieces.len()
    );
    let cps = seg.control_points();
    assert_eq!(cps.len(), pieces.len() + 1);
    for (i, q) in pieces.iter().enumerate() {
        assert!(q.duration >= 0.0 && q.duration.is_finite());
        // Analytic extrema.
        r.v_ratio = r.v_ratio.max(q.max_abs_velocity() / vm);
        r.a_ratio = r.a_ratio.max(q.max_abs_acceleration() / am);
        r.j_ratio = r.j_ratio.max(q.max_abs_jerk() / jm);
        // Dense samples.
        for k in 0..=dense {
            let tau = q.duration * k as f64 / dense as f64;
            let s = q.at_local(tau);
            r.v_ratio = r.v_ratio.max(s.v.abs() / vm);
            r.a_ratio = r.a_ratio.max(s.a.abs() / am);
            r.j_ratio = r.j_ratio.max(s.j.abs() / jm);
        }
        // Continuity: the end of this piece is the next control point.
        let end = q.at_local(q.duration);
        let cp = cps[i + 1];
        let vs = vm.max(v1.abs()).max(v2.abs());
        assert!(
            (end.p - cp.p).abs() <= 1e-12 * scale_p + 1e-9 * vs * seg.duration(),
            "p jump at control point {}: {} vs {} ({seg:?})",
            i + 1,
            end.p,
            cp.p
        );
        assert!(
            (end.v - cp.v).abs() <= 1e-9 * vs,
            "v jump at {}: {} vs {}",
            i + 1,
            end.v,
            cp.v
        );
        assert!(
            (end.a - cp.a).abs() <= 1e-9 * am,
            "a jump at {}: {} vs {}",
            i + 1,
            end.a,
            cp.a
        );
        // And the start of the next piece is the same control point.
        if let Some(n) = pieces.get(i + 1) {
            let s = n.at_local(0.0);
            assert!((s.p - cp.p).abs() <= 1e-12 * scale_p);
            assert_eq!(s.v, cp.v);
            assert_eq!(s.a, cp.a);
            assert!((n.t0 - cp.t).abs() <= 1e-12 * seg.duration());
        }
    }
    let tol = 1.0 + LIMIT_RELATIVE;
    assert!(r.v_ratio <= tol, "velocity {} x vmax: {seg:?}", r.v_ratio);
    assert!(
        r.a_ratio <= tol,
        "acceleration {} x amax: {seg:?}",
        r.a_ratio
    );
    assert!(r.j_ratio <= tol, "jerk {} x jmax: {seg:?}", r.j_ratio);
    // End conditions.
    let first = cps[0];
    let last = *cps.last().unwrap();
    assert_eq!((first.t, first.p, first.v, first.a), (0.0, p1, v1, 0.0));
    assert_eq!((last.p, last.v, last.a), (p2, v2, 0.0));
    assert_eq!(last.t, seg.duration());
    let end = seg.at(seg.duration());
    assert_eq!((end.p, end.v, end.a), (p2, v2, 0.0));
    // The last quintic itself lands on the way point to round-off.
    let q = pieces
        .last()
        .unwrap()
        .at_local(pieces.last().unwrap().duration);
    assert!((q.p - p2).abs() <= 1e-12 * scale_p, "p(T) {} vs {p2}", q.p);
    assert!((q.v - v2).abs() <= 1e-9 * vm, "v(T) {} vs {v2}", q.v);
    assert!(q.a.abs() <= 1e-9 * am, "a(T) {}", q.a);
    r
}

/// [`check_segment`] for an any-state request (design §8): the first control
/// point is the start state `(p1, v1, a1)`, the last `(p2, v2, 0)`; limits
/// by analytic extrema and `dense` samples per piece on every piece but a
/// brake's (a start outside the limits is only brought inside by it), where
/// the acceleration must not grow beyond the start's, nor the speed beyond
/// `|v1| + a1²/(2 jmax)`;
/// continuity of p, v, a at every control point.
#[allow(clippy::too_many_arguments)]
pub fn check_any(
    seg: &Segment,
    p1: f64,
    p2: f64,
    v1: f64,
    v2: f64,
    a1: f64,
    lim: &Limits,
    dense: usize,
) -> Report {
    let r = (p1, p2, v1, v2, a1, lim);
    let (vm, am, jm) = (lim.max_velocity(), lim.max_acceleration(), lim.max_jerk());
    let mut rep = Report::default();
    let scale_p = p1
        .abs()
        .max(p2.abs())
        .max((p2 - p1).abs())
        .max(f64::MIN_POSITIVE);
    let pieces = seg.pieces();
    let phases = seg.phases();
    assert!(!pieces.is_empty() && pieces.len() <= jerkplan::segment::MAX_PIECES);
    let cps = seg.control_points();
    assert_eq!(cps.len(), pieces.len() + 1);
    let vs = vm.max(v1.abs()).max(v2.abs());
    let as_ = am.max(a1.abs());
    // What a brake cannot avoid: the speed still grows while the
    // acceleration is taken to zero at jmax.
    let v_brake = vs.max(v1.abs() + a1 * a1 / (2.0 * jm));
    // The speed scale of position round-off: every speed the plan passes.
    let tol = 1.0 + LIMIT_RELATIVE;
    for (i, q) in pieces.iter().enumerate() {
        // Only the empty segment (nothing to do) has a zero-length piece.
        assert!(
            (q.duration > 0.0 || seg.case() == jerkplan::Case::Empty) && q.duration.is_finite(),
            "{seg:?}"
        );
        let brake = phases[i] == jerkplan::Phase::Brake;
        // After a brake, the speed it ends at is its round-off, relative to
        // the speed it swung through (a brake far outside the limits).
        let (vl, al) = if brake {
            (v_brake, as_)
        } else {
            (vm + 1e-12 * v_brake, am)
        };
        let mut v = q.max_abs_velocity() / vl;
        let mut a = q.max_abs_acceleration() / al;
        let mut j = q.max_abs_jerk() / jm;
        for k in 0..=dense {
            let s = q.at_local(q.duration * k as f64 / dense as f64);
            v = v.max(s.v.abs() / vl);
            a = a.max(s.a.abs() / al);
            j = j.max(s.j.abs() / jm);
        }
        assert!(v <= tol, "piece {i}: velocity {v} x limit: {r:?} {seg:?}");
        assert!(
            a <= tol,
            "piece {i}: acceleration {a} x limit: {r:?} {seg:?}"
        );
        assert!(j <= tol, "piece {i}: jerk {j} x jmax: {r:?} {seg:?}");
        if !brake {
            rep.v_ratio = rep.v_ratio.max(v);
            rep.a_ratio = rep.a_ratio.max(a);
            rep.j_ratio = rep.j_ratio.max(j);
        }
        let end = q.at_local(q.duration);
        let cp = cps[i + 1];
        assert!(
            (end.p - cp.p).abs() <= 1e-12 * scale_p + 1e-9 * vs * seg.duration(),
            "p jump at control point {}: {} vs {} ({r:?} {seg:?})",
            i + 1,
            end.p,
            cp.p
        );
        assert!(
            (end.v - cp.v).abs() <= 1e-9 * vs,
            "v jump at {}: {} vs {} ({r:?} {seg:?})",
            i + 1,
            end.v,
            cp.v
        );
        assert!(
            (end.a - cp.a).abs() <= 1e-9 * as_,
            "a jump at {}: {} vs {} ({r:?} {seg:?})",
            i + 1,
            end.a,
            cp.a
        );
        if let Some(n) = pieces.get(i + 1) {
            let s = n.at_local(0.0);
            assert!((s.p - cp.p).abs() <= 1e-12 * scale_p);
            assert_eq!(s.v, cp.v);
            assert_eq!(s.a, cp.a);
            assert!((n.t0 - cp.t).abs() <= 1e-12 * seg.duration());
        }
    }
    let first = cps[0];
    assert_eq!((first.t, first.p, first.v, first.a), (0.0, p1, v1, a1));
    let s0 = seg.at(0.0);
    assert_eq!((s0.p, s0.v, s0.a), (p1, v1, a1));
    let last = *cps.last().unwrap();
    assert_eq!((last.p, last.v, last.a), (p2, v2, 0.0));
    assert_eq!(last.t, seg.duration());
    let end = seg.at(seg.duration());
    assert_eq!((end.p, end.v, end.a), (p2, v2, 0.0));
    rep
}

/// A seeded xorshift64* generator, so that a failing random case can be
/// replayed from its seed (the tests' random states and stop ticks).
pub struct Rng(pub u64);

impl Rng {
    /// A number in `[0, 1)`.
    pub fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The Euclidean norm.
pub fn norm(x: &[f64]) -> f64 {
    x.iter().map(|a| a * a).sum::<f64>().sqrt()
}
