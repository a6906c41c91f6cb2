//! Fleischmann's dissertation §5.6, "Steiner Points and Steiner
//! Triangulation", as snapshots a reviewer can read (text) and open (SVG):
//! Figure 5.6 (a circumcentre inserted into the element next to its
//! triangle, the cavity of elements it makes non-Delaunay, and the star
//! that fills it), Figure 5.7 (a Delaunay triangulation against its Steiner
//! triangulation) and Figure 5.9 (the boundary edge whose obtuse element's
//! circumcentre lies outside: the naive loop, resolved by splitting the
//! edge instead).

use std::collections::BTreeSet;
use std::fmt::Write as _;

use petal_io::svg::{mesh_canvas, SvgOptions};
use petal_mesh::{DVec2, Mesh};
use petal_refine::{Cause, Encroachment, Options, Placement, Refiner, Step};
use petal_update::pslg::{build_pslg, Pslg, PslgOptions, Segment};

fn pts(xy: &[(f64, f64)]) -> Vec<DVec2> {
    xy.iter().map(|&(x, y)| DVec2::new(x, y)).collect()
}

/// The triangles of a mesh as sorted corner positions (which survive
/// renumbering), for set differences.
fn triangle_set(mesh: &Mesh) -> BTreeSet<[(i64, i64); 3]> {
    let key = |p: DVec2| ((p.x * 1e9).round() as i64, (p.y * 1e9).round() as i64);
    mesh.domain_triangles()
        .map(|t| {
            let mut c = mesh.triangle_points(t).unwrap().map(key);
            c.sort();
            c
        })
        .collect()
}

fn unkey(c: &[(i64, i64); 3]) -> Vec<DVec2> {
    c.iter()
        .map(|&(x, y)| DVec2::new(x as f64 * 1e-9, y as f64 * 1e-9))
        .collect()
}

fn corners_text(c: &[(i64, i64); 3]) -> String {
    unkey(c)
        .iter()
        .map(|p| format!("({:.6}, {:.6})", p.x, p.y))
        .collect::<Vec<_>>()
        .join(" ")
}

fn smallest_angle(mesh: &Mesh) -> f64 {
    mesh.domain_triangles()
        .map(|t| {
            let p = mesh.triangle_points(t).unwrap();
            (0..3)
                .map(|k| {
                    let (u, w) = (p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
                    u.angle_to(w).abs().to_degrees()
                })
                .fold(180.0, f64::min)
        })
        .fold(180.0, f64::min)
}

fn describe(step: &Step) -> String {
    let cause = match step.cause {
        Cause::Encroached([a, b]) => format!("subsegment {} {} encroached", a.index(), b.index()),
        Cause::BadTriangle([a, b, c]) => {
            format!("triangle {} {} {} bad", a.index(), b.index(), c.index())
        }
        Cause::Unneeded => "not needed".to_string(),
    };
    format!(
        "{:?} at ({:.6}, {:.6}) as vertex {}: {cause}",
        step.kind,
        step.point.x,
        step.point.y,
        step.vertex.index()
    )
}

const CAVITY: &str = r##"fill="#e67e22" fill-opacity="0.45" stroke="#a04000" stroke-width="2""##;
const STAR: &str = r##"fill="#27ae60" fill-opacity="0.35" stroke="#1e8449" stroke-width="2""##;
const POINT: &str = r##"fill="#c0392b""##;
/// The legend draws a line sample: the point's colour as a thick stroke.
const POINT_SWATCH: &str = r##"stroke="#c0392b" stroke-width="6""##;

#[test]
fn fig_5_6_circumcentre_insertion_and_its_cavity() {
    // An obtuse triangle A B C whose circumcentre (2, -3.0333) lies in
    // the element A D B below it.
    let p = pts(&[
        (0.0, 0.0),
        (4.0, 0.0),
        (2.0, 0.6),
        (2.0, -9.0),
        (-4.0, -6.0),
        (8.0, -6.0),
        (2.0, 3.5),
        (-4.0, 2.5),
        (8.0, 2.5),
    ]);
    let mesh = Mesh::delaunay(&p).unwrap().mesh;
    let before = triangle_set(&mesh);
    let options = Options {
        min_angle: Some(20.0),
        placement: Placement::Circumcenter,
        // Fleischmann's figures show insertion alone.
        relocate: false,
        ..Options::default()
    };
    let mut refiner = Refiner::new(mesh.clone(), options).unwrap();
    // The figure's premise: the obtuse triangle is the only bad one.
    let bad: Vec<_> = refiner
        .bad_triangles()
        .map(|t| refiner.mesh().triangle_points(t).unwrap())
        .collect();
    assert_eq!(bad.len(), 1, "{bad:?}");
    let step = refiner
        .step()
        .unwrap()
        .expect("the obtuse triangle is split");
    assert!(
        matches!(step.cause, Cause::BadTriangle(_)),
        "{}",
        describe(&step)
    );
    assert!((step.point - DVec2::new(2.0, -0.5 * (4.0 - 0.36) / 0.6)).length() < 1e-12);
    let after_mesh = refiner.mesh();
    assert!(after_mesh.check().is_ok() && after_mesh.is_delaunay());
    let after = triangle_set(after_mesh);
    let cavity: Vec<_> = before.difference(&after).collect();
    let star: Vec<_> = after.difference(&before).collect();
    // Every triangle of the cavity had the new point inside its circle.
    assert!(cavity.len() >= 2 && star.len() == cavity.len() + 2);

    let mut text = String::new();
    let _ = writeln!(text, "step: {}", describe(&step));
    let _ = writeln!(
        text,
        "cavity ({} triangles, no longer Delaunay):",
        cavity.len()
    );
    for c in &cavity {
        let _ = writeln!(text, "  {}", corners_text(c));
    }
    let _ = writeln!(text, "star ({} triangles):", star.len());
    for c in &star {
        let _ = writeln!(text, "  {}", corners_text(c));
    }
    let _ = write!(text, "after:\n{}", after_mesh.canonical_text());
    insta::assert_snapshot!("fig_5_6_text", text);

    let opts = SvgOptions {
        width: 420.0,
        vertex_ids: true,
        ..SvgOptions::default()
    };
    let mut c = mesh_canvas(&mesh, &opts);
    for t in &cavity {
        c.polygon(&unkey(t), CAVITY);
    }
    c.dot(step.point, 5.0, POINT);
    c.legend(&[(CAVITY, "cavity"), (POINT_SWATCH, "circumcentre")]);
    insta::assert_snapshot!("fig_5_6_before_svg", c.finish());
    let mut c = mesh_canvas(after_mesh, &opts);
    for t in &star {
        c.polygon(&unkey(t), STAR);
    }
    c.legend(&[(STAR, "new star")]);
    insta::assert_snapshot!("fig_5_6_after_svg", c.finish());
}

#[test]
fn fig_5_7_delaunay_against_steiner_triangulation() {
    // 94 points, as in the figure: a jittered grid in a square (a fixed
    // generator, so the snapshot is stable).
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut p = Vec::new();
    while p.len() < 94 {
        p.push(DVec2::new(next() * 10.0, next() * 10.0));
    }
    let mesh = Mesh::delaunay(&p).unwrap().mesh;
    let (triangles_before, angle_before) = (mesh.triangle_count(), smallest_angle(&mesh));
    let options = Options {
        min_angle: Some(25.0),
        placement: Placement::Circumcenter,
        // Fleischmann's figures show insertion alone.
        relocate: false,
        ..Options::default()
    };
    let mut refiner = Refiner::new(mesh.clone(), options).unwrap();
    let report = refiner.run().unwrap();
    let after = refiner.mesh();
    assert!(after.check().is_ok() && after.is_delaunay());
    assert_eq!(report.still_bad, 0);
    assert!(report.min_angle >= 25.0);
    let text = format!(
        "Delaunay: {} points, {} triangles, smallest angle {:.2}\n\
         Steiner: {} points ({} on the hull, {} at circumcentres), {} triangles, smallest angle {:.2}\n",
        p.len(),
        triangles_before,
        angle_before,
        report.steiner(),
        report.segment,
        report.circumcenter,
        report.triangles,
        report.min_angle,
    );
    insta::assert_snapshot!("fig_5_7_text", text);
    let opts = SvgOptions {
        width: 420.0,
        ..SvgOptions::default()
    };
    insta::assert_snapshot!("fig_5_7_delaunay_svg", mesh_canvas(&mesh, &opts).finish());
    insta::assert_snapshot!("fig_5_7_steiner_svg", mesh_canvas(after, &opts).finish());
}

#[test]
fn fig_5_9_the_boundary_edge_loop_resolved() {
    // A flat element on the bottom boundary edge: its circumcentre lies
    // below the edge, outside the domain, and inside the edge's smallest
    // circle. The naive loop bisects the edge and inserts circumcentres
    // forever; refused candidates split the edge instead, and the run ends.
    let p = pts(&[(0.0, 0.0), (6.0, 0.0), (6.0, 2.5), (0.0, 2.5), (3.0, 0.5)]);
    let pslg = Pslg {
        points: p,
        segments: (0..4)
            .map(|i| Segment {
                a: i,
                b: (i + 1) % 4,
                marker: 1,
            })
            .collect(),
        ..Pslg::default()
    };
    let built = build_pslg(&pslg, PslgOptions::default()).unwrap();
    let start = built.mesh.clone();
    let options = Options {
        min_angle: Some(25.0),
        placement: Placement::Circumcenter,
        encroachment: Encroachment::DiametralCircle,
        relocate: false,
        ..Options::default()
    };
    let mut refiner = Refiner::new(built.mesh, options).unwrap();
    let mut text = String::new();
    let mut steps = Vec::new();
    while let Some(step) = refiner.step().unwrap() {
        let _ = writeln!(text, "{}", describe(&step));
        steps.push(step);
        assert!(steps.len() < 500, "the loop did not end");
    }
    // The first point splits the bottom edge (0, 0)-(6, 0), which the
    // inner vertex encroaches, where the naive loop inserts the
    // circumcentre of the flat element.
    let first = steps[0];
    assert!(matches!(first.cause, Cause::Encroached(_)));
    assert_eq!(first.point.y, 0.0);
    let report = refiner.report();
    assert_eq!(report.still_bad, 0, "{report:?}");
    assert!(refiner.mesh().check().is_ok());
    let _ = writeln!(
        text,
        "done: {} steps, smallest angle {:.2}",
        steps.len(),
        report.min_angle
    );
    insta::assert_snapshot!("fig_5_9_steps_text", text);
    let opts = SvgOptions {
        width: 420.0,
        vertex_ids: true,
        ..SvgOptions::default()
    };
    // The flat element (its circumcentre, (3, -8.75), is far below).
    let mut c = mesh_canvas(&start, &opts);
    c.polygon(&pts(&[(0.0, 0.0), (6.0, 0.0), (3.0, 0.5)]), CAVITY);
    c.legend(&[(CAVITY, "element with its circumcentre outside")]);
    insta::assert_snapshot!("fig_5_9_before_svg", c.finish());
    insta::assert_snapshot!(
        "fig_5_9_resolved_svg",
        mesh_canvas(refiner.mesh(), &opts).finish()
    );
}

/// aCute's own comparison (Erten and Üngör): the same input refined by
/// Ruppert's circumcentres and by locally optimal points to 34 degrees,
/// interrupted after the same numbers of Steiner points, the triangles
/// still bad in red.
#[test]
fn acute_against_ruppert_interrupted() {
    // A lake-like outline: a wavy closed curve with a square island.
    let mut outline = Vec::new();
    for i in 0..120 {
        let t = std::f64::consts::TAU * i as f64 / 120.0;
        let r = 4.0 + 0.6 * (5.0 * t).sin() + 0.3 * (13.0 * t).cos();
        outline.push((r * t.cos(), r * t.sin()));
    }
    let island = [(-0.8, -0.6), (0.9, -0.7), (1.0, 0.8), (-0.7, 0.9)];
    let mut pslg = Pslg {
        points: pts(&outline),
        ..Pslg::default()
    };
    let ring = |pslg: &mut Pslg, start: usize, n: usize| {
        for i in 0..n {
            pslg.segments.push(Segment {
                a: start + i,
                b: start + (i + 1) % n,
                marker: 1,
            });
        }
    };
    ring(&mut pslg, 0, outline.len());
    pslg.points.extend(pts(&island));
    ring(&mut pslg, outline.len(), island.len());
    pslg.holes.push(DVec2::ZERO);
    let red = r##"fill="#e74c3c" fill-opacity="0.8" stroke="#922b21" stroke-width="1""##;
    let opts = SvgOptions {
        width: 360.0,
        vertices: false,
        ..SvgOptions::default()
    };
    let mut text = String::new();
    for (name, placement) in [
        ("ruppert", Placement::Circumcenter),
        ("offcenter", Placement::OffCenter),
        ("acute", Placement::LocallyOptimal),
    ] {
        let built = build_pslg(&pslg, PslgOptions::default()).unwrap();
        let options = Options {
            min_angle: Some(34.0),
            placement,
            // aCute's comparison: the classic rules insert only.
            relocate: placement == Placement::LocallyOptimal,
            ..Options::default()
        };
        let mut refiner = Refiner::new(built.mesh, options).unwrap();
        for stop in [100, 300, usize::MAX] {
            while refiner.steiner_count() < stop && refiner.step().unwrap().is_some() {}
            let mesh = refiner.mesh();
            assert!(mesh.check().is_ok() && mesh.is_delaunay());
            let bad: Vec<_> = refiner.bad_triangles().collect();
            let _ = writeln!(
                text,
                "{name}: {} Steiner points, {} triangles, {} still bad",
                refiner.steiner_count(),
                mesh.domain_triangles().count(),
                bad.len()
            );
            let mut c = mesh_canvas(mesh, &opts);
            for &t in &bad {
                c.polygon(&mesh.triangle_points(t).unwrap(), red);
            }
            c.legend(&[(red, "bad")]);
            let label = if stop == usize::MAX {
                "end".to_string()
            } else {
                stop.to_string()
            };
            insta::assert_snapshot!(format!("acute_vs_ruppert_{name}_{label}_svg"), c.finish());
        }
        let report = refiner.report();
        assert_eq!(report.still_bad, 0, "{name}: {report:?}");
        assert!(report.min_angle >= 34.0);
    }
    insta::assert_snapshot!("acute_vs_ruppert_text", text);
}
