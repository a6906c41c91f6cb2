//! petal-polygon: time per vertex across sizes (linear time shows as a flat
//! per-element throughput) for the linear scans (the `trusted` entry points,
//! which skip the O(n log n) simplicity sweep; the sweep is measured on its
//! own), and star-shaped polygons against earcutr.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use petal_benches::{pocket_polygon, pocketed_square, star_polygon};
use petal_polygon::trusted::{three_coins, triangulate_edge_visible};
use petal_polygon::{
    check_simple, kernel_point, triangulate_simple, triangulate_star_shaped, DVec2,
};

fn scaling(c: &mut Criterion) {
    for (label, n) in [("1e3", 1_000), ("1e6", 1_000_000)] {
        let mut g = c.benchmark_group(format!("polygon_scaling_{label}"));
        g.throughput(Throughput::Elements(n as u64));
        g.sample_size(if n > 100_000 { 10 } else { 30 });
        let star = star_polygon(n, 1);
        g.bench_function(BenchmarkId::new("star_shaped", label), |b| {
            b.iter(|| {
                triangulate_star_shaped(&star, DVec2::ZERO)
                    .unwrap()
                    .triangles
                    .len()
            })
        });
        g.bench_function(BenchmarkId::new("kernel_point", label), |b| {
            b.iter(|| kernel_point(&star).unwrap())
        });
        let pocket = pocket_polygon(n, 2);
        g.bench_function(BenchmarkId::new("edge_visible", label), |b| {
            b.iter(|| {
                triangulate_edge_visible(&pocket, pocket.len() - 1)
                    .unwrap()
                    .triangles
                    .len()
            })
        });
        let ext = pocketed_square(n, 3);
        g.bench_function(BenchmarkId::new("three_coins", label), |b| {
            b.iter(|| three_coins(&ext).unwrap().triangles.len())
        });
        // What the checked entry points add: the O(n log n) simplicity sweep.
        g.bench_function(BenchmarkId::new("check_simple", label), |b| {
            b.iter(|| check_simple(&ext).is_ok())
        });
        g.finish();
    }
}

fn against_earcut(c: &mut Criterion) {
    let n = 100_000;
    let star = star_polygon(n, 5);
    let flat: Vec<f64> = star.iter().flat_map(|p| [p.x, p.y]).collect();
    let mut g = c.benchmark_group("star_shaped_1e5");
    g.throughput(Throughput::Elements(n as u64));
    g.sample_size(15);
    g.bench_function(BenchmarkId::new("petal", "1e5"), |b| {
        b.iter(|| {
            triangulate_star_shaped(&star, DVec2::ZERO)
                .unwrap()
                .triangles
                .len()
        })
    });
    // Any simple polygon: sweep, monotone pieces, stack scans (O(n log n)).
    g.bench_function(BenchmarkId::new("petal_simple", "1e5"), |b| {
        b.iter(|| triangulate_simple(&star).unwrap().triangles.len())
    });
    g.bench_function(BenchmarkId::new("earcutr", "1e5"), |b| {
        b.iter(|| earcutr::earcut(&flat, &[], 2).map(|t| t.len()).unwrap_or(0))
    });
    g.finish();
}

criterion_group!(benches, scaling, against_earcut);
criterion_main!(benches);
