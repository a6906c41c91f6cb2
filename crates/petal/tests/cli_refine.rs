//! The refinement switches of the `petal` program beyond `-q -a -S`:
//! `-o2`, `-Y`, `-YY`, `-D`, checked on the files written, by oracles of
//! their own (robust's predicates, brute force).

use std::path::Path;

use petal_io::triangle::{parse_node, parse_poly};

mod common;
use common::{petal, tmp};

/// A square of side 4 with a square hole and an interior bar from the
/// outer corner region towards the hole; markers 1 outside, 2 on the hole,
/// 3 on the bar.
const HOLED: &str = "\
10 2 1 0
1 0 0 1.0
2 4 0 2.0
3 4 4 3.0
4 0 4 4.0
5 1.5 1.5 5.0
6 2.5 1.5 6.0
7 2.5 2.5 7.0
8 1.5 2.5 8.0
9 0.3 3.7 9.0
10 1.4 2.7 10.0
9 1
1 1 2 1
2 2 3 1
3 3 4 1
4 4 1 1
5 5 6 2
6 6 7 2
7 7 8 2
8 8 5 2
9 9 10 3
1
1 2 2
";

fn write_input(dir: &Path) -> String {
    let poly = dir.join("holed.poly");
    std::fs::write(&poly, HOLED).unwrap();
    poly.display().to_string()
}

/// The numbers of each data line of a Triangle file (comments and the
/// header dropped).
fn rows(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .map(|l| l.split('#').next().unwrap().trim())
        .filter(|l| !l.is_empty())
        .skip(1)
        .map(|l| l.split_whitespace().map(|x| x.parse().unwrap()).collect())
        .collect()
}

fn c(p: (f64, f64)) -> robust::Coord<f64> {
    robust::Coord { x: p.0, y: p.1 }
}

#[test]
fn second_order_nodes_are_the_midpoints_of_the_sides() {
    let d = tmp("o2");
    let input = write_input(&d);
    let (code, _, err) = petal(&["-pq28o2eQ", &input]);
    assert_eq!(code, 0, "{err}");
    let node_text = std::fs::read_to_string(d.join("holed.1.node")).unwrap();
    let ele_text = std::fs::read_to_string(d.join("holed.1.ele")).unwrap();
    let edge_text = std::fs::read_to_string(d.join("holed.1.edge")).unwrap();
    assert!(
        ele_text.lines().next().unwrap().split_whitespace().nth(1) == Some("6"),
        "{ele_text}"
    );
    let nodes = parse_node(&node_text, "holed.1.node").unwrap();
    let at = |i: f64| {
        let p = nodes.points[i as usize - 1];
        (p.x, p.y)
    };
    let attribute = |i: f64| nodes.attributes[i as usize - 1];
    let edges = rows(&edge_text);
    let triangles = rows(&ele_text);
    let mut midpoint_nodes = std::collections::HashSet::new();
    let mut corner_nodes = std::collections::HashSet::new();
    for t in &triangles {
        assert_eq!(t.len(), 7, "{t:?}");
        let corners = [at(t[1]), at(t[2]), at(t[3])];
        assert!(robust::orient2d(c(corners[0]), c(corners[1]), c(corners[2])) > 0.0);
        for k in 0..3 {
            let (a, b) = (corners[(k + 1) % 3], corners[(k + 2) % 3]);
            let m = at(t[4 + k]);
            assert_eq!(m, ((a.0 + b.0) * 0.5, (a.1 + b.1) * 0.5), "{t:?}");
            let (ia, ib) = (t[1 + (k + 1) % 3], t[1 + (k + 2) % 3]);
            assert_eq!(
                attribute(t[4 + k]),
                0.5 * (attribute(ia) + attribute(ib)),
                "a midpoint's attribute is the mean of its ends'"
            );
            midpoint_nodes.insert(t[4 + k] as usize);
        }
        for &v in &t[1..4] {
            corner_nodes.insert(v as usize);
        }
    }
    // One node per edge, shared by the triangles on both sides, and
    // numbered after every corner.
    assert_eq!(midpoint_nodes.len(), edges.len());
    assert_eq!(nodes.points.len(), corner_nodes.len() + edges.len());
    assert!(midpoint_nodes.iter().min() > corner_nodes.iter().max());
    // Markers: a midpoint on the hole's boundary takes the hole's marker.
    let marker = |i: usize| nodes.markers.as_ref().unwrap()[i - 1];
    let on_hole = midpoint_nodes
        .iter()
        .filter(|&&i| {
            let (x, y) = at(i as f64);
            (1.5..=2.5).contains(&x) && (1.5..=2.5).contains(&y)
        })
        .collect::<Vec<_>>();
    assert!(!on_hole.is_empty());
    assert!(on_hole.iter().all(|&&i| marker(i) == 2));
}

/// The input's segments that the output `.poly` still holds whole.
fn whole_segments(dir: &Path) -> usize {
    let input = parse_poly(HOLED, "holed.poly", None).unwrap();
    let node = parse_node(
        &std::fs::read_to_string(dir.join("holed.1.node")).unwrap(),
        "holed.1.node",
    )
    .unwrap();
    let out = parse_poly(
        &std::fs::read_to_string(dir.join("holed.1.poly")).unwrap(),
        "holed.1.poly",
        Some(&node),
    )
    .unwrap();
    // Input vertices keep their numbers in the output.
    let key = |[a, b]: [usize; 2]| (a.min(b), a.max(b));
    let written: std::collections::HashSet<_> = out.segments.iter().map(|&s| key(s)).collect();
    input
        .segments
        .iter()
        .filter(|&&s| written.contains(&key(s)))
        .count()
}

#[test]
fn no_bisect_keeps_the_boundary_or_every_segment_whole() {
    let d = tmp("Y");
    let input = write_input(&d);
    let (code, out, err) = petal(&["-pq30V", &input]);
    assert_eq!(code, 0, "{err}");
    assert!(whole_segments(&d) < 9, "plain -q splits segments: {out}");
    let (code, out, err) = petal(&["-pq30YV", &input]);
    assert_eq!(code, 0, "{err}");
    // The eight boundary segments stay whole; the bar is split.
    assert_eq!(whole_segments(&d), 8, "{out}");
    let (code, out, err) = petal(&["-pq30YYV", &input]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(whole_segments(&d), 9, "{out}");
    assert!(out.contains("Steiner points on segments:     0"), "{out}");
}

#[test]
fn conforming_delaunay_makes_every_triangle_delaunay() {
    let d = tmp("D");
    let input = write_input(&d);
    for switches in ["-pDQ", "-pq25DQ"] {
        let (code, _, err) = petal(&[switches, &input]);
        assert_eq!(code, 0, "{err}");
        let nodes = parse_node(
            &std::fs::read_to_string(d.join("holed.1.node")).unwrap(),
            "holed.1.node",
        )
        .unwrap();
        let pts: Vec<(f64, f64)> = nodes.points.iter().map(|p| (p.x, p.y)).collect();
        let ele = rows(&std::fs::read_to_string(d.join("holed.1.ele")).unwrap());
        for t in &ele {
            let [a, b, cc] = [t[1], t[2], t[3]].map(|i| pts[i as usize - 1]);
            for &p in &pts {
                let det = robust::incircle(c(a), c(b), c(cc), c(p));
                assert!(
                    det <= 0.0,
                    "{switches}: {p:?} is inside the circle of {t:?}"
                );
            }
        }
    }
}

/// The triangles of an output, as sorted triples of corner positions.
fn triangle_set(dir: &Path, base: &str) -> Vec<[(u64, u64); 3]> {
    let nodes = parse_node(
        &std::fs::read_to_string(dir.join(format!("{base}.node"))).unwrap(),
        "n",
    )
    .unwrap();
    let ele = rows(&std::fs::read_to_string(dir.join(format!("{base}.ele"))).unwrap());
    let mut out: Vec<[(u64, u64); 3]> = ele
        .iter()
        .map(|t| {
            let mut c = [t[1], t[2], t[3]].map(|i| {
                let p = nodes.points[i as usize - 1];
                (p.x.to_bits(), p.y.to_bits())
            });
            c.sort();
            c
        })
        .collect();
    out.sort();
    out
}

fn corners(dir: &Path, base: &str) -> Vec<[(f64, f64); 3]> {
    let nodes = parse_node(
        &std::fs::read_to_string(dir.join(format!("{base}.node"))).unwrap(),
        "n",
    )
    .unwrap();
    rows(&std::fs::read_to_string(dir.join(format!("{base}.ele"))).unwrap())
        .iter()
        .map(|t| {
            [t[1], t[2], t[3]].map(|i| {
                let p = nodes.points[i as usize - 1];
                (p.x, p.y)
            })
        })
        .collect()
}

fn smallest_angle(t: [(f64, f64); 3]) -> f64 {
    (0..3)
        .map(|k| {
            let (o, a, b) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
            let (u, w) = ((a.0 - o.0, a.1 - o.1), (b.0 - o.0, b.1 - o.1));
            let cross = u.0 * w.1 - u.1 * w.0;
            let dot = u.0 * w.0 + u.1 * w.1;
            cross.atan2(dot).abs().to_degrees()
        })
        .fold(180.0, f64::min)
}

#[test]
fn a_mesh_read_back_with_r_is_the_same_mesh_and_refines_further() {
    let d = tmp("r");
    let input = write_input(&d);
    let (code, _, err) = petal(&["-pq25Q", &input]);
    assert_eq!(code, 0, "{err}");
    let first = triangle_set(&d, "holed.1");
    // -r alone: the mesh comes back as it was (the hole kept out by the
    // triangles' own boundary, without the .poly).
    let (code, _, err) = petal(&["-rQ", d.join("holed.1").to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(triangle_set(&d, "holed.2"), first);
    assert!(!d.join("holed.2.poly").exists(), "no .poly without -p");
    // -rpq33: refined further, to the new bound, segments and hole kept.
    let (code, out, err) = petal(&["-rpq33V", d.join("holed.1.ele").to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("Opening"), "{out}");
    let refined = corners(&d, "holed.2");
    assert!(refined.len() > first.len());
    let mut area = 0.0;
    for t in &refined {
        assert!(smallest_angle(*t) >= 33.0 - 1e-9, "{t:?}");
        let centre = (
            (t[0].0 + t[1].0 + t[2].0) / 3.0,
            (t[0].1 + t[1].1 + t[2].1) / 3.0,
        );
        let in_hole = (1.5..2.5).contains(&centre.0) && (1.5..2.5).contains(&centre.1);
        assert!(!in_hole, "{t:?} is in the hole");
        area += 0.5 * robust::orient2d(c(t[0]), c(t[1]), c(t[2]));
    }
    assert!((area - 15.0).abs() < 1e-9, "the domain's area is {area}");
}

#[test]
fn an_area_file_bounds_each_input_triangle_where_it_was() {
    let d = tmp("ra");
    let input = write_input(&d);
    let (code, _, err) = petal(&["-pQ", &input]);
    assert_eq!(code, 0, "{err}");
    let before = corners(&d, "holed.1");
    // A bound of 0.01 on the triangles right of x = 2, none elsewhere.
    let bound = |t: &[(f64, f64); 3]| {
        let x = (t[0].0 + t[1].0 + t[2].0) / 3.0;
        if x > 2.0 {
            0.01
        } else {
            -1.0
        }
    };
    let mut area_text = format!("{}\n", before.len());
    for (i, t) in before.iter().enumerate() {
        area_text.push_str(&format!("{} {}\n", i + 1, bound(t)));
    }
    std::fs::write(d.join("holed.1.area"), area_text).unwrap();
    let (code, _, err) = petal(&["-raQ", d.join("holed.1").to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let after = corners(&d, "holed.2");
    let inside = |t: &[(f64, f64); 3], p: (f64, f64)| {
        let s = [
            robust::orient2d(c(t[0]), c(t[1]), c(p)),
            robust::orient2d(c(t[1]), c(t[2]), c(p)),
            robust::orient2d(c(t[2]), c(t[0]), c(p)),
        ];
        s.iter().all(|&x| x >= 0.0) || s.iter().all(|&x| x <= 0.0)
    };
    let (mut bounded, mut free) = (0, 0);
    for t in &after {
        let centre = (
            (t[0].0 + t[1].0 + t[2].0) / 3.0,
            (t[0].1 + t[1].1 + t[2].1) / 3.0,
        );
        let area = 0.5 * robust::orient2d(c(t[0]), c(t[1]), c(t[2])).abs();
        let home = before.iter().find(|b| inside(b, centre)).unwrap();
        if bound(home) > 0.0 {
            bounded += 1;
            assert!(area <= bound(home), "{t:?} has area {area}");
        } else {
            free += 1;
        }
    }
    assert!(bounded > 4 * free, "{bounded} bounded, {free} free");
    // The .area file's count must match the .ele file's.
    std::fs::write(d.join("holed.1.area"), "3\n1 0.1\n2 0.1\n3 0.1\n").unwrap();
    let (code, _, err) = petal(&["-raQ", d.join("holed.1").to_str().unwrap()]);
    assert_ne!(code, 0);
    assert!(err.contains("gives 3 areas"), "{err}");
}

#[test]
fn a_mesh_that_is_not_a_triangulation_is_refused() {
    let d = tmp("rbad");
    std::fs::write(d.join("m.node"), "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n").unwrap();
    // Two triangles on the same side of edge 1-3.
    std::fs::write(d.join("m.ele"), "2 3 0\n1 1 2 3\n2 1 3 2\n").unwrap();
    let (code, _, err) = petal(&["-rQ", d.join("m").to_str().unwrap()]);
    assert_ne!(code, 0);
    assert!(err.contains("overlapping"), "{err}");
    let (code, _, err) = petal(&["-rQ", d.join("missing").to_str().unwrap()]);
    assert_ne!(code, 0);
    assert!(err.contains("missing.node"), "{err}");
}

#[test]
fn the_picture_marks_what_stayed_bad_and_what_could_not_be_fixed() {
    let d = tmp("svg");
    // A wedge of 5 degrees: the triangles at its tip cannot be fixed.
    let t = 5f64.to_radians();
    let wedge = format!(
        "3 2 0 0\n1 0 0\n2 10 0\n3 {} {}\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n",
        10.0 * t.cos(),
        10.0 * t.sin()
    );
    let poly = d.join("wedge.poly");
    std::fs::write(&poly, wedge).unwrap();
    let svg = d.join("w.svg");
    let draw = |switches: &str| {
        let (code, _, err) = petal(&[
            switches,
            "--svg",
            svg.to_str().unwrap(),
            poly.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{err}");
        std::fs::read_to_string(&svg).unwrap()
    };
    let picture = draw("-pq30Q");
    assert!(
        picture.contains("#e74c3c") && picture.contains("unfixable"),
        "{picture}"
    );
    assert!(!picture.contains("still bad"));
    // Capped after 3 Steiner points: bad triangles are left that a point
    // could fix.
    let picture = draw("-pq30S3Q");
    assert!(
        picture.contains("#f5b041") && picture.contains("still bad"),
        "{picture}"
    );
    // Without refinement nothing is marked.
    let picture = draw("-pQ");
    assert!(!picture.contains("#f5b041") && !picture.contains("#e74c3c"));
}

#[test]
fn method_acute_places_locally_optimal_points() {
    let d = tmp("acute");
    let input = write_input(&d);
    let steiner = |out: &str| -> usize {
        ["on segments:", "at circumcentres:", "at off-centres:"]
            .iter()
            .map(|key| {
                let line = out.lines().find(|l| l.contains(key)).unwrap();
                line.split(':')
                    .nth(1)
                    .unwrap()
                    .trim()
                    .parse::<usize>()
                    .unwrap()
            })
            .sum::<usize>()
            + out
                .lines()
                .find(|l| l.contains("on Voronoi edges"))
                .map_or(0, |l| {
                    l.split(|c: char| !c.is_ascii_digit())
                        .filter(|s| !s.is_empty())
                        .map(|s| s.parse::<usize>().unwrap())
                        .sum()
                })
    };
    // Against Triangle's rule (off-centres without relocation): with
    // relocation the off-centres come close to aCute on so small an input.
    let (code, plain, err) = petal(&["-pq34V", "--no-relocate", &input]);
    assert_eq!(code, 0, "{err}");
    let (code, acute, err) = petal(&["-pq34V", "--method", "acute", &input]);
    assert_eq!(code, 0, "{err}");
    for t in corners(&d, "holed.1") {
        assert!(smallest_angle(t) >= 34.0 - 1e-9, "{t:?}");
    }
    assert!(steiner(&acute) < steiner(&plain), "{acute}\n{plain}");
    assert!(acute.contains("on Voronoi edges") && !plain.contains("on Voronoi edges"));
    // aCute's relocation is on by default with the method, off with
    // --no-relocate.
    assert!(acute.contains("Free vertices relocated:"), "{acute}");
    let (code, unmoved, err) = petal(&["-pq34V", "--method", "acute", "--no-relocate", &input]);
    assert_eq!(code, 0, "{err}");
    assert!(!unmoved.contains("Free vertices relocated:"), "{unmoved}");
    for t in corners(&d, "holed.1") {
        assert!(smallest_angle(t) >= 34.0 - 1e-9, "{t:?}");
    }
    let (code, ruppert, err) = petal(&["-pq25V", "--method", "ruppert", &input]);
    assert_eq!(code, 0, "{err}");
    assert!(
        ruppert.contains("Steiner points at off-centres:  0"),
        "{ruppert}"
    );
    // Below 30 degrees the closing sweep deletes unneeded Steiner points:
    // the .node file holds the input, the insertions, less the removals.
    // (On a wavy circle of 120 vertices: points placed for angles.)
    let n = 120;
    let mut wavy = format!("{n} 2 0 0\n");
    for i in 0..n {
        let t = std::f64::consts::TAU * i as f64 / n as f64;
        let r = 1.0 + 0.05 * (3.0 * t).sin();
        wavy.push_str(&format!("{} {} {}\n", i + 1, r * t.cos(), r * t.sin()));
    }
    wavy.push_str(&format!("{n} 0\n"));
    for i in 0..n {
        wavy.push_str(&format!("{} {} {}\n", i + 1, i + 1, (i + 1) % n + 1));
    }
    wavy.push_str("0\n");
    let wavy_input = d.join("wavy.poly");
    std::fs::write(&wavy_input, wavy).unwrap();
    let wavy_input = wavy_input.display().to_string();
    let (code, swept, err) = petal(&["-pq25V", &wavy_input]);
    assert_eq!(code, 0, "{err}");
    // The first number after the label in -V's report.
    let count = |label: &str| {
        swept.lines().find(|l| l.contains(label)).and_then(|l| {
            l.split(':')
                .nth(1)?
                .split_whitespace()
                .next()?
                .parse::<usize>()
                .ok()
        })
    };
    let removed = count("Steiner points removed:").unwrap_or_else(|| panic!("{swept}"));
    let deleted = count("deleted again:").unwrap_or(0);
    let nodes = std::fs::read_to_string(d.join("wavy.1.node")).unwrap();
    let written: usize = nodes.split_whitespace().next().unwrap().parse().unwrap();
    assert!(removed > 0);
    assert_eq!(written, n + steiner(&swept) - removed - deleted, "{swept}");
    for t in corners(&d, "wavy.1") {
        assert!(smallest_angle(t) >= 25.0 - 1e-9, "{t:?}");
    }
    let (code, unswept, err) = petal(&["-pq25V", "--no-relocate", &wavy_input]);
    assert_eq!(code, 0, "{err}");
    assert!(!unswept.contains("Steiner points removed:"), "{unswept}");
}

#[test]
fn ops_after_refinement_are_repaired_one_by_one() {
    let d = tmp("ops");
    let input = write_input(&d);
    let ops = d.join("ops.txt");
    std::fs::write(
        &ops,
        "iv 1.0 1.0\niv 3.1 0.7\niv 0.8 3.3\nmode any\niv 2 3.5\nmode delaunay\niec 3.2 3.0 3.6 3.4\n",
    )
    .unwrap();
    let (code, out, err) = petal(&["-pq30V", "--ops", ops.to_str().unwrap(), &input]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("ops.txt:5:") && err.contains("mode any"),
        "{err}"
    );
    assert!(out.contains("6 operations done, 1 refused"), "{out}");
    let tris = corners(&d, "holed.1");
    let nodes = parse_node(
        &std::fs::read_to_string(d.join("holed.1.node")).unwrap(),
        "n",
    )
    .unwrap();
    // The survey points are in the output, and every angle is at least 30.
    for p in [(1.0, 1.0), (3.1, 0.7), (0.8, 3.3), (3.2, 3.0), (3.6, 3.4)] {
        assert!(
            nodes.points.iter().any(|q| (q.x, q.y) == p),
            "{p:?} is not in the output"
        );
    }
    for t in tris {
        assert!(smallest_angle(t) >= 30.0 - 1e-9, "{t:?}");
    }
}
