//! Delaunay construction on random and degenerate inputs; every mesh ends in
//! its full check.

use petal_mesh::{DVec2, Location, Mesh, MeshError};
use proptest::prelude::*;

fn build(points: &[DVec2]) -> petal_mesh::Built {
    let built = Mesh::delaunay(points).expect("valid points");
    if let Err(report) = built.mesh.check() {
        panic!("{report}\npoints: {points:?}");
    }
    built
}

/// The triangles spade finds, as sorted index triples (spade is a test peer,
/// never the engine).
fn spade_triangles(points: &[DVec2]) -> Vec<[usize; 3]> {
    use spade::{DelaunayTriangulation, Point2, Triangulation};
    let pts: Vec<Point2<f64>> = points.iter().map(|p| Point2::new(p.x, p.y)).collect();
    let t = DelaunayTriangulation::<Point2<f64>>::bulk_load_stable(pts).unwrap();
    let mut tris: Vec<[usize; 3]> = t
        .inner_faces()
        .map(|f| {
            let v = f.vertices().map(|v| v.index());
            let m = (0..3).min_by_key(|&i| v[i]).unwrap();
            [v[m], v[(m + 1) % 3], v[(m + 2) % 3]]
        })
        .collect();
    tris.sort_unstable();
    tris
}

fn lcg_points(n: usize, seed: u64) -> Vec<DVec2> {
    let mut s = seed;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n).map(|_| DVec2::new(next(), next())).collect()
}

#[test]
fn random_points_match_spade() {
    for (n, seed) in [(10, 1), (100, 2), (1000, 3), (20000, 4)] {
        let pts = lcg_points(n, seed);
        let built = build(&pts);
        assert_eq!(built.mesh.vertex_count(), n);
        assert_eq!(
            built.mesh.canonical_triangles(),
            spade_triangles(&pts),
            "n = {n}"
        );
    }
}

#[test]
fn grid_is_cocircular_everywhere() {
    let pts: Vec<DVec2> = (0..40 * 30)
        .map(|i| DVec2::new((i % 40) as f64, (i / 40) as f64))
        .collect();
    let built = build(&pts);
    assert_eq!(built.mesh.triangle_count(), 2 * 39 * 29);
    assert_eq!(built.mesh.hull_len(), 2 * (39 + 29));
}

#[test]
fn collinear_points_make_a_chain() {
    let pts: Vec<DVec2> = [5.0, 1.0, 3.0, 1.0, 2.0, 4.0]
        .iter()
        .map(|&t| DVec2::new(t, 2.0 * t))
        .collect();
    let built = build(&pts);
    let m = &built.mesh;
    assert_eq!(m.triangle_count(), 0);
    assert_eq!(m.vertex_count(), 5);
    assert_eq!(built.duplicates.len(), 1);
    let xs: Vec<f64> = m.hull().iter().map(|&v| m.position(v).unwrap().x).collect();
    assert!(
        xs == [1.0, 2.0, 3.0, 4.0, 5.0] || xs == [5.0, 4.0, 3.0, 2.0, 1.0],
        "{xs:?}"
    );
    assert_eq!(
        m.locate(DVec2::new(3.0, 6.0)),
        Location::OnVertex(built.input_vertex[2])
    );
    assert_eq!(m.locate(DVec2::new(3.5, 7.0)), Location::NoTriangles);
    assert_eq!(m.edge_count(), 4);
}

#[test]
fn tiny_inputs() {
    for pts in [
        vec![],
        vec![DVec2::ZERO],
        vec![DVec2::ZERO, DVec2::ZERO],
        vec![DVec2::ZERO, DVec2::X],
    ] {
        let built = build(&pts);
        assert_eq!(built.mesh.triangle_count(), 0);
        assert_eq!(built.input_vertex.len(), pts.len());
    }
}

#[test]
fn collinear_then_one_point_off_the_line() {
    let mut pts: Vec<DVec2> = (0..50).map(|i| DVec2::new(i as f64, 0.0)).collect();
    pts.push(DVec2::new(25.0, 1.0));
    let built = build(&pts);
    assert_eq!(built.mesh.triangle_count(), 49);
    assert_eq!(built.mesh.hull_len(), 51);
}

#[test]
fn bad_points_are_refused_with_their_index() {
    let pts = [DVec2::ZERO, DVec2::X, DVec2::new(f64::NAN, 1.0)];
    match Mesh::delaunay(&pts) {
        Err(MeshError::BadPoint(e)) => assert_eq!(e.index, 2),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        Mesh::delaunay(&[DVec2::new(1e-200, 0.0)]),
        Err(MeshError::BadPoint(_))
    ));
}

#[test]
fn insert_one_by_one_equals_bulk() {
    let pts = lcg_points(2000, 9);
    let mut m = Mesh::new();
    for (i, &p) in pts.iter().enumerate() {
        let v = m.insert_delaunay(p).unwrap();
        assert_eq!(v.index(), i);
    }
    m.check().unwrap();
    let bulk = build(&pts);
    assert_eq!(m.canonical_text(), bulk.mesh.canonical_text());
    let before = m.clone();
    assert!(matches!(
        m.insert_delaunay(pts[7]),
        Err(MeshError::DuplicateVertex { existing, .. }) if existing.index() == 7
    ));
    assert!(matches!(
        m.insert_delaunay(DVec2::new(f64::INFINITY, 0.0)),
        Err(MeshError::BadPoint(_))
    ));
    assert_eq!(m, before, "a failed insertion leaves the mesh as it was");
}

/// Points in convex position, inserted so that each lands 0 to 20 hull
/// edges from the last one: the walk from the hull finds the near ones
/// along the hull and walks inside for the far ones; every insertion is
/// outside the hull, and the result is the bulk build's.
#[test]
fn convex_position_insertions_at_every_hull_distance() {
    let n = 600;
    // Irregular angles on a tilted ellipse: no symmetric (hence
    // cocircular) quadruples, so the Delaunay triangulation is unique.
    let jitter = lcg_points(n, 4);
    let circle: Vec<DVec2> = (0..n)
        .map(|i| {
            let t = std::f64::consts::TAU * (i as f64 + 0.8 * jitter[i].x.fract()) / n as f64;
            let (x, y) = (3.0 * t.cos(), 2.0 * t.sin());
            DVec2::new(0.8 * x - 0.6 * y, 0.6 * x + 0.8 * y)
        })
        .collect();
    // Every 7th point first (a coarse hull), then the rest with strides
    // that grow, so consecutive points are near and far along the hull.
    let mut order: Vec<usize> = (0..n).step_by(7).collect();
    let mut rest: Vec<usize> = (0..n).filter(|i| i % 7 != 0).collect();
    let mut stride = 1;
    while !rest.is_empty() {
        let k = (stride % 21).min(rest.len() - 1);
        order.push(rest.remove(k));
        stride += 3;
    }
    let mut m = Mesh::new();
    let mut inserted = Vec::new();
    for &i in &order {
        m.insert_delaunay(circle[i]).unwrap();
        inserted.push(circle[i]);
        if inserted.len() % 50 == 0 {
            m.check().unwrap();
        }
    }
    m.check().unwrap();
    assert_eq!(m.hull_len(), n);
    let bulk = build(&inserted);
    assert_eq!(m.canonical_text(), bulk.mesh.canonical_text());
}

#[test]
fn insert_on_hull_edges_and_collinear_outside() {
    let mut m = Mesh::new();
    for p in [
        (0., 0.),
        (4., 0.),
        (2., 0.),
        (1., 0.),
        (2., 3.),
        (3., 0.),
        (6., 0.),
        (-2., 0.),
        (2., -3.),
        (2., 1.5),
    ] {
        m.insert_delaunay(DVec2::new(p.0, p.1)).unwrap();
        m.check().unwrap();
    }
    assert_eq!(m.vertex_count(), 10);
    assert_eq!(m.hull_len(), 4);
}

fn degenerate_sets() -> impl Strategy<Value = Vec<DVec2>> {
    let grid = (2usize..12, 2usize..12).prop_map(|(w, h)| {
        (0..w * h)
            .map(|i| DVec2::new((i % w) as f64, (i / w) as f64))
            .collect::<Vec<_>>()
    });
    let ring = (3usize..40, 1i32..5).prop_map(|(n, r)| {
        // Exactly cocircular integer points: the 12 lattice points of radius 5
        // (and their multiples), repeated.
        let base = [
            (5, 0),
            (4, 3),
            (3, 4),
            (0, 5),
            (-3, 4),
            (-4, 3),
            (-5, 0),
            (-4, -3),
            (-3, -4),
            (0, -5),
            (3, -4),
            (4, -3),
        ];
        (0..n)
            .map(|i| DVec2::new((base[i % 12].0 * r) as f64, (base[i % 12].1 * r) as f64))
            .collect::<Vec<_>>()
    });
    let collinear_runs = proptest::collection::vec((0i32..4, -20i32..20), 3..60).prop_map(|v| {
        v.into_iter()
            .map(|(line, t)| DVec2::new(t as f64, (line * t) as f64 * 0.5 + line as f64))
            .collect()
    });
    let small_ints = proptest::collection::vec((-4i32..4, -4i32..4), 0..80).prop_map(|v| {
        v.into_iter()
            .map(|(x, y)| DVec2::new(x as f64, y as f64))
            .collect()
    });
    let scaled = (
        proptest::collection::vec((-4i32..4, -4i32..4), 3..40),
        prop_oneof![
            Just(1e-40),
            Just(1e40),
            Just(2f64.powi(-130)),
            Just(2f64.powi(190))
        ],
    )
        .prop_map(|(v, s)| {
            v.into_iter()
                .map(|(x, y)| DVec2::new(x as f64 * s, y as f64 * s))
                .collect()
        });
    let random = proptest::collection::vec((-1.0f64..1.0, -1.0f64..1.0), 0..300)
        .prop_map(|v| v.into_iter().map(|(x, y)| DVec2::new(x, y)).collect());
    prop_oneof![grid, ring, collinear_runs, small_ints, scaled, random]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn degenerate_inputs_give_valid_delaunay_meshes(pts in degenerate_sets()) {
        let built = build(&pts);
        let m = &built.mesh;
        // Every input point is a vertex, or a reported duplicate of one at the same place.
        for (i, &v) in built.input_vertex.iter().enumerate() {
            prop_assert_eq!(m.position(v).unwrap(), pts[i]);
        }
        prop_assert_eq!(m.vertex_count() + built.duplicates.len(), pts.len());
        // Locating each input point finds its vertex.
        for (i, &p) in pts.iter().enumerate() {
            prop_assert!(matches!(m.locate(p), Location::OnVertex(v) if v == built.input_vertex[i]));
        }
    }

    #[test]
    fn random_inputs_match_spade(pts in proptest::collection::vec((-1e3f64..1e3, -1e3f64..1e3), 3..200)) {
        let pts: Vec<DVec2> = pts.into_iter().map(|(x, y)| DVec2::new(x, y)).collect();
        let built = build(&pts);
        prop_assume!(built.duplicates.is_empty());
        prop_assert_eq!(built.mesh.canonical_triangles(), spade_triangles(&pts));
    }
}

/// The answer a brute-force scan gives: which closed triangle holds `p`.
fn brute_location(m: &Mesh, p: DVec2) -> &'static str {
    use petal_predicates::{point_in_triangle, TrianglePosition};
    let mut best = "outside";
    for t in m.triangles() {
        let [a, b, c] = m.triangle_points(t).unwrap();
        match point_in_triangle(p, a, b, c) {
            TrianglePosition::OnVertex(_) => return "vertex",
            TrianglePosition::Inside => return "inside",
            TrianglePosition::OnEdge(_) => best = "edge",
            TrianglePosition::Outside => {}
        }
    }
    best
}

fn kind(l: Location) -> &'static str {
    match l {
        Location::InTriangle(_) => "inside",
        Location::OnEdge(_) => "edge",
        Location::OnVertex(_) => "vertex",
        Location::OutsideHull(_) | Location::NoTriangles => "outside",
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    /// Insertion one point at a time, on a small integer grid (duplicates,
    /// collinear runs, points on edges and on the hull line are common), with
    /// the full check after every insertion.
    #[test]
    fn step_by_step_insertion_stays_valid(pts in proptest::collection::vec((-5i32..5, -5i32..5), 1..60)) {
        let mut m = Mesh::new();
        let mut seen = std::collections::HashSet::new();
        for (x, y) in pts {
            let p = DVec2::new(x as f64, y as f64);
            let before = m.clone();
            match m.insert_delaunay(p) {
                Ok(_) => prop_assert!(seen.insert((x, y))),
                Err(MeshError::DuplicateVertex { .. }) => {
                    prop_assert!(!seen.insert((x, y)));
                    prop_assert_eq!(&m, &before);
                }
                Err(e) => prop_assert!(false, "{e}"),
            }
            if let Err(r) = m.check() { prop_assert!(false, "{r}") }
        }
        prop_assert_eq!(m.vertex_count(), seen.len());
    }

    /// The walk and the grid locator agree with a brute-force scan, for
    /// vertices, edge midpoints, random points and points outside the hull.
    #[test]
    fn locate_matches_brute_force(
        pts in proptest::collection::vec((-6i32..6, -6i32..6), 3..50),
        queries in proptest::collection::vec((-16i32..16, -16i32..16), 1..40),
    ) {
        let pts: Vec<DVec2> = pts.into_iter().map(|(x, y)| DVec2::new(x as f64, y as f64)).collect();
        let m = Mesh::delaunay(&pts).unwrap().mesh;
        let locator = petal_mesh::PointLocator::new(&m);
        for (x, y) in queries {
            // Half-integers hit edge midpoints of the integer grid exactly.
            let q = DVec2::new(x as f64 * 0.5, y as f64 * 0.5);
            let want = if m.triangle_count() == 0 {
                if pts.contains(&q) { "vertex" } else { "outside" }
            } else {
                brute_location(&m, q)
            };
            prop_assert_eq!(kind(m.locate(q)), want, "walk at {:?}", q);
            prop_assert_eq!(kind(locator.locate(&m, q)), want, "locator at {:?}", q);
        }
    }
}

/// Inputs of 2^16 points and more are built in strips and zipped together;
/// these check that path on the shapes that stress a merge.
mod strips {
    use super::*;
    use std::collections::HashMap;

    #[test]
    fn random_points_match_spade() {
        let pts = lcg_points(100_000, 7);
        let built = build(&pts);
        assert_eq!(built.mesh.canonical_triangles(), spade_triangles(&pts));
    }

    #[test]
    fn grid_with_collinear_seams() {
        let side = 320;
        let pts: Vec<DVec2> = (0..side * side)
            .map(|i| DVec2::new((i % side) as f64, (i / side) as f64))
            .collect();
        let built = build(&pts);
        assert_eq!(built.mesh.triangle_count(), 2 * (side - 1) * (side - 1));
        assert_eq!(built.mesh.hull_len(), 4 * (side - 1));
    }

    #[test]
    fn points_near_a_circle() {
        let n = 70_000;
        let pts: Vec<DVec2> = (0..n)
            .map(|i| {
                let a = i as f64 * std::f64::consts::TAU / n as f64;
                DVec2::new(a.cos(), a.sin())
            })
            .collect();
        let built = build(&pts);
        let m = &built.mesh;
        // Every triangulation of these points has the same size.
        assert_eq!(m.triangle_count(), 2 * n - m.hull_len() - 2);
    }

    #[test]
    fn repeats_keep_their_first_occurrence() {
        let mut s = 3u64;
        let pts: Vec<DVec2> = (0..90_000)
            .map(|_| {
                s = s.wrapping_mul(6364136223846793005).wrapping_add(1);
                let c = (s >> 33) % 40_000;
                DVec2::new((c % 200) as f64, (c / 200) as f64 * 0.5)
            })
            .collect();
        let built = build(&pts);
        let mut first: HashMap<(u64, u64), usize> = HashMap::new();
        for (i, p) in pts.iter().enumerate() {
            first.entry((p.x.to_bits(), p.y.to_bits())).or_insert(i);
        }
        assert_eq!(built.mesh.vertex_count(), first.len());
        let mut reported = built.duplicates.iter().map(|d| d.input).peekable();
        let mut last_kept = None;
        for (i, p) in pts.iter().enumerate() {
            let f = first[&(p.x.to_bits(), p.y.to_bits())];
            assert_eq!(built.input_vertex[i], built.input_vertex[f]);
            assert_eq!(built.mesh.position(built.input_vertex[i]).unwrap(), *p);
            if f == i {
                // Kept points are numbered in input order.
                let v = built.input_vertex[i];
                assert!(last_kept < Some(v));
                last_kept = Some(v);
            } else {
                assert_eq!(reported.next(), Some(i));
            }
        }
        assert_eq!(reported.next(), None);
    }

    #[test]
    fn a_strip_on_one_line_falls_back() {
        let mut pts: Vec<DVec2> = (0..40_000).map(|i| DVec2::new(0.0, i as f64)).collect();
        pts.extend(lcg_points(40_000, 5).iter().map(|p| *p * 1000.0 + DVec2::X));
        let built = build(&pts);
        assert_eq!(built.mesh.vertex_count(), pts.len());
    }
}
