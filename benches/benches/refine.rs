//! Quality refinement against Triangle 1.6 (`triangle-rs`'s bundled
//! `triangle.c`) on the same PSLGs with the same bounds, in the same run:
//! a smooth curve of 1e5 nearly cocircular vertices, a map-like outline
//! with 25 lakes (1e4 segments), a 1000-vertex polygon with spikes down to
//! 1 degree, two segments meeting at 0.1 degree, each at q20, q30 and q33,
//! and the unit square refined by area alone to about 1e6 triangles; and
//! spade 2's `refine` on the same inputs. `petal_acute` is petal with
//! Erten and Üngör's locally optimal points instead of off-centres.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

mod refine_inputs;
use refine_inputs::{cases, petal_acute_run, petal_refine_run, spade_refine, triangle_refine};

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
        g.bench_function(BenchmarkId::new("triangle", case.bounds), |b| {
            b.iter(|| triangle_refine(&case).steiner)
        });
        g.bench_function(BenchmarkId::new("spade", case.bounds), |b| {
            b.iter(|| spade_refine(&case).steiner)
        });
        g.finish();
    }
}

criterion_group!(benches, refine);
criterion_main!(benches);
