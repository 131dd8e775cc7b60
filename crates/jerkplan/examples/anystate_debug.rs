//! Plans one any-state request from the command line and prints it:
//! `cargo run --release -p jerkplan --example anystate_debug -- SHAPE P1 P2 V1 V2 A1 VMAX AMAX JMAX`.
use jerkplan::{plan_segment, Limits, Shape};

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let shape = Shape::from_name(&a[0]).expect("shape");
    let x: Vec<f64> = a[1..].iter().map(|s| s.parse().expect("number")).collect();
    let lim = Limits::new(x[5], x[6], x[7]).expect("limits");
    match plan_segment(x[0], x[1], x[2], x[3], x[4], &lim, shape) {
        Ok(seg) => {
            println!(
                "duration {} case {:?} v_peak {}",
                seg.duration(),
                seg.case(),
                seg.peak_velocity()
            );
            for (q, ph) in seg.pieces().iter().zip(seg.phases()) {
                let e = q.at_local(q.duration);
                println!(
                    "{:>22} t0 {:.6e} h {:.6e} end p {:.9e} v {:.6e} a {:.6e}",
                    ph.name(),
                    q.t0,
                    q.duration,
                    e.p,
                    e.v,
                    e.a
                );
            }
        }
        Err(e) => println!("error {e:?}"),
    }
}
