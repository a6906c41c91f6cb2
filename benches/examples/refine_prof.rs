//! One petal refinement (off-centres with relocation, the CLI's rules; with
//! a second argument `acute`, the locally optimal points; `unmoved`, the
//! off-centres without relocation) per bench case whose name
//! contains the filter, timed by phase (the constrained Delaunay build, the
//! refiner's set-up, the refinement): a small driver for `perf record` and
//! `valgrind --tool=callgrind`. With `triangle` as the second argument it
//! runs Triangle 1.6 instead, for the same counts of the reference.
//! `cargo run --release -p petal-benches --example refine_prof [filter] [acute|unmoved|triangle]`.
#[path = "../benches/refine_inputs.rs"]
mod refine_inputs;

use std::time::Instant;

use petal_refine::{Placement, Refiner};
use petal_update::pslg::{build_pslg, PslgOptions};

fn main() {
    let filter = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "smooth_1e5_q30".into());
    let engine = std::env::args().nth(2);
    let acute = engine.as_deref() == Some("acute");
    for case in &refine_inputs::cases_named(&filter) {
        if engine.as_deref() == Some("triangle") {
            let t = Instant::now();
            let o = refine_inputs::triangle_refine(case);
            println!(
                "{}: Triangle, {} Steiner in {:.3} s",
                case.name,
                o.steiner,
                t.elapsed().as_secs_f64()
            );
            continue;
        }
        let t = Instant::now();
        let built = build_pslg(&case.graph.pslg(), PslgOptions::default()).expect("a valid PSLG");
        let built_at = t.elapsed().as_secs_f64();
        let placement = if acute {
            Placement::LocallyOptimal
        } else {
            Placement::OffCenter
        };
        let relocate = engine.as_deref() != Some("unmoved");
        let options = refine_inputs::petal_options(case, placement, relocate);
        let mut refiner = Refiner::new(built.mesh, options).expect("valid options");
        let set_up_at = t.elapsed().as_secs_f64();
        let report = refiner.run().expect("refinement runs");
        let total = t.elapsed().as_secs_f64();
        println!(
            "{}: {} Steiner in {total:.3} s (build {built_at:.3}, set-up {:.3}, refine {:.3})",
            case.name,
            report.steiner(),
            set_up_at - built_at,
            total - set_up_at
        );
    }
}
