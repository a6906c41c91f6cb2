//! Safe by default: foreign hosts and origins, oversized and malformed
//! bodies, stale pages, idle sessions, and a burst of clients at once.

mod common;

use std::time::{Duration, Instant};

use common::{open, start, Client, Model};
use petal_mesh::{DVec2, Mesh};
use petal_update::{Mode, Update};
use serde_json::json;

#[test]
fn only_this_servers_host_and_origin_are_answered() {
    let server = start(petal_serve::Config::default());
    let port = server.address().port();
    let mut c = Client::new(server.address());
    // The page itself, under each of the loopback names.
    for host in [format!("127.0.0.1:{port}"), format!("localhost:{port}")] {
        let r = c.raw("GET", "/", &[("Host", &host)], b"");
        assert_eq!(r.status, 200, "{host}");
        assert!(String::from_utf8_lossy(&r.body).contains("<canvas"));
    }
    // A name rebound to 127.0.0.1 by another site.
    for host in [
        "evil.example",
        "evil.example:80",
        "127.0.0.1",
        "localhost:1",
    ] {
        let r = c.raw("GET", "/", &[("Host", host)], b"");
        assert_eq!(r.status, 403, "{host}");
        assert!(r.error().contains("answers only to"), "{}", r.error());
    }
    // A request from another site's page (the browser names its origin).
    let r = c.raw(
        "POST",
        "/api/session",
        &[("Origin", "http://evil.example")],
        b"{}",
    );
    assert_eq!(r.status, 403);
    // (The server closes a connection whose body it refused to read.)
    let mut c = Client::new(server.address());
    let r = c.raw(
        "POST",
        "/api/session",
        &[("Origin", &format!("http://localhost:{port}"))],
        b"{}",
    );
    assert_eq!(r.status, 200);
    assert_eq!(r.headers["x-content-type-options"], "nosniff");
}

#[test]
fn oversized_and_malformed_requests_get_a_4xx_with_a_message() {
    let server = start(petal_serve::Config {
        max_upload: 1 << 20,
        ..petal_serve::Config::default()
    });
    let mut c = Client::new(server.address());
    let (id, model) = open(&mut c);
    let session = format!("/api/session/{id}");

    // A gigabyte announced: refused at once, before a byte of it is sent.
    let started = Instant::now();
    let r = c.raw(
        "POST",
        &format!("{session}/load?name=big.node"),
        &[("Content-Length", "1000000000")],
        b"",
    );
    assert_eq!(r.status, 413);
    assert!(r.error().contains("over the limit"), "{}", r.error());
    assert!(
        started.elapsed() < Duration::from_secs(30),
        "the refusal waited for the body"
    );

    // Over the limit without a length: stopped as it is read.
    let mut c = Client::new(server.address());
    let mut chunked = Vec::new();
    let chunk = vec![b'1'; 64 << 10];
    for _ in 0..24 {
        chunked.extend_from_slice(format!("{:x}\r\n", chunk.len()).as_bytes());
        chunked.extend_from_slice(&chunk);
        chunked.extend_from_slice(b"\r\n");
    }
    chunked.extend_from_slice(b"0\r\n\r\n");
    let r = c.raw(
        "POST",
        &format!("{session}/load?name=big.node"),
        &[("Transfer-Encoding", "chunked")],
        &chunked,
    );
    assert_eq!(r.status, 413, "{}", String::from_utf8_lossy(&r.body));

    let mut c = Client::new(server.address());
    let v = model.version;
    for (body, status, says) in [
        ("{".to_string(), 400, "bad request"),
        (
            r#"{"version": 1, "op": "teleport"}"#.to_string(),
            400,
            "unknown variant",
        ),
        (
            r#"{"version": 1, "op": "insert_vertex", "x": "a", "y": 1}"#.to_string(),
            400,
            "bad request",
        ),
        (
            format!(r#"{{"version": {v}, "op": "insert_vertex", "x": 1e999, "y": 1}}"#),
            400,
            "bad request",
        ),
        (
            format!(r#"{{"version": {v}, "op": "delete_vertex", "v": 999999}}"#),
            400,
            "no vertex 999999",
        ),
        (
            r#"{"version": 999, "op": "undo"}"#.to_string(),
            409,
            "ask for the whole mesh",
        ),
        ("[1, 2, 3]".to_string(), 400, "bad request"),
    ] {
        let r = c.raw(
            "POST",
            &session,
            &[("Content-Type", "application/json")],
            body.as_bytes(),
        );
        assert_eq!(
            r.status,
            status,
            "{body}: {}",
            String::from_utf8_lossy(&r.body)
        );
        assert!(r.error().contains(says), "{body}: {}", r.error());
    }
    let r = c.post(
        "/api/session/0123456789abcdef",
        &json!({"version": 1, "op": "undo"}),
    );
    assert_eq!(r.status, 404);
    assert!(r.error().contains("no such session"));
    let r = c.get("/nowhere");
    assert_eq!(r.status, 404);
    let r = c.get(&session);
    assert_eq!(r.status, 405);
    let r = c.raw(
        "POST",
        &format!("{session}/load?name=x.node"),
        &[],
        &[0xff, 0xfe, 0x00],
    );
    assert_eq!(r.status, 400);
    assert!(r.error().contains("UTF-8"));
    let r = c.raw("POST", &format!("{session}/load"), &[], b"3 2 0 0\n");
    assert_eq!(r.status, 400);
    assert!(r.error().contains("name the file"), "{}", r.error());
    // After all that the session still works.
    let r = c.post(
        &session,
        &json!({"version": v, "op": "insert_vertex", "x": 0.3, "y": 0.4}),
    );
    assert_eq!(r.status, 200);
    assert!(r.json()["refused"].is_null());
}

#[test]
fn a_file_over_the_vertex_limit_is_refused_and_the_mesh_stays() {
    let server = start(petal_serve::Config {
        max_vertices: 10,
        ..petal_serve::Config::default()
    });
    let mut c = Client::new(server.address());
    let (id, model) = open(&mut c);
    let mut text = String::from("20 2 0 0\n");
    for i in 0..20 {
        text.push_str(&format!("{} {} {}\n", i + 1, i % 5, i / 5));
    }
    let r = c.raw(
        "POST",
        &format!("/api/session/{id}/load?name=big.node"),
        &[],
        text.as_bytes(),
    );
    assert_eq!(r.status, 422);
    assert!(r.error().contains("up to 10"), "{}", r.error());
    let r = c.post(
        &format!("/api/session/{id}"),
        &json!({"version": model.version, "op": "sync"}),
    );
    let mut after = Model::default();
    after.apply(&r.json());
    assert_eq!(after.shape(), model.shape());
}

#[test]
fn idle_sessions_time_out_and_free_their_meshes() {
    let server = start(petal_serve::Config {
        session_timeout: Duration::from_millis(300),
        max_sessions: 3,
        ..petal_serve::Config::default()
    });
    let mut c = Client::new(server.address());
    let (id, model) = open(&mut c);
    open(&mut c);
    open(&mut c);
    // Full: a fourth waits for one to time out.
    let r = c.post("/api/session", &json!({}));
    assert_eq!(r.status, 503);
    assert!(r.error().contains("sessions are open"), "{}", r.error());
    std::thread::sleep(Duration::from_millis(1200));
    let r = c.post(
        &format!("/api/session/{id}"),
        &json!({"version": model.version, "op": "undo"}),
    );
    assert_eq!(r.status, 404, "the idle session is gone");
    let r = c.post("/api/session", &json!({}));
    assert_eq!(r.status, 200, "room again");
    // A page that closes frees its session at once.
    let other = r.json()["id"].as_str().unwrap().to_string();
    let r = c.raw("POST", &format!("/api/session/{other}/close"), &[], b"");
    assert_eq!(r.status, 204);
    let r = c.post(
        &format!("/api/session/{other}"),
        &json!({"version": 1, "op": "sync"}),
    );
    assert_eq!(r.status, 404);
}

/// A small deterministic generator (the test needs no crate for it).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// 8 clients x 1,000 operations at once, each on its own session: every
/// reply arrives, nothing is mixed between sessions (each page's copy,
/// rebuilt from its own deltas, equals the same updates replayed on the
/// engine), and the whole burst ends in bounded time.
#[test]
fn a_burst_of_clients_loses_and_mixes_nothing() {
    const CLIENTS: usize = 8;
    const OPERATIONS: usize = 1000;
    let server = start(petal_serve::Config::default());
    let address = server.address();
    let started = Instant::now();
    let workers: Vec<_> = (0..CLIENTS)
        .map(|k| {
            std::thread::spawn(move || {
                let mut c = Client::new(address);
                let r = c.raw("POST", "/api/session", &[], b"");
                assert_eq!(r.status, 200);
                let opened = r.json();
                let id = opened["id"].as_str().unwrap().to_string();
                let mut model = Model::default();
                model.apply(&opened);
                // The same start on the engine: the flower, as the server
                // builds it.
                let (name, text) = petal_serve::files::SAMPLE;
                let mut mesh: Mesh = petal_serve::files::mesh_of_file(name, text).unwrap();
                let mut rng = Lcg(k as u64 + 1);
                let mut refused = 0;
                for i in 0..OPERATIONS {
                    let body;
                    let replay: Box<dyn Fn(&mut Mesh) -> bool>;
                    if i % 4 == 3 {
                        // Delete a vertex this session made.
                        let made: Vec<u32> = model.vertices.keys().copied().filter(|&v| v >= 282).collect();
                        let v = made[(rng.next() * made.len() as f64) as usize % made.len().max(1)];
                        body = json!({"version": model.version, "op": "delete_vertex", "v": v, "mode": "delaunay"});
                        replay = Box::new(move |m| {
                            let id = m.vertex(v as usize).unwrap();
                            m.delete_vertex_and_constraints(id, Mode::Delaunay).is_ok()
                        });
                    } else {
                        let (x, y) = (-1.5 + 3.0 * rng.next(), -1.5 + 3.0 * rng.next());
                        body = json!({"version": model.version, "op": "insert_vertex", "x": x, "y": y, "mode": "delaunay"});
                        replay = Box::new(move |m| m.insert_vertex(DVec2::new(x, y), Mode::Delaunay).is_ok());
                    }
                    let r = c.post(&format!("/api/session/{id}"), &body);
                    assert_eq!(r.status, 200, "client {k}, operation {i}: {}", String::from_utf8_lossy(&r.body));
                    let reply = r.json();
                    let took = replay(&mut mesh);
                    assert_eq!(reply["refused"].is_null(), took, "client {k}, operation {i}: {}", reply["refused"]);
                    refused += usize::from(!took);
                    model.apply(&reply);
                }
                mesh.check().unwrap();
                model.check();
                assert_eq!(model.shape(), common::model_of(&mesh).shape(), "client {k}: shapes differ");
                assert!(model.same_mesh(&common::model_of(&mesh)), "client {k}: the page's copy differs");
                (model.shape(), refused)
            })
        })
        .collect();
    let deadline = Instant::now() + Duration::from_secs(600);
    let mut results = Vec::new();
    for w in workers {
        while !w.is_finished() {
            assert!(
                Instant::now() < deadline,
                "the burst did not end in 10 minutes"
            );
            std::thread::sleep(Duration::from_millis(20));
        }
        results.push(w.join().expect("a client failed"));
    }
    let seconds = started.elapsed().as_secs_f64();
    // Each session has its own mesh (each client drew other points).
    let meshes: std::collections::HashSet<_> = results.iter().map(|r| &r.0).collect();
    assert_eq!(meshes.len(), CLIENTS);
    eprintln!(
        "burst: {} requests from {CLIENTS} clients in {seconds:.2} s ({:.0} per second), {} refused as the engine refused them",
        CLIENTS * (OPERATIONS + 1),
        (CLIENTS * (OPERATIONS + 1)) as f64 / seconds,
        results.iter().map(|r| r.1).sum::<usize>()
    );
}
