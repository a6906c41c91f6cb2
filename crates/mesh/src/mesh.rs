//! The triangle store.
//!
//! ```text
//! +--------------------------------------------------------------------+
//! | Representation                                                     |
//! |                                                                    |
//! | A mesh triangulates the convex hull of its vertices, and closes    |
//! | the plane into a sphere with one infinite vertex (GHOST): every    |
//! | hull edge a->b has a ghost triangle (b, a, GHOST) outside it. So   |
//! | every edge has exactly two triangles, and an update at the hull is |
//! | the same code as one inside.                                       |
//! |                                                                    |
//! | A triangle is 32 bytes: three vertex indices (counter-clockwise),  |
//! | three neighbour references packed as 3 * triangle + corner (the    |
//! | neighbour across the edge opposite corner k, and which of *its*    |
//! | corners faces back), three edge-flag bytes, one state byte, and a  |
//! | region (0 by default; OUTSIDE_REGION for triangles eaten from a    |
//! | PSLG's holes and exterior, kept so the mesh still covers its hull).|
//! | A vertex is its point, one incident triangle, a generation and a   |
//! | boundary marker.                                                   |
//! |                                                                    |
//! | Deleted triangles and vertices go on free lists; live indices      |
//! | never move. Edge boundary markers live in a side map keyed by the  |
//! | edge's sorted vertex pair, because most edges have none.           |
//! |                                                                    |
//! | Do not rely on: the arena order of triangles (use the canonical    |
//! | text), or the incident triangle a vertex happens to keep.          |
//! +--------------------------------------------------------------------+
//! ```

use petal_predicates::DVec2;

use crate::handles::{EdgeRef, TriangleId, VertexId, GHOST, NONE};
use crate::journal::Arena;
use crate::MeshError;

/// Edge flag: the edge is a constraint (a segment of the input, or one an
/// update inserted) that Delaunay flips must not remove.
pub(crate) const EDGE_CONSTRAINED: u8 = 1;

pub(crate) const STATE_LIVE: u8 = 1;

/// The generation of a vertex slot that can never be reused (see
/// [`Mesh::free_vertex_slot`]).
pub(crate) const RETIRED_GENERATION: u32 = u32::MAX;
pub(crate) const STATE_MARK: u8 = 2;

/// Aligned to its size: a large `Vec` starts 16 bytes past a cache line
/// (the allocator's header), so unaligned 32-byte records would straddle
/// two lines every other slot and cost two misses instead of one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(align(32))]
pub(crate) struct Tri {
    pub v: [u32; 3],
    pub n: [u32; 3],
    pub flags: [u8; 3],
    pub state: u8,
    /// Regions are bounded by constraints: an unconstrained edge never
    /// separates two regions.
    pub region: u32,
}

impl Tri {
    #[inline]
    pub fn is_ghost(&self) -> bool {
        self.v[0] == GHOST || self.v[1] == GHOST || self.v[2] == GHOST
    }
    #[inline]
    pub fn is_live(&self) -> bool {
        self.state & STATE_LIVE != 0
    }
}

/// Aligned to its size, as [`Tri`] is.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(align(32))]
pub(crate) struct Vertex {
    pub pos: DVec2,
    /// One live triangle (finite or ghost) with this vertex as a corner, or
    /// `NONE` when the vertex has no triangle.
    pub tri: u32,
    /// Even while the slot is live, odd while it is free. It only grows
    /// within a mesh's life (see [`Mesh::free_vertex_slot`] and
    /// `compact_vertices`), so a handle's generation is never reissued.
    pub generation: u32,
    pub marker: i32,
}

/// A planar triangulation with neighbour links; see the module docs of
/// `mesh.rs` for the representation.
///
/// Build one with [`Mesh::delaunay`]; inspect it with the iterators
/// ([`Mesh::vertices`], [`Mesh::triangles`], [`Mesh::edges`], [`Mesh::hull`],
/// [`Mesh::vertex_neighbors`]); find points with [`Mesh::locate`] or a
/// [`PointLocator`](crate::PointLocator); verify it with [`Mesh::check`].
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    pub(crate) tris: Arena<Tri>,
    pub(crate) verts: Arena<Vertex>,
    pub(crate) free_tris: Arena<u32>,
    pub(crate) free_verts: Arena<u32>,
    /// A ghost triangle, or `NONE` while the mesh has no triangles.
    pub(crate) ghost_tri: u32,
    pub(crate) live_tris: usize,
    pub(crate) live_verts: usize,
    pub(crate) hull_len: usize,
    /// While there are no triangles: the live vertices sorted along their
    /// common line (0, 1 or more collinear points).
    pub(crate) chain: Vec<u32>,
    pub(crate) edge_markers: crate::journal::Markers,
    /// The mesh claims to be (constrained) Delaunay; [`Mesh::check`] verifies it.
    pub(crate) delaunay: bool,
    /// Where the last walk ended: the default start of the next one.
    pub(crate) walk_hint: crate::locate::Hint,
    /// Recent vertices by grid cell, for insertions in any order.
    pub(crate) hint_grid: crate::hints::HintGrid,
    /// Buffers constraint insertion reuses between segments.
    pub(crate) segment_scratch: crate::segment::SegmentScratch,
    /// The generation a slot appended to the vertex arena starts at: above
    /// every generation a handle of a slot that compaction dropped can hold.
    pub(crate) fresh_generation: u32,
    /// The undo log of open transactions ([`Mesh::atomically`]).
    pub(crate) journal: crate::journal::Journal,
}

impl Default for Mesh {
    fn default() -> Self {
        Mesh::new()
    }
}

#[inline]
pub(crate) fn edge_key(a: u32, b: u32) -> (u32, u32) {
    if a < b {
        (a, b)
    } else {
        (b, a)
    }
}

impl Mesh {
    /// An empty mesh (no vertices); it is Delaunay.
    pub fn new() -> Mesh {
        Mesh {
            tris: Arena::default(),
            verts: Arena::default(),
            free_tris: Arena::default(),
            free_verts: Arena::default(),
            ghost_tri: NONE,
            live_tris: 0,
            live_verts: 0,
            hull_len: 0,
            chain: Vec::new(),
            edge_markers: Default::default(),
            delaunay: true,
            walk_hint: crate::locate::Hint::new(NONE),
            hint_grid: Default::default(),
            segment_scratch: Default::default(),
            fresh_generation: 0,
            journal: Default::default(),
        }
    }

    // ---- sizes -----------------------------------------------------------

    /// Live vertices.
    pub fn vertex_count(&self) -> usize {
        self.live_verts
    }

    /// Finite triangles (ghosts excluded).
    pub fn triangle_count(&self) -> usize {
        self.live_tris - self.hull_len
    }

    /// Vertices on the convex hull (all of them when the mesh has no
    /// triangles).
    pub fn hull_len(&self) -> usize {
        if self.ghost_tri == NONE {
            self.chain.len()
        } else {
            self.hull_len
        }
    }

    /// Whether the mesh claims the (constrained) Delaunay property, which
    /// [`Mesh::check`] then verifies.
    pub fn is_delaunay(&self) -> bool {
        self.delaunay
    }

    /// The region of triangles outside the domain of a PSLG (its holes and
    /// the part of the convex hull outside its boundary). They stay in the
    /// mesh, so that it still triangulates the convex hull of its vertices
    /// and every update works unchanged; outputs and quality measures skip
    /// them.
    pub const OUTSIDE_REGION: u32 = u32::MAX;

    /// Bytes of arena storage per triangle slot and per vertex slot.
    pub const BYTES_PER_TRIANGLE: usize = std::mem::size_of::<Tri>();
    pub const BYTES_PER_VERTEX: usize = std::mem::size_of::<Vertex>();

    // ---- handles ---------------------------------------------------------

    /// The handle of the live vertex in slot `index`, if any.
    pub fn vertex(&self, index: usize) -> Option<VertexId> {
        let v = self.verts.get(index)?;
        (v.generation % 2 == 0).then_some(VertexId {
            index: index as u32,
            generation: v.generation,
        })
    }

    /// The number of vertex slots, live and free: [`Mesh::vertex`] answers
    /// for the indices below it (`None` for a free slot).
    ///
    /// ```
    /// use petal_mesh::{Mesh, DVec2};
    /// let mesh = Mesh::delaunay(&[DVec2::ZERO, DVec2::X, DVec2::Y]).unwrap().mesh;
    /// assert_eq!(mesh.vertex_slots(), 3);
    /// assert!(mesh.vertex(2).is_some() && mesh.vertex(3).is_none());
    /// ```
    pub fn vertex_slots(&self) -> usize {
        self.verts.len()
    }

    /// Confirms that a handle still names a live vertex.
    pub fn validate_vertex(&self, v: VertexId) -> Result<u32, MeshError> {
        match self.verts.get(v.index as usize) {
            Some(slot) if slot.generation == v.generation => Ok(v.index),
            _ => Err(MeshError::StaleVertex {
                index: v.index as usize,
            }),
        }
    }

    #[inline]
    pub(crate) fn vid(&self, raw: u32) -> VertexId {
        VertexId {
            index: raw,
            generation: self.verts[raw as usize].generation,
        }
    }

    /// The point of a vertex.
    ///
    /// # Panics
    /// If the handle is stale (see [`Mesh::try_position`]).
    pub fn position(&self, v: VertexId) -> DVec2 {
        self.try_position(v).expect("stale VertexId")
    }

    pub fn try_position(&self, v: VertexId) -> Result<DVec2, MeshError> {
        self.validate_vertex(v).map(|i| self.verts[i as usize].pos)
    }

    /// The boundary marker of a vertex (Triangle's `.node` marker; 0 if none).
    pub fn vertex_marker(&self, v: VertexId) -> Result<i32, MeshError> {
        self.validate_vertex(v)
            .map(|i| self.verts[i as usize].marker)
    }

    pub fn set_vertex_marker(&mut self, v: VertexId, marker: i32) -> Result<(), MeshError> {
        let i = self.validate_vertex(v)?;
        self.vert_mut(i as usize).marker = marker;
        Ok(())
    }

    /// The three corners of a finite triangle, counter-clockwise.
    pub fn triangle_vertices(&self, t: TriangleId) -> Result<[VertexId; 3], MeshError> {
        let tri = self.finite_tri(t)?;
        Ok(tri.v.map(|v| self.vid(v)))
    }

    /// The three corner points of a finite triangle, counter-clockwise.
    pub fn triangle_points(&self, t: TriangleId) -> Result<[DVec2; 3], MeshError> {
        let tri = self.finite_tri(t)?;
        Ok(tri.v.map(|v| self.verts[v as usize].pos))
    }

    /// The region of a finite triangle: 0 unless a PSLG build or
    /// [`Mesh::flood_region`] set another; [`Mesh::OUTSIDE_REGION`] outside
    /// the domain.
    pub fn triangle_region(&self, t: TriangleId) -> Result<u32, MeshError> {
        self.finite_tri(t).map(|tri| tri.region)
    }

    /// Sets `region` on the triangle `start` and on every triangle reachable
    /// from it across edges that are not constraints (so regions stay
    /// bounded by constraints); ghosts are not entered. Returns how many
    /// triangles it set.
    pub fn flood_region(&mut self, start: TriangleId, region: u32) -> Result<usize, MeshError> {
        self.finite_tri(start)?;
        let mut stack = vec![start.0];
        let mut seen = std::collections::HashSet::new();
        seen.insert(start.0);
        while let Some(t) = stack.pop() {
            self.tri_mut(t as usize).region = region;
            let tri = self.tris[t as usize];
            for k in 0..3 {
                if tri.flags[k] & EDGE_CONSTRAINED != 0 {
                    continue;
                }
                let u = tri.n[k] / 3;
                if !self.tris[u as usize].is_ghost() && seen.insert(u) {
                    stack.push(u);
                }
            }
        }
        Ok(seen.len())
    }

    /// The finite triangles across each edge of `t` (edge `k` opposite corner
    /// `k`); `None` across a hull edge.
    pub fn triangle_neighbors(&self, t: TriangleId) -> Result<[Option<TriangleId>; 3], MeshError> {
        let tri = self.finite_tri(t)?;
        Ok(tri.n.map(|n| {
            let o = n / 3;
            (!self.tris[o as usize].is_ghost()).then_some(TriangleId(o))
        }))
    }

    fn finite_tri(&self, t: TriangleId) -> Result<&Tri, MeshError> {
        match self.tris.get(t.index()) {
            Some(tri) if tri.is_live() && !tri.is_ghost() => Ok(tri),
            _ => Err(MeshError::StaleTriangle { index: t.index() }),
        }
    }

    /// The two ends of a directed edge.
    pub fn edge_vertices(&self, e: EdgeRef) -> Result<[VertexId; 2], MeshError> {
        let tri = self.finite_tri(e.triangle())?;
        let k = e.k() as usize;
        Ok([self.vid(tri.v[(k + 1) % 3]), self.vid(tri.v[(k + 2) % 3])])
    }

    /// The same edge seen from the other side: `b -> a` in the neighbouring
    /// triangle, or `None` when that side is outside the hull.
    pub fn twin(&self, e: EdgeRef) -> Option<EdgeRef> {
        let tri = self.finite_tri(e.triangle()).ok()?;
        let o = EdgeRef(tri.n[e.k() as usize]);
        (!self.tris[o.tri() as usize].is_ghost()).then_some(o)
    }

    /// Whether the edge is a constraint.
    pub fn is_constrained(&self, e: EdgeRef) -> bool {
        self.finite_tri(e.triangle())
            .map(|t| t.flags[e.k() as usize] & EDGE_CONSTRAINED != 0)
            .unwrap_or(false)
    }

    /// The directed edge opposite `corner` (0, 1 or 2) of a finite triangle.
    pub fn edge_of(&self, t: TriangleId, corner: usize) -> Result<EdgeRef, MeshError> {
        self.finite_tri(t)?;
        if corner > 2 {
            return Err(MeshError::StaleTriangle { index: t.index() });
        }
        Ok(EdgeRef::new(t.0, corner as u32))
    }

    /// The regions on the two sides of the edge `a b` (left and right of
    /// `a -> b`) when they differ: the edge is then a boundary between
    /// regions, which only a constraint may be. Outside a hull edge the
    /// region is the exterior one (the ghosts', which new triangles outside
    /// the hull inherit). `None` for an edge inside one region.
    ///
    /// # Errors
    /// [`MeshError::StaleVertex`], [`MeshError::NoSuchEdge`].
    pub fn separated_regions(
        &self,
        a: VertexId,
        b: VertexId,
    ) -> Result<Option<(u32, u32)>, MeshError> {
        let (ia, ib) = (self.validate_vertex(a)?, self.validate_vertex(b)?);
        let e = self.find_edge(a, b).ok_or(MeshError::NoSuchEdge {
            a: ia as usize,
            b: ib as usize,
        })?;
        let twin = self.tris[e.tri() as usize].n[e.k() as usize] / 3;
        let (here, there) = (
            self.tris[e.tri() as usize].region,
            self.tris[twin as usize].region,
        );
        if here == there {
            return Ok(None);
        }
        // `e` runs a -> b unless the search found it the other way round.
        let forward = self.tris[e.tri() as usize].v[((e.k() + 1) % 3) as usize] == ia;
        Ok(Some(if forward {
            (here, there)
        } else {
            (there, here)
        }))
    }

    /// Marks the existing edge `a b` as a constraint, or clears the mark.
    /// Clearing it from a mesh that claims to be constrained Delaunay keeps
    /// the claim only if the edge is Delaunay without it (exact test).
    ///
    /// # Errors
    /// [`MeshError::StaleVertex`], [`MeshError::NoSuchEdge`];
    /// [`MeshError::SeparatesRegions`] when clearing the mark of an edge
    /// between two regions.
    pub fn set_constrained(
        &mut self,
        a: VertexId,
        b: VertexId,
        constrained: bool,
    ) -> Result<(), MeshError> {
        let (ia, ib) = (self.validate_vertex(a)?, self.validate_vertex(b)?);
        let e = self.find_edge(a, b).ok_or(MeshError::NoSuchEdge {
            a: ia as usize,
            b: ib as usize,
        })?;
        if !constrained {
            if let Some((left, right)) = self.separated_regions(a, b)? {
                return Err(MeshError::SeparatesRegions {
                    a: ia as usize,
                    b: ib as usize,
                    left,
                    right,
                });
            }
        }
        let twin = self.tris[e.tri() as usize].n[e.k() as usize];
        let sides = [(e.tri(), e.k()), (twin / 3, twin % 3)];
        for (t, k) in sides {
            let f = &mut self.tri_mut(t as usize).flags[k as usize];
            if constrained {
                *f |= EDGE_CONSTRAINED;
            } else {
                *f &= !EDGE_CONSTRAINED;
            }
        }
        if !constrained && self.delaunay && !self.tris[(twin / 3) as usize].is_ghost() {
            let t = &self.tris[e.tri() as usize];
            let d = self.tris[(twin / 3) as usize].v[(twin % 3) as usize];
            let [x, y, z] = t.v.map(|v| self.pos(v));
            if petal_predicates::incircle_ccw(x, y, z, self.pos(d))
                == petal_predicates::CircleSide::Inside
            {
                self.delaunay = false;
            }
        }
        Ok(())
    }

    /// The boundary marker of the edge between two vertices (0 if none set).
    pub fn edge_marker(&self, a: VertexId, b: VertexId) -> i32 {
        self.edge_markers
            .get(&edge_key(a.index, b.index))
            .copied()
            .unwrap_or(0)
    }

    /// Makes room for `additional` more edge markers, so that setting
    /// many at once (a PSLG's segments) does not regrow the table.
    pub fn reserve_edge_markers(&mut self, additional: usize) {
        self.edge_markers.unjournaled().reserve(additional);
    }

    /// Sets the boundary marker of an existing edge `a b`.
    pub fn set_edge_marker(
        &mut self,
        a: VertexId,
        b: VertexId,
        marker: i32,
    ) -> Result<(), MeshError> {
        let (ia, ib) = (self.validate_vertex(a)?, self.validate_vertex(b)?);
        if self.find_edge(a, b).is_none() {
            return Err(MeshError::NoSuchEdge {
                a: ia as usize,
                b: ib as usize,
            });
        }
        self.put_marker(edge_key(ia, ib), (marker != 0).then_some(marker));
        Ok(())
    }

    /// The directed edge `a -> b` with a finite triangle on its left, if the
    /// mesh has edge `a b` (either direction is searched; for a hull edge
    /// stored only as `b -> a` the result is that one).
    pub fn find_edge(&self, a: VertexId, b: VertexId) -> Option<EdgeRef> {
        let (ia, ib) = (self.validate_vertex(a).ok()?, self.validate_vertex(b).ok()?);
        let mut fallback = None;
        for e in self.raw_ring(ia) {
            // e is the edge opposite ia's corner in a triangle around ia; the
            // edges *at* ia are e.next() (ia -> x) and e.prev() (y -> ia).
            let t = &self.tris[e.tri() as usize];
            let k = e.k() as usize;
            if t.v[(k + 1) % 3] == ib && !t.is_ghost() {
                // ia -> ib is edge opposite corner k+2
                return Some(EdgeRef::new(e.tri(), ((k + 2) % 3) as u32));
            }
            if t.v[(k + 2) % 3] == ib && !t.is_ghost() {
                fallback = Some(EdgeRef::new(e.tri(), ((k + 1) % 3) as u32));
            }
        }
        fallback
    }

    // ---- raw topology (crate-internal) ----------------------------------

    #[inline]
    pub(crate) fn pos(&self, v: u32) -> DVec2 {
        self.verts[v as usize].pos
    }

    /// The corners around raw vertex `v`, counter-clockwise: for each triangle
    /// around `v` (ghosts included), the edge opposite `v`'s corner.
    pub(crate) fn raw_ring(&self, v: u32) -> RawRing<'_> {
        let start = if v == GHOST {
            self.ghost_tri
        } else {
            self.verts[v as usize].tri
        };
        let first = if start == NONE {
            None
        } else {
            let k = self.tris[start as usize].v.iter().position(|&x| x == v);
            k.map(|k| EdgeRef::new(start, k as u32))
        };
        RawRing {
            mesh: self,
            first,
            cur: first,
            guard: self.tris.len() + 1,
        }
    }

    pub(crate) fn alloc_tri(&mut self, v: [u32; 3]) -> u32 {
        let tri = Tri {
            v,
            n: [NONE; 3],
            flags: [0; 3],
            state: STATE_LIVE,
            region: 0,
        };
        if v.contains(&GHOST) {
            self.hull_len += 1;
        }
        self.live_tris += 1;
        if let Some(t) = self.pop_free_tri() {
            *self.tri_mut(t as usize) = tri;
            t
        } else {
            self.push_tri(tri)
        }
    }

    /// A slot for a triangle the caller writes whole (and counts) at once.
    #[inline]
    pub(crate) fn new_tri_slot(&mut self) -> u32 {
        match self.pop_free_tri() {
            Some(t) => t,
            None => self.push_tri(Tri {
                v: [NONE; 3],
                n: [NONE; 3],
                flags: [0; 3],
                state: 0,
                region: 0,
            }),
        }
    }

    pub(crate) fn free_tri(&mut self, t: u32) {
        let tri = self.tri_mut(t as usize);
        let ghost = tri.is_ghost();
        tri.state = 0;
        if ghost {
            self.hull_len -= 1;
        }
        self.live_tris -= 1;
        self.push_free_tri(t);
    }

    /// Links edge `(t, k)` and edge `(u, j)` as twins.
    #[inline]
    pub(crate) fn link(&mut self, t: u32, k: u32, u: u32, j: u32) {
        self.tri_mut(t as usize).n[k as usize] = 3 * u + j;
        self.tri_mut(u as usize).n[j as usize] = 3 * t + k;
    }

    /// Reads a word of triangle `t`'s record and of vertex `v`'s, for the
    /// cache line to be on its way before the code that needs it: on a mesh
    /// larger than the cache, loads whose addresses are known early then
    /// overlap instead of each waiting for the test before it.
    #[inline]
    pub(crate) fn warm_up(&self, t: u32, v: u32) {
        if let Some(r) = self.tris.get(t as usize) {
            std::hint::black_box(r.state);
        }
        if let Some(r) = self.verts.get(v as usize) {
            std::hint::black_box(r.tri);
        }
    }

    #[inline]
    pub(crate) fn set_vertex_tri(&mut self, v: u32, t: u32) {
        if v == GHOST {
            self.ghost_tri = t;
        } else {
            self.vert_mut(v as usize).tri = t;
        }
    }

    pub(crate) fn alloc_vertex(&mut self, pos: DVec2) -> u32 {
        self.live_verts += 1;
        if let Some(i) = self.pop_free_vert() {
            let slot = self.vert_mut(i as usize);
            // Odd (free) to even: never wraps, retired slots are not free.
            slot.generation += 1;
            slot.pos = pos;
            slot.tri = NONE;
            slot.marker = 0;
            i
        } else {
            self.push_vert(Vertex {
                pos,
                tri: NONE,
                generation: self.fresh_generation,
                marker: 0,
            })
        }
    }

    /// Frees the slot of the live vertex `raw`: its generation turns odd,
    /// so every handle to it is stale. A slot whose generation would wrap
    /// round (after 2^31 reuses) is retired instead of going on the free
    /// list: reusing it would reissue generation 0.
    pub(crate) fn free_vertex_slot(&mut self, raw: u32) {
        let slot = self.vert_mut(raw as usize);
        debug_assert!(slot.generation & 1 == 0, "freeing a free slot");
        slot.generation += 1;
        slot.tri = NONE;
        let retired = slot.generation == RETIRED_GENERATION;
        self.live_verts -= 1;
        if !retired {
            self.push_free_vert(raw);
        }
    }
}

/// Iterator behind [`Mesh::raw_ring`]. The guard stops it on a corrupted
/// mesh instead of looping; [`Mesh::check`] reports such a ring.
pub(crate) struct RawRing<'a> {
    mesh: &'a Mesh,
    first: Option<EdgeRef>,
    cur: Option<EdgeRef>,
    guard: usize,
}

impl Iterator for RawRing<'_> {
    type Item = EdgeRef;
    fn next(&mut self) -> Option<EdgeRef> {
        let cur = self.cur?;
        if self.guard == 0 {
            self.cur = None;
            return None;
        }
        self.guard -= 1;
        // Around v at corner k of t: the next triangle counter-clockwise is
        // across the edge opposite corner k+1 (the edge from k+2 to v).
        // That edge runs v[k+2] -> v here and v -> v[k+2] there, so v is
        // the corner after the one the twin reference names.
        let t = &self.mesh.tris[cur.tri() as usize];
        let across = EdgeRef(t.n[((cur.k() + 1) % 3) as usize]);
        let next = Some(EdgeRef::new(across.tri(), (across.k() + 1) % 3));
        self.cur = if next == self.first { None } else { next };
        Some(cur)
    }
}

impl Mesh {
    /// A handle for a raw triangle index (crate-internal helper for iterators).
    #[inline]
    pub(crate) fn tid(t: u32) -> TriangleId {
        TriangleId(t)
    }
}
