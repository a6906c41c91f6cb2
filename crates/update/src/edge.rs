//! Edge insertion: the triangles the new edge crosses are removed, and the
//! two edge-visible polygons on its sides are triangulated.

use petal_mesh::edit::{Corner, Edit, InPlace, Replacement};
use petal_mesh::{Mesh, MeshError, VertexId};
use petal_polygon::{make_delaunay, trusted::triangulate_edge_visible};
use petal_predicates::{orient2d, point_on_segment, DVec2, OnSegment, Orientation};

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

/// Savchenko's other way to delete a closed edge `a b` (Section 3.2.1): the
/// hole the two stars leave is cut along the line through the edge, at the
/// two points where the line leaves it (Steiner points, on hole edges); the
/// two halves are edge-visible from the cut and triangulated by the scan;
/// then each Steiner point is removed again, and the hole it leaves, visible
/// from the hole edge it lay on, is triangulated too. Four scans, no vertex
/// deletion. The Steiner points are rounded intersections, so every step
/// is checked and the result goes through `Edit::replace`'s exact checks;
/// `None` (nothing changed) when a check refuses or a case is not handled
/// (a hull endpoint, constraints), for the caller to use two deletions.
pub(crate) fn delete_closed_steiner(
    mesh: &mut Mesh,
    a: VertexId,
    b: VertexId,
) -> Result<Option<()>, UpdateError> {
    use petal_polygon::triangulate_edge_visible as checked_edge_visible;
    if mesh.is_hull_vertex(a)? || mesh.is_hull_vertex(b)? {
        return Ok(None);
    }
    if !mesh.constrained_neighbors(a)?.is_empty() || !mesh.constrained_neighbors(b)?.is_empty() {
        return Ok(None);
    }
    let rotate_to = |ring: Vec<VertexId>, first: VertexId| -> Option<Vec<VertexId>> {
        let k = ring.iter().position(|&x| x == first)?;
        let mut r = ring;
        r.rotate_left(k);
        Some(r)
    };
    // Links: around a from b (ccw): b, c = x1, ..., xk = d; around b from a:
    // a, d = y1, ..., ym = c.
    let (Some(ra), Some(rb)) = (
        rotate_to(mesh.vertex_neighbors(a)?, b),
        rotate_to(mesh.vertex_neighbors(b)?, a),
    ) else {
        return Ok(None);
    };
    let xs = &ra[1..];
    let ys = &rb[1..];
    if xs.len() < 2 || ys.len() < 2 || xs[0] != ys[ys.len() - 1] || xs[xs.len() - 1] != ys[0] {
        return Ok(None);
    }
    let pos = |v: VertexId| mesh.position(v);
    let (pa, pb) = (pos(a)?, pos(b)?);
    // Where the line leaves the hole beyond `from` (going away from `other`),
    // on the link `link` of `from`: the link edge index and the point.
    let exit = |link: &[VertexId],
                from: DVec2,
                other: DVec2|
     -> Result<Option<(usize, Split)>, UpdateError> {
        let far = from + (from - other);
        for i in 0..link.len() - 1 {
            let (u, w) = (pos(link[i])?, pos(link[i + 1])?);
            let (su, sw) = (orient2d(from, far, u), orient2d(from, far, w));
            // The ray leaves between u and w (ccw around `from`): u on its
            // right, w on its left, both ahead of `from`.
            if su == Orientation::Collinear && (u - from).dot(far - from) > 0.0 {
                return Ok(Some((i, Split::AtVertex)));
            }
            if su == Orientation::Clockwise && sw == Orientation::CounterClockwise {
                let d = w - u;
                let denom = (far - from).perp_dot(d);
                if denom == 0.0 {
                    return Ok(None);
                }
                let t = (far - from).perp_dot(u - from) / denom;
                let p = u + d * (-t);
                // A rounding that lands on a vertex is not a Steiner point.
                if p == u || p == w {
                    return Ok(None);
                }
                return Ok(Some((i, Split::Steiner(p))));
            }
        }
        Ok(None)
    };
    let (Some((i1, s1)), Some((i2, s2))) = (exit(ys, pb, pa)?, exit(xs, pa, pb)?) else {
        return Ok(None);
    };
    // Local points: the hole's vertices by handle, then the Steiner points.
    let mut ids: Vec<VertexId> = Vec::new();
    let mut pts: Vec<DVec2> = Vec::new();
    let mut local = |v: VertexId, pts: &mut Vec<DVec2>| -> Result<usize, UpdateError> {
        if let Some(k) = ids.iter().position(|&x| x == v) {
            return Ok(k);
        }
        ids.push(v);
        pts.push(mesh.position(v)?);
        Ok(ids.len() - 1)
    };
    // The hole boundary, ccw: c = x1 .. xk = d, then y2 .. y(m-1).
    let mut cycle: Vec<usize> = Vec::new();
    for &x in xs {
        cycle.push(local(x, &mut pts)?);
    }
    for &y in &ys[1..ys.len() - 1] {
        cycle.push(local(y, &mut pts)?);
    }
    let steiner_or_vertex = |s: Split, at: usize, pts: &mut Vec<DVec2>| -> (usize, bool) {
        match s {
            Split::AtVertex => (at, false),
            Split::Steiner(p) => {
                pts.push(p);
                (pts.len() - 1, true)
            }
        }
    };
    // Positions in the cycle: link edge i of a is cycle[i] -> cycle[i + 1];
    // link edge j of b is cycle[xs.len() - 1 + j] -> next.
    let n = cycle.len();
    let at2 = i2; // the vertex x(i2) or the start of the edge holding p2
    let at1 = (xs.len() - 1 + i1) % n;
    let (p2, new2) = steiner_or_vertex(s2, cycle[at2], &mut pts);
    let (p1, new1) = steiner_or_vertex(s1, cycle[at1], &mut pts);
    // Right half: p2, cycle after at2 .. up to at1 (inclusive), p1.
    let walk = |from: usize, to: usize| -> Vec<usize> {
        let mut out = Vec::new();
        let mut k = (from + 1) % n;
        loop {
            out.push(cycle[k]);
            if k == to {
                break;
            }
            k = (k + 1) % n;
        }
        out
    };
    let mut right = vec![p2];
    right.extend(walk(at2, at1).into_iter().filter(|&x| x != p2 && x != p1));
    right.push(p1);
    let mut left = vec![p1];
    left.extend(walk(at1, at2).into_iter().filter(|&x| x != p1 && x != p2));
    left.push(p2);
    let mut triangles: Vec<[usize; 3]> = Vec::new();
    for half in [&right, &left] {
        let poly: Vec<DVec2> = half.iter().map(|&k| pts[k]).collect();
        let Ok(t) = checked_edge_visible(&poly, poly.len() - 1) else {
            return Ok(None);
        };
        triangles.extend(t.triangles.iter().map(|t| t.map(|k| half[k])));
    }
    // Remove each Steiner point: its triangles leave a chain from the end
    // of the hole edge it lay on back to its start, visible from that edge.
    for (p, is_new, at) in [(p1, new1, at1), (p2, new2, at2)] {
        if !is_new {
            continue;
        }
        let (start, end) = (cycle[at], cycle[(at + 1) % n]);
        let (around, kept): (Vec<[usize; 3]>, Vec<[usize; 3]>) =
            triangles.iter().partition(|t| t.contains(&p));
        let mut next = std::collections::HashMap::new();
        for t in &around {
            let r = t.iter().position(|&v| v == p).unwrap_or(0);
            next.insert(t[(r + 1) % 3], t[(r + 2) % 3]);
        }
        let mut hole = vec![end];
        while *hole.last().unwrap_or(&start) != start {
            let Some(&nx) = hole.last().and_then(|x| next.get(x)) else {
                return Ok(None);
            };
            if hole.len() > around.len() + 1 {
                return Ok(None);
            }
            hole.push(nx);
        }
        let poly: Vec<DVec2> = hole.iter().map(|&k| pts[k]).collect();
        let Ok(t) = checked_edge_visible(&poly, poly.len() - 1) else {
            return Ok(None);
        };
        triangles = kept;
        triangles.extend(t.triangles.iter().map(|t| t.map(|k| hole[k])));
    }
    // Everything is on the hole's own vertices now: one checked replacement.
    let mut old: Vec<[Corner; 3]> = Vec::new();
    for w in ra
        .windows(2)
        .chain(std::iter::once(&[ra[ra.len() - 1], ra[0]][..]))
    {
        old.push([
            Corner::Vertex(a),
            Corner::Vertex(w[0]),
            Corner::Vertex(w[1]),
        ]);
    }
    for w in rb
        .windows(2)
        .chain(std::iter::once(&[rb[rb.len() - 1], rb[0]][..]))
    {
        if w.contains(&a) {
            continue;
        }
        old.push([
            Corner::Vertex(b),
            Corner::Vertex(w[0]),
            Corner::Vertex(w[1]),
        ]);
    }
    if triangles.iter().flatten().any(|&k| k >= ids.len()) {
        return Ok(None);
    }
    let fresh: Vec<[Corner; 3]> = triangles
        .iter()
        .map(|t| t.map(|k| Corner::Vertex(ids[k])))
        .collect();
    match mesh.replace(&Replacement {
        old: &old,
        new: &fresh,
        insert: None,
        delete: &[a, b],
        keeps_delaunay: false,
    }) {
        Ok(_) => Ok(Some(())),
        Err(MeshError::BadReplacement { .. }) => Ok(None),
        Err(e) => Err(e.into()),
    }
}

/// Where the line through the deleted edge leaves the hole.
#[derive(Clone, Copy, Debug)]
enum Split {
    /// Exactly through a hole vertex: no Steiner point needed.
    AtVertex,
    /// Through the inside of a hole edge, at this (rounded) point.
    Steiner(DVec2),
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
