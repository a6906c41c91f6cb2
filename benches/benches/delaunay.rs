//! Delaunay construction: petal against spade (bulk load and one-by-one
//! insertion), delaunator and cdt, on the same inputs in the same run.
//! `petal_1t` is petal on one thread (a one-thread rayon pool), the row to
//! compare with the peers, which are all single-threaded; `petal` uses
//! every core (two here).

use criterion::{criterion_group, criterion_main, BatchSize, BenchmarkId, Criterion, Throughput};
use petal_benches::{circle, clustered, grid, uniform};
use petal_mesh::Mesh;
use petal_predicates::DVec2;
use spade::{DelaunayTriangulation, Point2, Triangulation};

fn peers(c: &mut Criterion, group: &str, label: &str, pts: &[DVec2], one_by_one: bool) {
    let mut g = c.benchmark_group(group);
    g.throughput(Throughput::Elements(pts.len() as u64));
    let samples = if pts.len() >= 500_000 { 10 } else { 15 };
    g.sample_size(samples);
    let spade_pts: Vec<Point2<f64>> = pts.iter().map(|p| Point2::new(p.x, p.y)).collect();
    let dl_pts: Vec<delaunator::Point> = pts
        .iter()
        .map(|p| delaunator::Point { x: p.x, y: p.y })
        .collect();
    let cdt_pts: Vec<(f64, f64)> = pts.iter().map(|p| (p.x, p.y)).collect();
    let one_thread = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a one-thread pool");
    g.bench_function(BenchmarkId::new("petal", label), |b| {
        b.iter(|| Mesh::delaunay(pts).unwrap().mesh.triangle_count())
    });
    g.bench_function(BenchmarkId::new("petal_1t", label), |b| {
        b.iter(|| one_thread.install(|| Mesh::delaunay(pts).unwrap().mesh.triangle_count()))
    });
    g.bench_function(BenchmarkId::new("cdt", label), |b| {
        b.iter(|| cdt::triangulate_points(&cdt_pts).map_or(0, |t| t.len()))
    });
    g.bench_function(BenchmarkId::new("spade_bulk_load", label), |b| {
        b.iter_batched(
            || spade_pts.clone(),
            |p| {
                DelaunayTriangulation::<Point2<f64>>::bulk_load(p)
                    .unwrap()
                    .num_inner_faces()
            },
            BatchSize::LargeInput,
        )
    });
    g.bench_function(BenchmarkId::new("delaunator", label), |b| {
        b.iter(|| delaunator::triangulate(&dl_pts).triangles.len())
    });
    if one_by_one {
        g.bench_function(BenchmarkId::new("petal_insert", label), |b| {
            b.iter(|| {
                let mut m = Mesh::new();
                for &p in pts {
                    let _ = m.insert_delaunay(p);
                }
                m.triangle_count()
            })
        });
        g.bench_function(BenchmarkId::new("spade_insert", label), |b| {
            b.iter(|| {
                let mut t = DelaunayTriangulation::<Point2<f64>>::new();
                for &p in &spade_pts {
                    let _ = t.insert(p);
                }
                t.num_inner_faces()
            })
        });
    }
    g.finish();
}

fn uniform_sizes(c: &mut Criterion) {
    for (label, n) in [("1e4", 10_000), ("1e5", 100_000), ("1e6", 1_000_000)] {
        peers(c, "delaunay_uniform", label, &uniform(n, 1), n <= 100_000);
    }
}

fn degenerate(c: &mut Criterion) {
    peers(c, "delaunay_grid", "316x316", &grid(316), false);
    peers(c, "delaunay_circle", "1e5", &circle(100_000), false);
    peers(
        c,
        "delaunay_clustered",
        "1e5",
        &clustered(100_000, 7),
        false,
    );
}

criterion_group!(benches, uniform_sizes, degenerate);
criterion_main!(benches);
