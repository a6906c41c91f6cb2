//! What one update costs the server on a large mesh: `Session::apply` and
//! the reply's JSON, for vertex insertions and deletions on uniform
//! points (`cargo run --release -p petal-serve --example update_cost [N]`).

use std::time::Instant;

use petal_mesh::{DVec2, Mesh};
use petal_serve::protocol::{Action, ModeName, Request};
use petal_serve::session::Session;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(100_000);
    let mut state = 7u64;
    let mut next = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let points: Vec<DVec2> = (0..n).map(|_| DVec2::new(next(), next())).collect();
    let mesh = Mesh::delaunay(&points).unwrap().mesh;
    let mut session = Session::new(mesh, "uniform.node".into());
    let full = session.full();
    let mut version = full.version;
    let (mut apply, mut json, mut bytes) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..200 {
        let action = if k % 2 == 0 {
            Action::InsertVertex {
                x: next(),
                y: next(),
            }
        } else {
            Action::DeleteVertex { v: (k * 37) as u32 }
        };
        let t = Instant::now();
        let reply = session
            .apply(Request {
                version,
                mode: ModeName::Delaunay,
                action,
            })
            .unwrap();
        apply.push(t.elapsed().as_secs_f64() * 1e3);
        let t = Instant::now();
        let text = serde_json::to_vec(&reply).unwrap();
        json.push(t.elapsed().as_secs_f64() * 1e3);
        bytes.push(text.len() as f64);
        version = reply.version;
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    println!(
        "{n} vertices: apply median {:.2} ms, JSON median {:.3} ms, reply median {:.0} bytes (200 updates, insertions and deletions alternating)",
        median(&mut apply),
        median(&mut json),
        median(&mut bytes)
    );
}
