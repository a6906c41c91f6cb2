//! Inputs made to break termination: input angles down to 0.001 degrees,
//! nearly collinear constraints, crossing segments, huge and tiny
//! coordinates, features of 1e-12 beside ones of 1e3. Each run must end
//! below the Steiner cap with a valid constrained Delaunay mesh in which
//! every triangle meets the bound or is one the report names (and says
//! why). The oracle uses `robust`'s predicates and float angles only.

use petal_mesh::{DVec2, VertexId};
use petal_refine::{Encroachment, Options, Placement, Refiner, Report};
use petal_update::pslg::{build_pslg, Crossings, Pslg, PslgOptions, Segment};

mod common;
use common::{assert_constrained_delaunay, polygon, smallest_angle, sorted};

/// Refines `pslg` at every placement and encroachment rule, to `q`
/// degrees, and checks the oracle; returns the reports.
fn ends_and_holds(name: &str, pslg: &Pslg, q: f64, cap: usize) -> Vec<Report> {
    let mut reports = Vec::new();
    for placement in [Placement::OffCenter, Placement::Circumcenter] {
        for encroachment in [Encroachment::DiametralLens, Encroachment::DiametralCircle] {
            let opts = PslgOptions {
                crossings: Crossings::Split,
                ..PslgOptions::default()
            };
            let built = build_pslg(pslg, opts).unwrap();
            let options = Options {
                min_angle: Some(q),
                placement,
                encroachment,
                max_steiner: Some(cap),
                ..Options::default()
            };
            let mut refiner = Refiner::new(built.mesh, options).unwrap();
            let report = refiner.run().unwrap();
            let what = format!("{name} {placement:?} {encroachment:?}: {report:?}");
            assert!(!report.capped, "{what}");
            let mesh = refiner.mesh();
            assert_constrained_delaunay(mesh, &what);
            // Every input point is still a vertex.
            let positions: std::collections::HashSet<(u64, u64)> = mesh
                .vertices()
                .map(|v| {
                    let p = mesh.position(v).unwrap();
                    (p.x.to_bits(), p.y.to_bits())
                })
                .collect();
            for p in &pslg.points {
                assert!(
                    positions.contains(&(p.x.to_bits(), p.y.to_bits())),
                    "{what}: {p:?} lost"
                );
            }
            // Every triangle meets the bound, or the report names it.
            let named: std::collections::HashSet<[VertexId; 3]> = report
                .unfixable
                .iter()
                .map(|u| sorted(u.corners()))
                .collect();
            for t in mesh.domain_triangles() {
                let p = mesh.triangle_points(t).unwrap();
                if smallest_angle(p) < q * (1.0 - 1e-9) {
                    let corners = sorted(mesh.triangle_vertices(t).unwrap());
                    assert!(named.contains(&corners), "{what}: {p:?} is bad, unreported");
                }
            }
            reports.push(report);
        }
    }
    reports
}

#[test]
fn a_thousandth_of_a_degree_between_two_segments() {
    let t = 0.001f64.to_radians();
    let g = polygon(&[(0.0, 0.0), (1.0, 0.0), (t.cos(), t.sin())]);
    for r in ends_and_holds("0.001 degrees", &g, 30.0, 100_000) {
        assert!(!r.unfixable.is_empty(), "{r:?}");
    }
}

#[test]
fn a_fan_of_segments_at_a_tenth_of_a_degree() {
    // Nine segments from the origin, 0.1 degrees apart, inside a square.
    let mut g = polygon(&[(-2.0, -2.0), (2.0, -2.0), (2.0, 2.0), (-2.0, 2.0)]);
    g.points.push(DVec2::ZERO);
    for k in 0..9 {
        let a = (10.0 + 0.1 * k as f64).to_radians();
        g.points.push(DVec2::new(1.5 * a.cos(), 1.5 * a.sin()));
        g.segments.push(Segment {
            a: 4,
            b: 5 + k,
            marker: 0,
        });
    }
    ends_and_holds("fan", &g, 33.0, 200_000);
}

/// A segment by its ends.
type Ends = ((f64, f64), (f64, f64));

/// A box with segments inside it.
fn with_segments(segments: &[Ends]) -> Pslg {
    let mut g = polygon(&[(-1.0, -1.0), (11.0, -1.0), (11.0, 1.0), (-1.0, 1.0)]);
    for &(a, b) in segments {
        let i = g.points.len();
        g.points.push(DVec2::new(a.0, a.1));
        g.points.push(DVec2::new(b.0, b.1));
        g.segments.push(Segment {
            a: i,
            b: i + 1,
            marker: 0,
        });
    }
    g
}

#[test]
fn nearly_collinear_constraints() {
    // Two segments 1e-4 apart over a length of 10 (the bound needs
    // subsegments as short as the gap: some 1e5 of them), and one almost
    // parallel to the box's side.
    let g = with_segments(&[
        ((0.0, 0.0), (10.0, 0.0)),
        ((0.0, 1e-4), (10.0, 1.5e-4)),
        ((0.0, -0.9), (10.0, -0.9 + 1e-6)),
    ]);
    ends_and_holds("nearly collinear", &g, 25.0, 2_000_000);
}

#[test]
fn constraints_too_close_for_any_mesh_end_at_the_cap() {
    // 1e-9 apart over a length of 10: a mesh meeting the bound needs some
    // 1e10 triangles. The run ends at the cap with a valid mesh and says
    // so, as it would at the default cap of a million points.
    let g = with_segments(&[((0.0, 0.0), (10.0, 0.0)), ((0.0, 1e-9), (10.0, 2e-9))]);
    let built = build_pslg(&g, PslgOptions::default()).unwrap();
    let options = Options {
        min_angle: Some(25.0),
        max_steiner: Some(50_000),
        ..Options::default()
    };
    let mut refiner = Refiner::new(built.mesh, options).unwrap();
    let report = refiner.run().unwrap();
    assert!(report.capped && report.still_bad > 0, "{report:?}");
    assert_eq!(report.steiner(), 50_000);
    assert!(refiner.mesh().check().is_ok());
    assert!(refiner.mesh().is_delaunay());
}

#[test]
fn crossing_segments() {
    // Twelve chords of a circle, crossing one another everywhere.
    let mut g = polygon(&[(-2.0, -2.0), (2.0, -2.0), (2.0, 2.0), (-2.0, 2.0)]);
    for k in 0..12 {
        let a = std::f64::consts::PI * k as f64 / 12.0 + 0.01;
        let i = g.points.len();
        g.points.push(DVec2::new(1.5 * a.cos(), 1.5 * a.sin()));
        g.points
            .push(DVec2::new(-1.5 * (a + 0.3).cos(), -1.5 * (a + 0.3).sin()));
        g.segments.push(Segment {
            a: i,
            b: i + 1,
            marker: 0,
        });
    }
    ends_and_holds("crossings", &g, 28.0, 200_000);
}

#[test]
fn huge_and_tiny_coordinates() {
    // Near both ends of the predicates' range (2^-142 to 2^201).
    for scale in [1e59, 1e-38] {
        let g = polygon(&[
            (0.0, 0.0),
            (3.0 * scale, 0.0),
            (3.0 * scale, 1.0 * scale),
            (1.0 * scale, 0.05 * scale),
            (0.0, 1.0 * scale),
        ]);
        ends_and_holds(&format!("scale {scale}"), &g, 30.0, 100_000);
    }
}

#[test]
fn a_feature_of_1e_minus_12_beside_ones_of_1e3() {
    // A square of side 1000 with a slit 1e-12 wide and a segment of length
    // 1e-12 near a corner.
    let mut g = polygon(&[
        (0.0, 0.0),
        (500.0, 0.0),
        (500.0, 300.0),
        (500.0 + 1e-12, 300.0),
        (500.0 + 1e-12, 0.0),
        (1000.0, 0.0),
        (1000.0, 1000.0),
        (0.0, 1000.0),
    ]);
    let i = g.points.len();
    g.points.push(DVec2::new(900.0, 900.0));
    g.points.push(DVec2::new(900.0 + 1e-12, 900.0));
    g.segments.push(Segment {
        a: i,
        b: i + 1,
        marker: 0,
    });
    ends_and_holds("1e-12 beside 1e3", &g, 30.0, 400_000);
}
