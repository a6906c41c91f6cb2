//! The options beyond the bounds: protected segments (Triangle's `-Y` and
//! `-YY`), a user's size criterion, and conforming Delaunay meshes; each
//! checked by an oracle of its own (`robust`'s predicates, brute force).

use petal_mesh::{DVec2, Mesh, VertexId};
use petal_refine::{Encroachment, Options, Refiner, SegmentSplits, Unfixable};
use petal_update::pslg::{build_pslg, Pslg, PslgOptions, Segment};

mod common;
use common::{coord as c, polygon, smallest_angle, sorted};

/// A square of side 4 with a hole, and an interior segment crossing it
/// between the outside and the hole: boundary and interior segments both.
fn square_with_hole_and_bar() -> Pslg {
    let pts = [
        (0.0, 0.0),
        (4.0, 0.0),
        (4.0, 4.0),
        (0.0, 4.0),
        (1.5, 1.5),
        (2.5, 1.5),
        (2.5, 2.5),
        (1.5, 2.5),
        (0.3, 3.7),
        (1.4, 2.7),
    ];
    let seg = |a, b| Segment { a, b, marker: 0 };
    Pslg {
        points: pts.iter().map(|&(x, y)| DVec2::new(x, y)).collect(),
        segments: vec![
            seg(0, 1),
            seg(1, 2),
            seg(2, 3),
            seg(3, 0),
            seg(4, 5),
            seg(5, 6),
            seg(6, 7),
            seg(7, 4),
            seg(8, 9),
        ],
        holes: vec![DVec2::new(2.0, 2.0)],
        ..Pslg::default()
    }
}

fn refine(pslg: &Pslg, options: Options) -> (Refiner, petal_refine::Report) {
    let built = build_pslg(pslg, PslgOptions::default()).unwrap();
    let mut refiner = Refiner::new(built.mesh, options).unwrap();
    let report = refiner.run().unwrap();
    let valid = refiner.mesh().check();
    assert!(valid.is_ok(), "{valid:?}");
    assert!(!report.capped, "{report:?}");
    (refiner, report)
}

/// The vertices strictly between the ends of segment `s` and on its line
/// (to rounding: a split point is the nearest double to the line).
fn vertices_inside(mesh: &Mesh, pslg: &Pslg, s: &Segment) -> usize {
    let (a, b) = (pslg.points[s.a], pslg.points[s.b]);
    mesh.vertices()
        .map(|v| mesh.position(v).unwrap())
        .filter(|&p| {
            let off = robust::orient2d(c(a), c(b), c(p)).abs();
            p != a && p != b && off <= 1e-12 * a.distance_squared(b) && (p - a).dot(p - b) < 0.0
        })
        .count()
}

/// Every domain triangle below `q` degrees is one the report names.
fn bad_ones_are_reported(refiner: &Refiner, report: &petal_refine::Report, q: f64) -> usize {
    let mesh = refiner.mesh();
    let named: Vec<[VertexId; 3]> = report
        .unfixable
        .iter()
        .map(|u| sorted(u.corners()))
        .collect();
    let mut bad = 0;
    for t in mesh.domain_triangles() {
        let p = mesh.triangle_points(t).unwrap();
        if smallest_angle(p) < q - 1e-9 {
            bad += 1;
            let corners = sorted(mesh.triangle_vertices(t).unwrap());
            assert!(named.contains(&corners), "{p:?} is bad and not reported");
        }
    }
    bad
}

#[test]
fn interior_only_keeps_the_boundary_whole_and_splits_the_bar() {
    let g = square_with_hole_and_bar();
    let options = Options {
        min_angle: Some(30.0),
        split_segments: SegmentSplits::InteriorOnly,
        ..Options::default()
    };
    let (refiner, report) = refine(&g, options);
    let mesh = refiner.mesh();
    for s in &g.segments[..8] {
        assert_eq!(vertices_inside(mesh, &g, s), 0, "boundary {s:?} was split");
    }
    assert!(
        vertices_inside(mesh, &g, &g.segments[8]) > 0,
        "the interior bar was never split: {report:?}"
    );
    bad_ones_are_reported(&refiner, &report, 30.0);
    assert!(report.steiner() > 0);
}

#[test]
fn never_splits_no_segment_and_names_what_stays_bad() {
    let g = square_with_hole_and_bar();
    let options = Options {
        min_angle: Some(30.0),
        split_segments: SegmentSplits::Never,
        ..Options::default()
    };
    let (refiner, report) = refine(&g, options);
    let mesh = refiner.mesh();
    for s in &g.segments {
        assert_eq!(vertices_inside(mesh, &g, s), 0, "{s:?} was split");
    }
    assert_eq!(report.segment, 0);
    let bad = bad_ones_are_reported(&refiner, &report, 30.0);
    // Against the bar's ends the bound cannot hold without splitting it.
    assert!(bad > 0);
    assert!(report
        .unfixable
        .iter()
        .any(|u| matches!(u, Unfixable::ProtectedSegment(_))));
    // And away from the segments every triangle is good: fewer bad ones
    // than the unrefined mesh had.
    assert!(report.still_bad >= bad);
}

#[test]
fn a_user_criterion_grades_the_mesh() {
    let g = square_with_hole_and_bar();
    let wanted = |p: [DVec2; 3], area: f64| {
        let centre = (p[0] + p[1] + p[2]) / 3.0;
        area > 1e-3 * (1.0 + 4.0 * centre.distance_squared(DVec2::new(4.0, 0.0)))
    };
    let built = build_pslg(&g, PslgOptions::default()).unwrap();
    let options = Options {
        min_angle: Some(25.0),
        ..Options::default()
    };
    let mut refiner = Refiner::new(built.mesh, options)
        .unwrap()
        .with_unsuitable(wanted);
    let report = refiner.run().unwrap();
    let mesh = refiner.mesh();
    assert!(mesh.check().is_ok());
    assert_eq!(report.still_bad, 0, "{report:?}");
    let mut near = 0;
    let mut far = 0;
    for t in mesh.domain_triangles() {
        let p = mesh.triangle_points(t).unwrap();
        let area = 0.5 * robust::orient2d(c(p[0]), c(p[1]), c(p[2]));
        assert!(!wanted(p, area), "{p:?} is still unsuitable");
        assert!(smallest_angle(p) >= 25.0 - 1e-9, "{p:?}");
        let centre = (p[0] + p[1] + p[2]) / 3.0;
        if centre.distance(DVec2::new(4.0, 0.0)) < 1.0 {
            near += 1;
        } else if centre.distance(DVec2::new(0.0, 4.0)) < 1.0 {
            far += 1;
        }
    }
    assert!(near > 4 * far, "not graded: {near} near, {far} far");
}

#[test]
fn a_criterion_that_always_holds_ends_at_the_cap() {
    let g = square_with_hole_and_bar();
    let built = build_pslg(&g, PslgOptions::default()).unwrap();
    let options = Options {
        max_steiner: Some(500),
        ..Options::default()
    };
    let mut refiner = Refiner::new(built.mesh, options)
        .unwrap()
        .with_unsuitable(|_, _| true);
    let report = refiner.run().unwrap();
    assert!(refiner.mesh().check().is_ok());
    assert!(report.capped);
    assert_eq!(report.steiner(), 500);
}

/// Brute force: no vertex strictly inside any domain triangle's
/// circumcircle.
fn conforming_delaunay(mesh: &Mesh) -> bool {
    let points: Vec<DVec2> = mesh.vertices().map(|v| mesh.position(v).unwrap()).collect();
    mesh.domain_triangles().all(|t| {
        let p = mesh.triangle_points(t).unwrap();
        points
            .iter()
            .all(|&d| robust::incircle(c(p[0]), c(p[1]), c(p[2]), c(d)) <= 0.0)
    })
}

#[test]
fn diametral_circles_alone_make_the_mesh_conforming_delaunay() {
    // Segments that pass close to vertices: their constrained Delaunay
    // triangulation is far from Delaunay.
    let mut g = Pslg {
        points: vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(10.0, 0.0),
            DVec2::new(10.0, 10.0),
            DVec2::new(0.0, 10.0),
        ],
        ..Pslg::default()
    };
    for k in 0..4 {
        let i = g.points.len();
        let y = 1.0 + 2.0 * k as f64;
        g.points.push(DVec2::new(0.5, y));
        g.points.push(DVec2::new(9.5, y + 0.3));
        g.points.push(DVec2::new(5.0, y + 0.2));
        g.segments.push(Segment {
            a: i,
            b: i + 1,
            marker: 0,
        });
    }
    for i in 0..4 {
        g.segments.push(Segment {
            a: i,
            b: (i + 1) % 4,
            marker: 1,
        });
    }
    let before = build_pslg(&g, PslgOptions::default()).unwrap().mesh;
    assert!(!conforming_delaunay(&before));
    let options = Options {
        encroachment: Encroachment::DiametralCircle,
        ..Options::default()
    };
    let (refiner, report) = refine(&g, options);
    assert!(conforming_delaunay(refiner.mesh()), "{report:?}");
    assert_eq!(report.circumcenter + report.off_center, 0);
    assert!(report.segment > 0);
}

/// The largest angle of a triangle, in degrees.
fn largest_angle(p: [DVec2; 3]) -> f64 {
    (0..3)
        .map(|k| {
            let (u, w) = (p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
            u.angle_to(w).abs().to_degrees()
        })
        .fold(0.0, f64::max)
}

#[test]
fn both_angle_bounds_at_once() {
    // The square with its hole and bar (input angles of 45 degrees and
    // more), and a polygon of 40 vertices with gentle corners.
    let mut round = Vec::new();
    for i in 0..40 {
        let t = std::f64::consts::TAU * i as f64 / 40.0;
        let r = 1.0 + 0.15 * (3.0 * t).sin();
        round.push((r * t.cos(), r * t.sin()));
    }
    let round = polygon(&round);
    for g in [square_with_hole_and_bar(), round] {
        for (q, wide) in [(30.0, 100.0), (25.0, 95.0), (33.0, 100.0)] {
            let options = Options {
                min_angle: Some(q),
                max_angle: Some(wide),
                placement: petal_refine::Placement::LocallyOptimal,
                ..Options::default()
            };
            let (refiner, report) = refine(&g, options);
            let mesh = refiner.mesh();
            assert_eq!(report.still_bad, 0, "[{q}, {wide}]: {report:?}");
            for t in mesh.domain_triangles() {
                let p = mesh.triangle_points(t).unwrap();
                assert!(smallest_angle(p) >= q - 1e-9, "[{q}, {wide}]: {p:?}");
                assert!(largest_angle(p) <= wide + 1e-9, "[{q}, {wide}]: {p:?}");
            }
        }
    }
    // A largest angle of 60 degrees or less cannot be met, and is refused.
    let mesh = build_pslg(&square_with_hole_and_bar(), PslgOptions::default())
        .unwrap()
        .mesh;
    let options = Options {
        max_angle: Some(60.0),
        ..Options::default()
    };
    assert!(Refiner::new(mesh, options).is_err());
}

#[test]
fn free_vertices_in_a_diametral_circle_go_before_the_split() {
    // Two segments from one point at 0.1 degrees inside a square (the bench's
    // fan), under Chew's lens: Triangle's rule deletes free vertices inside
    // a subsegment's diametral circle before splitting it.
    let a = 0.1f64.to_radians();
    let tip = DVec2::new(1.5, 0.5);
    let mut g = Pslg {
        points: vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(2.0, 2.0),
            DVec2::new(0.0, 2.0),
            tip,
            tip - DVec2::new(a.cos(), a.sin()) * 0.4,
            DVec2::new(1.1, 0.5),
        ],
        ..Pslg::default()
    };
    for k in 0..4 {
        g.segments.push(Segment {
            a: k,
            b: (k + 1) % 4,
            marker: 1,
        });
    }
    for b in [5, 6] {
        g.segments.push(Segment { a: 4, b, marker: 0 });
    }
    let options = Options {
        min_angle: Some(33.0),
        encroachment: Encroachment::DiametralLens,
        ..Options::default()
    };
    let (refiner, report) = refine(&g, options);
    assert!(report.deleted > 0, "{report:?}");
    assert_eq!(
        report.steiner() + g.points.len(),
        refiner.mesh().vertex_count(),
        "the count is of the points in the mesh"
    );
    bad_ones_are_reported(&refiner, &report, 33.0);
}
