//! What one update costs the server on a large mesh: `Session::apply` and
//! the reply's JSON, for vertex insertions and deletions on uniform
//! points (`cargo run --release -p petal-serve --example update_cost [N]`).

use std::time::Instant;

use petal_mesh::{DVec2, Mesh};
use petal_serve::protocol::{Action, ModeName, Request};
use petal_serve::session::Session;

/// Uniform numbers in [0, 1) from a seed (a linear congruential generator:
/// the example needs no crate for it).
fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(100_000);
    let mut next = uniform(7);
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
    over_http(n);
}

/// The same kind of updates over HTTP on loopback, one connection kept
/// alive: what a page's request costs before the browser's own share.
fn over_http(n: usize) {
    use std::io::{BufRead, BufReader, Read, Write};
    let mut text = format!("{n} 2 0 0\n");
    let mut next = uniform(11);
    for i in 0..n {
        text.push_str(&format!("{} {} {}\n", i + 1, next(), next()));
    }
    let server = petal_serve::spawn(petal_serve::Config {
        listen: "127.0.0.1:0".parse().unwrap(),
        ..Default::default()
    })
    .unwrap();
    let address = server.address();
    let stream = std::net::TcpStream::connect(address).unwrap();
    stream.set_nodelay(true).unwrap();
    let mut reader = BufReader::new(stream.try_clone().unwrap());
    let mut writer = stream;
    let mut send = |path: &str, body: &str| -> String {
        write!(
            writer,
            "POST {path} HTTP/1.1\r\nHost: {address}\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n{body}",
            body.len()
        )
        .unwrap();
        let mut length = 0;
        loop {
            let mut line = String::new();
            reader.read_line(&mut line).unwrap();
            if line.trim().is_empty() {
                break;
            }
            if let Some(v) = line.to_ascii_lowercase().strip_prefix("content-length:") {
                length = v.trim().parse().unwrap();
            }
        }
        let mut body = vec![0; length];
        reader.read_exact(&mut body).unwrap();
        String::from_utf8(body).unwrap()
    };
    let opened: serde_json::Value = serde_json::from_str(&send("/api/session", "{}")).unwrap();
    let id = opened["id"].as_str().unwrap().to_string();
    let loaded: serde_json::Value =
        serde_json::from_str(&send(&format!("/api/session/{id}/load?name=u.node"), &text)).unwrap();
    let mut version = loaded["version"].as_u64().unwrap();
    let mut times = Vec::new();
    for k in 0..200 {
        let body = if k % 2 == 0 {
            format!(
                r#"{{"version": {version}, "op": "insert_vertex", "x": {}, "y": {}}}"#,
                next(),
                next()
            )
        } else {
            format!(
                r#"{{"version": {version}, "op": "delete_vertex", "v": {}}}"#,
                k * 37
            )
        };
        let t = Instant::now();
        let reply: serde_json::Value =
            serde_json::from_str(&send(&format!("/api/session/{id}"), &body)).unwrap();
        times.push(t.elapsed().as_secs_f64() * 1e3);
        version = reply["version"].as_u64().unwrap();
    }
    times.sort_by(f64::total_cmp);
    println!(
        "{n} vertices over HTTP on loopback: request to parsed reply median {:.2} ms, 90th percentile {:.2} ms",
        times[times.len() / 2],
        times[times.len() * 9 / 10]
    );
}
