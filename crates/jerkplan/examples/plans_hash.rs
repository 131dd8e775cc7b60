//! A hash of the plans (bit for bit: durations and states at fixed
//! fractions of each plan, or the error) of a fixed set of random requests
//! to every planner whose numbers a change to the shared solvers could
//! move: any-state segments (`plan_segment_from`), their reachable
//! durations and prescribed-duration plans (design §9), many-axis motions
//! (design §10) and tube paths (design §14), every shape. Two builds that
//! plan the same print the same lines; a change meant to leave every plan
//! that is planned today alone (a fix of a refusal) is checked by running
//! this before and after it.
//!
//! ```text
//! cargo run --release -p jerkplan --example plans_hash
//! ```

use jerkplan::motion::{plan_motion, MotionLimits, MotionOptions, Sync, Target};
use jerkplan::path::{AxisLimits, PathLimits};
use jerkplan::tube::{plan_tube, TubePiece};
use jerkplan::{
    plan_segment_from, plan_segment_timed, reachable_durations, Limits, Segment, Shape, State,
};

/// xorshift, as the stream bench's.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn log(&mut self, lo: f64, hi: f64) -> f64 {
        10f64.powf(lo + (hi - lo) * self.next())
    }
    /// `limit·(2u − 1)`, or an exact zero one time in five.
    fn within(&mut self, limit: f64) -> f64 {
        if self.next() < 0.2 {
            0.0
        } else {
            limit * (2.0 * self.next() - 1.0)
        }
    }
}

/// FNV-1a over the bits of every number and the bytes of every error.
struct Hash(u64, u64);
impl Hash {
    fn f(&mut self, x: f64) {
        self.0 ^= x.to_bits();
        self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
    }
    fn err(&mut self, e: &jerkplan::Error) {
        self.1 += 1;
        for b in format!("{e:?}").bytes() {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }
    fn segment(&mut self, s: &Segment) {
        let t = s.duration();
        self.f(t);
        for k in 0..=8 {
            let q = s.at(t * f64::from(k) / 8.0);
            for x in [q.p, q.v, q.a, q.j] {
                self.f(x);
            }
        }
    }
}

/// `(v, a)` shrunk until taking `a` to zero at `jmax` stays within `vmax`.
fn start_within(v: f64, a: f64, vmax: f64, jmax: f64) -> (f64, f64) {
    let (mut v, mut a) = (v, a);
    while (v + a * a.abs() / (2.0 * jmax)).abs() > vmax {
        v *= 0.5;
        a *= 0.5;
    }
    (v, a)
}

fn main() {
    let cases: usize = std::env::var("JERKPLAN_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_000);
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut h1, mut h2, mut h3) = (
        Hash(0xcbf2_9ce4_8422_2325, 0),
        Hash(0xcbf2_9ce4_8422_2325, 0),
        Hash(0xcbf2_9ce4_8422_2325, 0),
    );
    for i in 0..cases {
        let shape = Shape::ALL[i % 3];
        let lim = Limits::new(rng.log(-1.0, 1.0), rng.log(-1.0, 1.0), rng.log(0.0, 2.0)).unwrap();
        let vu = shape.usable_max_velocity(&lim);
        let (v1, a1) = start_within(
            rng.within(vu),
            rng.within(lim.max_acceleration()),
            vu,
            lim.max_jerk(),
        );
        let start = State {
            p: 2.0 * rng.next() - 1.0,
            v: v1,
            a: a1,
            j: 0.0,
        };
        let p2 = start.p
            + if rng.next() < 0.2 {
                0.0
            } else {
                4.0 * rng.next() - 2.0
            };
        let v2 = rng.within(vu);
        match plan_segment_from(&start, p2, v2, &lim, shape) {
            Ok(s) => h1.segment(&s),
            Err(e) => h1.err(&e),
        }
        match reachable_durations(&start, p2, v2, &lim, shape) {
            Ok(r) => {
                h1.f(r.minimum);
                let (lo, hi) = r.blocked.unwrap_or((0.0, 0.0));
                h1.f(lo);
                h1.f(hi);
                let t = r.minimum * (1.0 + 3.0 * rng.next());
                match plan_segment_timed(&start, p2, v2, &lim, shape, t) {
                    Ok(s) => h1.segment(&s),
                    Err(e) => h1.err(&e),
                }
            }
            Err(e) => h1.err(&e),
        }
        // Many axes, every sync, the same or per-axis limits.
        let n = 1 + i % 7;
        let sync = Sync::ALL[(i / 3) % 3];
        let (mut p1, mut w1, mut b1, mut q2, mut w2) = (vec![], vec![], vec![], vec![], vec![]);
        let (mut vm, mut am, mut jm) = (vec![], vec![], vec![]);
        let rest = rng.next() < 0.5;
        for _ in 0..n {
            let l = Limits::new(rng.log(-1.0, 1.0), rng.log(-1.0, 1.0), rng.log(0.0, 2.0)).unwrap();
            let vu = shape.usable_max_velocity(&l);
            let (v, a) = if rest {
                (0.0, 0.0)
            } else {
                start_within(
                    rng.within(vu),
                    rng.within(l.max_acceleration()),
                    vu,
                    l.max_jerk(),
                )
            };
            let p = 2.0 * rng.next() - 1.0;
            p1.push(p);
            w1.push(v);
            b1.push(a);
            q2.push(p + 4.0 * rng.next() - 2.0);
            w2.push(if rest { 0.0 } else { rng.within(vu) });
            vm.push(l.max_velocity());
            am.push(l.max_acceleration());
            jm.push(l.max_jerk());
        }
        let options = MotionOptions {
            shape,
            sync,
            duration: None,
        };
        let target = Target::Position { p2: &q2, v2: &w2 };
        let axis = AxisLimits::new(&vm, &am, &jm).unwrap();
        let same = MotionLimits::Same(Limits::new(vm[0], am[0], jm[0]).unwrap());
        for limits in [same, MotionLimits::PerAxis(axis)] {
            match plan_motion(&p1, &w1, &b1, &target, &limits, options) {
                Ok(m) => {
                    for s in m.profiles() {
                        h2.segment(s);
                    }
                }
                Err(e) => h2.err(&e),
            }
        }
    }
    // Tube paths: random 2-D and 3-D polylines of 3 to 5 points, norm and
    // per-axis limits, and the thesis §5.2 path over a sweep of δ.
    let mut thesis = vec![];
    for delta in [0.5, 1.0, 2.0, 3.3, 5.0, 7.0, 10.0] {
        thesis.push((
            vec![
                10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
            ],
            2usize,
            delta,
            (259.0, 890.0, 8900.0),
        ));
    }
    for _ in 0..cases / 100 {
        let dim = 2 + (rng.next() * 2.0) as usize;
        let n = 3 + (rng.next() * 3.0) as usize;
        let pts: Vec<f64> = (0..n * dim).map(|_| 4.0 * rng.next() - 2.0).collect();
        thesis.push((pts, dim, rng.log(-2.0, -0.5), (1.0, 2.0, 10.0)));
    }
    for (k, (pts, dim, delta, (v, a, j))) in thesis.iter().enumerate() {
        let (vs, as_, js) = (vec![*v; *dim], vec![*a; *dim], vec![*j; *dim]);
        let lims = [
            PathLimits::Norm(Limits::new(*v, *a, *j).unwrap()),
            PathLimits::PerAxis(AxisLimits::new(&vs, &as_, &js).unwrap()),
        ];
        for lim in &lims {
            let shape = Shape::ALL[k % 3];
            let mut storage = [TubePiece::default(); 9];
            match plan_tube(pts, *dim, lim, shape, *delta, &mut storage) {
                Ok(path) => {
                    let t = path.duration();
                    h3.f(t);
                    let (mut p, mut vv, mut aa, mut jj) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
                    for i in 0..=32 {
                        path.at(t * f64::from(i) / 32.0, &mut p, &mut vv, &mut aa, &mut jj);
                        for x in p.iter().chain(&vv).chain(&aa).chain(&jj) {
                            h3.f(*x);
                        }
                    }
                }
                Err(e) => h3.err(&e),
            }
        }
    }
    println!("segments {cases}: {:016x} ({} errors)", h1.0, h1.1);
    println!("motions {cases}: {:016x} ({} errors)", h2.0, h2.1);
    println!(
        "tubes {}: {:016x} ({} errors)",
        thesis.len() * 2,
        h3.0,
        h3.1
    );
}
