//! A hash of every set-point (p, v, a, j and t, bit for bit) of `stop()`s
//! made inside blends (design §5, "Stopping inside a blend"), from the
//! stop's tick to rest, and of what each `stop()` returned: at every 2nd
//! tick of each blend of the thesis §5.2 path (every shape, norm and
//! per-axis limits), of the 7-joint arm's blend (the points of
//! `tests/stop_in_blend.rs`, every shape), and of a random blend of each
//! of 24 seeded random paths (2-, 3-, 6- and 7-D, every shape, norm and
//! per-axis limits). Two builds that plan the same print the same line; a
//! change meant to leave the stops alone (a speed change of `Brake::plan`)
//! is checked by running this before and after it. The last three lines
//! hash each shape's stops alone (`sine`, `smooth`, `constant-jerk`): a
//! change meant for one shape leaves the other two lines as they were.
//!
//! ```text
//! cargo run --release -p jerkplan --example blend_stop_hash
//! cargo run --release -p jerkplan --example blend_stop_hash -- --list
//! ```
//!
//! With `--list`, each stop's ticks from `stop()` to rest, one a line (to
//! compare two builds stop by stop where the hashes differ).

use jerkplan::path::{plan_path, AxisLimits, PathLimits, PathOptions, PieceKind, WaypointPlan};
use jerkplan::stream::{ArrayBuffers, Status, Stream, StreamLimits};
use jerkplan::{Limits, Shape};

/// xorshift, as the stream bench's.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// FNV-1a over the bits of every number, and counts.
struct Hash {
    h: u64,
    /// The same hash over each shape's stops alone (`Shape::ALL`'s order),
    /// to tell which shape's stops changed.
    per: [u64; 3],
    /// The shape of the stops being hashed: an index into `per`.
    cur: usize,
    stops: usize,
    ticks: u64,
    list: bool,
}

impl Hash {
    fn mix(&mut self, x: u64) {
        self.h ^= x;
        self.h = self.h.wrapping_mul(0x0100_0000_01b3);
        if let Some(p) = self.per.get_mut(self.cur) {
            *p ^= x;
            *p = p.wrapping_mul(0x0100_0000_01b3);
        }
    }
}

/// `stop()` at every `every`-th tick of each blend (or, with `pick`, of
/// the blend of that index modulo their count) of the path through `pts`,
/// every way point pushed first, 1 kHz; every set-point to rest hashed.
#[allow(clippy::too_many_arguments)]
fn blends<const D: usize>(
    hash: &mut Hash,
    pts: &[f64],
    path_lim: &PathLimits,
    stream_lim: StreamLimits,
    tightness: f64,
    shape: Shape,
    dt: f64,
    every: u64,
    pick: Option<usize>,
) {
    hash.cur = Shape::ALL.iter().position(|s| *s == shape).unwrap_or(0);
    let opts = PathOptions {
        tightness,
        shape,
        ..Default::default()
    };
    let mut slots = vec![WaypointPlan::default(); pts.len() / D];
    let Ok(path) = plan_path(pts, D, path_lim, &opts, &mut slots) else {
        hash.mix(1);
        return;
    };
    let all: Vec<_> = path
        .pieces()
        .filter(|p| p.kind == PieceKind::Blend && p.end > p.start)
        .collect();
    let chosen: Vec<_> = match pick {
        None => all,
        Some(i) if !all.is_empty() => vec![all[i % all.len()]],
        Some(_) => Vec::new(),
    };
    let mut s = Stream::new(
        ArrayBuffers::<D, 8>::new(),
        stream_lim,
        dt,
        shape,
        tightness,
        &pts[..D],
    )
    .unwrap();
    for w in pts[D..].chunks(D) {
        s.push(w, None, None).unwrap();
    }
    let (mut p, mut v, mut a, mut j) = ([0.0; D], [0.0; D], [0.0; D], [0.0; D]);
    for b in chosen {
        // Ticks from the blend's start to its end; the stream is advanced
        // once, each stop made on a copy.
        let k0 = (b.start / dt).floor() as u64;
        let k1 = (b.end / dt).ceil() as u64;
        let mut k = 0u64;
        let mut run = s.clone();
        while k < k0 {
            run.next(&mut p, &mut v, &mut a, &mut j);
            k += 1;
        }
        while k <= k1 {
            if (k - k0) % every == 0 {
                let mut c = run.clone();
                let r = c.stop();
                hash.mix(match r {
                    Ok(n) => n as u64,
                    Err(_) => u64::MAX,
                });
                hash.stops += 1;
                let before = hash.ticks;
                loop {
                    let sp = c.next(&mut p, &mut v, &mut a, &mut j);
                    for x in p.iter().chain(&v).chain(&a).chain(&j) {
                        hash.mix(x.to_bits());
                    }
                    hash.mix(sp.t.to_bits());
                    hash.ticks += 1;
                    if sp.status == Status::Done {
                        break;
                    }
                }
                if hash.list {
                    println!("{} {}", hash.stops, hash.ticks - before);
                }
            }
            if run.next(&mut p, &mut v, &mut a, &mut j).status == Status::Done {
                break;
            }
            k += 1;
        }
    }
}

/// A random path of 3–6 way points in `D` axes, as `tests/stop_in_blend.rs`
/// builds them (scale 0.1–10, limits scale·(1, 5, 50), per axis 0.3–1 of
/// those), one of its blends stopped at every 2nd tick.
fn random<const D: usize>(hash: &mut Hash, rng: &mut Rng, shape: Shape, per_axis: bool) {
    let scale = 0.1 * 100f64.powf(rng.next());
    let lim = Limits::new(scale, 5.0 * scale, 50.0 * scale).unwrap();
    let n = 3 + (rng.next() * 4.0) as usize;
    let pts: Vec<f64> = (0..n * D)
        .map(|_| (6.0 * rng.next() - 3.0) * scale)
        .collect();
    let tight = (0.2 + 0.8 * rng.next()) * scale;
    let mut axes = [[0.0; D]; 3];
    for (k, row) in axes.iter_mut().enumerate() {
        for x in row.iter_mut() {
            *x = [lim.max_velocity(), lim.max_acceleration(), lim.max_jerk()][k]
                * (0.3 + 0.7 * rng.next());
        }
    }
    let pick = (rng.next() * 8.0) as usize;
    let dt = 1e-3 * lim.max_acceleration() / lim.max_jerk() * 10.0;
    let (path_lim, stream_lim) = if per_axis {
        (
            PathLimits::PerAxis(AxisLimits::new(&axes[0], &axes[1], &axes[2]).unwrap()),
            StreamLimits::per_axis(&axes[0], &axes[1], &axes[2]).unwrap(),
        )
    } else {
        (PathLimits::Norm(lim), StreamLimits::Norm(lim))
    };
    blends::<D>(
        hash,
        &pts,
        &path_lim,
        stream_lim,
        tight,
        shape,
        dt,
        2,
        Some(pick),
    );
}

// 3.14 rad/s is the arm's joint speed limit (scripts/stop_table.py), not π.
#[allow(clippy::approx_constant)]
fn main() {
    let mut hash = Hash {
        h: 0xcbf2_9ce4_8422_2325,
        per: [0xcbf2_9ce4_8422_2325; 3],
        cur: 0,
        stops: 0,
        ticks: 0,
        list: std::env::args().any(|a| a == "--list"),
    };
    // The thesis §5.2 path, thesis limits, tightness 10 mm.
    let (v, a, j) = (259.0, 890.0, 8900.0);
    let lim = Limits::new(v, a, j).unwrap();
    let pts = [
        10.0, 10.0, 2.0, 80.0, 100.0, 100.0, 150.0, 50.0, 100.0, 10.0,
    ];
    for shape in Shape::ALL {
        blends::<2>(
            &mut hash,
            &pts,
            &PathLimits::Norm(lim),
            StreamLimits::Norm(lim),
            10.0,
            shape,
            1e-3,
            2,
            None,
        );
        let (va, aa, ja) = ([v; 2], [a; 2], [j; 2]);
        blends::<2>(
            &mut hash,
            &pts,
            &PathLimits::PerAxis(AxisLimits::new(&va, &aa, &ja).unwrap()),
            StreamLimits::per_axis(&va, &aa, &ja).unwrap(),
            10.0,
            shape,
            1e-3,
            2,
            None,
        );
    }
    let section = (hash.h, hash.stops);
    // The 7-joint arm of `tests/stop_in_blend.rs`.
    let (v, a, j) = (
        [1.71, 1.71, 1.75, 2.27, 2.44, 3.14, 3.14],
        [8.0, 8.0, 8.0, 8.0, 10.0, 10.0, 10.0],
        [40.0, 40.0, 40.0, 40.0, 50.0, 50.0, 50.0],
    );
    let mut pts = vec![0.0; 7];
    pts.extend([1.5, -0.3, 0.4, -1.2, 0.6, 1.4, -0.5]);
    pts.extend([2.5, -1.5, 2.0, -1.8, 2.2, 1.9, -2.6]);
    for shape in Shape::ALL {
        blends::<7>(
            &mut hash,
            &pts,
            &PathLimits::PerAxis(AxisLimits::new(&v, &a, &j).unwrap()),
            StreamLimits::per_axis(&v, &a, &j).unwrap(),
            0.3,
            shape,
            1e-3,
            2,
            None,
        );
    }
    let arm = (hash.h, hash.stops - section.1);
    let mut rng = Rng(0x5DEE_CE66_D1CE_4E5B);
    for i in 0..24 {
        let shape = Shape::ALL[i % 3];
        let per_axis = i / 3 % 2 == 1;
        match i / 6 % 4 {
            0 => random::<2>(&mut hash, &mut rng, shape, per_axis),
            1 => random::<3>(&mut hash, &mut rng, shape, per_axis),
            2 => random::<6>(&mut hash, &mut rng, shape, per_axis),
            _ => random::<7>(&mut hash, &mut rng, shape, per_axis),
        }
    }
    println!(
        "§5.2 {:016x} ({} stops), arm {:016x} ({} stops), all {:016x} ({} stops, {} set-points)",
        section.0, section.1, arm.0, arm.1, hash.h, hash.stops, hash.ticks
    );
    for (shape, h) in Shape::ALL.iter().zip(hash.per) {
        println!("{} {h:016x}", shape.name());
    }
}
