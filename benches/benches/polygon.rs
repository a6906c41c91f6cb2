//! petal-polygon: time per vertex across sizes (linear time shows as a flat
//! per-element throughput) for the linear scans (the `trusted` entry points,
//! which skip the O(n log n) simplicity sweep; the sweep is measured on its
//! own), and star-shaped polygons against earcutr.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use petal_benches::{pocket_polygon, pocketed_square, star_polygon};
use petal_polygon::trusted::{three_coins, three_coins_into, triangulate_edge_visible};
use petal_polygon::{
    check_simple, kernel_point, triangulate_simple, triangulate_star_shaped, DVec2,
    ExternalTriangulation,
};

/// Different polygons, cycled through: repeating one small input lets the
/// branch predictor learn its turns by heart (a 1e3-vertex pocket scan runs
/// at 20 ns per vertex on one input, 37 ns on 64 inputs in turn, 38 ns at
/// 1e6 on this machine), which is not the cost of a scan on new data.
fn variants(n: usize, make: impl Fn(usize, u64) -> Vec<DVec2>, seed: u64) -> Vec<Vec<DVec2>> {
    let count = (4_000_000 / n).clamp(1, 64);
    (0..count as u64).map(|i| make(n, seed + 17 * i)).collect()
}

fn scaling(c: &mut Criterion) {
    for (label, n) in [("1e3", 1_000), ("1e6", 1_000_000)] {
        let mut g = c.benchmark_group(format!("polygon_scaling_{label}"));
        g.throughput(Throughput::Elements(n as u64));
        g.sample_size(if n > 100_000 { 10 } else { 30 });
        let stars = variants(n, star_polygon, 1);
        let mut i = 0;
        g.bench_function(BenchmarkId::new("star_shaped", label), |b| {
            b.iter(|| {
                i = (i + 1) % stars.len();
                triangulate_star_shaped(&stars[i], DVec2::ZERO)
                    .unwrap()
                    .triangles
                    .len()
            })
        });
        g.bench_function(BenchmarkId::new("kernel_point", label), |b| {
            b.iter(|| {
                i = (i + 1) % stars.len();
                kernel_point(&stars[i]).unwrap()
            })
        });
        let pockets = variants(n, pocket_polygon, 2);
        g.bench_function(BenchmarkId::new("edge_visible", label), |b| {
            b.iter(|| {
                i = (i + 1) % pockets.len();
                let p = &pockets[i];
                triangulate_edge_visible(p, p.len() - 1)
                    .unwrap()
                    .triangles
                    .len()
            })
        });
        let squares = variants(n, pocketed_square, 3);
        // The scan into one reused output, as an engine calls it: the time
        // of the scan itself.
        let mut out = ExternalTriangulation::default();
        g.bench_function(BenchmarkId::new("three_coins", label), |b| {
            b.iter(|| {
                i = (i + 1) % squares.len();
                three_coins_into(&squares[i], &mut out).unwrap();
                out.triangles.len()
            })
        });
        // A fresh result each time: at 1e6 about 50 MB of new memory (the
        // zig-zag has n / 2 pockets), whose first-touch page faults cost
        // about as much as the scan on this machine.
        g.bench_function(BenchmarkId::new("three_coins_fresh_output", label), |b| {
            b.iter(|| {
                i = (i + 1) % squares.len();
                three_coins(&squares[i]).unwrap().triangles.len()
            })
        });
        // What the checked entry points add: the O(n log n) simplicity sweep,
        // on the squares and on the pockets, beside the checked scans on the
        // same polygons.
        g.bench_function(BenchmarkId::new("check_simple", label), |b| {
            b.iter(|| {
                i = (i + 1) % squares.len();
                check_simple(&squares[i]).is_ok()
            })
        });
        g.bench_function(BenchmarkId::new("three_coins_checked", label), |b| {
            b.iter(|| {
                i = (i + 1) % squares.len();
                petal_polygon::three_coins(&squares[i])
                    .unwrap()
                    .triangles
                    .len()
            })
        });
        g.bench_function(BenchmarkId::new("check_simple_pockets", label), |b| {
            b.iter(|| {
                i = (i + 1) % pockets.len();
                check_simple(&pockets[i]).is_ok()
            })
        });
        g.bench_function(BenchmarkId::new("edge_visible_checked", label), |b| {
            b.iter(|| {
                i = (i + 1) % pockets.len();
                let p = &pockets[i];
                petal_polygon::triangulate_edge_visible(p, p.len() - 1)
                    .unwrap()
                    .triangles
                    .len()
            })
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

/// Any simple polygon, checked, at every size: the simplicity sweep alone,
/// `triangulate_simple` (sweep, monotone pieces, stack scans), and earcutr
/// on the same star-shaped polygons (up to 1e5: at 1e6 one earcutr run
/// takes over 25 s).
fn simple_polygons(c: &mut Criterion) {
    for (label, n) in [
        ("1e3", 1_000),
        ("1e4", 10_000),
        ("1e5", 100_000),
        ("1e6", 1_000_000),
    ] {
        let mut g = c.benchmark_group(format!("simple_polygons_{label}"));
        g.throughput(Throughput::Elements(n as u64));
        g.sample_size(10);
        let stars = variants(n, star_polygon, 7);
        let mut i = 0;
        g.bench_function(BenchmarkId::new("check_simple", label), |b| {
            b.iter(|| {
                i = (i + 1) % stars.len();
                check_simple(&stars[i]).is_ok()
            })
        });
        g.bench_function(BenchmarkId::new("petal_simple", label), |b| {
            b.iter(|| {
                i = (i + 1) % stars.len();
                triangulate_simple(&stars[i]).unwrap().triangles.len()
            })
        });
        if n <= 100_000 {
            let flats: Vec<Vec<f64>> = stars
                .iter()
                .map(|s| s.iter().flat_map(|p| [p.x, p.y]).collect())
                .collect();
            g.bench_function(BenchmarkId::new("earcutr", label), |b| {
                b.iter(|| {
                    i = (i + 1) % flats.len();
                    earcutr::earcut(&flats[i], &[], 2)
                        .map(|t| t.len())
                        .unwrap_or(0)
                })
            });
        }
        g.finish();
    }
}

criterion_group!(benches, scaling, against_earcut, simple_polygons);
criterion_main!(benches);
