//! Where two constraints cross: the one rule behind
//! [`Update::insert_edge_splitting_crossings`](crate::Update::insert_edge_splitting_crossings)
//! and [`build_pslg`](crate::pslg::build_pslg) with
//! [`Crossings::Split`](crate::pslg::Crossings::Split).
//!
//! The exact crossing of two segments is rarely a pair of doubles, so the
//! vertex put there misses both lines by the rounding, and each segment
//! bends through it. Left alone, the bends start cascades: a third segment
//! through the same exact point crosses the bent pieces a hair away from
//! the first vertex and makes a second one there, with slivers of area
//! 1e-17 between them, and so on. petal rounds crossings the way snap
//! rounding does (Hobby; Guibas and Marimont), with a *snap radius* `h`
//! relative to the coordinates involved (2^-46 of the largest magnitude of
//! the four endpoints, about 64 units in the last place):
//!
//! 1. The crossing point is the double nearest the exact intersection
//!    ([`line_intersection`]): each coordinate within half an ulp.
//! 2. If a vertex lies within `h` of it (in the max norm: the crossing's
//!    *hot pixel*), the crossing is that vertex: no new vertex, and both
//!    segments are routed through it. The vertices looked at are the four
//!    endpoints and those of the triangles around the point.
//! 3. A new crossing vertex reroutes through itself every constrained edge
//!    that passes within `h` of it (the edges of its star's link: any edge
//!    that comes that close ends in, or bounds, the star).
//!
//! What it guarantees: every segment passes through each vertex created on
//! it, and bends by at most `h` from its pieces' straight lines; no two
//! vertices created at crossings are within `h` of each other or of a
//! vertex near them; three or more segments through one exact point meet at
//! one vertex. The work is bounded: each step inserts a piece, or routes
//! two pieces through an existing vertex, or creates a vertex at a crossing
//! farther than `h` from the vertices near it; callers cap the number of
//! vertices and steps (see their docs) and answer a typed error, with the
//! mesh unchanged, rather than run on.

use petal_mesh::{Location, Mesh, MeshError, VertexId};
use petal_predicates::{check_point, line_intersection, orient2d, DVec2, Orientation};

use crate::{Internal, Mode, Update, UpdateError};

/// The outcome of [`resolve`]: both segments now go through `vertex`.
pub(crate) struct Crossing {
    pub vertex: VertexId,
    /// Whether `vertex` is new (else an existing vertex within the snap
    /// radius).
    pub created: bool,
    /// Constraints taken out, whose halves `x vertex` and `vertex y` the
    /// caller inserts (with the boundary marker given): the crossed one,
    /// and those rule 3 routes through a new vertex. Only constraints
    /// inside one region are taken out this way.
    pub deferred: Vec<(VertexId, VertexId, i32)>,
    /// Constraints between two regions, routed through `vertex` in place
    /// (their halves inserted first, the sliver between the halves and the
    /// old edge given to the far side's region, then the old edge freed),
    /// with the constrained pieces that replace each.
    pub placed: Vec<Rerouted>,
}

/// A constraint (its old ends) and the constrained pieces now in its place.
pub(crate) type Rerouted = ((VertexId, VertexId), Vec<(VertexId, VertexId)>);

/// The snap radius for a crossing among these points: 2^-46 of their
/// largest coordinate magnitude (a small multiple of the rounding there).
pub(crate) fn snap_radius(points: &[DVec2]) -> f64 {
    let m = points
        .iter()
        .map(|p| p.abs().max_element())
        .fold(0.0, f64::max);
    m * (2.0f64).powi(-46)
}

fn internal(what: Internal) -> UpdateError {
    UpdateError::Internal(what)
}

/// The segment `u w` crosses the constraint `cx cy`: puts a vertex at their
/// crossing (rules 1-3 of the module docs) and routes the constraint
/// through it. The caller inserts the pieces `u v` and `v w` and the halves
/// of the deferred constraints. Run inside a transaction: on an error the
/// mesh may be part-changed.
pub(crate) fn resolve(
    mesh: &mut Mesh,
    u: VertexId,
    w: VertexId,
    cx: VertexId,
    cy: VertexId,
) -> Result<Crossing, UpdateError> {
    let ends = [
        mesh.position(u)?,
        mesh.position(w)?,
        mesh.position(cx)?,
        mesh.position(cy)?,
    ];
    let h = snap_radius(&ends);
    let x = line_intersection(ends[0], ends[1], ends[2], ends[3])
        .ok_or_else(|| internal(Internal::ParallelCrossing))?;
    let snapped = nearest_vertex(mesh, x, h, &[u, w, cx, cy]);
    if snapped.is_none() {
        // Refused before the first change: a crossing outside the range
        // the exact predicates accept.
        check_point(x).map_err(|source| UpdateError::CrossingOutOfRange {
            a: u,
            b: w,
            c: cx,
            d: cy,
            x: x.x,
            y: x.y,
            source,
        })?;
    }
    let mut out = Crossing {
        vertex: cx,
        created: false,
        deferred: Vec::new(),
        placed: Vec::new(),
    };
    let between_regions = mesh.separated_regions(cx, cy)?;
    if between_regions.is_none() {
        out.deferred.push(take_out(mesh, cx, cy)?);
    }
    let (vertex, created) = match snapped {
        Some(v) => (v, false),
        None => match mesh.insert_vertex(x, Mode::Delaunay) {
            Ok(v) => (v, true),
            Err(UpdateError::Mesh(MeshError::DuplicateVertex { existing, .. })) => {
                if !mesh.contains(existing) {
                    return Err(internal(Internal::SnappedToNothing));
                }
                (existing, false)
            }
            Err(e) => return Err(e),
        },
    };
    out.vertex = vertex;
    out.created = created;
    // A new vertex exactly on another constraint splits it as it goes in
    // (the insertion keeps both halves constrained, with the marker): the
    // caller is told, as for a reroute.
    if created {
        let on: Vec<VertexId> = mesh.constrained_neighbors(vertex)?;
        if let [x, y] = on[..] {
            if !([x, y] == [cx, cy] || [x, y] == [cy, cx]) {
                out.placed.push(((x, y), vec![(x, vertex), (vertex, y)]));
            }
        }
    }
    if let Some(regions) = between_regions {
        let pieces = reroute_in_place(mesh, cx, cy, vertex, regions)?;
        out.placed.push(((cx, cy), pieces));
    }
    if created {
        for (a, b) in link_constraints(mesh, vertex)? {
            let (pa, pb) = (mesh.position(a)?, mesh.position(b)?);
            if distance_to_segment(x, pa, pb) > h.max(snap_radius(&[pa, pb])) {
                continue;
            }
            match mesh.separated_regions(a, b)? {
                None => out.deferred.push(take_out(mesh, a, b)?),
                Some(regions) => {
                    let pieces = reroute_in_place(mesh, a, b, vertex, regions)?;
                    out.placed.push(((a, b), pieces));
                }
            }
        }
    }
    Ok(out)
}

/// Removes the constraint `a b` (inside one region) and its marker, which
/// it returns with its ends.
fn take_out(
    mesh: &mut Mesh,
    a: VertexId,
    b: VertexId,
) -> Result<(VertexId, VertexId, i32), UpdateError> {
    let marker = mesh.edge_marker(a, b)?;
    mesh.remove_constraint(a, b)?;
    if marker != 0 && mesh.find_edge(a, b)?.is_some() {
        mesh.set_edge_marker(a, b, 0)?;
    }
    Ok((a, b, marker))
}

/// Routes the constraint `a b`, a boundary between the regions `(left,
/// right)` of `a -> b`, through the vertex `v` beside it without ever
/// letting the two regions touch: the halves `a v` and `v b` go in while
/// `a b` is still a constraint, the sliver they enclose with it takes the
/// region of the side away from `v`, and only then is `a b` freed.
/// Returns the constrained pieces of the new path.
fn reroute_in_place(
    mesh: &mut Mesh,
    a: VertexId,
    b: VertexId,
    v: VertexId,
    (left, right): (u32, u32),
) -> Result<Vec<(VertexId, VertexId)>, UpdateError> {
    if v == a || v == b {
        return Ok(vec![(a, b)]);
    }
    let marker = mesh.edge_marker(a, b)?;
    let mut pieces = Vec::new();
    if mesh.find_edge(a, b)?.is_some() {
        for (s, t) in [(a, v), (v, b)] {
            insert_half(mesh, s, t, (a, b), 0, &mut pieces)?;
        }
        let (pa, pb, pv) = (mesh.position(a)?, mesh.position(b)?, mesh.position(v)?);
        let v_left = orient2d(pa, pb, pv) == Orientation::CounterClockwise;
        let e = mesh
            .find_edge(a, b)?
            .ok_or(internal(Internal::SplitEdgeMissing))?;
        let [e0, _] = mesh.edge_vertices(e)?;
        // `e` has its triangle on its left; it runs a -> b or b -> a.
        let e_left_is_a_left = e0 == a;
        let sliver = if v_left == e_left_is_a_left {
            Some(e)
        } else {
            mesh.twin(e)?
        }
        .ok_or(internal(Internal::SliverEdgeMissing))?;
        mesh.flood_region(sliver.triangle(), if v_left { right } else { left })?;
        mesh.remove_constraint(a, b)?;
        if marker != 0 && mesh.find_edge(a, b)?.is_some() {
            mesh.set_edge_marker(a, b, 0)?;
        }
    } else {
        // The vertex fell exactly on the constraint, whose insertion split
        // it into constrained halves already.
        pieces.extend(crate::edge::pieces_along(mesh, a, v)?);
        pieces.extend(crate::edge::pieces_along(mesh, v, b)?);
    }
    if marker != 0 {
        for &(s, t) in &pieces {
            mesh.set_edge_marker(s, t, marker)?;
        }
    }
    Ok(pieces)
}

/// Inserts the constraint `s t`, one half of the boundary `old` being
/// rerouted, into `pieces`. A half bent by the snap radius can pass on the
/// wrong side of a vertex that lies within rounding of the old boundary
/// (its constraint then crosses the half): by the hot-pixel rule of snap
/// rounding the half goes through that vertex instead, which also keeps
/// the vertex out of the sliver between the old edge and the new path.
fn insert_half(
    mesh: &mut Mesh,
    s: VertexId,
    t: VertexId,
    old: (VertexId, VertexId),
    depth: usize,
    pieces: &mut Vec<(VertexId, VertexId)>,
) -> Result<(), UpdateError> {
    let crowded = || UpdateError::RegionBoundaryCrowded { a: old.0, b: old.1 };
    match crate::edge::insert_open_delaunay_pieces(mesh, s, t, pieces) {
        Ok(()) => Ok(()),
        Err(UpdateError::Mesh(MeshError::CrossesConstraint { a: x, b: y })) if depth < 32 => {
            let (ps, pt) = (mesh.position(s)?, mesh.position(t)?);
            let h = 4.0 * snap_radius(&[ps, pt, mesh.position(old.0)?, mesh.position(old.1)?]);
            let via = [x, y]
                .into_iter()
                .filter(|&c| c != s && c != t)
                .filter_map(|c| {
                    let p = mesh.position(c).ok()?;
                    let d = distance_to_segment(p, ps, pt);
                    (d <= h).then_some((d, c))
                })
                .min_by(|p, q| p.0.total_cmp(&q.0))
                .map(|(_, c)| c)
                .ok_or_else(crowded)?;
            insert_half(mesh, s, via, old, depth + 1, pieces)?;
            insert_half(mesh, via, t, old, depth + 1, pieces)
        }
        Err(UpdateError::Mesh(MeshError::CrossesConstraint { .. })) => Err(crowded()),
        Err(e) => Err(e),
    }
}

/// The vertex nearest `x` within `h` (max norm) among `ends` and the
/// vertices of the triangles around `x`, if any.
fn nearest_vertex(mesh: &Mesh, x: DVec2, h: f64, ends: &[VertexId]) -> Option<VertexId> {
    let mut candidates: Vec<VertexId> = ends.to_vec();
    let corners = match mesh.locate(x) {
        Location::OnVertex(v) => return Some(v),
        Location::InTriangle(t) => mesh.triangle_vertices(t).ok().map(|c| c.to_vec()),
        Location::OnEdge(e) | Location::OutsideHull(e) => {
            mesh.edge_vertices(e).ok().map(|c| c.to_vec())
        }
        Location::NoTriangles => None,
    };
    for c in corners.into_iter().flatten() {
        candidates.push(c);
        if let Ok(ring) = mesh.vertex_neighbors(c) {
            candidates.extend(ring);
        }
    }
    candidates
        .into_iter()
        .filter_map(|v| {
            let d = (mesh.position(v).ok()? - x).abs().max_element();
            (d <= h).then_some((d, v))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)))
        .map(|(_, v)| v)
}

/// The constrained edges of the link of `v` (the sides of its triangles
/// opposite it).
fn link_constraints(mesh: &Mesh, v: VertexId) -> Result<Vec<(VertexId, VertexId)>, UpdateError> {
    let mut out = Vec::new();
    for t in mesh.incident_triangles(v)? {
        let corners = mesh.triangle_vertices(t)?;
        let Some(k) = corners.iter().position(|&c| c == v) else {
            continue;
        };
        let e = mesh.edge_of(t, k)?;
        if mesh.is_constrained(e)? {
            let [a, b] = mesh.edge_vertices(e)?;
            out.push((a, b));
        }
    }
    Ok(out)
}

/// Euclidean distance from `p` to the segment `a b`, in floating point (a
/// tolerance test, not a predicate).
fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let len2 = ab.length_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + ab * t - p).length()
}

/// Limits on one splitting run, so that no input makes it run on.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Budget {
    pub vertices: usize,
    pub steps: usize,
}

impl Budget {
    /// For inserting `segments` segments among `constraints` existing
    /// constrained edges: every crossing vertex is the crossing of two of
    /// them, or of a piece bent by at most the snap radius; twice the
    /// number of pairs and a margin is far above what any cascade we
    /// generated needs, and each vertex costs at most a handful of steps.
    pub fn new(segments: usize, constraints: usize) -> Budget {
        let n = segments + constraints;
        let pairs = segments.saturating_mul(n);
        let vertices = pairs.saturating_mul(2).saturating_add(64);
        Budget {
            vertices,
            steps: vertices.saturating_add(n).saturating_mul(8),
        }
    }
}
