//! Regression fixtures: each test is named after the defect it found, and
//! says where it came from (issue 14's examples, or `cargo xtask fuzz`).
//!
//! The oracle here shares no code with the engine's `check`: constrained
//! edges are read off the triangles one by one, and orientation comes from
//! `robust` directly.

use petal_mesh::{Mesh, VertexId};
use petal_predicates::DVec2;
use petal_update::pslg::{build_pslg, Crossings, Pslg, PslgOptions, Segment};
use petal_update::{Mode, Update, UpdateError};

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
            if mesh.is_constrained(e).unwrap() {
                let [u, v] = mesh.edge_vertices(e).unwrap();
                found.push(key(mesh.position(u).unwrap(), mesh.position(v).unwrap()));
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
            .find(|&v| mesh.position(v).unwrap() == q)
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
            mesh.position(kept).is_err(),
            "{mode:?}: the old handle names {new:?}"
        );
        assert!(!mesh.contains(kept));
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
            .filter(|&&h| mesh.contains(h))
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
                .map(|&(a, b, _)| {
                    (
                        built.mesh.position(a).unwrap(),
                        built.mesh.position(b).unwrap(),
                    )
                })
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
    if mesh.find_edge(a, neighbour).unwrap().is_some() {
        let err = mesh
            .delete_closed_edge(a, neighbour, Mode::Delaunay)
            .unwrap_err();
        assert_eq!(mesh, expected, "{err}");
    }
    oracle(&mesh, &[(pts[0], pts[35])]);
}

// ---- 1.3: crossings that settle ---------------------------------------

fn split_pslg(points: &[(f64, f64)], segments: &[(usize, usize)]) -> petal_update::pslg::PslgMesh {
    let graph = Pslg {
        points: points.iter().map(|&(x, y)| p(x, y)).collect(),
        segments: segments
            .iter()
            .map(|&(a, b)| Segment { a, b, marker: 3 })
            .collect(),
        ..Pslg::default()
    };
    let opts = PslgOptions {
        crossings: Crossings::Split,
        keep_convex_hull: true,
        ..PslgOptions::default()
    };
    build_pslg(&graph, opts).unwrap()
}

/// Pairs of input segments whose interiors cross, by `robust` directly.
fn crossing_pairs(points: &[(f64, f64)], segments: &[(usize, usize)]) -> usize {
    let c = |i: usize| robust::Coord {
        x: points[i].0,
        y: points[i].1,
    };
    let side = |a, b, q| robust::orient2d(c(a), c(b), c(q)).signum();
    let mut n = 0;
    for (i, &(a, b)) in segments.iter().enumerate() {
        for &(x, y) in &segments[i + 1..] {
            let (s1, s2) = (side(a, b, x), side(a, b, y));
            let (s3, s4) = (side(x, y, a), side(x, y, b));
            if s1 * s2 < 0.0 && s3 * s4 < 0.0 {
                n += 1;
            }
        }
    }
    n
}

fn smallest_area(mesh: &Mesh) -> f64 {
    mesh.triangles()
        .map(|t| {
            let [a, b, c] = mesh.triangle_points(t).unwrap();
            (b - a).perp_dot(c - a) / 2.0
        })
        .fold(f64::INFINITY, f64::min)
}

/// The example and a star of six segments through (1/3, 1/3), a
/// point no double names: one vertex where they meet, no slivers.
#[test]
fn segments_through_one_unrepresentable_point_meet_at_one_vertex() {
    let three = [
        (0.0, 0.0),
        (1.0, 1.0),
        (0.0, 1.0),
        (1.0, -1.0),
        (1.0, 0.0),
        (0.0, 0.5),
    ];
    let star = [
        (0.0, 0.0),
        (1.0, 1.0),
        (0.0, 1.0),
        (1.0, -1.0),
        (1.0, 0.0),
        (0.0, 0.5),
        (2.0, -2.0),
        (-3.0, 5.0),
        (0.0, -1.0),
        (1.0, 3.0),
        (2.0, 0.0),
        (-3.0, 1.0),
    ];
    for points in [&three[..], &star[..]] {
        let segments: Vec<(usize, usize)> =
            (0..points.len() / 2).map(|k| (2 * k, 2 * k + 1)).collect();
        for order in [false, true] {
            let mut segs = segments.clone();
            if order {
                segs.reverse();
            }
            let built = split_pslg(points, &segs);
            assert_eq!(built.steiner.len(), 1, "{} segments", segs.len());
            let v = built.mesh.position(built.steiner[0]).unwrap();
            assert!((v - p(1.0 / 3.0, 1.0 / 3.0)).abs().max_element() < 1e-15);
            // Every segment ends at the crossing vertex: two pieces each.
            let listed: Vec<(VertexId, VertexId)> =
                built.segments.iter().map(|&(a, b, _)| (a, b)).collect();
            assert!(built.mesh.check_constraints(&listed).is_ok());
            let at_v = listed
                .iter()
                .filter(|&&(a, b)| a == built.steiner[0] || b == built.steiner[0])
                .count();
            assert_eq!(at_v, 2 * segs.len());
            assert!(smallest_area(&built.mesh) > 1e-3, "a sliver");
        }
    }
    // The same one segment at a time into a mesh.
    let pts: Vec<DVec2> = three.iter().map(|&(x, y)| p(x, y)).collect();
    let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
    let mut added = Vec::new();
    for k in 0..3 {
        let (a, b) = (mesh.vertex(2 * k).unwrap(), mesh.vertex(2 * k + 1).unwrap());
        added.extend(mesh.insert_edge_splitting_crossings(a, b).unwrap());
    }
    assert_eq!(added.len(), 1);
    assert!(mesh.check().is_ok());
    assert!(smallest_area(&mesh) > 1e-3);
}

/// Chains of segments between a few dozen random integer points, with
/// chords, crossing each other at points doubles cannot name. Before snap
/// rounding, about one in two hundred of these lost a segment from the
/// list (the mesh had a constrained edge no segment accounted for) or ran
/// out of splits (5,472 in one); now every one settles, with at most one
/// vertex per pair of crossing input segments, and the listed segments are
/// exactly the constrained edges.
#[test]
fn crossing_cascades_between_integer_chains_settle() {
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = |m: u64| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state % m
    };
    for round in 0..700 {
        let n = 10 + (round % 7) * 6;
        let range = [3, 5, 9, 17, 64, 1000, 1 << 20][round % 7];
        let points: Vec<(f64, f64)> = (0..n)
            .map(|_| (next(range) as f64, next(range) as f64))
            .collect();
        let mut segments: Vec<(usize, usize)> = (0..n - 1).map(|k| (k, k + 1)).collect();
        let chords = next(n as u64) as usize;
        segments.extend((0..chords).map(|k| (k, (k * 7 + 3) % n)));
        segments.retain(|&(a, b)| points[a] != points[b]);
        let crossings = crossing_pairs(&points, &segments);
        let built = split_pslg(&points, &segments);
        let listed: Vec<(VertexId, VertexId)> =
            built.segments.iter().map(|&(a, b, _)| (a, b)).collect();
        assert!(
            built.mesh.check_constraints(&listed).is_ok(),
            "round {round}"
        );
        assert!(
            built.steiner.len() <= crossings,
            "round {round}: {} vertices for {crossings} crossing pairs",
            built.steiner.len()
        );
    }
}

// ---- 1.5: regions never leak -------------------------------------------

/// A 4 x 2 rectangle, its outline and the middle line x = 2 as segments,
/// the exterior eaten, region 1 left of the middle and region 2 right.
fn two_regions() -> petal_update::pslg::PslgMesh {
    let points = [
        (0.0, 0.0),
        (2.0, 0.0),
        (4.0, 0.0),
        (4.0, 2.0),
        (2.0, 2.0),
        (0.0, 2.0),
        (1.0, 1.0),
        (3.0, 1.3),
        (6.0, 1.0),
    ];
    let segments = [(0, 1), (1, 2), (2, 3), (3, 4), (4, 5), (5, 0), (1, 4)];
    let graph = Pslg {
        points: points.iter().map(|&(x, y)| p(x, y)).collect(),
        segments: segments
            .iter()
            .map(|&(a, b)| Segment { a, b, marker: 1 })
            .collect(),
        regions: vec![
            petal_update::pslg::RegionSpec {
                point: p(0.5, 0.5),
                attribute: 1.0,
                max_area: None,
            },
            petal_update::pslg::RegionSpec {
                point: p(3.5, 0.5),
                attribute: 2.0,
                max_area: None,
            },
        ],
        ..Pslg::default()
    };
    build_pslg(&graph, PslgOptions::default()).unwrap()
}

/// Each finite triangle's region is the one its centroid lies in, by
/// `robust`: 1 left of x = 2, 2 right of it, inside [0,4] x [0,2]; outside
/// the rectangle, the outside region.
fn regions_oracle(mesh: &Mesh) {
    assert!(mesh.check().is_ok(), "{}", mesh.check().unwrap_err());
    for t in mesh.triangles() {
        let [a, b, c] = mesh.triangle_points(t).unwrap();
        let g = (a + b + c) / 3.0;
        let want = if g.x < 0.0 || g.x > 4.0 || g.y < 0.0 || g.y > 2.0 {
            Mesh::OUTSIDE_REGION
        } else {
            let side = robust::orient2d(
                robust::Coord { x: 2.0, y: 0.0 },
                robust::Coord { x: 2.0, y: 2.0 },
                robust::Coord { x: g.x, y: g.y },
            );
            if side > 0.0 {
                1
            } else {
                2
            }
        };
        assert_eq!(
            mesh.triangle_region(t).unwrap(),
            want,
            "triangle {a} {b} {c}"
        );
    }
}

#[test]
fn deleting_a_region_boundary_is_refused_naming_both_regions() {
    let built = two_regions();
    let mut mesh = built.mesh;
    regions_oracle(&mesh);
    let v = |m: &Mesh, i: usize| m.vertex(i).unwrap();
    let before = mesh.clone();
    // The middle line: region 1 on its left going up, region 2 on its right.
    let err = mesh
        .delete_edge(v(&mesh, 1), v(&mesh, 4), Mode::Delaunay)
        .unwrap_err();
    assert_eq!(
        err,
        UpdateError::Mesh(petal_mesh::MeshError::SeparatesRegions {
            a: v(&before, 1),
            b: v(&before, 4),
            left: 1,
            right: 2
        })
    );
    assert_eq!(mesh, before);
    // The outline against the eaten exterior.
    let err = mesh
        .delete_edge(v(&mesh, 2), v(&mesh, 3), Mode::Delaunay)
        .unwrap_err();
    assert!(
        matches!(
            err,
            UpdateError::Mesh(petal_mesh::MeshError::SeparatesRegions { .. })
        ),
        "{err}"
    );
    assert_eq!(mesh, before);
    // A vertex whose constraints bound regions, with them.
    for i in [1, 4, 0] {
        let err = mesh
            .delete_vertex_and_constraints(v(&mesh, i), Mode::Delaunay)
            .unwrap_err();
        assert!(
            matches!(
                err,
                UpdateError::Mesh(petal_mesh::MeshError::SeparatesRegions { .. })
            ),
            "{err}"
        );
        assert_eq!(mesh, before);
    }
    // The same through petal-mesh directly.
    assert!(mesh.remove_constraint(v(&mesh, 1), v(&mesh, 4)).is_err());
    assert!(mesh
        .set_constrained(v(&mesh, 1), v(&mesh, 4), false)
        .is_err());
    assert_eq!(mesh, before);
    regions_oracle(&mesh);
}

/// The vertex at `q`, inserted (Delaunay form) if there is none.
fn vertex_at(mesh: &mut Mesh, q: DVec2) -> VertexId {
    let found = mesh.vertices().find(|&v| mesh.position(v).unwrap() == q);
    found.unwrap_or_else(|| mesh.insert_vertex(q, Mode::Delaunay).unwrap())
}

#[test]
fn splitting_across_a_region_boundary_keeps_both_regions() {
    // Segments across the middle line at points doubles cannot name, in
    // both directions and at several heights.
    for (from, to) in [
        ((1.0, 1.0), (3.0, 1.3)),
        ((3.0, 1.3), (1.0, 1.0)),
        ((0.3, 0.1), (3.9, 1.9)),
        ((0.1, 1.9), (3.7, 0.3)),
    ] {
        let mut mesh = two_regions().mesh;
        let a = vertex_at(&mut mesh, p(from.0, from.1));
        let b = vertex_at(&mut mesh, p(to.0, to.1));
        let added = mesh.insert_edge_splitting_crossings(a, b).unwrap();
        assert_eq!(added.len(), 1, "one crossing with x = 2");
        regions_oracle(&mesh);
    }
}

// ---- 1.6: constraints never vanish with the last triangle -------------

#[test]
fn deleting_the_apex_of_a_constrained_triangle_is_refused() {
    let pts = [p(0.0, 0.0), p(2.0, 0.0), p(1.0, 1.0)];
    for mode in [Mode::Any, Mode::Delaunay] {
        let mut mesh = Mesh::delaunay(&pts).unwrap().mesh;
        let (a, b, c) = (
            mesh.vertex(0).unwrap(),
            mesh.vertex(1).unwrap(),
            mesh.vertex(2).unwrap(),
        );
        mesh.insert_edge(a, b, Mode::Delaunay).unwrap();
        let before = mesh.clone();
        for result in [
            mesh.delete_vertex(c, mode),
            mesh.delete_vertex_and_constraints(c, mode),
        ] {
            let err = result.unwrap_err();
            assert_eq!(
                err,
                UpdateError::Mesh(petal_mesh::MeshError::ConstraintWouldVanish { vertex: c, a, b })
            );
        }
        assert_eq!(mesh, before);
        oracle(&mesh, &[(pts[0], pts[1])]);
        // Without the constraint the apex goes, leaving the chain.
        mesh.delete_edge(a, b, Mode::Delaunay).unwrap_or(());
    }
}

// ---- 1.7: collinear points with segments --------------------------------

#[test]
fn collinear_points_with_segments_say_so() {
    let graph = Pslg {
        points: vec![p(0.0, 0.0), p(1.0, 1.0), p(2.0, 2.0)],
        segments: vec![Segment {
            a: 0,
            b: 2,
            marker: 0,
        }],
        ..Pslg::default()
    };
    let err = build_pslg(&graph, PslgOptions::default()).unwrap_err();
    assert_eq!(
        err,
        petal_update::pslg::PslgError::AllCollinear { points: 3 }
    );
    assert!(err.to_string().contains("collinear"), "{err}");
    // Numbered as in a file that counts from 1.
    let crossing = petal_update::pslg::PslgError::SegmentsCross {
        segment: 0,
        other: 3,
    };
    assert_eq!(
        crossing.numbered_from(1).to_string(),
        "segment 1 crosses segment 4"
    );
}
