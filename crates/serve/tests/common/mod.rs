//! A plain HTTP/1.1 client over a socket (so the tests can also send what
//! no well-behaved client would), and the page's copy of a mesh rebuilt
//! from the deltas, with checks that share no code with the engine.

#![allow(dead_code)]

use std::collections::{BTreeMap, HashMap};
use std::io::{BufRead, BufReader, Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::time::Duration;

use serde_json::Value;

/// A keep-alive connection to the server.
pub struct Client {
    pub address: SocketAddr,
    reader: BufReader<TcpStream>,
    writer: TcpStream,
    pub host: String,
}

/// A response: status, headers (lower-case names) and body.
pub struct Response {
    pub status: u16,
    pub headers: HashMap<String, String>,
    pub body: Vec<u8>,
}

impl Response {
    pub fn json(&self) -> Value {
        serde_json::from_slice(&self.body)
            .unwrap_or_else(|e| panic!("not JSON ({e}): {}", String::from_utf8_lossy(&self.body)))
    }

    pub fn error(&self) -> String {
        self.json()["error"].as_str().unwrap_or("").to_string()
    }
}

impl Client {
    pub fn new(address: SocketAddr) -> Client {
        let stream = TcpStream::connect(address).expect("connect");
        stream
            .set_read_timeout(Some(Duration::from_secs(60)))
            .unwrap();
        stream.set_nodelay(true).unwrap();
        Client {
            address,
            reader: BufReader::new(stream.try_clone().unwrap()),
            writer: stream,
            host: address.to_string(),
        }
    }

    /// Sends a request with these extra header lines and body.
    pub fn raw(
        &mut self,
        method: &str,
        path: &str,
        headers: &[(&str, &str)],
        body: &[u8],
    ) -> Response {
        let mut head = format!("{method} {path} HTTP/1.1\r\n");
        if !headers.iter().any(|(k, _)| k.eq_ignore_ascii_case("host")) {
            head.push_str(&format!("Host: {}\r\n", self.host));
        }
        for (k, v) in headers {
            head.push_str(&format!("{k}: {v}\r\n"));
        }
        if !headers
            .iter()
            .any(|(k, _)| k.eq_ignore_ascii_case("content-length"))
        {
            head.push_str(&format!("Content-Length: {}\r\n", body.len()));
        }
        head.push_str("\r\n");
        self.writer.write_all(head.as_bytes()).unwrap();
        self.writer.write_all(body).unwrap();
        self.read_response()
    }

    pub fn read_response(&mut self) -> Response {
        let mut line = String::new();
        self.reader.read_line(&mut line).expect("status line");
        let status: u16 = line
            .split_whitespace()
            .nth(1)
            .and_then(|s| s.parse().ok())
            .unwrap_or_else(|| panic!("bad status line {line:?}"));
        let mut headers = HashMap::new();
        loop {
            let mut h = String::new();
            self.reader.read_line(&mut h).expect("header");
            let h = h.trim_end();
            if h.is_empty() {
                break;
            }
            if let Some((k, v)) = h.split_once(':') {
                headers.insert(k.trim().to_ascii_lowercase(), v.trim().to_string());
            }
        }
        let mut body = Vec::new();
        if let Some(n) = headers
            .get("content-length")
            .and_then(|n| n.parse::<usize>().ok())
        {
            body.resize(n, 0);
            self.reader.read_exact(&mut body).expect("body");
        } else if headers
            .get("transfer-encoding")
            .is_some_and(|t| t.contains("chunked"))
        {
            loop {
                let mut size = String::new();
                self.reader.read_line(&mut size).unwrap();
                let n = usize::from_str_radix(size.trim(), 16).unwrap();
                let mut chunk = vec![0; n + 2];
                self.reader.read_exact(&mut chunk).unwrap();
                if n == 0 {
                    break;
                }
                body.extend_from_slice(&chunk[..n]);
            }
        }
        Response {
            status,
            headers,
            body,
        }
    }

    pub fn post(&mut self, path: &str, body: &Value) -> Response {
        let text = body.to_string();
        self.raw(
            "POST",
            path,
            &[("Content-Type", "application/json")],
            text.as_bytes(),
        )
    }

    pub fn get(&mut self, path: &str) -> Response {
        self.raw("GET", path, &[], b"")
    }
}

/// The page's copy of a session's mesh, from the deltas.
#[derive(Default, Debug, Clone, PartialEq)]
pub struct Model {
    pub version: u64,
    pub vertices: BTreeMap<u32, [f64; 2]>,
    /// slot -> corners (vertex slots) and flags.
    pub triangles: BTreeMap<u32, [u32; 4]>,
}

impl Model {
    pub fn apply(&mut self, reply: &Value) {
        self.version = reply["version"].as_u64().expect("version");
        let d = &reply["delta"];
        if d["full"].as_bool().unwrap() {
            self.vertices.clear();
            self.triangles.clear();
        }
        let nums = |k: &str| -> Vec<f64> {
            d[k].as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        };
        for s in nums("vertices_removed") {
            assert!(
                self.vertices.remove(&(s as u32)).is_some(),
                "removed vertex {s} was not there"
            );
        }
        for c in nums("vertices").chunks(3) {
            self.vertices.insert(c[0] as u32, [c[1], c[2]]);
        }
        for s in nums("triangles_removed") {
            assert!(
                self.triangles.remove(&(s as u32)).is_some(),
                "removed triangle {s} was not there"
            );
        }
        for c in nums("triangles").chunks(5) {
            self.triangles.insert(
                c[0] as u32,
                [c[1] as u32, c[2] as u32, c[3] as u32, c[4] as u32],
            );
        }
    }

    fn point(&self, v: u32) -> robust::Coord<f64> {
        let p = self
            .vertices
            .get(&v)
            .unwrap_or_else(|| panic!("triangle corner {v} is no vertex"));
        robust::Coord { x: p[0], y: p[1] }
    }

    /// A triangulation by itself, checked with `robust` directly: every
    /// triangle strictly counter-clockwise, every edge used at most once
    /// in each direction, every interior edge by two triangles, the hull
    /// convex (no vertex beyond a hull edge), and Euler's count.
    pub fn check(&self) {
        let mut directed: HashMap<(u32, u32), u32> = HashMap::new();
        for (&t, &[a, b, c, _]) in &self.triangles {
            let det = robust::orient2d(self.point(a), self.point(b), self.point(c));
            assert!(
                det > 0.0,
                "triangle {t} ({a} {b} {c}) is not counter-clockwise"
            );
            for e in [(a, b), (b, c), (c, a)] {
                assert!(
                    directed.insert(e, t).is_none(),
                    "edge {e:?} twice in one direction"
                );
            }
        }
        let hull: Vec<(u32, u32)> = directed
            .keys()
            .filter(|&&(a, b)| !directed.contains_key(&(b, a)))
            .copied()
            .collect();
        let starts: std::collections::HashSet<u32> = hull.iter().map(|&(a, _)| a).collect();
        assert_eq!(starts.len(), hull.len(), "the hull passes a vertex twice");
        for &(a, b) in &hull {
            for &v in self.vertices.keys() {
                let det = robust::orient2d(self.point(a), self.point(b), self.point(v));
                assert!(
                    det >= 0.0,
                    "vertex {v} lies beyond the hull edge {a} -> {b}"
                );
            }
        }
        let used: std::collections::BTreeSet<u32> = self
            .triangles
            .values()
            .flat_map(|t| [t[0], t[1], t[2]])
            .collect();
        if !self.triangles.is_empty() {
            assert_eq!(
                used.len(),
                self.vertices.len(),
                "a vertex is in no triangle"
            );
            let edges = (directed.len() + hull.len()) / 2;
            assert_eq!(
                self.vertices.len() + self.triangles.len(),
                edges + 1,
                "Euler's formula fails"
            );
        }
    }

    /// The same mesh, slot by slot, whatever the flags.
    pub fn same_mesh(&self, other: &Model) -> bool {
        let corners = |m: &Model| -> BTreeMap<u32, [u32; 3]> {
            m.triangles
                .iter()
                .map(|(&s, t)| (s, [t[0], t[1], t[2]]))
                .collect()
        };
        self.vertices == other.vertices && corners(self) == corners(other)
    }

    /// The triangles as sorted corner coordinates, for comparing meshes
    /// whatever their slots.
    pub fn shape(&self) -> Vec<[[u64; 2]; 3]> {
        let mut out: Vec<[[u64; 2]; 3]> = self
            .triangles
            .values()
            .map(|t| {
                let mut c = [t[0], t[1], t[2]].map(|v| {
                    let p = self.vertices[&v];
                    [p[0].to_bits(), p[1].to_bits()]
                });
                c.sort();
                c
            })
            .collect();
        out.sort();
        out
    }
}

/// The same for a mesh of the engine, by slot.
pub fn model_of(mesh: &petal_mesh::Mesh) -> Model {
    let mut m = Model::default();
    for v in mesh.vertices() {
        let p = mesh.position(v).unwrap();
        m.vertices.insert(v.index() as u32, [p.x, p.y]);
    }
    for t in mesh.triangles() {
        let c = mesh.triangle_vertices(t).unwrap();
        m.triangles.insert(
            t.index() as u32,
            [
                c[0].index() as u32,
                c[1].index() as u32,
                c[2].index() as u32,
                0,
            ],
        );
    }
    m
}

/// Opens a session; returns its id and the model of its first reply.
pub fn open(client: &mut Client) -> (String, Model) {
    let r = client.post("/api/session", &serde_json::json!({}));
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    let v = r.json();
    let mut model = Model::default();
    model.apply(&v);
    (v["id"].as_str().unwrap().to_string(), model)
}

/// Starts a server on a free loopback port.
pub fn start(config: petal_serve::Config) -> petal_serve::Running {
    petal_serve::spawn(petal_serve::Config {
        listen: "127.0.0.1:0".parse().unwrap(),
        ..config
    })
    .expect("the server starts")
}
