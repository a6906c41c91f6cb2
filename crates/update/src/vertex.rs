//! Vertex insertion and deletion.

use petal_mesh::edit::{Corner, Edit, InPlace, Replacement};
use petal_mesh::{Location, Mesh, MeshError, Refusal, VertexId};
use petal_polygon::{make_delaunay, triangulate_star_shaped, trusted::three_coins_chain};
use petal_predicates::{check_points, orient2d, DVec2, Orientation};

use crate::{Internal, Mode, UpdateError};

/// Savchenko's insertion: the point joined to what contains it.
pub(crate) fn insert_any(mesh: &mut Mesh, p: DVec2) -> Result<VertexId, UpdateError> {
    check_points(&[p]).map_err(MeshError::from)?;
    if mesh.triangle_count() == 0 {
        // The collinear chain, or the first fan: the only triangulation.
        return Ok(mesh.insert_delaunay(p)?);
    }
    let at = Corner::Vertex;
    let new = Corner::New;
    let (old, fresh): (Vec<[Corner; 3]>, Vec<[Corner; 3]>) = match mesh.locate_for_update(p) {
        Location::OnVertex(v) => {
            return Err(MeshError::DuplicateVertex {
                x: p.x,
                y: p.y,
                existing: v,
            }
            .into())
        }
        Location::InTriangle(t) => {
            let [a, b, c] = mesh.triangle_vertices(t)?.map(at);
            (vec![[a, b, c]], vec![[a, b, new], [b, c, new], [c, a, new]])
        }
        Location::OnEdge(e) => {
            // Triangle (c, a, b) with the edge a -> b; the other side is
            // (d, b, a), d the infinite vertex across a hull edge.
            let [a, b] = mesh.edge_vertices(e)?.map(at);
            let c = at(mesh.triangle_vertices(e.triangle())?[e.corner()]);
            let d = match mesh.twin(e)? {
                Some(f) => at(mesh.triangle_vertices(f.triangle())?[f.corner()]),
                None => Corner::Infinite,
            };
            (
                vec![[c, a, b], [d, b, a]],
                vec![[c, a, new], [c, new, b], [d, b, new], [d, new, a]],
            )
        }
        Location::OutsideHull(e) => {
            let [a, b] = mesh.edge_vertices(e)?;
            let chain = visible_hull_chain(mesh, a, b, p)?;
            let mut old = Vec::with_capacity(chain.len() + 1);
            let mut fresh = Vec::with_capacity(chain.len() + 2);
            for w in chain.windows(2) {
                let (x, y) = (at(w[0]), at(w[1]));
                old.push([y, x, Corner::Infinite]);
                fresh.push([y, x, new]);
            }
            let (first, last) = (at(chain[0]), at(chain[chain.len() - 1]));
            fresh.push([new, first, Corner::Infinite]);
            fresh.push([last, new, Corner::Infinite]);
            (old, fresh)
        }
        Location::NoTriangles => return Ok(mesh.insert_delaunay(p)?),
    };
    let v = mesh.replace(&Replacement {
        old: &old,
        new: &fresh,
        insert: Some(p),
        delete: &[],
        keeps_delaunay: false,
    })?;
    v.ok_or(UpdateError::Internal(Internal::NoVertexInserted))
}

/// The hull vertices from the lower to the upper line of support through
/// `p`, counter-clockwise: every hull edge between them has `p` strictly on
/// its outer side. `a -> b` is one such edge.
fn visible_hull_chain(
    mesh: &Mesh,
    a: VertexId,
    b: VertexId,
    p: DVec2,
) -> Result<Vec<VertexId>, MeshError> {
    let sees = |x: VertexId, y: VertexId| -> Result<bool, MeshError> {
        Ok(orient2d(mesh.position(x)?, mesh.position(y)?, p) == Orientation::Clockwise)
    };
    // For a hull vertex, vertex_neighbors runs from the next hull vertex to
    // the previous one.
    let next = |x: VertexId| -> Result<VertexId, MeshError> {
        mesh.vertex_neighbors(x)?
            .first()
            .copied()
            .ok_or(MeshError::StaleVertex { vertex: x })
    };
    let prev = |x: VertexId| -> Result<VertexId, MeshError> {
        mesh.vertex_neighbors(x)?
            .last()
            .copied()
            .ok_or(MeshError::StaleVertex { vertex: x })
    };
    let limit = mesh.hull_len();
    let mut forward = vec![a, b];
    while forward.len() <= limit {
        let x = forward[forward.len() - 1];
        let y = next(x)?;
        if !sees(x, y)? {
            break;
        }
        forward.push(y);
    }
    let mut backward = Vec::new();
    let mut x = a;
    while forward.len() + backward.len() <= limit {
        let y = prev(x)?;
        if !sees(y, x)? {
            break;
        }
        backward.push(y);
        x = y;
    }
    backward.reverse();
    backward.extend(forward);
    Ok(backward)
}

/// Deletion, in either form.
pub(crate) fn delete(mesh: &mut Mesh, v: VertexId, mode: Mode) -> Result<(), UpdateError> {
    delete_allowing(mesh, v, mode, &[])
}

/// Deletion; the constraints from `v` to the vertices in `allowed` may go
/// with it.
pub(crate) fn delete_allowing(
    mesh: &mut Mesh,
    v: VertexId,
    mode: Mode,
    allowed: &[VertexId],
) -> Result<(), UpdateError> {
    let kernel = mesh.position(v)?;
    if mode == Mode::Delaunay && !mesh.is_delaunay() && mesh.triangle_count() > 0 {
        return Err(MeshError::NotDelaunay.into());
    }
    // The common case in place: an interior vertex without constraints,
    // by flips (declines, changing nothing, for every other case).
    if mode == Mode::Delaunay && mesh.delete_interior_vertex_delaunay(v)? == InPlace::Done {
        return Ok(());
    }
    // Constraints at v would have to go with it: refused (the caller
    // removes them first if that is what it wants).
    if let Some(&w) = mesh
        .constrained_neighbors(v)?
        .iter()
        .find(|w| !allowed.contains(w))
    {
        return Err(UpdateError::VertexInConstraint {
            vertex: v,
            other: w,
        });
    }
    // The constraints at v that go with it must not be region boundaries.
    for &w in allowed {
        if let Some((left, right)) = mesh.separated_regions(v, w).unwrap_or(None) {
            return Err(MeshError::SeparatesRegions {
                a: v,
                b: w,
                left,
                right,
            }
            .into());
        }
    }
    let ring = mesh.vertex_neighbors(v)?;
    let own = mesh.incident_triangles(v)?.len();
    if own == mesh.triangle_count() {
        // Every triangle has v as a corner: if the others are collinear
        // nothing is left but their chain.
        match mesh.delete_vertex_leaving_chain(v) {
            Ok(()) => return Ok(()),
            Err(MeshError::BadReplacement(Refusal::TrianglesRemain)) => {}
            Err(e) => return Err(e.into()),
        }
    }
    let pts: Vec<DVec2> = ring
        .iter()
        .map(|&x| mesh.position(x))
        .collect::<Result<_, _>>()?;
    let at = |i: usize| Corner::Vertex(ring[i]);
    let me = Corner::Vertex(v);
    let m = ring.len();
    let mut old: Vec<[Corner; 3]> = Vec::with_capacity(m + 2);
    let mut fresh: Vec<[Corner; 3]> = Vec::with_capacity(m);
    if mesh.is_hull_vertex(v)? {
        // ring = [w, ..., u]: the hull runs u -> v -> w.
        for i in 0..m - 1 {
            old.push([me, at(i), at(i + 1)]);
        }
        old.push([me, at(m - 1), Corner::Infinite]);
        old.push([at(0), me, Corner::Infinite]);
        let (hull, mut tris) = three_coins_chain(&pts);
        if mode == Mode::Delaunay {
            make_delaunay(&pts, &mut tris)
                .map_err(|d| UpdateError::Internal(Internal::HoleDefect(d)))?;
        }
        fresh.extend(tris.iter().map(|t| t.map(at)));
        // New hull edges run from later to earlier chain vertices.
        for w in hull.windows(2) {
            fresh.push([at(w[0]), at(w[1]), Corner::Infinite]);
        }
    } else {
        for i in 0..m {
            old.push([me, at(i), at((i + 1) % m)]);
        }
        let mut tris = triangulate_star_shaped(&pts, kernel)?.triangles;
        if mode == Mode::Delaunay {
            make_delaunay(&pts, &mut tris)
                .map_err(|d| UpdateError::Internal(Internal::HoleDefect(d)))?;
        }
        fresh.extend(tris.iter().map(|t| t.map(at)));
    }
    mesh.replace(&Replacement {
        old: &old,
        new: &fresh,
        insert: None,
        delete: &[v],
        keeps_delaunay: mode == Mode::Delaunay,
    })?;
    if mode == Mode::Delaunay {
        // The hole is constrained Delaunay inside; across its boundary it
        // is too, unless a constraint went with the vertex and uncovered
        // vertices it used to hide. Lawson's flips from the boundary settle
        // it (no flip at all in the usual case).
        let link: Vec<(VertexId, VertexId)> =
            (0..m).map(|i| (ring[i], ring[(i + 1) % m])).collect();
        mesh.legalize_edges(&link);
    }
    Ok(())
}
