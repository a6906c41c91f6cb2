//! `petal -p` against Shewchuk's Triangle 1.6 (the `triangle.c` bundled
//! with `triangle-rs`) on generated PSLGs: the same vertices with the same
//! boundary markers, the same segments with the same markers, the same
//! counts of triangles and edges, and the edge markers of the boundary.
//! Inputs are ones Triangle accepts (it exits the process on others): no
//! repeated points, holes inside the outline; and, in the second test,
//! chords that cross each other, which both split (compared on a 1e-8 grid,
//! since the two round a crossing differently in the last bits; graphs
//! with three segments through one point, where petal's snap rounding
//! makes one vertex and Triangle two, are not generated).

use std::collections::HashMap;
use std::ffi::CString;
use std::path::PathBuf;
use std::process::Command;

use petal_io::triangle::{parse_edge, parse_node, parse_poly};

type Key = (i64, i64);

/// A position on a 1e-8 grid: input points are integers or quarters, and
/// vertices added where segments cross, which Triangle and petal round
/// differently in the last bits, fall in the same cell (graphs with two
/// vertices closer than that are not generated).
fn key(x: f64, y: f64) -> Key {
    ((x * 1e8).round() as i64, (y * 1e8).round() as i64)
}

struct Graph {
    points: Vec<(f64, f64)>,
    markers: Option<Vec<i32>>,
    segments: Vec<(usize, usize, i32)>,
    holes: Vec<(f64, f64)>,
}

impl Graph {
    fn poly_text(&self) -> String {
        let mut s = format!(
            "{} 2 0 {}\n",
            self.points.len(),
            u8::from(self.markers.is_some())
        );
        for (i, &(x, y)) in self.points.iter().enumerate() {
            match &self.markers {
                Some(m) => s.push_str(&format!("{i} {x:?} {y:?} {}\n", m[i])),
                None => s.push_str(&format!("{i} {x:?} {y:?}\n")),
            }
        }
        s.push_str(&format!("{} 1\n", self.segments.len()));
        for (i, &(a, b, m)) in self.segments.iter().enumerate() {
            s.push_str(&format!("{i} {a} {b} {m}\n"));
        }
        s.push_str(&format!("{}\n", self.holes.len()));
        for (i, &(x, y)) in self.holes.iter().enumerate() {
            s.push_str(&format!("{i} {x:?} {y:?}\n"));
        }
        s
    }
}

/// What a triangulator wrote, keyed by positions.
#[derive(Debug, PartialEq)]
struct Answer {
    vertex_markers: HashMap<Key, i32>,
    segments: HashMap<(Key, Key), i32>,
    triangles: usize,
    edges: usize,
    boundary_edge_markers: HashMap<(Key, Key), i32>,
}

fn pair(a: Key, b: Key) -> (Key, Key) {
    if a <= b {
        (a, b)
    } else {
        (b, a)
    }
}

fn triangle(g: &Graph, convex: bool) -> Answer {
    use triangle_rs::{triangulate, triangulateio, trifree};
    let mut pts: Vec<f64> = g.points.iter().flat_map(|&(x, y)| [x, y]).collect();
    let mut marks: Vec<i32> = g.markers.clone().unwrap_or_else(|| vec![0; g.points.len()]);
    let mut segs: Vec<i32> = g
        .segments
        .iter()
        .flat_map(|&(a, b, _)| [a as i32, b as i32])
        .collect();
    let mut smarks: Vec<i32> = g.segments.iter().map(|s| s.2).collect();
    let mut holes: Vec<f64> = g.holes.iter().flat_map(|&(x, y)| [x, y]).collect();
    let mut input = triangulateio {
        pointlist: pts.as_mut_ptr(),
        pointmarkerlist: marks.as_mut_ptr(),
        numberofpoints: g.points.len() as i32,
        segmentlist: segs.as_mut_ptr(),
        segmentmarkerlist: smarks.as_mut_ptr(),
        numberofsegments: g.segments.len() as i32,
        holelist: if holes.is_empty() {
            std::ptr::null_mut()
        } else {
            holes.as_mut_ptr()
        },
        numberofholes: g.holes.len() as i32,
        ..Default::default()
    };
    let mut out = triangulateio::default();
    let switches = CString::new(if convex { "pczQe" } else { "pzQe" }).unwrap();
    // SAFETY: `input` points at live vectors of the sizes it states; Triangle
    // allocates every output array of `out`, freed below with trifree.
    let answer = unsafe {
        triangulate(
            switches.as_ptr() as *mut _,
            &mut input,
            &mut out,
            std::ptr::null_mut(),
        );
        let n = out.numberofpoints as usize;
        let p = std::slice::from_raw_parts(out.pointlist, 2 * n);
        let pm = std::slice::from_raw_parts(out.pointmarkerlist, n);
        let k = |i: i32| key(p[2 * i as usize], p[2 * i as usize + 1]);
        let vertex_markers = (0..n)
            .map(|i| (key(p[2 * i], p[2 * i + 1]), pm[i]))
            .collect();
        let ns = out.numberofsegments as usize;
        let sl = std::slice::from_raw_parts(out.segmentlist, 2 * ns);
        let sm = std::slice::from_raw_parts(out.segmentmarkerlist, ns);
        let segments = (0..ns)
            .map(|i| (pair(k(sl[2 * i]), k(sl[2 * i + 1])), sm[i]))
            .collect();
        let ne = out.numberofedges as usize;
        let el = std::slice::from_raw_parts(out.edgelist, 2 * ne);
        let em = std::slice::from_raw_parts(out.edgemarkerlist, ne);
        let boundary_edge_markers = (0..ne)
            .filter(|&i| em[i] != 0)
            .map(|i| (pair(k(el[2 * i]), k(el[2 * i + 1])), em[i]))
            .collect();
        let a = Answer {
            vertex_markers,
            segments,
            triangles: out.numberoftriangles as usize,
            edges: ne,
            boundary_edge_markers,
        };
        for ptr in [
            out.pointlist as *mut i32,
            out.pointmarkerlist,
            out.trianglelist,
            out.segmentlist,
            out.segmentmarkerlist,
            out.edgelist,
            out.edgemarkerlist,
        ] {
            if !ptr.is_null() {
                trifree(ptr);
            }
        }
        a
    };
    answer
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("petal-vs-triangle-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn petal(g: &Graph, convex: bool, dir: &std::path::Path) -> Answer {
    let input = dir.join("g.poly");
    std::fs::write(&input, g.poly_text()).unwrap();
    let flags = if convex { "-pceQ" } else { "-peQ" };
    let out = Command::new(env!("CARGO_BIN_EXE_petal"))
        .args([flags, input.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let read = |ext: &str| std::fs::read_to_string(dir.join(format!("g.1.{ext}"))).unwrap();
    let node = parse_node(&read("node"), "g.1.node").unwrap();
    assert_eq!(node.first_index, 0, "a 0-based input gives 0-based output");
    let poly = parse_poly(&read("poly"), "g.1.poly", Some(&node)).unwrap();
    let edge = parse_edge(&read("edge"), "g.1.edge", &node).unwrap();
    let ele_count: usize = read("ele")
        .lines()
        .next()
        .unwrap()
        .split_whitespace()
        .next()
        .unwrap()
        .parse()
        .unwrap();
    let k = |i: usize| key(node.points[i].x, node.points[i].y);
    let markers = node.markers.clone().unwrap();
    let seg_markers = poly.segment_markers.clone().unwrap();
    let edge_markers = edge.markers.clone().unwrap();
    Answer {
        vertex_markers: (0..node.points.len()).map(|i| (k(i), markers[i])).collect(),
        segments: poly
            .segments
            .iter()
            .zip(&seg_markers)
            .map(|(&[a, b], &m)| (pair(k(a), k(b)), m))
            .collect(),
        triangles: ele_count,
        edges: edge.edges.len(),
        boundary_edge_markers: edge
            .edges
            .iter()
            .zip(&edge_markers)
            .filter(|(_, &m)| m != 0)
            .map(|(&[a, b], &m)| (pair(k(a), k(b)), m))
            .collect(),
    }
}

fn orient(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> f64 {
    let k = |p: (f64, f64)| robust::Coord { x: p.0, y: p.1 };
    robust::orient2d(k(a), k(b), k(c))
}

/// Whether the closed segments a b and c d meet anywhere but at a shared
/// end, or a vertex lies inside a segment.
fn conflicts(p: &[(f64, f64)], s: (usize, usize), t: (usize, usize)) -> bool {
    let (a, b, c, d) = (p[s.0], p[s.1], p[t.0], p[t.1]);
    let shared = [s.0, s.1].iter().filter(|v| [t.0, t.1].contains(v)).count();
    if shared == 2 {
        return true;
    }
    let (o1, o2, o3, o4) = (
        orient(a, b, c),
        orient(a, b, d),
        orient(c, d, a),
        orient(c, d, b),
    );
    if o1 * o2 < 0.0 && o3 * o4 < 0.0 {
        return true;
    }
    // Collinear overlaps and touching are refused too, for simplicity.
    (o1 == 0.0 && o2 == 0.0) || (shared == 0 && (o1 == 0.0 || o2 == 0.0 || o3 == 0.0 || o4 == 0.0))
}

fn random_graph(seed: u64) -> Graph {
    let r = std::cell::Cell::new(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    let next = |m: u64| {
        let mut x = r.get();
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        r.set(x);
        (x % m) as usize
    };
    // An outline: a square with integer vertices along its sides, some
    // pushed in by one (a concave outline with collinear runs).
    let side = 8 + next(8) as i64;
    let per = 2 + next(2) as i64;
    let mut points: Vec<(f64, f64)> = Vec::new();
    for k in 0..4 * per {
        let t = (k % per) * side / per;
        let dent = i64::from(k % per != 0 && next(3) == 0);
        let (x, y) = match k / per {
            0 => (t, dent),
            1 => (side - dent, t),
            2 => (side - t, side - dent),
            _ => (dent, side - t),
        };
        points.push((x as f64, y as f64));
    }
    let n_outline = points.len();
    let marked = next(3) != 0;
    let marker = |choices: &[i32]| {
        if marked {
            choices[next(choices.len() as u64)]
        } else {
            0
        }
    };
    let mut segments: Vec<(usize, usize, i32)> = (0..n_outline)
        .map(|i| (i, (i + 1) % n_outline, marker(&[0, 2, 3])))
        .collect();
    // A small square hole around a centre that is not a vertex.
    let hole = (next(2) == 0).then(|| (side as f64 / 2.0 + 0.5, side as f64 / 2.0 + 0.5));
    let in_hole =
        |q: (f64, f64)| hole.is_some_and(|c| (q.0 - c.0).abs() <= 1.0 && (q.1 - c.1).abs() <= 1.0);
    for _ in 0..4 + next(10) {
        let q = (
            (2 + next(side as u64 - 3)) as f64,
            (2 + next(side as u64 - 3)) as f64,
        );
        if !points.contains(&q) && !in_hole(q) {
            points.push(q);
        }
    }
    let mut holes = Vec::new();
    if let Some(c) = hole {
        let base = points.len();
        points.extend([
            (c.0 - 0.75, c.1 - 0.75),
            (c.0 + 0.75, c.1 - 0.75),
            (c.0 + 0.75, c.1 + 0.75),
            (c.0 - 0.75, c.1 + 0.75),
        ]);
        for i in 0..4 {
            segments.push((base + i, base + (i + 1) % 4, marker(&[0, 5])));
        }
        holes.push(c);
    } else {
        // Chords between interior points that meet no other segment.
        for _ in 0..next(6) {
            let n = points.len() as u64;
            let s = (
                n_outline + next(n - n_outline as u64),
                n_outline + next(n - n_outline as u64),
            );
            if s.0 != s.1 && segments.iter().all(|t| !conflicts(&points, s, (t.0, t.1))) {
                segments.push((s.0, s.1, marker(&[0, 7])));
            }
        }
    }
    let markers =
        (next(2) == 0).then(|| (0..points.len()).map(|_| [0, 0, 4, 9][next(4)]).collect());
    Graph {
        points,
        markers,
        segments,
        holes,
    }
}

/// Triangle's answer and petal's for one graph agree in everything that
/// does not depend on the order of equal-weight choices.
fn compare(g: &Graph, convex: bool, dir: &std::path::Path, seed: u64) {
    let want = triangle(g, convex);
    let got = petal(g, convex, dir);
    let what = || format!("seed {seed}, convex {convex}\n{}", g.poly_text());
    assert_eq!(
        got.vertex_markers,
        want.vertex_markers,
        "vertex markers, {}",
        what()
    );
    assert_eq!(got.segments, want.segments, "segments, {}", what());
    assert_eq!(got.triangles, want.triangles, "triangles, {}", what());
    assert_eq!(got.edges, want.edges, "edges, {}", what());
    assert_eq!(
        got.boundary_edge_markers,
        want.boundary_edge_markers,
        "edge markers, {}",
        what()
    );
}

/// A square outline and chords between its side vertices that cross each
/// other (Triangle and petal both split them), with no three segments
/// through one point and no crossing near a vertex or another crossing.
fn crossing_graph(seed: u64) -> Option<Graph> {
    let r = std::cell::Cell::new(seed.wrapping_mul(0xD1B5_4A32_D192_ED03) | 1);
    let next = |m: u64| {
        let mut x = r.get();
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        r.set(x);
        (x % m) as usize
    };
    let side = 6 + next(6) as i64;
    let mut points = Vec::new();
    for k in 0..4 * side {
        let t = k % side;
        let (x, y) = match k / side {
            0 => (t, 0),
            1 => (side, t),
            2 => (side - t, side),
            _ => (0, side - t),
        };
        points.push((x as f64, y as f64));
    }
    let n = points.len();
    let marked = next(2) == 0;
    let mut segments: Vec<(usize, usize, i32)> = (0..n)
        .map(|i| (i, (i + 1) % n, if marked { [0, 2][next(2)] } else { 0 }))
        .collect();
    let mut chords: Vec<(usize, usize)> = Vec::new();
    for _ in 0..2 + next(4) {
        let (a, b) = (next(n as u64), next(n as u64));
        // Not along a side (nor a corner to its own side).
        let same_side = |i: usize, j: usize| {
            let (p, q) = (points[i], points[j]);
            p.0 == q.0 && (p.0 == 0.0 || p.0 == side as f64)
                || p.1 == q.1 && (p.1 == 0.0 || p.1 == side as f64)
        };
        if a != b && !same_side(a, b) && !chords.contains(&(a, b)) && !chords.contains(&(b, a)) {
            chords.push((a, b));
        }
    }
    // Crossings in floating point: far from vertices, from each other and
    // from every third segment.
    let mut crossings = Vec::new();
    for (i, &(a, b)) in chords.iter().enumerate() {
        for &(c, d) in &chords[i + 1..] {
            let (p, q, s, t) = (points[a], points[b], points[c], points[d]);
            if [a, b].contains(&c) || [a, b].contains(&d) {
                continue;
            }
            let (o1, o2) = (orient(p, q, s), orient(p, q, t));
            let (o3, o4) = (orient(s, t, p), orient(s, t, q));
            if o1 == 0.0 || o2 == 0.0 || o3 == 0.0 || o4 == 0.0 {
                return None;
            }
            if o1 * o2 < 0.0 && o3 * o4 < 0.0 {
                let den = (q.0 - p.0) * (t.1 - s.1) - (q.1 - p.1) * (t.0 - s.0);
                let u = ((s.0 - p.0) * (t.1 - s.1) - (s.1 - p.1) * (t.0 - s.0)) / den;
                crossings.push((p.0 + u * (q.0 - p.0), p.1 + u * (q.1 - p.1), (a, b), (c, d)));
            }
        }
    }
    for (i, c) in crossings.iter().enumerate() {
        let near = |x: f64, y: f64| (c.0 - x).abs() < 1e-6 && (c.1 - y).abs() < 1e-6;
        if points.iter().any(|&(x, y)| near(x, y))
            || crossings[i + 1..].iter().any(|d| near(d.0, d.1))
        {
            return None;
        }
        for &(a, b) in &chords {
            if (a, b) == c.2 || (a, b) == c.3 {
                continue;
            }
            let (p, q) = (points[a], points[b]);
            let along = ((c.0 - p.0) * (q.0 - p.0) + (c.1 - p.1) * (q.1 - p.1))
                / ((q.0 - p.0).powi(2) + (q.1 - p.1).powi(2));
            let foot = (p.0 + along * (q.0 - p.0), p.1 + along * (q.1 - p.1));
            if (0.0..=1.0).contains(&along) && (foot.0 - c.0).hypot(foot.1 - c.1) < 1e-6 {
                return None;
            }
        }
    }
    if crossings.is_empty() {
        return None;
    }
    segments.extend(
        chords
            .iter()
            .map(|&(a, b)| (a, b, if marked { [0, 6][next(2)] } else { 0 })),
    );
    let markers = (next(2) == 0).then(|| (0..points.len()).map(|_| [0, 4][next(2)]).collect());
    Some(Graph {
        points,
        markers,
        segments,
        holes: Vec::new(),
    })
}

#[test]
fn petal_p_splits_crossings_as_triangle_does() {
    let dir = tmp("crossings");
    let mut compared = 0;
    for seed in 1..=200u64 {
        let Some(g) = crossing_graph(seed) else {
            continue;
        };
        for convex in [false, true] {
            compare(&g, convex, &dir, seed);
            compared += 1;
        }
    }
    println!("{compared} crossing graphs compared");
    assert!(compared >= 100, "only {compared} graphs compared");
}

#[test]
fn petal_p_writes_what_triangle_writes() {
    let dir = tmp("graphs");
    let mut compared = 0;
    for seed in 1..=120u64 {
        let g = random_graph(seed);
        for convex in [false, true] {
            compare(&g, convex, &dir, seed);
            compared += 1;
        }
    }
    assert_eq!(compared, 240);
}
