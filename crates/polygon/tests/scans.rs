//! Every output goes through the one shared checker; inputs are random and
//! degenerate polygons on integer coordinates, where collinearity is exact.

use std::cmp::Ordering;

use petal_polygon::{
    check_external, check_triangulation, three_coins, triangulate_edge_visible,
    triangulate_star_shaped, DVec2, Defect, PolygonError,
};
use petal_predicates::orient2d;
use proptest::prelude::*;

mod common;
use common::{pts, star_polygon};

/// Every check an output of a scan must pass, in both input orientations.
fn star_ok(points: &[DVec2], k: DVec2) {
    let t = triangulate_star_shaped(points, k).unwrap_or_else(|e| panic!("{e}: {points:?}"));
    assert_eq!(
        check_triangulation(points, &t.triangles),
        Ok(()),
        "{points:?}"
    );
    let rev: Vec<DVec2> = points.iter().rev().copied().collect();
    let r = triangulate_star_shaped(&rev, k).unwrap_or_else(|e| panic!("reversed: {e}: {rev:?}"));
    assert_eq!(check_triangulation(&rev, &r.triangles), Ok(()));
    assert_ne!(t.orientation, r.orientation);
}

fn edge_ok(points: &[DVec2], edge: usize) {
    let t = triangulate_edge_visible(points, edge).unwrap_or_else(|e| panic!("{e}: {points:?}"));
    assert_eq!(
        check_triangulation(points, &t.triangles),
        Ok(()),
        "{points:?}"
    );
    let n = points.len();
    let rev: Vec<DVec2> = points.iter().rev().copied().collect();
    // Edge (edge, edge + 1) of the input is edge (n - 2 - edge) of the reversal.
    let r = triangulate_edge_visible(&rev, (2 * n - 2 - edge) % n)
        .unwrap_or_else(|e| panic!("reversed: {e}"));
    assert_eq!(check_triangulation(&rev, &r.triangles), Ok(()));
}

/// A chain below the lid from (w, 0) back to (0, 0), monotone in x, at depths
/// from a small set so that collinear runs are common.
fn pocket(depths: &[i64]) -> Vec<DVec2> {
    let mut v = vec![(0, 0)];
    for (i, &d) in depths.iter().enumerate() {
        v.push((i as i64 + 1, -d));
    }
    v.push((depths.len() as i64 + 1, 0));
    pts(&v)
}

fn square_split(k: i64) -> Vec<DVec2> {
    let mut v = Vec::new();
    for i in 0..k {
        v.push((i, 0));
    }
    for i in 0..k {
        v.push((k, i));
    }
    for i in 0..k {
        v.push((k - i, k));
    }
    for i in 0..k {
        v.push((0, k - i));
    }
    pts(&v)
}

fn comb(teeth: usize) -> Vec<DVec2> {
    let mut v = vec![(0, 0), (2 * teeth as i64 - 1, 0)];
    for t in (0..teeth as i64).rev() {
        v.push((2 * t + 1, 5 + t % 3));
        v.push((2 * t, 5 + t % 3));
        if t > 0 {
            v.push((2 * t, 1));
            v.push((2 * t - 1, 1));
        }
    }
    pts(&v)
}

#[test]
fn squares_split_at_every_integer() {
    for k in 1..12 {
        let sq = square_split(k);
        star_ok(&sq, DVec2::new(k as f64 / 2.0, k as f64 / 2.0));
        for edge in [0, sq.len() - 1, sq.len() / 2] {
            edge_ok(&sq, edge);
        }
        let ext = three_coins(&sq).unwrap();
        assert_eq!(
            ext.hull.len(),
            sq.len(),
            "collinear points stay on the hull"
        );
        assert!(ext.triangles.is_empty() && ext.pockets.is_empty());
    }
}

#[test]
fn combs_from_the_base_and_from_outside() {
    for teeth in 1..40 {
        let c = comb(teeth);
        edge_ok(&c, 0);
        let ext = three_coins(&c).unwrap();
        assert_eq!(check_external(&c, &ext.hull, &ext.triangles), Ok(()));
        // The gaps between teeth are pockets; teeth of unequal height put
        // several gaps under one lid, so there are between 1 and teeth - 1.
        if teeth > 1 {
            assert!(
                (1..teeth).contains(&ext.pockets.len()),
                "{teeth}: {:?}",
                ext.pockets
            );
        }
        let covered: usize = ext.pockets.iter().map(|p| p.triangles.len()).sum();
        assert_eq!(covered, ext.triangles.len());
    }
}

#[test]
fn refused_inputs_say_why() {
    let bowtie = pts(&[(0, 0), (2, 2), (2, 0), (0, 2)]);
    assert!(triangulate_edge_visible(&bowtie, 0).is_err());
    assert!(matches!(
        triangulate_star_shaped(&bowtie, DVec2::new(1.0, 1.0)),
        Err(PolygonError::PointOnBoundary { .. } | PolygonError::NotInKernel { .. })
    ));
    assert_eq!(
        three_coins(&bowtie).map(|e| e.hull),
        Err(PolygonError::SelfIntersecting { edge: 0, other: 2 })
    );
    assert_eq!(
        triangulate_edge_visible(&bowtie, 1).map(|t| t.triangles),
        Err(PolygonError::SelfIntersecting { edge: 0, other: 2 })
    );
    // The trusted scan skips the sweep: it answers with the hull of the lobe
    // it scanned first, which is why it is only for polygons known simple.
    assert_eq!(
        petal_polygon::trusted::three_coins(&bowtie).map(|e| e.hull),
        Ok(vec![0, 2, 3])
    );
    // Pinched: two squares touching at a vertex, traversed as one polygon.
    let pinched = pts(&[
        (0, 0),
        (2, 0),
        (2, 2),
        (4, 2),
        (4, 4),
        (2, 4),
        (2, 2),
        (0, 2),
    ]);
    assert!(triangulate_star_shaped(&pinched, DVec2::new(1.0, 1.0)).is_err());
    assert!(triangulate_star_shaped(&pinched, DVec2::new(2.0, 2.0)).is_err());
    assert_eq!(
        three_coins(&pinched).map(|e| e.hull),
        Err(PolygonError::RepeatedVertex {
            index: 6,
            previous: 2
        })
    );
    // An L is star-shaped from its corner square, not from the far end of an arm.
    let l = pts(&[(0, 0), (4, 0), (4, 1), (1, 1), (1, 4), (0, 4)]);
    star_ok(&l, DVec2::new(0.5, 0.5));
    assert!(matches!(
        triangulate_star_shaped(&l, DVec2::new(3.5, 0.5)),
        Err(PolygonError::NotInKernel { edge: 3 })
    ));
    assert!(matches!(
        triangulate_star_shaped(&l, DVec2::new(2.0, 0.0)),
        Err(PolygonError::PointOnBoundary { edge: 0 })
    ));
    edge_ok(&l, 0);
    // From an edge that does not see the whole polygon the scan either still
    // finds triangles (verified exactly, so they are right) or refuses with
    // NotEdgeVisible; on this U, seen from the inner walls, it refuses.
    let u = pts(&[
        (0, 0),
        (3, 0),
        (3, 3),
        (2, 3),
        (2, 1),
        (1, 1),
        (1, 3),
        (0, 3),
    ]);
    let mut refused = 0;
    for shape in [&l, &u] {
        for edge in 0..shape.len() {
            match triangulate_edge_visible(shape, edge) {
                Ok(t) => assert_eq!(check_triangulation(shape, &t.triangles), Ok(())),
                Err(PolygonError::NotEdgeVisible { edge: e, .. }) => {
                    assert_eq!(e, edge);
                    refused += 1;
                }
                Err(other) => panic!("{other}"),
            }
        }
    }
    assert!(refused > 0);
    // Out along a ray from the kernel point and back: a zero-width spike.
    let spike = pts(&[(2, 0), (4, 0), (3, 0), (0, 2), (-2, 0), (0, -2)]);
    assert!(matches!(
        triangulate_star_shaped(&spike, DVec2::ZERO),
        Err(PolygonError::SpikeAtVertex { index: 1 })
    ));
    // Two vertices on one ray, outward: fine.
    star_ok(
        &pts(&[(2, 0), (4, 0), (0, 2), (-2, 0), (0, -2)]),
        DVec2::ZERO,
    );
    // A polygon winding twice around the point.
    let twice: Vec<DVec2> = (0..10)
        .map(|i| {
            let a = std::f64::consts::TAU * 2.0 * i as f64 / 10.0 + 0.1;
            DVec2::new(a.cos(), a.sin())
        })
        .collect();
    assert!(matches!(
        triangulate_star_shaped(&twice, DVec2::ZERO),
        Err(PolygonError::NotSimpleAroundKernel { winding: 2 })
    ));
    assert!(matches!(
        triangulate_star_shaped(&pts(&[(0, 0), (1, 0)]), DVec2::ZERO),
        Err(PolygonError::TooFewVertices { count: 2 })
    ));
    assert!(matches!(
        three_coins(&pts(&[(0, 0), (1, 0), (2, 0)])),
        Err(PolygonError::NoOrientation { .. })
    ));
    let nan = [DVec2::ZERO, DVec2::X, DVec2::new(f64::NAN, 1.0)];
    assert!(matches!(
        three_coins(&nan),
        Err(PolygonError::BadPoint { index: 2, .. })
    ));
    assert!(matches!(
        triangulate_edge_visible(&square_split(2), 8),
        Err(PolygonError::NoSuchEdge { edge: 8, .. })
    ));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(600))]

    #[test]
    fn random_star_shaped_polygons(v in proptest::collection::vec((-12i64..12, -12i64..12), 3..80), dx in -50i64..50) {
        if let Some(p) = star_polygon(v) {
            // Translated, so the kernel point is not the origin.
            let shifted: Vec<DVec2> = p.iter().map(|q| *q + DVec2::new(dx as f64, 0.0)).collect();
            star_ok(&shifted, DVec2::new(dx as f64, 0.0));
        }
    }

    #[test]
    fn random_pockets_are_edge_visible(depths in proptest::collection::vec(1i64..4, 1..120)) {
        let p = pocket(&depths);
        let n = p.len();
        edge_ok(&p, n - 1);
    }

    /// A rectangle whose top and bottom sides are replaced by pockets (depth 0
    /// puts a vertex on the lid, splitting it): weakly externally visible.
    #[test]
    fn rectangles_with_pockets(bottom in proptest::collection::vec(0i64..5, 0..60), top in proptest::collection::vec(0i64..5, 0..60), side in 1i64..4) {
        let w = bottom.len().max(top.len()) as i64 + 1;
        let h = 12;
        let mut v = vec![(0, 0)];
        for (i, &d) in bottom.iter().enumerate() {
            v.push(((i as i64 + 1) * w / (bottom.len() as i64 + 1), d).max((1, d)));
        }
        v.push((w, 0));
        for s in 1..side { v.push((w, s * h / side)); }
        v.push((w, h));
        for (i, &d) in top.iter().enumerate() {
            v.push((w - (i as i64 + 1) * w / (top.len() as i64 + 1), h - d));
        }
        v.push((0, h));
        v.dedup();
        let p = pts(&v);
        let ext = three_coins(&p).unwrap_or_else(|e| panic!("{e}: {v:?}"));
        prop_assert_eq!(check_external(&p, &ext.hull, &ext.triangles), Ok(()));
        // The hull is exactly the vertices on the rectangle's boundary, in order.
        let on_box = |q: (i64, i64)| q.0 == 0 || q.0 == w || q.1 == 0 || q.1 == h;
        let mut want: Vec<usize> = (0..v.len()).filter(|&i| on_box(v[i])).collect();
        let mut got = ext.hull.clone();
        want.sort_unstable();
        got.sort_unstable();
        prop_assert_eq!(got, want);
        // Pockets partition the triangles.
        let covered: usize = ext.pockets.iter().map(|p| p.triangles.len()).sum();
        prop_assert_eq!(covered, ext.triangles.len());
        let rev: Vec<DVec2> = p.iter().rev().copied().collect();
        let r = three_coins(&rev).unwrap();
        prop_assert_eq!(check_external(&rev, &r.hull, &r.triangles), Ok(()));
        prop_assert_eq!(r.triangles.len(), ext.triangles.len());
        // Into a buffer that holds the reversed polygon's result: the same
        // answer as a fresh one.
        let mut reused = r;
        petal_polygon::trusted::three_coins_into(&p, &mut reused).unwrap();
        prop_assert_eq!(reused, ext);
    }
}

#[test]
fn star_ear_order_does_not_matter_for_the_count() {
    // Regular polygons with a vertex on every ray, and the kernel at the centre.
    for n in 3..60 {
        let p: Vec<DVec2> = (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                DVec2::new(a.cos() * 1e6, a.sin() * 1e6)
            })
            .collect();
        star_ok(&p, DVec2::ZERO);
        let _ = Ordering::Equal;
    }
}

// --- kernel points ---------------------------------------------------------

/// The kernel clipped from the bounding box edge by edge (quadratic, float),
/// and its vertex mean: an independent candidate.
fn clipped_kernel_mean(p: &[DVec2]) -> Option<DVec2> {
    let ccw = (0..p.len())
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % p.len()]);
            a.x * b.y - a.y * b.x
        })
        .sum::<f64>()
        > 0.0;
    let (lo, hi) = p
        .iter()
        .fold((p[0], p[0]), |(l, h), &q| (l.min(q), h.max(q)));
    let mut poly = vec![lo, DVec2::new(hi.x, lo.y), hi, DVec2::new(lo.x, hi.y)];
    let n = p.len();
    for i in 0..n {
        let (a, b) = if ccw {
            (p[i], p[(i + 1) % n])
        } else {
            (p[(i + 1) % n], p[i])
        };
        let side = |q: DVec2| (b - a).perp_dot(q - a);
        let mut out = Vec::new();
        for j in 0..poly.len() {
            let (c, d) = (poly[j], poly[(j + 1) % poly.len()]);
            let (sc, sd) = (side(c), side(d));
            if sc >= 0.0 {
                out.push(c);
            }
            if (sc >= 0.0) != (sd >= 0.0) {
                out.push(c + (d - c) * (sc / (sc - sd)));
            }
        }
        poly = out;
        if poly.is_empty() {
            return None;
        }
    }
    Some(poly.iter().copied().sum::<DVec2>() / poly.len() as f64)
}

fn strictly_inside_kernel(p: &[DVec2], k: DVec2) -> bool {
    let n = p.len();
    let want = petal_polygon::triangulate_star_shaped(p, k).map(|t| t.orientation);
    want.is_ok_and(|o| {
        (0..n).all(|i| {
            let t = orient2d(p[i], p[(i + 1) % n], k);
            t == o
        })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1500))]

    /// Star-shaped and moved-vertex polygons: a returned point is strictly
    /// inside the kernel and the star scan accepts it; a refusal happens only
    /// when the independent clipped-kernel candidate fails too.
    #[test]
    fn kernel_point_is_in_the_kernel(
        v in proptest::collection::vec((-9i64..9, -9i64..9), 3..50),
        k in any::<proptest::sample::Index>(), x in -9i64..9, y in -9i64..9, moved in any::<bool>(),
        reverse in any::<bool>()
    ) {
        if let Some(mut p) = star_polygon(v) {
            if moved {
                let i = k.index(p.len());
                p[i] = DVec2::new(x as f64, y as f64);
            }
            if reverse {
                p.reverse();
            }
            let n = p.len();
            prop_assume!((0..n).all(|j| p[j] != p[(j + 1) % n]));
            prop_assume!(petal_polygon::check_simple(&p).is_ok());
            match petal_polygon::kernel_point(&p) {
                Ok(q) => {
                    prop_assert!(strictly_inside_kernel(&p, q), "{:?} {:?}", p, q);
                    star_ok(&p, q);
                }
                Err(e) => {
                    let other = clipped_kernel_mean(&p);
                    prop_assert!(
                        !other.is_some_and(|q| strictly_inside_kernel(&p, q)),
                        "{:?}: {} but {:?} is inside", p, e, other
                    );
                }
            }
        }
    }
}

#[test]
fn kernel_point_refuses_what_is_not_star_shaped() {
    let comb = comb(4);
    assert!(matches!(
        petal_polygon::kernel_point(&comb),
        Err(PolygonError::NoKernel { .. })
    ));
    // A square with a slot down to y = 1: only a sliver under the slot's tip
    // sees everything.
    let slotted = pts(&[(0, 0), (10, 0), (10, 10), (6, 10), (5, 1), (4, 10), (0, 10)]);
    let k = petal_polygon::kernel_point(&slotted).unwrap();
    assert!(k.y < 1.0 && (k.x - 5.0).abs() < 0.12, "{k}");
    star_ok(&slotted, k);
    // Convex: the kernel is the whole polygon.
    let square = square_split(5);
    let k = petal_polygon::kernel_point(&square).unwrap();
    star_ok(&square, k);
}

// --- any simple polygon ----------------------------------------------------

fn simple_ok(p: &[DVec2]) {
    let t = petal_polygon::triangulate_simple(p).unwrap_or_else(|e| panic!("{p:?}: {e}"));
    assert_eq!(check_triangulation(p, &t.triangles), Ok(()), "{p:?}");
    let rev: Vec<DVec2> = p.iter().rev().copied().collect();
    let r = petal_polygon::triangulate_simple(&rev).unwrap_or_else(|e| panic!("{rev:?}: {e}"));
    assert_eq!(check_triangulation(&rev, &r.triangles), Ok(()));
}

/// A star polygon on the integer grid, then random vertex moves that keep it
/// simple: general simple polygons with collinear runs, vertical edges and
/// reflex chains, mostly not star-shaped.
fn wander(v: Vec<(i64, i64)>, moves: &[(usize, i64, i64)]) -> Option<Vec<DVec2>> {
    let mut p = star_polygon(v)?;
    for &(k, x, y) in moves {
        let i = k % p.len();
        let old = p[i];
        p[i] = DVec2::new(x as f64, y as f64);
        let n = p.len();
        let repeats = (0..n).any(|j| p[j] == p[(j + 1) % n]);
        if repeats || petal_polygon::check_simple(&p).is_err() {
            p[i] = old;
        }
    }
    Some(p)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1500))]

    #[test]
    fn any_simple_polygon_is_triangulated(
        v in proptest::collection::vec((-8i64..8, -8i64..8), 3..60),
        moves in proptest::collection::vec((0usize..1000, -8i64..8, -8i64..8), 0..80)
    ) {
        if let Some(p) = wander(v, &moves) {
            simple_ok(&p);
        }
    }
}

#[test]
fn simple_polygons_of_every_shape() {
    for teeth in 1..8 {
        simple_ok(&comb(teeth));
    }
    for k in 1..10 {
        simple_ok(&square_split(k));
    }
    let u = pts(&[
        (0, 0),
        (3, 0),
        (3, 3),
        (2, 3),
        (2, 1),
        (1, 1),
        (1, 3),
        (0, 3),
    ]);
    simple_ok(&u);
    // A square spiral: every piece of the monotone decomposition is thin.
    let mut spiral = vec![(0i64, 0i64)];
    let (mut x, mut y, mut len) = (0i64, 0i64, 1i64);
    let dirs = [(1, 0), (0, 1), (-1, 0), (0, -1)];
    for k in 0..14 {
        let (dx, dy) = dirs[k % 4];
        x += dx * len * 2;
        y += dy * len * 2;
        spiral.push((x, y));
        if k % 2 == 1 {
            len += 1;
        }
    }
    // Back along the inside of the arm: offset the spiral by one unit.
    let inner: Vec<(i64, i64)> = spiral.iter().rev().map(|&(x, y)| (x + 1, y + 1)).collect();
    let mut both = spiral.clone();
    both.extend(inner);
    let p = pts(&both);
    if petal_polygon::check_simple(&p).is_ok() {
        simple_ok(&p);
    }
    // Vertical edges and equal x everywhere: a staircase.
    let mut stairs = vec![(0, 0)];
    for i in 0..6 {
        stairs.push((i + 1, i));
        stairs.push((i + 1, i + 1));
    }
    stairs.push((0, 6));
    simple_ok(&pts(&stairs));
    assert!(matches!(
        petal_polygon::triangulate_simple(&pts(&[(0, 0), (2, 2), (2, 0), (0, 2)])),
        Err(PolygonError::SelfIntersecting { .. })
    ));
}

// --- the Delaunay post-pass ------------------------------------------------

/// Every edge shared by two triangles is locally Delaunay: the far vertex of
/// each is not strictly inside the other's circumcircle.
fn locally_delaunay(p: &[DVec2], t: &[[usize; 3]]) -> bool {
    use petal_predicates::{incircle, CircleSide};
    let mut by_edge = std::collections::HashMap::new();
    for (i, tri) in t.iter().enumerate() {
        for k in 0..3 {
            by_edge.insert((tri[(k + 1) % 3], tri[(k + 2) % 3]), (i, tri[k]));
        }
    }
    by_edge
        .iter()
        .all(|(&(a, b), &(i, _))| match by_edge.get(&(b, a)) {
            None => true,
            Some(&(_, d)) => {
                let [x, y, z] = t[i];
                incircle(p[x], p[y], p[z], p[d]) != CircleSide::Inside
            }
        })
}

fn delaunay_ok(p: &[DVec2], mut t: Vec<[usize; 3]>) {
    petal_polygon::make_delaunay(p, &mut t).unwrap();
    assert_eq!(check_triangulation(p, &t), Ok(()), "{p:?}");
    assert!(locally_delaunay(p, &t), "{p:?}");
    assert_eq!(petal_polygon::make_delaunay(p, &mut t), Ok(0));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(800))]

    #[test]
    fn post_pass_gives_constrained_delaunay(
        v in proptest::collection::vec((-8i64..8, -8i64..8), 3..60),
        moves in proptest::collection::vec((0usize..1000, -8i64..8, -8i64..8), 0..60)
    ) {
        if let Some(p) = wander(v, &moves) {
            delaunay_ok(&p, petal_polygon::triangulate_simple(&p).unwrap().triangles);
        }
    }

    #[test]
    fn post_pass_on_star_fans(v in proptest::collection::vec((-12i64..12, -12i64..12), 3..80)) {
        if let Some(p) = star_polygon(v) {
            delaunay_ok(&p, triangulate_star_shaped(&p, DVec2::ZERO).unwrap().triangles);
        }
    }
}

#[test]
fn post_pass_on_cocircular_and_pockets() {
    // All vertices on one circle (integer points of radius 5): every
    // triangulation is Delaunay, so nothing flips.
    let ring = pts(&[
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
    ]);
    let mut t = triangulate_star_shaped(&ring, DVec2::ZERO)
        .unwrap()
        .triangles;
    assert_eq!(petal_polygon::make_delaunay(&ring, &mut t), Ok(0));
    // Pockets of three_coins: the lids stay.
    let q = pts(&[
        (0, 0),
        (10, 0),
        (10, 10),
        (8, 2),
        (6, 9),
        (4, 1),
        (2, 8),
        (0, 10),
    ]);
    let ext = three_coins(&q).unwrap();
    let mut tri = ext.triangles.clone();
    petal_polygon::make_delaunay(&q, &mut tri).unwrap();
    assert!(locally_delaunay(&q, &tri));
    assert_eq!(check_external(&q, &ext.hull, &tri), Ok(()));
    // Refused: overlapping and clockwise triangles.
    let sq = square_split(1);
    assert!(matches!(
        petal_polygon::make_delaunay(&sq, &mut [[0, 1, 2], [0, 1, 2]]),
        Err(Defect::OverlappingEdge { .. })
    ));
    assert!(matches!(
        petal_polygon::make_delaunay(&sq, &mut [[0, 2, 1]]),
        Err(Defect::NotCounterClockwise { triangle: 0 })
    ));
}

/// Tens of thousands of edges: the LP's candidate still lands strictly inside
/// the kernel, in both orientations, and a comb is still refused.
#[test]
fn kernel_point_on_large_polygons() {
    let n = 40_000;
    let star: Vec<DVec2> = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            let r = 1.0 + 0.5 * ((i * 7919) % 13) as f64 / 13.0;
            DVec2::new(r * a.cos() + 3.0, r * a.sin() - 2.0)
        })
        .collect();
    let k = petal_polygon::kernel_point(&star).unwrap();
    assert!(strictly_inside_kernel(&star, k));
    let reversed: Vec<DVec2> = star.iter().rev().copied().collect();
    let k = petal_polygon::kernel_point(&reversed).unwrap();
    assert!(strictly_inside_kernel(&reversed, k));
    // A comb with thousands of teeth has no kernel.
    assert!(matches!(
        petal_polygon::kernel_point(&comb(5000)),
        Err(PolygonError::NoKernel { .. })
    ));
}
