//! Open edge deletion against a brute-force oracle: "unremovable" exactly
//! when no segment between two other vertices crosses the edge.

use petal_io::svg::{mesh_canvas, SvgOptions};
use petal_mesh::{Mesh, VertexId};
use petal_predicates::{segment_relation, DVec2, SegmentRelation};
use petal_update::{Mode, Update, UpdateError};
use proptest::prelude::*;

/// Savchenko's O(n^2) test: some segment between two other vertices crosses
/// the open edge.
fn removable_oracle(m: &Mesh, a: VertexId, b: VertexId) -> bool {
    let (pa, pb) = (m.position(a).unwrap(), m.position(b).unwrap());
    let others: Vec<DVec2> = m
        .vertices()
        .filter(|&v| v != a && v != b)
        .map(|v| m.position(v).unwrap())
        .collect();
    others.iter().enumerate().any(|(i, &u)| {
        others[i + 1..]
            .iter()
            .any(|&w| segment_relation(u, w, pa, pb) == SegmentRelation::Crossing)
    })
}

fn edges(m: &Mesh) -> Vec<(VertexId, VertexId)> {
    m.edges()
        .map(|e| {
            let [a, b] = m.edge_vertices(e).unwrap();
            (a, b)
        })
        .collect()
}

fn every_edge_against_the_oracle(m: &Mesh) -> Result<(), TestCaseError> {
    for (a, b) in edges(m) {
        let mut n = m.clone();
        let expected = removable_oracle(m, a, b);
        match n.delete_edge(a, b, Mode::Any) {
            Ok(()) => {
                prop_assert!(expected, "deleted an unremovable edge {a:?}-{b:?}");
                prop_assert!(n.find_edge(a, b)?.is_none());
                prop_assert!(n.check().is_ok(), "{}", n.check().unwrap_err());
                prop_assert_eq!(n.vertex_count(), m.vertex_count());
            }
            Err(UpdateError::EdgeUnremovable { .. }) => {
                prop_assert!(!expected, "{a:?}-{b:?} is removable");
                prop_assert_eq!(&n, m);
            }
            Err(e) => prop_assert!(false, "{e}"),
        }
    }
    Ok(())
}

fn point_set() -> impl Strategy<Value = Vec<DVec2>> {
    prop_oneof![
        proptest::collection::vec((0i32..5, 0i32..5), 3..20).prop_map(|v| v
            .iter()
            .map(|&(x, y)| DVec2::new(x.into(), y.into()))
            .collect()),
        proptest::collection::vec((-1.0f64..1.0, -1.0f64..1.0), 3..25)
            .prop_map(|v| v.iter().map(|&(x, y)| DVec2::new(x, y)).collect()),
        // Collinear runs with a few points off the line: many edges that
        // cannot be removed.
        (
            2usize..9,
            proptest::collection::vec((0i32..9, -2i32..3), 1..4)
        )
            .prop_map(|(n, extra)| {
                let mut p: Vec<DVec2> = (0..n).map(|i| DVec2::new(i as f64, 0.0)).collect();
                p.extend(extra.iter().map(|&(x, y)| DVec2::new(x.into(), y.into())));
                p
            }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(250))]

    #[test]
    fn delaunay_meshes(points in point_set()) {
        let m = Mesh::delaunay(&points).unwrap().mesh;
        every_edge_against_the_oracle(&m)?;
    }

    /// After random edge insertions the quadrilaterals are often not convex:
    /// the search outward does the work.
    #[test]
    fn arbitrary_triangulations(points in point_set(), pairs in proptest::collection::vec((0usize..100, 0usize..100), 0..12)) {
        let mut m = Mesh::delaunay(&points).unwrap().mesh;
        if m.triangle_count() == 0 {
            return Ok(());
        }
        let live: Vec<VertexId> = m.vertices().collect();
        for (i, j) in pairs {
            let _ = m.insert_edge(live[i % live.len()], live[j % live.len()], Mode::Any);
        }
        every_edge_against_the_oracle(&m)?;
    }
}

/// Savchenko's Figure 3.4 A: an interior edge in every triangulation of its
/// vertices. Two vertices on each side, but every segment between them
/// misses the open edge (two pass through its endpoint (1, 0)).
#[test]
fn fig_3_4_an_edge_that_cannot_be_deleted() {
    let p: Vec<DVec2> = [
        (0.0, 0.0),
        (1.0, 0.0),
        (-1.0, 0.1),
        (3.0, 0.1),
        (-1.0, -0.1),
        (3.0, -0.1),
    ]
    .iter()
    .map(|&(x, y)| DVec2::new(x, y))
    .collect();
    let mut m = Mesh::delaunay(&p).unwrap().mesh;
    let (a, b) = (m.vertex(0).unwrap(), m.vertex(1).unwrap());
    let before = m.clone();
    assert_eq!(
        m.delete_edge(a, b, Mode::Any),
        Err(UpdateError::EdgeUnremovable { a, b })
    );
    assert_eq!(m, before);
    // Another edge of the same mesh can go.
    let (c, d) = (m.vertex(0).unwrap(), m.vertex(3).unwrap());
    if m.find_edge(c, d).unwrap().is_some() {
        m.delete_edge(c, d, Mode::Any).unwrap();
        assert!(m.check().is_ok());
    }
    let mut canvas = mesh_canvas(
        &before,
        &SvgOptions {
            width: 360.0,
            vertex_ids: true,
            ..SvgOptions::default()
        },
    );
    canvas.line(p[0], p[1], r##"stroke="#c0392b" stroke-width="3""##);
    insta::assert_snapshot!("fig_3_4_unremovable_svg", canvas.finish());
    insta::assert_snapshot!("fig_3_4_text", before.canonical_text());
}

#[test]
fn the_delaunay_form_removes_constraints() {
    let p: Vec<DVec2> = (0..16)
        .map(|i| DVec2::new((i % 4).into(), (i / 4).into()))
        .collect();
    let mut m = Mesh::delaunay(&p).unwrap().mesh;
    let (a, b) = (m.vertex(0).unwrap(), m.vertex(9).unwrap());
    m.insert_edge(a, b, Mode::Delaunay).unwrap();
    assert!(m.find_edge(a, b).unwrap().is_some());
    m.delete_edge(a, b, Mode::Delaunay).unwrap();
    assert!(m.check().is_ok(), "{}", m.check().unwrap_err());
    assert!(m.is_delaunay());
    // (0,0)-(1,2) is not Delaunay on the grid: flips removed it.
    assert!(m.find_edge(a, b).unwrap().is_none());
    let (c, d) = (m.vertex(0).unwrap(), m.vertex(1).unwrap());
    assert_eq!(
        m.delete_edge(c, d, Mode::Delaunay),
        Err(UpdateError::DelaunayEdge { a: c, b: d })
    );
}
