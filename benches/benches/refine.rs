//! Quality refinement against Triangle 1.6 (`triangle-rs`'s bundled
//! `triangle.c`) on the same PSLGs with the same bounds, in the same run:
//! a smooth curve of 1e5 nearly cocircular vertices, a map-like outline
//! with 25 lakes (1e4 segments), a 1000-vertex polygon with spikes down to
//! 1 degree, two segments meeting at 0.1 degree, each at q20, q30, q33 and
//! q34, and the unit square refined by area alone to about 1e6 triangles;
//! and spade 2's `refine` on the same inputs (but q34, where it does not
//! end on the spiky polygon). `petal` is the CLI's `-q`: Üngör's
//! off-centres with aCute's relocation of free vertices; `petal_acute`
//! has Erten and Üngör's locally optimal points instead of off-centres;
//! `petal_unmoved` the off-centres alone (`--no-relocate`, Triangle's
//! algorithm).

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

mod refine_inputs;
use refine_inputs::{
    cases, petal_acute_run, petal_refine_run, petal_unmoved_run, spade_refine, triangle_refine,
};

fn refine(c: &mut Criterion) {
    for case in cases() {
        let mut g = c.benchmark_group(format!("refine_{}", case.input));
        g.sample_size(10);
        g.bench_function(BenchmarkId::new("petal", case.bounds), |b| {
            b.iter(|| petal_refine_run(&case).steiner)
        });
        g.bench_function(BenchmarkId::new("petal_acute", case.bounds), |b| {
            b.iter(|| petal_acute_run(&case).steiner)
        });
        g.bench_function(BenchmarkId::new("petal_unmoved", case.bounds), |b| {
            b.iter(|| petal_unmoved_run(&case).steiner)
        });
        g.bench_function(BenchmarkId::new("triangle", case.bounds), |b| {
            b.iter(|| triangle_refine(&case).steiner)
        });
        if case.spade {
            g.bench_function(BenchmarkId::new("spade", case.bounds), |b| {
                b.iter(|| spade_refine(&case).steiner)
            });
        }
        g.finish();
    }
}

/// Local re-refinement: one breakline inserted into the unit square refined
/// to about 1e6 triangles, then `Refiner::repair`, against refining the
/// whole square with that breakline from the start.
fn repair(c: &mut Criterion) {
    use criterion::BatchSize;
    use petal_mesh::DVec2;
    use petal_refine::{Options, Refiner};
    use petal_update::pslg::{build_pslg, PslgOptions, Segment};
    use petal_update::{Mode, Update};
    let options = Options {
        min_angle: Some(25.0),
        max_area: Some(1e-6),
        ..Options::default()
    };
    let (p, q) = (DVec2::new(0.3, 0.3), DVec2::new(0.312, 0.305));
    let square = petal_benches::unit_square();
    let built = build_pslg(&square.pslg(), PslgOptions::default()).expect("a square");
    let mut refiner = Refiner::new(built.mesh, options).expect("valid options");
    refiner.run().expect("refinement runs");
    let refined = refiner.into_mesh();
    let mut g = c.benchmark_group("repair_breakline");
    g.sample_size(10);
    g.bench_function(BenchmarkId::new("petal_repair", "1e6"), |b| {
        b.iter_batched(
            || {
                // A clone has no spare capacity: room for the repair, so
                // that the measurement is not one copy of every record.
                let mut mesh = refined.clone();
                mesh.reserve(10_000, 5_000);
                Refiner::new(mesh, options).expect("valid options")
            },
            |mut refiner| {
                refiner
                    .edit(|m| m.insert_closed_edge(p, q, Mode::Delaunay))
                    .expect("the breakline goes in");
                let added = refiner.repair().expect("the repair runs");
                // Returned, so that its drop is not measured.
                (added, refiner)
            },
            BatchSize::LargeInput,
        )
    });
    g.bench_function(BenchmarkId::new("petal_refine_again", "1e6"), |b| {
        b.iter(|| {
            let mut pslg = square.pslg();
            let n = pslg.points.len();
            pslg.points.extend([p, q]);
            pslg.segments.push(Segment {
                a: n,
                b: n + 1,
                marker: 0,
            });
            let built = build_pslg(&pslg, PslgOptions::default()).expect("a square");
            let mut refiner = Refiner::new(built.mesh, options).expect("valid options");
            refiner.run().expect("refinement runs").steiner()
        })
    });
    g.finish();
}

criterion_group!(benches, refine, repair);
criterion_main!(benches);
