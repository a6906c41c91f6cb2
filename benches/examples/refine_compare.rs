//! One run of each refinement bench input through petal and Triangle 1.6
//! (`triangle-rs`): Steiner points, smallest angle and time, side by side.
//! `cargo run --release -p petal-benches --example refine_compare`.
//! criterion's `refine` groups are the measurement of record for time.

#[path = "../benches/refine_inputs.rs"]
mod refine_inputs;

use refine_inputs::{cases, petal_refine_run, triangle_refine};
use std::time::Instant;

fn main() {
    let only = std::env::args().nth(1).unwrap_or_default();
    for case in cases() {
        if !case.name.contains(&only) {
            continue;
        }
        let t = Instant::now();
        let p = petal_refine_run(&case);
        let pt = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let tr = triangle_refine(&case);
        let tt = t.elapsed().as_secs_f64();
        println!(
            "{:<22} petal: {:>7} Steiner, {:>8} triangles, min angle {:6.2}, {:7.3} s | Triangle: {:>7} Steiner, {:>8} triangles, min angle {:6.2}, {:7.3} s | time ratio {:.2}, Steiner ratio {:.2}",
            case.name, p.steiner, p.triangles, p.min_angle, pt, tr.steiner, tr.triangles, tr.min_angle, tt, pt / tt, p.steiner as f64 / tr.steiner.max(1) as f64
        );
    }
}
