//! Point location without a hint: petal's grid locator and plain walk against
//! spade's `locate` (last-used-vertex hint, and its hierarchy), same queries.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use petal_benches::uniform;
use petal_mesh::{Mesh, PointLocator};
use spade::{DelaunayTriangulation, HierarchyHintGenerator, Point2, Triangulation};

fn locate(c: &mut Criterion) {
    let n = 100_000;
    let pts = uniform(n, 3);
    let queries = uniform(100_000, 4);
    let mesh = Mesh::delaunay(&pts).unwrap().mesh;
    let locator = PointLocator::new(&mesh);
    let spade_pts: Vec<Point2<f64>> = pts.iter().map(|p| Point2::new(p.x, p.y)).collect();
    let spade_q: Vec<Point2<f64>> = queries.iter().map(|p| Point2::new(p.x, p.y)).collect();
    let spade_last = DelaunayTriangulation::<Point2<f64>>::bulk_load(spade_pts.clone()).unwrap();
    let spade_hier =
        DelaunayTriangulation::<Point2<f64>, (), (), (), HierarchyHintGenerator<f64>>::bulk_load(
            spade_pts,
        )
        .unwrap();

    let mut g = c.benchmark_group("locate_random_1e5");
    g.throughput(Throughput::Elements(queries.len() as u64));
    g.sample_size(15);
    g.bench_function(BenchmarkId::new("petal_locator", "1e5"), |b| {
        b.iter(|| {
            queries
                .iter()
                .filter(|&&q| {
                    matches!(
                        locator.locate(&mesh, q),
                        petal_mesh::Location::InTriangle(_)
                    )
                })
                .count()
        })
    });
    g.bench_function(BenchmarkId::new("petal_walk", "1e5"), |b| {
        b.iter(|| {
            queries
                .iter()
                .filter(|&&q| matches!(mesh.locate(q), petal_mesh::Location::InTriangle(_)))
                .count()
        })
    });
    g.bench_function(BenchmarkId::new("spade_locate", "1e5"), |b| {
        b.iter(|| {
            spade_q
                .iter()
                .filter(|&&q| {
                    matches!(
                        spade_last.locate(q),
                        spade::PositionInTriangulation::OnFace(_)
                    )
                })
                .count()
        })
    });
    g.bench_function(BenchmarkId::new("spade_hierarchy_locate", "1e5"), |b| {
        b.iter(|| {
            spade_q
                .iter()
                .filter(|&&q| {
                    matches!(
                        spade_hier.locate(q),
                        spade::PositionInTriangulation::OnFace(_)
                    )
                })
                .count()
        })
    });
    g.finish();
}

criterion_group!(benches, locate);
criterion_main!(benches);
