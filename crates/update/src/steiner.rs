//! Savchenko's other way to delete a closed edge `a b` ("Updating
//! Triangulations", Section 3.2.1): the hole the two stars leave is cut
//! along the line through the edge, at the two points where the line
//! leaves it (Steiner points, on hole edges); the two halves are
//! edge-visible from the cut and triangulated by the scan; then each
//! Steiner point is removed again, and the hole it leaves, visible from the
//! hole edge it lay on, is triangulated too. Four scans, no vertex
//! deletion.
//!
//! The Steiner points are rounded intersections, so every step is checked
//! and the result goes through `Edit::replace`'s exact checks; the method
//! declines (nothing changed) when a check refuses or a case is not handled
//! (a hull endpoint, constraints), for the caller to use two deletions.

use petal_mesh::edit::{Corner, Edit, Replacement};
use petal_mesh::{Mesh, MeshError, VertexId};
use petal_polygon::triangulate_edge_visible;
use petal_predicates::{orient2d, DVec2, Orientation};

use crate::UpdateError;

/// Where the line through the deleted edge leaves the hole.
#[derive(Clone, Copy, Debug)]
enum Split {
    /// Exactly through a hole vertex: no Steiner point needed.
    AtVertex,
    /// Through the inside of a hole edge, at this (rounded) point.
    Steiner(DVec2),
}

/// The hole's points: its vertices by handle, then the Steiner points, and
/// its boundary counter-clockwise as indices into them.
struct Hole {
    ids: Vec<VertexId>,
    pts: Vec<DVec2>,
    cycle: Vec<usize>,
}

/// Where the cut meets the hole boundary: the point (a vertex or a new
/// Steiner point) and the cycle position of the vertex or edge it is at.
#[derive(Clone, Copy)]
struct CutEnd {
    point: usize,
    steiner: bool,
    at: usize,
}

/// Deletes the closed edge `a b` by Savchenko's Steiner-point method;
/// `Ok(None)`, nothing changed, where the method declines.
pub(crate) fn delete_closed_steiner(
    mesh: &mut Mesh,
    a: VertexId,
    b: VertexId,
) -> Result<Option<()>, UpdateError> {
    if mesh.is_hull_vertex(a)? || mesh.is_hull_vertex(b)? {
        return Ok(None);
    }
    if !mesh.constrained_neighbors(a)?.is_empty() || !mesh.constrained_neighbors(b)?.is_empty() {
        return Ok(None);
    }
    // Links: around a from b (ccw): b, c = x1, ..., xk = d; around b from a:
    // a, d = y1, ..., ym = c.
    let (Some(ra), Some(rb)) = (
        ring_from(mesh.vertex_neighbors(a)?, b),
        ring_from(mesh.vertex_neighbors(b)?, a),
    ) else {
        return Ok(None);
    };
    let (xs, ys) = (&ra[1..], &rb[1..]);
    if xs.len() < 2 || ys.len() < 2 || xs[0] != ys[ys.len() - 1] || xs[xs.len() - 1] != ys[0] {
        return Ok(None);
    }
    let (pa, pb) = (mesh.position(a)?, mesh.position(b)?);
    let (Some((i1, s1)), Some((i2, s2))) =
        (line_exit(mesh, ys, pb, pa)?, line_exit(mesh, xs, pa, pb)?)
    else {
        return Ok(None);
    };
    let mut hole = Hole::new(mesh, xs, ys)?;
    // Link edge i of a is cycle[i] -> cycle[i + 1]; link edge j of b is
    // cycle[xs.len() - 1 + j] -> next.
    let n = hole.cycle.len();
    let end2 = hole.cut_end(s2, i2);
    let end1 = hole.cut_end(s1, (xs.len() - 1 + i1) % n);
    let Some(mut triangles) = hole.triangulate_halves(end1, end2) else {
        return Ok(None);
    };
    for end in [end1, end2] {
        if end.steiner && !hole.remove_steiner(&mut triangles, end) {
            return Ok(None);
        }
    }
    // Everything is on the hole's own vertices now: one checked replacement.
    if triangles.iter().flatten().any(|&k| k >= hole.ids.len()) {
        return Ok(None);
    }
    let fresh: Vec<[Corner; 3]> = triangles
        .iter()
        .map(|t| t.map(|k| Corner::Vertex(hole.ids[k])))
        .collect();
    match mesh.replace(&Replacement {
        old: &stars(a, &ra, b, &rb),
        new: &fresh,
        insert: None,
        delete: &[a, b],
        keeps_delaunay: false,
    }) {
        Ok(_) => Ok(Some(())),
        Err(MeshError::BadReplacement(_)) => Ok(None),
        Err(e) => Err(e.into()),
    }
}

/// The ring rotated to start at `first`.
fn ring_from(mut ring: Vec<VertexId>, first: VertexId) -> Option<Vec<VertexId>> {
    let k = ring.iter().position(|&x| x == first)?;
    ring.rotate_left(k);
    Some(ring)
}

/// Where the line from `other` through `from` leaves the hole beyond
/// `from`, on the link `link` of `from`: the link edge's index and the
/// point (a vertex, or a rounded point inside the edge).
fn line_exit(
    mesh: &Mesh,
    link: &[VertexId],
    from: DVec2,
    other: DVec2,
) -> Result<Option<(usize, Split)>, UpdateError> {
    let far = from + (from - other);
    for i in 0..link.len() - 1 {
        let (u, w) = (mesh.position(link[i])?, mesh.position(link[i + 1])?);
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
}

/// The triangles of the two stars, around `a` from `b` and around `b`
/// (without the two on the edge `a b`, already listed around `a`).
fn stars(a: VertexId, ra: &[VertexId], b: VertexId, rb: &[VertexId]) -> Vec<[Corner; 3]> {
    let closed = |ring: &[VertexId]| -> Vec<[VertexId; 2]> {
        (0..ring.len())
            .map(|i| [ring[i], ring[(i + 1) % ring.len()]])
            .collect()
    };
    let mut old: Vec<[Corner; 3]> = closed(ra)
        .into_iter()
        .map(|[u, w]| [Corner::Vertex(a), Corner::Vertex(u), Corner::Vertex(w)])
        .collect();
    old.extend(
        closed(rb)
            .into_iter()
            .filter(|w| !w.contains(&a))
            .map(|[u, w]| [Corner::Vertex(b), Corner::Vertex(u), Corner::Vertex(w)]),
    );
    old
}

impl Hole {
    /// The hole boundary, ccw: c = x1 .. xk = d, then y2 .. y(m-1).
    fn new(mesh: &Mesh, xs: &[VertexId], ys: &[VertexId]) -> Result<Hole, UpdateError> {
        let mut hole = Hole {
            ids: Vec::new(),
            pts: Vec::new(),
            cycle: Vec::new(),
        };
        for &v in xs.iter().chain(&ys[1..ys.len() - 1]) {
            let k = match hole.ids.iter().position(|&x| x == v) {
                Some(k) => k,
                None => {
                    hole.ids.push(v);
                    hole.pts.push(mesh.position(v)?);
                    hole.ids.len() - 1
                }
            };
            hole.cycle.push(k);
        }
        Ok(hole)
    }

    /// The cut's end at cycle position `at`: that vertex, or a new Steiner
    /// point on the edge starting there.
    fn cut_end(&mut self, split: Split, at: usize) -> CutEnd {
        match split {
            Split::AtVertex => CutEnd {
                point: self.cycle[at],
                steiner: false,
                at,
            },
            Split::Steiner(p) => {
                self.pts.push(p);
                CutEnd {
                    point: self.pts.len() - 1,
                    steiner: true,
                    at,
                }
            }
        }
    }

    /// The cycle's vertices after position `from` up to `to`, inclusive.
    fn walk(&self, from: usize, to: usize) -> Vec<usize> {
        let n = self.cycle.len();
        let mut out = Vec::new();
        let mut k = (from + 1) % n;
        loop {
            out.push(self.cycle[k]);
            if k == to {
                break;
            }
            k = (k + 1) % n;
        }
        out
    }

    /// The two halves of the cut hole, each edge-visible from the cut and
    /// triangulated by the checked scan; `None` where a check refuses.
    fn triangulate_halves(&self, end1: CutEnd, end2: CutEnd) -> Option<Vec<[usize; 3]>> {
        let (p1, p2) = (end1.point, end2.point);
        let mut right = vec![p2];
        right.extend(
            self.walk(end2.at, end1.at)
                .into_iter()
                .filter(|&x| x != p2 && x != p1),
        );
        right.push(p1);
        let mut left = vec![p1];
        left.extend(
            self.walk(end1.at, end2.at)
                .into_iter()
                .filter(|&x| x != p1 && x != p2),
        );
        left.push(p2);
        let mut triangles = Vec::new();
        for half in [&right, &left] {
            let poly: Vec<DVec2> = half.iter().map(|&k| self.pts[k]).collect();
            let t = triangulate_edge_visible(&poly, poly.len() - 1).ok()?;
            triangles.extend(t.triangles.iter().map(|t| t.map(|k| half[k])));
        }
        Some(triangles)
    }

    /// Removes a Steiner point: its triangles leave a chain from the end of
    /// the hole edge it lay on back to its start, visible from that edge,
    /// which the checked scan triangulates. `false` where a check refuses.
    fn remove_steiner(&self, triangles: &mut Vec<[usize; 3]>, end: CutEnd) -> bool {
        let n = self.cycle.len();
        let (start, stop) = (self.cycle[end.at], self.cycle[(end.at + 1) % n]);
        let (around, kept): (Vec<[usize; 3]>, Vec<[usize; 3]>) =
            triangles.iter().partition(|t| t.contains(&end.point));
        let mut next = std::collections::HashMap::new();
        for t in &around {
            let r = t.iter().position(|&v| v == end.point).unwrap_or(0);
            next.insert(t[(r + 1) % 3], t[(r + 2) % 3]);
        }
        let mut chain = vec![stop];
        while *chain.last().unwrap_or(&start) != start {
            let Some(&nx) = chain.last().and_then(|x| next.get(x)) else {
                return false;
            };
            if chain.len() > around.len() + 1 {
                return false;
            }
            chain.push(nx);
        }
        let poly: Vec<DVec2> = chain.iter().map(|&k| self.pts[k]).collect();
        let Ok(t) = triangulate_edge_visible(&poly, poly.len() - 1) else {
            return false;
        };
        *triangles = kept;
        triangles.extend(t.triangles.iter().map(|t| t.map(|k| chain[k])));
        true
    }
}
