//! petal-update against spade in the same run: locality of one update at a
//! hint (1e3 against 1e6 vertices), Delaunay vertex removal, one-by-one
//! insertion with spade's hierarchy hint, constraints into a triangulation,
//! and PSLG construction against `bulk_load_cdt`.

use criterion::{criterion_group, criterion_main, BatchSize, BenchmarkId, Criterion, Throughput};
use petal_benches::{near_random_vertex, uniform, Lcg};
use petal_mesh::{Mesh, VertexId};
use petal_predicates::DVec2;
use petal_update::pslg::{build_pslg, Pslg, PslgOptions, Segment};
use petal_update::{Mode, Update};
use spade::handles::FixedVertexHandle;
use spade::{
    ConstrainedDelaunayTriangulation, DelaunayTriangulation, HierarchyHintGenerator, Point2,
    Triangulation,
};

type Hierarchy = DelaunayTriangulation<Point2<f64>, (), (), (), HierarchyHintGenerator<f64>>;

/// Insert a point next to a random vertex (hint: that vertex) and delete
/// it again: one update pair, at sizes 1e3 and 1e6, petal in both forms
/// and spade on the same pairs.
fn locality(c: &mut Criterion) {
    for (label, n) in [("1e3", 1_000usize), ("1e6", 1_000_000)] {
        let mut g = c.benchmark_group(format!("update_at_hint_{label}"));
        g.throughput(Throughput::Elements(1000));
        g.sample_size(20);
        let pts = uniform(n, 11);
        let base = Mesh::delaunay(&pts).unwrap().mesh;
        // `delaunay_compacted`: the same after `Mesh::compact`, which puts
        // neighbouring vertices and triangles next to each other in memory.
        for (name, mode, compact) in [
            ("delaunay", Mode::Delaunay, false),
            ("any", Mode::Any, false),
            ("delaunay_compacted", Mode::Delaunay, true),
        ] {
            let mut mesh = base.clone();
            if compact {
                mesh.compact();
            }
            let mut r = Lcg::new(5);
            g.bench_function(BenchmarkId::new(name, label), |b| {
                b.iter(|| {
                    for _ in 0..1000 {
                        let Some((v, p)) = near_random_vertex(&mesh, n, &mut r) else {
                            continue;
                        };
                        mesh.set_walk_hint(v).unwrap();
                        if let Ok(w) = mesh.insert_vertex(p, mode) {
                            mesh.delete_vertex(w, mode).unwrap();
                        }
                    }
                })
            });
        }
        // The peer on the same pairs: spade's insertion at a vertex hint and
        // its removal, on its `bulk_load` layout (vertices in spatial order).
        let mut spade_mesh = DelaunayTriangulation::<Point2<f64>>::bulk_load(
            pts.iter().map(|p| Point2::new(p.x, p.y)).collect(),
        )
        .unwrap();
        let mut r = Lcg::new(5);
        g.bench_function(BenchmarkId::new("spade", label), |b| {
            b.iter(|| {
                for _ in 0..1000 {
                    let h = FixedVertexHandle::from_index((r.next_f64() * n as f64) as usize);
                    let q = spade_mesh.vertex(h).position();
                    let d = 0.5 / (n as f64).sqrt();
                    let p = Point2::new(
                        q.x + (r.next_f64() - 0.5) * d,
                        q.y + (r.next_f64() - 0.5) * d,
                    );
                    // A new vertex is the last slot, so its removal swaps
                    // nothing and the vertex count stays n.
                    if let Ok(w) = spade_mesh.insert_with_hint(p, h) {
                        if w.index() == n {
                            spade_mesh.remove(w);
                        }
                    }
                }
            })
        });
        g.finish();
    }
}

/// Remove 1e4 random vertices from a 1e5-vertex Delaunay triangulation.
fn removal(c: &mut Criterion) {
    let n = 100_000;
    let k = 10_000;
    let pts = uniform(n, 12);
    let mut g = c.benchmark_group("delaunay_remove_1e4_of_1e5");
    g.throughput(Throughput::Elements(k as u64));
    g.sample_size(10);
    let base = Mesh::delaunay(&pts).unwrap().mesh;
    let mut r = Lcg::new(9);
    let order: Vec<usize> = {
        let mut o: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            o.swap(i, (r.next_f64() * (i + 1) as f64) as usize);
        }
        o.truncate(k);
        o
    };
    g.bench_function(BenchmarkId::new("petal", "1e5"), |b| {
        b.iter_batched(
            || base.clone(),
            |mut m| {
                for &i in &order {
                    let v = m.vertex(i).unwrap();
                    m.delete_vertex(v, Mode::Delaunay).unwrap();
                }
                m
            },
            BatchSize::LargeInput,
        )
    });
    // The same vertices after `Mesh::compact` (vertex slots in Hilbert
    // order), the layout spade's `bulk_load` gives its own vertices; petal's
    // build keeps the input order, as spade's `bulk_load_stable` does.
    let mut compacted = base.clone();
    let renumbered = compacted.compact();
    let compacted_order: Vec<VertexId> = order.iter().map(|&i| renumbered[i].unwrap()).collect();
    g.bench_function(BenchmarkId::new("petal_compacted", "1e5"), |b| {
        b.iter_batched(
            || compacted.clone(),
            |mut m| {
                for &v in &compacted_order {
                    m.delete_vertex(v, Mode::Delaunay).unwrap();
                }
                m
            },
            BatchSize::LargeInput,
        )
    });
    let spade_pts: Vec<Point2<f64>> = pts.iter().map(|p| Point2::new(p.x, p.y)).collect();
    for (name, spade_base) in [
        (
            "spade",
            DelaunayTriangulation::<Point2<f64>>::bulk_load(spade_pts.clone()).unwrap(),
        ),
        (
            "spade_stable",
            DelaunayTriangulation::<Point2<f64>>::bulk_load_stable(spade_pts).unwrap(),
        ),
    ] {
        g.bench_function(BenchmarkId::new(name, "1e5"), |b| {
            b.iter_batched(
                || spade_base.clone(),
                |mut t| {
                    // spade removes by swapping the last vertex into the
                    // hole: random slots give random vertices.
                    for &i in &order {
                        let slot = i % t.num_vertices();
                        t.remove(FixedVertexHandle::from_index(slot));
                    }
                    t
                },
                BatchSize::LargeInput,
            )
        });
    }
    g.finish();
}

/// One point at a time, random order: petal (its walk from the last
/// insertion) against spade with its hierarchy.
fn insertion(c: &mut Criterion) {
    let n = 100_000;
    let pts = uniform(n, 13);
    let mut g = c.benchmark_group("insert_one_by_one_1e5");
    g.throughput(Throughput::Elements(n as u64));
    g.sample_size(10);
    g.bench_function(BenchmarkId::new("petal", "1e5"), |b| {
        b.iter(|| {
            let mut m = Mesh::new();
            for &p in &pts {
                let _ = m.insert_vertex(p, Mode::Delaunay);
            }
            m.triangle_count()
        })
    });
    let spade_pts: Vec<Point2<f64>> = pts.iter().map(|p| Point2::new(p.x, p.y)).collect();
    g.bench_function(BenchmarkId::new("spade_hierarchy", "1e5"), |b| {
        b.iter(|| {
            let mut t = Hierarchy::new();
            for &p in &spade_pts {
                let _ = t.insert(p);
            }
            t.num_inner_faces()
        })
    });
    g.finish();
}

/// Non-crossing segments: edges of the Delaunay triangulation of a random
/// subset, which cross many edges of the full triangulation.
fn coarse_segments(pts: &[DVec2], subset: usize, count: usize) -> Vec<[usize; 2]> {
    let coarse = Mesh::delaunay(&pts[..subset]).unwrap();
    let mut out: Vec<[usize; 2]> = coarse
        .mesh
        .edges()
        .map(|e| {
            let [a, b] = coarse.mesh.edge_vertices(e).unwrap();
            [a.index(), b.index()]
        })
        .collect();
    out.truncate(count);
    out
}

/// 1e4 non-crossing constraints into a 1e5-vertex triangulation.
fn constraints(c: &mut Criterion) {
    let n = 100_000;
    let pts = uniform(n, 14);
    let segs = coarse_segments(&pts, 4_000, 10_000);
    let mut g = c.benchmark_group("constraints_1e4_into_1e5");
    g.throughput(Throughput::Elements(segs.len() as u64));
    g.sample_size(10);
    let built = Mesh::delaunay(&pts).unwrap();
    g.bench_function(BenchmarkId::new("petal", "1e5"), |b| {
        b.iter_batched(
            || built.mesh.clone(),
            |mut m| {
                for &[a, b] in &segs {
                    let (va, vb) = (built.input_vertex[a], built.input_vertex[b]);
                    m.insert_edge(va, vb, Mode::Delaunay).unwrap();
                }
                m
            },
            BatchSize::LargeInput,
        )
    });
    let spade_pts: Vec<Point2<f64>> = pts.iter().map(|p| Point2::new(p.x, p.y)).collect();
    // bulk_load_cdt keeps the input order, so vertex i is point i.
    let cdt = ConstrainedDelaunayTriangulation::<Point2<f64>>::bulk_load_cdt(spade_pts, Vec::new())
        .unwrap();
    g.bench_function(BenchmarkId::new("spade", "1e5"), |b| {
        b.iter_batched(
            || cdt.clone(),
            |mut t| {
                for &[a, b] in &segs {
                    t.add_constraint(
                        FixedVertexHandle::from_index(a),
                        FixedVertexHandle::from_index(b),
                    );
                }
                t
            },
            BatchSize::LargeInput,
        )
    });
    g.finish();
}

/// PSLG construction: 1e6 points with 1e5 segments, and a 1e6-vertex
/// polygon, against spade's bulk_load_cdt.
fn pslg(c: &mut Criterion) {
    let n = 1_000_000;
    let pts = uniform(n, 15);
    let segs = coarse_segments(&pts, 40_000, 100_000);
    let star = petal_benches::star_polygon(n, 16);
    let ring: Vec<[usize; 2]> = (0..n).map(|i| [i, (i + 1) % n]).collect();
    for (label, points, edges) in [
        ("1e6_points_1e5_segments", &pts, &segs),
        ("1e6_polygon", &star, &ring),
    ] {
        let mut g = c.benchmark_group(format!("pslg_{label}"));
        g.throughput(Throughput::Elements(points.len() as u64));
        g.sample_size(10);
        let graph = Pslg {
            points: points.clone(),
            segments: edges
                .iter()
                .map(|&[a, b]| Segment { a, b, marker: 1 })
                .collect(),
            ..Pslg::default()
        };
        g.bench_function(BenchmarkId::new("petal", label), |b| {
            b.iter(|| {
                build_pslg(
                    &graph,
                    PslgOptions {
                        keep_convex_hull: true,
                        ..PslgOptions::default()
                    },
                )
                .unwrap()
                .mesh
                .triangle_count()
            })
        });
        let spade_pts: Vec<Point2<f64>> = points.iter().map(|p| Point2::new(p.x, p.y)).collect();
        g.bench_function(BenchmarkId::new("spade_bulk_load_cdt", label), |b| {
            b.iter_batched(
                || (spade_pts.clone(), edges.clone()),
                |(p, e)| {
                    ConstrainedDelaunayTriangulation::<Point2<f64>>::bulk_load_cdt(p, e)
                        .unwrap()
                        .num_inner_faces()
                },
                BatchSize::LargeInput,
            )
        });
        g.finish();
    }
}

/// Closed edge deletion, both of Savchenko's ways (any-triangulation form):
/// two vertex deletions, and the Steiner-point cut (four scans).
fn closed_edges(c: &mut Criterion) {
    let n = 100_000;
    let pts = uniform(n, 17);
    let base = Mesh::delaunay(&pts).unwrap().mesh;
    // Edges from vertex i to its first neighbour, for 1000 spread-out i.
    let picks: Vec<(VertexId, VertexId)> = (0..1000)
        .map(|k| {
            let v = base.vertex(k * 97).unwrap();
            (v, base.vertex_neighbors(v).unwrap()[0])
        })
        .collect();
    let mut g = c.benchmark_group("closed_edge_delete_1e3_of_1e5");
    g.throughput(Throughput::Elements(picks.len() as u64));
    g.sample_size(10);
    g.bench_function(BenchmarkId::new("two_deletions", "1e5"), |b| {
        b.iter_batched(
            || base.clone(),
            |mut m| {
                for &(a, w) in &picks {
                    if matches!(m.find_edge(a, w), Ok(Some(_))) {
                        m.delete_closed_edge(a, w, Mode::Any).unwrap();
                    }
                }
                m
            },
            BatchSize::LargeInput,
        )
    });
    g.bench_function(BenchmarkId::new("steiner", "1e5"), |b| {
        b.iter_batched(
            || base.clone(),
            |mut m| {
                for &(a, w) in &picks {
                    if matches!(m.find_edge(a, w), Ok(Some(_))) {
                        m.delete_closed_edge_steiner(a, w).unwrap();
                    }
                }
                m
            },
            BatchSize::LargeInput,
        )
    });
    g.finish();
}

criterion_group!(
    benches,
    locality,
    removal,
    insertion,
    constraints,
    pslg,
    closed_edges
);
criterion_main!(benches);
