//! Regression fixtures: each test is named after the defect it found, and
//! says where it came from (issue 14's examples, or `cargo xtask fuzz`).
//!
//! The oracle here shares no code with the engine's `check`: constrained
//! edges are read off the triangles one by one, and orientation comes from
//! `robust` directly.

use petal_mesh::{Mesh, VertexId};
use petal_predicates::DVec2;
use petal_update::pslg::{build_pslg, Crossings, Pslg, PslgOptions, Segment};
use petal_update::{Mode, Update};

fn p(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

/// Every finite triangle strictly counter-clockwise by `robust`, and the
/// constrained edges (as sorted point pairs, read off the triangles) exactly
/// `expected`.
fn oracle(mesh: &Mesh, expected: &[(DVec2, DVec2)]) {
    assert!(mesh.check().is_ok(), "{}", mesh.check().unwrap_err());
    let key = |a: DVec2, b: DVec2| {
        let (a, b) = ((a.x, a.y), (b.x, b.y));
        if a < b {
            (a, b)
        } else {
            (b, a)
        }
    };
    let mut found = Vec::new();
    for t in mesh.triangles() {
        let [a, b, c] = mesh.triangle_points(t).unwrap();
        let det = robust::orient2d(
            robust::Coord { x: a.x, y: a.y },
            robust::Coord { x: b.x, y: b.y },
            robust::Coord { x: c.x, y: c.y },
        );
        assert!(det > 0.0, "triangle {a} {b} {c} is not counter-clockwise");
        for k in 0..3 {
            let e = mesh.edge_of(t, k).unwrap();
            if mesh.is_constrained(e) {
                let [u, v] = mesh.edge_vertices(e).unwrap();
                found.push(key(mesh.position(u), mesh.position(v)));
            }
        }
    }
    found.sort_by(|x, y| x.partial_cmp(y).unwrap());
    found.dedup();
    let mut want: Vec<_> = expected.iter().map(|&(a, b)| key(a, b)).collect();
    want.sort_by(|x, y| x.partial_cmp(y).unwrap());
    want.dedup();
    assert_eq!(found, want, "constrained edges");
}

fn handles(mesh: &Mesh, pairs: &[(DVec2, DVec2)]) -> Vec<(VertexId, VertexId)> {
    let at = |q: DVec2| {
        mesh.vertices()
            .find(|&v| mesh.position(v) == q)
            .expect("a vertex at the point")
    };
    pairs.iter().map(|&(a, b)| (at(a), at(b))).collect()
}

// ---- 1.1: stale handles after compact ---------------------------------

#[test]
fn stale_handle_after_compact_does_not_name_a_later_vertex() {
    let pts = [p(0.0, 0.0), p(1.0, 0.0), p(0.0, 1.0), p(1.0, 1.0)];
    for mode in [Mode::Any, Mode::Delaunay] {
        let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
        let kept = mesh.vertex(3).unwrap();
        mesh.delete_vertex(mesh.vertex(0).unwrap(), mode).unwrap();
        mesh.compact();
        let new = mesh.insert_vertex(p(5.0, 5.0), mode).unwrap();
        assert!(
            mesh.try_position(kept).is_err(),
            "{mode:?}: the old handle names {new:?}"
        );
        assert!(mesh.validate_vertex(kept).is_err());
        oracle(&mesh, &[]);
    }
}

#[test]
fn generations_never_repeat_over_many_compactions_and_reuses() {
    let pts = [p(0.0, 0.0), p(4.0, 0.0), p(0.0, 4.0), p(4.0, 4.0)];
    let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    let mut issued: Vec<VertexId> = mesh.vertices().collect();
    for round in 0..40 {
        let q = p(
            0.5 + round as f64 * 0.08,
            0.3 + (round * 7 % 11) as f64 * 0.3,
        );
        let v = mesh.insert_vertex(q, Mode::Delaunay).unwrap();
        issued.push(v);
        if round % 3 == 0 {
            mesh.delete_vertex(v, Mode::Delaunay).unwrap();
        }
        if round % 4 == 0 {
            issued.extend(mesh.compact().into_iter().flatten());
        }
        // Every handle ever issued either names the live vertex it named or
        // is stale: no two issued handles that are valid now share a slot.
        let mut live: Vec<usize> = issued
            .iter()
            .filter(|&&h| mesh.validate_vertex(h).is_ok())
            .map(|h| h.index())
            .collect();
        let n = live.len();
        live.sort_unstable();
        live.dedup();
        assert_eq!(
            live.len(),
            n,
            "round {round}: two valid handles name one slot"
        );
        assert_eq!(n, mesh.vertex_count());
    }
    oracle(&mesh, &[]);
}

// ---- 1.2: a dangling constraint inside a crossed region ---------------

/// The segment (0.25,0.25)-(9.1875,22.0625) passes above (1,2), the free
/// end of the constraint (1,1)-(1,2): both triangles of the constraint are
/// crossed but the constraint is not, and one side of the segment visits
/// (1,1) twice.
const WRAPPED: [(f64, f64); 4] = [(0.0, 1.0), (0.25, 0.25), (2.0, 5.0), (9.1875, 22.0625)];

fn wrapped_mesh() -> Mesh {
    let pts: Vec<DVec2> = WRAPPED.iter().map(|&(x, y)| p(x, y)).collect();
    let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    mesh.insert_closed_edge(p(1.0, 1.0), p(1.0, 2.0), Mode::Delaunay)
        .unwrap();
    mesh
}

const DANGLING: (DVec2, DVec2) = (DVec2::new(1.0, 1.0), DVec2::new(1.0, 2.0));
const WRAPPING: (DVec2, DVec2) = (DVec2::new(0.25, 0.25), DVec2::new(9.1875, 22.0625));

#[test]
fn dangling_constraint_keeps_its_flag_under_insert_edge() {
    for mode in [Mode::Delaunay, Mode::Any] {
        let mut mesh = wrapped_mesh();
        let (a, b) = (mesh.vertex(1).unwrap(), mesh.vertex(3).unwrap());
        mesh.insert_edge(a, b, mode).unwrap();
        let expected: &[_] = match mode {
            Mode::Delaunay => &[DANGLING, WRAPPING],
            Mode::Any => &[DANGLING],
        };
        oracle(&mesh, expected);
        let ids = handles(&mesh, expected);
        assert!(mesh.check_constraints(&ids).is_ok());
    }
}

#[test]
fn dangling_constraint_keeps_its_flag_under_insert_closed_edge() {
    // The far end of the wrapping segment is new: the closed form inserts it.
    let pts: Vec<DVec2> = WRAPPED[..3].iter().map(|&(x, y)| p(x, y)).collect();
    let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    mesh.insert_closed_edge(DANGLING.0, DANGLING.1, Mode::Delaunay)
        .unwrap();
    mesh.insert_closed_edge(WRAPPING.0, WRAPPING.1, Mode::Delaunay)
        .unwrap();
    oracle(&mesh, &[DANGLING, WRAPPING]);
}

#[test]
fn dangling_constraint_keeps_its_flag_under_splitting_insertion() {
    let mut mesh = wrapped_mesh();
    let (a, b) = (mesh.vertex(1).unwrap(), mesh.vertex(3).unwrap());
    let added = mesh.insert_edge_splitting_crossings(a, b).unwrap();
    assert!(added.is_empty());
    oracle(&mesh, &[DANGLING, WRAPPING]);
}

#[test]
fn dangling_constraint_keeps_its_flag_in_build_pslg() {
    let mut points: Vec<DVec2> = WRAPPED.iter().map(|&(x, y)| p(x, y)).collect();
    points.extend([DANGLING.0, DANGLING.1]);
    for order in [[(4, 5), (1, 3)], [(1, 3), (4, 5)]] {
        for crossings in [Crossings::Refuse, Crossings::Split] {
            let graph = Pslg {
                points: points.clone(),
                segments: order
                    .iter()
                    .map(|&(a, b)| Segment { a, b, marker: 2 })
                    .collect(),
                ..Pslg::default()
            };
            let opts = PslgOptions {
                crossings,
                keep_convex_hull: true,
                ..PslgOptions::default()
            };
            let built = build_pslg(&graph, opts).unwrap();
            let listed: Vec<(VertexId, VertexId)> =
                built.segments.iter().map(|&(a, b, _)| (a, b)).collect();
            assert!(built.mesh.check_constraints(&listed).is_ok());
            let hull: Vec<(DVec2, DVec2)> = built
                .segments
                .iter()
                .filter(|s| s.2 == 1)
                .map(|&(a, b, _)| (built.mesh.position(a), built.mesh.position(b)))
                .collect();
            let mut expected = vec![DANGLING, WRAPPING];
            expected.extend(hull);
            oracle(&built.mesh, &expected);
        }
    }
}

// ---- 1.4: atomicity of compound updates -------------------------------

/// The crossing of (-1,0)-(1,0) with (-2e-43,-1)-(2.12e-43,1) is at
/// x = 6e-45, below the range the exact predicates accept: the split
/// vertex is refused after the crossed constraint was taken out.
#[test]
fn failed_crossing_split_leaves_the_mesh_unchanged() {
    let pts = [
        p(-1.0, 0.0),
        p(1.0, 0.0),
        p(-2e-43, -1.0),
        p(2.12e-43, 1.0),
        p(0.0, 3.0),
        p(0.5, -3.0),
    ];
    let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    let v = |i| mesh.vertex(i).unwrap();
    let (a, b, c, d) = (v(0), v(1), v(2), v(3));
    mesh.insert_edge(a, b, Mode::Delaunay).unwrap();
    let before = mesh.clone();
    let err = mesh.insert_edge_splitting_crossings(c, d).unwrap_err();
    assert_eq!(mesh, before, "changed by a failed update: {err}");
    oracle(&mesh, &[(pts[0], pts[1])]);
}

/// Every compound update that fails leaves the mesh `==` what it was:
/// closed edges into a constraint, splitting insertions, closed deletions.
#[test]
fn failed_compound_updates_leave_the_mesh_unchanged() {
    let pts: Vec<DVec2> = (0..36)
        .map(|i| p((i % 6) as f64, (i / 6) as f64 + 0.1 * ((i * 7 % 5) as f64)))
        .collect();
    let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    let v = |m: &Mesh, i| m.vertex(i).unwrap();
    let (a, b) = (v(&mesh, 0), v(&mesh, 35));
    mesh.insert_edge(a, b, Mode::Delaunay).unwrap();
    let expected = mesh.clone();
    // A closed edge across the constraint: refused, nothing inserted.
    let err = mesh
        .insert_closed_edge(p(4.5, 0.2), p(0.5, 5.2), Mode::Delaunay)
        .unwrap_err();
    assert_eq!(mesh, expected, "{err}");
    // An open edge across it in both forms.
    for mode in [Mode::Any, Mode::Delaunay] {
        let err = mesh
            .insert_edge(v(&mesh, 5), v(&mesh, 30), mode)
            .unwrap_err();
        assert_eq!(mesh, expected, "{err}");
    }
    // Deleting a closed edge whose endpoint has another constraint.
    let neighbour = mesh.vertex_neighbors(a).unwrap()[0];
    if mesh.find_edge(a, neighbour).is_some() {
        let err = mesh
            .delete_closed_edge(a, neighbour, Mode::Delaunay)
            .unwrap_err();
        assert_eq!(mesh, expected, "{err}");
    }
    oracle(&mesh, &[(pts[0], pts[35])]);
}
