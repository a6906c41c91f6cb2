//! Boundary markers as Triangle 1.6 assigns them for `-p`, so that readers
//! written for Triangle's files find what they expect:
//!
//! * a vertex keeps its input marker; a vertex with marker 0 takes the
//!   marker of the first segment (in input order) that passes through it
//!   (Triangle's `insertsubseg`), and a vertex added where segments cross
//!   therefore takes the marker of the first of them;
//! * a piece of segment takes the marker of the first segment over it with
//!   a marker other than 0;
//! * a segment on the domain's boundary (beside an eaten triangle or the
//!   outside) whose marker is 0 gets 1, and so do its ends (Triangle's
//!   `plague`); with `-c` every hull edge is a segment, marked 1 if it had
//!   no marker, its ends too (`markhull`).
//!
//! The results go into the mesh's vertex and edge markers, which the
//! writers read.

use petal_mesh::{Mesh, VertexId};
use petal_predicates::DVec2;

/// The vertices of the constrained path from `a` to `b` that follows the
/// input segment `a b` (straight, or bent through crossing vertices by the
/// snap radius): at each vertex, the constrained neighbour next along the
/// segment and near it.
fn constrained_path(mesh: &Mesh, a: VertexId, b: VertexId) -> Option<Vec<VertexId>> {
    let (pa, pb) = (mesh.position(a).ok()?, mesh.position(b).ok()?);
    let d = pb - pa;
    let len2 = d.length_squared();
    if len2 == 0.0 {
        return None;
    }
    let along = |p: DVec2| (p - pa).dot(d) / len2;
    let off = |p: DVec2| (pa + d * along(p).clamp(0.0, 1.0) - p).length();
    let tol = pa.abs().max_element().max(pb.abs().max_element()) * 2f64.powi(-40);
    let mut path = vec![a];
    let mut at = a;
    let mut t = 0.0;
    while at != b {
        if path.len() > mesh.vertex_count() {
            return None;
        }
        let next = mesh
            .constrained_neighbors(at)
            .ok()?
            .into_iter()
            .filter_map(|w| {
                let p = mesh.position(w).ok()?;
                let tw = along(p);
                (tw > t && (w == b || off(p) <= tol)).then_some((tw, w))
            })
            .min_by(|x, y| x.0.total_cmp(&y.0))?;
        t = next.0;
        at = next.1;
        path.push(at);
    }
    Some(path)
}

/// Sets Triangle's markers on a mesh built from a `.poly` file: `segments`
/// are its input segments (ends as mesh vertices) with their markers, in
/// input order; vertex markers from the input are on the mesh already.
pub(crate) fn assign_pslg_markers(
    mesh: &mut Mesh,
    segments: &[(VertexId, VertexId, i32)],
    convex_hull: bool,
) {
    let mut piece_marked: std::collections::HashSet<(VertexId, VertexId)> = Default::default();
    let key = |a: VertexId, b: VertexId| (a.min(b), a.max(b));
    for &(a, b, m) in segments {
        if a == b {
            continue;
        }
        let Some(path) = constrained_path(mesh, a, b) else {
            continue;
        };
        for &v in &path {
            if mesh.vertex_marker(v) == Ok(0) {
                let _ = mesh.set_vertex_marker(v, m);
            }
        }
        for w in path.windows(2) {
            let k = key(w[0], w[1]);
            if m != 0 && !piece_marked.contains(&k) {
                piece_marked.insert(k);
                let _ = mesh.set_edge_marker(w[0], w[1], m);
            }
        }
    }
    // The domain's boundary: constrained edges with a domain triangle on
    // one side and an eaten one (or the outside) on the other.
    let in_domain = |mesh: &Mesh, t: petal_mesh::TriangleId| {
        mesh.triangle_region(t)
            .is_ok_and(|r| r != Mesh::OUTSIDE_REGION)
    };
    let mut boundary = Vec::new();
    for e in mesh.edges() {
        if mesh.is_constrained(e) != Ok(true) {
            continue;
        }
        let here = in_domain(mesh, e.triangle());
        let there = mesh
            .twin(e)
            .ok()
            .flatten()
            .is_some_and(|f| in_domain(mesh, f.triangle()));
        if here != there {
            if let Ok([a, b]) = mesh.edge_vertices(e) {
                boundary.push((a, b));
            }
        }
    }
    if convex_hull {
        let hull = mesh.hull();
        for k in 0..hull.len() {
            boundary.push((hull[k], hull[(k + 1) % hull.len()]));
        }
    }
    for (a, b) in boundary {
        if mesh.edge_marker(a, b).unwrap_or(0) == 0 {
            let _ = mesh.set_edge_marker(a, b, 1);
        }
        for v in [a, b] {
            if mesh.vertex_marker(v) == Ok(0) {
                let _ = mesh.set_vertex_marker(v, 1);
            }
        }
    }
}
