//! Edge insertion: the edge exists afterwards, vertices on it split it, the
//! Delaunay form gives constrained Delaunay meshes, refusals change nothing.

use petal_mesh::edit::Edit;
use petal_mesh::{Mesh, MeshError, VertexId};
use petal_predicates::DVec2;
use petal_update::{Mode, Update, UpdateError};
use proptest::prelude::*;

fn checked(mesh: &Mesh) {
    if let Err(report) = mesh.check() {
        panic!("{report}\n{}", mesh.canonical_text());
    }
}

fn grid(side: i32) -> Mesh {
    let p: Vec<DVec2> = (0..side * side)
        .map(|i| DVec2::new((i % side).into(), (i / side).into()))
        .collect();
    Mesh::delaunay(&p).unwrap().mesh
}

fn at(mesh: &Mesh, x: f64, y: f64) -> VertexId {
    mesh.vertices()
        .find(|&v| mesh.position(v).unwrap() == DVec2::new(x, y))
        .unwrap()
}

/// A repeatable stream of numbers in [0, 1) (xorshift).
fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut r = seed;
    move || {
        r ^= r << 13;
        r ^= r >> 7;
        r ^= r << 17;
        (r >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn an_edge_across_a_random_mesh() {
    let mut rnd = uniform(3);
    let p: Vec<DVec2> = (0..200).map(|_| DVec2::new(rnd(), rnd())).collect();
    for mode in [Mode::Any, Mode::Delaunay] {
        let mut m = Mesh::delaunay(&p).unwrap().mesh;
        let (a, b) = (m.vertex(0).unwrap(), m.vertex(1).unwrap());
        m.insert_edge(a, b, mode).unwrap();
        checked(&m);
        let e = m.find_edge(a, b).expect("the edge is there");
        assert_eq!(
            m.is_constrained(e.unwrap()).unwrap(),
            mode == Mode::Delaunay
        );
        assert_eq!(m.is_delaunay(), mode == Mode::Delaunay);
    }
}

/// Long constraints across a dense mesh: each crosses many triangles
/// (long boundaries take the insertion's hashed boundary lookup).
#[test]
fn long_constraints_across_a_dense_mesh() {
    let mut rnd = uniform(11);
    let p: Vec<DVec2> = (0..3000).map(|_| DVec2::new(rnd(), rnd())).collect();
    let mut m = Mesh::delaunay(&p).unwrap().mesh;
    let (mut inserted, mut most_crossed) = (0, 0);
    for _ in 0..60 {
        let (i, j) = ((rnd() * 3000.0) as usize, (rnd() * 3000.0) as usize);
        let (a, b) = (m.vertex(i).unwrap(), m.vertex(j).unwrap());
        let Ok(pieces) = m.segment_walk(a, b) else {
            continue; // crosses a constraint already in
        };
        let crossed = pieces.iter().map(|p| p.crossed.len()).max().unwrap_or(0);
        let before = m.clone();
        match m.insert_edge(a, b, Mode::Delaunay) {
            Ok(()) => {
                checked(&m);
                assert!(m.is_delaunay());
                inserted += 1;
                most_crossed = most_crossed.max(crossed);
            }
            Err(UpdateError::Mesh(MeshError::CrossesConstraint { .. }))
            | Err(UpdateError::SameVertex { .. }) => {
                assert_eq!(m, before);
            }
            Err(e) => panic!("{e}"),
        }
    }
    assert!(inserted >= 10, "{inserted}");
    assert!(most_crossed > 40, "{most_crossed}");
}

#[test]
fn vertices_on_the_edge_split_it() {
    for mode in [Mode::Any, Mode::Delaunay] {
        let mut m = grid(5);
        let (a, b) = (at(&m, 0.0, 0.0), at(&m, 4.0, 4.0));
        m.insert_edge(a, b, mode).unwrap();
        checked(&m);
        for k in 0..4 {
            let (x, y) = (k as f64, (k + 1) as f64);
            let (u, v) = (at(&m, x, x), at(&m, y, y));
            assert!(m.find_edge(u, v).unwrap().is_some(), "{x} -> {y}");
        }
        // A knight's move crosses edges but no vertex.
        let (c, d) = (at(&m, 0.0, 4.0), at(&m, 2.0, 3.0));
        m.insert_edge(c, d, mode).unwrap();
        checked(&m);
        assert!(m.find_edge(c, d).unwrap().is_some());
    }
}

#[test]
fn refusals_change_nothing() {
    let mut m = grid(4);
    let (a, b) = (at(&m, 0.0, 0.0), at(&m, 3.0, 3.0));
    m.insert_edge(a, b, Mode::Delaunay).unwrap();
    checked(&m);
    let before = m.clone();
    let (c, d) = (at(&m, 0.0, 3.0), at(&m, 3.0, 0.0));
    let err = m.insert_edge(c, d, Mode::Delaunay).unwrap_err();
    assert!(
        matches!(err, UpdateError::Mesh(MeshError::CrossesConstraint { .. })),
        "{err}"
    );
    assert_eq!(m, before);
    let err = m.insert_edge(c, d, Mode::Any).unwrap_err();
    assert!(matches!(
        err,
        UpdateError::Mesh(MeshError::CrossesConstraint { .. })
    ));
    assert_eq!(m, before);
    assert_eq!(
        m.insert_edge(c, c, Mode::Any),
        Err(UpdateError::SameVertex { vertex: c })
    );
    m.delete_vertex(at(&m, 1.0, 2.0), Mode::Any).unwrap();
    let before = m.clone();
    assert_eq!(
        m.insert_edge(c, d, Mode::Delaunay),
        Err(UpdateError::Mesh(MeshError::NotDelaunay))
    );
    assert_eq!(m, before);
}

fn point_set() -> impl Strategy<Value = Vec<DVec2>> {
    prop_oneof![
        proptest::collection::vec((0i32..7, 0i32..7), 4..40).prop_map(|v| v
            .iter()
            .map(|&(x, y)| DVec2::new(x.into(), y.into()))
            .collect()),
        proptest::collection::vec((-1.0f64..1.0, -1.0f64..1.0), 4..60)
            .prop_map(|v| v.iter().map(|&(x, y)| DVec2::new(x, y)).collect()),
    ]
}

fn run(points: Vec<DVec2>, pairs: Vec<(usize, usize)>, mode: Mode) -> Result<(), TestCaseError> {
    let mut m = Mesh::delaunay(&points).unwrap().mesh;
    if m.triangle_count() == 0 {
        return Ok(());
    }
    let live: Vec<VertexId> = m.vertices().collect();
    for (i, j) in pairs {
        let (a, b) = (live[i % live.len()], live[j % live.len()]);
        let before = m.clone();
        match m.insert_edge(a, b, mode) {
            Ok(()) => {
                prop_assert!(m.check().is_ok(), "{}", m.check().unwrap_err());
                if a != b {
                    // The segment's first piece starts at a.
                    prop_assert!(m.vertex_neighbors(a).unwrap().len() >= 2);
                }
                if mode == Mode::Delaunay {
                    prop_assert!(m.is_delaunay());
                }
            }
            Err(UpdateError::Mesh(MeshError::CrossesConstraint { .. }))
            | Err(UpdateError::SameVertex { .. }) => {
                prop_assert_eq!(&m, &before);
            }
            Err(e) => prop_assert!(false, "{e}"),
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn random_edges_any(points in point_set(), pairs in proptest::collection::vec((0usize..100, 0usize..100), 1..25)) {
        run(points, pairs, Mode::Any)?;
    }

    #[test]
    fn random_constraints_delaunay(points in point_set(), pairs in proptest::collection::vec((0usize..100, 0usize..100), 1..25)) {
        run(points, pairs, Mode::Delaunay)?;
    }
}

#[test]
fn closed_edges_in_and_out() {
    for mode in [Mode::Any, Mode::Delaunay] {
        let mut m = grid(5);
        // Both ends new, one inside and one outside the hull.
        let (a, b) = m
            .insert_closed_edge(DVec2::new(0.5, 0.25), DVec2::new(6.0, 3.5), mode)
            .unwrap();
        checked(&m);
        assert!(m.find_edge(a, b).unwrap().is_some());
        // One end an existing vertex.
        let (c, d) = m
            .insert_closed_edge(DVec2::new(2.0, 2.0), DVec2::new(1.0, 3.5), mode)
            .unwrap();
        checked(&m);
        assert_eq!(m.position(c).unwrap(), DVec2::new(2.0, 2.0));
        assert!(m.find_edge(c, d).unwrap().is_some());
        // A crossing constraint is refused before anything changes.
        if mode == Mode::Delaunay {
            let before = m.clone();
            let err = m
                .insert_closed_edge(DVec2::new(1.5, -1.0), DVec2::new(1.5, 3.0), mode)
                .unwrap_err();
            assert!(
                matches!(err, UpdateError::Mesh(MeshError::CrossesConstraint { .. })),
                "{err}"
            );
            assert_eq!(m, before);
            // From outside the hull, through a constraint: refused too.
            let err = m
                .insert_closed_edge(DVec2::new(1.0, -3.0), DVec2::new(0.6, 1.0), mode)
                .unwrap_err();
            assert!(
                matches!(err, UpdateError::Mesh(MeshError::CrossesConstraint { .. })),
                "{err}"
            );
            assert_eq!(m, before);
        }
        // Delete a closed edge: both ends go.
        let n = m.vertex_count();
        let (u, w) = (at(&m, 4.0, 4.0), at(&m, 3.0, 4.0));
        m.delete_closed_edge(u, w, mode).unwrap();
        checked(&m);
        assert_eq!(m.vertex_count(), n - 2);
        // The constrained closed edge goes with its constraint.
        if mode == Mode::Delaunay {
            m.delete_closed_edge(c, d, mode).unwrap();
            checked(&m);
            // a is in the other constraint; c-d's deletion left it alone.
            let before = m.clone();
            let (x, y) = (at(&m, 0.0, 0.0), at(&m, 1.0, 0.0));
            let far = m.find_edge(a, x).unwrap().map(|_| x).unwrap_or(y);
            let err = m.delete_closed_edge(a, far, mode);
            assert!(
                matches!(
                    err,
                    Err(UpdateError::VertexInConstraint { .. })
                        | Err(UpdateError::Mesh(MeshError::NoSuchEdge { .. }))
                ),
                "{err:?}"
            );
            assert_eq!(m, before);
        }
    }
}

#[test]
fn closed_edges_by_the_steiner_method() {
    let mut rnd = uniform(5);
    let mut used = 0;
    let mut tried = 0;
    for round in 0..40 {
        let p: Vec<DVec2> = (0..60).map(|_| DVec2::new(rnd(), rnd())).collect();
        let mut m = Mesh::delaunay(&p).unwrap().mesh;
        if round % 2 == 1 {
            // An arbitrary triangulation too.
            let live: Vec<VertexId> = m.vertices().collect();
            for k in 0..10 {
                let _ = m.insert_edge(live[(k * 7) % 60], live[(k * 13 + 5) % 60], Mode::Any);
            }
        }
        for _ in 0..5 {
            let edges: Vec<(VertexId, VertexId)> = m
                .edges()
                .map(|e| {
                    let [a, b] = m.edge_vertices(e).unwrap();
                    (a, b)
                })
                .collect();
            let (a, b) = edges[(rnd() * edges.len() as f64) as usize];
            let n = m.vertex_count();
            tried += 1;
            if m.delete_closed_edge_steiner(a, b).unwrap() {
                used += 1;
            }
            checked(&m);
            assert_eq!(m.vertex_count(), n - 2);
            assert!(m.position(a).is_err() && m.position(b).is_err());
        }
    }
    // Hull edges and rounding refusals fall back; most edges do not.
    eprintln!("steiner method used for {used} of {tried} closed edges");
    assert!(used * 2 > tried, "{used} of {tried}");
}

#[test]
fn fig_3_3_closed_edge_deletion_with_steiner_points() {
    let p: Vec<DVec2> = [
        (0.0, 0.0),
        (4.0, -0.5),
        (8.0, 0.0),
        (9.0, 4.0),
        (8.0, 8.0),
        (4.0, 8.5),
        (0.0, 8.0),
        (-1.0, 4.0),
        (3.0, 4.2),
        (5.0, 3.9),
        (2.0, 2.0),
        (6.0, 6.0),
        (6.5, 2.0),
        (1.5, 6.5),
    ]
    .iter()
    .map(|&(x, y)| DVec2::new(x, y))
    .collect();
    let mut m = Mesh::delaunay(&p).unwrap().mesh;
    let (a, b) = (m.vertex(8).unwrap(), m.vertex(9).unwrap());
    assert!(m.find_edge(a, b).unwrap().is_some());
    let mut straight = m.clone();
    assert!(m.delete_closed_edge_steiner(a, b).unwrap());
    checked(&m);
    straight.delete_closed_edge(a, b, Mode::Any).unwrap();
    checked(&straight);
    let opts = petal_io::svg::SvgOptions {
        width: 360.0,
        vertex_ids: true,
        ..Default::default()
    };
    let mut c = petal_io::svg::mesh_canvas(&m, &opts);
    c.line(
        p[8],
        p[9],
        r##"stroke="#c0392b" stroke-width="2" stroke-dasharray="4,3""##,
    );
    insta::assert_snapshot!("fig_3_3_steiner_svg", c.finish());
    insta::assert_snapshot!("fig_3_3_steiner_text", m.canonical_text());
    insta::assert_snapshot!("fig_3_3_two_deletions_text", straight.canonical_text());
}

#[test]
fn crossing_constraints_split_when_asked() {
    let mut m = grid(5);
    let (a, b) = (at(&m, 0.0, 1.0), at(&m, 4.0, 2.0));
    m.insert_edge(a, b, Mode::Delaunay).unwrap();
    m.set_edge_marker(a, b, 7).unwrap();
    let (c, d) = (at(&m, 0.0, 3.0), at(&m, 4.0, 0.0));
    let before = m.clone();
    assert!(matches!(
        m.insert_edge(c, d, Mode::Delaunay),
        Err(UpdateError::Mesh(MeshError::CrossesConstraint { .. }))
    ));
    assert_eq!(m, before);
    let added = m.insert_edge_splitting_crossings(c, d).unwrap();
    checked(&m);
    assert_eq!(added.len(), 1);
    let x = added[0];
    for (u, w) in [(c, x), (x, d), (a, x), (x, b)] {
        let e = m
            .find_edge(u, w)
            .unwrap()
            .unwrap_or_else(|| panic!("{u:?}-{w:?}"));
        assert!(m.is_constrained(e).unwrap());
    }
    // Where the two lines meet (exactly representable here).
    let p = m.position(x).unwrap();
    assert_eq!(p, DVec2::new(2.0, 1.5));
    assert_eq!(
        (m.edge_marker(a, x).unwrap(), m.edge_marker(x, b).unwrap()),
        (7, 7)
    );
}
