//! The triangle store: the records, and the one navigation algebra over
//! them. Every other module reads and links triangles through the
//! primitives here ([`EdgeRef`]'s table), never by index arithmetic.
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

use crate::handles::{pred, succ, EdgeRef, TriangleId, GHOST, NONE};
use crate::mesh::Mesh;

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
    /// `n[k]`: the side across the edge opposite corner `k` (its `sym`).
    pub n: [EdgeRef; 3],
    pub flags: [u8; 3],
    pub state: u8,
    /// Regions are bounded by constraints: an unconstrained edge never
    /// separates two regions.
    pub region: u32,
}

impl Tri {
    /// The origin of the edge opposite corner `k`.
    #[inline]
    pub fn org(&self, k: usize) -> u32 {
        self.v[succ(k)]
    }
    /// The destination of the edge opposite corner `k`.
    #[inline]
    pub fn dest(&self, k: usize) -> u32 {
        self.v[pred(k)]
    }
    /// The corner of the infinite vertex, if this is a ghost triangle.
    #[inline]
    pub fn ghost_corner(&self) -> Option<usize> {
        ghost_corner(&self.v)
    }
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

/// The corner of the infinite vertex among three corners (a record's or a
/// planned triangle's): the one place that finds it.
#[inline]
pub(crate) fn ghost_corner(v: &[u32; 3]) -> Option<usize> {
    if v[0] == GHOST {
        Some(0)
    } else if v[1] == GHOST {
        Some(1)
    } else if v[2] == GHOST {
        Some(2)
    } else {
        None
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
    // ---- the navigation algebra (see the table on `EdgeRef`) ------------

    /// The record of the triangle a side belongs to.
    #[inline]
    pub(crate) fn rec(&self, e: EdgeRef) -> &Tri {
        &self.tris[e.tri() as usize]
    }

    /// `sym(abc) -> ba*`: the same edge seen from the triangle across it
    /// (a ghost across a hull edge).
    #[inline]
    pub(crate) fn sym(&self, e: EdgeRef) -> EdgeRef {
        self.rec(e).n[e.k()]
    }

    /// `org(abc) = a`.
    #[inline]
    pub(crate) fn org(&self, e: EdgeRef) -> u32 {
        self.rec(e).org(e.k())
    }

    /// `dest(abc) = b`.
    #[inline]
    pub(crate) fn dest(&self, e: EdgeRef) -> u32 {
        self.rec(e).dest(e.k())
    }

    /// `apex(abc) = c`.
    #[inline]
    pub(crate) fn apex(&self, e: EdgeRef) -> u32 {
        self.rec(e).v[e.k()]
    }

    /// `onext(abc) -> ac*`: the next edge counter-clockwise around the
    /// origin.
    #[inline]
    pub(crate) fn onext(&self, e: EdgeRef) -> EdgeRef {
        self.sym(e.lprev())
    }

    /// `oprev(abc) -> a*b`: the next edge clockwise around the origin.
    #[inline]
    pub(crate) fn oprev(&self, e: EdgeRef) -> EdgeRef {
        self.sym(e).lnext()
    }

    /// The edge flags of a side (the same on both sides of an edge).
    #[inline]
    pub(crate) fn side_flags(&self, e: EdgeRef) -> u8 {
        self.rec(e).flags[e.k()]
    }

    /// Whether the side is a constraint.
    #[inline]
    pub(crate) fn is_constraint_side(&self, e: EdgeRef) -> bool {
        self.side_flags(e) & EDGE_CONSTRAINED != 0
    }

    /// Whether the side's triangle is a ghost.
    #[inline]
    pub(crate) fn is_ghost_side(&self, e: EdgeRef) -> bool {
        self.rec(e).is_ghost()
    }

    /// Sets the flags of an edge on both of its sides: the one function
    /// that keeps the two copies equal.
    #[inline]
    pub(crate) fn set_edge_flags(&mut self, e: EdgeRef, flags: u8) {
        let s = self.sym(e);
        self.tri_mut(e.tri() as usize).flags[e.k()] = flags;
        self.tri_mut(s.tri() as usize).flags[s.k()] = flags;
    }

    /// Marks an edge as a constraint on both sides, or clears the mark.
    #[inline]
    pub(crate) fn set_constraint_flag(&mut self, e: EdgeRef, constrained: bool) {
        let flags = self.side_flags(e);
        let flags = if constrained {
            flags | EDGE_CONSTRAINED
        } else {
            flags & !EDGE_CONSTRAINED
        };
        self.set_edge_flags(e, flags);
    }

    /// The ghost side of a ghost triangle: the hull edge `b -> a` seen from
    /// outside (its `sym` is the hull edge `a -> b`, counter-clockwise
    /// around the mesh); `None` for a finite triangle.
    #[inline]
    pub(crate) fn ghost_side(&self, t: u32) -> Option<EdgeRef> {
        self.tris[t as usize]
            .ghost_corner()
            .map(|k| EdgeRef::new(t, k as u32))
    }

    /// The side of triangle `t` whose apex is `v`, if `v` is a corner.
    #[inline]
    pub(crate) fn side_facing(&self, t: u32, v: u32) -> Option<EdgeRef> {
        let k = self.tris[t as usize].v.iter().position(|&x| x == v)?;
        Some(EdgeRef::new(t, k as u32))
    }

    /// Points side `e` at `f` (one way: `f` is linked back by the caller,
    /// or is a side being rebuilt).
    #[inline]
    pub(crate) fn set_sym(&mut self, e: EdgeRef, f: EdgeRef) {
        self.tri_mut(e.tri() as usize).n[e.k()] = f;
    }

    /// Links two sides as each other's `sym` (Triangle's `bond`).
    #[inline]
    pub(crate) fn bond(&mut self, e: EdgeRef, f: EdgeRef) {
        self.tri_mut(e.tri() as usize).n[e.k()] = f;
        self.tri_mut(f.tri() as usize).n[f.k()] = e;
    }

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
            self.side_facing(start, v)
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
            n: [EdgeRef::NONE; 3],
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
                n: [EdgeRef::NONE; 3],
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
        // `cur` has apex v, so lprev(cur) leaves v; onext turns to the next
        // edge leaving v counter-clockwise, and its lnext has apex v again.
        let next = Some(self.mesh.onext(cur.lprev()).lnext());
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
