//! Random sequences of mixed updates (vertex insertions and deletions, edge
//! insertions) on random and degenerate sets, checked after every step; a
//! refused update leaves the mesh exactly as it was.

use petal_mesh::{Mesh, MeshError, VertexId};
use petal_predicates::DVec2;
use petal_update::{Mode, Update, UpdateError};
use proptest::prelude::*;

#[derive(Clone, Debug)]
enum Op {
    InsertVertex(i32, i32),
    DeleteVertex(usize),
    InsertEdge(usize, usize),
    InsertClosedEdge(i32, i32, i32, i32),
    DeleteClosedEdge(usize, usize),
    DeleteVertexAndConstraints(usize),
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        // Half-integer points land on grid edges and diagonals often.
        (-4i32..16, -4i32..16).prop_map(|(x, y)| Op::InsertVertex(x, y)),
        (0usize..1000).prop_map(Op::DeleteVertex),
        (0usize..1000, 0usize..1000).prop_map(|(a, b)| Op::InsertEdge(a, b)),
        (-4i32..16, -4i32..16, -4i32..16, -4i32..16)
            .prop_map(|(a, b, c, d)| Op::InsertClosedEdge(a, b, c, d)),
        (0usize..1000, 0usize..1000).prop_map(|(a, b)| Op::DeleteClosedEdge(a, b)),
        (0usize..1000).prop_map(Op::DeleteVertexAndConstraints),
    ]
}

fn point_set() -> impl Strategy<Value = Vec<DVec2>> {
    prop_oneof![
        // A grid (cocircular everywhere) with duplicates.
        proptest::collection::vec((0i32..6, 0i32..6), 3..40).prop_map(|v| v
            .iter()
            .map(|&(x, y)| DVec2::new(x.into(), y.into()))
            .collect()),
        // A collinear run plus a few points off it.
        (
            3usize..15,
            proptest::collection::vec((0i32..12, -3i32..3), 0..4)
        )
            .prop_map(|(n, extra)| {
                let mut p: Vec<DVec2> = (0..n).map(|i| DVec2::new(i as f64, 0.0)).collect();
                p.extend(extra.iter().map(|&(x, y)| DVec2::new(x.into(), y.into())));
                p
            }),
        // Cocircular ring: the integer points of radius 5.
        Just(
            [
                (5, 0),
                (4, 3),
                (3, 4),
                (0, 5),
                (-3, 4),
                (-4, 3),
                (-5, 0),
                (-4, -3),
                (-3, -4),
                (0, -5),
                (3, -4),
                (4, -3)
            ]
            .iter()
            .map(|&(x, y)| DVec2::new(f64::from(x) + 5.0, f64::from(y) + 5.0))
            .collect()
        ),
        // Random points, tiny and huge.
        (
            proptest::collection::vec((-1.0f64..1.0, -1.0f64..1.0), 3..40),
            prop_oneof![Just(1.0), Just(1e-38), Just(1e55)]
        )
            .prop_map(|(v, s)| v.iter().map(|&(x, y)| DVec2::new(x * s, y * s)).collect()),
    ]
}

fn run(points: Vec<DVec2>, ops: Vec<Op>, mode: Mode) -> Result<(), TestCaseError> {
    let scale = points
        .iter()
        .map(|p| p.abs().max_element())
        .fold(1e-300, f64::max);
    let unit = if !(1e-10..=1e10).contains(&scale) {
        scale / 8.0
    } else {
        0.5
    };
    // Scaled random points can fall below the exact range (2^-142); such
    // input is refused by the build, which other tests cover.
    let Ok(built) = Mesh::delaunay(&points) else {
        prop_assume!(false);
        unreachable!()
    };
    let mut m = built.mesh;
    for op in ops {
        let before = m.clone();
        let live: Vec<VertexId> = m.vertices().collect();
        let pick = |k: usize| live.get(k % live.len().max(1)).copied();
        let result = match op {
            Op::InsertVertex(x, y) => m
                .insert_vertex(DVec2::new(f64::from(x) * unit, f64::from(y) * unit), mode)
                .map(|_| ()),
            Op::DeleteVertex(k) => match pick(k) {
                Some(v) => m.delete_vertex(v, mode),
                None => continue,
            },
            Op::InsertEdge(i, j) => match (pick(i), pick(j)) {
                (Some(a), Some(b)) => m.insert_edge(a, b, mode),
                _ => continue,
            },
            Op::InsertClosedEdge(a, b, c, d) => {
                let p = DVec2::new(f64::from(a) * unit, f64::from(b) * unit);
                let q = DVec2::new(f64::from(c) * unit, f64::from(d) * unit);
                m.insert_closed_edge(p, q, mode).map(|_| ())
            }
            Op::DeleteVertexAndConstraints(k) => match pick(k) {
                Some(v) => m.delete_vertex_and_constraints(v, mode),
                None => continue,
            },
            Op::DeleteClosedEdge(i, j) => match pick(i) {
                Some(a) => {
                    let ring = m.vertex_neighbors(a).unwrap();
                    if ring.is_empty() || m.triangle_count() == 0 {
                        continue;
                    }
                    m.delete_closed_edge(a, ring[j % ring.len()], mode)
                }
                None => continue,
            },
        };
        match result {
            Ok(()) => {
                if let Err(report) = m.check() {
                    prop_assert!(false, "{:?}: {}\n{}", op, report, m.canonical_text());
                }
                if mode == Mode::Delaunay {
                    prop_assert!(m.is_delaunay());
                }
            }
            Err(
                UpdateError::Mesh(MeshError::DuplicateVertex { .. })
                | UpdateError::Mesh(MeshError::CrossesConstraint { .. })
                | UpdateError::SameVertex { .. }
                | UpdateError::SamePoint { .. }
                | UpdateError::NoTriangles
                | UpdateError::VertexInConstraint { .. }
                | UpdateError::Mesh(MeshError::ConstraintWouldVanish { .. }),
            ) => prop_assert_eq!(&m, &before),
            Err(e) => prop_assert!(false, "{:?}: {}", op, e),
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(250))]

    #[test]
    fn mixed_updates_any(points in point_set(), ops in proptest::collection::vec(op(), 1..80)) {
        run(points, ops, Mode::Any)?;
    }

    #[test]
    fn mixed_updates_delaunay(points in point_set(), ops in proptest::collection::vec(op(), 1..80)) {
        run(points, ops, Mode::Delaunay)?;
    }
}

#[test]
fn a_vertex_on_a_constraint_splits_it() {
    for mode in [Mode::Any, Mode::Delaunay] {
        let p: Vec<DVec2> = (0..16)
            .map(|i| DVec2::new((i % 4).into(), (i / 4).into()))
            .collect();
        let mut m = Mesh::delaunay(&p).unwrap().mesh;
        let (a, b) = (m.vertex(0).unwrap(), m.vertex(15).unwrap());
        m.insert_edge(a, b, Mode::Delaunay).unwrap();
        let v = m.insert_vertex(DVec2::new(0.5, 0.5), mode).unwrap();
        assert!(m.check().is_ok(), "{}", m.check().unwrap_err());
        for w in [a, m.vertex(5).unwrap()] {
            let e = m.find_edge(v, w).expect("a half of the split constraint");
            assert!(m.is_constrained(e.unwrap()).unwrap());
        }
        let before = m.clone();
        assert!(matches!(
            m.delete_vertex(v, mode),
            Err(UpdateError::VertexInConstraint { .. })
        ));
        assert_eq!(m, before);
        // The caller's other choice: the constraints go with the vertex.
        m.delete_vertex_and_constraints(v, mode).unwrap();
        assert!(m.check().is_ok(), "{}", m.check().unwrap_err());
        assert_eq!(m.is_delaunay(), mode == Mode::Delaunay);
    }
}

/// One long random sequence of 10 000 mixed updates in each form, on a grid
/// with collinear runs and cocircular squares, checked after every step.
#[test]
fn ten_thousand_mixed_updates() {
    for mode in [Mode::Any, Mode::Delaunay] {
        let p: Vec<DVec2> = (0..100)
            .map(|i| DVec2::new((i % 10).into(), (i / 10).into()))
            .collect();
        let mut m = Mesh::delaunay(&p).unwrap().mesh;
        let mut r = 1234u64;
        let mut rnd = |k: u64| {
            r ^= r << 13;
            r ^= r >> 7;
            r ^= r << 17;
            r % k
        };
        let mut done = 0;
        for _ in 0..10_000 {
            let live: Vec<VertexId> = m.vertices().collect();
            let before = m.clone();
            let pick = |k: u64| live[(k as usize) % live.len()];
            let result = match rnd(6) {
                0 | 1 => m
                    .insert_vertex(
                        DVec2::new(rnd(21) as f64 / 2.0 - 0.5, rnd(21) as f64 / 2.0 - 0.5),
                        mode,
                    )
                    .map(|_| ()),
                2 if live.len() > 4 => m.delete_vertex(pick(rnd(1000)), mode),
                3 => m.insert_edge(pick(rnd(1000)), pick(rnd(1000)), mode),
                4 => {
                    let a = pick(rnd(1000));
                    let ring = m.vertex_neighbors(a).unwrap();
                    if ring.is_empty() {
                        continue;
                    }
                    m.delete_edge(a, ring[rnd(ring.len() as u64) as usize], mode)
                }
                _ => continue,
            };
            match result {
                Ok(()) => {
                    done += 1;
                    if let Err(report) = m.check() {
                        panic!("{report}");
                    }
                }
                Err(_) => assert_eq!(m, before),
            }
        }
        eprintln!("{mode:?}: {done} of 10000 updates done");
        assert!(done > 1500, "{done}");
    }
}
