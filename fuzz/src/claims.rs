//! Whether what an error says is so, decided by the oracle's own means.

use petal_mesh::{MeshError, VertexId};
use petal_predicates::DVec2;
use petal_update::UpdateError;

use crate::case::Op;
use crate::ops::{out_of_range, Run};
use crate::oracle::{orient, piece, properly_cross, unkey, Facts, Piece};

/// Whether what the error says is so, decided here.
pub(crate) fn claim_holds(run: &Run, f: &Facts, op: &Op, e: &UpdateError) -> Result<(), String> {
    let bad = |what: &str| Err(format!("{op:?}: the error `{e}` is not so: {what}"));
    let edge_between = |a: VertexId, b: VertexId| -> Result<Option<Piece>, String> {
        let pc = piece(run.pos(a.index())?, run.pos(b.index())?);
        Ok(f.edges.contains(&pc).then_some(pc))
    };
    let endpoints = |op: &Op| -> Option<(DVec2, DVec2)> {
        let pos = |i: usize| run.handle(i).and_then(|v| run.mesh.position(v).ok());
        match *op {
            Op::InsertEdge(i, j, _) | Op::Splitting(i, j) => Some((pos(i)?, pos(j)?)),
            Op::InsertClosedEdge(p, q, _) => Some((p, q)),
            _ => None,
        }
    };
    match e {
        UpdateError::Mesh(MeshError::DuplicateVertex { x, y, existing }) => {
            if run.pos(existing.index())? != DVec2::new(*x, *y) {
                return bad("no vertex there");
            }
        }
        UpdateError::Mesh(MeshError::BadPoint(_)) => {
            let pts: Vec<DVec2> = match *op {
                Op::InsertVertex(p, _) => vec![p],
                Op::InsertClosedEdge(p, q, _) => vec![p, q],
                _ => vec![],
            };
            if !pts.iter().any(|p| out_of_range(p.x) || out_of_range(p.y)) {
                return bad("the point is in range");
            }
        }
        UpdateError::Mesh(MeshError::StaleVertex { .. }) => {
            let used = crate::ops::handles_of(op);
            if !used
                .iter()
                .any(|&i| !run.alive.get(i).copied().unwrap_or(false))
            {
                return bad("every handle is live");
            }
        }
        UpdateError::Mesh(MeshError::CrossesConstraint { a, b }) => {
            let pc = edge_between(*a, *b)?.ok_or("no such edge")?;
            let Some((p, q)) = endpoints(op) else {
                return bad("not an edge insertion");
            };
            let (x, y) = (unkey(pc.0), unkey(pc.1));
            if !f.constraints.contains(&pc) || !properly_cross(p, q, x, y) {
                return bad("the segment does not cross that constraint");
            }
        }
        UpdateError::VertexInConstraint { vertex, other } => {
            let pc = edge_between(*vertex, *other)?;
            if !pc.is_some_and(|pc| f.constraints.contains(&pc)) {
                return bad("no constraint between them");
            }
        }
        UpdateError::ConstrainedEdge { a, b } => {
            if !edge_between(*a, *b)?.is_some_and(|pc| f.constraints.contains(&pc)) {
                return bad("not a constraint");
            }
        }
        UpdateError::DelaunayEdge { a, b } => {
            if edge_between(*a, *b)?.is_none_or(|pc| f.constraints.contains(&pc)) {
                return bad("not an unconstrained edge");
            }
        }
        UpdateError::Mesh(MeshError::NoSuchEdge { a, b }) => {
            if edge_between(*a, *b)?.is_some() {
                return bad("the edge exists");
            }
        }
        UpdateError::EdgeUnremovable { a, b } => {
            let (pa, pb) = (run.pos(a.index())?, run.pos(b.index())?);
            for &p in &f.vertices {
                for &q in &f.vertices {
                    if properly_cross(pa, pb, p, q) {
                        return bad("a segment between two other vertices crosses it");
                    }
                }
            }
        }
        UpdateError::StabsCrossConstraints { a, b, .. } => {
            // Every segment between two vertices that crosses a - b crosses
            // a constraint too.
            let (pa, pb) = (run.pos(a.index())?, run.pos(b.index())?);
            for &p in &f.vertices {
                for &q in &f.vertices {
                    if properly_cross(pa, pb, p, q)
                        && !f
                            .constraints
                            .iter()
                            .any(|&(x, y)| properly_cross(p, q, unkey(x), unkey(y)))
                    {
                        return bad(&format!("{p} - {q} crosses it and no constraint"));
                    }
                }
            }
        }
        UpdateError::SameVertex { .. } | UpdateError::SamePoint { .. } => {}
        UpdateError::NoTriangles => {
            if !f.triangles.is_empty() {
                return bad("the mesh has triangles");
            }
        }
        UpdateError::Mesh(MeshError::NotDelaunay) => {
            if run.mesh.is_delaunay() {
                return bad("the mesh claims Delaunay");
            }
        }
        UpdateError::Mesh(MeshError::SeparatesRegions { a, b, left, right }) => {
            let pc = edge_between(*a, *b)?.ok_or("no such edge")?;
            let regions = &f.edge_regions[&pc];
            if left == right || !f.constraints.contains(&pc) {
                return bad("not a constraint between two regions");
            }
            if regions.len() == 2 && regions[0] == regions[1] {
                return bad("the same region on both sides");
            }
        }
        UpdateError::Mesh(MeshError::ConstraintWouldVanish { vertex, a, b }) => {
            let mut gone = vec![run.pos(vertex.index())?];
            // A closed edge goes with both ends: the claim is about what is
            // left after both.
            if let Op::DeleteClosedEdge(i, j, _) | Op::DeleteClosedSteiner(i, j) = *op {
                for k in [i, j] {
                    if let Some(p) = run.handle(k).and_then(|v| run.mesh.position(v).ok()) {
                        gone.push(p);
                    }
                }
            }
            let pc = edge_between(*a, *b)?.ok_or("no such edge")?;
            let rest: Vec<DVec2> = f
                .vertices
                .iter()
                .copied()
                .filter(|p| !gone.contains(p))
                .collect();
            let collinear =
                rest.len() < 3 || rest.iter().all(|&p| orient(rest[0], rest[1], p) == 0.0);
            if !f.constraints.contains(&pc) || !collinear {
                return bad("the rest is not collinear, or no such constraint");
            }
        }
        UpdateError::CrossingOutOfRange { x, y, .. } => {
            if !out_of_range(*x) && !out_of_range(*y) {
                return bad("the crossing is in range");
            }
        }
        // A region boundary that cannot be rerouted: true when another
        // constraint comes within rounding of it away from a shared end
        // (nearly collinear constraints, as near-degenerate input makes).
        UpdateError::RegionBoundaryCrowded { a, b } => {
            let (pa, pb) = (run.pos(a.index())?, run.pos(b.index())?);
            let scale = pa.abs().max_element().max(pb.abs().max_element());
            let tol = scale * 2f64.powi(-30);
            let dist = |p: DVec2, x: DVec2, y: DVec2| {
                let d = y - x;
                let t = ((p - x).dot(d) / d.length_squared()).clamp(0.0, 1.0);
                (x + d * t - p).length()
            };
            let crowded = f.constraints.iter().any(|&(x, y)| {
                let (x, y) = (unkey(x), unkey(y));
                if (x, y) == (pa, pb) || (x, y) == (pb, pa) {
                    return false;
                }
                [(x, pa, pb), (y, pa, pb), (pa, x, y), (pb, x, y)]
                    .iter()
                    .any(|&(p, s, t)| p != s && p != t && dist(p, s, t) <= tol)
            });
            if !crowded {
                return bad("no other constraint comes that close to the boundary");
            }
        }
        // A bounded refusal of the crossing splits: legitimate, but worth a
        // look when it appears.
        UpdateError::CrossingsDidNotSettle { .. } => {
            return Err(format!("{op:?}: {e} (a cascade the bounds refused)"));
        }
        other => return Err(format!("{op:?}: unexpected error `{other}`")),
    }
    Ok(())
}
