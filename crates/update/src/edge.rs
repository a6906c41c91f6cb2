//! Edge insertion: the triangles the new edge crosses are removed, and the
//! two edge-visible polygons on its sides are triangulated.

use petal_mesh::{Corner, Mesh, MeshError, Replacement, VertexId};
use petal_polygon::{make_delaunay, trusted::triangulate_edge_visible};
use petal_predicates::{orient2d, point_on_segment, DVec2, OnSegment, Orientation};

use crate::{Mode, UpdateError};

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

fn internal(why: &str) -> UpdateError {
    MeshError::BadReplacement {
        why: format!("internal: {why}"),
    }
    .into()
}

/// Walks the segment from vertex `a` to vertex `b` through the mesh,
/// splitting it at the vertices that lie on it. Read-only.
///
/// # Errors
/// [`UpdateError::CrossesConstraint`] at the first constrained edge the
/// segment crosses.
pub(crate) fn walk(mesh: &Mesh, a: VertexId, b: VertexId) -> Result<Vec<Piece>, UpdateError> {
    let pos = |v: VertexId| mesh.try_position(v);
    let pb = pos(b)?;
    let mut pieces = Vec::new();
    let mut s = a;
    // Each step moves into a new triangle or to a new vertex along the
    // segment; the guard stops a corrupted mesh from looping.
    let mut guard = 2 * (mesh.triangle_count() + mesh.vertex_count()) + 8;
    while s != b {
        let ps = pos(s)?;
        let mut along = None;
        let mut wedge = None;
        for t in mesh.incident_triangles(s)? {
            let mut v = mesh.triangle_vertices(t)?;
            let k = v
                .iter()
                .position(|&x| x == s)
                .ok_or_else(|| internal("ring"))?;
            v.rotate_left(k);
            let (x, y) = (v[1], v[2]);
            for c in [x, y] {
                if matches!(
                    point_on_segment(pos(c)?, ps, pb),
                    OnSegment::AtEnd | OnSegment::Interior
                ) {
                    along = Some(c);
                }
            }
            if orient2d(ps, pos(x)?, pb) == Orientation::CounterClockwise
                && orient2d(ps, pos(y)?, pb) == Orientation::Clockwise
            {
                wedge = Some((t, x, y));
            }
        }
        if let Some(c) = along {
            // The edge s -> c is already there and lies on the segment.
            pieces.push(Piece {
                start: s,
                end: c,
                triangles: Vec::new(),
                left: Vec::new(),
                right: Vec::new(),
            });
            s = c;
            continue;
        }
        let (t, mut x, mut y) = wedge.ok_or_else(|| internal("no triangle at the start"))?;
        let mut piece = Piece {
            start: s,
            end: s,
            triangles: vec![mesh.triangle_vertices(t)?],
            left: vec![y],
            right: vec![x],
        };
        let mut cur = t;
        loop {
            guard = guard
                .checked_sub(1)
                .ok_or_else(|| internal("walk did not end"))?;
            let verts = mesh.triangle_vertices(cur)?;
            let k = verts
                .iter()
                .position(|&c| c != x && c != y)
                .ok_or_else(|| internal("crossed edge"))?;
            let e = mesh.edge_of(cur, k)?;
            if mesh.is_constrained(e) {
                return Err(UpdateError::CrossesConstraint {
                    a: x.index(),
                    b: y.index(),
                });
            }
            let f = mesh.twin(e).ok_or_else(|| internal("left the hull"))?;
            let next = mesh.triangle_vertices(f.triangle())?;
            let z = next[f.corner()];
            piece.triangles.push(next);
            cur = f.triangle();
            match orient2d(ps, pb, pos(z)?) {
                Orientation::CounterClockwise => {
                    piece.left.push(z);
                    y = z;
                }
                Orientation::Clockwise => {
                    piece.right.push(z);
                    x = z;
                }
                Orientation::Collinear => {
                    piece.end = z;
                    break;
                }
            }
        }
        s = piece.end;
        pieces.push(piece);
    }
    Ok(pieces)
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
            .map(|&v| mesh.try_position(v))
            .collect::<Result<_, _>>()?;
        let mut tris = triangulate_edge_visible(&pts, 0)?.triangles;
        if mode == Mode::Delaunay {
            make_delaunay(&pts, &mut tris).map_err(|d| internal(&d.to_string()))?;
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
    mesh.try_position(a)?;
    mesh.try_position(b)?;
    if a == b {
        return Err(UpdateError::SameVertex { vertex: a.index() });
    }
    if mesh.triangle_count() == 0 {
        return Err(UpdateError::NoTriangles);
    }
    if mode == Mode::Delaunay && !mesh.is_delaunay() {
        return Err(MeshError::NotDelaunay.into());
    }
    if mode == Mode::Delaunay {
        // In place, by Anglada's recursion on both sides (no flips); it
        // declines, changing nothing, where the general method is needed.
        match mesh.insert_segment_delaunay(a, b) {
            Ok(true) => return Ok(()),
            Ok(false) => {}
            Err(MeshError::CrossesConstraint { a, b }) => {
                return Err(UpdateError::CrossesConstraint { a, b })
            }
            Err(e) => return Err(e.into()),
        }
    }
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
            delete: None,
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
            if let Some(f) = mesh.twin(e) {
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
                if let Some(e) = mesh.find_edge(a, b) {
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
            let (pa, pb) = (mesh.try_position(a)?, mesh.try_position(b)?);
            if mesh.is_constrained(e) && segment_relation(p, q, pa, pb) == SegmentRelation::Crossing
            {
                return Ok(Some((a, b)));
            }
            if let Some(f) = mesh.twin(e) {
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

/// Inserts the edge between two new points (the seed's "closed" edge):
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
        return Err(UpdateError::CrossesConstraint {
            a: a.index(),
            b: b.index(),
        });
    }
    let vertex_at = |m: &mut Mesh, x: DVec2| -> Result<VertexId, UpdateError> {
        match m.insert_vertex(x, mode) {
            Ok(v) => Ok(v),
            Err(UpdateError::Mesh(MeshError::DuplicateVertex { existing, .. })) => m
                .vertex(existing)
                .ok_or_else(|| internal("duplicate without a vertex")),
            Err(e) => Err(e),
        }
    };
    let a = vertex_at(mesh, p)?;
    let b = vertex_at(mesh, q)?;
    insert_open(mesh, a, b, mode)?;
    Ok((a, b))
}

/// Deletes an edge with both its endpoints (the seed's "closed" edge), the
/// straightforward way: two vertex deletions. A constraint on the edge
/// itself goes with it; other constraints at the endpoints are refused.
pub(crate) fn delete_closed(
    mesh: &mut Mesh,
    a: VertexId,
    b: VertexId,
    mode: Mode,
) -> Result<(), UpdateError> {
    use crate::Update;
    mesh.try_position(a)?;
    mesh.try_position(b)?;
    if a == b {
        return Err(UpdateError::SameVertex { vertex: a.index() });
    }
    if mode == Mode::Delaunay && !mesh.is_delaunay() && mesh.triangle_count() > 0 {
        return Err(MeshError::NotDelaunay.into());
    }
    let e = mesh.find_edge(a, b).ok_or(MeshError::NoSuchEdge {
        a: a.index(),
        b: b.index(),
    })?;
    // Every refusal is decided before the first change.
    for (v, other) in [(a, b), (b, a)] {
        for w in mesh.vertex_neighbors(v)? {
            if w == other {
                continue;
            }
            if let Some(f) = mesh.find_edge(v, w) {
                if mesh.is_constrained(f) {
                    return Err(UpdateError::VertexInConstraint {
                        vertex: v.index(),
                        other: w.index(),
                    });
                }
            }
        }
    }
    let _ = e;
    crate::vertex::delete_allowing(mesh, a, mode, Some(b))?;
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
    let pb = mesh.try_position(b)?;
    let mut out = Vec::new();
    let mut s = a;
    let mut guard = mesh.vertex_count() + 1;
    while s != b {
        guard = guard
            .checked_sub(1)
            .ok_or_else(|| internal("segment walk"))?;
        let ps = mesh.try_position(s)?;
        let next = mesh
            .vertex_neighbors(s)?
            .into_iter()
            .find(|&c| {
                mesh.try_position(c).is_ok_and(|pc| {
                    matches!(
                        point_on_segment(pc, ps, pb),
                        OnSegment::AtEnd | OnSegment::Interior
                    )
                })
            })
            .ok_or_else(|| internal("the segment is not in the mesh"))?;
        out.push((s, next));
        s = next;
    }
    Ok(out)
}
