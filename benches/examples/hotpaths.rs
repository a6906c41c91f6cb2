//! The hot paths in one binary, for a same-run A/B of two commits: build
//! this example at each commit, then run the two binaries in turn, several
//! rounds, and compare medians (the machine is shared, so only times taken
//! side by side compare).
//!
//! `cargo run --release -p petal-benches --example hotpaths -- [rounds]`
//! prints one line per path: the median over the rounds, in milliseconds.
//! The paths are those of criterion's groups `delaunay_uniform`,
//! `insert_one_by_one_1e5`, `update_at_hint_1e6`, `delaunay_remove_1e4_of_1e5`,
//! `constraints_1e4_into_1e5` and `pslg_1e6_polygon`, on the same inputs,
//! and the checked polygon paths on star-shaped polygons (`simple_polygons`);
//! criterion remains the measurement of record.

use petal_benches::{near_random_vertex, star_polygon, uniform, Lcg};
use petal_mesh::Mesh;
use petal_polygon::{check_simple, triangulate_simple};
use petal_update::pslg::{build_pslg, Pslg, PslgOptions, Segment};
use petal_update::{Mode, Update};
use std::hint::black_box;
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn time<T>(f: impl FnOnce() -> T) -> f64 {
    let t = Instant::now();
    black_box(f());
    t.elapsed().as_secs_f64() * 1e3
}

fn main() {
    let rounds: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(5);
    let uniform_1e5 = uniform(100_000, 1);
    let uniform_1e6 = uniform(1_000_000, 1);
    let inserts = uniform(100_000, 13);
    let removal_base = Mesh::delaunay(&uniform(100_000, 12)).unwrap().mesh;
    let removal_order: Vec<usize> = {
        let mut r = Lcg::new(9);
        let mut o: Vec<usize> = (0..100_000).collect();
        for i in (1..o.len()).rev() {
            o.swap(i, (r.next_f64() * (i + 1) as f64) as usize);
        }
        o.truncate(10_000);
        o
    };
    let constraint_pts = uniform(100_000, 14);
    let constraint_base = Mesh::delaunay(&constraint_pts).unwrap();
    let segments: Vec<[usize; 2]> = {
        let coarse = Mesh::delaunay(&constraint_pts[..4_000]).unwrap().mesh;
        let mut s: Vec<[usize; 2]> = coarse
            .edges()
            .map(|e| {
                let [a, b] = coarse.edge_vertices(e).unwrap();
                [a.index(), b.index()]
            })
            .collect();
        s.truncate(10_000);
        s
    };
    let hint_base = Mesh::delaunay(&uniform(1_000_000, 11)).unwrap().mesh;
    let star = star_polygon(1_000_000, 16);
    let polygon = Pslg {
        points: star.clone(),
        segments: (0..star.len())
            .map(|i| Segment {
                a: i,
                b: (i + 1) % star.len(),
                marker: 1,
            })
            .collect(),
        ..Pslg::default()
    };

    let small_stars: Vec<_> = (0..64).map(|i| star_polygon(1_000, 100 + i)).collect();
    let star_1e5 = star_polygon(100_000, 5);
    let mut rows: Vec<(&str, Vec<f64>)> = [
        "build 1e5",
        "build 1e6",
        "insert 1e5 one by one",
        "1e4 pairs at a hint in 1e6",
        "remove 1e4 of 1e5",
        "1e4 constraints into 1e5",
        "pslg 1e6 polygon",
        "check_simple 64 x 1e3 star",
        "check_simple 1e6 star",
        "triangulate_simple 64 x 1e3",
        "triangulate_simple 1e5 star",
    ]
    .into_iter()
    .map(|name| (name, Vec::new()))
    .collect();
    for _ in 0..rounds {
        rows[0]
            .1
            .push(time(|| Mesh::delaunay(&uniform_1e5).unwrap().mesh));
        rows[1]
            .1
            .push(time(|| Mesh::delaunay(&uniform_1e6).unwrap().mesh));
        rows[2].1.push(time(|| {
            let mut m = Mesh::new();
            for &p in &inserts {
                let _ = m.insert_vertex(p, Mode::Delaunay);
            }
            m
        }));
        let mut mesh = hint_base.clone();
        let mut r = Lcg::new(5);
        rows[3].1.push(time(|| {
            for _ in 0..10_000 {
                let Some((v, p)) = near_random_vertex(&mesh, 1_000_000, &mut r) else {
                    continue;
                };
                let _ = mesh.set_walk_hint(v);
                if let Ok(w) = mesh.insert_vertex(p, Mode::Delaunay) {
                    mesh.delete_vertex(w, Mode::Delaunay).unwrap();
                }
            }
        }));
        let mut m = removal_base.clone();
        rows[4].1.push(time(|| {
            for &i in &removal_order {
                let v = m.vertex(i).unwrap();
                m.delete_vertex(v, Mode::Delaunay).unwrap();
            }
        }));
        let mut m = constraint_base.mesh.clone();
        rows[5].1.push(time(|| {
            for &[a, b] in &segments {
                let (va, vb) = (
                    constraint_base.input_vertex[a],
                    constraint_base.input_vertex[b],
                );
                m.insert_edge(va, vb, Mode::Delaunay).unwrap();
            }
        }));
        rows[6].1.push(time(|| {
            build_pslg(
                &polygon,
                PslgOptions {
                    keep_convex_hull: true,
                    ..PslgOptions::default()
                },
            )
            .unwrap()
            .mesh
        }));
    }
    for _ in 0..rounds {
        rows[7].1.push(time(|| {
            small_stars
                .iter()
                .filter(|p| check_simple(p).is_ok())
                .count()
        }));
        rows[8].1.push(time(|| check_simple(&star).is_ok()));
        rows[9].1.push(time(|| {
            small_stars
                .iter()
                .map(|p| triangulate_simple(p).map_or(0, |t| t.triangles.len()))
                .sum::<usize>()
        }));
        rows[10].1.push(time(|| {
            triangulate_simple(&star_1e5).map_or(0, |t| t.triangles.len())
        }));
    }
    for (name, times) in rows {
        println!("{name:<28} {:>9.2} ms", median(times));
    }
}
