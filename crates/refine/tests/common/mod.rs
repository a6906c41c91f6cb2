//! The refinement tests' own oracle pieces, sharing no code with the
//! engine: `robust`'s predicates and float angles only.

#![allow(dead_code)] // each test file uses some of these

use petal_mesh::{DVec2, Mesh, VertexId};
use petal_update::pslg::{Pslg, Segment};

pub fn coord(p: DVec2) -> robust::Coord<f64> {
    robust::Coord { x: p.x, y: p.y }
}

/// Panics unless the mesh passes its own check and no unconstrained edge
/// has the far vertex of its other triangle strictly inside its
/// circumcircle (`robust`'s incircle).
pub fn assert_constrained_delaunay(mesh: &Mesh, what: &str) {
    let valid = mesh.check();
    assert!(valid.is_ok(), "{what}: {valid:?}");
    for t in mesh.triangles() {
        let p = mesh.triangle_points(t).unwrap();
        for k in 0..3 {
            let e = mesh.edge_of(t, k).unwrap();
            if mesh.is_constrained(e).unwrap() {
                continue;
            }
            if let Some(twin) = mesh.twin(e).unwrap() {
                let d = mesh.triangle_points(twin.triangle()).unwrap()[twin.corner()];
                let c = coord;
                let det = robust::incircle(c(p[0]), c(p[1]), c(p[2]), c(d));
                assert!(det <= 0.0, "{what}: edge {e:?} is not Delaunay");
            }
        }
    }
}

/// A closed polygon's PSLG, its segments marked 1.
pub fn polygon(points: &[(f64, f64)]) -> Pslg {
    let n = points.len();
    Pslg {
        points: points.iter().map(|&(x, y)| DVec2::new(x, y)).collect(),
        segments: (0..n)
            .map(|i| Segment {
                a: i,
                b: (i + 1) % n,
                marker: 1,
            })
            .collect(),
        ..Pslg::default()
    }
}

/// The smallest angle of a triangle, in degrees.
pub fn smallest_angle(p: [DVec2; 3]) -> f64 {
    (0..3)
        .map(|k| {
            let (u, w) = (p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
            u.angle_to(w).abs().to_degrees()
        })
        .fold(180.0, f64::min)
}

/// A triangle's corners in a canonical order.
pub fn sorted(mut v: [VertexId; 3]) -> [VertexId; 3] {
    v.sort();
    v
}
