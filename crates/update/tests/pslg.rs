//! PSLG construction: segments, holes, the exterior, regions, duplicates,
//! overlaps and crossings.

use petal_mesh::{Mesh, VertexId};
use petal_predicates::DVec2;
use petal_update::pslg::{
    build_pslg, Crossings, Pslg, PslgError, PslgOptions, RegionSpec, Segment,
};
use proptest::prelude::*;

fn pslg(points: &[(f64, f64)], segments: &[(usize, usize)]) -> Pslg {
    Pslg {
        points: points.iter().map(|&(x, y)| DVec2::new(x, y)).collect(),
        segments: segments
            .iter()
            .map(|&(a, b)| Segment { a, b, marker: 5 })
            .collect(),
        ..Pslg::default()
    }
}

fn domain_area(m: &Mesh) -> f64 {
    m.domain_triangles()
        .map(|t| {
            let [a, b, c] = m.triangle_points(t).unwrap();
            (b - a).perp_dot(c - a) / 2.0
        })
        .sum()
}

fn checked(m: &Mesh) {
    assert!(m.check().is_ok(), "{}", m.check().unwrap_err());
    assert!(m.is_delaunay());
}

fn ring(start: usize, n: usize) -> Vec<(usize, usize)> {
    (0..n).map(|k| (start + k, start + (k + 1) % n)).collect()
}

#[test]
fn holes_and_the_exterior_are_eaten() {
    // An L-shaped outline with a square hole in its corner block.
    let pts = [
        (0., 0.),
        (6., 0.),
        (6., 2.),
        (2., 2.),
        (2., 6.),
        (0., 6.),
        (0.5, 0.5),
        (1.5, 0.5),
        (1.5, 1.5),
        (0.5, 1.5),
    ];
    let mut segs = ring(0, 6);
    segs.extend(ring(6, 4));
    let mut g = pslg(&pts, &segs);
    g.holes.push(DVec2::new(1.0, 1.0));
    let b = build_pslg(&g, PslgOptions::default()).unwrap();
    checked(&b.mesh);
    assert!((domain_area(&b.mesh) - (20.0 - 1.0)).abs() < 1e-12);
    // -O: the hole stays.
    let b = build_pslg(
        &g,
        PslgOptions {
            ignore_holes: true,
            ..PslgOptions::default()
        },
    )
    .unwrap();
    assert!((domain_area(&b.mesh) - 20.0).abs() < 1e-12);
    // -c: the convex hull stays, closed by segments with marker 1.
    let b = build_pslg(
        &g,
        PslgOptions {
            keep_convex_hull: true,
            ..PslgOptions::default()
        },
    )
    .unwrap();
    checked(&b.mesh);
    assert!((domain_area(&b.mesh) - (36.0 - 8.0 - 1.0)).abs() < 1e-12);
    assert!(b.segments.iter().any(|&(_, _, m)| m == 1));
    // Inserting a vertex outside the eaten exterior keeps the new triangles outside.
    let mut m = build_pslg(&g, PslgOptions::default()).unwrap().mesh;
    use petal_update::{Mode, Update};
    m.insert_vertex(DVec2::new(8.0, 8.0), Mode::Delaunay)
        .unwrap();
    checked(&m);
    assert!((domain_area(&m) - 19.0).abs() < 1e-12);
    m.insert_vertex(DVec2::new(1.0, 4.0), Mode::Delaunay)
        .unwrap();
    checked(&m);
    assert!((domain_area(&m) - 19.0).abs() < 1e-12);
}

#[test]
fn duplicates_overlaps_and_points_on_segments_merge() {
    let pts = [
        (0., 0.),
        (4., 0.),
        (4., 4.),
        (0., 4.),
        (2., 0.),
        (4., 0.),
        (1., 0.),
    ];
    // 0-1 overlaps 0-4 and 4-1; point 5 repeats point 1; point 6 is on 0-4;
    // 1-0 repeats 0-1; 2-2 is degenerate.
    let segs = [
        (0, 1),
        (0, 4),
        (4, 5),
        (1, 2),
        (2, 3),
        (3, 0),
        (1, 0),
        (2, 2),
    ];
    let b = build_pslg(&pslg(&pts, &segs), PslgOptions::default()).unwrap();
    checked(&b.mesh);
    assert_eq!(b.duplicates.len(), 1);
    assert_eq!(b.merged_segments, 2);
    assert!((domain_area(&b.mesh) - 16.0).abs() < 1e-12);
    // The bottom side is four constrained pieces 0-6-4-1.
    let v = |i: usize| b.input_vertex[i];
    for (x, y) in [(0, 6), (6, 4), (4, 1)] {
        let e = b.mesh.find_edge(v(x), v(y)).unwrap().expect("piece");
        assert!(b.mesh.is_constrained(e).unwrap());
        assert_eq!(b.mesh.edge_marker(v(x), v(y)), Ok(5));
    }
}

#[test]
fn crossing_segments_are_refused_or_split() {
    let pts = [(0., 0.), (4., 0.), (4., 4.), (0., 4.)];
    let segs = [(0, 2), (1, 3), (0, 1), (1, 2), (2, 3), (3, 0)];
    let err = build_pslg(&pslg(&pts, &segs), PslgOptions::default()).unwrap_err();
    assert_eq!(
        err,
        PslgError::SegmentsCross {
            segment: 0,
            other: 1
        }
    );
    let b = build_pslg(
        &pslg(&pts, &segs),
        PslgOptions {
            crossings: Crossings::Split,
            ..PslgOptions::default()
        },
    )
    .unwrap();
    checked(&b.mesh);
    assert_eq!(b.steiner.len(), 1);
    assert_eq!(b.mesh.position(b.steiner[0]).unwrap(), DVec2::new(2.0, 2.0));
    assert_eq!(b.mesh.degree(b.steiner[0]).unwrap(), 4);
    assert!((domain_area(&b.mesh) - 16.0).abs() < 1e-12);
}

#[test]
fn regions_are_flooded_up_to_segments() {
    let pts = [(0., 0.), (4., 0.), (4., 4.), (0., 4.), (2., 0.), (2., 4.)];
    let segs = [(0, 4), (4, 1), (1, 2), (2, 5), (5, 3), (3, 0), (4, 5)];
    let mut g = pslg(&pts, &segs);
    g.regions.push(RegionSpec {
        point: DVec2::new(1.0, 1.0),
        attribute: 7.0,
        max_area: Some(0.5),
    });
    g.regions.push(RegionSpec {
        point: DVec2::new(3.0, 3.0),
        attribute: 9.0,
        max_area: None,
    });
    let b = build_pslg(&g, PslgOptions::default()).unwrap();
    checked(&b.mesh);
    for t in b.mesh.domain_triangles() {
        let [p, q, r] = b.mesh.triangle_points(t).unwrap();
        let cx = (p.x + q.x + r.x) / 3.0;
        let want = if cx < 2.0 { 1 } else { 2 };
        assert_eq!(b.mesh.triangle_region(t).unwrap(), want);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Segments taken from a triangulation of random points never cross;
    /// every one is in the result as constrained pieces.
    #[test]
    fn non_crossing_segments(points in proptest::collection::vec((0i32..12, 0i32..12), 4..40), pick in proptest::collection::vec(any::<bool>(), 100)) {
        let p: Vec<DVec2> = points.iter().map(|&(x, y)| DVec2::new(x.into(), y.into())).collect();
        let base = Mesh::delaunay(&p).unwrap();
        let index_of = |v: VertexId| base.input_vertex.iter().position(|&w| w == v).unwrap();
        let mut segments = Vec::new();
        for (k, e) in base.mesh.edges().enumerate() {
            if pick[k % pick.len()] {
                let [a, b] = base.mesh.edge_vertices(e).unwrap();
                segments.push(Segment { a: index_of(a), b: index_of(b), marker: 3 });
            }
        }
        let g = Pslg { points: p, segments: segments.clone(), ..Pslg::default() };
        let built = build_pslg(&g, PslgOptions { keep_convex_hull: true, ..PslgOptions::default() }).unwrap();
        prop_assert!(built.mesh.check().is_ok(), "{}", built.mesh.check().unwrap_err());
        for s in &segments {
            let (a, b) = (built.input_vertex[s.a], built.input_vertex[s.b]);
            let e = built.mesh.find_edge(a, b).unwrap();
            prop_assert!(e.is_some_and(|e| built.mesh.is_constrained(e).unwrap()));
        }
    }

    /// Random segments between grid points, crossing freely, split at their
    /// intersections: a valid constrained Delaunay mesh.
    #[test]
    fn crossing_segments_split(points in proptest::collection::vec((0i32..8, 0i32..8), 4..20), segs in proptest::collection::vec((0usize..20, 0usize..20), 0..12)) {
        let p: Vec<DVec2> = points.iter().map(|&(x, y)| DVec2::new(x.into(), y.into())).collect();
        let n = p.len();
        let g = Pslg {
            points: p,
            segments: segs.iter().map(|&(a, b)| Segment { a: a % n, b: b % n, marker: 0 }).collect(),
            ..Pslg::default()
        };
        match build_pslg(&g, PslgOptions { crossings: Crossings::Split, keep_convex_hull: true, ..PslgOptions::default() }) {
            Ok(built) => prop_assert!(built.mesh.check().is_ok(), "{}", built.mesh.check().unwrap_err()),
            // All points collinear: no triangles, so nothing for the
            // segments to bound.
            Err(PslgError::AllCollinear { .. }) => {}
            Err(e) => prop_assert!(false, "{e}"),
        }
    }
}
