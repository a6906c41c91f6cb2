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
