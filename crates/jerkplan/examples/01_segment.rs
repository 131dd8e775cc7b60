//! Example 01 (Rust): one segment, thesis §5.1 — 300 mm from rest to rest
//! under vmax 444.5 mm/s, amax 2540 mm/s², jmax 79760 mm/s³ (the case that
//! reaches both amax and vmax). Prints the case, the duration and the
//! control points; mirrored by `examples/01_segment.py`.
//!
//! ```text
//! cargo run --release -p jerkplan --example 01_segment
//! ```

use jerkplan::{plan_segment, Error, Limits, Shape};

fn main() -> Result<(), Error> {
    let limits = Limits::new(444.5, 2540.0, 79760.0)?;
    let seg = plan_segment(0.0, 300.0, 0.0, 0.0, 0.0, &limits, Shape::Sine)?;
    println!("case: {}", seg.case().name());
    println!("duration: {:.9} s", seg.duration());
    println!("peak velocity: {:.9} mm/s", seg.peak_velocity());
    println!("control points ({}):", seg.control_points().len());
    println!(
        "{:>12} {:>14} {:>14} {:>14}",
        "t [s]", "p [mm]", "v [mm/s]", "a [mm/s^2]"
    );
    for cp in seg.control_points() {
        println!(
            "{:>12.9} {:>14.9} {:>14.9} {:>14.9}",
            cp.t, cp.p, cp.v, cp.a
        );
    }
    Ok(())
}
