//! The simplicity sweep (`check_simple`) against a brute-force oracle: small
//! integer polygons, where crossings, touchings, collinear overlaps and
//! vertices on edges are common, and larger spiky ones.

use petal_polygon::{DVec2, PolygonError};
use proptest::prelude::*;

mod common;
use common::star_polygon;

// --- the simplicity sweep against a brute-force oracle ---------------------

/// Simple exactly when no two vertices coincide and every pair of edges is
/// disjoint, or consecutive and touching only at their shared vertex.
fn simple_oracle(p: &[DVec2]) -> bool {
    use petal_predicates::{segment_relation, SegmentRelation};
    let n = p.len();
    for i in 0..n {
        for j in i + 1..n {
            if p[i] == p[j] {
                return false;
            }
            let consecutive = (i + 1) % n == j || (j + 1) % n == i;
            match segment_relation(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]) {
                SegmentRelation::Disjoint => {}
                SegmentRelation::TouchAtEndpoints if consecutive => {}
                _ => return false,
            }
        }
    }
    true
}

/// A refusal names what is really wrong: the two edges it names meet other
/// than at a shared vertex of consecutive edges, the two vertices coincide.
fn refusal_is_true(p: &[DVec2], got: &Result<(), PolygonError>) -> bool {
    use petal_predicates::{segment_relation, SegmentRelation};
    let n = p.len();
    match *got {
        Ok(()) => true,
        Err(PolygonError::SelfIntersecting { edge, other }) => {
            let consecutive = (edge + 1) % n == other || (other + 1) % n == edge;
            match segment_relation(p[edge], p[(edge + 1) % n], p[other], p[(other + 1) % n]) {
                SegmentRelation::Disjoint => false,
                SegmentRelation::TouchAtEndpoints => !consecutive,
                _ => true,
            }
        }
        Err(PolygonError::RepeatedVertex { index, previous }) => {
            index != previous && p[index] == p[previous]
        }
        Err(_) => false,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    /// Small integer polygons: crossings, touchings, collinear overlaps,
    /// vertices on edges and vertical edges are all common.
    #[test]
    fn check_simple_matches_brute_force(
        v in proptest::collection::vec((0i32..5, 0i32..5), 3..9)
    ) {
        let p: Vec<DVec2> = v.iter().map(|&(x, y)| DVec2::new(x.into(), y.into())).collect();
        let got = petal_polygon::check_simple(&p);
        let consecutive_repeat = (0..p.len()).any(|i| p[i] == p[(i + 1) % p.len()]);
        prop_assume!(!consecutive_repeat);
        prop_assert_eq!(got.is_ok(), simple_oracle(&p), "{:?} -> {:?}", p, got);
        prop_assert!(refusal_is_true(&p, &got), "{:?} -> {:?}", p, got);
    }

    /// Simple polygons with one vertex moved to a random grid point: near
    /// misses, touchings and crossings with collinear runs around.
    #[test]
    fn check_simple_on_moved_vertices(
        v in proptest::collection::vec((-6i64..6, -6i64..6), 3..40),
        k in any::<proptest::sample::Index>(), x in -6i64..6, y in -6i64..6
    ) {
        if let Some(mut p) = star_polygon(v) {
            let i = k.index(p.len());
            p[i] = DVec2::new(x as f64, y as f64);
            let n = p.len();
            prop_assume!((0..n).all(|j| p[j] != p[(j + 1) % n]));
            let got = petal_polygon::check_simple(&p);
            prop_assert_eq!(got.is_ok(), simple_oracle(&p), "{:?} -> {:?}", p, got);
            prop_assert!(refusal_is_true(&p, &got), "{:?} -> {:?}", p, got);
        }
    }

    /// Larger spiky polygons (random radii, as the benches' stars) with a
    /// few vertices moved: long runs of regular vertices, vertices where
    /// two edges begin far from any edge the sweep line cuts, and fingers
    /// that walk past their limit; the sweep's shortcuts against brute
    /// force, and `triangulate_simple` checked on every simple one (about
    /// a third of the cases are simple).
    #[test]
    fn spiky_polygons_with_moved_vertices(
        radii in proptest::collection::vec(200i64..1000, 40..300),
        moves in proptest::collection::vec((any::<proptest::sample::Index>(), -1000i64..1000, -1000i64..1000), 0..3)
    ) {
        let n = radii.len();
        let mut p: Vec<DVec2> = radii
            .iter()
            .enumerate()
            .map(|(i, &r)| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                // Integer coordinates: exact ties and collinear runs happen.
                DVec2::new((r as f64 * a.cos()).round(), (r as f64 * a.sin()).round())
            })
            .collect();
        for (k, x, y) in moves {
            let i = k.index(n);
            p[i] = DVec2::new(x as f64, y as f64);
        }
        // Rounding repeats neighbours; the polygon keeps one of each run.
        p.dedup();
        while p.len() > 1 && p.first() == p.last() {
            p.pop();
        }
        prop_assume!(p.len() >= 3);
        let got = petal_polygon::check_simple(&p);
        prop_assert_eq!(got.is_ok(), simple_oracle(&p), "{:?} -> {:?}", p, got);
        prop_assert!(refusal_is_true(&p, &got), "{:?} -> {:?}", p, got);
        if got.is_ok() {
            let t = petal_polygon::triangulate_simple(&p);
            prop_assert!(t.is_ok(), "{:?} -> {:?}", p, t);
        }
    }

    /// Star-shaped polygons with collinear runs are simple; the sweep must
    /// say so.
    #[test]
    fn star_polygons_are_simple(v in proptest::collection::vec((-12i64..12, -12i64..12), 3..80)) {
        if let Some(p) = star_polygon(v) {
            prop_assert_eq!(petal_polygon::check_simple(&p), Ok(()));
        }
    }
}
