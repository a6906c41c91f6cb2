//! Edge insertion: the triangles the new edge crosses are removed, and the
//! two edge-visible polygons on its sides are triangulated.

use petal_mesh::edit::{Corner, Edit, InPlace, Replacement};
use petal_mesh::{Mesh, MeshError, VertexId};
use petal_polygon::{make_delaunay, trusted::triangulate_edge_visible};
use petal_predicates::{point_on_segment, DVec2, OnSegment};

use crate::{Internal, Mode, UpdateError};

/// One stretch of the new edge between two vertices on it, with no vertex
/// on it in between: the triangles it crosses and the vertices left and
/// right of it, in the order the edge meets them.
#[derive(Debug)]
pub(crate) struct Piece {
    pub start: VertexId,
    pub end: VertexId,
    pub triangles: Vec<[VertexId; 3]>,
    pub left: Vec<VertexId>,
    pub right: Vec<VertexId>,
}

/// Both handles live and different: the first check of every edge update.
pub(crate) fn distinct_vertices(mesh: &Mesh, a: VertexId, b: VertexId) -> Result<(), UpdateError> {
    mesh.position(a)?;
    mesh.position(b)?;
    if a == b {
        return Err(UpdateError::SameVertex { vertex: a });
    }
    Ok(())
}

/// Walks the segment from vertex `a` to vertex `b` through the mesh
/// ([`Edit::segment_walk`](petal_mesh::edit::Edit::segment_walk)), with each crossed triangle named by its
/// corners for a [`Replacement`]. Read-only.
///
/// # Errors
/// [`MeshError::CrossesConstraint`] at the first constrained edge the
/// segment crosses.
pub(crate) fn walk(mesh: &Mesh, a: VertexId, b: VertexId) -> Result<Vec<Piece>, UpdateError> {
    let pieces = mesh.segment_walk(a, b)?;
    pieces
        .into_iter()
        .map(|p| {
            Ok(Piece {
                start: p.start,
                end: p.end,
                triangles: p
                    .crossed
                    .iter()
                    .map(|&t| mesh.triangle_vertices(t))
                    .collect::<Result<_, _>>()?,
                left: p.left,
                right: p.right,
            })
        })
        .collect()
}

/// The triangles of the two sides of a piece, as corners; in Delaunay form
/// each side is made constrained Delaunay by flips.
fn side_triangles(
    mesh: &Mesh,
    piece: &Piece,
    mode: Mode,
    out: &mut Vec<[Corner; 3]>,
) -> Result<(), UpdateError> {
    // Left side, counter-clockwise: start, end, then the left vertices
    // back towards the start; right side: end, start, the right vertices.
    let mut left = vec![piece.start, piece.end];
    left.extend(piece.left.iter().rev());
    let mut right = vec![piece.end, piece.start];
    right.extend(piece.right.iter());
    for side in [left, right] {
        let pts: Vec<DVec2> = side
            .iter()
            .map(|&v| mesh.position(v))
            .collect::<Result<_, _>>()?;
        let mut tris = triangulate_edge_visible(&pts, 0)?.triangles;
        if mode == Mode::Delaunay {
            make_delaunay(&pts, &mut tris)
                .map_err(|d| UpdateError::Internal(Internal::HoleDefect(d)))?;
        }
        out.extend(tris.iter().map(|t| t.map(|i| Corner::Vertex(side[i]))));
    }
    Ok(())
}

/// Inserts the edge between two existing vertices (an "open" edge).
pub(crate) fn insert_open(
    mesh: &mut Mesh,
    a: VertexId,
    b: VertexId,
    mode: Mode,
) -> Result<(), UpdateError> {
    check_open(mesh, a, b, mode)?;
    // In place, by Anglada's recursion on both sides (no flips); it
    // declines, changing nothing, where the general method is needed.
    if mode == Mode::Delaunay && mesh.insert_segment_delaunay(a, b)? == InPlace::Done {
        return Ok(());
    }
    // Several steps (the region replaced, then the pieces flagged): one
    // transaction.
    mesh.atomically(|m| insert_open_general(m, a, b, mode))
}

/// [`insert_open`] in Delaunay form, appending the constrained pieces
/// `a -> ... -> b` to `pieces`: the in-place method reports them, the
/// general one has them found again along the segment.
pub(crate) fn insert_open_delaunay_pieces(
    mesh: &mut Mesh,
    a: VertexId,
    b: VertexId,
    pieces: &mut Vec<(VertexId, VertexId)>,
) -> Result<(), UpdateError> {
    check_open(mesh, a, b, Mode::Delaunay)?;
    if mesh.insert_segment_delaunay_pieces(a, b, pieces)? == InPlace::Done {
        return Ok(());
    }
    insert_open_general(mesh, a, b, Mode::Delaunay)?;
    pieces.extend(pieces_along(mesh, a, b)?);
    Ok(())
}

/// The refusals of [`insert_open`] decided before any work.
fn check_open(mesh: &Mesh, a: VertexId, b: VertexId, mode: Mode) -> Result<(), UpdateError> {
    distinct_vertices(mesh, a, b)?;
    if mesh.triangle_count() == 0 {
        return Err(UpdateError::NoTriangles);
    }
    if mode == Mode::Delaunay && !mesh.is_delaunay() {
        return Err(MeshError::NotDelaunay.into());
    }
    Ok(())
}

/// The general method of [`insert_open`]: walk, remove the crossed
/// triangles, triangulate both sides by the scan.
fn insert_open_general(
    mesh: &mut Mesh,
    a: VertexId,
    b: VertexId,
    mode: Mode,
) -> Result<(), UpdateError> {
    let pieces = walk(mesh, a, b)?;
    let mut old = Vec::new();
    let mut fresh = Vec::new();
    for piece in &pieces {
        old.extend(piece.triangles.iter().map(|t| t.map(Corner::Vertex)));
        if !piece.triangles.is_empty() {
            side_triangles(mesh, piece, mode, &mut fresh)?;
        }
    }
    if !old.is_empty() {
        mesh.replace(&Replacement {
            old: &old,
            new: &fresh,
            insert: None,
            delete: &[],
            keeps_delaunay: mode == Mode::Delaunay,
        })?;
    }
    if mode == Mode::Delaunay {
        for piece in &pieces {
            mesh.set_constrained(piece.start, piece.end, true)?;
        }
    }
    Ok(())
}

/// The first constrained edge whose interior the segment `p q` crosses at a
/// point of its own interior, found by visiting the triangles the segment
/// meets (a search from the triangles at `p`, exact tests only). Touching a
/// constraint at `p` or `q`, at a vertex, or running along it is not a
/// crossing. Read-only; the work is proportional to the triangles met.
pub(crate) fn first_crossed_constraint(
    mesh: &Mesh,
    p: DVec2,
    q: DVec2,
) -> Result<Option<(VertexId, VertexId)>, UpdateError> {
    use petal_mesh::{Location, TriangleId};
    use petal_predicates::{
        point_in_triangle, segment_relation, SegmentRelation, TrianglePosition,
    };
    use std::collections::HashSet;

    let meets = |t: TriangleId| -> Result<bool, UpdateError> {
        let [x, y, z] = mesh.triangle_points(t)?;
        if point_in_triangle(p, x, y, z) != TrianglePosition::Outside
            || point_in_triangle(q, x, y, z) != TrianglePosition::Outside
        {
            return Ok(true);
        }
        Ok([(x, y), (y, z), (z, x)]
            .iter()
            .any(|&(u, v)| segment_relation(p, q, u, v) != SegmentRelation::Disjoint))
    };
    let mut start: Vec<TriangleId> = Vec::new();
    match mesh.locate(p) {
        Location::InTriangle(t) => start.push(t),
        Location::OnEdge(e) => {
            start.push(e.triangle());
            if let Some(f) = mesh.twin(e)? {
                start.push(f.triangle());
            }
        }
        Location::OnVertex(v) => start.extend(mesh.incident_triangles(v)?),
        Location::OutsideHull(_) | Location::NoTriangles => {
            // From outside, the segment can only enter through a hull edge:
            // start from every finite triangle on the hull that it meets.
            let hull = mesh.hull();
            for w in 0..hull.len() {
                let (a, b) = (hull[w], hull[(w + 1) % hull.len()]);
                if let Some(e) = mesh.find_edge(a, b)? {
                    if meets(e.triangle())? {
                        start.push(e.triangle());
                    }
                }
            }
        }
    }
    let mut seen: HashSet<TriangleId> = start.iter().copied().collect();
    let mut stack = start;
    while let Some(t) = stack.pop() {
        for k in 0..3 {
            let e = mesh.edge_of(t, k)?;
            let [a, b] = mesh.edge_vertices(e)?;
            let (pa, pb) = (mesh.position(a)?, mesh.position(b)?);
            if mesh.is_constrained(e)?
                && segment_relation(p, q, pa, pb) == SegmentRelation::Crossing
            {
                return Ok(Some((a, b)));
            }
            if let Some(f) = mesh.twin(e)? {
                let u = f.triangle();
                if !seen.contains(&u) && meets(u)? {
                    seen.insert(u);
                    stack.push(u);
                }
            }
        }
    }
    Ok(None)
}

/// Inserts the edge between two new points (Savchenko's "closed" edge):
/// both are inserted as vertices (an existing vertex at either point is
/// used as it is), then the edge between them as an open edge.
pub(crate) fn insert_closed(
    mesh: &mut Mesh,
    p: DVec2,
    q: DVec2,
    mode: Mode,
) -> Result<(VertexId, VertexId), UpdateError> {
    use crate::Update;
    petal_predicates::check_points(&[p, q]).map_err(MeshError::from)?;
    if p == q {
        return Err(UpdateError::SamePoint { x: p.x, y: p.y });
    }
    if mesh.triangle_count() == 0 {
        return Err(UpdateError::NoTriangles);
    }
    if mode == Mode::Delaunay && !mesh.is_delaunay() {
        return Err(MeshError::NotDelaunay.into());
    }
    // The only way the edge can fail once the points are in: a constraint
    // in the way. Decided first, so that a refusal changes nothing.
    if let Some((a, b)) = first_crossed_constraint(mesh, p, q)? {
        return Err(MeshError::CrossesConstraint { a, b }.into());
    }
    let vertex_at = |m: &mut Mesh, x: DVec2| -> Result<VertexId, UpdateError> {
        match m.insert_vertex(x, mode) {
            Ok(v) => Ok(v),
            Err(UpdateError::Mesh(MeshError::DuplicateVertex { existing, .. })) => Ok(existing),
            Err(e) => Err(e),
        }
    };
    let a = vertex_at(mesh, p)?;
    let b = vertex_at(mesh, q)?;
    insert_open(mesh, a, b, mode)?;
    Ok((a, b))
}

/// Deletes an edge with both its endpoints (Savchenko's "closed" edge), the
/// straightforward way: two vertex deletions. A constraint on the edge
/// itself goes with it; other constraints at the endpoints are refused.
pub(crate) fn delete_closed(
    mesh: &mut Mesh,
    a: VertexId,
    b: VertexId,
    mode: Mode,
) -> Result<(), UpdateError> {
    use crate::Update;
    distinct_vertices(mesh, a, b)?;
    if mode == Mode::Delaunay && !mesh.is_delaunay() && mesh.triangle_count() > 0 {
        return Err(MeshError::NotDelaunay.into());
    }
    let e = mesh
        .find_edge(a, b)?
        .ok_or(MeshError::NoSuchEdge { a, b })?;
    // Every refusal is decided before the first change.
    for (v, other) in [(a, b), (b, a)] {
        for w in mesh.vertex_neighbors(v)? {
            if w == other {
                continue;
            }
            if let Some(f) = mesh.find_edge(v, w)? {
                if mesh.is_constrained(f)? {
                    return Err(UpdateError::VertexInConstraint {
                        vertex: v,
                        other: w,
                    });
                }
            }
        }
    }
    let _ = e;
    crate::vertex::delete_allowing(mesh, a, mode, &[b])?;
    mesh.delete_vertex(b, mode)?;
    Ok(())
}

/// The edges from `a` to `b` along the segment between them, which must be
/// in the mesh (as after [`insert_open`]): one per stretch between the
/// vertices on it.
pub(crate) fn pieces_along(
    mesh: &Mesh,
    a: VertexId,
    b: VertexId,
) -> Result<Vec<(VertexId, VertexId)>, UpdateError> {
    // An edge of the mesh has no vertex inside it: one piece.
    if mesh.find_edge(a, b)?.is_some() {
        return Ok(vec![(a, b)]);
    }
    let pb = mesh.position(b)?;
    let mut out = Vec::new();
    let mut s = a;
    let mut guard = mesh.vertex_count() + 1;
    while s != b {
        guard = guard
            .checked_sub(1)
            .ok_or(UpdateError::Internal(Internal::SegmentNotInMesh))?;
        let ps = mesh.position(s)?;
        let next = mesh
            .vertex_neighbors(s)?
            .into_iter()
            .find(|&c| {
                mesh.position(c).is_ok_and(|pc| {
                    matches!(
                        point_on_segment(pc, ps, pb),
                        OnSegment::AtEnd | OnSegment::Interior
                    )
                })
            })
            .ok_or(UpdateError::Internal(Internal::SegmentNotInMesh))?;
        out.push((s, next));
        s = next;
    }
    Ok(out)
}

/// Inserts the constraint `a b` into a constrained Delaunay mesh, splitting
/// it and every constraint it crosses where they cross, by the rule of
/// [`crate::crossing`] (the nearest double to the exact crossing, snapped to
/// a vertex within the snap radius; constraints passing that close to a new
/// vertex go through it). A crossed constraint's boundary marker carries
/// over to its halves. Returns the vertices added. Run in a transaction by
/// the caller: an error leaves the mesh as it was.
pub(crate) fn insert_splitting(
    mesh: &mut Mesh,
    a: VertexId,
    b: VertexId,
) -> Result<Vec<VertexId>, UpdateError> {
    distinct_vertices(mesh, a, b)?;
    if mesh.triangle_count() == 0 {
        return Err(UpdateError::NoTriangles);
    }
    if !mesh.is_delaunay() {
        return Err(MeshError::NotDelaunay.into());
    }
    let budget = crate::crossing::Budget::new(1, mesh.constrained_edge_count());
    let mut added = Vec::new();
    // (from, to, boundary marker to set on its pieces)
    let mut work: Vec<(VertexId, VertexId, i32)> = vec![(a, b, 0)];
    let mut steps = 0usize;
    while let Some((u, w, marker)) = work.pop() {
        steps += 1;
        if steps > budget.steps || added.len() > budget.vertices {
            return Err(UpdateError::CrossingsDidNotSettle {
                vertices: budget.vertices,
                steps: budget.steps,
            });
        }
        match insert_open(mesh, u, w, Mode::Delaunay) {
            Ok(()) => {
                if marker != 0 {
                    for (x, y) in pieces_along(mesh, u, w)? {
                        mesh.set_edge_marker(x, y, marker)?;
                    }
                }
            }
            Err(UpdateError::Mesh(MeshError::CrossesConstraint { a: cx, b: cy })) => {
                let c = crate::crossing::resolve(mesh, u, w, cx, cy)?;
                let v = c.vertex;
                if c.created {
                    added.push(v);
                }
                let mut pieces = vec![(v, w, marker), (u, v, marker)];
                for (x, y, m) in c.deferred {
                    pieces.extend([(v, y, m), (x, v, m)]);
                }
                work.extend(pieces.into_iter().filter(|(s, t, _)| s != t));
            }
            Err(e) => return Err(e),
        }
    }
    Ok(added)
}
