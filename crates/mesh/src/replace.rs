//! Replacing a region of triangles: the one primitive every update is made
//! of (a vertex inserted, a vertex deleted, an edge inserted, a flip).
//!
//! The caller names the triangles to remove and gives the triangles that
//! fill the same region; the mesh checks, before it changes anything, that
//! the replacement is sound, then swaps the triangles and relinks them.
//! The checks are local (proportional to the region), so an update keeps a
//! cost proportional to what it changes:
//!
//! * every old triangle exists, once;
//! * every new finite triangle is strictly counter-clockwise (exact);
//! * the new triangles' edges pair up inside the region and leave exactly
//!   the old region's boundary, each boundary edge once, in the same
//!   direction; with every triangle positively oriented this makes the new
//!   triangles tile exactly the old region (their indicator functions sum to
//!   the boundary's winding number, as the old ones did);
//! * the hull stays convex where new ghost triangles meet;
//! * constrained edges inside the region are kept (or split into collinear
//!   pieces at new vertices on them), except those at the deleted vertex.

use crate::fasthash::{FastMap as HashMap, FastSet};

use petal_predicates::{
    check_points, compare_along_line, orient2d, point_on_segment, DVec2, OnSegment, Orientation,
};

use crate::handles::{pred, succ, EdgeRef, VertexId, GHOST, NONE};
use crate::mesh::Mesh;
use crate::records::{edge_key, ghost_corner, EDGE_CONSTRAINED};
use crate::{MeshError, Refusal};

/// A corner of a triangle named in a [`Replacement`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Corner {
    /// An existing vertex.
    Vertex(VertexId),
    /// The vertex the replacement inserts ([`Replacement::insert`]).
    New,
    /// The infinite vertex: `[b, a, Infinite]` is the ghost triangle outside
    /// the hull edge `a -> b`.
    Infinite,
}

/// One region swap: see [`Edit::replace`](crate::edit::Edit::replace).
#[derive(Clone, Copy, Debug)]
pub struct Replacement<'a> {
    /// The triangles to remove, by their corners (any rotation); ghosts
    /// included where the region reaches past the hull.
    pub old: &'a [[Corner; 3]],
    /// The triangles that fill the same region, counter-clockwise.
    pub new: &'a [[Corner; 3]],
    /// The point of the vertex [`Corner::New`] names, if the swap inserts one.
    pub insert: Option<DVec2>,
    /// Vertices that vanish with the old triangles (every one of their
    /// triangles must be in `old`, and they may not appear in `new`).
    pub delete: &'a [VertexId],
    /// Whether the caller guarantees that the result is (constrained)
    /// Delaunay when the mesh was; otherwise the mesh stops claiming it.
    pub keeps_delaunay: bool,
}

impl Mesh {
    /// See [`Edit::replace`](crate::edit::Edit::replace).
    pub(crate) fn replace(&mut self, r: &Replacement) -> Result<Option<VertexId>, MeshError> {
        let plan = self.plan(r)?;
        Ok(self.apply(r, plan))
    }

    fn raw_corner(&self, c: Corner, new: u32) -> Result<u32, MeshError> {
        match c {
            Corner::Vertex(v) => self.validate_vertex(v),
            Corner::New => Ok(new),
            Corner::Infinite => Ok(GHOST),
        }
    }

    /// The raw triangle with these corners in this cyclic order.
    fn find_raw_triangle(&self, v: [u32; 3]) -> Option<u32> {
        let anchor = v.iter().position(|&x| x != GHOST)?;
        let a = v[anchor];
        let (b, c) = (v[succ(anchor)], v[pred(anchor)]);
        // e has apex a: the triangle is (a, b, c) when e runs b -> c.
        self.raw_ring(a)
            .find_map(|e| (self.org(e) == b && self.dest(e) == c).then_some(e.tri()))
    }

    /// Every check of [`Edit::replace`](crate::edit::Edit::replace), one
    /// named step per rule, before anything changes.
    fn plan(&self, r: &Replacement) -> Result<Plan, MeshError> {
        if self.ghost_tri == NONE {
            return Err(MeshError::BadReplacement(Refusal::NoTriangles));
        }
        let at = Points {
            mesh: self,
            new_raw: self.slot_for_new_vertex(r)?,
            insert: r.insert.unwrap_or(DVec2::ZERO),
        };
        let old = self.old_triangles(r, at.new_raw)?;
        let region = self.old_region(&old);
        let deleted = self.deleted_vertices(r, &old)?;
        let new = self.new_triangles(r, &at)?;
        check_fills_region(&new, &region)?;
        let (pieces, dropped_edges) = self.surviving_constraints(&region, &new, &deleted, &at)?;
        self.check_no_vertex_orphaned(&old, &new, &deleted)?;
        self.check_hull_stays_convex(&new, &old, &at)?;
        let old_regions = old
            .raw
            .iter()
            .map(|&t| self.tris[t as usize].region)
            .collect();
        Ok(Plan {
            old: old.raw,
            old_regions,
            new: new.tris,
            new_raw: at.new_raw,
            boundary: region.boundary,
            internal_flags: region.internal_flags,
            dropped_edges,
            pieces,
        })
    }

    /// The raw index the new vertex will get; `Corner::New` must appear in
    /// the new triangles exactly when a point is inserted, never in old ones.
    fn slot_for_new_vertex(&self, r: &Replacement) -> Result<u32, MeshError> {
        let new_raw = match r.insert {
            Some(p) => {
                check_points(&[p])?;
                self.free_verts
                    .last()
                    .copied()
                    .unwrap_or(self.verts.len() as u32)
            }
            None => NONE - 1,
        };
        let in_new = r.new.iter().flatten().any(|&c| c == Corner::New);
        let in_old = r.old.iter().flatten().any(|&c| c == Corner::New);
        if in_new != r.insert.is_some() || in_old {
            return Err(MeshError::BadReplacement(Refusal::NewCornerMisused));
        }
        Ok(new_raw)
    }

    /// Rule: every old triangle exists, once.
    fn old_triangles(&self, r: &Replacement, new_raw: u32) -> Result<OldTriangles, MeshError> {
        let mut raw = Vec::with_capacity(r.old.len());
        for t in r.old {
            let mut v = [0u32; 3];
            for k in 0..3 {
                v[k] = self.raw_corner(t[k], new_raw)?;
            }
            let found = self
                .find_raw_triangle(v)
                .ok_or(MeshError::BadReplacement(Refusal::OldTriangleMissing))?;
            raw.push(found);
        }
        let mut sorted = raw.clone();
        sorted.sort_unstable();
        if sorted.windows(2).any(|w| w[0] == w[1]) {
            return Err(MeshError::BadReplacement(Refusal::OldTriangleTwice));
        }
        Ok(OldTriangles { raw, sorted })
    }

    /// The old region's boundary (directed, region on the left) with the
    /// outer side, flags and region at each edge; its internal edges with
    /// their flags.
    fn old_region(&self, old: &OldTriangles) -> OldRegion {
        let mut region = OldRegion {
            boundary: HashMap::default(),
            internal_flags: HashMap::default(),
        };
        for &t in &old.raw {
            let tri = self.tris[t as usize];
            for k in 0..3 {
                let (a, b) = (tri.org(k), tri.dest(k));
                let twin = tri.n[k];
                if old.contains(twin.tri()) {
                    region.internal_flags.insert(edge_key(a, b), tri.flags[k]);
                } else {
                    region
                        .boundary
                        .insert((a, b), (twin, tri.flags[k], tri.region));
                }
            }
        }
        region
    }

    /// Rule: a deleted vertex is deleted once, all its triangles are old
    /// ones, and it is no corner of a new triangle.
    fn deleted_vertices(&self, r: &Replacement, old: &OldTriangles) -> Result<Vec<u32>, MeshError> {
        let bad = MeshError::BadReplacement;
        let mut deleted: Vec<u32> = Vec::with_capacity(r.delete.len());
        for &d in r.delete {
            let raw = self.validate_vertex(d)?;
            if deleted.contains(&raw) {
                return Err(bad(Refusal::DeletedTwice));
            }
            if self.raw_ring(raw).any(|e| !old.contains(e.tri())) {
                return Err(bad(Refusal::DeletedVertexOutsideRegion));
            }
            if r.new.iter().flatten().any(|&c| c == Corner::Vertex(d)) {
                return Err(bad(Refusal::DeletedVertexReused));
            }
            deleted.push(raw);
        }
        Ok(deleted)
    }

    /// Rules: every new triangle has three distinct corners, a finite one
    /// is strictly counter-clockwise (exact), and no two share a directed
    /// edge. Returns them with their unmatched (boundary) edges.
    fn new_triangles(&self, r: &Replacement, at: &Points) -> Result<NewTriangles, MeshError> {
        let bad = MeshError::BadReplacement;
        let mut new = NewTriangles {
            tris: Vec::with_capacity(r.new.len()),
            open: HashMap::default(),
        };
        for (i, t) in r.new.iter().enumerate() {
            let mut v = [0u32; 3];
            for k in 0..3 {
                v[k] = self.raw_corner(t[k], at.new_raw)?;
            }
            if v[0] == v[1] || v[1] == v[2] || v[2] == v[0] {
                return Err(bad(Refusal::RepeatedCorner));
            }
            if !v.contains(&GHOST)
                && orient2d(at.of(v[0]), at.of(v[1]), at.of(v[2])) != Orientation::CounterClockwise
            {
                return Err(bad(Refusal::NotCounterClockwise));
            }
            for k in 0..3 {
                let (a, b) = (v[succ(k)], v[pred(k)]);
                if new.open.remove(&(b, a)).is_none() && new.open.insert((a, b), (i, k)).is_some() {
                    return Err(bad(Refusal::EdgeSharedSameWay));
                }
            }
            new.tris.push(v);
        }
        Ok(new)
    }

    /// Rule: a constrained edge inside the region survives, whole or split
    /// into collinear pieces at new triangles' corners lying exactly on it
    /// (a point inserted on a segment); the pieces inherit its flags and
    /// boundary marker. Constraints at a deleted vertex go with it (whether
    /// that is allowed is the caller's policy). Returns the pieces, and the
    /// internal edges that disappear.
    #[allow(clippy::type_complexity)]
    fn surviving_constraints(
        &self,
        region: &OldRegion,
        new: &NewTriangles,
        deleted: &[u32],
        at: &Points,
    ) -> Result<(Vec<((u32, u32), u8, i32)>, Vec<(u32, u32)>), MeshError> {
        let mut new_internal: FastSet<(u32, u32)> = FastSet::default();
        for v in &new.tris {
            for k in 0..3 {
                let (a, b) = (v[succ(k)], v[pred(k)]);
                if !new.open.contains_key(&(a, b)) {
                    new_internal.insert(edge_key(a, b));
                }
            }
        }
        let corners: Vec<u32> = {
            let mut c: Vec<u32> = new
                .tris
                .iter()
                .flatten()
                .copied()
                .filter(|&x| x != GHOST)
                .collect();
            c.sort_unstable();
            c.dedup();
            c
        };
        let mut pieces: Vec<((u32, u32), u8, i32)> = Vec::new();
        for (&(x, y), &f) in &region.internal_flags {
            if f & EDGE_CONSTRAINED == 0 || new_internal.contains(&(x, y)) {
                continue;
            }
            if deleted.contains(&x) || deleted.contains(&y) {
                continue;
            }
            let (px, py) = (at.of(x), at.of(y));
            let mut on: Vec<u32> = corners
                .iter()
                .copied()
                .filter(|&w| point_on_segment(at.of(w), px, py) == OnSegment::Interior)
                .collect();
            on.sort_by(|&i, &j| compare_along_line(px, py, at.of(i), at.of(j)));
            let mut path = vec![x];
            path.extend(on);
            path.push(y);
            let marker = self.edge_markers.get(&(x, y)).copied().unwrap_or(0);
            for w in path.windows(2) {
                if !new_internal.contains(&edge_key(w[0], w[1])) {
                    return Err(MeshError::BadReplacement(Refusal::ConstraintRemoved));
                }
                pieces.push((edge_key(w[0], w[1]), f, marker));
            }
        }
        let dropped_edges = region
            .internal_flags
            .keys()
            .filter(|e| !new_internal.contains(e))
            .copied()
            .collect();
        Ok((pieces, dropped_edges))
    }

    /// Rule: no vertex is left without triangles, except the deleted ones.
    fn check_no_vertex_orphaned(
        &self,
        old: &OldTriangles,
        new: &NewTriangles,
        deleted: &[u32],
    ) -> Result<(), MeshError> {
        let in_new: FastSet<u32> = new.tris.iter().flatten().copied().collect();
        for &t in &old.raw {
            for x in self.tris[t as usize].v {
                if !deleted.contains(&x) && !in_new.contains(&x) {
                    return Err(MeshError::BadReplacement(Refusal::VertexOrphaned));
                }
            }
        }
        Ok(())
    }

    /// Rule: the hull stays convex where a new ghost's edge meets the next
    /// hull edge.
    fn check_hull_stays_convex(
        &self,
        new: &NewTriangles,
        old: &OldTriangles,
        at: &Points,
    ) -> Result<(), MeshError> {
        for v in &new.tris {
            let Some(k) = ghost_corner(v) else {
                continue;
            };
            // Ghost (b, a, GHOST) rotated so GHOST is at k: the hull edge
            // is a -> b with a = v[k + 2], b = v[k + 1].
            let (a, b) = (v[pred(k)], v[succ(k)]);
            // The next hull edge b -> c: from a new ghost or an old one.
            let c = new
                .tris
                .iter()
                .find_map(|w| {
                    let j = ghost_corner(w)?;
                    (w[pred(j)] == b).then_some(w[succ(j)])
                })
                .or_else(|| self.hull_successor(b, &old.sorted));
            if let Some(c) = c {
                if orient2d(at.of(a), at.of(b), at.of(c)) == Orientation::Clockwise {
                    return Err(MeshError::BadReplacement(Refusal::HullNotConvex));
                }
            }
        }
        Ok(())
    }

    /// The hull vertex after `b` (counter-clockwise), read from a ghost not
    /// in `removed`.
    fn hull_successor(&self, b: u32, removed: &[u32]) -> Option<u32> {
        self.raw_ring(b).find_map(|e| {
            if removed.binary_search(&e.tri()).is_ok() {
                return None;
            }
            // e has apex b: the ghost (c, b, GHOST) of hull edge b -> c is
            // the triangle where e runs GHOST -> c.
            (self.org(e) == GHOST).then_some(self.dest(e))
        })
    }

    fn apply(&mut self, r: &Replacement, plan: Plan) -> Option<VertexId> {
        let inserted = r.insert.map(|p| {
            let v = self.alloc_vertex(p);
            debug_assert_eq!(v, plan.new_raw);
            v
        });
        for &t in &plan.old {
            self.free_tri(t);
        }
        let mut made: Vec<u32> = Vec::with_capacity(plan.new.len());
        for &v in &plan.new {
            let t = self.alloc_tri(v);
            made.push(t);
        }
        // Links: inside the new set by matching edges, across the boundary
        // to the outer twins.
        let mut open: HashMap<(u32, u32), EdgeRef> =
            HashMap::with_capacity_and_hasher(3 * made.len(), Default::default());
        for &t in &made {
            for k in 0..3 {
                let side = EdgeRef::new(t, k);
                let (a, b) = (self.org(side), self.dest(side));
                if let Some(&(twin, flags, _)) = plan.boundary.get(&(a, b)) {
                    self.bond(side, twin);
                    self.tri_mut(t as usize).flags[side.k()] = flags;
                } else if let Some(other) = open.remove(&(b, a)) {
                    self.bond(side, other);
                    let flags = plan
                        .internal_flags
                        .get(&edge_key(a, b))
                        .copied()
                        .unwrap_or(0);
                    self.set_edge_flags(side, flags);
                } else {
                    open.insert((a, b), side);
                }
            }
            let v = self.tris[t as usize].v;
            for &x in &v {
                self.set_vertex_tri(x, t);
            }
        }
        for &e in &plan.dropped_edges {
            self.put_marker(e, None);
        }
        for &(e, flags, marker) in &plan.pieces {
            if let Some(r) = self.raw_find_edge(e.0, e.1) {
                self.set_edge_flags(r, flags);
            }
            if marker != 0 {
                self.put_marker(e, Some(marker));
            }
        }
        // The ghost anchor, if the region held it and made no ghost.
        let anchor = &self.tris[self.ghost_tri as usize];
        if !(anchor.is_live() && anchor.is_ghost()) {
            let outer = plan.boundary.values().map(|&(twin, _, _)| twin.tri());
            if let Some(g) = made
                .iter()
                .copied()
                .chain(outer)
                .find(|&t| self.tris[t as usize].is_ghost())
            {
                self.ghost_tri = g;
            }
        }
        self.assign_regions(&plan, &made);
        for d in r.delete {
            self.free_vertex_slot(d.index);
        }
        self.delaunay &= r.keeps_delaunay;
        if let Some(&t) = made.first() {
            self.walk_hint.set(t);
        }
        if let Some(v) = inserted {
            self.note_hint(v);
        }
        inserted.map(|v| self.vid(v))
    }
}

impl Mesh {
    /// Regions of the new triangles: a triangle on the region's boundary
    /// takes the region of the old triangle that had that boundary edge;
    /// the others take a neighbour's, across new edges that are not
    /// constraints first (regions end at constraints).
    fn assign_regions(&mut self, plan: &Plan, made: &[u32]) {
        let fallback = plan.old_regions.first().copied().unwrap_or(0);
        let mut region: Vec<Option<u32>> = plan
            .new
            .iter()
            .map(|v| {
                (0..3).find_map(|k| {
                    plan.boundary
                        .get(&(v[succ(k)], v[pred(k)]))
                        .map(|&(_, _, r)| r)
                })
            })
            .collect();
        // Spread over the new set breadth-first from the triangles that know
        // their region, first across unconstrained edges only (regions end
        // at constraints), then across any edge for what is left.
        let index: HashMap<u32, usize> = made.iter().enumerate().map(|(i, &t)| (t, i)).collect();
        for across_constraints in [false, true] {
            let mut queue: std::collections::VecDeque<usize> =
                (0..made.len()).filter(|&i| region[i].is_some()).collect();
            while let Some(i) = queue.pop_front() {
                let tri = self.tris[made[i] as usize];
                for k in 0..3 {
                    if !across_constraints && tri.flags[k] & EDGE_CONSTRAINED != 0 {
                        continue;
                    }
                    if let Some(&j) = index.get(&tri.n[k].tri()) {
                        if region[j].is_none() {
                            region[j] = region[i];
                            queue.push_back(j);
                        }
                    }
                }
            }
        }
        for (i, &t) in made.iter().enumerate() {
            self.tri_mut(t as usize).region = region[i].unwrap_or(fallback);
        }
    }
}

/// Points of raw vertices, the one to be inserted among them.
struct Points<'a> {
    mesh: &'a Mesh,
    new_raw: u32,
    insert: DVec2,
}

impl Points<'_> {
    fn of(&self, v: u32) -> DVec2 {
        if v == self.new_raw {
            self.insert
        } else {
            self.mesh.pos(v)
        }
    }
}

/// The old triangles as named, and sorted for lookups.
struct OldTriangles {
    raw: Vec<u32>,
    sorted: Vec<u32>,
}

impl OldTriangles {
    fn contains(&self, t: u32) -> bool {
        self.sorted.binary_search(&t).is_ok()
    }
}

/// See [`Mesh::old_region`].
struct OldRegion {
    boundary: HashMap<(u32, u32), (EdgeRef, u8, u32)>,
    internal_flags: HashMap<(u32, u32), u8>,
}

/// See [`Mesh::new_triangles`].
struct NewTriangles {
    tris: Vec<[u32; 3]>,
    /// The directed edges no other new triangle matches: the boundary.
    open: HashMap<(u32, u32), (usize, usize)>,
}

/// Rule: the new triangles' unmatched edges are exactly the old region's
/// boundary, each once, in the same direction (with every triangle
/// positively oriented, they then tile exactly the old region).
fn check_fills_region(new: &NewTriangles, region: &OldRegion) -> Result<(), MeshError> {
    if new.open.len() != region.boundary.len()
        || new.open.keys().any(|e| !region.boundary.contains_key(e))
    {
        return Err(MeshError::BadReplacement(Refusal::RegionNotFilled));
    }
    Ok(())
}

struct Plan {
    old: Vec<u32>,
    new: Vec<[u32; 3]>,
    new_raw: u32,
    boundary: HashMap<(u32, u32), (EdgeRef, u8, u32)>,
    /// Regions of the old triangles, in order.
    old_regions: Vec<u32>,
    internal_flags: HashMap<(u32, u32), u8>,
    dropped_edges: Vec<(u32, u32)>,
    /// Pieces of split constraints: edge, flags, boundary marker.
    pieces: Vec<((u32, u32), u8, i32)>,
}

impl Mesh {
    /// See [`Edit::delete_vertex_leaving_chain`](crate::edit::Edit::delete_vertex_leaving_chain).
    pub(crate) fn delete_vertex_leaving_chain(&mut self, v: VertexId) -> Result<(), MeshError> {
        let raw = self.validate_vertex(v)?;
        let others: Vec<u32> = (0..self.verts.len() as u32)
            .filter(|&i| i != raw && self.verts[i as usize].generation & 1 == 0)
            .collect();
        if self.ghost_tri != NONE {
            let own = self
                .raw_ring(raw)
                .filter(|&e| !self.is_ghost_side(e))
                .count();
            let collinear = others.len() < 3
                || others[2..].iter().all(|&c| {
                    orient2d(self.pos(others[0]), self.pos(others[1]), self.pos(c)).is_collinear()
                });
            if own != self.triangle_count() || !collinear {
                return Err(MeshError::BadReplacement(Refusal::TrianglesRemain));
            }
            // Every triangle goes, and every edge with it: a constraint
            // between two of the vertices that stay would vanish.
            for tri in self.tris.iter().filter(|t| t.is_live() && !t.is_ghost()) {
                for k in 0..3 {
                    let (x, y) = (tri.v[succ(k)], tri.v[pred(k)]);
                    if tri.flags[k] & EDGE_CONSTRAINED != 0 && x != raw && y != raw {
                        let (a, b) = edge_key(x, y);
                        return Err(MeshError::ConstraintWouldVanish {
                            vertex: v,
                            a: self.vid(a),
                            b: self.vid(b),
                        });
                    }
                }
            }
        }
        let mut chain = if self.ghost_tri == NONE {
            let mut c = std::mem::take(&mut self.chain);
            c.retain(|&x| x != raw);
            c
        } else {
            let mut c = others;
            if c.len() >= 2 {
                let (a, b) = (self.pos(c[0]), self.pos(c[1]));
                c.sort_by(|&i, &j| {
                    petal_predicates::compare_along_line(a, b, self.pos(i), self.pos(j))
                });
            }
            c
        };
        self.log_whole();
        self.tris.unjournaled().clear();
        self.free_tris.unjournaled().clear();
        self.live_tris = 0;
        self.hull_len = 0;
        self.ghost_tri = NONE;
        self.edge_markers.unjournaled().clear();
        for &c in &chain {
            self.verts.unjournaled()[c as usize].tri = NONE;
        }
        std::mem::swap(&mut self.chain, &mut chain);
        self.free_vertex_slot(raw);
        self.delaunay = true;
        self.walk_hint.set(NONE);
        Ok(())
    }
}
