//! Moving a vertex in place: every move that is made ends in the mesh's
//! full check and in a brute-force constrained Delaunay check with
//! `robust`'s predicates (no engine code); every declined move leaves the
//! mesh `==` what it was.

use petal_mesh::edit::{Edit, InPlace};
use petal_mesh::{DVec2, Mesh, MeshError, VertexId};
use proptest::prelude::*;

fn coord(p: DVec2) -> robust::Coord<f64> {
    robust::Coord { x: p.x, y: p.y }
}

fn orient(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    robust::orient2d(coord(a), coord(b), coord(c))
}

/// Whether segments `p q` and `r s` cross at a point inside both.
fn cross_properly(p: DVec2, q: DVec2, r: DVec2, s: DVec2) -> bool {
    let sign = |x: f64| x.partial_cmp(&0.0).map_or(0, |o| o as i32);
    let (d1, d2) = (sign(orient(p, q, r)), sign(orient(p, q, s)));
    let (d3, d4) = (sign(orient(r, s, p)), sign(orient(r, s, q)));
    d1 * d2 < 0 && d3 * d4 < 0
}

/// The constrained Delaunay property by brute force: no vertex strictly
/// inside a triangle's circumcircle is visible from the triangle (the
/// segment from its centroid to the vertex crosses no constraint).
fn assert_constrained_delaunay(mesh: &Mesh) {
    let constraints: Vec<[DVec2; 2]> = mesh
        .edges()
        .filter(|&e| mesh.is_constrained(e).unwrap())
        .map(|e| {
            mesh.edge_vertices(e)
                .unwrap()
                .map(|v| mesh.position(v).unwrap())
        })
        .collect();
    let points: Vec<DVec2> = mesh.vertices().map(|v| mesh.position(v).unwrap()).collect();
    for t in mesh.triangles() {
        let [a, b, c] = mesh.triangle_points(t).unwrap();
        assert!(
            orient(a, b, c) > 0.0,
            "triangle {t:?} is not counter-clockwise"
        );
        let centre = (a + b + c) / 3.0;
        for &d in &points {
            if robust::incircle(coord(a), coord(b), coord(c), coord(d)) <= 0.0 {
                continue;
            }
            let hidden = constraints
                .iter()
                .any(|&[p, q]| cross_properly(centre, d, p, q));
            assert!(
                hidden,
                "{d:?} is inside the circle of {:?} and visible",
                [a, b, c]
            );
        }
    }
}

fn interior_vertices(mesh: &Mesh) -> Vec<VertexId> {
    mesh.vertices()
        .filter(|&v| !mesh.is_hull_vertex(v).unwrap())
        .collect()
}

/// Moves `v` by `by`; checks the outcome either way.
fn move_and_check(mesh: &mut Mesh, v: VertexId, by: DVec2) -> InPlace {
    let before = mesh.clone();
    let to = mesh.position(v).unwrap() + by;
    let done = mesh.move_interior_vertex_delaunay(v, to).unwrap();
    match done {
        InPlace::Done => {
            assert_eq!(mesh.position(v).unwrap(), to);
            assert_eq!(mesh.vertex_count(), before.vertex_count());
            assert_eq!(mesh.triangle_count(), before.triangle_count());
            assert_eq!(
                mesh.constrained_edge_count(),
                before.constrained_edge_count()
            );
            assert!(mesh.is_delaunay());
            mesh.check().unwrap();
            assert_constrained_delaunay(mesh);
        }
        InPlace::Declined => assert_eq!(*mesh, before),
    }
    done
}

#[test]
fn a_move_far_inside_the_link_needs_flips_and_stays_delaunay() {
    // A 5 x 5 grid with its centre vertex pushed most of the way to a
    // neighbour: the star's triangles on the far side flip away.
    let pts: Vec<DVec2> = (0..25)
        .map(|i| DVec2::new(f64::from(i % 5), f64::from(i / 5)))
        .collect();
    let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    let centre = mesh.vertex(12).unwrap();
    let degree = mesh.degree(centre).unwrap();
    assert_eq!(
        move_and_check(&mut mesh, centre, DVec2::new(0.45, 0.3)),
        InPlace::Done
    );
    assert_ne!(mesh.degree(centre).unwrap(), degree);
    // Back to the grid point: cocircular again, still a valid Delaunay mesh.
    let back = DVec2::new(2.0, 2.0) - mesh.position(centre).unwrap();
    assert_eq!(move_and_check(&mut mesh, centre, back), InPlace::Done);
}

#[test]
fn a_move_out_of_the_kernel_onto_the_link_or_at_a_constraint_is_declined() {
    let pts =
        [(0., 0.), (4., 0.), (4., 4.), (0., 4.), (2., 2.), (3., 1.)].map(|(x, y)| DVec2::new(x, y));
    let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    let v = mesh.vertex(4).unwrap();
    // Onto a neighbour, onto the hull, beyond it.
    for to in [(3.0, 1.0), (2.0, 0.0), (2.0, -1.0)] {
        let by = DVec2::new(to.0, to.1) - DVec2::new(2.0, 2.0);
        assert_eq!(move_and_check(&mut mesh, v, by), InPlace::Declined);
    }
    // A hull vertex.
    let corner = mesh.vertex(0).unwrap();
    assert_eq!(
        move_and_check(&mut mesh, corner, DVec2::splat(0.1)),
        InPlace::Declined
    );
    // A constraint at the vertex.
    let w = mesh.vertex(5).unwrap();
    mesh.set_constrained(v, w, true).unwrap();
    assert_eq!(
        move_and_check(&mut mesh, v, DVec2::splat(0.1)),
        InPlace::Declined
    );
}

#[test]
fn errors_name_the_stale_vertex_and_the_bad_point() {
    let pts = [(0., 0.), (4., 0.), (4., 4.), (0., 4.), (1.5, 2.)].map(|(x, y)| DVec2::new(x, y));
    let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    let v = mesh.vertex(4).unwrap();
    let before = mesh.clone();
    let bad = mesh.move_interior_vertex_delaunay(v, DVec2::new(f64::NAN, 1.0));
    assert!(matches!(bad, Err(MeshError::BadPoint(_))), "{bad:?}");
    assert_eq!(mesh, before);
    assert_eq!(
        mesh.delete_interior_vertex_delaunay(v).unwrap(),
        InPlace::Done
    );
    let stale = mesh.move_interior_vertex_delaunay(v, DVec2::new(2.0, 2.0));
    assert!(
        matches!(stale, Err(MeshError::StaleVertex { .. })),
        "{stale:?}"
    );
}

#[test]
fn a_move_in_a_failed_transaction_is_undone() {
    let pts: Vec<DVec2> = (0..25)
        .map(|i| DVec2::new(f64::from(i % 5), f64::from(i / 5)))
        .collect();
    let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    let before = mesh.clone();
    let v = mesh.vertex(12).unwrap();
    let result: Result<(), ()> = mesh.atomically(|m| {
        let done = m
            .move_interior_vertex_delaunay(v, DVec2::new(2.4, 2.3))
            .unwrap();
        assert_eq!(done, InPlace::Done);
        Err(())
    });
    assert!(result.is_err());
    assert_eq!(mesh, before);
    mesh.check().unwrap();
}

/// Points on a small integer grid (cocircular squares, collinear runs) or
/// spread out, with some constraints between them.
fn mesh_with_constraints(points: &[(i32, i32)], spread: bool, pairs: &[(usize, usize)]) -> Mesh {
    let scale = if spread { 0.731 } else { 1.0 };
    let pts: Vec<DVec2> = points
        .iter()
        .map(|&(x, y)| DVec2::new(f64::from(x) * scale, f64::from(y)))
        .collect();
    let built = Mesh::delaunay(&pts).unwrap();
    let mut mesh = built.mesh;
    for &(i, j) in pairs {
        let (a, b) = (
            built.input_vertex[i % pts.len()],
            built.input_vertex[j % pts.len()],
        );
        if a == b {
            continue;
        }
        // Only existing edges: the constraint may not cross another.
        if let Ok(Some(_)) = mesh.find_edge(a, b) {
            mesh.set_constrained(a, b, true).unwrap();
        }
    }
    mesh
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn random_moves_keep_the_mesh_constrained_delaunay(
        points in prop::collection::vec((0i32..12, 0i32..12), 8..60),
        spread in any::<bool>(),
        pairs in prop::collection::vec((0usize..60, 0usize..60), 0..12),
        moves in prop::collection::vec((0usize..60, -1.0f64..1.0, -1.0f64..1.0), 1..12),
    ) {
        let mut mesh = mesh_with_constraints(&points, spread, &pairs);
        for (pick, dx, dy) in moves {
            let inner = interior_vertices(&mesh);
            if inner.is_empty() {
                break;
            }
            let v = inner[pick % inner.len()];
            // Either outcome is checked inside.
            let _ = move_and_check(&mut mesh, v, DVec2::new(dx, dy));
        }
    }
}

#[test]
fn most_short_random_moves_are_made() {
    // The declining path must not be the common one: a vertex moved by a
    // tenth of the spacing of a jittered grid stays inside its kernel.
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let pts: Vec<DVec2> = (0..400)
        .map(|i| {
            DVec2::new(
                f64::from(i % 20) + 0.3 * next(),
                f64::from(i / 20) + 0.3 * next(),
            )
        })
        .collect();
    let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    let inner = interior_vertices(&mesh);
    let mut done = 0;
    for (i, &v) in inner.iter().enumerate().step_by(7) {
        let by = DVec2::new(next(), next()) * 0.2;
        if move_and_check(&mut mesh, v, by) == InPlace::Done {
            done += 1;
        }
        assert!(i < inner.len());
    }
    assert!(
        done * 10 >= inner.len().div_ceil(7) * 9,
        "{done} of {}",
        inner.len().div_ceil(7)
    );
}

#[test]
fn a_transaction_notes_every_triangle_a_move_reshaped() {
    let pts = [(0., 0.), (4., 0.), (4., 4.), (0., 4.), (1.5, 2.), (3., 1.)]
        .map(|(x, y)| DVec2::new(x, y));
    let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    let v = mesh.vertex(4).unwrap();
    let (done, changes) = mesh
        .atomically_noting(|m| m.move_interior_vertex_delaunay(v, DVec2::new(1.6, 2.1)))
        .unwrap();
    assert_eq!(done, InPlace::Done);
    mesh.check().unwrap();
    for t in mesh.incident_triangles(v).unwrap() {
        assert!(changes.triangles.contains(&t), "{t:?} not noted");
    }
}
