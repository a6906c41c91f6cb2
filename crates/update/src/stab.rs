//! Open edge deletion: a stabbing segment between two other vertices that
//! crosses the edge, inserted, removes it (Savchenko's Section 3.2.2).
//!
//! Which vertices can stab the edge `a b`: a vertex `u` left of it and a
//! vertex `w` right of it whose segment crosses the open edge. If `u'` lies
//! in the closed triangle `a b u`, every segment from `u` through the edge
//! is matched by one from `u'` (its cone through the edge is wider), so only
//! the left vertices whose triangle with the edge is empty of left vertices
//! matter, and likewise on the right. The search walks outward from the
//! edge over the triangles on each side and does not cross an edge that
//! lies in the closed "shadow" of a vertex already seen (where every point
//! is dominated by it) or in the other side's half-plane: any vertex beyond
//! such an edge is dominated by one already seen. So the answer is exact,
//! and the work stays near the edge on ordinary meshes (the flip, when the
//! quadrilateral is convex, is the first pair tried).

use std::collections::HashSet;

use petal_mesh::{Mesh, MeshError, TriangleId, VertexId};
use petal_predicates::{orient2d, segment_relation, DVec2, Orientation, SegmentRelation};

use crate::{edge, Mode, UpdateError};

/// The vertices of one side of `a -> b` that no other seen vertex
/// dominates, found by the pruned outward search from triangle `start`.
fn side_candidates(
    mesh: &Mesh,
    a: DVec2,
    b: DVec2,
    side: Orientation,
    start: TriangleId,
) -> Result<Vec<(VertexId, DVec2)>, UpdateError> {
    let on_side = |p: DVec2| orient2d(a, b, p) == side;
    // v dominates p: v is in the closed triangle (a, b, p), p on `side`.
    let dominates = |v: DVec2, p: DVec2| -> bool {
        let (x, y) = if side == Orientation::CounterClockwise {
            (a, b)
        } else {
            (b, a)
        };
        orient2d(x, y, v) != Orientation::Clockwise
            && orient2d(y, p, v) != Orientation::Clockwise
            && orient2d(p, x, v) != Orientation::Clockwise
    };
    let mut seen_tris: HashSet<TriangleId> = HashSet::new();
    let mut seen_verts: HashSet<VertexId> = HashSet::new();
    let mut frontier: Vec<(VertexId, DVec2)> = Vec::new();
    let mut stack = vec![start];
    seen_tris.insert(start);
    while let Some(t) = stack.pop() {
        let verts = mesh.triangle_vertices(t)?;
        for &v in &verts {
            let p = mesh.position(v)?;
            if !on_side(p) || !seen_verts.insert(v) {
                continue;
            }
            if frontier.iter().any(|&(_, q)| dominates(q, p)) {
                continue;
            }
            frontier.retain(|&(_, q)| !dominates(p, q));
            frontier.push((v, p));
        }
        for k in 0..3 {
            let e = mesh.edge_of(t, k)?;
            let Some(f) = mesh.twin(e)? else { continue };
            let u = f.triangle();
            if seen_tris.contains(&u) {
                continue;
            }
            let [x, y] = mesh.edge_vertices(e)?;
            let (px, py) = (mesh.position(x)?, mesh.position(y)?);
            // The edge a b itself, and edges wholly on the other side.
            if !on_side(px) && !on_side(py) {
                continue;
            }
            // In the shadow of a vertex seen: everything beyond is dominated.
            let shadowed = frontier
                .iter()
                .any(|&(_, q)| dominates(q, px) && dominates(q, py));
            if shadowed {
                continue;
            }
            seen_tris.insert(u);
            stack.push(u);
        }
    }
    Ok(frontier)
}

/// Deletes the open edge `a b` (the endpoints stay): in [`Mode::Any`] by
/// inserting a stabbing segment; in [`Mode::Delaunay`] by removing its
/// constraint (a Delaunay edge is in the triangulation by right), after
/// which flips restore the constrained Delaunay property and the edge
/// stays only if it is Delaunay.
pub(crate) fn delete_open(
    mesh: &mut Mesh,
    a: VertexId,
    b: VertexId,
    mode: Mode,
) -> Result<(), UpdateError> {
    edge::distinct_vertices(mesh, a, b)?;
    let e = mesh
        .find_edge(a, b)?
        .ok_or(MeshError::NoSuchEdge { a, b })?;
    if mode == Mode::Delaunay {
        if !mesh.is_delaunay() {
            return Err(MeshError::NotDelaunay.into());
        }
        if !mesh.is_constrained(e)? {
            return Err(UpdateError::DelaunayEdge { a, b });
        }
        mesh.remove_constraint(a, b)?;
        return Ok(());
    }
    if mesh.is_constrained(e)? {
        return Err(UpdateError::ConstrainedEdge { a, b });
    }
    // find_edge gives a -> b with a finite triangle on its left, or b -> a.
    let [from, to] = mesh.edge_vertices(e)?;
    let (pf, pt) = (mesh.position(from)?, mesh.position(to)?);
    let Some(twin) = mesh.twin(e)? else {
        // A hull edge: every other vertex is on one side.
        return Err(UpdateError::EdgeUnremovable { a, b });
    };
    let left = side_candidates(mesh, pf, pt, Orientation::CounterClockwise, e.triangle())?;
    let right = side_candidates(mesh, pf, pt, Orientation::Clockwise, twin.triangle())?;
    // The flip first: the apexes of the two triangles.
    let apex = |t: TriangleId, k: usize| mesh.triangle_vertices(t).map(|v| v[k]);
    let (c, d) = (
        apex(e.triangle(), e.corner())?,
        apex(twin.triangle(), twin.corner())?,
    );
    let mut pairs: Vec<(VertexId, VertexId)> = vec![(c, d)];
    for &(u, _) in &left {
        for &(w, _) in &right {
            if (u, w) != (c, d) {
                pairs.push((u, w));
            }
        }
    }
    let mut blocked = None;
    for (u, w) in pairs {
        let (pu, pw) = (mesh.position(u)?, mesh.position(w)?);
        if segment_relation(pu, pw, pf, pt) != SegmentRelation::Crossing {
            continue;
        }
        match edge::insert_open(mesh, u, w, Mode::Any) {
            Ok(()) => return Ok(()),
            // Read-only refusal: try another pair.
            Err(UpdateError::Mesh(MeshError::CrossesConstraint { a, b })) => blocked = Some((a, b)),
            Err(other) => return Err(other),
        }
    }
    match blocked {
        Some((x, y)) => Err(UpdateError::StabsCrossConstraints { a, b, c: x, d: y }),
        None => Err(UpdateError::EdgeUnremovable { a, b }),
    }
}
