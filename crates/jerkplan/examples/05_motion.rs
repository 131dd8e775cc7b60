//! Example 05 (Rust): seven joints re-targeted while they move, every joint
//! arriving together (design §10). The first motion goes from rest at home
//! towards `FIRST` on the straight line in joint space (`Sync::Phase`);
//! half way, the target changes to `SECOND` and `plan_motion` plans from
//! the joints' state there (positions, velocities, accelerations) with
//! `Sync::Time`. The limits are those `examples/05_iiwa.py` uses for the
//! KUKA iiwa (URDF velocity 10 rad/s; amax = vmax/1 s, jmax = 10·amax).
//!
//! ```text
//! cargo run --release -p jerkplan --example 05_motion
//! ```

use jerkplan::motion::{plan_motion, MotionLimits, MotionOptions, Sync, Target};
use jerkplan::tolerance::LIMIT_RELATIVE;
use jerkplan::{Limits, Shape};

const FIRST: [f64; 7] = [0.8, 0.6, -0.4, -1.2, 0.5, 0.9, -0.6];
const SECOND: [f64; 7] = [-0.6, 0.3, 0.7, -0.5, -0.8, -0.4, 1.0];

fn main() -> Result<(), jerkplan::Error> {
    let lim = Limits::new(10.0, 10.0, 100.0)?;
    let limits = MotionLimits::Same(lim);
    let options = |sync| MotionOptions {
        shape: Shape::Smooth,
        sync,
        duration: None,
    };
    let to_first = Target::Position {
        p2: &FIRST,
        v2: &[],
    };
    let m1 = plan_motion(
        &[0.0; 7],
        &[],
        &[],
        &to_first,
        &limits,
        options(Sync::Phase),
    )?;
    let t_switch = 0.5 * m1.duration();
    let (mut p, mut v, mut a, mut j) = ([0.0; 7], [0.0; 7], [0.0; 7], [0.0; 7]);
    m1.at(t_switch, &mut p, &mut v, &mut a, &mut j);
    println!(
        "motion 1: sync {}, {:.6} s; re-targeted at {t_switch:.6} s",
        m1.sync().name(),
        m1.duration()
    );
    let to_second = Target::Position {
        p2: &SECOND,
        v2: &[],
    };
    let m2 = plan_motion(&p, &v, &a, &to_second, &limits, options(Sync::Time))?;
    let alone: Vec<String> = m2
        .axis_durations()
        .iter()
        .map(|t| format!("{t:.3}"))
        .collect();
    println!(
        "motion 2: sync {}, {:.6} s (each joint alone: {})",
        m2.sync().name(),
        m2.duration(),
        alone.join(" ")
    );
    let mut worst: f64 = 0.0;
    for s in m2.samples(0.001)? {
        s.state(&mut p, &mut v, &mut a, &mut j);
        for k in 0..7 {
            worst = worst
                .max(v[k].abs() / lim.max_velocity())
                .max(a[k].abs() / lim.max_acceleration())
                .max(j[k].abs() / lim.max_jerk());
        }
    }
    println!("worst set-point ratio to a limit: {worst:.12}; end {p:?}");
    assert!(worst <= 1.0 + LIMIT_RELATIVE && p == SECOND);
    Ok(())
}
