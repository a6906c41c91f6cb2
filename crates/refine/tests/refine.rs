//! Refinement checked by an oracle that shares no code with the engine:
//! constrained Delaunay by `robust`'s incircle on every unconstrained edge,
//! segments covered by constrained edges, and the angle and area bounds
//! compared exactly in big integers.

use num_bigint::BigInt;
use num_traits::{Signed, Zero};
use petal_mesh::{DVec2, Mesh};
use petal_refine::{
    Cause, Encroachment, Options, Placement, Refiner, Report, SteinerKind, Unfixable,
};
use petal_update::pslg::{build_pslg, Pslg, PslgOptions, Segment};
use proptest::prelude::*;

mod common;
use common::{assert_constrained_delaunay, polygon};

/// `v * 2^1074` as an integer: every double's exact value on one grid.
fn exact(v: f64) -> BigInt {
    if v == 0.0 {
        return BigInt::zero();
    }
    let bits = v.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i64;
    let frac = bits & ((1u64 << 52) - 1);
    let (mant, e) = if exp == 0 {
        (frac, -1074)
    } else {
        (frac | (1u64 << 52), exp - 1075)
    };
    let m = BigInt::from(mant) << ((e + 1074) as usize);
    if v < 0.0 {
        -m
    } else {
        m
    }
}

/// Whether the angle at `v` of triangle `u v w` is at least the angle
/// whose cosine is `cos` (in `(0, 1)`), exactly: cos(angle) <= cos, i.e.
/// dot <= 0 or dot^2 <= cos^2 |u|^2 |w|^2.
fn angle_at_least(u: DVec2, v: DVec2, w: DVec2, cos: f64) -> bool {
    let (ux, uy) = (exact(u.x) - exact(v.x), exact(u.y) - exact(v.y));
    let (wx, wy) = (exact(w.x) - exact(v.x), exact(w.y) - exact(v.y));
    let dot = &ux * &wx + &uy * &wy;
    if !dot.is_positive() {
        return true;
    }
    // cos = c / 2^1074 exactly.
    let c = exact(cos);
    let lhs = (&dot * &dot) << 2148usize;
    let rhs = &c * &c * (&ux * &ux + &uy * &uy) * (&wx * &wx + &wy * &wy);
    lhs <= rhs
}

/// Twice the area, exactly, against twice a bound.
fn area_at_most(p: [DVec2; 3], bound: f64) -> bool {
    let e = |q: DVec2| (exact(q.x), exact(q.y));
    let ([ax, ay], [bx, by], [cx, cy]) = (
        <[BigInt; 2]>::from(e(p[0])),
        <[BigInt; 2]>::from(e(p[1])),
        <[BigInt; 2]>::from(e(p[2])),
    );
    let cross = (&bx - &ax) * (&cy - &ay) - (&by - &ay) * (&cx - &ax);
    // cross is scaled by 2^2148, the bound by 2^1074.
    cross.abs() <= (exact(bound) << 1075usize)
}

/// The oracle: valid, constrained Delaunay, segments kept, bounds met by
/// every domain triangle the report does not name as standing on a small
/// input angle. Returns how many triangles break the angle bound.
fn check(refiner: &Refiner, pslg: &Pslg, options: &Options, report: &Report) -> usize {
    let mesh = refiner.mesh();
    assert_constrained_delaunay(mesh, "refined");
    // Every input segment is still covered: its constrained pieces add up
    // to its length and lie along it.
    for s in &pslg.segments {
        let (a, b) = (pslg.points[s.a], pslg.points[s.b]);
        let length = (b - a).length();
        let along = mesh
            .edges()
            .filter(|&e| mesh.is_constrained(e).unwrap())
            .map(|e| {
                mesh.edge_vertices(e)
                    .unwrap()
                    .map(|v| mesh.position(v).unwrap())
            })
            .filter(|[p, q]| {
                [p, q].iter().all(|x| {
                    let t = (**x - a).dot(b - a) / (length * length);
                    let off = (**x - a).perp_dot(b - a).abs() / length;
                    (-1e-12..=1.0 + 1e-12).contains(&t) && off <= 1e-9 * length
                })
            })
            .map(|[p, q]| (q - p).length())
            .sum::<f64>();
        assert!(
            (along - length).abs() <= 1e-9 * length,
            "segment {s:?}: {along} of {length}"
        );
    }
    let unfixable: Vec<[petal_mesh::VertexId; 3]> = report
        .unfixable
        .iter()
        .filter_map(|u| match u {
            Unfixable::SmallInputAngle(c) => Some(*c),
            _ => None,
        })
        .collect();
    let mut thin = 0;
    for t in mesh.domain_triangles() {
        let p = mesh.triangle_points(t).unwrap();
        if let Some(area) = options.max_area {
            assert!(
                area_at_most(p, area),
                "triangle {p:?} is larger than {area}"
            );
        }
        if let Some(q) = options.min_angle {
            let cos = q.to_radians().cos();
            let good = (0..3).all(|k| angle_at_least(p[(k + 1) % 3], p[k], p[(k + 2) % 3], cos));
            if !good {
                thin += 1;
                let corners = mesh.triangle_vertices(t).unwrap();
                let mut sorted = corners;
                sorted.sort();
                let named = unfixable.iter().any(|c| {
                    let mut c = *c;
                    c.sort();
                    c == sorted
                });
                assert!(
                    named,
                    "triangle {p:?} breaks {q} degrees and is not reported"
                );
                assert!(
                    on_small_input_angle(pslg, p),
                    "triangle {p:?} is reported but stands on no small input angle"
                );
            }
        }
    }
    assert!(report.still_bad >= thin, "{report:?}");
    thin
}

/// Whether two corners of the triangle lie on two input segments that
/// meet at an input vertex at an angle below 60 degrees (the oracle's own
/// reading of the input).
fn on_small_input_angle(pslg: &Pslg, p: [DVec2; 3]) -> bool {
    let on = |x: DVec2, s: &Segment| {
        let (a, b) = (pslg.points[s.a], pslg.points[s.b]);
        let l = (b - a).length();
        (x - a).perp_dot(b - a).abs() <= 1e-9 * l * l && (x - a).dot(x - b) <= 0.0
    };
    for s in &pslg.segments {
        for t in &pslg.segments {
            let shared = [s.a, s.b]
                .into_iter()
                .find(|&z| (z == t.a || z == t.b) && s != t);
            let Some(z) = shared else { continue };
            let z_pos = pslg.points[z];
            let far = |seg: &Segment| pslg.points[if seg.a == z { seg.b } else { seg.a }] - z_pos;
            let angle = far(s).angle_to(far(t)).abs().to_degrees();
            if angle >= 60.0 {
                continue;
            }
            let hits = (0..3).any(|i| (0..3).any(|j| i != j && on(p[i], s) && on(p[j], t)));
            if hits {
                return true;
            }
        }
    }
    false
}

fn refine(pslg: &Pslg, options: Options) -> (Refiner, Report) {
    let built = build_pslg(pslg, PslgOptions::default()).unwrap();
    let mut refiner = Refiner::new(built.mesh, options).unwrap();
    let report = refiner.run().unwrap();
    (refiner, report)
}

#[test]
fn square_to_thirty_three_degrees() {
    let g = polygon(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]);
    let options = Options {
        min_angle: Some(33.0),
        max_area: Some(0.005),
        ..Options::default()
    };
    let (refiner, report) = refine(&g, options);
    assert_eq!(check(&refiner, &g, &options, &report), 0);
    assert!(
        report.min_angle >= 33.0 && report.max_area <= 0.005,
        "{report:?}"
    );
    assert!(report.triangles >= 200, "{report:?}");
    assert_eq!(report.still_bad, 0);
}

/// Size splits go level by level (too large triangles first, largest
/// first): the square's right isosceles halves are halved again and again,
/// so every angle stays 45 or 90 degrees and the mesh ends at the first
/// level below the bound, 1,024 triangles of area 1/1,024 for a bound of
/// 1e-3, whatever the angle bound and the placement. Shortest first (one
/// corner down to the bound before the rest) grades the mesh and makes
/// thin triangles that then need points of their own.
#[test]
fn a_square_split_by_size_alone_stays_right_isosceles() {
    let g = polygon(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]);
    for placement in [
        Placement::Circumcenter,
        Placement::OffCenter,
        Placement::LocallyOptimal,
    ] {
        for min_angle in [None, Some(30.0), Some(42.0)] {
            let options = Options {
                min_angle,
                max_area: Some(1e-3),
                placement,
                ..Options::default()
            };
            let (refiner, report) = refine(&g, options);
            assert_eq!(check(&refiner, &g, &options, &report), 0);
            let mesh = refiner.mesh();
            let cos = 44.999f64.to_radians().cos();
            for t in mesh.domain_triangles() {
                let p = mesh.triangle_points(t).unwrap();
                assert!(
                    (0..3).all(|k| angle_at_least(p[(k + 1) % 3], p[k], p[(k + 2) % 3], cos)),
                    "{placement:?}, {min_angle:?}: triangle {p:?} has an angle below 45 degrees"
                );
            }
            assert_eq!(report.triangles, 1024, "{placement:?}, {min_angle:?}");
            assert_eq!(report.still_bad, 0);
        }
    }
}

/// A 4 x 4 square with a quadrilateral hole (marker 2 on the hole's
/// segments); every angle of the domain is 90 degrees or more.
fn square_with_a_hole() -> Pslg {
    let mut g = polygon(&[(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0)]);
    g.points
        .extend([(1.0, 1.0), (3.0, 1.0), (2.5, 3.0), (1.0, 2.0)].map(|(x, y)| DVec2::new(x, y)));
    g.segments.extend((0..4).map(|k| Segment {
        a: 4 + k,
        b: 4 + (k + 1) % 4,
        marker: 2,
    }));
    g.holes.push(DVec2::new(2.0, 2.0));
    g
}

#[test]
fn square_with_a_hole_keeps_the_hole_and_its_markers() {
    let g = square_with_a_hole();
    let options = Options {
        min_angle: Some(30.0),
        ..Options::default()
    };
    let (refiner, report) = refine(&g, options);
    assert_eq!(check(&refiner, &g, &options, &report), 0);
    let mesh = refiner.mesh();
    // Nothing was put in the hole.
    for v in mesh.vertices() {
        let p = mesh.position(v).unwrap();
        let inside_hole =
            p.x > 1.0 + 1e-9 && p.x < 2.5 - 1e-9 && p.y > 1.0 + 1e-9 && p.y < 2.0 - 1e-9;
        assert!(!inside_hole, "{p:?}");
    }
    // Segment Steiner points carry their segment's marker, and those of
    // the hole lie on its boundary.
    let on_hole: Vec<DVec2> = mesh
        .vertices()
        .filter(|&v| mesh.vertex_marker(v).unwrap() == 2)
        .map(|v| mesh.position(v).unwrap())
        .collect();
    assert!(!on_hole.is_empty());
    let hole = [(1.0, 1.0), (3.0, 1.0), (2.5, 3.0), (1.0, 2.0)].map(|(x, y)| DVec2::new(x, y));
    for p in on_hole {
        let near = (0..4).any(|k| {
            let (a, b) = (hole[k], hole[(k + 1) % 4]);
            (p - a).perp_dot(b - a).abs() <= 1e-12 && (p - a).dot(p - b) < 0.0
        });
        assert!(near, "{p:?}");
    }
}

#[test]
fn a_small_input_angle_is_reported_and_the_rest_is_good() {
    // A wedge of 5 degrees at the origin.
    let g = polygon(&[
        (0.0, 0.0),
        (10.0, 0.0),
        (10.0, 0.875),
        (5.0, 0.875 / 2.0 + 0.1),
    ]);
    let options = Options {
        min_angle: Some(30.0),
        ..Options::default()
    };
    let (refiner, report) = refine(&g, options);
    let thin = check(&refiner, &g, &options, &report);
    assert!(report.steiner() > 0 && !report.capped, "{report:?}");
    // Some triangles stay thin at the 5-degree apex, and are all reported.
    assert!(thin > 0 && report.still_bad >= thin, "{report:?}");
}

fn scattered(n: usize, seed: u64) -> Vec<DVec2> {
    let mut r = seed;
    let mut next = move || {
        r = r
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (r >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n).map(|_| DVec2::new(next(), next())).collect()
}

#[test]
fn circumcenters_and_off_centers_both_meet_the_bound() {
    let points = scattered(200, 7);
    let g = Pslg {
        points: points.clone(),
        ..Pslg::default()
    };
    let mut counts = Vec::new();
    for placement in [Placement::Circumcenter, Placement::OffCenter] {
        let mesh = Mesh::delaunay(&points).unwrap().mesh;
        let options = Options {
            min_angle: Some(30.0),
            placement,
            ..Options::default()
        };
        let mut refiner = Refiner::new(mesh, options).unwrap();
        let report = refiner.run().unwrap();
        assert_eq!(check(&refiner, &g, &options, &report), 0, "{placement:?}");
        counts.push((report.steiner(), report.off_center));
    }
    assert_eq!(counts[0].1, 0);
    // Off-centres are used, and save Steiner points.
    assert!(counts[1].1 > 0 && counts[1].0 < counts[0].0, "{counts:?}");
}

#[test]
fn locally_optimal_points_meet_the_bound_with_their_types_reported() {
    let points = scattered(400, 99);
    let g = Pslg {
        points: points.clone(),
        ..Pslg::default()
    };
    let refine = |options: Options| {
        let mesh = Mesh::delaunay(&points).unwrap().mesh;
        let mut refiner = Refiner::new(mesh, options).unwrap();
        let report = refiner.run().unwrap();
        (refiner, report)
    };
    for q in [20.0, 30.0, 34.0] {
        let options = Options {
            min_angle: Some(q),
            placement: Placement::LocallyOptimal,
            relocate: false,
            ..Options::default()
        };
        let (refiner, report) = refine(options);
        assert_eq!(check(&refiner, &g, &options, &report), 0, "{report:?}");
        assert_eq!(report.still_bad, 0);
        // Off-centres and circumcentres, and some of the other types.
        assert!(
            report.off_center > 0 && report.circumcenter > 0,
            "{report:?}"
        );
        assert!(report.voronoi_edge + report.sink > 0, "{report:?}");
        let off = Options {
            placement: Placement::OffCenter,
            ..options
        };
        let (_, by_off_centres) = refine(off);
        // aCute's relocation too: vertices move, and the oracle still holds.
        let moving = Options {
            relocate: true,
            ..options
        };
        let (moved, with_moves) = refine(moving);
        assert_eq!(check(&moved, &g, &moving, &with_moves), 0, "{with_moves:?}");
        assert!(with_moves.relocated > 0, "{with_moves:?}");
        eprintln!(
            "q{q}: locally optimal {} Steiner points, off-centres {}",
            report.steiner(),
            by_off_centres.steiner()
        );
    }
}

/// A nearly cocircular closed curve of 300 vertices (a circle with three
/// gentle waves): every input angle near 180 degrees.
fn wavy_circle() -> Vec<(f64, f64)> {
    (0..300)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / 300.0;
            let r = 1.0 + 0.05 * (3.0 * t).sin();
            (r * t.cos(), r * t.sin())
        })
        .collect()
}

/// Above Ruppert's range, where off-centres and Triangle run to the cap:
/// the locally optimal points with aCute's relocation end at 40 and 42
/// degrees on inputs whose angles allow it (a nearly cocircular curve, an
/// L with a size bound, a square with a hole), every bound checked by the
/// oracle.
#[test]
fn locally_optimal_points_with_relocation_reach_forty_two_degrees() {
    let l_shape = polygon(&[
        (0.0, 0.0),
        (2.3, 0.0),
        (2.3, 0.9),
        (0.8, 0.9),
        (0.8, 1.7),
        (0.0, 1.7),
    ]);
    let holed = square_with_a_hole();
    let inputs = [
        ("curve", polygon(&wavy_circle()), None),
        ("L", l_shape, Some(2e-3)),
        ("holed square", holed, Some(5e-3)),
    ];
    for (name, g, max_area) in &inputs {
        for q in [40.0, 42.0] {
            let options = Options {
                min_angle: Some(q),
                max_area: *max_area,
                placement: Placement::LocallyOptimal,
                max_steiner: Some(40 * g.points.len() + 20_000),
                ..Options::default()
            };
            let (refiner, report) = refine(g, options);
            assert_eq!(check(&refiner, g, &options, &report), 0, "{name} q{q}");
            assert!(
                !report.capped && report.still_bad == 0 && report.min_angle >= q,
                "{name} q{q}: {report:?}"
            );
            assert!(report.relocated > 0, "{name} q{q}: {report:?}");
        }
    }
}

/// aCute's relocation with Üngör's off-centres (the default rules): at 40
/// degrees, where the off-centres alone run to the cap (they end at 34),
/// they end on the same inputs, every bound checked by the oracle.
#[test]
fn off_centres_with_relocation_reach_forty_degrees() {
    let inputs = [
        ("curve", polygon(&wavy_circle()), None),
        ("holed square", square_with_a_hole(), Some(5e-3)),
    ];
    for (name, g, max_area) in &inputs {
        let options = Options {
            min_angle: Some(40.0),
            max_area: *max_area,
            placement: Placement::OffCenter,
            max_steiner: Some(40 * g.points.len() + 20_000),
            ..Options::default()
        };
        let (refiner, report) = refine(g, options);
        assert_eq!(check(&refiner, g, &options, &report), 0, "{name}");
        assert!(
            !report.capped && report.still_bad == 0 && report.min_angle >= 40.0,
            "{name}: {report:?}"
        );
        assert!(report.relocated > 0, "{name}: {report:?}");
        // Without the moves the same bound is out of reach.
        let unmoved = Options {
            relocate: false,
            ..options
        };
        let (refiner, report) = refine(g, unmoved);
        // (Capped, so the oracle's accounting of what stays bad does not
        // apply: the mesh is checked alone.)
        assert!(refiner.mesh().check().is_ok() && refiner.mesh().is_delaunay());
        assert!(
            report.capped && report.min_angle < 40.0,
            "{name}: {report:?}"
        );
    }
}

#[test]
fn points_alone_conform_to_their_hull() {
    let points = scattered(300, 12345);
    let mesh = Mesh::delaunay(&points).unwrap().mesh;
    let options = Options {
        min_angle: Some(28.0),
        ..Options::default()
    };
    let mut refiner = Refiner::new(mesh, options).unwrap();
    let report = refiner.run().unwrap();
    let g = Pslg {
        points,
        ..Pslg::default()
    };
    assert_eq!(check(&refiner, &g, &options, &report), 0);
    assert_eq!(report.still_bad, 0, "{report:?}");
}

#[test]
fn steps_report_every_point() {
    let g = polygon(&[(0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (0.0, 1.0)]);
    let built = build_pslg(&g, PslgOptions::default()).unwrap();
    let options = Options {
        min_angle: Some(25.0),
        max_area: Some(0.05),
        ..Options::default()
    };
    let mut refiner = Refiner::new(built.mesh, options).unwrap();
    let (mut inserted, mut removed) = (0, 0);
    while let Some(step) = refiner.step().unwrap() {
        match step.kind {
            SteinerKind::Removed => {
                removed += 1;
                assert!(refiner.mesh().position(step.vertex).is_err());
            }
            kind => {
                if kind != SteinerKind::Relocated {
                    inserted += 1;
                }
                assert_eq!(refiner.mesh().position(step.vertex).unwrap(), step.point);
            }
        }
        assert!(refiner.mesh().check().is_ok());
    }
    let report = refiner.report();
    assert_eq!(removed, report.removed);
    assert_eq!(inserted - removed - report.deleted, report.steiner());
    assert_eq!(check(&refiner, &g, &options, &report), 0);
}

/// The closing sweep deletes free Steiner points that the bounds no longer
/// need: every such step comes after the last insertion, leaves the bounds
/// met (the oracle), and takes the count below the same run without it
/// (relocation and sweep off: Triangle's algorithm). From 30 degrees up it
/// does not run.
#[test]
fn the_closing_sweep_removes_only_unneeded_points() {
    let inputs = [
        ("curve", polygon(&wavy_circle()), None, 20.0),
        ("curve", polygon(&wavy_circle()), None, 30.0),
        ("holed square", square_with_a_hole(), Some(5e-3), 25.0),
    ];
    let mut removed_somewhere = false;
    for (name, g, max_area, q) in &inputs {
        let options = Options {
            min_angle: Some(*q),
            max_area: *max_area,
            ..Options::default()
        };
        let built = build_pslg(g, PslgOptions::default()).unwrap();
        let mut refiner = Refiner::new(built.mesh, options).unwrap();
        let mut sweeping = false;
        let mut removals = 0;
        while let Some(step) = refiner.step().unwrap() {
            if step.kind == SteinerKind::Removed {
                sweeping = true;
                removals += 1;
                assert_eq!(step.cause, Cause::Unneeded);
                assert!(refiner.mesh().position(step.vertex).is_err());
            } else {
                assert!(!sweeping, "{name} q{q}: {step:?} after the sweep began");
            }
        }
        let report = refiner.report();
        assert_eq!(removals, report.removed, "{name} q{q}");
        assert_eq!(check(&refiner, g, &options, &report), 0, "{name} q{q}");
        assert_eq!(report.still_bad, 0, "{name} q{q}: {report:?}");
        assert_eq!(
            refiner.mesh().vertex_count(),
            g.points.len() + report.steiner(),
            "{name} q{q}"
        );
        removed_somewhere |= removals > 0;
        if *q >= 30.0 {
            assert_eq!(removals, 0, "{name} q{q}");
        }
        if *name == "curve" && *q == 20.0 {
            let unmoved = Options {
                relocate: false,
                ..options
            };
            let (_, plain) = refine(g, unmoved);
            assert!(report.steiner() < plain.steiner(), "{report:?} {plain:?}");
        }
    }
    assert!(removed_somewhere);
}

/// A Steiner point on a segment inside the domain goes too when the two
/// subsegments at it can be one again: on a narrow fan (two segments from
/// one vertex at 0.1 degree, inside a square), some removed point lies on
/// a segment, and the segments are still covered by constrained pieces,
/// with the markers they had (the oracle).
#[test]
fn the_closing_sweep_joins_subsegments_inside_the_domain() {
    let mut g = polygon(&[(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0)]);
    let a = 0.1f64.to_radians();
    g.points.extend([
        DVec2::new(1.5, 0.5),
        DVec2::new(1.5, 0.5) - DVec2::new(a.cos(), a.sin()) * 0.4,
        DVec2::new(1.1, 0.5),
    ]);
    g.segments
        .extend([(4, 5), (4, 6)].map(|(a, b)| Segment { a, b, marker: 7 }));
    let options = Options {
        min_angle: Some(20.0),
        placement: Placement::LocallyOptimal,
        encroachment: Encroachment::DiametralLens,
        ..Options::default()
    };
    let built = build_pslg(&g, PslgOptions::default()).unwrap();
    let mut refiner = Refiner::new(built.mesh, options).unwrap();
    let on_interior_segment = |p: DVec2| {
        g.segments[4..].iter().any(|s| {
            let (a, b) = (g.points[s.a], g.points[s.b]);
            let l = (b - a).length();
            (p - a).perp_dot(b - a).abs() <= 1e-9 * l * l && (p - a).dot(p - b) < 0.0
        })
    };
    let mut joined = 0;
    while let Some(step) = refiner.step().unwrap() {
        if step.kind == SteinerKind::Removed && on_interior_segment(step.point) {
            joined += 1;
        }
    }
    assert!(joined > 0);
    let report = refiner.report();
    check(&refiner, &g, &options, &report);
    let mesh = refiner.mesh();
    for e in mesh.edges() {
        if mesh.is_constrained(e).unwrap() {
            let [p, q] = mesh.edge_vertices(e).unwrap();
            let mid = (mesh.position(p).unwrap() + mesh.position(q).unwrap()) * 0.5;
            if on_interior_segment(mid) {
                assert_eq!(mesh.edge_marker(p, q).unwrap(), 7);
            }
        }
    }
}

#[test]
fn the_cap_ends_the_run_with_a_valid_mesh() {
    let g = polygon(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]);
    let options = Options {
        max_area: Some(1e-6),
        max_steiner: Some(50),
        ..Options::default()
    };
    let (refiner, report) = refine(&g, options);
    assert_eq!(report.steiner(), 50);
    assert!(report.capped);
    assert!(refiner.mesh().check().is_ok());
}

#[test]
fn bad_options_are_refused() {
    let mesh = Mesh::delaunay(&[DVec2::ZERO, DVec2::X, DVec2::Y])
        .unwrap()
        .mesh;
    for options in [
        Options {
            min_angle: Some(60.0),
            ..Options::default()
        },
        Options {
            min_angle: Some(f64::NAN),
            ..Options::default()
        },
        Options {
            max_area: Some(0.0),
            ..Options::default()
        },
        Options {
            max_area: Some(f64::INFINITY),
            ..Options::default()
        },
    ] {
        assert!(Refiner::new(mesh.clone(), options).is_err(), "{options:?}");
    }
}

#[test]
fn tiny_features_beside_large_ones_terminate() {
    // A 1e-9 notch in a unit square.
    let g = polygon(&[
        (0.0, 0.0),
        (0.5, 0.0),
        (0.5, 1e-9),
        (0.5 + 1e-9, 1e-9),
        (0.5 + 1e-9, 0.0),
        (1.0, 0.0),
        (1.0, 1.0),
        (0.0, 1.0),
    ]);
    let options = Options {
        min_angle: Some(30.0),
        ..Options::default()
    };
    let (refiner, report) = refine(&g, options);
    check(&refiner, &g, &options, &report);
    assert!(!report.capped, "{report:?}");
    assert!(report.steiner() < 20_000, "{report:?}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Random star-shaped polygons at random bounds: the oracle holds and
    /// the run ends below the cap.
    #[test]
    fn random_polygons_refine_to_the_bound(
        radii in proptest::collection::vec(0.3f64..1.0, 5..24),
        q in 10.0f64..30.0,
        area in prop_oneof![Just(None), (0.005f64..0.2).prop_map(Some)],
        placement in prop_oneof![
            Just(Placement::Circumcenter),
            Just(Placement::OffCenter),
            Just(Placement::LocallyOptimal)
        ],
        lens in proptest::bool::ANY
    ) {
        let n = radii.len();
        let pts: Vec<(f64, f64)> = radii
            .iter()
            .enumerate()
            .map(|(i, r)| {
                let t = std::f64::consts::TAU * i as f64 / n as f64;
                (r * t.cos(), r * t.sin())
            })
            .collect();
        let g = polygon(&pts);
        let encroachment = if lens { Encroachment::DiametralLens } else { Encroachment::DiametralCircle };
        let options = Options { min_angle: Some(q), max_area: area, placement, encroachment, max_steiner: Some(200_000), ..Options::default() };
        let (refiner, report) = refine(&g, options);
        check(&refiner, &g, &options, &report);
        prop_assert!(!report.capped, "{:?}", report);
    }
}
