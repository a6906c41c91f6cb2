//! The refinement primitives: Steiner points from a triangle, and edge
//! splits at points rounded off the edge's line. Every change ends in the
//! mesh's full check, every refusal leaves the mesh `==` what it was.

use petal_mesh::edit::{Edit, SteinerOutcome, SteinerScratch};
use petal_mesh::{DVec2, Location, Mesh, MeshError, Refusal, VertexId};
use proptest::prelude::*;

fn square_with_diagonal_constraint() -> Mesh {
    let pts = [(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0)].map(|(x, y)| DVec2::new(x, y));
    let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    let [a, c] = [0, 2].map(|i| mesh.vertex(i).unwrap());
    if mesh.find_edge(a, c).unwrap().is_none() {
        let [b, d] = [1, 3].map(|i| mesh.vertex(i).unwrap());
        mesh.set_constrained(b, d, true).unwrap();
    } else {
        mesh.set_constrained(a, c, true).unwrap();
    }
    mesh
}

fn never(_: [VertexId; 2], _: [DVec2; 2]) -> bool {
    false
}

#[test]
fn a_point_that_encroaches_a_constraint_is_refused_and_nothing_changes() {
    let mut mesh = square_with_diagonal_constraint();
    let before = mesh.clone();
    let start = mesh.triangles().next().unwrap();
    let mut scratch = SteinerScratch::default();
    // Every constrained edge on the cavity is reported as encroached.
    let mut always = |_: [VertexId; 2], _: [DVec2; 2]| true;
    let centre = mesh
        .triangle_points(start)
        .unwrap()
        .iter()
        .copied()
        .sum::<DVec2>()
        / 3.0;
    let done = mesh
        .insert_steiner(centre, start, &mut always, &mut scratch)
        .unwrap();
    assert_eq!(done, SteinerOutcome::Encroaches);
    assert_eq!(scratch.encroached.len(), 1);
    assert_eq!(mesh, before);
}

#[test]
fn a_walk_stops_at_a_constraint_and_at_the_hull() {
    let mut mesh = square_with_diagonal_constraint();
    let before = mesh.clone();
    let mut scratch = SteinerScratch::default();
    for start in mesh.triangles().collect::<Vec<_>>() {
        let [p, q, r] = mesh.triangle_points(start).unwrap();
        let centre = (p + q + r) / 3.0;
        // Across the diagonal: the mirror of the centre through (2, 2).
        let across = DVec2::splat(4.0) - centre;
        let done = mesh
            .insert_steiner(across, start, &mut never, &mut scratch)
            .unwrap();
        assert!(matches!(done, SteinerOutcome::Blocked { .. }), "{done:?}");
        let outside = DVec2::new(-1.0, 2.0);
        let done = mesh
            .insert_steiner(outside, start, &mut never, &mut scratch)
            .unwrap();
        assert!(matches!(done, SteinerOutcome::Blocked { .. }), "{done:?}");
        assert_eq!(mesh, before);
    }
}

#[test]
fn an_existing_vertex_and_a_point_on_a_constraint_are_reported() {
    let mut mesh = square_with_diagonal_constraint();
    let before = mesh.clone();
    let start = mesh.triangles().next().unwrap();
    let mut scratch = SteinerScratch::default();
    let corner = mesh.triangle_points(start).unwrap()[0];
    let done = mesh
        .insert_steiner(corner, start, &mut never, &mut scratch)
        .unwrap();
    assert!(matches!(done, SteinerOutcome::OnVertex(_)), "{done:?}");
    let done = mesh
        .insert_steiner(DVec2::splat(2.0), start, &mut never, &mut scratch)
        .unwrap();
    assert!(
        matches!(done, SteinerOutcome::OnConstraint { .. }),
        "{done:?}"
    );
    assert_eq!(mesh, before);
}

#[test]
fn bad_points_and_stale_starts_are_errors() {
    let mut mesh = square_with_diagonal_constraint();
    let start = mesh.triangles().next().unwrap();
    let mut scratch = SteinerScratch::default();
    let nan = DVec2::new(f64::NAN, 0.0);
    assert!(matches!(
        mesh.insert_steiner(nan, start, &mut never, &mut scratch),
        Err(MeshError::BadPoint(_))
    ));
    let done = mesh.insert_steiner(DVec2::new(3.0, 0.5), start, &mut never, &mut scratch);
    assert!(matches!(
        done,
        Ok(SteinerOutcome::Inserted(_)) | Ok(SteinerOutcome::Blocked { .. })
    ));
    assert!(mesh.check().is_ok());
}

#[test]
fn a_split_keeps_the_constraint_in_two_halves() {
    let mut mesh = square_with_diagonal_constraint();
    let e = mesh
        .edges()
        .find(|&e| mesh.is_constrained(e).unwrap())
        .unwrap();
    let [a, b] = mesh.edge_vertices(e).unwrap();
    let (pa, pb) = (mesh.position(a).unwrap(), mesh.position(b).unwrap());
    mesh.set_edge_marker(a, b, 7).unwrap();
    let mut scratch = SteinerScratch::default();
    let v = mesh
        .split_edge(a, b, (pa + pb) * 0.5, &mut scratch)
        .unwrap();
    assert!(mesh.check().is_ok());
    assert!(mesh.find_edge(a, b).unwrap().is_none());
    for end in [a, b] {
        let half = mesh.find_edge(end, v).unwrap().unwrap();
        assert!(mesh.is_constrained(half).unwrap());
        assert_eq!(mesh.edge_marker(end, v).unwrap(), 7);
    }
    assert_eq!(scratch.new_triangles.len(), 4);
    assert!(mesh.is_delaunay());
}

/// Insertions skip the marker map for the edges they remove while every
/// marker is on a constraint; markers set by hand on other edges, or left
/// on an edge whose constraint mark was cleared, must still go with their
/// edges (the check reports a marker on a missing edge).
#[test]
fn markers_off_constraints_go_with_their_edges() {
    for clear_a_constraint in [false, true] {
        let pts: Vec<DVec2> = (0..36)
            .map(|i| DVec2::new((i % 6) as f64 + 0.013 * (i / 6) as f64, (i / 6) as f64))
            .collect();
        let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
        let edges: Vec<_> = mesh.edges().collect();
        for (i, &e) in edges.iter().enumerate() {
            let [a, b] = mesh.edge_vertices(e).unwrap();
            match i % 4 {
                0 => mesh.set_constrained(a, b, true).unwrap(),
                1 if !clear_a_constraint => mesh.set_edge_marker(a, b, 5).unwrap(),
                _ => {}
            }
        }
        for (j, &e) in edges.iter().step_by(4).enumerate() {
            let [a, b] = mesh.edge_vertices(e).unwrap();
            mesh.set_edge_marker(a, b, 3).unwrap();
            if clear_a_constraint && j % 2 == 0 {
                mesh.set_constrained(a, b, false).unwrap();
            }
        }
        let mut scratch = SteinerScratch::default();
        let mut inserted = 0;
        for i in 0..200 {
            let p = DVec2::new(
                0.3 + (i as f64 * 0.618_034) % 4.4,
                0.2 + (i as f64 * 0.414_21) % 4.6,
            );
            // From the triangle at the point: the walk does not cross
            // constraints, and every fourth edge is one, so a start
            // elsewhere (the first triangle in arena order) is often walled
            // off, and how often moves with the build's slot order.
            let start = match mesh.locate(p) {
                Location::InTriangle(t) => t,
                Location::OnEdge(e) => e.triangle(),
                _ => mesh.triangles().next().unwrap(),
            };
            let outcome = mesh.insert_steiner(p, start, &mut never, &mut scratch);
            if let Ok(SteinerOutcome::Inserted(_)) = outcome {
                inserted += 1;
            }
            let report = mesh.check();
            assert!(report.is_ok(), "{clear_a_constraint} {i}: {report:?}");
        }
        assert!(inserted > 50, "{inserted}");
        // And flips: an edge split legalizes round the new vertex.
        let constrained: Vec<_> = mesh
            .edges()
            .filter(|&e| mesh.is_constrained(e).unwrap() && mesh.twin(e).unwrap().is_some())
            .take(10)
            .collect();
        let mut splits = 0;
        for e in constrained {
            let Ok([a, b]) = mesh.edge_vertices(e) else {
                continue;
            };
            let (pa, pb) = (mesh.position(a).unwrap(), mesh.position(b).unwrap());
            let before = mesh.clone();
            match mesh.split_edge(a, b, (pa + pb) * 0.5, &mut scratch) {
                Ok(_) => splits += 1,
                // Another constraint in the way: refused, nothing changed.
                Err(MeshError::BadReplacement(_)) => assert_eq!(mesh, before),
                Err(other) => panic!("{other:?}"),
            }
            assert!(mesh.check().is_ok());
        }
        assert!(splits > 3, "{splits}");
    }
}

#[test]
fn a_hull_split_inside_the_hull_is_refused_and_outside_it_is_taken() {
    let mut mesh = square_with_diagonal_constraint();
    let (a, b) = (mesh.vertex(0).unwrap(), mesh.vertex(1).unwrap());
    let before = mesh.clone();
    let mut scratch = SteinerScratch::default();
    // (2, tiny) is inside: the hull would be reflex there.
    let inside = mesh.split_edge(a, b, DVec2::new(2.0, 1e-12), &mut scratch);
    assert_eq!(
        inside,
        Err(MeshError::BadReplacement(Refusal::HullNotConvex))
    );
    assert_eq!(mesh, before);
    let v = mesh
        .split_edge(a, b, DVec2::new(2.0, -1e-12), &mut scratch)
        .unwrap();
    assert!(mesh.check().is_ok());
    assert!(mesh.is_hull_vertex(v).unwrap());
    // Ends are not split points.
    let at_end = mesh.split_edge(a, v, DVec2::ZERO, &mut scratch);
    assert!(matches!(at_end, Err(MeshError::DuplicateVertex { .. })));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Random Steiner points from random triangles of a random constrained
    /// mesh, and random splits of its constraints a few ulps off their
    /// line: every outcome is a valid, constrained Delaunay mesh, and every
    /// refusal changes nothing.
    #[test]
    fn random_steiner_points_and_splits_keep_the_mesh_valid(
        points in proptest::collection::vec((0.0f64..1.0, 0.0f64..1.0), 8..40),
        targets in proptest::collection::vec((0.0f64..1.0, 0.0f64..1.0, 0usize..1000, -3i32..=3), 1..30)
    ) {
        let pts: Vec<DVec2> = points.iter().map(|&(x, y)| DVec2::new(x, y)).collect();
        let Ok(built) = Mesh::delaunay(&pts) else { return Ok(()) };
        let mut mesh = built.mesh;
        prop_assume!(mesh.triangle_count() > 0);
        // Constrain every third edge: still constrained Delaunay.
        let edges: Vec<_> = mesh.edges().collect();
        for (i, e) in edges.into_iter().enumerate() {
            if i % 3 == 0 {
                let [a, b] = mesh.edge_vertices(e).unwrap();
                mesh.set_constrained(a, b, true).unwrap();
            }
        }
        let mut scratch = SteinerScratch::default();
        for (x, y, pick, ulps) in targets {
            let before = mesh.clone();
            let triangles: Vec<_> = mesh.triangles().collect();
            let start = triangles[pick % triangles.len()];
            let p = DVec2::new(x, y);
            match mesh.insert_steiner(p, start, &mut never, &mut scratch) {
                Ok(SteinerOutcome::Inserted(v)) => prop_assert_eq!(mesh.position(v).unwrap(), p),
                Ok(_) | Err(_) => prop_assert_eq!(&mesh, &before),
            }
            let constrained: Vec<_> = mesh.edges().filter(|&e| mesh.is_constrained(e).unwrap()).collect();
            if let Some(&e) = constrained.get(pick % constrained.len().max(1)) {
                let [a, b] = mesh.edge_vertices(e).unwrap();
                let (pa, pb) = (mesh.position(a).unwrap(), mesh.position(b).unwrap());
                let m = (pa + pb) * 0.5;
                let nudged = DVec2::new(m.x, f64::from_bits((m.y.to_bits() as i64 + i64::from(ulps)) as u64));
                let before = mesh.clone();
                if mesh.split_edge(a, b, nudged, &mut scratch).is_err() {
                    prop_assert_eq!(&mesh, &before);
                }
            }
            let report = mesh.check();
            prop_assert!(report.is_ok(), "{:?}", report);
            prop_assert!(mesh.is_delaunay());
        }
    }
}
