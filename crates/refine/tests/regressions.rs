//! Findings of the refinement fuzzer (`cargo xtask fuzz --target
//! refine`), each kept as the input that found it, with the oracle's
//! checks: a valid mesh, and every triangle below the bound named in the
//! report.

use petal_mesh::{DVec2, Mesh, VertexId};
use petal_refine::{Encroachment, Options, Placement, Refiner};

fn refined(raw: &[(f64, f64)], options: Options) -> Refiner {
    let points: Vec<DVec2> = raw.iter().map(|&(x, y)| DVec2::new(x, y)).collect();
    let mesh = Mesh::delaunay(&points).unwrap().mesh;
    let mut refiner = Refiner::new(mesh, options).unwrap();
    let report = refiner.run().unwrap();
    let valid = refiner.mesh().check();
    assert!(valid.is_ok(), "{valid:?}");
    let q = options.min_angle.unwrap();
    let cos = q.to_radians().cos();
    let named: Vec<[VertexId; 3]> = report
        .unfixable
        .iter()
        .map(|u| {
            let mut c = u.corners();
            c.sort();
            c
        })
        .collect();
    let mesh = refiner.mesh();
    for t in mesh.domain_triangles() {
        let p = mesh.triangle_points(t).unwrap();
        let thin = (0..3).any(|k| {
            let (u, w) = (p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
            let d = u.dot(w);
            d > 0.0 && d * d > cos * cos * u.length_squared() * w.length_squared() * (1.0 + 1e-9)
        });
        let mut corners = mesh.triangle_vertices(t).unwrap();
        corners.sort();
        assert!(
            !thin || report.capped || named.contains(&corners),
            "{p:?} is thin and not reported"
        );
    }
    refiner
}

/// A hull split a few ulps outside nearly collinear hull edges: the cavity
/// reached both sides of the old hull segment round its end, which then
/// vanished and left an unconstrained edge between the domain and the
/// outside. Now such a star is refused and the next candidate point taken.
#[test]
fn hull_split_beyond_nearly_collinear_hull_edges_keeps_the_hull_segment() {
    let raw = [
        (9e30, 1e30),
        (8e30, 1.6e31),
        (1.3e31, 1.2000000000000001e31),
        (8e30, 7e30),
        (2e30, 1.2000000000000001e31),
        (1.5e31, 6.000000000000001e30),
        (9e30, 1.4e31),
        (7e30, 1.1e31),
        (9e30, 1e30),
        (1e31, 8e30),
        (4e30, 4e30),
        (4e30, 1.5e31),
        (1e31, 9e30),
        (7e30, 7e30),
        (3.0000000000000003e30, 8e30),
        (4e30, 4e30),
        (2e30, 5e30),
        (1.6e31, 4e30),
        (9e30, 1.5e31),
        (7e30, 8e30),
        (1.2000000000000001e31, 1.1e31),
        (1.5e31, 3.0000000000000003e30),
        (1.3e31, 1.1e31),
        (6.000000000000001e30, 6.000000000000001e30),
        (1.6e31, 1.4e31),
        (8e30, 1.5e31),
        (5e30, 1.6e31),
        (1.1e31, 1.1e31),
        (1.1e31, 1.1e31),
        (1.3e31, 9e30),
        (1.2000000000000001e31, 1.3e31),
        (8e30, 6.000000000000001e30),
        (5e30, 5e30),
        (1.1e31, 1.5e31),
        (3.0000000000000003e30, 7e30),
        (1e30, 1.5e31),
        (8e30, 5e30),
        (1.4e31, 2e30),
        (9e30, 2e30),
        (4e30, 5e30),
        (1.5e31, 1.4e31),
        (1.1e31, 1.1e31),
    ];
    let options = Options {
        min_angle: Some(40.0),
        placement: Placement::OffCenter,
        encroachment: Encroachment::DiametralLens,
        max_steiner: Some(4000),
        ..Options::default()
    };
    refined(&raw, options);
}

/// A cluster 1e-9 wide at (3.17, 0.43): the circumcentre of a right
/// triangle a few ulps wide rounded onto the grid corner beyond its
/// hypotenuse, was inserted in the neighbouring triangle, and the bad
/// triangle stayed, unqueued and unreported. Now it waits again, and is
/// reported when nothing fixes it.
#[test]
fn a_circumcentre_rounded_outside_its_triangle_does_not_drop_the_triangle() {
    let raw = [
        (3.174448819353216, 0.4298603678756681),
        (3.174448821353216, 0.4298603708756681),
        (3.174448820353216, 0.4298603708756681),
        (3.174448814353216, 0.4298603688756681),
        (3.174448815353216, 0.4298603668756681),
        (3.174448813353216, 0.4298603648756681),
        (3.174448814353216, 0.4298603678756681),
        (3.174448813353216, 0.4298603678756681),
        (3.174448813353216, 0.4298603698756681),
        (3.1744488173532157, 0.4298603658756681),
        (3.174448813353216, 0.4298603688756681),
        (3.174448821353216, 0.4298603648756681),
        (3.174448814353216, 0.4298603678756681),
        (3.1744488163532156, 0.4298603648756681),
        (3.174448814353216, 0.4298603628756681),
        (3.174448813353216, 0.4298603698756681),
        (3.174448814353216, 0.4298603668756681),
        (3.174448819353216, 0.4298603698756681),
        (3.174448820353216, 0.4298603658756681),
        (3.174448821353216, 0.4298603668756681),
        (3.174448813353216, 0.4298603668756681),
        (3.174448818353216, 0.4298603638756681),
        (3.1744488163532156, 0.4298603628756681),
        (3.174448819353216, 0.4298603638756681),
        (3.174448814353216, 0.4298603698756681),
        (3.174448815353216, 0.4298603678756681),
        (3.174448820353216, 0.4298603638756681),
        (3.174448815353216, 0.4298603658756681),
        (3.174448819353216, 0.4298603628756681),
        (3.174448819353216, 0.4298603708756681),
        (3.174448814353216, 0.4298603688756681),
        (3.174448820353216, 0.4298603668756681),
        (3.174448814353216, 0.4298603688756681),
        (3.174448814353216, 0.4298603628756681),
        (3.1744488163532156, 0.4298603688756681),
        (3.174448819353216, 0.4298603658756681),
        (3.174448820353216, 0.4298603698756681),
        (3.174448819353216, 0.4298603678756681),
        (3.174448814353216, 0.4298603648756681),
        (3.174448815353216, 0.4298603658756681),
        (3.174448814353216, 0.4298603668756681),
    ];
    let options = Options {
        min_angle: Some(21.720855335373322),
        placement: Placement::Circumcenter,
        encroachment: Encroachment::DiametralLens,
        max_steiner: Some(4000),
        ..Options::default()
    };
    refined(&raw, options);
}
