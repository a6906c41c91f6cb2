//! `petal -pq` against Shewchuk's Triangle 1.6 (`triangle-rs`'s bundled
//! `triangle.c`, `-pq` with the same bound) on the same PSLGs: both meet
//! the bound on inputs whose angles allow it, and petal's Steiner points
//! stay near Triangle's. The output is read back from petal's files and
//! measured here, with no petal code.

use std::ffi::CString;
use std::path::PathBuf;
use std::process::Command;

use petal_io::triangle::{parse_ele, parse_node};

struct Graph {
    points: Vec<(f64, f64)>,
    /// Closed loops of point indices: the outline, then holes.
    loops: Vec<Vec<usize>>,
    holes: Vec<(f64, f64)>,
}

impl Graph {
    fn segments(&self) -> Vec<(usize, usize)> {
        self.loops
            .iter()
            .flat_map(|l| (0..l.len()).map(move |i| (l[i], l[(i + 1) % l.len()])))
            .collect()
    }

    fn poly_text(&self) -> String {
        let mut s = format!("{} 2 0 0\n", self.points.len());
        for (i, &(x, y)) in self.points.iter().enumerate() {
            s.push_str(&format!("{i} {x:?} {y:?}\n"));
        }
        let segs = self.segments();
        s.push_str(&format!("{} 0\n", segs.len()));
        for (i, &(a, b)) in segs.iter().enumerate() {
            s.push_str(&format!("{i} {a} {b}\n"));
        }
        s.push_str(&format!("{}\n", self.holes.len()));
        for (i, &(x, y)) in self.holes.iter().enumerate() {
            s.push_str(&format!("{i} {x:?} {y:?}\n"));
        }
        s
    }
}

/// The smallest angle (degrees) of triangles given as point triples.
fn smallest_angle(tris: &[[(f64, f64); 3]]) -> f64 {
    let mut min = 180.0f64;
    for t in tris {
        for k in 0..3 {
            let (a, b, c) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
            let (ux, uy, wx, wy) = (b.0 - a.0, b.1 - a.1, c.0 - a.0, c.1 - a.1);
            let angle = (ux * wy - uy * wx)
                .abs()
                .atan2(ux * wx + uy * wy)
                .to_degrees();
            min = min.min(angle);
        }
    }
    min
}

/// Triangle's `-pzQq<angle>`: (vertices, triangles as point triples).
fn triangle(g: &Graph, angle: f64) -> (usize, Vec<[(f64, f64); 3]>) {
    use triangle_rs::{triangulate, triangulateio, trifree};
    let mut pts: Vec<f64> = g.points.iter().flat_map(|&(x, y)| [x, y]).collect();
    let mut segs: Vec<i32> = g
        .segments()
        .iter()
        .flat_map(|&(a, b)| [a as i32, b as i32])
        .collect();
    let mut holes: Vec<f64> = g.holes.iter().flat_map(|&(x, y)| [x, y]).collect();
    let mut input = triangulateio {
        pointlist: pts.as_mut_ptr(),
        numberofpoints: g.points.len() as i32,
        segmentlist: segs.as_mut_ptr(),
        numberofsegments: (segs.len() / 2) as i32,
        holelist: if holes.is_empty() {
            std::ptr::null_mut()
        } else {
            holes.as_mut_ptr()
        },
        numberofholes: g.holes.len() as i32,
        ..Default::default()
    };
    let mut out = triangulateio::default();
    let switches = CString::new(format!("pzQq{angle}")).unwrap();
    // SAFETY: `input` points at live vectors of the sizes it states; Triangle
    // allocates every output array of `out`, freed below with trifree.
    unsafe {
        triangulate(
            switches.as_ptr() as *mut _,
            &mut input,
            &mut out,
            std::ptr::null_mut(),
        );
        let n = out.numberofpoints as usize;
        let p = std::slice::from_raw_parts(out.pointlist, 2 * n);
        let nt = out.numberoftriangles as usize;
        let tl = std::slice::from_raw_parts(out.trianglelist, 3 * nt);
        let at = |i: i32| (p[2 * i as usize], p[2 * i as usize + 1]);
        let tris = (0..nt)
            .map(|t| [at(tl[3 * t]), at(tl[3 * t + 1]), at(tl[3 * t + 2])])
            .collect();
        for ptr in [
            out.pointlist as *mut i32,
            out.pointmarkerlist,
            out.trianglelist,
            out.segmentlist,
            out.segmentmarkerlist,
        ] {
            if !ptr.is_null() {
                trifree(ptr);
            }
        }
        (n, tris)
    }
}

/// `petal -pzQq<angle>` on the graph's `.poly`, read back.
fn petal(g: &Graph, angle: f64, name: &str) -> (usize, Vec<[(f64, f64); 3]>) {
    let d = std::env::temp_dir().join(format!("petal-refine-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    let poly = d.join("g.poly");
    std::fs::write(&poly, g.poly_text()).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_petal"))
        .args([&format!("-pzQq{angle}"), poly.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let read =
        |ext: &str| std::fs::read_to_string(PathBuf::from(&d).join(format!("g.1.{ext}"))).unwrap();
    let node = parse_node(&read("node"), "g.1.node").unwrap();
    let ele = parse_ele(&read("ele"), "g.1.ele", &node).unwrap();
    let at = |i: usize| (node.points[i].x, node.points[i].y);
    let tris = ele
        .triangles
        .iter()
        .map(|t| [at(t[0]), at(t[1]), at(t[2])])
        .collect();
    (node.points.len(), tris)
}

fn inputs() -> Vec<(&'static str, Graph)> {
    let ring = |n: usize, r: f64, wobble: f64| -> Vec<(f64, f64)> {
        (0..n)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / n as f64;
                let rr = r * (1.0 + wobble * (3.0 * t).sin());
                (rr * t.cos(), rr * t.sin())
            })
            .collect()
    };
    let mut annulus = ring(40, 1.0, 0.1);
    annulus.extend(ring(16, 0.3, 0.0));
    vec![
        (
            "square",
            Graph {
                points: vec![(0.0, 0.0), (3.0, 0.0), (3.0, 1.0), (0.0, 1.0)],
                loops: vec![vec![0, 1, 2, 3]],
                holes: vec![],
            },
        ),
        (
            "wavy_disc",
            Graph {
                points: ring(60, 1.0, 0.15),
                loops: vec![(0..60).collect()],
                holes: vec![],
            },
        ),
        (
            "annulus",
            Graph {
                points: annulus,
                loops: vec![(0..40).collect(), (40..56).collect()],
                holes: vec![(0.0, 0.0)],
            },
        ),
        (
            "comb",
            Graph {
                points: vec![
                    (0.0, 0.0),
                    (6.0, 0.0),
                    (6.0, 2.0),
                    (5.0, 2.0),
                    (5.0, 0.5),
                    (4.0, 0.5),
                    (4.0, 2.0),
                    (3.0, 2.0),
                    (3.0, 0.5),
                    (2.0, 0.5),
                    (2.0, 2.0),
                    (1.0, 2.0),
                    (1.0, 0.5),
                    (0.0, 0.5),
                ],
                loops: vec![(0..14).collect()],
                holes: vec![],
            },
        ),
    ]
}

#[test]
fn both_meet_the_bound_with_comparable_steiner_points() {
    for angle in [20.0, 30.0, 33.0] {
        for (name, g) in inputs() {
            let (tv, tt) = triangle(&g, angle);
            let (pv, pt) = petal(&g, angle, &format!("{name}-{angle}"));
            let (tmin, pmin) = (smallest_angle(&tt), smallest_angle(&pt));
            assert!(tmin >= angle - 1e-9, "Triangle {name} q{angle}: {tmin}");
            assert!(pmin >= angle - 1e-9, "petal {name} q{angle}: {pmin}");
            let inputs = g.points.len();
            let (ts, ps) = (tv - inputs, pv - inputs);
            println!("{name} q{angle}: Steiner points petal {ps}, Triangle {ts}; smallest angle petal {pmin:.2}, Triangle {tmin:.2}");
            assert!(
                ps as f64 <= 1.5 * ts as f64 + 10.0,
                "{name} q{angle}: petal {ps}, Triangle {ts}"
            );
        }
    }
}

/// Triangle's `-o2` layout, which petal's `.ele` follows: node `3 + k` of
/// a triangle is the midpoint of the side opposite corner `k`.
#[test]
fn triangle_second_order_nodes_are_opposite_the_corners_as_petal_writes_them() {
    use triangle_rs::{triangulate, triangulateio, trifree};
    let mut pts: Vec<f64> = vec![0.0, 0.0, 3.0, 0.0, 3.0, 2.0, 0.0, 2.0];
    let mut input = triangulateio {
        pointlist: pts.as_mut_ptr(),
        numberofpoints: 4,
        ..Default::default()
    };
    let mut out = triangulateio::default();
    let switches = CString::new("zQq25o2").unwrap();
    // SAFETY: `input` points at a live vector of the size it states;
    // Triangle allocates the output arrays, freed below with trifree.
    let (corners, nodes) = unsafe {
        triangulate(
            switches.as_ptr() as *mut _,
            &mut input,
            &mut out,
            std::ptr::null_mut(),
        );
        let n = out.numberofpoints as usize;
        let k = out.numberofcorners as usize;
        let nt = out.numberoftriangles as usize;
        let p = std::slice::from_raw_parts(out.pointlist, 2 * n).to_vec();
        let tl = std::slice::from_raw_parts(out.trianglelist, k * nt).to_vec();
        for ptr in [
            out.pointlist as *mut i32,
            out.pointmarkerlist,
            out.trianglelist,
        ] {
            if !ptr.is_null() {
                trifree(ptr);
            }
        }
        (k, (p, tl))
    };
    assert_eq!(corners, 6);
    let (p, tl) = nodes;
    let at = |i: i32| (p[2 * i as usize], p[2 * i as usize + 1]);
    assert!(!tl.is_empty());
    for t in tl.chunks(6) {
        for k in 0..3 {
            let (a, b) = (at(t[(k + 1) % 3]), at(t[(k + 2) % 3]));
            assert_eq!(at(t[3 + k]), ((a.0 + b.0) * 0.5, (a.1 + b.1) * 0.5));
        }
    }
}
