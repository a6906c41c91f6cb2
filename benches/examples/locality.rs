//! Where the time of one update at a hint goes on a large mesh: the
//! machine's latency for a dependent load from a working set of each size,
//! one insertion + deletion pair at a hint split into its insertion and
//! the same pair repeated at once (everything it touches then in cache), and
//! the insertion again with parts of the hint's neighbourhood read just
//! before it, which shows which reads the large mesh makes slow.
//!
//! `cargo run --release -p petal-benches --example locality` prints the
//! tables that `cargo xtask bench` adds to docs/benchmarks.md. The criterion
//! group `update_at_hint_*` (benches/benches/update.rs) is the measurement
//! of record; this splits it up.

use petal_benches::{near_random_vertex, uniform, Lcg};
use petal_mesh::{Mesh, VertexId};
use petal_update::{Mode, Update};
use spade::handles::FixedVertexHandle;
use spade::{DelaunayTriangulation, Point2, Triangulation};
use std::hint::black_box;
use std::time::Instant;

const PAIRS: usize = 200_000;

/// Nanoseconds per load of a chain of dependent loads through `bytes` of
/// memory, one cache line per step, in a random cyclic order (Sattolo's
/// shuffle: a single cycle through every line).
fn load_latency(bytes: usize) -> f64 {
    const LINE: usize = 8; // u64 entries per 64-byte line
    let lines = bytes / 64;
    let mut next = vec![0u64; lines * LINE];
    let mut order: Vec<usize> = (0..lines).collect();
    let mut r = Lcg::new(1);
    for i in (1..lines).rev() {
        let j = (r.next_f64() * i as f64) as usize;
        order.swap(i, j);
    }
    for i in 0..lines {
        next[order[i] * LINE] = (order[(i + 1) % lines] * LINE) as u64;
    }
    let steps = 4_000_000;
    let mut at = 0usize;
    // One lap to fault the pages in and warm what fits.
    for _ in 0..lines.min(steps) {
        at = next[at] as usize;
    }
    let t = Instant::now();
    for _ in 0..steps {
        at = next[at] as usize;
    }
    black_box(at);
    t.elapsed().as_nanos() as f64 / steps as f64
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The cost of reading the clock twice, to read the pair times against.
fn timer_overhead() -> f64 {
    median(
        (0..PAIRS)
            .map(|_| {
                let t = Instant::now();
                black_box(());
                t.elapsed().as_nanos() as f64
            })
            .collect(),
    )
}

/// Median ns of: the pair; its insertion; the same pair again at once.
fn petal_pairs(mesh: &mut Mesh, n: usize) -> (f64, f64, f64) {
    let mut r = Lcg::new(3);
    let (mut pair, mut insertion, mut again) = (vec![], vec![], vec![]);
    while pair.len() < PAIRS {
        let Some((v, p)) = near_random_vertex(mesh, n, &mut r) else {
            continue;
        };
        let t0 = Instant::now();
        let _ = mesh.set_walk_hint(v);
        let Ok(w) = mesh.insert_vertex(p, Mode::Delaunay) else {
            continue;
        };
        let t1 = Instant::now();
        mesh.delete_vertex(w, Mode::Delaunay).unwrap();
        let t2 = Instant::now();
        let _ = mesh.set_walk_hint(v);
        let w = mesh.insert_vertex(p, Mode::Delaunay).unwrap();
        mesh.delete_vertex(w, Mode::Delaunay).unwrap();
        let t3 = Instant::now();
        pair.push((t2 - t0).as_nanos() as f64);
        insertion.push((t1 - t0).as_nanos() as f64);
        again.push((t3 - t2).as_nanos() as f64);
    }
    (median(pair), median(insertion), median(again))
}

/// Median ns of spade's pair (insertion at a vertex hint, removal).
fn spade_pairs(n: usize) -> f64 {
    let pts = uniform(n, 11);
    let mut t: DelaunayTriangulation<Point2<f64>> =
        DelaunayTriangulation::bulk_load(pts.iter().map(|p| Point2::new(p.x, p.y)).collect())
            .unwrap();
    let mut r = Lcg::new(3);
    let d = 0.5 / (n as f64).sqrt();
    let mut pair = Vec::with_capacity(PAIRS);
    while pair.len() < PAIRS {
        let h = FixedVertexHandle::from_index((r.next_f64() * n as f64) as usize);
        let q = t.vertex(h).position();
        let p = Point2::new(
            q.x + (r.next_f64() - 0.5) * d,
            q.y + (r.next_f64() - 0.5) * d,
        );
        let t0 = Instant::now();
        // A new vertex is the last slot: its removal moves no other.
        if let Ok(w) = t.insert_with_hint(p, h) {
            if w.index() == n {
                t.remove(w);
                pair.push(t0.elapsed().as_nanos() as f64);
            }
        }
    }
    median(pair)
}

/// How much of the hint's neighbourhood is read just before an insertion.
#[derive(Clone, Copy)]
enum Preread {
    Nothing,
    /// The triangles around the hint vertex (the records only).
    Star,
    /// Those and their corners.
    StarAndCorners,
    /// Those, their corners, and the triangles next to them with theirs.
    StarAndRing,
    /// As `StarAndRing`, one ring further out.
    StarAndTwoRings,
}

const PREREADS: [Preread; 5] = [
    Preread::Nothing,
    Preread::Star,
    Preread::StarAndCorners,
    Preread::StarAndRing,
    Preread::StarAndTwoRings,
];

fn preread(mesh: &Mesh, v: VertexId, what: Preread) {
    if matches!(what, Preread::Nothing) {
        return;
    }
    let Ok(star) = mesh.incident_triangles(v) else {
        return;
    };
    for &t in &star {
        if matches!(what, Preread::Star) {
            black_box(mesh.triangle_vertices(t).ok());
            continue;
        }
        black_box(mesh.triangle_points(t).ok());
        if matches!(what, Preread::StarAndCorners) {
            continue;
        }
        for u in mesh.triangle_neighbors(t).into_iter().flatten().flatten() {
            black_box(mesh.triangle_points(u).ok());
            if matches!(what, Preread::StarAndTwoRings) {
                for w in mesh.triangle_neighbors(u).into_iter().flatten().flatten() {
                    black_box(mesh.triangle_points(w).ok());
                }
            }
        }
    }
}

/// Median ns of an insertion at a hint after `what` was read, over
/// `count` pairs (the deletion that restores the mesh is not timed).
fn insertion_after(mesh: &mut Mesh, n: usize, what: Preread, count: usize, seed: u64) -> f64 {
    let mut r = Lcg::new(seed);
    let mut times = Vec::with_capacity(count);
    while times.len() < count {
        let Some((v, p)) = near_random_vertex(mesh, n, &mut r) else {
            continue;
        };
        preread(mesh, v, what);
        let t0 = Instant::now();
        let _ = mesh.set_walk_hint(v);
        let Ok(w) = mesh.insert_vertex(p, Mode::Delaunay) else {
            continue;
        };
        times.push(t0.elapsed().as_nanos() as f64);
        mesh.delete_vertex(w, Mode::Delaunay).unwrap();
    }
    median(times)
}

fn main() {
    println!("Latency of a dependent load (random cycle through a working set):\n");
    println!("| working set | ns per load |\n|---|---|");
    for mib in [1usize, 4, 16, 64, 256] {
        println!("| {mib} MiB | {:.0} |", load_latency(mib << 20));
    }
    println!(
        "\nOne update pair at a hint, Delaunay form, median of {PAIRS} (ns; each time \
         includes about {:.0} ns of reading the clock):\n",
        timer_overhead()
    );
    println!("| mesh | pair | of which the insertion | the same pair again at once |");
    println!("|---|---|---|---|");
    let mut meshes = Vec::new();
    for (label, n, compact) in [
        ("1e3", 1_000usize, false),
        ("1e6, input order", 1_000_000, false),
        ("1e6, after `compact`", 1_000_000, true),
    ] {
        let mut mesh = Mesh::delaunay(&uniform(n, 11)).unwrap().mesh;
        if compact {
            mesh.compact();
        }
        let (pair, insertion, again) = petal_pairs(&mut mesh, n);
        println!("| {label} | {pair:.0} | {insertion:.0} | {again:.0} |");
        meshes.push((label, n, mesh));
    }
    // Rounds interleave the meshes and the cases so that a slow spell of
    // the shared machine does not fall on one cell: the least median wins.
    const ROUNDS: u64 = 5;
    let mut best = vec![[f64::MAX; PREREADS.len()]; meshes.len()];
    for round in 0..ROUNDS {
        for (k, (_, n, mesh)) in meshes.iter_mut().enumerate() {
            for (j, &what) in PREREADS.iter().enumerate() {
                let t = insertion_after(mesh, *n, what, PAIRS / 10, 7 + round);
                best[k][j] = best[k][j].min(t);
            }
        }
    }
    println!(
        "\nThe insertion at a hint with part of the hint's neighbourhood read just before it \
         (ns, least of {ROUNDS} interleaved medians of {} insertions):\n",
        PAIRS / 10
    );
    println!(
        "| mesh | nothing read | the hint's triangles | and their corners | and their \
         neighbours | and one ring more |"
    );
    println!("|---|---|---|---|---|---|");
    for ((label, _, _), row) in meshes.iter().zip(&best) {
        println!(
            "| {label} | {:.0} | {:.0} | {:.0} | {:.0} | {:.0} |",
            row[0], row[1], row[2], row[3], row[4]
        );
    }
    let (small, big) = (spade_pairs(1_000), spade_pairs(1_000_000));
    println!(
        "\nspade on the same pairs (its `bulk_load` layout): 1e3 {small:.0} ns, 1e6 {big:.0} ns, \
         ratio {:.2}.",
        big / small
    );
}
