//! Delaunay builds of uniform points on one thread, for an instruction
//! count (`valgrind --tool=callgrind`) or a quick time of the build alone:
//! `build_prof [points] [builds] [grid]` (default 10,000 points, 10 builds;
//! `grid`: the integer grid of about that many points instead).
//! criterion's `delaunay_uniform` group is the measurement of record.

use petal_benches::{grid, uniform};
use petal_mesh::Mesh;
use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(10_000);
    let builds: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(10);
    let points = if args.next().as_deref() == Some("grid") {
        grid((n as f64).sqrt() as usize)
    } else {
        uniform(n, 1)
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("a one-thread pool");
    let mut best = f64::INFINITY;
    let mut triangles = 0;
    for _ in 0..builds {
        let t = Instant::now();
        let built = pool.install(|| Mesh::delaunay(&points)).expect("a build");
        best = best.min(t.elapsed().as_secs_f64());
        triangles = built.mesh.triangle_count();
    }
    println!(
        "{n} points: {triangles} triangles, best of {builds} {:.3} ms",
        best * 1e3
    );
}
