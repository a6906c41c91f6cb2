//! Time per vertex of the checked polygon paths on 16 polygons in turn, for
//! quick same-run comparisons (criterion's `polygon` groups are the
//! measurement of record):
//!
//! `cargo run --release -p petal-benches --example polygon_cost -- PATH SIZE`
//!
//! PATH: `check` (`check_simple`), `simple` (`triangulate_simple`),
//! `earcut` (earcutr) on star-shaped polygons with random radii;
//! `square` (`check_simple`) and `coins` (checked `three_coins`) on the
//! pocketed squares; `pockets` (`check_simple`) and `visible` (checked
//! `triangulate_edge_visible`) on the pocket polygons. SIZE: vertices
//! (1000 by default).

use petal_benches::{pocket_polygon, pocketed_square, star_polygon};
use petal_polygon::{check_simple, three_coins, triangulate_edge_visible, triangulate_simple};
use std::hint::black_box;
use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let path = args.next().unwrap_or_else(|| "simple".into());
    let n: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(1_000);
    let make = match path.as_str() {
        "square" | "coins" => pocketed_square,
        "pockets" | "visible" => pocket_polygon,
        _ => star_polygon,
    };
    let polygons: Vec<_> = (0..16).map(|s| make(n, 7 + s)).collect();
    let flat: Vec<Vec<f64>> = polygons
        .iter()
        .map(|p| p.iter().flat_map(|q| [q.x, q.y]).collect())
        .collect();
    // About three seconds of work per run at this machine's speed.
    let runs = (3_000_000 / n).max(5);
    let start = Instant::now();
    for r in 0..runs {
        let p = &polygons[r % 16];
        let size = match path.as_str() {
            "check" | "square" | "pockets" => usize::from(check_simple(p).is_ok()),
            "simple" => triangulate_simple(p).map_or(0, |t| t.triangles.len()),
            "coins" => three_coins(p).map_or(0, |t| t.triangles.len()),
            "visible" => triangulate_edge_visible(p, p.len() - 1).map_or(0, |t| t.triangles.len()),
            "earcut" => earcutr::earcut(&flat[r % 16], &[], 2).map_or(0, |t| t.len()),
            other => {
                eprintln!("unknown path {other}");
                std::process::exit(2);
            }
        };
        black_box(size);
    }
    let ns = start.elapsed().as_secs_f64() * 1e9 / (runs * n) as f64;
    println!("{path} {n}: {ns:.0} ns per vertex");
}
