//! Vertex insertion and deletion: every case, both forms, each ending in the
//! full check; failed updates leave the mesh exactly as it was.

use petal_mesh::{Mesh, MeshError, VertexId};
use petal_predicates::DVec2;
use petal_update::{Mode, Update, UpdateError};
use proptest::prelude::*;

fn pts(v: &[(f64, f64)]) -> Vec<DVec2> {
    v.iter().map(|&(x, y)| DVec2::new(x, y)).collect()
}

fn checked(mesh: &Mesh) {
    if let Err(report) = mesh.check() {
        panic!("{report}\n{}", mesh.canonical_text());
    }
}

fn square() -> Mesh {
    Mesh::delaunay(&pts(&[(0., 0.), (4., 0.), (4., 4.), (0., 4.)]))
        .unwrap()
        .mesh
}

/// The Delaunay mesh of the same points, built from scratch, as text.
fn fresh_text(mesh: &Mesh) -> String {
    let points: Vec<DVec2> = mesh.vertices().map(|v| mesh.position(v).unwrap()).collect();
    let rebuilt = Mesh::delaunay(&points).unwrap().mesh;
    // Compare by coordinates: vertex numbering differs after deletions.
    let mut a = triangles_by_point(&rebuilt);
    a.sort();
    let mut out = String::new();
    for t in a {
        out.push_str(&format!("{t:?}\n"));
    }
    out
}

fn triangles_by_point(mesh: &Mesh) -> Vec<[(u64, u64); 3]> {
    let key = |p: DVec2| (p.x.to_bits(), p.y.to_bits());
    mesh.triangles()
        .map(|t| {
            let mut c = mesh.triangle_points(t).unwrap().map(key);
            let m = (0..3).min_by_key(|&i| c[i]).unwrap();
            c.rotate_left(m);
            c
        })
        .collect()
}

fn same_triangulation(a: &Mesh, text: &str) -> bool {
    let mut t = triangles_by_point(a);
    t.sort();
    let mine: String = t.iter().map(|t| format!("{t:?}\n")).collect();
    mine == text
}

#[test]
fn insert_inside_on_edge_and_outside() {
    let mut m = square();
    let inside = m.insert_vertex(DVec2::new(1.0, 2.0), Mode::Any).unwrap();
    checked(&m);
    assert_eq!(m.triangle_count(), 4);
    assert_eq!(m.degree(inside).unwrap(), 3);
    // On an interior edge (from the new vertex to a corner) and on a hull edge.
    let on_edge = m.insert_vertex(DVec2::new(0.5, 1.0), Mode::Any).unwrap();
    checked(&m);
    assert_eq!(m.degree(on_edge).unwrap(), 4);
    let on_hull = m.insert_vertex(DVec2::new(2.0, 0.0), Mode::Any).unwrap();
    checked(&m);
    assert!(m.is_hull_vertex(on_hull).unwrap());
    assert_eq!(m.degree(on_hull).unwrap(), 3);
    // Outside, seeing one hull edge, then two, then on a hull line's extension.
    m.insert_vertex(DVec2::new(6.0, 2.0), Mode::Any).unwrap();
    checked(&m);
    m.insert_vertex(DVec2::new(-3.0, -3.0), Mode::Any).unwrap();
    checked(&m);
    m.insert_vertex(DVec2::new(8.0, 4.0), Mode::Any).unwrap();
    checked(&m);
    assert!(!m.is_delaunay());
    assert_eq!(m.vertex_count(), 10);
}

#[test]
fn insert_on_a_vertex_changes_nothing() {
    let mut m = square();
    m.insert_vertex(DVec2::new(1.0, 1.0), Mode::Any).unwrap();
    let before = m.clone();
    let err = m
        .insert_vertex(DVec2::new(1.0, 1.0), Mode::Any)
        .unwrap_err();
    assert!(matches!(
        err,
        UpdateError::Mesh(MeshError::DuplicateVertex { existing, .. }) if existing.index() == 4
    ));
    assert_eq!(m, before);
    let err = m
        .insert_vertex(DVec2::new(f64::NAN, 1.0), Mode::Any)
        .unwrap_err();
    assert!(matches!(err, UpdateError::Mesh(MeshError::BadPoint(_))));
    assert_eq!(m, before);
    // A Delaunay update on a mesh that is no longer Delaunay is refused.
    let err = m
        .insert_vertex(DVec2::new(3.0, 3.0), Mode::Delaunay)
        .unwrap_err();
    assert_eq!(err, UpdateError::Mesh(MeshError::NotDelaunay));
    assert_eq!(m, before);
}

#[test]
fn delete_interior_and_hull_vertices() {
    // A hexagon around a centre, with a vertex in a pocket of the hull.
    let p = pts(&[
        (0., 0.),
        (4., -1.),
        (8., 0.),
        (9., 4.),
        (4., 9.),
        (-1., 4.),
        (4., 4.),
        (4., -0.5),
    ]);
    let mut m = Mesh::delaunay(&p).unwrap().mesh;
    let centre = m.vertex(6).unwrap();
    m.delete_vertex(centre, Mode::Any).unwrap();
    checked(&m);
    assert!(m.position(centre).is_err());
    assert_eq!(
        m.delete_vertex(centre, Mode::Any),
        Err(UpdateError::Mesh(MeshError::StaleVertex { vertex: centre }))
    );
    // The hull vertex (4, -1): (4, -0.5) comes out of its pocket onto the hull.
    let bottom = m.vertex(1).unwrap();
    m.delete_vertex(bottom, Mode::Any).unwrap();
    checked(&m);
    let hull: Vec<usize> = m.hull().iter().map(|v| v.index()).collect();
    assert!(hull.contains(&7), "{hull:?}");
    // Down to three vertices, then to a chain, then to nothing.
    while m.vertex_count() > 0 {
        let v = m.vertices().next().unwrap();
        m.delete_vertex(v, Mode::Any).unwrap();
        checked(&m);
    }
    assert_eq!(m.triangle_count(), 0);
}

#[test]
fn deleting_the_apex_of_a_fan_leaves_the_chain() {
    let p = pts(&[(0., 0.), (1., 0.), (2., 0.), (3., 0.), (1.5, 2.)]);
    let mut m = Mesh::delaunay(&p).unwrap().mesh;
    m.delete_vertex(m.vertex(4).unwrap(), Mode::Any).unwrap();
    checked(&m);
    assert_eq!(m.triangle_count(), 0);
    assert_eq!(m.hull().len(), 4);
    // And back: a point off the line makes the fan again.
    m.insert_vertex(DVec2::new(1.0, -1.0), Mode::Any).unwrap();
    checked(&m);
    assert_eq!(m.triangle_count(), 3);
}

#[test]
fn delaunay_deletion_matches_a_fresh_build() {
    let mut r = 7u64;
    let mut rnd = || {
        r ^= r << 13;
        r ^= r >> 7;
        r ^= r << 17;
        (r >> 11) as f64 / (1u64 << 53) as f64
    };
    let p: Vec<DVec2> = (0..300).map(|_| DVec2::new(rnd(), rnd())).collect();
    let mut m = Mesh::delaunay(&p).unwrap().mesh;
    for i in (0..300).step_by(3) {
        m.delete_vertex(m.vertex(i).unwrap(), Mode::Delaunay)
            .unwrap();
        checked(&m);
        assert!(m.is_delaunay());
    }
    let text = fresh_text(&m);
    assert!(same_triangulation(&m, &text));
}

/// Point sets with degeneracies: grid points (cocircular squares), a
/// collinear run, and random points.
fn point_set() -> impl Strategy<Value = Vec<DVec2>> {
    prop_oneof![
        proptest::collection::vec((0i32..6, 0i32..6), 3..30).prop_map(|v| v
            .iter()
            .map(|&(x, y)| DVec2::new(x.into(), y.into()))
            .collect()),
        proptest::collection::vec((-1.0f64..1.0, -1.0f64..1.0), 3..40)
            .prop_map(|v| v.iter().map(|&(x, y)| DVec2::new(x, y)).collect()),
        (2usize..12).prop_map(|n| (0..n)
            .map(|i| DVec2::new(i as f64, 2.0 * i as f64))
            .collect()),
    ]
}

#[derive(Clone, Debug)]
enum Op {
    Insert(i32, i32),
    Delete(usize),
}

fn ops() -> impl Strategy<Value = Vec<Op>> {
    proptest::collection::vec(
        prop_oneof![
            (-2i32..8, -2i32..8).prop_map(|(x, y)| Op::Insert(x, y)),
            (0usize..1000).prop_map(Op::Delete),
        ],
        1..60,
    )
}

fn run(points: Vec<DVec2>, ops: Vec<Op>, mode: Mode) -> Result<(), TestCaseError> {
    let mut m = Mesh::delaunay(&points).unwrap().mesh;
    for op in ops {
        let before = m.clone();
        let result = match op {
            Op::Insert(x, y) => m
                .insert_vertex(DVec2::new(x.into(), y.into()), mode)
                .map(|_| ()),
            Op::Delete(k) => {
                let live: Vec<VertexId> = m.vertices().collect();
                if live.is_empty() {
                    continue;
                }
                m.delete_vertex(live[k % live.len()], mode)
            }
        };
        match result {
            Ok(()) => {
                prop_assert!(m.check().is_ok(), "{}", m.check().unwrap_err());
                if mode == Mode::Delaunay {
                    prop_assert!(m.is_delaunay());
                }
            }
            Err(UpdateError::Mesh(MeshError::DuplicateVertex { .. })) => {
                prop_assert_eq!(&m, &before);
            }
            Err(e) => prop_assert!(false, "{e}"),
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Random points (no four cocircular, almost surely): after every
    /// Delaunay update the mesh is the Delaunay triangulation a fresh build
    /// of the same points gives.
    #[test]
    fn delaunay_updates_equal_fresh_builds(
        points in proptest::collection::vec((-1.0f64..1.0, -1.0f64..1.0), 3..40),
        ops in proptest::collection::vec(prop_oneof![
            (-1.5f64..1.5, -1.5f64..1.5).prop_map(|(x, y)| (Some(DVec2::new(x, y)), 0)),
            (0usize..1000).prop_map(|k| (None, k)),
        ], 1..40)
    ) {
        let p: Vec<DVec2> = points.iter().map(|&(x, y)| DVec2::new(x, y)).collect();
        let mut m = Mesh::delaunay(&p).unwrap().mesh;
        for (insert, k) in ops {
            match insert {
                Some(q) => { m.insert_vertex(q, Mode::Delaunay).unwrap(); }
                None => {
                    let live: Vec<VertexId> = m.vertices().collect();
                    if live.is_empty() {
                        continue;
                    }
                    m.delete_vertex(live[k % live.len()], Mode::Delaunay).unwrap();
                }
            }
            prop_assert!(m.check().is_ok());
            if m.triangle_count() > 0 {
                prop_assert!(same_triangulation(&m, &fresh_text(&m)));
            }
        }
    }

    #[test]
    fn random_vertex_updates_any(points in point_set(), ops in ops()) {
        run(points, ops, Mode::Any)?;
    }

    #[test]
    fn random_vertex_updates_delaunay(points in point_set(), ops in ops()) {
        run(points, ops, Mode::Delaunay)?;
    }
}

/// Enough vertices for the mesh's grid of insertion hints (built from 512
/// vertices, rebuilt at each doubling) to be used, with deletions leaving
/// stale entries in it: the result is still the Delaunay triangulation.
#[test]
fn many_updates_through_the_hint_grid() {
    let mut r = 99u64;
    let mut rnd = || {
        r ^= r << 13;
        r ^= r >> 7;
        r ^= r << 17;
        (r >> 11) as f64 / (1u64 << 53) as f64
    };
    for mode in [Mode::Delaunay, Mode::Any] {
        let mut m = Mesh::new();
        let mut live = Vec::new();
        for step in 0..4000 {
            let p = DVec2::new(rnd() * 3.0 - 1.0, rnd());
            live.push(m.insert_vertex(p, mode).unwrap());
            if step % 3 == 2 {
                let k = (rnd() * live.len() as f64) as usize;
                let v = live.swap_remove(k);
                m.delete_vertex(v, mode).unwrap();
            }
        }
        checked(&m);
        if mode == Mode::Delaunay {
            assert!(same_triangulation(&m, &fresh_text(&m)));
        }
        assert_eq!(m.vertex_count(), live.len());
    }
}

/// The centre of a big fan (degree 2000) and a constraint across a dense
/// mesh both go to the general methods; both stay correct.
#[test]
fn high_degree_vertices_and_long_constraints() {
    let n = 2000;
    let mut p: Vec<DVec2> = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            DVec2::new(a.cos(), a.sin() * 0.7)
        })
        .collect();
    p.push(DVec2::new(0.01, 0.02));
    let mut m = Mesh::delaunay(&p).unwrap().mesh;
    let centre = m.vertex(n).unwrap();
    assert!(m.degree(centre).unwrap() > 1000);
    m.delete_vertex(centre, Mode::Delaunay).unwrap();
    checked(&m);
    assert!(m.is_delaunay());
    // A constraint across a 60 x 60 grid, crossing about 100 edges.
    let g: Vec<DVec2> = (0..3600)
        .map(|i| DVec2::new(f64::from(i % 60), f64::from(i / 60) * 1.01))
        .collect();
    let mut m = Mesh::delaunay(&g).unwrap().mesh;
    let (a, b) = (m.vertex(0).unwrap(), m.vertex(3599 - 30).unwrap());
    m.insert_edge(a, b, Mode::Delaunay).unwrap();
    checked(&m);
    assert!(m.is_delaunay());
}
