//! How far each engine gets above Ruppert's range: petal's locally optimal
//! points and off-centres (each with and without aCute's relocation of free
//! vertices), Triangle 1.6 and spade
//! at 34, 38, 40 and 42 degrees, on inputs whose angles allow them (a smooth
//! curve, a map-like outline with lakes, the unit square with an area
//! bound of 1e-3), every engine
//! capped at the same number of Steiner points. Prints the smallest angle
//! reached and the Steiner points. Then both bounds at once, [30, 100]
//! degrees, with the locally optimal points (the only engine with a
//! largest-angle bound).
//! `cargo run --release -p petal-benches --example refine_high_angles`.

#[path = "../benches/refine_inputs.rs"]
mod refine_inputs;

use petal_benches::{lakes, smooth_curve, unit_square, Graph};
use refine_inputs::{
    petal_acute_run, petal_acute_unmoved_run, petal_refine_run, petal_unmoved_run, spade_refine,
    triangle_refine, Case,
};
use std::time::Instant;

/// An input by name, and how to make it.
type Input = (&'static str, fn() -> Graph);

fn main() {
    let inputs: Vec<Input> = vec![
        ("smooth_1e4", || smooth_curve(10_000)),
        ("lakes_1e4", || lakes(10_000, 3)),
        ("square_a1e-3", unit_square),
    ];
    for (input, make) in inputs {
        for q in [34.0, 38.0, 40.0, 42.0] {
            let graph = make();
            let cap = 40 * graph.points.len() + 20_000;
            let case = Case {
                input,
                bounds: "",
                name: input,
                graph,
                min_angle: Some(q),
                max_area: input.starts_with("square").then_some(1e-3),
                convex: input.starts_with("square"),
                max_steiner: Some(cap),
                // With the cap, spade ends too.
                spade: true,
            };
            let mut line = format!("{input:<12} q{q}:");
            for (engine, run) in [
                ("acute", petal_acute_run as fn(&Case) -> _),
                ("acute, no relocation", petal_acute_unmoved_run),
                ("petal", petal_refine_run),
                ("petal, no relocation", petal_unmoved_run),
                ("triangle", triangle_refine),
                ("spade", spade_refine),
            ] {
                let t = Instant::now();
                let o = run(&case);
                let reached = if o.steiner >= cap { " (cap)" } else { "" };
                line.push_str(&format!(
                    " | {engine} {:.2} deg, {} Steiner{reached}, {:.2} s",
                    o.min_angle,
                    o.steiner,
                    t.elapsed().as_secs_f64()
                ));
            }
            println!("{line}");
        }
    }
    for (input, make) in [
        ("smooth_1e4", (|| smooth_curve(10_000)) as fn() -> Graph),
        ("lakes_1e4", || lakes(10_000, 3)),
        ("smooth_1e5", || smooth_curve(100_000)),
    ] {
        let graph = make();
        let cap = 40 * graph.points.len() + 20_000;
        let built = petal_update::pslg::build_pslg(&graph.pslg(), Default::default())
            .expect("a valid PSLG");
        let options = petal_refine::Options {
            min_angle: Some(30.0),
            max_angle: Some(100.0),
            placement: petal_refine::Placement::LocallyOptimal,
            encroachment: petal_refine::Encroachment::DiametralLens,
            max_steiner: Some(cap),
            ..Default::default()
        };
        let t = Instant::now();
        let mut refiner = petal_refine::Refiner::new(built.mesh, options).expect("valid options");
        let r = refiner.run().expect("refinement runs");
        println!(
            "{input:<12} [30, 100]: angles {:.3} to {:.3}, {} Steiner, {} still bad{}, {:.2} s",
            r.min_angle,
            r.max_angle,
            r.steiner(),
            r.still_bad,
            if r.capped { " (cap)" } else { "" },
            t.elapsed().as_secs_f64()
        );
    }
}
