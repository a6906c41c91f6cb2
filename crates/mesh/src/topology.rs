//! Changing the triangle store: the Bowyer–Watson cavity insertion, and the
//! fan that turns a collinear chain into the first triangles.

use std::collections::HashMap;

use petal_predicates::{
    incircle_ccw, orient2d, point_on_segment, CircleSide, DVec2, OnSegment, Orientation,
};

use crate::handles::{EdgeRef, VertexId, GHOST, NONE};
use crate::mesh::Mesh;
use crate::records::{edge_key, Tri, EDGE_CONSTRAINED, STATE_LIVE, STATE_MARK};
use crate::MeshError;

/// Reusable buffers for insertions, so bulk construction allocates once.
#[derive(Default)]
pub(crate) struct Scratch {
    pub(crate) stack: Vec<u32>,
    pub(crate) cavity: Vec<u32>,
    /// Cavity boundary: (the outer side, from, to, edge flags, region of
    /// the cavity triangle on it), with the cavity on the left of
    /// `from -> to`.
    pub(crate) boundary: Vec<(EdgeRef, u32, u32, u8, u32)>,
    /// The new triangle on each boundary edge.
    pub(crate) created: Vec<u32>,
    /// The sides an insertion by flips has yet to test.
    pub(crate) flips: Vec<EdgeRef>,
}

impl Mesh {
    /// Whether `p` conflicts with triangle `t`: strictly inside the
    /// circumcircle of a finite triangle; for a ghost, strictly outside its
    /// hull edge, or in the open hull edge itself.
    #[inline]
    pub(crate) fn in_conflict(&self, t: u32, p: DVec2) -> bool {
        let tri = &self.tris[t as usize];
        if let Some(k) = tri.ghost_corner() {
            let (x, y) = (self.pos(tri.org(k)), self.pos(tri.dest(k)));
            match orient2d(x, y, p) {
                Orientation::CounterClockwise => true,
                Orientation::Clockwise => false,
                Orientation::Collinear => point_on_segment(p, x, y) == OnSegment::Interior,
            }
        } else {
            let [a, b, c] = tri.v.map(|v| self.pos(v));
            incircle_ccw(a, b, c, p) == CircleSide::Inside
        }
    }

    /// Inserts raw vertex `v` (allocated, with no triangle yet) by carving the
    /// cavity of triangles in conflict with it, starting from `start` (which
    /// must be in conflict: the triangle or ghost that contains the point),
    /// and starring the cavity from `v`. Constrained edges bound the cavity.
    ///
    /// Requires a (constrained) Delaunay mesh: only then is the cavity
    /// star-shaped from `v`.
    pub(crate) fn insert_in_cavity(&mut self, v: u32, start: u32, s: &mut Scratch) {
        // The search below tests a neighbour when it reaches it, and a
        // test needs the neighbour's far corner: on a mesh larger than the
        // cache, two dependent misses per ring of the cavity. The first
        // ring's records give the second ring's triangles and the first
        // ring's far corners at once, so they are read here, together
        // (measured: an update pair at a hint on 1e6 compacted vertices
        // about 6% faster, no change on small meshes or bulk builds).
        for r in self.tris[start as usize].n {
            self.warm_up(self.sym(r.lnext()).tri(), self.apex(r));
            self.warm_up(self.sym(r.lprev()).tri(), NONE);
        }
        self.insert_in_cavity_unwarmed(v, start, s);
    }

    /// [`Mesh::insert_in_cavity`] without reading the neighbourhood ahead:
    /// for the bulk build, whose next point is next to the last one, so its
    /// records are in cache already.
    pub(crate) fn insert_in_cavity_unwarmed(&mut self, v: u32, start: u32, s: &mut Scratch) {
        let p = self.pos(v);
        s.stack.clear();
        s.cavity.clear();
        s.boundary.clear();
        self.tri_mut(start as usize).state |= STATE_MARK;
        s.stack.push(start);
        self.carve_cavity(p, s);
        self.fill_cavity(v, s);
    }

    /// The search of [`Mesh::insert_in_cavity`]: from the triangles on
    /// `s.stack` (marked, in conflict or forced into the cavity by the
    /// caller), every triangle reachable across unconstrained edges whose
    /// conflict test with `p` holds is marked and put in `s.cavity`, and the
    /// sides where the search stopped in `s.boundary`. The mesh is unchanged
    /// but for the marks: [`Mesh::fill_cavity`] replaces the cavity, or
    /// [`Mesh::unmark_cavity`] leaves the mesh as it was.
    #[inline]
    pub(crate) fn carve_cavity(&mut self, p: DVec2, s: &mut Scratch) {
        while let Some(t) = s.stack.pop() {
            s.cavity.push(t);
            let tri = self.tris[t as usize];
            for k in 0..3 {
                let twin = tri.n[k];
                let u = twin.tri();
                if self.rec(twin).state & STATE_MARK != 0 {
                    continue;
                }
                let flags = tri.flags[k];
                if flags & EDGE_CONSTRAINED == 0 && self.in_conflict(u, p) {
                    self.tri_mut(u as usize).state |= STATE_MARK;
                    s.stack.push(u);
                } else {
                    s.boundary
                        .push((twin, tri.org(k), tri.dest(k), flags, tri.region));
                }
            }
        }
    }

    /// Clears the marks of a carved cavity that is not to be filled.
    pub(crate) fn unmark_cavity(&mut self, s: &Scratch) {
        for &t in &s.cavity {
            self.tri_mut(t as usize).state &= !STATE_MARK;
        }
    }

    /// Replaces the carved cavity of `s` by the star from vertex `v` over
    /// its boundary (raw vertex `v` allocated, with no triangle yet).
    #[inline]
    pub(crate) fn fill_cavity(&mut self, v: u32, s: &mut Scratch) {
        // Boundary markers of the edges the cavity swallows go with them.
        // Only constraints have markers, unless some were set by hand.
        if !self.edge_markers.is_empty() {
            let loose = self.edge_markers.may_be_loose();
            for &t in &s.cavity {
                let tri = self.tris[t as usize];
                for k in 0..3 {
                    if (loose || tri.flags[k] & EDGE_CONSTRAINED != 0)
                        && self.rec(tri.n[k]).state & STATE_MARK != 0
                    {
                        self.put_marker(edge_key(tri.org(k), tri.dest(k)), None);
                    }
                }
            }
        }
        // The new triangles take the cavity's slots (a star has two more
        // triangles than the cavity it fills), each written once.
        let reused = s.cavity.len().min(s.boundary.len());
        for &t in &s.cavity[reused..] {
            self.tri_mut(t as usize).state &= !STATE_MARK;
            self.free_tri(t);
        }
        let mut ghosts_gone = 0;
        for &t in &s.cavity[..reused] {
            ghosts_gone += usize::from(self.tris[t as usize].is_ghost());
        }
        s.created.clear();
        let mut ghosts_made = 0;
        for i in 0..s.boundary.len() {
            let (twin, a, b, flags, region) = s.boundary[i];
            let t = if i < reused {
                s.cavity[i]
            } else {
                self.new_tri_slot()
            };
            ghosts_made += usize::from(a == GHOST || b == GHOST);
            // (a, b, v): edge 2 is a -> b, on the cavity's boundary. Each new
            // triangle stands on one boundary edge, on the side of the cavity
            // triangle that had it: it inherits that region.
            *self.tri_mut(t as usize) = Tri {
                v: [a, b, v],
                n: [EdgeRef::NONE, EdgeRef::NONE, twin],
                flags: [0, 0, flags],
                state: STATE_LIVE,
                region,
            };
            self.tri_mut(twin.tri() as usize).n[twin.k()] = EdgeRef::new(t, 2);
            // Remember, per boundary vertex, the new triangle that starts there.
            self.set_vertex_tri(a, t);
            s.created.push(t);
        }
        self.live_tris += s.boundary.len() - reused;
        self.hull_len = self.hull_len + ghosts_made - ghosts_gone;
        for i in 0..s.boundary.len() {
            let (_, _, b, _, _) = s.boundary[i];
            let t = s.created[i];
            // (a, b, v): edge 0 is b -> v, twin of edge 1 (v -> b) of (b, c, v).
            let next = if b == GHOST {
                self.ghost_tri
            } else {
                self.verts[b as usize].tri
            };
            self.bond(EdgeRef::new(t, 0), EdgeRef::new(next, 1));
        }
        let first = s.created[0];
        self.vert_mut(v as usize).tri = first;
        // After a hull insertion the next point (near this one) is often
        // outside the hull too: a start on the new hull finds it at once.
        let hint = if ghosts_made > 0 {
            s.boundary
                .iter()
                .position(|&(_, a, _, _, _)| a == GHOST)
                .map_or(first, |i| s.created[i])
        } else {
            first
        };
        self.walk_hint.set(hint);
    }

    /// Builds the first triangles: a fan from `apex` to the collinear `chain`
    /// (sorted along its line, at least two points), with their ghosts. It is
    /// the only triangulation of those points, hence Delaunay.
    pub(crate) fn make_fan(&mut self, chain: &[u32], apex: u32) {
        debug_assert!(chain.len() >= 2 && self.live_tris == 0);
        let first = self.pos(chain[0]);
        let last = self.pos(chain[chain.len() - 1]);
        let mut seq: Vec<u32> = chain.to_vec();
        if orient2d(first, last, self.pos(apex)) == Orientation::Clockwise {
            seq.reverse();
        }
        // Hull, counter-clockwise: seq[0] -> ... -> seq[m] -> apex -> seq[0].
        let mut tris: Vec<[u32; 3]> = seq.windows(2).map(|w| [w[0], w[1], apex]).collect();
        let mut hull = seq.clone();
        hull.push(apex);
        for i in 0..hull.len() {
            let (a, b) = (hull[i], hull[(i + 1) % hull.len()]);
            tris.push([b, a, GHOST]);
        }
        let ids: Vec<u32> = tris.iter().map(|&t| self.alloc_tri(t)).collect();
        let mut open: HashMap<(u32, u32), EdgeRef> = HashMap::with_capacity(tris.len() * 3);
        for (&t, v) in ids.iter().zip(&tris) {
            for k in 0..3u32 {
                let side = EdgeRef::new(t, k);
                let (a, b) = (self.org(side), self.dest(side));
                if let Some(other) = open.remove(&(b, a)) {
                    self.bond(side, other);
                } else {
                    open.insert((a, b), side);
                }
            }
            for &x in v {
                self.set_vertex_tri(x, t);
            }
        }
        debug_assert!(open.is_empty());
        self.chain.clear();
        self.walk_hint.set(ids[0]);
    }
}

impl Mesh {
    /// Flips the edge opposite corner `k` of triangle `t` (both sides
    /// finite, the quadrilateral strictly convex: the caller's test).
    /// `t = (c, a, b)` and its neighbour `u = (d, b, a)` become `(c, a, d)`
    /// and `(d, b, c)`; returns the four outer sides to re-test.
    pub(crate) fn flip(&mut self, e: EdgeRef) -> [EdgeRef; 4] {
        // e = a -> b in t = (c, a, b); its sym b -> a in u = (d, b, a).
        let twin = self.sym(e);
        let (t, u) = (e.tri(), twin.tri());
        let (c, a, b, d) = (self.apex(e), self.org(e), self.dest(e), self.apex(twin));
        if self.flip_log.on {
            self.flip_log.diagonals.push((c, d));
        }
        // The outer sides, with their flags: b -> c and c -> a of t, a -> d
        // and d -> b of u.
        let outer = [e.lnext(), e.lprev(), twin.lnext(), twin.lprev()];
        let [bc, ca, ad, db] = outer.map(|o| self.sym(o));
        let [bc_f, ca_f, ad_f, db_f] = outer.map(|o| self.side_flags(o));
        if !self.edge_markers.is_empty()
            && (self.edge_markers.may_be_loose() || self.is_constraint_side(e))
        {
            self.put_marker(edge_key(a, b), None);
        }
        {
            let nt = self.tri_mut(t as usize);
            nt.v = [c, a, d];
            nt.flags = [ad_f, 0, ca_f];
        }
        {
            let nu = self.tri_mut(u as usize);
            nu.v = [d, b, c];
            nu.flags = [bc_f, 0, db_f];
        }
        // t: side 0 (a, d), side 1 (d, c) with u, side 2 (c, a).
        // u: side 0 (b, c), side 1 (c, d) with t, side 2 (d, b).
        let side = |tri: u32, k: u32| EdgeRef::new(tri, k);
        self.bond(side(t, 0), ad);
        self.bond(side(t, 2), ca);
        self.bond(side(u, 0), bc);
        self.bond(side(u, 2), db);
        self.bond(side(t, 1), side(u, 1));
        self.vert_mut(a as usize).tri = t;
        self.vert_mut(b as usize).tri = u;
        [side(t, 0), side(t, 2), side(u, 0), side(u, 2)]
    }

    /// See [`Edit::legalize_edges`](crate::edit::Edit::legalize_edges).
    pub(crate) fn legalize_edges(&mut self, edges: &[(VertexId, VertexId)]) -> usize {
        let mut stack: Vec<EdgeRef> = edges
            .iter()
            .filter_map(|&(a, b)| self.find_edge(a, b).ok().flatten())
            .collect();
        self.legalize_sides(&mut stack)
    }

    /// [`Mesh::legalize_edges`] on sides, emptying `stack`.
    pub(crate) fn legalize_sides(&mut self, stack: &mut Vec<EdgeRef>) -> usize {
        self.legalize_sides_noting(stack, &mut |_| {})
    }

    /// [`Mesh::legalize_sides`], telling `flipped` the two triangles of
    /// every flip.
    pub(crate) fn legalize_sides_noting(
        &mut self,
        stack: &mut Vec<EdgeRef>,
        flipped: &mut dyn FnMut(u32),
    ) -> usize {
        let mut flips = 0;
        while let Some(side) = stack.pop() {
            let tri = *self.rec(side);
            if !tri.is_live() || tri.is_ghost() || self.is_constraint_side(side) {
                continue;
            }
            let twin = self.sym(side);
            if self.is_ghost_side(twin) {
                continue;
            }
            let d = self.apex(twin);
            let [x, y, z] = tri.v.map(|v| self.pos(v));
            if incircle_ccw(x, y, z, self.pos(d)) == CircleSide::Inside {
                stack.extend(self.flip(side));
                flipped(side.tri());
                flipped(twin.tri());
                flips += 1;
            }
        }
        if flips > 0 {
            self.walk_hint.set(NONE);
        }
        flips
    }
}

impl Mesh {
    /// Removes the constraint mark from the edge `a b`; in a mesh that
    /// claims to be constrained Delaunay, Lawson's flips from that edge then
    /// restore the property (the edge itself may flip away), and the claim
    /// stands. Returns the number of flips.
    ///
    /// # Errors
    /// [`MeshError::StaleVertex`], [`MeshError::NoSuchEdge`];
    /// [`MeshError::SeparatesRegions`] for a constraint between two regions
    /// (nothing changed).
    pub fn remove_constraint(&mut self, a: VertexId, b: VertexId) -> Result<usize, MeshError> {
        let claimed = self.delaunay;
        self.set_constrained(a, b, false)?;
        if !claimed {
            return Ok(0);
        }
        let flips = self.legalize_edges(&[(a, b)]);
        self.delaunay = true;
        Ok(flips)
    }
}
