//! Regression fixtures for the polygon layer's promises (issue 14, part 2),
//! each named after the defect it found, checked by an oracle written here
//! on `robust` directly (it shares no code with `check_triangulation` or
//! `check_external`).

use std::collections::HashMap;

use petal_polygon::{
    check_external, check_simple, kernel_point, three_coins, triangulate_simple,
    triangulate_star_shaped, trusted, DVec2, Defect, ExternalTriangulation, PolygonError,
};

fn pts(v: &[(f64, f64)]) -> Vec<DVec2> {
    v.iter().map(|&(x, y)| DVec2::new(x, y)).collect()
}

fn orient(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    let k = |p: DVec2| robust::Coord { x: p.x, y: p.y };
    robust::orient2d(k(a), k(b), k(c))
}

/// Counter-clockwise by the turn at the lexicographically smallest vertex.
fn is_ccw(p: &[DVec2]) -> bool {
    let n = p.len();
    let m = (0..n)
        .min_by(|&i, &j| {
            p[i].x
                .partial_cmp(&p[j].x)
                .unwrap()
                .then(p[i].y.partial_cmp(&p[j].y).unwrap())
        })
        .unwrap();
    orient(p[(m + n - 1) % n], p[m], p[(m + 1) % n]) > 0.0
}

/// `tris` triangulate the simple polygon `p`: n - 2 strictly
/// counter-clockwise triangles; every polygon edge (counter-clockwise) used
/// once by them and never backwards; every other directed edge matched by
/// its reverse exactly once.
fn assert_triangulates(p: &[DVec2], tris: &[[usize; 3]]) {
    let n = p.len();
    assert_eq!(tris.len() + 2, n, "triangle count");
    let mut used: HashMap<(usize, usize), i32> = HashMap::new();
    for t in tris {
        assert!(t.iter().all(|&v| v < n));
        assert!(orient(p[t[0]], p[t[1]], p[t[2]]) > 0.0, "{t:?} not ccw");
        for k in 0..3 {
            *used.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
        }
    }
    let ccw = is_ccw(p);
    for i in 0..n {
        let (a, b) = if ccw {
            (i, (i + 1) % n)
        } else {
            ((i + 1) % n, i)
        };
        assert_eq!(used.remove(&(a, b)), Some(1), "boundary edge {a} -> {b}");
        assert_eq!(
            used.get(&(b, a)),
            None,
            "boundary edge {b} -> {a} used inside"
        );
    }
    for (&(a, b), &c) in &used {
        assert_eq!(c, 1, "edge {a} -> {b} used {c} times");
        assert_eq!(used.get(&(b, a)), Some(&1), "edge {a} -> {b} unmatched");
    }
}

// ---- 2.1: three-coins on polygons that are not externally visible ------

/// The square spiral strip: the scan's stack makes only left turns but
/// winds twice.
const SPIRAL: [(f64, f64); 10] = [
    (0.0, -1.0),
    (5.0, -1.0),
    (5.0, 5.0),
    (-5.0, 5.0),
    (-5.0, -4.0),
    (-3.0, -4.0),
    (-3.0, 3.0),
    (3.0, 3.0),
    (3.0, 1.0),
    (0.0, 1.0),
];

#[test]
fn a_spiral_is_not_externally_visible_in_any_form() {
    let mut p = pts(&SPIRAL);
    for reversed in [false, true] {
        if reversed {
            p.reverse();
        }
        for r in 0..p.len() {
            let mut q = p.clone();
            q.rotate_left(r);
            assert!(check_simple(&q).is_ok());
            assert!(matches!(
                three_coins(&q),
                Err(PolygonError::NotExternallyVisible { .. })
            ));
            assert!(matches!(
                trusted::three_coins(&q),
                Err(PolygonError::NotExternallyVisible { .. })
            ));
            let mut out = ExternalTriangulation::default();
            assert!(trusted::three_coins_into(&q, &mut out).is_err());
            assert!(out.hull.is_empty() && out.triangles.is_empty() && out.pockets.is_empty());
        }
    }
}

#[test]
fn check_external_refuses_a_hull_that_winds_twice() {
    // The 8-vertex stack the old scan returned for the spiral: all left
    // turns, twice round.
    let p = pts(&SPIRAL);
    let twice = [0, 1, 2, 3, 4, 5, 6, 7];
    assert!(matches!(
        check_external(&p, &twice, &[]),
        Err(Defect::HullWinding { times: 2 }) | Err(Defect::HullNotConvex { .. })
    ));
    // A hull that turns right, and one that doubles back.
    let sq = pts(&[(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0), (1.0, 1.0)]);
    assert!(matches!(
        check_external(&sq, &[0, 1, 2, 4, 3], &[]),
        Err(Defect::HullNotConvex { .. })
    ));
    assert!(check_external(&sq, &[0, 1, 2, 0, 2], &[]).is_err());
}

#[test]
fn externally_visible_polygons_still_scan() {
    // Combs and notched squares in every rotation and both orientations.
    let comb: Vec<(f64, f64)> = {
        let mut v = vec![(0.0, 0.0), (10.0, 0.0), (10.0, 3.0)];
        for k in (0..5).rev() {
            let x = 2.0 * k as f64;
            v.extend([(x + 1.5, 3.0), (x + 1.0, 1.0), (x + 0.5, 3.0)]);
        }
        v.push((0.0, 3.0));
        v
    };
    for shape in [comb, vec![(0., 0.), (4., 0.), (4., 4.), (2., 2.), (0., 4.)]] {
        let mut p = pts(&shape);
        for reversed in [false, true] {
            if reversed {
                p.reverse();
            }
            for r in 0..p.len() {
                let mut q = p.clone();
                q.rotate_left(r);
                let ext = three_coins(&q).unwrap();
                assert!(check_external(&q, &ext.hull, &ext.triangles).is_ok());
            }
        }
    }
}

// ---- 2.2: star-shaped polygons with radial edges ------------------------

#[test]
fn a_star_with_a_radial_edge_is_triangulated_in_every_rotation() {
    let p = pts(&[
        (-1.0, 0.0),
        (1.0, 2.0),
        (2.0, 0.0),
        (-1.0, -1.0),
        (-2.0, 0.0),
    ]);
    for reversed in [false, true] {
        let mut p = p.clone();
        if reversed {
            p.reverse();
        }
        for r in 0..p.len() {
            let mut q = p.clone();
            q.rotate_left(r);
            let t = triangulate_star_shaped(&q, DVec2::ZERO)
                .unwrap_or_else(|e| panic!("rotation {r}: {e}"));
            assert_triangulates(&q, &t.triangles);
        }
    }
}

/// Random star polygons around the origin, some vertices doubled into
/// radial edges (the same direction, two radii), in every rotation.
#[test]
fn random_stars_with_radial_edges_are_triangulated() {
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = |m: u64| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state % m
    };
    for _ in 0..300 {
        let n = 4 + next(9) as usize;
        // Directions as integer vectors, so radial pairs are exactly
        // collinear with the origin.
        let mut dirs: Vec<(i64, i64)> = Vec::new();
        while dirs.len() < n {
            let d = (next(13) as i64 - 6, next(13) as i64 - 6);
            if d != (0, 0)
                && !dirs
                    .iter()
                    .any(|&e| e.0 * d.1 == e.1 * d.0 && e.0 * d.0 + e.1 * d.1 > 0)
            {
                dirs.push(d);
            }
        }
        dirs.sort_by(|a, b| {
            (a.1 as f64)
                .atan2(a.0 as f64)
                .partial_cmp(&(b.1 as f64).atan2(b.0 as f64))
                .unwrap()
        });
        // Consecutive directions must turn by less than 180 degrees for the
        // origin to be inside.
        let ok = (0..n).all(|i| {
            let (a, b) = (dirs[i], dirs[(i + 1) % n]);
            a.0 * b.1 - a.1 * b.0 > 0
        });
        if !ok {
            continue;
        }
        let mut poly = Vec::new();
        for &(x, y) in &dirs {
            let s = 1 + next(3) as i64;
            poly.push(((x * s) as f64, (y * s) as f64));
            if next(3) == 0 {
                let t = s + 1 + next(2) as i64;
                poly.push(((x * t) as f64, (y * t) as f64));
            }
        }
        let p = pts(&poly);
        if check_simple(&p).is_err() {
            continue;
        }
        for r in 0..p.len() {
            let mut q = p.clone();
            q.rotate_left(r);
            match triangulate_star_shaped(&q, DVec2::ZERO) {
                Ok(t) => assert_triangulates(&q, &t.triangles),
                // A radial edge can make the origin see an edge edge-on
                // only; anything else refused is a defect.
                Err(e) => panic!("{q:?}: {e}"),
            }
        }
    }
}

// ---- 2.3: -0.0 against +0.0 ---------------------------------------------

/// Each polygon with every pattern of signs on its zero coordinates: the
/// same answer as with +0.0 everywhere.
#[test]
fn negative_zeros_change_no_answer() {
    let rectangle = [
        (0.0, 0.0),
        (3.0, 0.0),
        (3.0, 3.0),
        (0.0, 3.0),
        (0.0, 2.0),
        (0.0, 1.0),
    ];
    let spike = [
        (0.0, 0.0),
        (4.0, 0.0),
        (4.0, 4.0),
        (0.0, 4.0),
        (0.0, 6.0),
        (0.0, 5.0),
    ];
    let pinched = [
        (-1.0, -1.0),
        (1.0, -1.0),
        (0.0, 0.0),
        (1.0, 1.0),
        (-1.0, 1.0),
        (0.0, 0.0),
    ];
    for shape in [&rectangle[..], &spike[..], &pinched[..]] {
        let base = pts(shape);
        let simple = check_simple(&base).is_ok();
        let zeros: Vec<(usize, bool)> = (0..base.len())
            .flat_map(|i| [(i, true), (i, false)])
            .filter(|&(i, x)| {
                if x {
                    base[i].x == 0.0
                } else {
                    base[i].y == 0.0
                }
            })
            .collect();
        for mask in 0u32..(1 << zeros.len()) {
            let mut q = base.clone();
            for (bit, &(i, x)) in zeros.iter().enumerate() {
                if mask & (1 << bit) != 0 {
                    if x {
                        q[i].x = -0.0;
                    } else {
                        q[i].y = -0.0;
                    }
                }
            }
            assert_eq!(check_simple(&q).is_ok(), simple, "{q:?}");
            if simple {
                let t = triangulate_simple(&q).unwrap();
                assert_triangulates(&q, &t.triangles);
            }
        }
    }
    assert!(check_simple(&pts(&rectangle)).is_ok());
    assert!(check_simple(&pts(&spike)).is_err());
    assert!(check_simple(&pts(&pinched)).is_err());
}

// ---- 2.4: kernels at small scales ---------------------------------------

#[test]
fn wide_kernels_are_found_at_every_scale() {
    let star: Vec<DVec2> = (0..1000)
        .map(|i| {
            let r = if i % 2 == 0 { 1.0 } else { 0.6 };
            let a = std::f64::consts::TAU * i as f64 / 1000.0;
            // cos(pi / 2) is 6e-17, not 0: flushed, so that scaling by
            // 2^-120 stays within the accepted range.
            let flush = |v: f64| if v.abs() < 1e-9 { 0.0 } else { v };
            DVec2::new(flush(r * a.cos()), flush(r * a.sin()))
        })
        .collect();
    // 2^-160 itself is below the range the exact predicates accept
    // (2^-142), so the smallest scale tried is 2^-120.
    for scale in [1.0, 1e-15, 2f64.powi(-120), 1e-30, 1e15, 2f64.powi(180)] {
        let p: Vec<DVec2> = star.iter().map(|&q| q * scale).collect();
        let k = kernel_point(&p).unwrap_or_else(|e| panic!("scale {scale:e}: {e}"));
        let t = triangulate_star_shaped(&p, k).unwrap();
        assert_triangulates(&p, &t.triangles);
    }
}

// ---- 2.5: `_into` after an early error ----------------------------------

#[test]
fn three_coins_into_is_empty_after_an_early_error() {
    let square = pts(&[(0., 0.), (1., 0.), (1., 1.), (0., 1.)]);
    let mut out = ExternalTriangulation::default();
    trusted::three_coins_into(&square, &mut out).unwrap();
    assert_eq!(out.hull.len(), 4);
    for bad in [
        pts(&[(0., 0.), (1., 0.)]),
        pts(&[(0., 0.), (f64::NAN, 0.), (1., 1.)]),
        pts(&[(0., 0.), (1., 1.), (2., 2.)]),
    ] {
        assert!(trusted::three_coins_into(&bad, &mut out).is_err());
        assert!(out.hull.is_empty() && out.triangles.is_empty() && out.pockets.is_empty());
        trusted::three_coins_into(&square, &mut out).unwrap();
    }
}
